#ifndef RIDGELINE_SERVER_MEMORY_BUDGET_H_
#define RIDGELINE_SERVER_MEMORY_BUDGET_H_

#include <cstdint>
#include <mutex>

#include "absl/status/statusor.h"
#include "absl/strings/string_view.h"

namespace ridgeline {

// Peak memory one detection holds (decoded arrays, OpenMesh's half-edge
// mesh, per-edge and per-vertex measures, curves), bytes per face: the
// bound tests/benchmarks/ridgeline_bench.cc holds peak RSS to from 1M
// triangles up. Vertices beyond the usual half of the face count (a mesh
// with unused points) cost their own share.
inline constexpr int64_t kDetectionBytesPerFace = 400;
inline constexpr int64_t kDetectionBytesPerVertex = 100;

// Bytes a detection of a mesh this size is expected to hold at its peak.
int64_t DetectionMemoryEstimate(int64_t vertices, int64_t faces);

class MemoryBudget;

// Bytes held against a MemoryBudget until released (or destroyed).
// Move-only.
class MemoryReservation {
 public:
  MemoryReservation() = default;
  MemoryReservation(MemoryReservation&& other) noexcept;
  MemoryReservation& operator=(MemoryReservation&& other) noexcept;
  ~MemoryReservation() { Release(); }

  void Release();
  int64_t bytes() const { return bytes_; }

 private:
  friend class MemoryBudget;
  MemoryReservation(MemoryBudget* budget, int64_t bytes)
      : budget_(budget), bytes_(bytes) {}

  MemoryBudget* budget_ = nullptr;
  int64_t bytes_ = 0;
};

// The memory the server lets requests hold at once (--memory_budget), so a
// request that cannot fit is refused instead of the process being
// OOM-killed with every other request in it. Thread-safe.
class MemoryBudget {
 public:
  explicit MemoryBudget(int64_t capacity_bytes) : capacity_(capacity_bytes) {}

  // Holds `bytes` for `what` (e.g. "the upload", "detecting 2000000
  // faces"). ResourceExhausted when they do not fit now; the message says
  // whether they never can (more than the whole budget) or the client may
  // retry later, and names --memory_budget.
  absl::StatusOr<MemoryReservation> Reserve(int64_t bytes,
                                            absl::string_view what);

  int64_t capacity() const { return capacity_; }
  int64_t reserved() const;

 private:
  friend class MemoryReservation;
  void Give(int64_t bytes);

  const int64_t capacity_;
  mutable std::mutex mu_;
  int64_t reserved_ = 0;
};

}  // namespace ridgeline

#endif  // RIDGELINE_SERVER_MEMORY_BUDGET_H_
