#ifndef RIDGELINE_SERVER_ADMISSION_GATE_H_
#define RIDGELINE_SERVER_ADMISSION_GATE_H_

#include <mutex>

namespace ridgeline {

// Counts requests in flight (uploading, queued or detecting) against a fixed
// capacity, so overload is refused at once instead of piling up threads,
// memory or queue. Thread-safe.
class AdmissionGate {
 public:
  explicit AdmissionGate(int capacity) : capacity_(capacity) {}

  // True and counts the request if there is room; false at capacity.
  bool TryEnter() {
    std::lock_guard<std::mutex> lock(mu_);
    if (in_flight_ >= capacity_) return false;
    ++in_flight_;
    return true;
  }
  void Leave() {
    std::lock_guard<std::mutex> lock(mu_);
    --in_flight_;
  }
  int capacity() const { return capacity_; }
  int in_flight() const {
    std::lock_guard<std::mutex> lock(mu_);
    return in_flight_;
  }

 private:
  const int capacity_;
  mutable std::mutex mu_;
  int in_flight_ = 0;
};

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_ADMISSION_GATE_H_
