// The first end-to-end path: a real ridgeline-server process on 127.0.0.1,
// the client library streaming a Draco mesh, results equal to running the
// core in-process.
#include <string>

#include "client/feature_client.h"
#include "client/result_json.h"
#include "core/detect.h"
#include "gtest/gtest.h"
#include "proto/draco_codec.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/service/server_process.h"

namespace ridgeline {
namespace {

TEST(ServiceRoundTripTest, HealthAndDetectMatchTheCoreInProcess) {
  absl::StatusOr<ServerProcess> server = ServerProcess::Start({"--workers=2"});
  ASSERT_TRUE(server.ok()) << server.status();
  ConnectionOptions connection;
  connection.target = server->target();
  absl::StatusOr<std::unique_ptr<FeatureClient>> client =
      FeatureClient::Connect(connection);
  ASSERT_TRUE(client.ok()) << client.status();

  absl::StatusOr<std::string> health = (*client)->Health("", absl::Seconds(10));
  ASSERT_TRUE(health.ok()) << health.status();
  EXPECT_EQ(*health, "SERVING");
  EXPECT_EQ(*(*client)->Health("ridgeline.v1.FeatureService", absl::Seconds(10)),
            "SERVING");

  const Fixture cube = Cube(4);
  absl::StatusOr<std::string> encoded = EncodeDracoMesh(cube.mesh, {});
  ASSERT_TRUE(encoded.ok()) << encoded.status();
  DetectCall call;
  call.request_id = "round-trip-cube";
  call.deadline = absl::Seconds(30);
  int progress_reports = 0;
  call.progress = [&](absl::string_view, double) { ++progress_reports; };
  absl::StatusOr<DetectionResult> remote = (*client)->Detect(*encoded, call);
  ASSERT_TRUE(remote.ok()) << remote.status() << "\n" << server->Log();
  absl::StatusOr<DetectionResult> local =
      DetectFeatures(cube.mesh, DetectOptions{});
  ASSERT_TRUE(local.ok()) << local.status();

  ResultJsonOptions no_timings;
  no_timings.include_timings = false;
  EXPECT_EQ(DetectionResultToJson(*remote, no_timings),
            DetectionResultToJson(*local, no_timings));
  EXPECT_EQ(remote->vertices, static_cast<int64_t>(cube.mesh.positions.size()));
  EXPECT_GT(progress_reports, 0);
  EXPECT_EQ(remote->timings.front().stage, "decode");

  EXPECT_EQ(server->Terminate(), 0);
  EXPECT_NE(server->Log().find("request_id=\"round-trip-cube\""),
            std::string::npos)
      << server->Log();
}

}  // namespace
}  // namespace ridgeline
