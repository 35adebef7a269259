#include "server/call_time_bounds.h"

#include "absl/strings/str_cat.h"

namespace ridgeline {

CallTimeBounds::CallTimeBounds(const ServerOptions& options, absl::Time start)
    : idle_timeout_(options.upload_idle_timeout),
      min_bytes_per_second_(options.min_upload_bytes_per_second),
      write_timeout_(options.write_timeout),
      start_(start),
      last_message_(start) {}

void CallTimeBounds::OnMessage(int64_t bytes, absl::Time now) {
  received_bytes_ += bytes;
  last_message_ = now;
}

void CallTimeBounds::OnWriteStarted(absl::Time now) {
  writing_ = true;
  write_started_ = now;
}

void CallTimeBounds::OnWriteDone() { writing_ = false; }

absl::Status CallTimeBounds::CheckUpload(absl::Time now) const {
  if (now - last_message_ > idle_timeout_) {
    return absl::DeadlineExceededError(absl::StrCat(
        "the upload sent nothing for ", absl::FormatDuration(idle_timeout_),
        " (--upload_idle_timeout)"));
  }
  const double paced_seconds =
      absl::ToDoubleSeconds(now - start_ - idle_timeout_);
  if (paced_seconds > 0 &&
      static_cast<double>(received_bytes_) <
          static_cast<double>(min_bytes_per_second_) * paced_seconds) {
    return absl::DeadlineExceededError(absl::StrCat(
        "the upload is too slow: ", received_bytes_, " bytes in ",
        absl::FormatDuration(absl::Trunc(now - start_, absl::Milliseconds(1))),
        ", below ", min_bytes_per_second_, " bytes/s after the first ",
        absl::FormatDuration(idle_timeout_), " (--min_upload_rate)"));
  }
  return absl::OkStatus();
}

absl::Status CallTimeBounds::CheckWrite(absl::Time now) const {
  if (!writing_ || now - write_started_ <= write_timeout_) {
    return absl::OkStatus();
  }
  return absl::CancelledError(absl::StrCat(
      "the client read no response for ", absl::FormatDuration(write_timeout_),
      " (--write_timeout); the server cancelled the call"));
}

}  // namespace ridgeline
