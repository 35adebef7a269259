#ifndef RIDGELINE_TESTS_BENCHMARKS_PASS_PAIRS_H_
#define RIDGELINE_TESTS_BENCHMARKS_PASS_PAIRS_H_

// ridgeline-bench's intake, measures and detect columns, and the
// detect/measures ratio the speed target is judged on.
//
// The ratio is the paper's 1 + eps: what a whole detection costs against its
// one O(n) pass (ComputeMeasures: face normals, face angles, angle defects)
// on the same mesh. On a shared machine one reading of either pass moves by
// tens of percent from one second to the next (other work's cache and
// memory traffic, the second core free or not), and a ratio of two medians
// taken at different moments moved with it (1.06 to 1.40 between quiet runs
// of the same code). So the two passes are timed as pairs, back to back,
// nothing else running between them, and the ratio is read per pair: what
// slows the machine for a second slows both alike. The figure is the median
// of the pairs' ratios, with their quartiles and range so a reader can see
// whether it is settled.
//
// CPU time (every thread of the process) is the figure to judge by: the
// measures pass runs in two halves on two threads, while most of what
// follows it is serial, so its wall ratio reads higher the freer the second
// core is, i.e. it measures the machine's load as much as the detector.

#include <cstdint>
#include <string>

#include "core/mesh_arrays.h"

namespace ridgeline {

// Median, quartiles and range of a ratio over the pairs.
struct RatioSpread {
  double median = 0, low = 0, high = 0, min = 0, max = 0;
};

struct PassTimes {
  int pairs = 0;
  // Medians over the pairs, seconds: intake (BuildIntakeMesh), the
  // measures pass alone on its result, and a whole DetectFeatures from its
  // own measures stage to its end (the same stages as the measures pass
  // plus everything after it; not its intake).
  double intake = 0, measures = 0, detect = 0;
  // Process CPU seconds (every thread) of the same calls.
  double intake_cpu = 0, measures_cpu = 0, detect_cpu = 0;
  // detect / measures, per pair.
  RatioSpread ratio, ratio_cpu;
  int64_t feature_edges = 0;
  // Each pair's CPU ratio, for the progress log.
  std::string cpu_ratios;
};

// Times `pairs` pairs on `arrays` after one untimed pair (the heap grows to
// the detection's peak there, so no timed pair pays its first-touch page
// faults), alternating which of the two goes first so that neither always
// runs on the caches the other left.
PassTimes TimePasses(const MeshArrays& arrays, int pairs);

}  // namespace ridgeline

#endif  // RIDGELINE_TESTS_BENCHMARKS_PASS_PAIRS_H_
