// Everything a client can send wrong gets its exact status code, while a
// concurrent good request keeps succeeding and the server stays up.
#include <algorithm>
#include <atomic>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_split.h"
#include "client/feature_client.h"
#include "draco/compression/encode.h"
#include "draco/core/encoder_buffer.h"
#include "draco/point_cloud/point_cloud.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proto/draco_codec.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/server/raw_detect.h"
#include "tests/server/server_process.h"

namespace ridgeline {
namespace {

using ::testing::HasSubstr;

constexpr int64_t kMaxUploadBytes = 4 << 20;

std::string Encode(const MeshArrays& mesh) {
  DracoEncodeOptions options;
  options.method = DracoMethod::kSequential;
  absl::StatusOr<std::string> encoded = EncodeDracoMesh(mesh, options);
  EXPECT_TRUE(encoded.ok()) << encoded.status();
  return encoded.ok() ? *encoded : std::string();
}

std::string PointCloudBuffer() {
  draco::PointCloud cloud;
  cloud.set_num_points(4);
  draco::GeometryAttribute pos;
  pos.Init(draco::GeometryAttribute::POSITION, nullptr, 3, draco::DT_FLOAT32,
           false, sizeof(float) * 3, 0);
  const int id = cloud.AddAttribute(pos, true, 4);
  for (uint32_t i = 0; i < 4; ++i) {
    const float p[3] = {1.0f * i, 0.5f * i, 2.0f};
    cloud.attribute(id)->SetAttributeValue(draco::AttributeValueIndex(i), p);
  }
  draco::Encoder encoder;
  draco::EncoderBuffer buffer;
  EXPECT_TRUE(encoder.EncodePointCloudToBuffer(cloud, &buffer).ok());
  return std::string(buffer.data(), buffer.size());
}

struct BadCase {
  std::string name;
  std::vector<v1::DetectRequest> requests;
  grpc::StatusCode code;
  std::string message_part;  // The status message must name the problem.
};

TEST(ServiceErrorsTest, EachBadInputGetsItsCodeWhileAGoodRequestSucceeds) {
  const Fixture good_fixture = BoxWithCylinder(64);
  const std::string good = Encode(good_fixture.mesh);
  const std::string small = Encode(Cube(2).mesh);
  const int64_t max_vertices =
      static_cast<int64_t>(good_fixture.mesh.positions.size()) + 10;
  const MeshArrays too_big = Sphere(160).mesh;
  ASSERT_GT(static_cast<int64_t>(too_big.positions.size()), max_vertices);

  absl::StatusOr<ServerProcess> server = ServerProcess::Start(
      {"--workers=2", "--queue_length=16",
       "--max_upload_bytes=" + std::to_string(kMaxUploadBytes),
       "--max_vertices=" + std::to_string(max_vertices)});
  ASSERT_TRUE(server.ok()) << server.status();
  auto channel = PlainChannel(server->target());

  // The good requests run all along, on their own connection.
  std::atomic<bool> stop{false};
  std::atomic<int> good_ok{0};
  std::atomic<int> good_failed{0};
  std::thread good_traffic([&] {
    ConnectionOptions connection;
    connection.target = server->target();
    auto client = FeatureClient::Connect(connection);
    if (!client.ok()) return;
    do {
      DetectCall call;
      call.deadline = absl::Seconds(30);
      absl::StatusOr<DetectionResult> r = (*client)->Detect(good, call);
      (r.ok() && !r->edges.empty() ? good_ok : good_failed)++;
    } while (!stop.load());
  });

  std::vector<BadCase> cases;
  {
    std::string junk(5000, '\0');
    std::mt19937 rng(3);
    for (char& c : junk) c = static_cast<char>(rng());
    cases.push_back({"random bytes", Requests(junk),
                     grpc::StatusCode::INVALID_ARGUMENT, "Draco"});
  }
  cases.push_back({"truncated Draco buffer",
                   Requests(good.substr(0, good.size() / 2)),
                   grpc::StatusCode::INVALID_ARGUMENT, "Draco"});
  {
    std::vector<v1::DetectRequest> r = Requests(good);
    r.pop_back();
    cases.push_back({"upload short of total_bytes", r,
                     grpc::StatusCode::INVALID_ARGUMENT, "truncated upload"});
  }
  cases.push_back({"point cloud", Requests(PointCloudBuffer()),
                   grpc::StatusCode::INVALID_ARGUMENT, "point cloud"});
  {
    std::vector<v1::DetectRequest> r = Requests(small);
    r.erase(r.begin());
    cases.push_back({"header missing", r, grpc::StatusCode::INVALID_ARGUMENT,
                     "first message must be a header"});
  }
  cases.push_back({"empty stream",
                   {},
                   grpc::StatusCode::INVALID_ARGUMENT,
                   "without a header"});
  {
    std::vector<v1::DetectRequest> r = Requests(small);
    r.emplace_back().set_chunk("more");
    cases.push_back({"chunks past the declared size", r,
                     grpc::StatusCode::INVALID_ARGUMENT, "exceed"});
  }
  {
    std::vector<v1::DetectRequest> r = {Header(small)};
    r[0].mutable_header()->set_total_bytes(kMaxUploadBytes + 1);
    cases.push_back({"oversize upload", r, grpc::StatusCode::RESOURCE_EXHAUSTED,
                     "--max_upload_bytes"});
  }
  cases.push_back({"too many vertices", Requests(Encode(too_big)),
                   grpc::StatusCode::RESOURCE_EXHAUSTED, "--max_vertices"});
  {
    MeshArrays nan_mesh = Cube(2).mesh;
    nan_mesh.positions[5][1] = std::numeric_limits<double>::quiet_NaN();
    cases.push_back({"NaN coordinate", Requests(Encode(nan_mesh)),
                     grpc::StatusCode::INVALID_ARGUMENT, "vertex 5"});
  }
  {
    std::vector<v1::DetectRequest> r = Requests(small);
    r[0].mutable_header()->mutable_parameters()->set_face_angle_upper_deg(500);
    cases.push_back({"absurd angle", r, grpc::StatusCode::INVALID_ARGUMENT,
                     "face_angle_upper_deg"});
    r = Requests(small);
    r[0].mutable_header()->mutable_parameters()->set_angle_defect_ratio(-2);
    cases.push_back({"absurd ratio", r, grpc::StatusCode::INVALID_ARGUMENT,
                     "angle_defect_ratio"});
    r = Requests(small);
    r[0].mutable_header()->mutable_parameters()->set_short_length_edges(-4);
    cases.push_back({"absurd length", r, grpc::StatusCode::INVALID_ARGUMENT,
                     "short_length_edges"});
  }
  {
    std::vector<v1::DetectRequest> r = Requests(small);
    std::string sha = r[0].header().sha256();
    sha[0] ^= 1;
    r[0].mutable_header()->set_sha256(sha);
    cases.push_back(
        {"sha256 mismatch", r, grpc::StatusCode::INVALID_ARGUMENT, "sha256"});
    r = Requests(small);
    r[0].mutable_header()->set_sha256("short");
    cases.push_back({"sha256 of the wrong size", r,
                     grpc::StatusCode::INVALID_ARGUMENT, "32 raw bytes"});
  }
  {
    std::vector<v1::DetectRequest> r = Requests(small);
    r.insert(r.begin() + 1, r[0]);
    cases.push_back({"two headers", r, grpc::StatusCode::INVALID_ARGUMENT,
                     "second header"});
    r = Requests(small);
    r[0].mutable_header()->set_encoding(v1::MESH_ENCODING_UNSPECIFIED);
    cases.push_back(
        {"no encoding", r, grpc::StatusCode::INVALID_ARGUMENT, "encoding"});
    r = Requests(small);
    r[0].mutable_header()->set_request_id(std::string(200, 'x'));
    cases.push_back({"request id too long", r,
                     grpc::StatusCode::INVALID_ARGUMENT, "request_id"});
    r = Requests(small);
    r.insert(r.begin() + 1, v1::DetectRequest());
    cases.push_back({"empty message", r, grpc::StatusCode::INVALID_ARGUMENT,
                     "empty request"});
  }

  int sent = 0;
  for (const BadCase& c : cases) {
    const RawOutcome out = RawDetect(channel, c.requests);
    ++sent;
    EXPECT_EQ(out.status.error_code(), c.code)
        << c.name << ": " << out.status.error_message();
    EXPECT_THAT(out.status.error_message(), HasSubstr(c.message_part))
        << c.name;
    // A size limit is not worth retrying: no retry hint.
    EXPECT_EQ(out.trailers.count("retry-after-ms"), 0u) << c.name;
  }

  // Corrupted buffers: Draco may decode some "successfully"; every one is
  // either rejected as INVALID_ARGUMENT or detected, never a crash.
  std::mt19937 rng(11);
  for (int i = 0; i < 30; ++i) {
    std::string bad = good;
    for (int k = 0; k < 3; ++k) bad[rng() % bad.size()] ^= 0x5a;
    const RawOutcome out = RawDetect(channel, Requests(bad));
    ++sent;
    EXPECT_THAT(out.status.error_code(),
                ::testing::AnyOf(grpc::StatusCode::OK,
                                 grpc::StatusCode::INVALID_ARGUMENT))
        << out.status.error_message();
  }

  stop = true;
  good_traffic.join();
  EXPECT_GE(good_ok.load(), 1);
  EXPECT_EQ(good_failed.load(), 0);

  ConnectionOptions connection;
  connection.target = server->target();
  auto client = FeatureClient::Connect(connection);
  ASSERT_TRUE(client.ok());
  EXPECT_EQ(*(*client)->Health("", absl::Seconds(5)), "SERVING");

  EXPECT_EQ(server->Terminate(), 0);
  // One structured line per request.
  const std::string log = server->Log();
  int lines = 0;
  for (absl::string_view line : absl::StrSplit(log, '\n')) {
    if (absl::StrContains(line, "event=detect")) {
      ++lines;
      EXPECT_THAT(std::string(line), HasSubstr("peer=\"ipv4:127.0.0.1:"));
      EXPECT_THAT(std::string(line), HasSubstr(" status="));
    }
  }
  EXPECT_EQ(lines, sent + good_ok.load() + good_failed.load());
}

}  // namespace
}  // namespace ridgeline
