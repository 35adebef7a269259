#include "tests/benchmarks/pass_pairs.h"

#include <string_view>
#include <utility>
#include <vector>

#include "absl/status/statusor.h"
#include "absl/strings/str_format.h"
#include "absl/time/clock.h"
#include "absl/time/time.h"
#include "core/detect.h"
#include "core/detect_options.h"
#include "core/measures.h"
#include "core/mesh_intake.h"
#include "tests/benchmarks/bench_util.h"

namespace ridgeline {
namespace {

struct PassPair {
  double intake = 0, measures = 0, detect = 0;
  double intake_cpu = 0, measures_cpu = 0, detect_cpu = 0;
  int64_t edges = 0;
};

// Wall and process CPU seconds of body() into `wall` and `cpu`.
template <typename Body>
void Time(const Body& body, double& wall, double& cpu) {
  const double cpu_start = ProcessCpuSeconds();
  const absl::Time start = absl::Now();
  body();
  wall = absl::ToDoubleSeconds(absl::Now() - start);
  cpu = ProcessCpuSeconds() - cpu_start;
}

// Intake then ComputeMeasures alone on its result.
void MeasuresAlone(const MeshArrays& arrays, PassPair& pair) {
  absl::StatusOr<IntakeMesh> built;
  Time([&] { built = BuildIntakeMesh(arrays); }, pair.intake, pair.intake_cpu);
  if (!built.ok()) OrDie(std::move(built), "intake");
  Time(
      [&] {
        OrDie(ComputeMeasures(built->mesh, built->non_manifold_edge,
                              built->normal_source_face),
              "measures");
      },
      pair.measures, pair.measures_cpu);
}

// A whole DetectFeatures, timed from the start of its own measures stage
// (its progress report) to its end: wall by its stage timings, CPU by the
// clock at that report.
void Detect(const MeshArrays& arrays, PassPair& pair) {
  double cpu_at_measures = 0;
  RunControl control;
  control.progress = [&](std::string_view stage, double) {
    if (stage == "measures") cpu_at_measures = ProcessCpuSeconds();
  };
  const DetectionResult result =
      OrDie(DetectFeatures(arrays, DetectOptions{}, control), "detect");
  pair.detect_cpu = ProcessCpuSeconds() - cpu_at_measures;
  pair.detect = 0;
  for (const StageTiming& t : result.timings) {
    if (t.stage != "intake") pair.detect += t.seconds;
  }
  pair.edges = static_cast<int64_t>(result.edges.size());
}

template <typename Get>
RatioSpread SpreadOf(const std::vector<PassPair>& pairs, const Get& ratio) {
  std::vector<double> v;
  for (const PassPair& p : pairs) v.push_back(ratio(p));
  return {Median(v), Quantile(v, 0.25), Quantile(v, 0.75), Quantile(v, 0),
          Quantile(v, 1)};
}

double MedianOf(const std::vector<PassPair>& pairs, double PassPair::*field) {
  std::vector<double> v;
  for (const PassPair& p : pairs) v.push_back(p.*field);
  return Median(v);
}

}  // namespace

PassTimes TimePasses(const MeshArrays& arrays, int pairs) {
  PassPair warm;
  MeasuresAlone(arrays, warm);
  Detect(arrays, warm);
  std::vector<PassPair> timed(static_cast<size_t>(pairs));
  PassTimes out;
  for (int p = 0; p < pairs; ++p) {
    PassPair& pair = timed[static_cast<size_t>(p)];
    if (p % 2 == 1) Detect(arrays, pair);
    MeasuresAlone(arrays, pair);
    if (p % 2 == 0) Detect(arrays, pair);
    absl::StrAppendFormat(&out.cpu_ratios, " %.2f",
                          pair.detect_cpu / pair.measures_cpu);
  }
  out.pairs = pairs;
  out.intake = MedianOf(timed, &PassPair::intake);
  out.measures = MedianOf(timed, &PassPair::measures);
  out.detect = MedianOf(timed, &PassPair::detect);
  out.intake_cpu = MedianOf(timed, &PassPair::intake_cpu);
  out.measures_cpu = MedianOf(timed, &PassPair::measures_cpu);
  out.detect_cpu = MedianOf(timed, &PassPair::detect_cpu);
  out.ratio =
      SpreadOf(timed, [](const PassPair& p) { return p.detect / p.measures; });
  out.ratio_cpu = SpreadOf(
      timed, [](const PassPair& p) { return p.detect_cpu / p.measures_cpu; });
  out.feature_edges = warm.edges;
  return out;
}

}  // namespace ridgeline
