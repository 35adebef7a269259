// ridgeline-attack-probe: measures what the hostile inputs that once took
// the server out of service cost now, one attack per process so the peak
// RSS is the attack's own:
//   ridgeline-attack-probe bomb   # < 1 KB Draco header declaring the most
//                                 # faces its size allows, through the
//                                 # server's decode path
//   ridgeline-attack-probe weld   # 80k distinct positions sharing one
//                                 # value of the old position hash
// Prints the outcome, wall time and peak RSS growth. Measures; asserts
// nothing (tests/server/service_hardening_test.cc and
// tests/core/vertex_weld_test.cc prove the behaviour).
#include <sys/resource.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include "absl/time/clock.h"
#include "core/vertex_weld.h"
#include "proto/draco_header.h"
#include "server/detect_job.h"
#include "tests/fixtures/hash_flood.h"
#include "tests/proto/draco_bombs.h"

namespace ridgeline {
namespace {

double PeakRssMiB() {
  rusage usage;
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

int Bomb() {
  constexpr size_t kBytes = 1000;
  const uint64_t most = kElementAllowance + kMaxElementsPerByte * kBytes;
  std::string bomb = EdgebreakerBomb(static_cast<uint32_t>(most));
  bomb.resize(kBytes, '\x55');  // Garbage where the symbols would be.
  const double rss_before = PeakRssMiB();
  const absl::Time start = absl::Now();
  double decode_seconds = 0;
  const absl::Status status =
      DecodeUploadedMesh(
          bomb, "",
          MeshLimits{20'000'000, 40'000'000, nullptr, RIDGELINE_DRACO_DECODER},
          &decode_seconds)
          .status();
  const double ms = absl::ToDoubleMilliseconds(absl::Now() - start);
  std::printf(
      "bomb: %zu bytes declaring %llu faces -> %s in %.1f ms, peak RSS "
      "+%.1f MiB\n  (%s)\n",
      bomb.size(), static_cast<unsigned long long>(most),
      absl::StatusCodeToString(status.code()).c_str(), ms,
      PeakRssMiB() - rss_before, std::string(status.message()).c_str());
  return 0;
}

int Weld() {
  constexpr int kPoints = 80'000;
  MeshArrays mesh;
  mesh.positions = OneBucketFlood(kPoints);
  const absl::Time start = absl::Now();
  WeldCost cost;
  WeldVertices(mesh, 0, &cost);
  std::printf(
      "weld: %d one-bucket positions -> %zu vertices in %.1f ms, %lld key "
      "comparisons (n log2 n = %.0f)\n",
      kPoints, mesh.positions.size(),
      absl::ToDoubleMilliseconds(absl::Now() - start),
      static_cast<long long>(cost.key_comparisons),
      kPoints * std::log2(kPoints));
  return 0;
}

}  // namespace
}  // namespace ridgeline

int main(int argc, char** argv) {
  const std::string what = argc > 1 ? argv[1] : "";
  if (what == "bomb") return ridgeline::Bomb();
  if (what == "weld") return ridgeline::Weld();
  std::fprintf(stderr, "usage: ridgeline-attack-probe bomb|weld\n");
  return 2;
}
