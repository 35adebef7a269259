// Every kind of malformed mesh file gets InvalidArgument naming the file,
// the line (text) or byte offset (binary) and the problem.

#include <sys/stat.h>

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

using ::testing::HasSubstr;

std::string WriteFile(const std::string& name, const std::string& bytes) {
  const std::string path = ::testing::TempDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << bytes;
  return path;
}

struct Case {
  const char* file;
  std::string bytes;
  const char* message;  // After "PATH".
};

std::string BinaryStlHeader(uint32_t facets) {
  std::string bytes(80, ' ');
  bytes.append(reinterpret_cast<const char*>(&facets), 4);
  return bytes;
}

std::string BinaryStlFacet(const float xyz[9]) {
  std::string bytes(12, '\0');
  bytes.append(reinterpret_cast<const char*>(xyz), 36);
  bytes.append(2, '\0');
  return bytes;
}

std::vector<Case> Cases() {
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  const std::string ply_head =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
      "property float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n";
  const float nan_corner[9] = {0, 0, 0, 1, 0, 0, 0, std::nanf(""), 0};
  return {
      {"nan.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n",
       ":2: 'nan' is not a finite number (x coordinate)"},
      {"inf.obj", "v 0 0 0\nv 1 inf 0\nv 0 1 0\nf 1 2 3\n",
       ":2: 'inf' is not a finite number (y coordinate)"},
      {"word.obj", "v 0 0 0\nv 1 0 0\nv 0 1 abc\nf 1 2 3\n",
       ":3: 'abc' is not a number (z coordinate)"},
      {"overflow.obj", "v 0 0 0\nv 1e999 0 0\nv 0 1 0\nf 1 2 3\n",
       ":2: '1e999' is not a finite number"},
      {"short_vertex.obj", "v 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n",
       ":1: missing z coordinate"},
      {"range.obj", tri + "f 1 2 4\n",
       ":4: vertex index 4 is out of range (the file has 3"},
      {"zero.obj", tri + "f 0 1 2\n",
       ":4: vertex index 0 (OBJ indices start at 1)"},
      {"relative.obj", tri + "f -1 -2 -4\n",
       ":4: relative vertex index -4 reaches before the first vertex"},
      {"two.obj", tri + "\n# c\nf 1 2\n",
       ":6: a face needs at least 3 vertices, this one has 2"},
      {"index_word.obj", tri + "f 1 x 3\n", ":4: 'x' is not an integer"},
      {"binary.obj", tri + std::string("f 1 2 3\n\0\x01", 10),
       ": byte 32 is a NUL byte"},
      {"empty.obj", "", ": empty file"},
      {"no_faces.obj", tri, ": no faces"},
      {"cut.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 1 2\n",
       ":7: file ends after 1 of the 2 faces the header declares"},
      {"cut_vertices.off",
       "OFF\n4 1 0\n0.0000 0.0000 0.0000\n1.0000 0.0000 0.0000\n",
       ":4: file ends after 2 of the 4 vertices the header declares"},
      {"huge.off", "OFF\n2000000000 1 0\n0 0 0\n",
       ":2: the header declares 2000000000 vertices and 1 faces, more than a "
       "file of"},
      {"extra.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n",
       ":7: data after the 1 faces the header declares"},
      {"negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n",
       ":6: vertex index -1 is out of range"},
      {"nan.off", "OFF\n3 1 0\n0 0 0\n1 NaN 0\n0 1 0\n3 0 1 2\n",
       ":4: 'NaN' is not a finite number (y coordinate)"},
      {"not.off", "PLY\n3 1 0\n", ":1: 'PLY' is not an OFF header"},
      {"cut.ply", ply_head + "0 0 0\n1 0 0\n",
       ": the header declares more elements than the"},
      {"cut_face.ply",
       ply_head + "0.0 0.0 0.0\n1.0 0.0 0.0\n0.0 1.0 0.0\n3 0 1\n",
       ":13: missing vertex index"},
      {"range.ply", ply_head + "0 0 0\n1 0 0\n0 1 0\n3 0 1 9\n",
       ":13: vertex index 9 is out of range (the file has 3 vertices)"},
      {"nan.ply", ply_head + "0 0 0\n1 0 0\nnan 1 0\n3 0 1 2\n",
       ":12: 'nan' is not a finite number (x)"},
      {"no_header.ply", "0 0 0\n", ":1: not a PLY file"},
      {"cut_header.ply", "ply\nformat ascii 1.0\nelement vertex 3\n",
       ":3: file ends inside the header"},
      {"cut.stl",
       "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n",
       ":5: file ends inside a facet (truncated)"},
      {"four.stl",
       "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
       "vertex 0 1 0\nvertex 1 1 0\nendloop\nendfacet\nendsolid a\n",
       ":7: a facet with more than 3 vertices"},
      {"nan.stl",
       "solid a\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 nan\n"
       "vertex 0 1 0\nendloop\nendfacet\nendsolid a\n",
       ":5: 'nan' is not a finite number (z coordinate)"},
      {"cut_binary.stl", BinaryStlHeader(3) + std::string(60, '\0'),
       ": byte 80: binary STL declares 3 facets, which take 234 bytes, but the "
       "file has 144"},
      {"nan_binary.stl", BinaryStlHeader(1) + BinaryStlFacet(nan_corner),
       ": byte 120: facet 0 corner 2 has a non-finite coordinate"},
      {"tiny.stl", "abc",
       ": 3 bytes: too short for binary STL and not ASCII STL"},
  };
}

