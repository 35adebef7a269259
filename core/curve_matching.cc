#include "core/curve_matching.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <tuple>
#include <utility>

#include "core/angles.h"
#include "core/curve_index.h"
#include "core/polyline.h"
#include "core/status_macros.h"

namespace ridgeline {
namespace {

// Edges within this much of a curve's strongest count as equally strong
// when choosing its test point (a CAD ridge has one angle all along).
constexpr double kStrengthTieRad = DegToRad(1.0);

// A curve's strength and test point.
struct Probe {
  double strength = 0;  // Face angle of its strongest edge, radians.
  double length = 0;    // Of its chain, length units.
  Vec3 point{};         // Midpoint of the chosen edge.
  double edge_length = 0;
};

// The test point is the midpoint of the strongest edge; among edges within
// kStrengthTieRad of it, the one nearest the chain's middle, so that a
// corner does not decide.
Probe MakeProbe(const MatchingMesh& mesh, const FeatureCurve& curve) {
  struct ChainEdge {
    uint32_t u, v;
    double angle;
  };
  std::vector<ChainEdge> edges;
  ForEachChainEdge(curve, [&](uint32_t u, uint32_t v) {
    edges.push_back(ChainEdge{u, v, mesh.FaceAngle(u, v)});
  });
  Probe probe;
  if (edges.empty()) return probe;
  const std::vector<Vec3>& pos = mesh.positions();
  for (const ChainEdge& e : edges) {
    probe.strength = std::max(probe.strength, e.angle);
    probe.length += Distance(pos[e.u], pos[e.v]);
  }
  const double middle = 0.5 * static_cast<double>(edges.size() - 1);
  size_t chosen = 0;
  double chosen_off = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < edges.size(); ++i) {
    if (edges[i].angle < probe.strength - kStrengthTieRad) continue;
    const double off = std::fabs(static_cast<double>(i) - middle);
    if (off < chosen_off) {
      chosen_off = off;
      chosen = i;
    }
  }
  const Vec3& u = pos[edges[chosen].u];
  const Vec3& v = pos[edges[chosen].v];
  probe.point = Lerp(u, v, 0.5);
  probe.edge_length = Distance(u, v);
  return probe;
}

// A curve waiting to be judged.
struct Candidate {
  int side;
  uint32_t curve;
  Probe probe;
};

// The curves of both meshes, strongest first, then longer.
std::vector<Candidate> StrongestFirst(
    const std::array<MatchingMesh*, 2>& meshes) {
  std::vector<Candidate> order;
  for (int s = 0; s < 2; ++s) {
    const std::vector<FeatureCurve>& curves = meshes[s]->curves();
    for (size_t c = 0; c < curves.size(); ++c) {
      order.push_back(Candidate{s, static_cast<uint32_t>(c),
                                MakeProbe(*meshes[s], curves[c])});
    }
  }
  auto key = [](const Candidate& x) {
    return std::make_tuple(-x.probe.strength, -x.probe.length, x.side, x.curve);
  };
  std::sort(
      order.begin(), order.end(),
      [&](const Candidate& x, const Candidate& y) { return key(x) < key(y); });
  return order;
}

enum class Outcome { kMatched, kPartnerTaken, kFalse };

// What the test of one curve decided.
struct Verdict {
  Outcome outcome = Outcome::kFalse;
  // Why it has no partner (kPartnerTaken, kFalse).
  UnmatchedReason reason = UnmatchedReason::kNoCurveWithinTolerance;
  int partner = -1;                // kMatched: the other mesh's curve.
  std::optional<double> distance;  // |p - q|_inf, once q was found.

