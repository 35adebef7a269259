#include "server/memory_budget.h"

#include <utility>

#include "absl/strings/str_cat.h"

namespace ridgeline {
namespace {

std::string Mib(int64_t bytes) {
  return absl::StrCat((bytes + (1 << 20) - 1) >> 20, " MiB");
}

}  // namespace

int64_t DetectionMemoryEstimate(int64_t vertices, int64_t faces) {
  return faces * kDetectionBytesPerFace + vertices * kDetectionBytesPerVertex;
}

MemoryReservation::MemoryReservation(MemoryReservation&& other) noexcept
    : budget_(std::exchange(other.budget_, nullptr)),
      bytes_(std::exchange(other.bytes_, 0)) {}

MemoryReservation& MemoryReservation::operator=(
    MemoryReservation&& other) noexcept {
  if (this != &other) {
    Release();
    budget_ = std::exchange(other.budget_, nullptr);
    bytes_ = std::exchange(other.bytes_, 0);
  }
  return *this;
}

void MemoryReservation::Release() {
  if (budget_ != nullptr) budget_->Give(bytes_);
  budget_ = nullptr;
  bytes_ = 0;
}

absl::StatusOr<MemoryReservation> MemoryBudget::Reserve(
    int64_t bytes, absl::string_view what) {
  if (bytes > capacity_) {
    return absl::ResourceExhaustedError(
        absl::StrCat(what, " needs about ", Mib(bytes),
                     " of memory, more than this "
                     "server's whole budget of ",
                     Mib(capacity_), " (--memory_budget)"));
  }
  std::lock_guard<std::mutex> lock(mu_);
  if (reserved_ + bytes > capacity_) {
    return absl::ResourceExhaustedError(
        absl::StrCat(what, " needs about ", Mib(bytes), " of memory; ",
                     Mib(capacity_ - reserved_), " of the ", Mib(capacity_),
                     " budget are free now (--memory_budget); retry later"));
  }
  reserved_ += bytes;
  return MemoryReservation(this, bytes);
}

int64_t MemoryBudget::reserved() const {
  std::lock_guard<std::mutex> lock(mu_);
  return reserved_;
}

void MemoryBudget::Give(int64_t bytes) {
  std::lock_guard<std::mutex> lock(mu_);
  reserved_ -= bytes;
}

}  // namespace ridgeline
