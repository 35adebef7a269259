#ifndef RIDGELINE_TESTS_SERVER_FAKE_STREAM_H_
#define RIDGELINE_TESTS_SERVER_FAKE_STREAM_H_

// gRPC's side of one Detect-shaped streaming call, played by the test:
// grpc::ServerCallbackReaderWriter is gRPC's own seam for a call's
// transport (BindReactor is protected there, so a subclass can bind the
// reactor; StartRead/Finish issued before the bind are replayed on it).
// The test delivers messages, ends the stream and completes writes; the
// fake records what the reactor wrote and how it finished.

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <utility>
#include <vector>

#include "grpcpp/grpcpp.h"
#include "gtest/gtest.h"
#include "ridgeline/v1/feature_service.pb.h"

namespace ridgeline {

// Long enough never to be reached when the call works; a broken call ends
// its wait this way and the test fails instead of hanging.
inline constexpr auto kHangGuard = std::chrono::seconds(50);

class FakeStream : public grpc::ServerCallbackReaderWriter<v1::DetectRequest,
                                                           v1::DetectResponse> {
 public:
  void Bind(
      grpc::ServerBidiReactor<v1::DetectRequest, v1::DetectResponse>* reactor) {
    reactor_ = reactor;
    BindReactor(reactor);
  }

  // gRPC's part: a message arrives for the pending read.
  void Deliver(const v1::DetectRequest& message) {
    v1::DetectRequest* target = nullptr;
    {
      std::lock_guard<std::mutex> lock(mu_);
      ASSERT_NE(read_target_, nullptr) << "no read pending";
      target = std::exchange(read_target_, nullptr);
    }
    *target = message;
    reactor_->OnReadDone(true);
  }
  // gRPC's part: the client closed its side.
  void EndOfStream() {
    {
      std::lock_guard<std::mutex> lock(mu_);
      ASSERT_NE(read_target_, nullptr) << "no read pending";
      read_target_ = nullptr;
    }
    reactor_->OnReadDone(false);
  }
  // gRPC's part: the oldest write went out (or failed).
  void CompleteWrite(bool ok = true) { reactor_->OnWriteDone(ok); }

  // Waits until `count` writes were started; returns them all.
  std::vector<v1::DetectResponse> WaitForWrites(size_t count) {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait_for(lock, kHangGuard, [&] { return writes_.size() >= count; });
    return writes_;
  }
  // Waits for the call's Finish; nullopt if it never came.
  std::optional<grpc::Status> WaitForFinish() {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait_for(lock, kHangGuard, [&] { return status_.has_value(); });
    return status_;
  }
  bool read_pending() {
    std::lock_guard<std::mutex> lock(mu_);
    return read_target_ != nullptr;
  }
  bool finished() {
    std::lock_guard<std::mutex> lock(mu_);
    return status_.has_value();
  }

  void Finish(grpc::Status s) override {
    std::lock_guard<std::mutex> lock(mu_);
    EXPECT_FALSE(status_.has_value()) << "finished twice";
    status_ = std::move(s);
    cv_.notify_all();
  }
  void SendInitialMetadata() override {}
  void Read(v1::DetectRequest* message) override {
    std::lock_guard<std::mutex> lock(mu_);
    EXPECT_EQ(read_target_, nullptr) << "two reads pending";
    read_target_ = message;
  }
  void Write(const v1::DetectResponse* message, grpc::WriteOptions) override {
    std::lock_guard<std::mutex> lock(mu_);
    EXPECT_FALSE(status_.has_value()) << "write after finish";
    writes_.push_back(*message);
    cv_.notify_all();
  }
  void WriteAndFinish(const v1::DetectResponse* message,
                      grpc::WriteOptions options, grpc::Status s) override {
    Write(message, options);
    Finish(std::move(s));
  }

 private:
  grpc::internal::ServerReactor* reactor() override { return reactor_; }
  void CallOnDone() override {}

  grpc::ServerBidiReactor<v1::DetectRequest, v1::DetectResponse>* reactor_ =
      nullptr;
  std::mutex mu_;
  std::condition_variable cv_;
  v1::DetectRequest* read_target_ = nullptr;
  std::vector<v1::DetectResponse> writes_;
  std::optional<grpc::Status> status_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_TESTS_SERVER_FAKE_STREAM_H_
