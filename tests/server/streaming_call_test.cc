// StreamingCall driven without a network: a fake stream stands in for
// gRPC's side of the call (tests/server/fake_stream.h), and the test plays
// gRPC, completing reads and writes. The worker pool and the admission
// gate are the real ones.
#include "server/streaming_call.h"

#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "absl/synchronization/notification.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "core/status_macros.h"
#include "gtest/gtest.h"
#include "tests/server/fake_stream.h"
#include "tests/server/request_builders.h"

namespace ridgeline {
namespace {

using Request = v1::DetectRequest;
using Response = v1::DetectResponse;

// A minimal rpc on StreamingCall: a header (checked by the shared header
// rules), then chunks; the job is the test's.
class TestCall final : public StreamingCall<Request, Response> {
 public:
  using Job = std::function<grpc::Status(TestCall&, const RunControl&)>;

  TestCall(grpc::CallbackServerContext* context, const CallServices& services,
           Job job)
      : StreamingCall(context, services, "test"), job_(std::move(job)) {
    Start();
  }

  using StreamingCall::Enqueue;
  using StreamingCall::FailedJobStatus;
  const std::string& upload() const { return upload_; }  // After TakeJob.
  const std::string& request_id() const { return log_.request_id; }

 private:
  ~TestCall() override = default;

  absl::Status Accept(const Request& request) override {
    if (request.has_header()) {
      RIDGELINE_RETURN_IF_ERROR(
          AcceptHeaderBasics(have_header_, request.header().request_id(),
                             request.header().encoding()));
      have_header_ = true;
      return absl::OkStatus();
    }
    if (!have_header_) {
      return absl::InvalidArgumentError("the first message must be a header");
    }
    buffer_ += request.chunk();
    return absl::OkStatus();
  }
  absl::Status UploadComplete() override {
    if (!have_header_) return absl::InvalidArgumentError("no header");
    return absl::OkStatus();
  }
  void TakeJob() override { upload_ = std::move(buffer_); }
  grpc::Status RunJob(const RunControl& control) override {
    return job_(*this, control);
  }

  Job job_;
  bool have_header_ = false;
  std::string buffer_;
  std::string upload_;
};

// TestCall counts no bytes: a header declares none.
Request Header(const std::string& request_id = "req-1") {
  return DetectHeaderOf(0, request_id);
}
Response Progress(double fraction) {
  Response r;
  r.mutable_progress()->set_stage("stage");
  r.mutable_progress()->set_fraction(fraction);
  return r;
}
Response Summary() {
  Response r;
  r.mutable_summary()->set_request_id("done");
  return r;
}

class StreamingCallTest : public ::testing::Test {
 protected:
  StreamingCallTest() {
    options_.queue_length = 0;
    services_.options = &options_;
    services_.gate = &gate_;
    services_.draining = &draining_;
    services_.memory = &memory_;
    services_.metrics = &metrics_;
    services_.new_request_id = [] { return std::string("fresh-id"); };
    services_.register_call = [this](LiveCall*) { ++registered_; };
    services_.unregister_call = [this](LiveCall*) { --registered_; };
  }

  // Starts a call bound to `stream` (a fresh pool: each call ends with
  // EndCall, which joins the pool).
  TestCall* StartCall(TestCall::Job job = {}, FakeStream* stream = nullptr) {
    if (!job) {
      job = [](TestCall&, const RunControl&) { return grpc::Status::OK; };
    }
    if (pool_ == nullptr) pool_ = std::make_unique<WorkerPool>(1);
    services_.pool = pool_.get();
    auto* call = new TestCall(&context_, services_, std::move(job));
    (stream != nullptr ? stream : &stream_)->Bind(call);
    return call;
  }
  // Starts a call, uploads a header, and returns once its job has queued
  // `responses` (and returned OK); none of them is acknowledged yet.
  TestCall* CallWhoseJobWrites(std::vector<Response> responses) {
    absl::Notification job_done;
    TestCall* call = StartCall([&](TestCall& c, const RunControl&) {
      for (Response& r : responses) c.Enqueue(std::move(r));
      job_done.Notify();
      return grpc::Status::OK;
    });
    stream_.Deliver(Header());
    stream_.EndOfStream();
    job_done.WaitForNotification();
    return call;
  }
  // Ends the call as gRPC does: after the worker is done with it.
  void EndCall(TestCall* call) {
    pool_.reset();  // Joins: no worker still returns through the call.
    call->OnDone();
    EXPECT_EQ(registered_, 0);
    EXPECT_EQ(gate_.in_flight(), 0);
  }