  static Verdict False(UnmatchedReason why, std::optional<double> d) {
    return Verdict{Outcome::kFalse, why, -1, d};
  }
  static Verdict PartnerTaken(double d) {
    return Verdict{Outcome::kPartnerTaken, UnmatchedReason::kPartnerTaken, -1,
                   d};
  }
  static Verdict Matched(int partner, double d) {
    return Verdict{Outcome::kMatched, UnmatchedReason::kNoCurveWithinTolerance,
                   partner, d};
  }
};

// Everything one test looks at: the curve (gamma), its own mesh and the
// other's, and the partners chosen so far in the other mesh.
struct CurveUnderTest {
  const Candidate& candidate;
  const FeatureCurve& curve;
  const MatchingMesh& own_mesh;
  const CurveIndex& own_index;
  const CurveIndex& other_index;
  const std::vector<int>& other_partner;  // By curve; -1 when free.
};

// The paper's test of gamma against tau, the other mesh's curve nearest to
// gamma's test point p (q: the point of tau nearest to p).
Verdict Judge(const CurveUnderTest& gamma, double tolerance_rel) {
  const Probe& p = gamma.candidate.probe;
  const auto tau = gamma.other_index.Find(
      p.point, p.length, [&](int c) { return gamma.other_partner[c] >= 0; });
  if (!tau) {
    return Verdict::False(UnmatchedReason::kNoCurveWithinTolerance,
                          std::nullopt);
  }
  const double d = InfDistance(p.point, tau->point);
  if (d > tolerance_rel * std::max(p.edge_length, tau->edge_length)) {
    return Verdict::False(UnmatchedReason::kNoCurveWithinTolerance, d);
  }
  // Mutual: gamma is its own mesh's curve nearest to q (ties pass).
  const auto own =
      gamma.own_index.Find(tau->point, p.length, [](int) { return false; });
  const double own_d =
      Project(MakePolyline(gamma.curve, gamma.own_mesh.positions()), tau->point)
          .distance;
  if (own && own->curve != static_cast<int>(gamma.candidate.curve) &&
      own_d > own->distance) {
    return Verdict::False(UnmatchedReason::kCloserCurveInOwnMesh, d);
  }
  if (gamma.other_partner[tau->curve] >= 0) return Verdict::PartnerTaken(d);
  return Verdict::Matched(tau->curve, d);
}

UnmatchedCurve Unmatched(const FeatureCurve& curve, const Verdict& verdict) {
  UnmatchedCurve u;
  u.curve = curve;
  u.curve.front_corner.reset();
  u.curve.back_corner.reset();
  u.reason = verdict.reason;
  u.distance = verdict.distance;
  return u;
}

// What one pass over all curves found.
struct Pass {
  std::vector<CurvePair> pairs;
  std::array<std::vector<UnmatchedCurve>, 2> partner_taken;
  // The first curve found false (removed is set), and its side.
  std::optional<UnmatchedCurve> false_curve;
  int false_side = 0;
};

// Judges curves strongest first until one is false (or all are judged).
Pass RunPass(const std::array<MatchingMesh*, 2>& meshes, double tolerance_rel) {
  const CurveIndex index[2] = {
      CurveIndex(meshes[0]->positions(), meshes[0]->curves()),
      CurveIndex(meshes[1]->positions(), meshes[1]->curves())};
  std::vector<int> partner[2] = {
      std::vector<int>(meshes[0]->curves().size(), -1),
      std::vector<int>(meshes[1]->curves().size(), -1)};
  Pass pass;
  for (const Candidate& c : StrongestFirst(meshes)) {
    const int s = c.side, o = 1 - c.side;
    if (partner[s][c.curve] >= 0) continue;
    const FeatureCurve& curve = meshes[s]->curves()[c.curve];
    const Verdict verdict = Judge(
        CurveUnderTest{c, curve, *meshes[s], index[s], index[o], partner[o]},
        tolerance_rel);
    if (verdict.outcome == Outcome::kMatched) {
      const uint32_t other = static_cast<uint32_t>(verdict.partner);
      partner[s][c.curve] = verdict.partner;
      partner[o][other] = static_cast<int>(c.curve);
      pass.pairs.push_back(s == 0
                               ? CurvePair{c.curve, other, *verdict.distance}
                               : CurvePair{other, c.curve, *verdict.distance});
    } else if (verdict.outcome == Outcome::kPartnerTaken) {
      UnmatchedCurve kept = Unmatched(curve, verdict);
      kept.index = c.curve;
      pass.partner_taken[s].push_back(std::move(kept));
    } else {
      pass.false_curve = Unmatched(curve, verdict);
      pass.false_curve->removed = true;
      pass.false_side = s;
      return pass;
    }
  }
  return pass;
}

}  // namespace

absl::StatusOr<CurveMatching> MatchCurves(
    const std::array<MatchingMesh*, 2>& meshes,
    const std::array<MatchSide*, 2>& sides, double tolerance_rel,
    const StopToken* stop) {
  for (int64_t rounds = 1;; ++rounds) {
    RIDGELINE_RETURN_IF_ERROR(CheckStop(stop));
    Pass pass = RunPass(meshes, tolerance_rel);
    if (pass.false_curve) {
      const int s = pass.false_side;
      sides[s]->removed_edges +=
          meshes[s]->RemoveCurve(pass.false_curve->curve);
      sides[s]->unmatched_curves.push_back(*std::move(pass.false_curve));
      meshes[s]->RebuildTopology();
      continue;
    }
    for (int s = 0; s < 2; ++s) {
      for (UnmatchedCurve& u : pass.partner_taken[s]) {
        sides[s]->unmatched_curves.push_back(std::move(u));
      }
    }
    std::sort(pass.pairs.begin(), pass.pairs.end(),
              [](const CurvePair& x, const CurvePair& y) {
                return std::tie(x.curve_a, x.curve_b) <
                       std::tie(y.curve_a, y.curve_b);
              });
    return CurveMatching{std::move(pass.pairs), rounds};
  }
}

}  // namespace ridgeline
