#ifndef RIDGELINE_SERVER_CALL_TIME_BOUNDS_H_
#define RIDGELINE_SERVER_CALL_TIME_BOUNDS_H_

#include <cstdint>

#include "absl/status/status.h"
#include "absl/time/time.h"
#include "server/server_options.h"

namespace ridgeline {

// The time bounds of one call's phases besides its deadline, so a client
// that stalls, drips or stops reading cannot hold an admission slot:
//   - upload idle: no request message for `upload_idle_timeout`;
//   - upload rate: past the first `upload_idle_timeout`, fewer bytes than
//     `min_upload_bytes_per_second` x (elapsed - upload_idle_timeout);
//   - write: one response write waiting longer than `write_timeout`.
// Not thread-safe: the call's lock guards it. O(1) per event and check.
class CallTimeBounds {
 public:
  CallTimeBounds(const ServerOptions& options, absl::Time start);

  // A request message of `bytes` (serialized) arrived at `now`.
  void OnMessage(int64_t bytes, absl::Time now);
  // A response write started at `now` / completed.
  void OnWriteStarted(absl::Time now);
  void OnWriteDone();

  // While receiving: OK, or DeadlineExceeded naming the bound (and its
  // flag) the upload broke.
  absl::Status CheckUpload(absl::Time now) const;
  // OK, or Cancelled naming --write_timeout if a write has waited too long.
  absl::Status CheckWrite(absl::Time now) const;

 private:
  const absl::Duration idle_timeout_;
  const int64_t min_bytes_per_second_;
  const absl::Duration write_timeout_;
  const absl::Time start_;
  absl::Time last_message_;
  int64_t received_bytes_ = 0;
  bool writing_ = false;
  absl::Time write_started_;
};

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_CALL_TIME_BOUNDS_H_
