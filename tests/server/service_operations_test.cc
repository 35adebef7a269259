// What an operator sees of a real server process: Prometheus metrics
// scraped over loopback HTTP, the one log format (gRPC's own lines
// included), RIDGELINE_* environment variables, the memory budget's
// refusals and the plaintext health-only port.
#include <chrono>
#include <csignal>
#include <map>
#include <regex>
#include <string>
#include <thread>

#include "absl/strings/match.h"
#include "absl/strings/str_cat.h"
#include "absl/strings/str_split.h"
#include "gmock/gmock.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "grpcpp/grpcpp.h"
#include "gtest/gtest.h"
#include "proto/draco_codec.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/server/raw_detect.h"
#include "tests/server/server_metrics.h"
#include "tests/server/server_process.h"

namespace ridgeline {
namespace {

using ::testing::HasSubstr;

std::string CubeDraco() { return *EncodeDracoMesh(Cube(3).mesh, {}); }

TEST(ServiceOperationsTest, MetricsCountCallsStagesAndRejections) {
  const std::string dir = MakeTempDir("ridgeline_metrics_");
  const std::string token = dir + "/token";
  ASSERT_EQ(std::system(("echo metrics-token > " + token).c_str()), 0);
  absl::StatusOr<ServerProcess> server = ServerProcess::Start(
      {"--metrics_port=0", "--workers=1", "--token_file=" + token});
  ASSERT_TRUE(server.ok()) << server.status();
  const int metrics_port = LoggedNumber(*server, "metrics_port");
  ASSERT_GT(metrics_port, 0) << server->Log();

  const std::string encoded = CubeDraco();
  auto channel = PlainChannel(server->target());
  RawOptions with_token;
  with_token.token = "metrics-token";
  for (int i = 0; i < 2; ++i) {
    RawOutcome ok = RawDetect(channel, Requests(encoded), with_token);
    ASSERT_TRUE(ok.status.ok()) << ok.status.error_message();
  }
  EXPECT_EQ(RawDetect(channel, Requests(encoded)).status.error_code(),
            grpc::StatusCode::UNAUTHENTICATED);

  const std::map<std::string, double> s =
      Samples(HttpGet(metrics_port, "/metrics"));
  ASSERT_FALSE(s.empty()) << "nothing scraped from port " << metrics_port;
  EXPECT_EQ(s.at("ridgeline_requests_total{code=\"OK\",rpc=\"detect\"}"), 2);
  EXPECT_EQ(
      s.at("ridgeline_requests_total{code=\"UNAUTHENTICATED\",rpc=\"detect\"}"),
      1);
  EXPECT_EQ(s.at("ridgeline_rejections_total{reason=\"unauthenticated\","
                 "rpc=\"detect\"}"),
            1);
  EXPECT_EQ(s.at("ridgeline_received_bytes_total{rpc=\"detect\"}"),
            2.0 * encoded.size());
  EXPECT_EQ(s.at("ridgeline_triangles_processed_total"),
            2.0 * Cube(3).mesh.triangles.size());
  EXPECT_EQ(s.at("ridgeline_request_duration_seconds_count{rpc=\"detect\"}"),
            3);
  for (const char* stage :
       {"queue", "decode", "intake", "measures", "curves"}) {
    EXPECT_EQ(s.at(absl::StrCat("ridgeline_stage_duration_seconds_count{rpc="
                                "\"detect\",stage=\"",
                                stage, "\"}")),
              2)
        << stage;
  }
  EXPECT_EQ(s.at("ridgeline_workers"), 1);
  EXPECT_EQ(s.at("ridgeline_admission_capacity"), 1 + 4);
  EXPECT_EQ(s.at("ridgeline_in_flight_calls"), 0);
  EXPECT_EQ(s.at("ridgeline_queue_depth"), 0);
  EXPECT_EQ(s.at("ridgeline_workers_busy"), 0);
  EXPECT_EQ(s.at("ridgeline_draining"), 0);
  EXPECT_EQ(s.at("ridgeline_memory_reserved_bytes"), 0);
  EXPECT_GT(s.at("ridgeline_memory_budget_bytes"), 0);
  EXPECT_EQ(server->Terminate(), 0);
}

// A call that holds its slot (header sent, upload never finished) shows as
// in flight; SIGTERM turns the drain gauge on while it runs.
TEST(ServiceOperationsTest, GaugesShowACallInFlightAndTheDrain) {
  absl::StatusOr<ServerProcess> server =
      ServerProcess::Start({"--metrics_port=0", "--drain_grace=30s"});
  ASSERT_TRUE(server.ok()) << server.status();
  const int metrics_port = LoggedNumber(*server, "metrics_port");
  ASSERT_GT(metrics_port, 0);
  RawOptions hold;
  hold.close_writes = false;
  hold.deadline = absl::Seconds(8);
  std::thread holder([&] {
    RawDetect(PlainChannel(server->target()), {Header(CubeDraco())}, hold);
  });
  EXPECT_EQ(AwaitSample(metrics_port, "ridgeline_in_flight_calls", 1), 1);
  EXPECT_EQ(AwaitSample(metrics_port, "ridgeline_draining", 0), 0);
  server->SendSignal(SIGTERM);
  EXPECT_EQ(AwaitSample(metrics_port, "ridgeline_draining", 1), 1);
  holder.join();  // Its deadline ends the held call; the drain completes.
  EXPECT_EQ(server->WaitForExit(60), 0);
}

TEST(ServiceOperationsTest, MemoryBudgetRefusesWhatCannotFit) {
  const std::string encoded = CubeDraco();
  // Room for the upload, not for detecting it (400 B per face).
  absl::StatusOr<ServerProcess> server = ServerProcess::Start(
      {"--metrics_port=0",
       absl::StrCat("--memory_budget=", encoded.size() + 1000)});
  ASSERT_TRUE(server.ok()) << server.status();
  auto channel = PlainChannel(server->target());
  const RawOutcome detect = RawDetect(channel, Requests(encoded));
  EXPECT_EQ(detect.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_THAT(detect.status.error_message(),
              HasSubstr("more than this server's whole budget"));
  EXPECT_THAT(detect.status.error_message(), HasSubstr("(--memory_budget)"));
  EXPECT_EQ(server->Terminate(), 0);

  // Too little for the upload itself: refused at the header.
  absl::StatusOr<ServerProcess> tiny =
      ServerProcess::Start({"--memory_budget=1k"});
  ASSERT_TRUE(tiny.ok()) << tiny.status();
  const RawOutcome upload =
      RawDetect(PlainChannel(tiny->target()), {Header(encoded)});
  EXPECT_EQ(upload.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_THAT(upload.status.error_message(), HasSubstr("the upload needs"));
  EXPECT_THAT(tiny->Log(), HasSubstr("bytes=0"));
  EXPECT_EQ(tiny->Terminate(), 0);
}

TEST(ServiceOperationsTest, EnvironmentSetsFlagsAndTheCommandLineWins) {
  absl::StatusOr<ServerProcess> server = ServerProcess::Start(
      {"--queue_length=3"},
      {"RIDGELINE_WORKERS=1", "RIDGELINE_QUEUE_LENGTH=9",
       "RIDGELINE_HEALTH_PORT=0", "RIDGELINE_MEMORY_BUDGET=64Mi"});
  ASSERT_TRUE(server.ok()) << server.status();
  EXPECT_EQ(LoggedNumber(*server, "workers"), 1);
  EXPECT_EQ(LoggedNumber(*server, "queue_length"), 3);
  EXPECT_EQ(LoggedNumber(*server, "memory_budget_bytes"), 64 << 20);
  EXPECT_GT(LoggedNumber(*server, "health_port"), 0);
  EXPECT_EQ(server->Terminate(), 0);

  // A value the flag cannot take stops the server, naming the variable.
  std::string out, err;
  setenv("RIDGELINE_WORKERS", "many", 1);
  EXPECT_EQ(RunProcess({ServerBinary()}, &out, &err), 2);
  unsetenv("RIDGELINE_WORKERS");
  EXPECT_THAT(err, HasSubstr("RIDGELINE_WORKERS=\\\"many\\\""));
  EXPECT_THAT(err, HasSubstr("level=error event=bad_configuration"));
}

// Every line the server writes, gRPC's debug lines included, is one logfmt
// record starting ts= level= event=.
TEST(ServiceOperationsTest, EveryLogLineIsLogfmt) {
  absl::StatusOr<ServerProcess> server =
      ServerProcess::Start({"--log_level=debug"});
  ASSERT_TRUE(server.ok()) << server.status();
  ASSERT_TRUE(RawDetect(PlainChannel(server->target()), Requests(CubeDraco()))
                  .status.ok());
  EXPECT_EQ(server->Terminate(), 0);
  const std::string log = server->Log();
  const std::regex record(
      R"(ts=\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d{3}Z level=(debug|info|warning|error) )"
      R"(event=[a-z_]+( [a-z_]+=("([^"\\]|\\.)*"|[^ "]+))*)");
  int lines = 0;
  for (absl::string_view line : absl::StrSplit(log, '\n', absl::SkipEmpty())) {
    ++lines;
    EXPECT_TRUE(std::regex_match(std::string(line), record)) << line;
  }
  EXPECT_GT(lines, 4);
  EXPECT_THAT(log, HasSubstr("event=grpc"));  // gRPC's own, reformatted.
  EXPECT_THAT(log, HasSubstr("level=info event=listening"));
  EXPECT_THAT(log, HasSubstr("level=info event=detect"));
  EXPECT_THAT(log, HasSubstr("level=info event=draining signal=SIGTERM"));
  EXPECT_THAT(log, HasSubstr("level=info event=drained"));
}

grpc::health::v1::HealthCheckResponse::ServingStatus Health(int port) {
  auto stub = grpc::health::v1::Health::NewStub(
      PlainChannel(absl::StrCat("127.0.0.1:", port)));
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() +
                       std::chrono::seconds(10));
  grpc::health::v1::HealthCheckRequest request;
  request.set_service("ridgeline.v1.FeatureService");
  grpc::health::v1::HealthCheckResponse response;
  if (!stub->Check(&context, request, &response).ok()) {
    return grpc::health::v1::HealthCheckResponse::UNKNOWN;
  }
  return response.status();
}

// The health-only port answers in plaintext and offers nothing else.
TEST(ServiceOperationsTest, HealthPortServesOnlyHealth) {
  absl::StatusOr<ServerProcess> server =
      ServerProcess::Start({"--health_port=0"});
  ASSERT_TRUE(server.ok()) << server.status();
  const int health_port = LoggedNumber(*server, "health_port");
  ASSERT_GT(health_port, 0);
  EXPECT_EQ(Health(health_port),
            grpc::health::v1::HealthCheckResponse::SERVING);
  const RawOutcome detect =
      RawDetect(PlainChannel(absl::StrCat("127.0.0.1:", health_port)),
                Requests(CubeDraco()));
  EXPECT_EQ(detect.status.error_code(), grpc::StatusCode::UNIMPLEMENTED);
  EXPECT_EQ(server->Terminate(), 0);
}

}  // namespace
}  // namespace ridgeline
