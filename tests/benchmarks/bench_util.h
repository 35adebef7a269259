#ifndef RIDGELINE_TESTS_BENCHMARKS_BENCH_UTIL_H_
#define RIDGELINE_TESTS_BENCHMARKS_BENCH_UTIL_H_

// Small helpers the benchmark tools share.

#include <sys/resource.h>
#include <time.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/str_format.h"
#include "core/mesh_arrays.h"

namespace ridgeline {

inline double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// User + system CPU seconds in `u`.
inline double CpuSeconds(const rusage& u) {
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// CPU seconds of every thread of this process so far, to the nanosecond
// (getrusage counts in scheduler ticks on some kernels, too coarse for a
// 1 ms stage).
inline double ProcessCpuSeconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The q-quantile (0 <= q <= 1) of `v`, linear between ranks; 0 if empty.
inline double Quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const double at = q * static_cast<double>(v.size() - 1);
  const size_t below = static_cast<size_t>(at);
  const size_t above = std::min(below + 1, v.size() - 1);
  return v[below] + (at - static_cast<double>(below)) * (v[above] - v[below]);
}

// Seconds as milliseconds with one decimal for a table; "-" when unmeasured.
inline std::string FormatMs(double seconds) {
  return seconds > 0 ? absl::StrFormat("%.1f", 1e3 * seconds) : "-";
}

// a / b with two decimals for a table; "-" when either is unmeasured.
inline std::string FormatRatio(double a, double b) {
  return a > 0 && b > 0 ? absl::StrFormat("%.2f", a / b) : "-";
}

// The value, or the error on stderr and exit(1): a benchmark has no use for
// a partial run.
template <typename T>
T OrDie(absl::StatusOr<T> value, const char* what) {
  if (!value.ok()) {
    std::fprintf(stderr, "%s: %s\n", what, value.status().ToString().c_str());
    std::exit(1);
  }
  return *std::move(value);
}

// The same mesh with vertex and face ids randomly permuted (fixed seed).
inline MeshArrays Shuffled(const MeshArrays& in, uint64_t seed) {
  std::mt19937_64 random(seed);
  std::vector<uint32_t> vertex_order(in.positions.size());
  std::iota(vertex_order.begin(), vertex_order.end(), 0u);
  std::shuffle(vertex_order.begin(), vertex_order.end(), random);
  std::vector<uint32_t> new_id(in.positions.size());
  MeshArrays out;
  out.positions.resize(in.positions.size());
  for (size_t i = 0; i < vertex_order.size(); ++i) {
    new_id[vertex_order[i]] = static_cast<uint32_t>(i);
    out.positions[i] = in.positions[vertex_order[i]];
  }
  out.triangles = in.triangles;
  std::shuffle(out.triangles.begin(), out.triangles.end(), random);
  for (auto& t : out.triangles) {
    for (uint32_t& v : t) v = new_id[v];
  }
  return out;
}

}  // namespace ridgeline

#endif  // RIDGELINE_TESTS_BENCHMARKS_BENCH_UTIL_H_
