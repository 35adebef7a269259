// What each reader accepts beyond the basics: coordinates exact in double,
// OBJ's index forms, OFF's header variants, binary PLY of either
// endianness with extra properties and elements.

#include <array>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "core/mesh_file_reader.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ridgeline {
namespace {

using Tri = std::array<uint32_t, 3>;
using Point = std::array<double, 3>;

std::string WriteFile(const std::string& name, const std::string& bytes) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

TEST(MeshFileFormatsTest, CoordinatesAreExactDoubles) {
  // Far from the origin, digits a float cannot hold: each must come back as
  // the double nearest the decimal text (what strtod gives).
  const char* x = "100000.123456789012";
  const char* y = "-0.1";
  const char* z = "+6.02214076e23";
  const std::string path =
      WriteFile("far.obj", std::string("v ") + x + " " + y + " " + z +
                               "\nv 1 0 0\r\nv 0 1 0\nf 1 2 3\n");
  auto m = ReadMeshFile(path);
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_EQ(m->positions[0],
            (Point{std::strtod(x, nullptr), std::strtod(y, nullptr),
                   std::strtod(z + 1, nullptr)}));
}

TEST(MeshFileFormatsTest, ObjIndexFormsAndRelativeIndices) {
  const std::string path =
      WriteFile("forms.obj",
                "o part\ng a\nv 0 0 0 1\nv 1 0 0\nvt 0 0\nvn 0 0 1\n"
                "usemtl m\ns off\nv 1 1 0 0.5 0.5 0.5\n"
                "f 1/1 2/1/1 3//1  # comment\n"
                "v 0 1 0\nf -4 -2 -1\nl 1 2\n");
  MeshFileInfo info;
  auto m = ReadMeshFile(path, &info);
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_EQ(m->positions.size(), 4u);
  EXPECT_EQ(m->triangles, (std::vector<Tri>{{0, 1, 2}, {0, 2, 3}}));
  EXPECT_EQ(info.reader_polygons, 2);
}

TEST(MeshFileFormatsTest, ObjFaceMayNameALaterVertex) {
  auto m = ReadMeshFile(
      WriteFile("later.obj", "v 0 0 0\nf 1 2 3\nv 1 0 0\nv 0 1 0\n"));
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_EQ(m->triangles, (std::vector<Tri>{{0, 1, 2}}));
}

TEST(MeshFileFormatsTest, OffHeaderVariantsAndComments) {
  const std::string path = WriteFile("c.off",
                                     "# made by hand\nCOFF 3 1 0\n# vertices\n"
                                     "0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n"
                                     "0 1 0 0 0 255 255\n3 0 1 2 9 9 9\n\n");
  MeshFileInfo info;
  auto m = ReadMeshFile(path, &info);
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_EQ(m->positions[2], (Point{0, 1, 0}));
  EXPECT_EQ(m->triangles, (std::vector<Tri>{{0, 1, 2}}));
  EXPECT_EQ(info.declared_faces, 1);
}

template <typename T>
void Put(std::string& bytes, T value, bool big) {
  char b[sizeof(T)];
  std::memcpy(b, &value, sizeof b);
  if (big) std::reverse(b, b + sizeof b);
  bytes.append(b, sizeof b);
}

// Two triangles of a square, double coordinates, an extra per-vertex
// property and an extra element after the faces.
std::string BinaryPly(bool big) {
  std::string bytes =
      std::string("ply\nformat ") +
      (big ? "binary_big_endian" : "binary_little_endian") +
      " 1.0\ncomment test\nelement vertex 4\nproperty double x\n"
      "property double y\nproperty uchar red\nproperty double z\n"
      "element face 1\nproperty list uchar uint vertex_indices\n"
      "property list uchar float texcoord\n"
      "element edge 1\nproperty int vertex1\nproperty int vertex2\n"
      "end_header\n";
  const double xy[4][3] = {
      {0, 0, 0.5}, {1, 0, 0.5}, {1, 1, 0.5}, {0, 1, 100000.1}};
  for (const auto& p : xy) {
    Put(bytes, p[0], big);
    Put(bytes, p[1], big);
    Put<uint8_t>(bytes, 200, big);
    Put(bytes, p[2], big);
  }
  Put<uint8_t>(bytes, 4, big);
  for (uint32_t v : {0u, 1u, 2u, 3u}) Put(bytes, v, big);
  Put<uint8_t>(bytes, 2, big);
  Put(bytes, 0.5f, big);
  Put(bytes, 0.25f, big);
  Put<int32_t>(bytes, 0, big);
  Put<int32_t>(bytes, 1, big);
  return bytes;
}

TEST(MeshFileFormatsTest, BinaryPlyBothEndiannesses) {
  for (bool big : {false, true}) {
    MeshFileInfo info;
    auto m = ReadMeshFile(
        WriteFile(big ? "big.ply" : "little.ply", BinaryPly(big)), &info);
    ASSERT_TRUE(m.ok()) << m.status();
    EXPECT_TRUE(info.binary);
    ASSERT_EQ(m->positions.size(), 4u);
    EXPECT_EQ(m->positions[3], (Point{0, 1, 100000.1}));
    EXPECT_EQ(m->triangles, (std::vector<Tri>{{0, 1, 2}, {0, 2, 3}}));
    EXPECT_EQ(info.fanned_polygons, 1);
  }
}

TEST(MeshFileFormatsTest, InMemoryBytesReadLikeTheFile) {
  const std::string text = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  auto m = ReadMeshBytes(text, "OFF", "memory");
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_EQ(m->triangles, (std::vector<Tri>{{0, 1, 2}}));
  auto bad = ReadMeshBytes("OFF\n3 1 0\n", "off", "memory");
  EXPECT_THAT(std::string(bad.status().message()),
              ::testing::HasSubstr("memory:2: the header declares"));
}

}  // namespace
}  // namespace ridgeline
