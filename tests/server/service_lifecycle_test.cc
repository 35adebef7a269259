// Overload, deadlines, cancellation and SIGTERM drain against a real server
// process with one worker.
#include <signal.h>

#include <atomic>
#include <chrono>
#include <future>
#include <optional>
#include <string>
#include <thread>

#include "absl/strings/match.h"
#include "absl/strings/str_split.h"
#include "absl/synchronization/notification.h"
#include "absl/time/clock.h"
#include "client/feature_client.h"
#include "gmock/gmock.h"
#include "grpcpp/client_context.h"
#include "gtest/gtest.h"
#include "proto/draco_codec.h"
#include "ridgeline/v1/feature_service.grpc.pb.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/server/await_event.h"
#include "tests/server/raw_detect.h"
#include "tests/server/server_metrics.h"
#include "tests/server/server_process.h"

namespace ridgeline {
namespace {

using ::testing::AnyOf;
using ::testing::HasSubstr;
using ::testing::Not;

// Big enough that detection runs for about a second (480k faces).
const std::string& BigMesh() {
  static const std::string* encoded = [] {
    DracoEncodeOptions options;
    options.method = DracoMethod::kSequential;
    options.quantization_bits = 16;
    return new std::string(*EncodeDracoMesh(Cube(200).mesh, options));
  }();
  return *encoded;
}

const std::string& SmallMesh() {
  static const std::string* encoded =
      new std::string(*EncodeDracoMesh(Cube(2).mesh, {}));
  return *encoded;
}

std::unique_ptr<FeatureClient> ClientFor(const ServerProcess& server) {
  ConnectionOptions connection;
  connection.target = server.target();
  return *FeatureClient::Connect(connection);
}

// The log line of `request_id`, or "".
std::string LogLine(const ServerProcess& server,
                    const std::string& request_id) {
  for (absl::string_view line : absl::StrSplit(server.Log(), '\n')) {
    if (absl::StrContains(line, "request_id=\"" + request_id + "\"")) {
      return std::string(line);
    }
  }
  return "";
}

// The metrics port of a server started with --metrics_port=0.
int MetricsPort(const ServerProcess& server) {
  return LoggedNumber(server, "metrics_port");
}

// Holds the server's only admission slot: a stream that sent its header and
// waits until Release() to send the rest. The server must serve metrics.
class SlotHolder {
 public:
  explicit SlotHolder(const ServerProcess& server) {
    worker_ = std::thread([this, target = server.target()] {
      auto stub = v1::FeatureService::NewStub(PlainChannel(target));
      grpc::ClientContext context;
      auto stream = stub->Detect(&context);
      const std::vector<v1::DetectRequest> requests = Requests(SmallMesh());
      stream->Write(requests[0]);
      sent_.Notify();
      release_.WaitForNotification();
      for (size_t i = 1; i < requests.size(); ++i) stream->Write(requests[i]);
      stream->WritesDone();
      v1::DetectResponse response;
      while (stream->Read(&response)) {
      }
      status_ = stream->Finish();
    });
    sent_.WaitForNotification();
    // The header is on the wire; the server has admitted it once it counts
    // the call in flight.
    admitted_ =
        AwaitSample(MetricsPort(server), "ridgeline_in_flight_calls", 1) == 1;
  }
  bool admitted() const { return admitted_; }
  grpc::Status Release() {
    release_.Notify();
    worker_.join();
    return status_;
  }

