#include "proto/draco_codec.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "draco/compression/encode.h"
#include "draco/core/encoder_buffer.h"
#include "draco/mesh/mesh.h"
#include "draco/point_cloud/point_cloud.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proto/draco_header.h"
#include "tests/proto/draco_bombs.h"

namespace ridgeline {
namespace {

using ::testing::HasSubstr;

// A w x h grid of unit squares, two triangles each, with a wavy height so
// positions are not round numbers (lossless means bit-exact).
MeshArrays Grid(int w, int h) {
  MeshArrays m;
  for (int y = 0; y <= h; ++y) {
    for (int x = 0; x <= w; ++x) {
      m.positions.push_back(
          {x * 0.1 + 1e-9 * y, y * 0.1, std::sin(x * 0.7) * std::cos(y * 0.3)});
    }
  }
  auto id = [w](int x, int y) {
    return static_cast<uint32_t>(y * (w + 1) + x);
  };
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      m.triangles.push_back({id(x, y), id(x + 1, y), id(x + 1, y + 1)});
      m.triangles.push_back({id(x, y), id(x + 1, y + 1), id(x, y + 1)});
    }
  }
  return m;
}

// Faces as an order-free multiset, each rotated to start at its smallest id
// (orientation kept).
std::vector<std::array<uint32_t, 3>> CanonicalFaces(const MeshArrays& m) {
  std::vector<std::array<uint32_t, 3>> faces = m.triangles;
  for (auto& f : faces) {
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

std::string EncodeOrDie(const MeshArrays& m, const DracoEncodeOptions& o) {
  absl::StatusOr<std::string> buffer = EncodeDracoMesh(m, o);
  EXPECT_TRUE(buffer.ok()) << buffer.status();
  return buffer.ok() ? *buffer : std::string();
}

class LosslessRoundTripTest : public ::testing::TestWithParam<DracoMethod> {};

TEST_P(LosslessRoundTripTest, KeepsIdsAndExactPositions) {
  MeshArrays in = Grid(12, 9);
  // An unreferenced vertex in the middle of the numbering.
  in.positions.insert(in.positions.begin() + 5, {7.25, -3.5, 1e-300});
  for (auto& f : in.triangles) {
    for (uint32_t& v : f) v += v >= 5 ? 1 : 0;
  }
  DracoEncodeOptions options;
  options.method = GetParam();
  absl::StatusOr<MeshArrays> out = DecodeDracoMesh(EncodeOrDie(in, options));
  ASSERT_TRUE(out.ok()) << out.status();
  ASSERT_EQ(out->positions.size(), in.positions.size());
  for (size_t i = 0; i < in.positions.size(); ++i) {
    EXPECT_EQ(out->positions[i], in.positions[i]) << "vertex " << i;
  }
  // Face order and corner rotation too: the core's tie-breaks see them.
  EXPECT_EQ(out->triangles, in.triangles);
}

TEST_P(LosslessRoundTripTest, KeepsDegenerateAndDuplicateFaces) {
  MeshArrays in = Grid(4, 4);
  in.triangles.insert(in.triangles.begin() + 3, {2, 2, 7});  // Repeated index.
  in.triangles.push_back(in.triangles[10]);                  // Duplicate.
  in.triangles.push_back({in.triangles[11][0], in.triangles[11][2],
                          in.triangles[11][1]});  // Flipped copy.
  DracoEncodeOptions options;
  options.method = GetParam();
  absl::StatusOr<MeshArrays> out = DecodeDracoMesh(EncodeOrDie(in, options));
  ASSERT_TRUE(out.ok()) << out.status();
  EXPECT_EQ(out->triangles, in.triangles);
  EXPECT_EQ(out->positions, in.positions);
}

TEST_P(LosslessRoundTripTest, KeepsManyUnreferencedVertices) {
  // Far more points than 3 x faces: most vertices are in no face.
  MeshArrays in = Grid(2, 2);
  for (int i = 0; i < 100; ++i) in.positions.push_back({1.0 * i, 2.0, 3.0});
  DracoEncodeOptions options;
  options.method = GetParam();
  absl::StatusOr<MeshArrays> out = DecodeDracoMesh(EncodeOrDie(in, options));
  ASSERT_TRUE(out.ok()) << out.status();
  EXPECT_EQ(out->positions, in.positions);
  EXPECT_EQ(out->triangles, in.triangles);
}

INSTANTIATE_TEST_SUITE_P(Methods, LosslessRoundTripTest,
                         ::testing::Values(DracoMethod::kEdgebreaker,
                                           DracoMethod::kSequential));

TEST(DracoCodecTest, QuantizedKeepsIdsWithinTheQuantum) {
  const MeshArrays in = Grid(20, 20);
  for (DracoMethod method :
       {DracoMethod::kEdgebreaker, DracoMethod::kSequential}) {
    DracoEncodeOptions options;
    options.method = method;
    options.quantization_bits = 14;
    const std::string buffer = EncodeOrDie(in, options);
    absl::StatusOr<MeshArrays> out = DecodeDracoMesh(buffer);
    ASSERT_TRUE(out.ok()) << out.status();
    ASSERT_EQ(out->positions.size(), in.positions.size());
    // The grid spans 2 units: one quantum is 2 / 2^14.
    for (size_t i = 0; i < in.positions.size(); ++i) {
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(out->positions[i][k], in.positions[i][k], 2.0 / 16384);
      }
    }
    EXPECT_EQ(out->triangles, in.triangles);
    DracoEncodeOptions lossless;
    lossless.method = method;
    EXPECT_LT(buffer.size(), EncodeOrDie(in, lossless).size());
  }
}

TEST(DracoCodecTest, RejectsBadEncodeInput) {
  MeshArrays m = Grid(2, 2);
  m.triangles[3][1] = 99;
  EXPECT_THAT(EncodeDracoMesh(m, {}).status().message(), HasSubstr("face 3"));
  EXPECT_EQ(EncodeDracoMesh(MeshArrays{}, {}).status().code(),
            absl::StatusCode::kInvalidArgument);
  DracoEncodeOptions options;
  options.quantization_bits = 31;
  EXPECT_EQ(EncodeDracoMesh(Grid(2, 2), options).status().code(),
            absl::StatusCode::kInvalidArgument);
}

// A mesh as Draco's own loaders build it: a per-corner attribute (texture
// coordinates here) splits vertices into several points along seams.
std::unique_ptr<draco::Mesh> SeamedGrid(const MeshArrays& grid, bool with_ids,
                                        int32_t declared_vertices = -1) {
  auto owned = std::make_unique<draco::Mesh>();
  draco::Mesh& mesh = *owned;
  const uint32_t corners = 3 * grid.triangles.size();
  mesh.set_num_points(corners);
  draco::GeometryAttribute pos;
  pos.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT64,
           false, sizeof(double) * 3, 0);
  const int pos_id = mesh.AddAttribute(pos, false, grid.positions.size());
  draco::GeometryAttribute uv;
  uv.Init(draco::GeometryAttribute::TEX_COORD, nullptr, 2, draco::DT_FLOAT32,
          false, sizeof(float) * 2, 0);
  const int uv_id = mesh.AddAttribute(uv, true, corners);
  for (uint32_t v = 0; v < grid.positions.size(); ++v) {
    mesh.attribute(pos_id)->SetAttributeValue(draco::AttributeValueIndex(v),
                                              grid.positions[v].data());
  }
  int id_id = -1;
  if (with_ids) {
    draco::GeometryAttribute ids;
    ids.Init(draco::GeometryAttribute::GENERIC, nullptr, 1, draco::DT_UINT32,
             false, sizeof(uint32_t), 0);
    id_id = mesh.AddAttribute(ids, false, grid.positions.size());
    for (uint32_t v = 0; v < grid.positions.size(); ++v) {
      mesh.attribute(id_id)->SetAttributeValue(draco::AttributeValueIndex(v),
                                               &v);
    }
    auto metadata = std::make_unique<draco::AttributeMetadata>();
    metadata->AddEntryString("name", "ridgeline_vertex_id");
    mesh.AddAttributeMetadata(id_id, std::move(metadata));
    mesh.metadata()->AddEntryInt(
        "ridgeline_vertex_count",
        declared_vertices >= 0 ? declared_vertices
                               : static_cast<int32_t>(grid.positions.size()));
  }
  for (uint32_t f = 0; f < grid.triangles.size(); ++f) {
    draco::Mesh::Face face;
    for (int c = 0; c < 3; ++c) {
      const draco::PointIndex p(3 * f + c);
      face[c] = p;
      mesh.attribute(pos_id)->SetPointMapEntry(
          p, draco::AttributeValueIndex(grid.triangles[f][c]));
      if (with_ids) {
        mesh.attribute(id_id)->SetPointMapEntry(
            p, draco::AttributeValueIndex(grid.triangles[f][c]));
      }
      const std::array<float, 2> coord = {static_cast<float>(f),
                                          static_cast<float>(c)};
      mesh.attribute(uv_id)->SetAttributeValue(
          draco::AttributeValueIndex(3 * f + c), coord.data());
    }
    mesh.AddFace(face);
  }
  return owned;
}

