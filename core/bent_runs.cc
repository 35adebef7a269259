#include "core/bent_runs.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <utility>

#include "core/angles.h"
#include "core/edge_contrast.h"
#include "core/measures.h"
#include "core/straight_lines.h"

namespace ridgeline {
namespace {

using OpenMesh::VertexHandle;

// Where a line goes on at one of its ends: the least turning (radians)
// into an edge at that end folding within kSimilarRatio of the line's and
// going on within kAlongMaxDeg of straight (read past line points), and
// that edge; turn -1 (edge -1) when none does, or the end is a hub of more
// than kMaxScanValence edges.
struct GoingOn {
  double turn = -1;
  int edge = -1;
  // The axis the line turns about there (unit; zero when straight).
  OpenMesh::Vec3d axis{0, 0, 0};
};

// How the line arriving at `end` from `from`, folding `a`, goes on there.
GoingOn EndTurning(const TriMesh& mesh, const std::vector<double>& angle,
                   const std::vector<double>& face_angle, double a, int from,
                   int end) {
  const VertexHandle v(end);
  GoingOn best;
  if (static_cast<int>(mesh.valence(v)) > kMaxScanValence) return best;
  const double min_cos = std::cos(kAlongMaxDeg * kRadPerDeg);
  for (const auto h : mesh.voh_range(v)) {
    const int g = mesh.edge_handle(h).idx();
    const double b = angle[g];
    if (!(b * kSimilarRatio >= a && a * kSimilarRatio >= b)) continue;
    const int far = AlongLine(mesh, face_angle, end, g);
    if (far == from) continue;
    const double c =
        TurningCosine(mesh.point(VertexHandle(from)), mesh.point(v),
                      mesh.point(VertexHandle(far)));
    if (c < min_cos) continue;
    const double turn = std::acos(std::min(1.0, c));
    if (best.turn >= 0 && turn >= best.turn) continue;
    OpenMesh::Vec3d axis =
        OpenMesh::cross(mesh.point(v) - mesh.point(VertexHandle(from)),
                        mesh.point(VertexHandle(far)) - mesh.point(v));
    const double norm = axis.norm();
    best = {turn, g, norm > 0 ? axis / norm : OpenMesh::Vec3d(0, 0, 0)};
  }
  return best;
}

// Candidate c's line (header): how it goes on at each of its ends, and its
// chord (the line's length), past line points.
struct LineSteps {
  GoingOn end[2];
  double chord = 0;

