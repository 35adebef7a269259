// Hostile and broken clients against a real server process: memory bombs,
// idle and slow-drip uploads, clients that never read, a second server on
// a used port, and the protocol's largest chunk. Each must be refused or
// ended with a clear status and leave the server serving.
#include <signal.h>

#include <chrono>
#include <future>
#include <string>
#include <thread>

#include "absl/strings/match.h"
#include "absl/strings/str_split.h"
#include "absl/synchronization/notification.h"
#include "absl/time/clock.h"
#include "client/feature_client.h"
#include "gmock/gmock.h"
#include "grpcpp/client_context.h"
#include "grpcpp/create_channel.h"
#include "gtest/gtest.h"
#include "proto/draco_codec.h"
#include "ridgeline/v1/feature_service.grpc.pb.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/proto/draco_bombs.h"
#include "tests/server/await_event.h"
#include "tests/server/raw_detect.h"
#include "tests/server/server_metrics.h"
#include "tests/server/server_process.h"

namespace ridgeline {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

const std::string& SmallMesh() {
  static const std::string* encoded =
      new std::string(*EncodeDracoMesh(Cube(2).mesh, {}));
  return *encoded;
}

// Lossless sequential: a buffer of several MiB whose detection returns
// many response bytes.
const std::string& LargeMesh() {
  static const std::string* encoded = [] {
    DracoEncodeOptions options;
    options.method = DracoMethod::kSequential;
    return new std::string(*EncodeDracoMesh(Cube(200).mesh, options));
  }();
  return *encoded;
}

// The log line of `request_id` once the server wrote it (waits up to
// 60 s), or "".
std::string AwaitLogLine(const ServerProcess& server,
                         const std::string& request_id) {
  const absl::Time give_up = absl::Now() + absl::Seconds(60);
  while (absl::Now() < give_up) {
    for (absl::string_view line : absl::StrSplit(server.Log(), '\n')) {
      if (absl::StrContains(line, "request_id=\"" + request_id + "\"")) {
        return std::string(line);
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return "";
}

std::vector<v1::DetectRequest> Named(std::vector<v1::DetectRequest> requests,
                                     const std::string& id) {
  requests[0].mutable_header()->set_request_id(id);
  return requests;
}

TEST(ServiceHardeningTest, MemoryBombsAreRefusedBeforeDecoding) {
  absl::StatusOr<ServerProcess> server = ServerProcess::Start();
  ASSERT_TRUE(server.ok()) << server.status();
  auto channel = PlainChannel(server->target());
  // 40M faces in 20 bytes, and 2^31 points in 24: implausible.
  for (const std::string& bomb :
       {EdgebreakerBomb(40'000'000), SequentialBomb(1u << 31)}) {
    ASSERT_LT(bomb.size(), 32u);
    const RawOutcome out = RawDetect(channel, Requests(bomb));
    EXPECT_EQ(out.status.error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EXPECT_THAT(out.status.error_message(), HasSubstr("bytes can encode"));
  }
  EXPECT_EQ(RawDetect(channel, Requests(SmallMesh())).status.error_code(),
            grpc::StatusCode::OK);
}

TEST(ServiceHardeningTest, DeclaredCountsOverTheLimitsAreRefused) {
  absl::StatusOr<ServerProcess> server =
      ServerProcess::Start({"--max_faces=1000"});
  ASSERT_TRUE(server.ok()) << server.status();
  const RawOutcome out = RawDetect(PlainChannel(server->target()),
                                   Requests(EdgebreakerBomb(5000)));
  EXPECT_EQ(out.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_THAT(out.status.error_message(),
              HasSubstr("declares 5000 faces; this server accepts at most "
                        "1000 (--max_faces)"));
}

TEST(ServiceHardeningTest, AnIdleUploadReleasesItsSlot) {
  absl::StatusOr<ServerProcess> server = ServerProcess::Start(
      {"--workers=1", "--queue_length=0", "--upload_idle_timeout=1s"});
  ASSERT_TRUE(server.ok()) << server.status();
  auto channel = PlainChannel(server->target());
  // The header only, then silence (the stream stays open).
  RawOptions open;
  open.close_writes = false;
  const RawOutcome idle =
      RawDetect(channel, {Named(Requests(SmallMesh()), "idle")[0]}, open);
  EXPECT_EQ(idle.status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  EXPECT_THAT(idle.status.error_message(), HasSubstr("--upload_idle_timeout"));
  EXPECT_THAT(AwaitLogLine(*server, "idle"),
              HasSubstr("status=DEADLINE_EXCEEDED"));
  EXPECT_EQ(RawDetect(channel, Requests(SmallMesh())).status.error_code(),
            grpc::StatusCode::OK);
}

TEST(ServiceHardeningTest, ASlowDripReleasesItsSlot) {
  absl::StatusOr<ServerProcess> server = ServerProcess::Start(
      {"--workers=1", "--queue_length=0", "--upload_idle_timeout=1s",
       "--min_upload_rate=100000"});
  ASSERT_TRUE(server.ok()) << server.status();
  auto channel = PlainChannel(server->target());
  auto stub = v1::FeatureService::NewStub(channel);
  const v1::DetectRequest header = Header(LargeMesh());
  grpc::ClientContext context;
  auto stream = stub->Detect(&context);
  // 10 bytes every 100 ms: never idle, far below the floor.
  bool open = stream->Write(header);
  for (size_t at = 0; open && at < LargeMesh().size(); at += 10) {
    v1::DetectRequest chunk;
    chunk.set_chunk(LargeMesh().substr(at, 10));
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    open = stream->Write(chunk);
  }
  v1::DetectResponse response;
  while (stream->Read(&response)) {
  }
  const grpc::Status status = stream->Finish();
  EXPECT_EQ(status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  EXPECT_THAT(status.error_message(), HasSubstr("--min_upload_rate"));
  EXPECT_EQ(RawDetect(channel, Requests(SmallMesh())).status.error_code(),
            grpc::StatusCode::OK);
}

// A channel whose receive window stays small, so a client that does not
// read blocks the server's writes quickly.
std::shared_ptr<grpc::Channel> SmallWindowChannel(const std::string& target) {
  grpc::ChannelArguments args;
  args.SetInt(GRPC_ARG_HTTP2_BDP_PROBE, 0);
  args.SetInt(GRPC_ARG_HTTP2_STREAM_LOOKAHEAD_BYTES, 1024);
  return grpc::CreateCustomChannel(target, grpc::InsecureChannelCredentials(),
                                   args);
}

TEST(ServiceHardeningTest, AClientThatDoesNotReadIsCancelled) {
  absl::StatusOr<ServerProcess> server = ServerProcess::Start(
      {"--workers=1", "--queue_length=0", "--write_timeout=1s"});
  ASSERT_TRUE(server.ok()) << server.status();
  auto stub = v1::FeatureService::NewStub(SmallWindowChannel(server->target()));
  const std::vector<v1::DetectRequest> requests =
      Named(Requests(LargeMesh(), 1 << 20), "deaf");
  grpc::ClientContext context;
  auto stream = stub->Detect(&context);
  for (const auto& r : requests) {
    ASSERT_TRUE(stream->Write(r));
  }
  stream->WritesDone();
  // No Read: the server must give up on its own and say so.
  const std::string line = AwaitLogLine(*server, "deaf");
  EXPECT_THAT(line, HasSubstr("status=CANCELLED"));
  EXPECT_THAT(line, HasSubstr("--write_timeout"));
  context.TryCancel();  // Finish would wait for the unread responses.
  stream->Finish();
  EXPECT_EQ(RawDetect(PlainChannel(server->target()), Requests(SmallMesh()))
                .status.error_code(),
            grpc::StatusCode::OK);
}

TEST(ServiceHardeningTest, ASecondServerCannotTakeAUsedPort) {
  absl::StatusOr<ServerProcess> first = ServerProcess::Start();
  ASSERT_TRUE(first.ok()) << first.status();
  absl::StatusOr<ServerProcess> second =
      ServerProcess::Start({absl::StrCat("--port=", first->port())});
  ASSERT_FALSE(second.ok());
  // It says why and exits; it used to segfault tearing down the half-built
  // server.
  EXPECT_THAT(std::string(second.status().message()),
              AllOf(HasSubstr("exit code 1"), HasSubstr("could not listen on")))
      << second.status();
}

TEST(ServiceHardeningTest, AChunkOfExactlyFourMiBIsAccepted) {
  ASSERT_GT(LargeMesh().size(), size_t{4} << 20);
  absl::StatusOr<ServerProcess> server = ServerProcess::Start();
  ASSERT_TRUE(server.ok()) << server.status();
  const RawOutcome out =
      RawDetect(PlainChannel(server->target()), Requests(LargeMesh(), 4 << 20));
  EXPECT_EQ(out.status.error_code(), grpc::StatusCode::OK)
      << out.status.error_message();
}

TEST(ServiceHardeningTest, QueuedJobsAreToldTheyNeverStarted) {
  absl::StatusOr<ServerProcess> server =
      ServerProcess::Start({"--workers=1", "--queue_length=1",
                            "--drain_grace=0s", "--metrics_port=0"});
  ASSERT_TRUE(server.ok()) << server.status();
  ConnectionOptions connection;
  connection.target = server->target();
  std::unique_ptr<FeatureClient> client = *FeatureClient::Connect(connection);
  DracoEncodeOptions options;
  options.method = DracoMethod::kSequential;
  options.quantization_bits = 16;
  // Large enough that its detection outlasts the queued upload and the
  // signal by a wide margin on an idle machine too (Cube(200) did not).
  const std::string busy = *EncodeDracoMesh(Cube(300).mesh, options);
  absl::Notification in_core;
  auto running = std::async(std::launch::async, [&] {
    DetectCall call;
    call.progress = [&in_core](absl::string_view stage, double) {
      if (stage != "decode" && !in_core.HasBeenNotified()) in_core.Notify();
    };
    return client->Detect(busy, call);
  });
  ASSERT_TRUE(AwaitEventOrEnd(in_core, running))
      << "the detection ended before its core ran: " << running.get().status();
  // One more, uploaded and waiting behind the running detection: SIGTERM
  // once the server holds it as a queued job.
  auto queued = std::async(std::launch::async, [&] {
    return RawDetect(PlainChannel(server->target()),
                     Named(Requests(SmallMesh()), "queued"));
  });
  ASSERT_EQ(AwaitSample(LoggedNumber(*server, "metrics_port"),
                        "ridgeline_queue_depth", 1),
            1);
  server->SendSignal(SIGTERM);
  const RawOutcome waited = queued.get();
  EXPECT_EQ(running.get().status().code(), absl::StatusCode::kUnavailable);
  EXPECT_EQ(waited.status.error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_THAT(waited.status.error_message(),
              HasSubstr("before this request started"));
  EXPECT_EQ(server->WaitForExit(30), 0);
  EXPECT_THAT(AwaitLogLine(*server, "queued"),
              HasSubstr("before this request started"));
}

}  // namespace
}  // namespace ridgeline