std::string EncodeDracoObject(const draco::Mesh& mesh, int method) {
  draco::Encoder encoder;
  encoder.SetEncodingMethod(method);
  encoder.SetAttributeQuantization(draco::GeometryAttribute::TEX_COORD, 10);
  draco::EncoderBuffer buffer;
  EXPECT_TRUE(encoder.EncodeMeshToBuffer(mesh, &buffer).ok());
  return std::string(buffer.data(), buffer.size());
}

TEST(DracoCodecTest, WeldsSeamDuplicatedPoints) {
  const MeshArrays grid = Grid(6, 5);
  for (bool with_ids : {true, false}) {
    for (int method :
         {draco::MESH_EDGEBREAKER_ENCODING, draco::MESH_SEQUENTIAL_ENCODING}) {
      absl::StatusOr<MeshArrays> out = DecodeDracoMesh(
          EncodeDracoObject(*SeamedGrid(grid, with_ids), method));
      ASSERT_TRUE(out.ok()) << out.status();
      EXPECT_EQ(out->positions.size(), grid.positions.size())
          << "ids " << with_ids << " method " << method;
      EXPECT_EQ(out->triangles.size(), grid.triangles.size());
      if (with_ids) {
        EXPECT_EQ(CanonicalFaces(*out), CanonicalFaces(grid));
      }
    }
  }
}

