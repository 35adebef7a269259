#ifndef RIDGELINE_SERVER_ADMISSION_GATE_H_
#define RIDGELINE_SERVER_ADMISSION_GATE_H_

#include <atomic>
#include <cstdint>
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
    ++admitted_;
    return true;
  }
  void Leave() {
    std::lock_guard<std::mutex> lock(mu_);
    --in_flight_;
  }
  int capacity() const { return capacity_; }
  // Requests admitted since construction.
  int64_t admitted() const {
    std::lock_guard<std::mutex> lock(mu_);
    return admitted_;
  }
  int in_flight() const {
    std::lock_guard<std::mutex> lock(mu_);
    return in_flight_;
  }

 private:
  const int capacity_;
  mutable std::mutex mu_;
  int in_flight_ = 0;
  int64_t admitted_ = 0;
};

// One request's place in an AdmissionGate. Release() gives it back once,
// however often it is called and from whichever thread: a reactor releases
// it as soon as its work is finished (a client that already holds its answer
// must not be refused while gRPC has yet to run OnDone), and again,
// harmlessly, in OnDone for calls that ended some other way.
class AdmissionSlot {
 public:
  AdmissionSlot() = default;
  AdmissionSlot(const AdmissionSlot&) = delete;
  AdmissionSlot& operator=(const AdmissionSlot&) = delete;
  ~AdmissionSlot() { Release(); }

  // True and holds a place in `gate` if it has room; false at capacity.
  bool TryHold(AdmissionGate& gate) {
    if (!gate.TryEnter()) return false;
    gate_.store(&gate);
    return true;
  }
  void Release() {
    if (AdmissionGate* gate = gate_.exchange(nullptr)) gate->Leave();
  }

 private:
  std::atomic<AdmissionGate*> gate_{nullptr};
};

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_ADMISSION_GATE_H_
