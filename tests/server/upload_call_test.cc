// StreamingCall::AcceptIntoUpload, the Accept both reactors use: the
// shared header checks, the upload's own checks, and the declared bytes
// held against the memory budget from the header until the call finishes.
// A call with DetectUpload as its request stream, driven through the fake
// stream; the worker pool, gate and memory budget are the real ones.
#include <memory>
#include <string>
#include <utility>

#include "absl/synchronization/notification.h"
#include "gtest/gtest.h"
#include "server/detect_upload.h"
#include "server/streaming_call.h"
#include "tests/server/fake_stream.h"
#include "tests/server/request_builders.h"

namespace ridgeline {
namespace {

using Request = v1::DetectRequest;
using Response = v1::DetectResponse;

class UploadCall final : public StreamingCall<Request, Response> {
 public:
  UploadCall(grpc::CallbackServerContext* context, const CallServices& services,
             absl::Notification* job_ran)
      : StreamingCall(context, services, "test"),
        upload_(services.options->max_upload_bytes),
        job_ran_(job_ran) {
    Start();
  }

  const DetectJob& job() const { return job_; }  // After TakeJob.
  int64_t received_bytes() const { return log_.received_bytes; }

 private:
  ~UploadCall() override = default;

  absl::Status Accept(const Request& request) override {
    return AcceptIntoUpload(upload_, request);
  }
  absl::Status UploadComplete() override { return upload_.Complete(); }
  void TakeJob() override { job_ = upload_.TakeJob(); }
  grpc::Status RunJob(const RunControl&) override {
    job_ran_->Notify();
    return grpc::Status::OK;
  }

  DetectUpload upload_;
  DetectJob job_;
  absl::Notification* job_ran_;
};

Request Header(uint64_t total_bytes) {
  return DetectHeaderOf(total_bytes, "upload-1");
}

class UploadCallTest : public ::testing::Test {
 protected:
  UploadCallTest() {
    options_.queue_length = 0;
    options_.max_upload_bytes = 100;
    services_.options = &options_;
    services_.gate = &gate_;
    services_.draining = &draining_;
    services_.memory = &memory_;
    services_.metrics = &metrics_;
    services_.new_request_id = [] { return std::string("fresh-id"); };
    services_.register_call = [](LiveCall*) {};
    services_.unregister_call = [](LiveCall*) {};
    services_.pool = pool_.get();
    call_ = new UploadCall(&context_, services_, &job_ran_);
    stream_.Bind(call_);
  }
  ~UploadCallTest() override {
    pool_.reset();  // Joins: no worker still returns through the call.
    call_->OnDone();
  }

  ServerOptions options_;
  std::unique_ptr<WorkerPool> pool_ = std::make_unique<WorkerPool>(1);
  AdmissionGate gate_{1};
  std::atomic<bool> draining_{false};
  MemoryBudget memory_{64};
  ServerMetrics metrics_;
  CallServices services_;
  grpc::CallbackServerContext context_;
  FakeStream stream_;
  absl::Notification job_ran_;
  UploadCall* call_ = nullptr;
};

TEST_F(UploadCallTest, TheHeaderHoldsItsBytesUntilTheCallFinishes) {
  EXPECT_EQ(memory_.reserved(), 0);
  stream_.Deliver(Header(6));
  EXPECT_EQ(memory_.reserved(), 6);
  stream_.Deliver(DetectChunkOf("abc"));
  EXPECT_EQ(call_->received_bytes(), 3);
  stream_.Deliver(DetectChunkOf("def"));
  EXPECT_EQ(call_->received_bytes(), 6);
  stream_.EndOfStream();
  const std::optional<grpc::Status> status = stream_.WaitForFinish();
  ASSERT_TRUE(status.has_value());
  EXPECT_TRUE(status->ok()) << status->error_message();
  EXPECT_TRUE(job_ran_.HasBeenNotified());
  EXPECT_EQ(call_->job().encoded, "abcdef");
  EXPECT_EQ(memory_.reserved(), 0);
}

TEST_F(UploadCallTest, AHeaderOverTheBudgetEndsTheCallWithoutAJob) {
  stream_.Deliver(Header(65));  // Under --max_upload_bytes, over the budget.
  const std::optional<grpc::Status> status = stream_.WaitForFinish();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->error_code(), grpc::StatusCode::RESOURCE_EXHAUSTED);
  EXPECT_NE(status->error_message().find("--memory_budget"), std::string::npos)
      << status->error_message();
  EXPECT_FALSE(job_ran_.HasBeenNotified());
  EXPECT_EQ(memory_.reserved(), 0);
}

TEST_F(UploadCallTest, TheUploadsOwnChecksEndTheCall) {
  stream_.Deliver(Header(2));
  stream_.Deliver(DetectChunkOf("abc"));
  const std::optional<grpc::Status> status = stream_.WaitForFinish();
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(status->error_code(), grpc::StatusCode::INVALID_ARGUMENT);
  EXPECT_EQ(status->error_message(),
            "the chunks exceed the 2 bytes the header declared");
  EXPECT_EQ(call_->received_bytes(), 0);  // Only accepted chunks count.
  EXPECT_EQ(memory_.reserved(), 0);
}

TEST_F(UploadCallTest, TheSharedHeaderChecksComeFirst) {
  Request header = Header(0);  // Also a bad total: the encoding is told.
  header.mutable_header()->set_encoding(v1::MESH_ENCODING_UNSPECIFIED);
  stream_.Deliver(header);
  const std::optional<grpc::Status> status = stream_.WaitForFinish();
  ASSERT_TRUE(status.has_value());
  EXPECT_NE(status->error_message().find("only MESH_ENCODING_DRACO"),
            std::string::npos)
      << status->error_message();
  EXPECT_EQ(memory_.reserved(), 0);
}

}  // namespace
}  // namespace ridgeline