TEST(DracoCodecTest, AnAbsurdVertexCountIsRejectedNotAllocated) {
  const MeshArrays grid = Grid(3, 3);
  const absl::Status status =
      DecodeDracoMesh(EncodeDracoObject(*SeamedGrid(grid, true, 1 << 30),
                                        draco::MESH_SEQUENTIAL_ENCODING))
          .status();
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("declares"));
}

TEST(DracoCodecTest, RejectsAPointCloud) {
  draco::PointCloud cloud;
  cloud.set_num_points(3);
  draco::GeometryAttribute pos;
  pos.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32,
           false, sizeof(float) * 3, 0);
  const int id = cloud.AddAttribute(pos, true, 3);
  for (uint32_t i = 0; i < 3; ++i) {
    const std::array<float, 3> p = {1.0f * i, 2.0f, 3.0f};
    cloud.attribute(id)->SetAttributeValue(draco::AttributeValueIndex(i),
                                           p.data());
  }
  draco::Encoder encoder;
  draco::EncoderBuffer buffer;
  ASSERT_TRUE(encoder.EncodePointCloudToBuffer(cloud, &buffer).ok());
  const absl::Status status =
      DecodeDracoMesh(std::string(buffer.data(), buffer.size())).status();
  EXPECT_EQ(status.code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(status.message(), HasSubstr("point cloud"));
}

// Whatever Draco makes of a damaged buffer, what comes out is either an error
// or arrays whose every index is in range.
void ExpectSafe(const std::string& bytes) {
  absl::StatusOr<MeshArrays> out = DecodeDracoMesh(bytes);
  if (!out.ok()) {
    EXPECT_EQ(out.status().code(), absl::StatusCode::kInvalidArgument);
    return;
  }
  for (const auto& f : out->triangles) {
    for (uint32_t v : f) ASSERT_LT(v, out->positions.size());
  }
}

