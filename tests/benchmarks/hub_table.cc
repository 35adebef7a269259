#include "tests/benchmarks/hub_table.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/crease_gaps.h"
#include "core/detect.h"
#include "core/detect_options.h"
#include "core/measures.h"
#include "core/mesh_intake.h"
#include "core/url_thresholds.h"
#include "core/vertex_strength.h"
#include "tests/benchmarks/bench_util.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

// CPU seconds of each stage of one DetectFeatures call on `mesh`, read at
// the progress reports that open each stage (and "done" at the end): a
// stage preempted by other work on the machine is not charged for the wait.
std::vector<StageTiming> StageCpuSeconds(const MeshArrays& mesh) {
  std::vector<StageTiming> stages;
  double opened = 0;
  RunControl control;
  control.progress = [&](std::string_view stage, double) {
    if (!stages.empty() && stages.back().stage == stage) return;
    const double now = ProcessCpuSeconds();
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

// A cone of k spokes from (0, 0, 1) to a pleated rim (radius 1 and 1 - 0.3
// of the rim spacing in turn), each split at its middle, and a flat base:
// every spoke half is a ridge or a valley of one face angle. With the outer
// halves as features, the middle ring is k open ends whose only sharp
// non-feature edge runs to the bare apex.
MeshArrays GapHubCone(
    int k, std::vector<std::pair<uint32_t, uint32_t>>& outer_halves) {
  MeshArrays m;
  m.positions.push_back({0, 0, 1});
  const double pleat = 0.3 * 2 * M_PI / k;
  for (int ring : {1, 2}) {
    for (int i = 0; i < k; ++i) {
      const double a = 2 * M_PI * i / k;
      const double r = (i % 2 ? 1 - pleat : 1.0) * ring / 2;
      m.positions.push_back({r * std::cos(a), r * std::sin(a), 1 - ring / 2.0});
    }
  }
  m.positions.push_back({0, 0, 0});
  const uint32_t n = static_cast<uint32_t>(k), centre = 2 * n + 1;
  outer_halves.clear();
  for (uint32_t i = 0; i < n; ++i) {
    const uint32_t mid = 1 + i, mid_next = 1 + (i + 1) % n;
    const uint32_t rim = mid + n, rim_next = mid_next + n;
    m.triangles.push_back({0, mid, mid_next});
    m.triangles.push_back({mid, rim, rim_next});
    m.triangles.push_back({mid, rim_next, mid_next});
    m.triangles.push_back({centre, rim_next, rim});
    outer_halves.push_back({mid, rim});
  }
  return m;
}

// CPU seconds of CreaseGapEdges on GapHubCone(k) (median of `reps`).
double GapHubSeconds(int k, int reps) {
  std::vector<std::pair<uint32_t, uint32_t>> outer;
  const MeshArrays arrays = GapHubCone(k, outer);
  absl::StatusOr<IntakeMesh> intake = BuildIntakeMesh(arrays);
  if (!intake.ok()) OrDie(std::move(intake), "intake");
  const MeshMeasures m =
      OrDie(ComputeMeasures(intake->mesh, intake->non_manifold_edge,
                            intake->normal_source_face),
            "measures");
  const TriMesh& mesh = intake->mesh;
  std::vector<int> copy(arrays.positions.size(), -1);  // Input -> mesh.
  for (size_t v = 0; v < intake->input_vertex.size(); ++v) {
    copy[intake->input_vertex[v]] = static_cast<int>(v);
  }
  std::vector<int> features;
  for (const auto& [a, b] : outer) {
    const auto h = mesh.find_halfedge(TriMesh::VertexHandle(copy[a]),
                                      TriMesh::VertexHandle(copy[b]));
    features.push_back(mesh.edge_handle(h).idx());
  }
  const UrlThresholds defect =
      ToDetectorThresholds(DetectOptions{}).angle_defect;
  std::vector<double> seconds;
  for (int r = 0; r < reps; ++r) {
    AngleDefectStrength strength(mesh, m.angle_defect, defect);
    const double start = ProcessCpuSeconds();
    CreaseGapEdges(mesh, m.face_normal, features, strength);
    seconds.push_back(ProcessCpuSeconds() - start);
  }
  return Median(seconds);
}

}  // namespace

MeshArrays NoisyHubCone(int k) {
  MeshArrays m = ConeMesh(k, 1.0);
  const double spacing = 2 * M_PI / k;
  uint64_t x = 20261223;  // A fixed LCG: the same cone every run.
  for (size_t i = 1; i <= static_cast<size_t>(k); ++i) {
    const double r = i % 2 ? 1 - 0.2 * spacing : 1.0;
    m.positions[i][0] *= r;
    m.positions[i][1] *= r;
    x = x * 6364136223846793005ull + 1442695040888963407ull;
    const double unit = static_cast<double>(x >> 11) / 9007199254740992.0;
    m.positions[i][2] += 0.2 * spacing * (2 * unit - 1);
  }
  return m;
}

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
  const char* kNames[] = {"cone", "star cone", "noisy star cone"};
  for (int kind = 0; kind < 3; ++kind) {
    std::fprintf(stderr, "timing hub %s...\n", kNames[kind]);
    auto cone = [&](int k) {
      return kind == 2 ? NoisyHubCone(k) : HubCone(k, kind == 1);
    };
    const std::vector<StageTiming> small =
        MedianStages(cone(kHubValence / 4), reps);
    const std::vector<StageTiming> large =
        MedianStages(cone(kHubValence), reps);
    std::printf(
        "\nhub: %s, apex valence %d and %d (%d and %d triangles)\n\n"
        "| stage | small cpu ms | large cpu ms | large/small "
        "|\n|---|---:|---:|---:|\n",
        kNames[kind], kHubValence / 4, kHubValence, kHubValence / 2,
        2 * kHubValence);
    for (size_t i = 0; i < small.size() && i < large.size(); ++i) {
      const double a = small[i].seconds, b = large[i].seconds;
      std::printf("| %s | %s | %s | %s |\n", large[i].stage.c_str(),
                  FormatMs(a).c_str(), FormatMs(b).c_str(),
                  FormatRatio(b, a).c_str());
      if (b >= 1e-3 && a > 0) worst = std::max(worst, b / a);
    }
  }
  std::fprintf(stderr, "timing crease gaps round a bare hub...\n");
  const double a = GapHubSeconds(kHubValence / 4, reps);
  const double b = GapHubSeconds(kHubValence, reps);
  std::printf(
      "\nhub: %d and %d open ends one edge from a bare apex (crease gaps "
      "alone)\n\n| stage | small cpu ms | large cpu ms | large/small "
      "|\n|---|---:|---:|---:|\n| crease_gaps | %s | %s | %s |\n",
      kHubValence / 4, kHubValence, FormatMs(a).c_str(), FormatMs(b).c_str(),
      FormatRatio(b, a).c_str());
  if (b >= 1e-3 && a > 0) worst = std::max(worst, b / a);
  return worst;
}

}  // namespace ridgeline
