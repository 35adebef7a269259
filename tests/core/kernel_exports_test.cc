// Ridgeline on meshes tessellated by a real CAD kernel: the parts of
// tests/data/kernel_exports, built with FreeCAD (OpenCASCADE) and exported
// as STL by its standard mesher (BRepMesh) at three settings, each with the
// exact B-rep truth (tests/data/kernel_exports/make_kernel_exports.py says
// how). Unlike the CAD-export fixtures, no code of ours made these meshes.
// The test needs no FreeCAD: it reads the committed files.

#include <array>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "absl/status/statusor.h"
#include "core/detect.h"
#include "core/detect_options.h"
#include "core/mesh_file_reader.h"
#include "gtest/gtest.h"
#include "tests/fixtures/face_angles.h"
#include "tests/fixtures/feature_score.h"
#include "tests/fixtures/feature_truth.h"

namespace ridgeline {
namespace {

const std::string kDir =
    std::string(RIDGELINE_TEST_DATA_DIR) + "/kernel_exports";

const char* const kParts[] = {"chamfer45_block", "chamfer30_60_block",
                              "fillet_block",    "rounded_chamfer_block",
                              "plate_holes",     "countersunk_plate",
                              "boss_plate",      "keyed_shaft",
                              "hex_nut",         "flange",
                              "bracket",         "stepped_shaft",
                              "pocket_block"};
const char* const kSettings[] = {"fine", "typical", "coarse"};

using Point = std::array<double, 3>;

// The truth file's coordinates are the STL's float32 values; read as float
// they are bit-identical to the mesh reader's positions.
absl::StatusOr<FeatureTruth> ReadTruth(const std::string& path,
                                       const MeshArrays& mesh) {
  std::map<Point, uint32_t> id_of;
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    id_of.emplace(mesh.positions[i], static_cast<uint32_t>(i));
  std::ifstream in(path);
  if (!in) return absl::NotFoundError(path);
  FeatureTruth truth;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    std::string tag;
    std::array<float, 6> c{};
    row >> tag;
    for (float& x : c) row >> x;
    if (!row) return absl::DataLossError(path + ": bad line: " + line);
    const auto a = id_of.find({c[0], c[1], c[2]});
    const auto b = id_of.find({c[3], c[4], c[5]});
    if (a == id_of.end() || b == id_of.end())
      return absl::DataLossError(path + ": no such vertex: " + line);
    (tag == "s" ? truth.edges : truth.ignored)
        .insert(MakePair(a->second, b->second));
  }
  return truth;
}

struct MeshFigures {
  std::string name;
  EdgeScore score;         // Ridgeline, default options.
  EdgeScore threshold_40;  // A plain 40-degree dihedral threshold.
};

std::vector<MeshFigures> ScoreAll() {
  std::vector<MeshFigures> out;
  for (const char* part : kParts) {
    for (const char* setting : kSettings) {
      const std::string stem = kDir + "/" + part + "_" + setting;
      auto mesh = ReadMeshFile(stem + ".stl");
      EXPECT_TRUE(mesh.ok()) << mesh.status();
      if (!mesh.ok()) continue;
      auto truth = ReadTruth(stem + ".truth", *mesh);
      EXPECT_TRUE(truth.ok()) << truth.status();
      auto result = DetectFeatures(*mesh, DetectOptions{});
      EXPECT_TRUE(result.ok()) << result.status();
      if (!truth.ok() || !result.ok()) continue;
      EXPECT_FALSE(truth->edges.empty()) << stem;
      out.push_back(
          {std::string(part) + "_" + setting,
           ScoreDetection(*truth, *result).edges,
           ScoreEdges(*truth, ThresholdEdges(EdgeFaceAngles(*mesh), 40))});
    }
  }
  return out;
}

TEST(KernelExportsTest, PooledEdgeF1HoldsItsRatchet) {
  const std::vector<MeshFigures> figures = ScoreAll();
  ASSERT_EQ(figures.size(), std::size(kParts) * std::size(kSettings));
  EdgeScore pooled, pooled_40;
  double worst_f1 = 1;
  for (const MeshFigures& m : figures) {
    std::printf("%-30s P %.3f R %.3f F1 %.3f   40 deg: F1 %.3f\n",
                m.name.c_str(), m.score.Precision(), m.score.Recall(),
                m.score.F1(), m.threshold_40.F1());
    pooled += m.score;
    pooled_40 += m.threshold_40;
    worst_f1 = std::min(worst_f1, m.score.F1());
  }
  std::printf(
      "pooled P %.4f R %.4f F1 %.4f, worst mesh F1 %.3f; 40 deg: F1 %.4f\n",
      pooled.Precision(), pooled.Recall(), pooled.F1(), worst_f1,
      pooled_40.F1());
  // The 40-degree threshold scores the same meshes, so this fails if the
  // files or their reading change.
  EXPECT_NEAR(pooled_40.F1(), 0.9863, 5e-5);
  // Ratchets: what the detector reaches today (0.9974; worst mesh
  // hex_nut_coarse, 0.860), above the 40-degree threshold's 0.9863. Lost
  // today: hex_nut_coarse's two 30-degree chamfer circles (19-27 degrees in
  // the mesh) and 7 edges of one 45-degree chamfer circle on flange_typical
  // (39-40 degrees), both crisp but grown one edge at a time (the growing's
  // ratio test loses to the cone's or chamfer's facet edges) and dropped
  // as short-false.
  EXPECT_GE(pooled.F1(), 0.9973);
  EXPECT_GE(worst_f1, 0.859);
}

}  // namespace
}  // namespace ridgeline