  // The line's step along, radians: its larger end turning; 0 unless it
  // goes on at both ends (its own ends cut it at no tolerance) and bends
  // steadily, as an arc does: by kMinBentDeg or more, its ends' turnings
  // within kSimilarRatio of each other and about axes within kAlongMaxDeg
  // (walked from each end, an arc turns about opposite axes). Noise turns
  // a straight line by a few degrees each way at random.
  double Step() const {
    const double step = std::max(end[0].turn, end[1].turn);
    const double least = std::min(end[0].turn, end[1].turn);
    if (least < 0 || step < kMinBentDeg * kRadPerDeg ||
        step > kSimilarRatio * least ||
        -OpenMesh::dot(end[0].axis, end[1].axis) <
            std::cos(kAlongMaxDeg * kRadPerDeg)) {
      return 0;
    }
    return step;
  }
};

LineSteps StepsAlong(const TriMesh& mesh, int edge,
                     const std::vector<double>& angle,
                     const std::vector<double>& face_angle) {
  const auto h = mesh.halfedge_handle(TriMesh::EdgeHandle(edge), 0);
  const int u = mesh.from_vertex_handle(h).idx();
  const int v = mesh.to_vertex_handle(h).idx();
  const int ends[2] = {AlongLine(mesh, face_angle, v, edge),
                       AlongLine(mesh, face_angle, u, edge)};
  const double a = angle[edge];
  LineSteps s;
  s.end[0] = EndTurning(mesh, angle, face_angle, a, ends[1], ends[0]);
  s.end[1] = EndTurning(mesh, angle, face_angle, a, ends[0], ends[1]);
  s.chord =
      (mesh.point(VertexHandle(ends[0])) - mesh.point(VertexHandle(ends[1])))
          .norm();
  return s;
}

// Does candidate c, its line stepping `s` along, fold and stand off its
// chord kBentRunRatio times as far as its line's steps (header)?
bool IsBent(const RunCandidate& c, double a, const LineSteps& s) {
  const double step = s.Step();
  return step > 0 && a >= kBentRunRatio * step &&
         FacetSagitta(a, c.width) >=
             kBentRunRatio * FacetSagitta(step, s.chord);
}

// Takes into `taken` (ascending) every line of `lines` (with its steps
// `steps`, by position) that goes on at an end into a taken edge: a
// bent corner that runs on straight (the bent bar's leg) is the same
// crease. Until none is left so.
void ExtendAlongLines(const std::vector<const RunCandidate*>& lines,
                      const std::vector<LineSteps>& steps,
                      std::vector<int>& taken) {
  for (bool changed = !taken.empty(); changed;) {
    changed = false;
    std::vector<int> more;
    for (size_t i = 0; i < lines.size(); ++i) {
      const int e = lines[i]->edge;
      if (std::binary_search(taken.begin(), taken.end(), e)) continue;
      for (const GoingOn& g : steps[i].end) {
        if (g.edge >= 0 &&
            std::binary_search(taken.begin(), taken.end(), g.edge)) {
          more.push_back(e);
          break;
        }
      }
    }
    if (more.empty()) break;
    changed = true;
    taken.insert(taken.end(), more.begin(), more.end());
    std::sort(taken.begin(), taken.end());
  }
}

// Takes into `taken` (ascending) every line of `lines` (with its steps
// `steps`, by position) that is noisy (by `noisy_edge`; the clean ones
// were judged), bent itself and beside a taken like line across: one
// corner of a bent prism whose flats local noise flags, between corners
// that are clean.
void TakeNoisyBeside(const std::vector<const RunCandidate*>& lines,
                     const std::vector<LineSteps>& steps,
                     const std::vector<double>& angle,
                     const std::vector<uint8_t>& noisy_edge,
                     std::vector<int>& taken) {
  auto in = [&](int e) {
    return e >= 0 && std::binary_search(taken.begin(), taken.end(), e);
  };
  std::vector<int> more;
  for (size_t i = 0; i < lines.size(); ++i) {
    const RunCandidate& c = *lines[i];
    if (!noisy_edge[c.edge] || in(c.edge) ||
        !(in(c.side[0]) || in(c.side[1]))) {
      continue;
    }
    if (IsBent(c, angle[c.edge], steps[i])) more.push_back(c.edge);
  }
  taken.insert(taken.end(), more.begin(), more.end());
  std::sort(taken.begin(), taken.end());
}

}  // namespace

std::vector<int> BentRunEdges(const TriMesh& mesh,
                              const std::vector<RunCandidate>& candidates,
                              const std::vector<double>& angle,
                              const std::vector<double>& face_angle,
                              const std::vector<uint8_t>* noisy_edge,
                              double min_angle_rad) {
  // The candidates of theta_u or more with their steps (a noisy one may
  // only go on from a taken line, ExtendAlongLines); those on clean bent
  // lines; those of them taken.
  std::vector<const RunCandidate*> along;
  std::vector<LineSteps> steps;
  std::vector<RunCandidate> bent_lines;
  std::vector<int> out;
  for (const RunCandidate& c : candidates) {
    if (angle[c.edge] < min_angle_rad) continue;
    along.push_back(&c);
    steps.push_back(StepsAlong(mesh, c.edge, angle, face_angle));
    if ((noisy_edge != nullptr && (*noisy_edge)[c.edge]) ||
        steps.back().Step() <= 0) {
      continue;
    }
    bent_lines.push_back(c);
    if (IsBent(c, angle[c.edge], steps.back())) out.push_back(c.edge);
  }
  // A like line across that is not on a bent line (a bent bar's leg)
  // speaks neither way for the run.
  std::vector<int> judged;
  for (const RunCandidate& c : bent_lines) judged.push_back(c.edge);
  std::sort(judged.begin(), judged.end());
  std::vector<const RunCandidate*> lines;
  for (RunCandidate& c : bent_lines) {
    for (int& g : c.side) {
      if (g >= 0 && !std::binary_search(judged.begin(), judged.end(), g))
        g = -1;
    }
    lines.push_back(&c);
  }
  std::sort(out.begin(), out.end());
  KeepWholeRuns(lines, out);
  if (noisy_edge != nullptr)
    TakeNoisyBeside(along, steps, angle, *noisy_edge, out);
  ExtendAlongLines(along, steps, out);
  return out;
}

void DropBentRuns(const TriMesh& mesh,
                  const std::vector<RunCandidate>& candidates,
                  const std::vector<double>& angle,
                  const std::vector<double>& face_angle,
                  const std::vector<uint8_t>* noisy_edge, double min_angle_rad,
                  std::vector<int>& smooth_turning) {
  // Only the smooth-turning candidates can be bent runs' members.
  std::vector<RunCandidate> smooth;
  auto c = candidates.begin();
  for (int e : smooth_turning) {
    while (c != candidates.end() && c->edge < e) ++c;
    if (c != candidates.end() && c->edge == e) smooth.push_back(*c);
  }
  const std::vector<int> bent =
      BentRunEdges(mesh, smooth, angle, face_angle, noisy_edge, min_angle_rad);
  if (bent.empty()) return;
  std::vector<int> kept;
  std::set_difference(smooth_turning.begin(), smooth_turning.end(),
                      bent.begin(), bent.end(), std::back_inserter(kept));
  smooth_turning = std::move(kept);
}

}  // namespace ridgeline
