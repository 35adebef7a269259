#include "core/mesh_file_reader.h"

#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ridgeline {
namespace {

using ::testing::HasSubstr;

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

using Tri = std::array<uint32_t, 3>;

TEST(MeshFileReaderTest, ObjKeepsVertexOrderAndFansPolygons) {
  const std::string path = WriteFile("square.obj",
                                     "# a quad and a triangle\n"
                                     "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
                                     "v 0.125 0.25 0.5\n"
                                     "vn 0 0 1\n"
                                     "f 1//1 2//1 3//1 4//1\n"
                                     "f -1 1 2\n");
  MeshFileInfo info;
  auto m = ReadMeshFile(path, &info);
  ASSERT_TRUE(m.ok()) << m.status();
  ASSERT_EQ(m->positions.size(), 5u);
  EXPECT_EQ(m->positions[4], (std::array<double, 3>{0.125, 0.25, 0.5}));
  EXPECT_EQ(m->triangles, (std::vector<Tri>{{0, 1, 2}, {0, 2, 3}, {4, 0, 1}}));
  EXPECT_EQ(info.format, "obj");
  EXPECT_EQ(info.reader_polygons, 2);
  EXPECT_EQ(info.fanned_polygons, 1);
  EXPECT_EQ(info.declared_faces, 2);
}

TEST(MeshFileReaderTest, ObjFaceWithARepeatedCornerIsKeptForIntake) {
  const std::string path =
      WriteFile("repeat.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 1 2\n");
  MeshFileInfo info;
  auto m = ReadMeshFile(path, &info);
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_EQ(m->triangles, (std::vector<Tri>{{0, 1, 2}, {0, 0, 1}}));
  EXPECT_EQ(info.declared_faces, 2);
}

TEST(MeshFileReaderTest, OffReadsTrianglesAndQuads) {
  const std::string path = WriteFile("pyramid.off",
                                     "OFF\n5 2 0\n"
                                     "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0.5 0.5 1\n"
                                     "4 3 2 1 0\n3 0 1 4\n");
  MeshFileInfo info;
  auto m = ReadMeshFile(path, &info);
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_EQ(m->positions.size(), 5u);
  EXPECT_EQ(m->triangles, (std::vector<Tri>{{3, 2, 1}, {3, 1, 0}, {0, 1, 4}}));
  EXPECT_EQ(info.declared_faces, 2);
}

TEST(MeshFileReaderTest, PlyAscii) {
  const std::string path = WriteFile("tri.ply",
                                     "ply\nformat ascii 1.0\n"
                                     "element vertex 4\n"
                                     "property float x\nproperty float y\n"
                                     "property float z\n"
                                     "element face 2\n"
                                     "property list uchar int vertex_indices\n"
                                     "end_header\n"
                                     "0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
                                     "3 0 2 1\n3 0 1 3\n");
  MeshFileInfo info;
  auto m = ReadMeshFile(path, &info);
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_EQ(m->positions.size(), 4u);
  EXPECT_EQ(m->positions[3], (std::array<double, 3>{0, 0, 1}));
  EXPECT_EQ(m->triangles, (std::vector<Tri>{{0, 2, 1}, {0, 1, 3}}));
  EXPECT_EQ(info.declared_faces, 2);
}

TEST(MeshFileReaderTest, AsciiStlNumbersCornersByFirstAppearance) {
  const std::string path = WriteFile("two.stl",
                                     "solid two\n"
                                     " facet normal 0 0 1\n  outer loop\n"
                                     "   vertex 1 0 0\n   vertex 1 1 0\n"
                                     "   vertex 0 0 0\n  endloop\n endfacet\n"
                                     " facet normal 0 0 1\n  outer loop\n"
                                     "   vertex 0 0 0\n   vertex 1 1 0\n"
                                     "   vertex 0 1 0\n  endloop\n endfacet\n"
                                     "endsolid two\n");
  MeshFileInfo info;
  auto m = ReadMeshFile(path, &info);
  ASSERT_TRUE(m.ok()) << m.status();
  ASSERT_EQ(m->positions.size(), 4u);
  EXPECT_EQ(m->positions[0], (std::array<double, 3>{1, 0, 0}));
  EXPECT_EQ(m->positions[1], (std::array<double, 3>{1, 1, 0}));
  EXPECT_EQ(m->positions[2], (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(m->positions[3], (std::array<double, 3>{0, 1, 0}));
  EXPECT_EQ(m->triangles, (std::vector<Tri>{{0, 1, 2}, {2, 1, 3}}));
  EXPECT_EQ(info.format, "stl");
  EXPECT_EQ(info.declared_faces, 2);
}

// A binary STL: 80-byte header, facet count, 50 bytes per facet.
std::string BinaryStl(const std::vector<std::array<float, 9>>& facets) {
  std::string bytes(80, ' ');
  const uint32_t n = static_cast<uint32_t>(facets.size());
  bytes.append(reinterpret_cast<const char*>(&n), 4);
  for (const auto& f : facets) {
    const float normal[3] = {0, 0, 1};
    bytes.append(reinterpret_cast<const char*>(normal), 12);
    bytes.append(reinterpret_cast<const char*>(f.data()), 36);
    bytes.append(2, '\0');
  }
  return bytes;
}

TEST(MeshFileReaderTest, BinaryStlIsToleranceWelded) {
  // The second facet repeats corner (1,1,0) with a float ulp of noise, as
  // CAD exporters do; the third has two identical corners (kept: intake
  // counts it).
  const float noisy = std::nextafter(1.0f, 2.0f);
  const std::string path =
      WriteFile("soup.stl", BinaryStl({{0, 0, 0, 1, 0, 0, 1, 1, 0},
                                       {0, 0, 0, noisy, 1, 0, 0, 1, 0},
                                       {0, 0, 0, 0, 0, 0, 0, 1, 0}}));
  MeshFileInfo info;
  auto m = ReadMeshFile(path, &info);
  ASSERT_TRUE(m.ok()) << m.status();
  EXPECT_EQ(info.reader_vertices, 5);  // The exact merge.
  EXPECT_EQ(info.welded_vertices, 1);
  EXPECT_TRUE(info.binary);
  ASSERT_EQ(m->positions.size(), 4u);
  EXPECT_EQ(m->positions[3], (std::array<double, 3>{0, 1, 0}));
  EXPECT_EQ(m->triangles, (std::vector<Tri>{{0, 1, 2}, {0, 2, 3}, {0, 0, 3}}));
  EXPECT_EQ(info.declared_faces, 3);
}

TEST(MeshFileReaderTest, MissingFileIsNotFound) {
  auto m = ReadMeshFile(::testing::TempDir() + "/no_such_mesh.obj");
  EXPECT_EQ(m.status().code(), absl::StatusCode::kNotFound);
  EXPECT_THAT(m.status().message(), HasSubstr("no_such_mesh.obj"));
}

TEST(MeshFileReaderTest, UnknownExtensionIsInvalid) {
  const std::string path = WriteFile("mesh.xyz", "1 2 3\n");
  auto m = ReadMeshFile(path);
  EXPECT_EQ(m.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(m.status().message(), HasSubstr("mesh.xyz"));
}

TEST(MeshFileReaderTest, FileWithoutFacesIsInvalid) {
  const std::string path = WriteFile("points.obj", "v 0 0 0\nv 1 0 0\n");
  auto m = ReadMeshFile(path);
  EXPECT_EQ(m.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(m.status().message(), HasSubstr("no faces"));
}

TEST(MeshFileReaderTest, IndexOutOfRangeNamesTheLine) {
  const std::string path =
      WriteFile("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 7\n");
  auto m = ReadMeshFile(path);
  ASSERT_EQ(m.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(m.status().message(),
              HasSubstr("bad.obj:5: vertex index 7 is out of range"));
}

TEST(MeshFileReaderTest, ConcurrentReadsGiveTheSameArrays) {
  const std::string obj = WriteFile("c.obj",
                                    "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n"
                                    "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n");
  const std::string off = WriteFile("c.off",
                                    "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n"
                                    "4 0 1 2 3\n");
  auto want_obj = ReadMeshFile(obj);
  auto want_off = ReadMeshFile(off);
  ASSERT_TRUE(want_obj.ok() && want_off.ok());
  std::vector<std::thread> threads;
  std::vector<int> mismatches(4, 0);
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 50; ++i) {
        auto got = ReadMeshFile((t + i) % 2 ? obj : off);
        const MeshArrays& want = (t + i) % 2 ? *want_obj : *want_off;
        if (!got.ok() || got->positions != want.positions ||
            got->triangles != want.triangles) {
          ++mismatches[t];
        }
      }
    });
  }
  for (auto& thread : threads) thread.join();
  EXPECT_EQ(mismatches, (std::vector<int>{0, 0, 0, 0}));
}

}  // namespace
}  // namespace ridgeline