  ServerOptions options_;
  std::unique_ptr<WorkerPool> pool_;
  AdmissionGate gate_{1};
  std::atomic<bool> draining_{false};
  MemoryBudget memory_{int64_t{1} << 30};
  ServerMetrics metrics_;
  int registered_ = 0;
  CallServices services_;
  grpc::CallbackServerContext context_;
  FakeStream stream_;
};

TEST_F(StreamingCallTest, UploadJobAndResponsesInOrder) {
  TestCall* call = StartCall([](TestCall& c, const RunControl&) {
    EXPECT_EQ(c.upload(), "abcdef");
    c.Enqueue(Summary());
    return grpc::Status::OK;
  });
  EXPECT_EQ(registered_, 1);
  EXPECT_EQ(gate_.in_flight(), 1);
  stream_.Deliver(Header());
  stream_.Deliver(DetectChunkOf("abc"));
  stream_.Deliver(DetectChunkOf("def"));
  stream_.EndOfStream();
  ASSERT_EQ(stream_.WaitForWrites(1).size(), 1u);
  stream_.CompleteWrite();
  const std::optional<grpc::Status> status = stream_.WaitForFinish();
  ASSERT_TRUE(status.has_value());
  EXPECT_TRUE(status->ok()) << status->error_message();
  EXPECT_EQ(stream_.WaitForWrites(1)[0].summary().request_id(), "done");
  EXPECT_EQ(call->request_id(), "req-1");
  EXPECT_EQ(gate_.in_flight(), 0);  // Released at the finish, not OnDone.
  EndCall(call);
}

// While one write is out, newer progress replaces older unsent progress;
// the rest goes out in order, and the finish waits for the last write.
TEST_F(StreamingCallTest, SlowReaderGetsOnlyTheNewestProgress) {
  TestCall* call = CallWhoseJobWrites(
      {Progress(0.1), Progress(0.2), Progress(0.3), Summary()});
  EXPECT_EQ(stream_.WaitForWrites(1).size(), 1u);
  stream_.CompleteWrite();
  stream_.CompleteWrite();
  EXPECT_FALSE(stream_.finished());
  stream_.CompleteWrite();
  ASSERT_TRUE(stream_.WaitForFinish().has_value());
  const std::vector<Response> writes = stream_.WaitForWrites(3);
  ASSERT_EQ(writes.size(), 3u);
  EXPECT_EQ(writes[0].progress().fraction(), 0.1);
  EXPECT_EQ(writes[1].progress().fraction(), 0.3);
  EXPECT_TRUE(writes[2].has_summary());
  EndCall(call);
}

TEST_F(StreamingCallTest, BadMessageEndsTheCallWithoutAJob) {
  bool ran = false;
  TestCall* call = StartCall([&](TestCall&, const RunControl&) {
    ran = true;
    return grpc::Status::OK;
  });
  stream_.Deliver(Header());
  stream_.Deliver(Header());
  const std::optional<grpc::Status> status = stream_.WaitForFinish();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(status->error_message(), "a second header arrived");
  EXPECT_FALSE(stream_.read_pending());
  EndCall(call);
  EXPECT_FALSE(ran);
}

TEST_F(StreamingCallTest, SharedHeaderRules) {
  Request other_encoding = Header();
  other_encoding.mutable_header()->set_encoding(v1::MeshEncoding(0));
  for (const Request& bad :
       {Header(std::string(200, 'x')), Header("tab\t"), other_encoding}) {
    SCOPED_TRACE(bad.DebugString());
    FakeStream stream;
    TestCall* call = StartCall({}, &stream);
    stream.Deliver(bad);
    const std::optional<grpc::Status> status = stream.WaitForFinish();
    ASSERT_TRUE(status.has_value());
    EXPECT_EQ(status->error_code(), grpc::StatusCode::INVALID_ARGUMENT);
    EndCall(call);
  }
}

TEST_F(StreamingCallTest, EmptyRequestIdGetsAFreshOne) {
  TestCall* call = StartCall();
  stream_.Deliver(Header(""));
  EXPECT_EQ(call->request_id(), "fresh-id");
  stream_.EndOfStream();
  ASSERT_TRUE(stream_.WaitForFinish().has_value());
  EndCall(call);
}

TEST_F(StreamingCallTest, FullGateRefusesBeforeReading) {
  ASSERT_TRUE(gate_.TryEnter());
  TestCall* call = StartCall();
  const std::optional<grpc::Status> status = stream_.WaitForFinish();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_FALSE(stream_.read_pending());
  gate_.Leave();
  EndCall(call);
}

TEST_F(StreamingCallTest, DrainingRefusesAndStopFinishesAnUpload) {
  draining_ = true;
  TestCall* refused = StartCall();
  std::optional<grpc::Status> status = stream_.WaitForFinish();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->error_code(), grpc::StatusCode::UNAVAILABLE);
  EndCall(refused);

