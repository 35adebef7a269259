#include "client/json_writer.h"

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <random>

#include "client/result_json.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"

namespace ridgeline {
namespace {

using ::testing::HasSubstr;

TEST(JsonWriterTest, EscapesStrings) {
  EXPECT_EQ(JsonQuote("a\"b\\c\n\t\x01 é"), "\"a\\\"b\\\\c\\n\\t\\u0001 é\"");
}

TEST(JsonWriterTest, DoublesRoundTripAndStayShort) {
  EXPECT_EQ(JsonNumber(0.1), "0.1");
  EXPECT_EQ(JsonNumber(40), "40");
  EXPECT_EQ(JsonNumber(1e-300), "1e-300");
  EXPECT_EQ(JsonNumber(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(JsonNumber(-std::numeric_limits<double>::infinity()), "null");
  std::mt19937_64 rng(7);
  for (int i = 0; i < 20000; ++i) {
    const uint64_t bits = rng();
    double x;
    std::memcpy(&x, &bits, sizeof(x));
    if (!std::isfinite(x)) continue;
    const std::string text = JsonNumber(x);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), x) << text;
  }
}

TEST(JsonWriterTest, NestsWithCommas) {
  JsonWriter w(0);
  w.BeginObject();
  w.Key("a");
  w.BeginArray();
  w.Int(1);
  w.Int(-2);
  w.EndArray();
  w.Key("b");
  w.BeginObject();
  w.EndObject();
  w.Key("c");
  w.BeginArray();
  w.BeginArray();
  w.Bool(true);
  w.Null();
  w.EndArray();
  w.EndArray();
  w.Key("d");
  w.String("x");
  w.EndObject();
  EXPECT_EQ(w.text(),
            "{\"a\":[1, -2],\"b\":{},\"c\":[[true, null]],\"d\":\"x\"}");
}

TEST(ResultJsonTest, WritesTheDocumentedKeys) {
  DetectionResult r;
  r.vertices = 8;
  r.faces = 12;
  r.edges.push_back({0, 1, 90});
  r.corners.push_back({0, 3, CornerKind::kJunction});
  FeatureCurve c;
  c.vertices = {0, 1};
  c.front_corner = 0;
  r.curves.push_back(c);
  r.timings.push_back({"intake", 0.25});
  const std::string json = DetectionResultToJson(r);
  for (const char* key :
       {"\"mesh\"", "\"vertices\": 8", "\"faces\": 12", "\"parameters\"",
        "\"face_angle_upper_deg\": 40", "\"feature_edges\"", "[0, 1]",
        "\"feature_edge_angles_deg\": [90]", "\"kind\": \"junction\"",
        "\"rank\": 3", "\"closed\": false", "\"front_corner\": 0",
        "\"back_corner\": null", "\"intake\"", "\"stats\"", "\"timings\""}) {
    EXPECT_THAT(json, HasSubstr(key));
  }
  ResultJsonOptions no_timings;
  no_timings.include_timings = false;
  EXPECT_THAT(DetectionResultToJson(r, no_timings),
              ::testing::Not(HasSubstr("timings")));
  EXPECT_EQ(DetectionResultToJson(r), json);
}

}  // namespace
}  // namespace ridgeline