TEST(MeshFileMalformedTest, EveryCaseNamesFileLineAndProblem) {
  for (const Case& c : Cases()) {
    const std::string path = WriteFile(c.file, c.bytes);
    // Nothing but the status speaks: no reader prints to stderr.
    ::testing::internal::CaptureStderr();
    auto m = ReadMeshFile(path);
    EXPECT_EQ(::testing::internal::GetCapturedStderr(), "") << c.file;
    ASSERT_FALSE(m.ok()) << c.file;
    EXPECT_EQ(m.status().code(), absl::StatusCode::kInvalidArgument) << c.file;
    EXPECT_THAT(std::string(m.status().message()), HasSubstr(path + c.message))
        << c.file;
  }
}

TEST(MeshFileMalformedTest, DirectoryIsNamed) {
  const std::string dir = ::testing::TempDir() + "/a_directory.obj";
  mkdir(dir.c_str(), 0755);
  auto m = ReadMeshFile(dir);
  EXPECT_EQ(m.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(m.status().message()),
              HasSubstr(dir + ": is a directory"));
}

TEST(MeshFileMalformedTest, BinaryPlyTruncatedNamesTheByte) {
  std::string bytes =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float "
      "x\n"
      "property float y\nproperty float z\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n";
  const size_t body = bytes.size();
  const float xyz[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  bytes.append(reinterpret_cast<const char*>(xyz), sizeof xyz);
  bytes.push_back(4);  // A quad, whose fourth index is missing.
  const int32_t corners[3] = {0, 1, 2};
  bytes.append(reinterpret_cast<const char*>(corners), sizeof corners);
  const std::string path = WriteFile("cut_binary.ply", bytes);
  auto m = ReadMeshFile(path);
  ASSERT_FALSE(m.ok());
  EXPECT_THAT(std::string(m.status().message()),
              HasSubstr(path + ": byte " + std::to_string(body + 36 + 1 + 12) +
                        ": file ends inside 'face' record 0 of 1"));
}

// A text file whose header promises far more than it holds fails at once,
// without reserving for the promise (the old reader took 20 s and 1.5 GB).
TEST(MeshFileMalformedTest, ImplausibleCountsAllocateNothing) {
  std::string off = "OFF\n400000000 800000000 0\n";
  for (int i = 0; i < 1000; ++i) off += "0 0 0\n";
  const std::string path = WriteFile("promise.off", off);
  auto m = ReadMeshFile(path);
  ASSERT_FALSE(m.ok());
  EXPECT_THAT(std::string(m.status().message()),
              HasSubstr("more than a file of 6026 bytes"));
}

}  // namespace
}  // namespace ridgeline