TEST(DracoCodecTest, SurvivesRandomTruncatedAndCorruptedBuffers) {
  std::mt19937 rng(42);
  for (int i = 0; i < 200; ++i) {
    std::string junk(1 + rng() % 2000, '\0');
    for (char& c : junk) c = static_cast<char>(rng());
    ExpectSafe(junk);
    ExpectSafe("DRACO" + junk);
  }
  EXPECT_FALSE(DecodeDracoMesh("").ok());
  for (DracoMethod method :
       {DracoMethod::kEdgebreaker, DracoMethod::kSequential}) {
    DracoEncodeOptions options;
    options.method = method;
    const std::string good = EncodeOrDie(Grid(8, 8), options);
    for (size_t n = 0; n < good.size(); n += 1 + n / 16) {
      ExpectSafe(good.substr(0, n));
    }
    for (int i = 0; i < 400; ++i) {
      std::string bad = good;
      for (int k = 0; k < 1 + i % 4; ++k) {
        bad[rng() % bad.size()] ^= static_cast<char>(1 + rng() % 255);
      }
      ExpectSafe(bad);
    }
  }
}

TEST(DracoCodecTest, AcceptsAMeshFromDebiansDracoEncoder) {
  const MeshArrays grid = Grid(5, 4);
  const std::string dir = ::testing::TempDir();
  const std::string obj = dir + "/ridgeline_codec_grid.obj";
  const std::string drc = dir + "/ridgeline_codec_grid.drc";
  {
    std::ofstream out(obj);
    out.precision(17);
    for (const auto& p : grid.positions) {
      out << "v " << p[0] << " " << p[1] << " " << p[2] << "\n";
    }
    for (const auto& f : grid.triangles) {
      out << "f " << f[0] + 1 << " " << f[1] + 1 << " " << f[2] + 1 << "\n";
    }
  }
  const std::string command =
      "draco_encoder -i " + obj + " -o " + drc + " -qp 16 > /dev/null 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream in(drc, std::ios::binary);
  std::stringstream bytes;
  bytes << in.rdbuf();
  absl::StatusOr<MeshArrays> out = DecodeDracoMesh(bytes.str());
  ASSERT_TRUE(out.ok()) << out.status();
  EXPECT_EQ(out->positions.size(), grid.positions.size());
  EXPECT_EQ(out->triangles.size(), grid.triangles.size());
  std::remove(obj.c_str());
  std::remove(drc.c_str());
}

TEST(DracoHeaderTest, ReadsTheCountsOfRealBuffers) {
  const MeshArrays in = Grid(20, 20);
  for (DracoMethod method :
       {DracoMethod::kEdgebreaker, DracoMethod::kSequential}) {
    DracoEncodeOptions options;
    options.method = method;
    absl::StatusOr<DracoDeclaredCounts> counts =
        ReadDracoDeclaredCounts(EncodeOrDie(in, options));
    ASSERT_TRUE(counts.ok()) << counts.status();
    EXPECT_EQ(counts->faces, in.triangles.size());
    EXPECT_GE(counts->points, in.positions.size());
  }
}

TEST(DracoHeaderTest, RefusesCountsNoBufferOfItsSizeCanHold) {
  for (const std::string& bomb :
       {EdgebreakerBomb(40'000'000), SequentialBomb(0x7fffffff),
        EdgebreakerBomb(0x55555555)}) {
    const absl::Status s = DecodeDracoMesh(bomb).status();
    EXPECT_EQ(s.code(), absl::StatusCode::kInvalidArgument);
    EXPECT_THAT(s.message(), HasSubstr("bytes can encode"));
  }
  // Plausible counts, missing data: Draco's own error, no allocation to
  // speak of.
  EXPECT_EQ(DecodeDracoMesh(EdgebreakerBomb(1000)).status().code(),
            absl::StatusCode::kInvalidArgument);
}

TEST(DracoHeaderTest, NamesTruncationAndForeignData) {
  const std::string header = DracoMeshHeader(1);
  EXPECT_THAT(ReadDracoDeclaredCounts(header).status().message(),
              HasSubstr("truncated"));
  EXPECT_THAT(ReadDracoDeclaredCounts("PLY\n").status().message(),
              HasSubstr("not a Draco buffer"));
  std::string unknown = DracoMeshHeader(7);
  unknown.append(8, '\0');
  EXPECT_THAT(ReadDracoDeclaredCounts(unknown).status().message(),
              HasSubstr("unknown connectivity coding 7"));
}

}  // namespace
}  // namespace ridgeline