  draining_ = false;
  FakeStream stream;
  TestCall* call = StartCall({}, &stream);
  stream.Deliver(Header());
  call->Stop();
  status = stream.WaitForFinish();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->error_code(), grpc::StatusCode::UNAVAILABLE);
  EndCall(call);
}

TEST_F(StreamingCallTest, CancelDuringUploadFinishesAtOnce) {
  TestCall* call = StartCall();
  stream_.Deliver(Header());
  call->OnCancel();
  const std::optional<grpc::Status> status = stream_.WaitForFinish();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->error_code(), grpc::StatusCode::CANCELLED);
  EndCall(call);
}

// Once the worker owns the call, a cancel only fires the job's stop token:
// the worker finishes the call when the job returns.
TEST_F(StreamingCallTest, CancelDuringTheJobStopsItAndTheWorkerFinishes) {
  absl::Notification job_started;
  absl::Notification cancelled;
  TestCall* call = StartCall([&](TestCall&, const RunControl& control) {
    job_started.Notify();
    cancelled.WaitForNotification();
    return ToGrpcStatus(control.stop->Check());
  });
  stream_.Deliver(Header());
  stream_.EndOfStream();
  job_started.WaitForNotification();
  call->OnCancel();
  EXPECT_FALSE(stream_.finished());
  cancelled.Notify();
  const std::optional<grpc::Status> status = stream_.WaitForFinish();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->error_code(), grpc::StatusCode::CANCELLED);
  EndCall(call);
}

TEST_F(StreamingCallTest, UploadPastItsDeadlineEnds) {
  options_.max_request_duration = absl::ZeroDuration();
  TestCall* call = StartCall();
  stream_.Deliver(Header());
  call->CheckDeadline(absl::InfinitePast());  // Before the deadline: no-op.
  EXPECT_FALSE(stream_.finished());
  call->CheckDeadline(absl::Now());
  const std::optional<grpc::Status> status = stream_.WaitForFinish();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->error_code(), grpc::StatusCode::DEADLINE_EXCEEDED);
  EndCall(call);
}

TEST_F(StreamingCallTest, ThrowingJobEndsInternal) {
  TestCall* call = StartCall([](TestCall&, const RunControl&) -> grpc::Status {
    throw std::runtime_error("boom");
  });
  stream_.Deliver(Header());
  stream_.EndOfStream();
  const std::optional<grpc::Status> status = stream_.WaitForFinish();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->error_code(), grpc::StatusCode::INTERNAL);
  EXPECT_EQ(status->error_message(), "internal error: boom");
  EndCall(call);
}

TEST_F(StreamingCallTest, EndOfStreamWithoutHeaderIsRefused) {
  TestCall* call = StartCall();
  stream_.EndOfStream();
  const std::optional<grpc::Status> status = stream_.WaitForFinish();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EndCall(call);
}

// A job cancelled because the server drains ends UNAVAILABLE (the client
// may retry elsewhere); any other failure keeps its own code.
TEST_F(StreamingCallTest, JobCancelledByTheDrainIsUnavailable) {
  TestCall* call = StartCall([this](TestCall& c, const RunControl&) {
    draining_ = true;
    c.Stop();  // The drain, past its grace, stops the running job.
    return c.FailedJobStatus(absl::CancelledError("stopped"), "detection");
  });
  stream_.Deliver(Header());
  stream_.EndOfStream();
  std::optional<grpc::Status> status = stream_.WaitForFinish();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->error_code(), grpc::StatusCode::UNAVAILABLE);
  EXPECT_EQ(status->error_message(),
            "the server shut down during the detection");
  EndCall(call);

  draining_ = false;
  FakeStream stream;
  call = StartCall(
      [](TestCall& c, const RunControl&) {
        return c.FailedJobStatus(absl::InvalidArgumentError("bad mesh"),
                                 "detection");
      },
      &stream);
  stream.Deliver(Header());
  stream.EndOfStream();
  status = stream.WaitForFinish();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EndCall(call);
}

// A failed write (the client is gone) drops what is still queued; the
// call still finishes once.
TEST_F(StreamingCallTest, FailedWriteDropsTheRestAndStillFinishes) {
  TestCall* call = CallWhoseJobWrites({Progress(0.1), Summary()});
  stream_.CompleteWrite(/*ok=*/false);
  ASSERT_TRUE(stream_.WaitForFinish().has_value());
  EXPECT_EQ(stream_.WaitForWrites(1).size(), 1u);
  EndCall(call);
}

}  // namespace
}  // namespace ridgeline
