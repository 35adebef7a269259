// What detect writes, render --result reads back: the round trip through
// the JSON keeps everything a picture needs, and bad documents are named.
#include "client/result_json_reader.h"

#include <fstream>
#include <string>

#include "client/result_json.h"
#include "core/detect.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "tests/fixtures/analytic_fixtures.h"

namespace ridgeline {
namespace {

std::string Write(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(ResultJsonReaderTest, ReadsBackWhatDetectWrote) {
  const Fixture plate = PlateWithHole(16);
  absl::StatusOr<DetectionResult> r = DetectFeatures(plate.mesh, {});
  ASSERT_TRUE(r.ok()) << r.status();
  absl::StatusOr<DetectionResult> back =
      ReadResultJson(Write("plate.json", DetectionResultToJson(*r)));
  ASSERT_TRUE(back.ok()) << back.status();
  EXPECT_EQ(back->vertices, r->vertices);
  EXPECT_EQ(back->faces, r->faces);
  ASSERT_EQ(back->edges.size(), r->edges.size());
  for (size_t i = 0; i < r->edges.size(); ++i) {
    EXPECT_EQ(back->edges[i].v0, r->edges[i].v0);
    EXPECT_EQ(back->edges[i].v1, r->edges[i].v1);
    EXPECT_EQ(back->edges[i].face_angle_deg, r->edges[i].face_angle_deg);
  }
  EXPECT_EQ(back->feature_edge_curves, r->feature_edge_curves);
  ASSERT_EQ(back->corners.size(), r->corners.size());
  for (size_t i = 0; i < r->corners.size(); ++i) {
    EXPECT_EQ(back->corners[i].vertex, r->corners[i].vertex);
    EXPECT_EQ(back->corners[i].kind, r->corners[i].kind);
  }
  ASSERT_EQ(back->curves.size(), r->curves.size());
  EXPECT_EQ(back->curves[0].vertices, r->curves[0].vertices);
  EXPECT_EQ(back->patches.face_patch, r->patches.face_patch);
  ASSERT_EQ(back->patches.patches.size(), 7u);
  EXPECT_EQ(back->patches.patches[3].area, r->patches.patches[3].area);
}

TEST(ResultJsonReaderTest, NamesWhatIsWrong) {
  EXPECT_EQ(ReadResultJson(testing::TempDir() + "/none.json").status().code(),
            absl::StatusCode::kNotFound);
  absl::StatusOr<DetectionResult> garbage =
      ReadResultJson(Write("g.json", "{\"mesh\": 3"));
  EXPECT_EQ(garbage.status().code(), absl::StatusCode::kInvalidArgument);
  EXPECT_THAT(std::string(garbage.status().message()),
              ::testing::HasSubstr("not a Ridgeline result"));
  const std::string out_of_range =
      "{\"mesh\": {\"vertices\": 2, \"faces\": 0}, \"feature_edges\": [[0, 5]],"
      " \"feature_edge_angles_deg\": [90], \"feature_vertices\": [], "
      "\"curves\": []}";
  absl::StatusOr<DetectionResult> bad =
      ReadResultJson(Write("b.json", out_of_range));
  EXPECT_THAT(std::string(bad.status().message()),
              ::testing::HasSubstr("out of range"));
}

}  // namespace
}  // namespace ridgeline
