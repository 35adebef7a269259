#include "tests/benchmarks/hub_table.h"

#include <time.h>

#include <algorithm>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "core/detect.h"
#include "core/detect_options.h"
#include "tests/benchmarks/bench_util.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

// Precise CPU seconds of every thread of this process (getrusage counts
// in scheduler ticks on some kernels, too coarse for a 1 ms stage).
double PreciseCpuSeconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// CPU seconds of each stage of one DetectFeatures call on `mesh`, read at
// the progress reports that open each stage (and "done" at the end): a
// stage preempted by other work on the machine is not charged for the wait.
std::vector<StageTiming> StageCpuSeconds(const MeshArrays& mesh) {
  std::vector<StageTiming> stages;
  double opened = 0;
  RunControl control;
  control.progress = [&](std::string_view stage, double) {
    if (!stages.empty() && stages.back().stage == stage) return;
    const double now = PreciseCpuSeconds();
    if (!stages.empty()) stages.back().seconds = now - opened;
    opened = now;
    if (stage != "done") stages.push_back({std::string(stage), 0});
  };
  OrDie(DetectFeatures(mesh, DetectOptions{}, control), "detect");
  return stages;
}

// Median CPU seconds of each stage over `reps` detections of `mesh`.
std::vector<StageTiming> MedianStages(const MeshArrays& mesh, int reps) {
  std::vector<StageTiming> stages;
  std::vector<std::vector<double>> seconds;
  for (int r = 0; r < reps; ++r) {
    stages = StageCpuSeconds(mesh);
    seconds.resize(stages.size());
    for (size_t i = 0; i < stages.size(); ++i) {
      seconds[i].push_back(stages[i].seconds);
    }
  }
  for (size_t i = 0; i < stages.size(); ++i) {
    stages[i].seconds = Median(seconds[i]);
  }
  return stages;
}

}  // namespace

MeshArrays HubCone(int k, bool star) {
  MeshArrays m = ConeMesh(k, 1.0);
  for (size_t i = 1; star && i <= static_cast<size_t>(k); i += 2) {
    m.positions[i][0] *= 0.3;
    m.positions[i][1] *= 0.3;
  }
  return m;
}

// Both sizes are above kParallelMin (core/run_in_halves.h), so a stage
// that runs in halves does so on both, and times are CPU times, so neither
// a helper thread's start-up nor preemption on a loaded machine reads as a
// large ratio.
double PrintHubTable(int reps) {
  double worst = 0;
  for (bool star : {false, true}) {
    std::fprintf(stderr, "timing hub %s...\n", star ? "star cone" : "cone");
    const std::vector<StageTiming> small =
        MedianStages(HubCone(kHubValence / 4, star), reps);
    const std::vector<StageTiming> large =
        MedianStages(HubCone(kHubValence, star), reps);
    std::printf(
        "\nhub: %s, apex valence %d and %d (%d and %d triangles)\n\n"
        "| stage | small cpu ms | large cpu ms | large/small "
        "|\n|---|---:|---:|---:|\n",
        star ? "star cone" : "cone", kHubValence / 4, kHubValence,
        kHubValence / 2, 2 * kHubValence);
    for (size_t i = 0; i < small.size() && i < large.size(); ++i) {
      const double a = small[i].seconds, b = large[i].seconds;
      std::printf("| %s | %s | %s | %s |\n", large[i].stage.c_str(),
                  FormatMs(a).c_str(), FormatMs(b).c_str(),
                  FormatRatio(b, a).c_str());
      if (b >= 1e-3 && a > 0) worst = std::max(worst, b / a);
    }
  }
  return worst;
}

}  // namespace ridgeline
