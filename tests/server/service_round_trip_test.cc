// The first end-to-end path: a real ridgeline-server process on 127.0.0.1,
// the client library streaming a Draco mesh, results equal to running the
// core in-process.
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "absl/strings/match.h"
#include "absl/strings/str_split.h"
#include "client/feature_client.h"
#include "client/result_json.h"
#include "core/detect.h"
#include "gmock/gmock.h"
#include "gtest/gtest.h"
#include "proto/draco_codec.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/server/server_process.h"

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
  EXPECT_EQ(
      *(*client)->Health("ridgeline.v1.FeatureService", absl::Seconds(10)),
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

std::string Json(const DetectionResult& result) {
  ResultJsonOptions options;
  options.include_timings = false;
  return DetectionResultToJson(result, options);
}

std::unique_ptr<FeatureClient> ClientFor(const std::string& target) {
  ConnectionOptions connection;
  connection.target = target;
  return *FeatureClient::Connect(connection);
}

std::string ReadAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Remote results equal the in-process core's, byte for byte in JSON, in
// the input's numbering: lossless for the input itself; quantized for the
// mesh the quantized buffer decodes to (what --local on that .drc runs).
TEST(ServiceRoundTripTest, RemoteEqualsLocalOnEveryFixture) {
  absl::StatusOr<ServerProcess> server = ServerProcess::Start({"--workers=2"});
  ASSERT_TRUE(server.ok()) << server.status();
  auto client = ClientFor(server->target());
  std::vector<Fixture> fixtures = CadFixtures();
  for (Fixture& f : SmoothFixtures()) fixtures.push_back(std::move(f));
  for (const Fixture& fixture : fixtures) {
    absl::StatusOr<DetectionResult> local =
        DetectFeatures(fixture.mesh, DetectOptions{});
    ASSERT_TRUE(local.ok()) << fixture.name << ": " << local.status();
    for (DracoMethod method :
         {DracoMethod::kEdgebreaker, DracoMethod::kSequential}) {
      for (std::optional<int> bits :
           {std::optional<int>(), std::optional<int>(14)}) {
        SCOPED_TRACE(fixture.name +
                     (method == DracoMethod::kSequential ? " sequential"
                                                         : " edgebreaker") +
                     (bits ? " quantized" : " lossless"));
        DracoEncodeOptions options;
        options.method = method;
        options.quantization_bits = bits;
        absl::StatusOr<std::string> encoded =
            EncodeDracoMesh(fixture.mesh, options);
        ASSERT_TRUE(encoded.ok()) << encoded.status();
        DetectCall call;
        call.deadline = absl::Seconds(30);
        absl::StatusOr<DetectionResult> remote = client->Detect(*encoded, call);
        ASSERT_TRUE(remote.ok()) << remote.status();
        if (!bits) {
          EXPECT_EQ(Json(*remote), Json(*local));
        } else {
          absl::StatusOr<MeshArrays> decoded = DecodeDracoMesh(*encoded);
          ASSERT_TRUE(decoded.ok());
          EXPECT_EQ(decoded->triangles, fixture.mesh.triangles);
          EXPECT_EQ(Json(*remote),
                    Json(*DetectFeatures(*decoded, DetectOptions{})));
        }
      }
    }
  }
  EXPECT_EQ(server->Terminate(), 0);
}

TEST(ServiceRoundTripTest, AMeshLargerThanGrpcsMessageLimit) {
  const Fixture cube = Cube(200);
  absl::StatusOr<std::string> encoded = EncodeDracoMesh(cube.mesh, {});
  ASSERT_TRUE(encoded.ok()) << encoded.status();
  ASSERT_GT(encoded->size(), size_t{4} << 20);
  absl::StatusOr<ServerProcess> server = ServerProcess::Start({"--workers=1"});
  ASSERT_TRUE(server.ok()) << server.status();
  DetectCall call;
  call.deadline = absl::Seconds(50);
  call.chunk_bytes = 1 << 20;
  absl::StatusOr<DetectionResult> remote =
      ClientFor(server->target())->Detect(*encoded, call);
  ASSERT_TRUE(remote.ok()) << remote.status();
  EXPECT_EQ(Json(*remote), Json(*DetectFeatures(cube.mesh, DetectOptions{})));
  EXPECT_EQ(remote->edges.size(), 12u * 200);
  EXPECT_EQ(server->Terminate(), 0);
}

// The CLI end to end: OBJ, our .drc and a .drc from Debian's draco_encoder,
// remote and --local give the same bytes; a missing file fails alone.
TEST(ServiceRoundTripTest, CliRemoteEqualsLocalAndABadFileFailsAlone) {
  const std::string dir = MakeTempDir("ridgeline_cli_");
  const Fixture fixture = ChamferedBox(18, 8);
  {
    std::ofstream obj(dir + "/box.obj");
    for (const auto& p : fixture.mesh.positions) {
      char line[128];
      std::snprintf(line, sizeof(line), "v %.9g %.9g %.9g\n", p[0], p[1], p[2]);
      obj << line;
    }
    for (const auto& t : fixture.mesh.triangles) {
      obj << "f " << t[0] + 1 << " " << t[1] + 1 << " " << t[2] + 1 << "\n";
    }
  }
  DracoEncodeOptions quantized;
  quantized.quantization_bits = 12;
  std::ofstream(dir + "/ours.drc", std::ios::binary)
      << *EncodeDracoMesh(fixture.mesh, quantized);
  ASSERT_EQ(std::system(("draco_encoder -i " + dir + "/box.obj -o " + dir +
                         "/tool.drc > /dev/null 2>&1")
                            .c_str()),
            0);
  absl::StatusOr<ServerProcess> server = ServerProcess::Start({"--workers=2"});
  ASSERT_TRUE(server.ok()) << server.status();

  std::string out;
  const int code = RunProcess(
      {ClientBinary(), "detect", "--server", server->target(), "--jobs=2",
       "--timings=false", "--out-dir", dir, dir + "/box.obj", dir + "/ours.drc",
       dir + "/tool.drc", dir + "/missing.obj"},
      &out);
  EXPECT_EQ(code, 1) << out;
  EXPECT_THAT(out, ::testing::HasSubstr("FAILED"));
  EXPECT_THAT(out, ::testing::HasSubstr("box.obj: "));
  int ok_rows = 0;
  for (absl::string_view line : absl::StrSplit(out, '\n')) {
    if (absl::StrContains(line, " OK ")) ++ok_rows;
  }
  EXPECT_EQ(ok_rows, 3) << out;
  for (const std::string stem : {"box", "ours", "tool"}) {
    const std::string input =
        dir + "/" + stem + (stem == "box" ? ".obj" : ".drc");
    const std::string local_json = dir + "/" + stem + ".local.json";
    EXPECT_EQ(RunProcess({ClientBinary(), "detect", "--local", input,
                          "--timings=false", "-o", local_json},
                         &out),
              0)
        << out;
    const std::string remote = ReadAll(dir + "/" + stem + ".json");
    EXPECT_FALSE(remote.empty()) << stem;
    EXPECT_EQ(remote, ReadAll(local_json)) << stem;
  }
  EXPECT_EQ(server->Terminate(), 0);
}

TEST(ServiceRoundTripTest, ACommaListIsSpreadOverEveryServer) {
  absl::StatusOr<ServerProcess> a = ServerProcess::Start({"--workers=1"});
  absl::StatusOr<ServerProcess> b = ServerProcess::Start({"--workers=1"});
  ASSERT_TRUE(a.ok() && b.ok());
  auto client = ClientFor(a->target() + "," + b->target());
  const std::string encoded = *EncodeDracoMesh(Cube(2).mesh, {});
  for (int i = 0; i < 12; ++i) {
    DetectCall call;
    call.deadline = absl::Seconds(10);
    ASSERT_TRUE(client->Detect(encoded, call).ok());
  }
  // gRPC's own resolver syntax works too.
  auto dns = ClientFor("dns:///localhost:" + std::to_string(a->port()));
  EXPECT_EQ(*dns->Health("", absl::Seconds(10)), "SERVING");
  EXPECT_EQ(a->Terminate(), 0);
  EXPECT_EQ(b->Terminate(), 0);
  EXPECT_THAT(a->Log(), ::testing::HasSubstr("status=OK"));
  EXPECT_THAT(b->Log(), ::testing::HasSubstr("status=OK"));
}

}  // namespace
}  // namespace ridgeline