 private:
  absl::Notification sent_;
  absl::Notification release_;
  bool admitted_ = false;
  grpc::Status status_;
  std::thread worker_;
};

TEST(ServiceLifecycleTest, OverloadIsRefusedAtOnceWithARetryHint) {
  absl::StatusOr<ServerProcess> server = ServerProcess::Start(
      {"--workers=1", "--queue_length=0", "--metrics_port=0"});
  ASSERT_TRUE(server.ok()) << server.status();
  auto channel = PlainChannel(server->target());

  SlotHolder holder(*server);
  ASSERT_TRUE(holder.admitted()) << server->Log();
  // "At once", without timing anything: the only slot stays held until
  // Release(), so a queued call could only end by its own deadline.
  RawOptions bounded;
  bounded.deadline = absl::Seconds(30);
  const RawOutcome refused = RawDetect(channel, Requests(SmallMesh()), bounded);
  EXPECT_EQ(refused.status.error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED)
      << refused.status.error_message();
  EXPECT_THAT(refused.status.error_message(), HasSubstr("capacity"));
  ASSERT_EQ(refused.trailers.count("retry-after-ms"), 1u);
  EXPECT_EQ(refused.trailers.find("retry-after-ms")->second, "500");

  // The client library retries a refused call with backoff until it fits:
  // the slot is freed once the client was refused and waits to retry.
  auto client = ClientFor(*server);
  absl::Notification refused_once;
  std::future<absl::StatusOr<DetectionResult>> retried =
      std::async(std::launch::async, [&] {
        DetectCall call;
        call.deadline = absl::Seconds(20);
        RetryPolicy policy;
        policy.max_attempts = 10;
        policy.on_retry = [&](int, const absl::Status& s, absl::Duration) {
          EXPECT_EQ(s.code(), absl::StatusCode::kResourceExhausted) << s;
          if (!refused_once.HasBeenNotified()) refused_once.Notify();
        };
        return client->DetectWithRetry(SmallMesh(), call, policy);
      });
  EXPECT_TRUE(AwaitEventOrEnd(refused_once, retried));
  EXPECT_TRUE(holder.Release().ok());
  const absl::StatusOr<DetectionResult> result = retried.get();
  EXPECT_TRUE(result.ok()) << result.status();
  EXPECT_EQ(RawDetect(channel, Requests(SmallMesh())).status.error_code(),
            grpc::StatusCode::OK);
  EXPECT_EQ(server->Terminate(), 0);
}

TEST(ServiceLifecycleTest, DeadlinesEndUploadsAndDetections) {
  absl::StatusOr<ServerProcess> capped = ServerProcess::Start(
      {"--workers=1", "--queue_length=2", "--max_request_duration=1s"});
  ASSERT_TRUE(capped.ok()) << capped.status();

  // A client that sets no deadline and stalls mid-upload is ended by the
  // server's maximum request duration.
  RawOptions stall;
  stall.close_writes = false;
  std::vector<v1::DetectRequest> header_only = {Header(SmallMesh())};
  header_only[0].mutable_header()->set_request_id("stalled");
  // The client sets no deadline, so DEADLINE_EXCEEDED can only be the
  // server's own limit.
  const RawOutcome stalled =
      RawDetect(PlainChannel(capped->target()), header_only, stall);
  EXPECT_EQ(stalled.status.error_code(), grpc::StatusCode::DEADLINE_EXCEEDED)
      << stalled.status.error_message();
  EXPECT_EQ(capped->Terminate(), 0);
  EXPECT_THAT(LogLine(*capped, "stalled"),
              HasSubstr("status=DEADLINE_EXCEEDED"));

  // Without the cap, so that the call after it may wait for the worker as
  // long as a loaded machine needs: whether the worker was freed is then
  // shown by the log, not by a clock.
  absl::StatusOr<ServerProcess> server =
      ServerProcess::Start({"--workers=1", "--queue_length=2"});
  ASSERT_TRUE(server.ok()) << server.status();
  auto channel = PlainChannel(server->target());

  // A detection that outlives the client's deadline is stopped through the
  // core's stop token, and the worker is free again at once.
  std::vector<v1::DetectRequest> big = Requests(BigMesh(), 1 << 20);
  big[0].mutable_header()->set_request_id("too-slow");
  // The deadline is a small fraction of what upload, decode and detection of
  // this mesh take together (~450 ms on an idle 2-core machine), so it fires
  // whatever the machine's speed; where it fires (late upload or inside the
  // core) varies, and either way the call must end DEADLINE_EXCEEDED and
  // free the single worker.
  RawOptions hurry;
  hurry.deadline = absl::Milliseconds(120);
  EXPECT_EQ(RawDetect(channel, big, hurry).status.error_code(),
            grpc::StatusCode::DEADLINE_EXCEEDED);
  // The single worker is free again; the log lines below show the core
  // stopped rather than ran to completion (no timing is asserted).
  EXPECT_EQ(RawDetect(channel, Requests(SmallMesh())).status.error_code(),
            grpc::StatusCode::OK);

  EXPECT_EQ(server->Terminate(), 0);
  const std::string too_slow = LogLine(*server, "too-slow");
  EXPECT_THAT(too_slow, AnyOf(HasSubstr("status=DEADLINE_EXCEEDED"),
                              HasSubstr("status=CANCELLED")));
  // Counts of the result are logged only when the detection ran to its end.
  EXPECT_THAT(too_slow, Not(HasSubstr("feature_edges="))) << too_slow;
}

TEST(ServiceLifecycleTest, CancelMidDetectionFreesTheWorker) {
  absl::StatusOr<ServerProcess> server =
      ServerProcess::Start({"--workers=1", "--queue_length=2"});
  ASSERT_TRUE(server.ok()) << server.status();
  auto channel = PlainChannel(server->target());

  {
    auto stub = v1::FeatureService::NewStub(channel);
    grpc::ClientContext context;
    auto stream = stub->Detect(&context);
    std::vector<v1::DetectRequest> big = Requests(BigMesh(), 1 << 20);
    big[0].mutable_header()->set_request_id("cancelled");
    for (const auto& r : big) ASSERT_TRUE(stream->Write(r));
    stream->WritesDone();
    // Wait until the core itself reports progress, then walk away.
    v1::DetectResponse response;
    bool in_core = false;
    while (!in_core && stream->Read(&response)) {
      in_core =
          response.has_progress() && response.progress().stage() != "decode";
    }
    ASSERT_TRUE(in_core);
    context.TryCancel();
    while (stream->Read(&response)) {
    }
    EXPECT_EQ(stream->Finish().error_code(), grpc::StatusCode::CANCELLED);
  }
  // The single worker is free again; the log lines below show the core
  // stopped rather than ran to completion (no timing is asserted).
  EXPECT_EQ(RawDetect(channel, Requests(SmallMesh())).status.error_code(),
            grpc::StatusCode::OK);
  EXPECT_EQ(server->Terminate(), 0);
  // The core stopped: a finished detection would have logged its counts
  // (the status is the one the client saw either way).
  const std::string cancelled = LogLine(*server, "cancelled");
  EXPECT_THAT(cancelled, HasSubstr("status=CANCELLED"));
  EXPECT_THAT(cancelled, Not(HasSubstr("feature_edges="))) << cancelled;
}

// Starts the big detection; `in_core` is notified once the core runs it.
std::future<absl::StatusOr<DetectionResult>> StartBigDetection(
    FeatureClient* client, absl::Notification* in_core) {
  return std::async(std::launch::async, [client, in_core] {
    // No deadline: nothing here is about time, and however slow the machine,
    // the drain's grace or the test's own timeout ends the call.
    DetectCall call;
    call.progress = [in_core](absl::string_view stage, double) {
      if (stage != "decode" && !in_core->HasBeenNotified()) in_core->Notify();
    };
    return client->Detect(BigMesh(), call);
  });
}

// A one-worker server with `drain_grace` serving metrics, and a big
// detection that is in its core (past decode) once StartBigJob returns
// without a fatal failure.
struct RunningBigJob {
  std::optional<ServerProcess> server;
  std::unique_ptr<FeatureClient> client;
  absl::Notification in_core;
  std::future<absl::StatusOr<DetectionResult>> job;
};

void StartBigJob(const std::string& drain_grace, RunningBigJob& run) {
  // Encoded before the server starts, so that the wait below covers upload
  // and decode only (encoding Cube(200) in this process is the slow part on
  // a loaded machine).
  BigMesh();
  absl::StatusOr<ServerProcess> started = ServerProcess::Start(
      {"--workers=1", "--metrics_port=0", "--drain_grace=" + drain_grace});
  ASSERT_TRUE(started.ok()) << started.status();
  run.server.emplace(*std::move(started));
  run.client = ClientFor(*run.server);
  run.job = StartBigDetection(run.client.get(), &run.in_core);
  ASSERT_TRUE(AwaitEventOrEnd(run.in_core, run.job))
      << "the detection ended before its core ran: " << run.job.get().status();
}

TEST(ServiceLifecycleTest, SigtermDrainsARunningJobAndExitsZero) {
  RunningBigJob run;
  // A grace no detection of this mesh outlasts, on any machine: the drain
  // ends as soon as the job does, so it costs nothing when it works.
  ASSERT_NO_FATAL_FAILURE(StartBigJob("10m", run));
  ServerProcess* server = &*run.server;
  FeatureClient* client = run.client.get();
  server->SendSignal(SIGTERM);
  ASSERT_EQ(AwaitSample(MetricsPort(*server), "ridgeline_draining", 1), 1);
  // Draining: health says so (it is switched before the drain begins) and
  // new work is refused, retryably.
  absl::StatusOr<std::string> health = client->Health("", absl::Seconds(5));
  ASSERT_TRUE(health.ok()) << health.status();
  EXPECT_EQ(*health, "NOT_SERVING");
  const RawOutcome refused =
      RawDetect(PlainChannel(server->target()), Requests(SmallMesh()));
  EXPECT_EQ(refused.status.error_code(), grpc::StatusCode::UNAVAILABLE);
  // The running job finishes within the grace period.
  const absl::StatusOr<DetectionResult> result = run.job.get();
  EXPECT_TRUE(result.ok()) << result.status();
  EXPECT_EQ(server->WaitForExit(30), 0);
}

TEST(ServiceLifecycleTest, SigtermPastTheGraceCancelsCleanly) {
  RunningBigJob run;
  ASSERT_NO_FATAL_FAILURE(StartBigJob("0s", run));
  ServerProcess* server = &*run.server;
  server->SendSignal(SIGTERM);
  const absl::StatusOr<DetectionResult> result = run.job.get();
  EXPECT_EQ(result.status().code(), absl::StatusCode::kUnavailable)
      << result.status();
  EXPECT_EQ(server->WaitForExit(30), 0);
}

}  // namespace
}  // namespace ridgeline
