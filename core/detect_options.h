#ifndef RIDGELINE_CORE_DETECT_OPTIONS_H_
#define RIDGELINE_CORE_DETECT_OPTIONS_H_

#include <vector>

#include "absl/status/status.h"
#include "absl/strings/string_view.h"

namespace ridgeline {

// The ten parameters of Jiao & Heath's url-thresholding (docs/DETECTOR.md,
// "Definitions"). Angles are in degrees here because callers and the paper
// think in degrees; the detector converts once. The defaults below are the
// ones every request gets unless it sets a field; this struct is the one
// place they live.
//
// Where Ridgeline's defaults depart from the paper's (Paper() keeps the
// paper's exactly): edge_angle_lower_deg is 30, not 15 (noise, see the
// field), and adaptive_rules with every one of `rules` (not among the
// paper's ten) is on: the rules for coarse and noisy CAD tessellations
// listed at the fields. The other nine values are the paper's.
// docs/DETECTOR.md, "Departures from the paper", says what each rule does and
// why.
struct DetectOptions {
  // Face angle A(e) between the two facet normals of an edge.
  double face_angle_upper_deg = 40.0;  // theta_u: strong on its own.
  double face_angle_lower_deg = 5.0;   // theta_l: strong relative to rivals.
  double face_angle_ratio = 4.0;       // r: signal/noise among rivals, >= 1.

  // Angle defect d(v) = b*pi - sum of facet angles at v.
  double angle_defect_upper_deg = 80.0;
  double angle_defect_lower_deg = 20.0;
  double angle_defect_ratio = 3.0;

  // Edge (turning) angle at a vertex inside a curve.
  double edge_angle_upper_deg = 80.0;
  // 30, not the paper's 15: moving vertices by 5% of the edge length (the
  // noisy fixtures) makes a smooth circle's turning angles reach
  // 20-25 degrees, and the relative rule then calls those vertices turns;
  // Paper() keeps 15.
  double edge_angle_lower_deg = 30.0;
  double edge_angle_ratio = 2.0;

  // l: a subcurve with fewer than b*l edges may be short-false.
  int short_length_edges = 6;

  // Ridgeline's departures from the paper for real CAD meshes, all at once:
  // false switches them all off, whatever `rules` says (Paper() is that
  // with the paper's edge_angle_lower_deg as well). Not in the paper's
  // table of ten.
  bool adaptive_rules = true;

  // Each of Ridgeline's rules on its own (docs/DETECTOR.md, "Departures
  // from the paper", says what each does and why, and which stage and file
  // runs it). A rule runs when adaptive_rules and its field are both true.
  struct Rules {
    // Noise judged per vertex from its neighbourhood (core/local_noise.h).
    // Off: no edge is noisy, so the three noisy rules below have nothing
    // to act on.
    bool local_noise = true;
    // With local_noise: a vertex whose star fits one smooth surface (a
    // clean unstructured mesh's vertices lie on it, noise moves them off)
    // does not count as alternating (core/star_fit.h).
    bool fitted_noise = true;
    // With local_noise: a vertex whose star repeats at two neighbours (a
    // ring of a clean revolved or swept surface) does not count as
    // alternating (core/regular_stars.h).
    bool regular_stars = true;
    // With local_noise: a vertex on a shallow crease (its sharp edges all
    // under theta_u) whose small edges bend one way on each side of the
    // crease does not count as alternating (core/local_noise.h).
    bool crease_sides = true;
    // Noisy edges judged by their angle averaged along straight lines
    // (core/line_smoothing.h).
    bool line_averaging = true;
    // Averaging walks go on round coarse curves along edges bending the
    // same way by kLineRoundMinDeg (core/line_smoothing.h).
    bool round_lines = true;
    // A noisy edge bending kGapMinDeg or more between two theta_u-strong
    // edges of its bend that go on from it (a chamfer crossing a small
    // round in one chord) keeps its face angle (core/sharp_line_gap.h).
    bool sharp_line_gaps = true;
    // A line of edges ended by corners at both ends within the averaging
    // window is averaged over itself (core/line_corners.h).
    bool corner_lines = true;
    // With line_averaging: a noisy edge whose faces two rings out on either
    // side fold by kRingFoldMinDeg, one side flat beyond it and both sides'
    // vertices off their fitted surfaces (noise, not a clean mesher's fold),
    // is raised to that fold, and a piece of such edges is short-false only
    // below kRingFoldShortEdges (core/ring_folds.h).
    bool ring_folds = true;
    // With line_averaging and crisp_seeds: a straight chain of noisy edges
    // whose two sides' strip normals, averaged along it, fold steadily well
    // above their noise, between flat sides, is raised to that fold, seeds
    // a curve that runs its length, and is short-false as a ring fold is
    // (core/strip_lines.h).
    bool strip_lines = true;
    // Curves arriving at a noisy vertex grow by the noisy rules
    // (core/noisy_growing.h).
    bool noisy_growing = true;
    // Crisp edges on noisy ground need kNoisyCrispMinDeg and a multiple of
    // the local median angle (core/edge_contrast.h).
    bool noisy_crisp_floor = true;
    // With noisy_crisp_floor, a noisy edge whose surface turns its way on
    // both sides over the next two parallel lines is not crisp
    // (core/turning_sides.h).
    bool turning_sides = true;
    // With noisy_crisp_floor, the fixed kNoisyCrispMinDeg comes down to
    // kCrispMinDeg where the noise is small (core/noise_amplitude.h).
    bool noise_scaled_floor = true;
    // Facet lines of coarse cylinders, cones and fillets are flat
    // (core/edge_contrast.h, core/smooth_turning.h).
    bool smooth_turning = true;
    // Crisp shallow creases seed curves as theta_u-strong edges do
    // (core/edge_contrast.h, core/curve_growing.h).
    bool crisp_seeds = true;
    // With crisp_seeds: a closed or long line of shallow creases, each
    // sharper than the facet lines on both sides of it together and than
    // every facet edge meeting it, seeds curves as crisp edges do, though
    // it fails crisp's single-edge contrast (core/crease_lines.h).
    bool crease_lines = true;
    // With crease_lines: a short straight one, each edge beside a flat that
    // a sharp crease bounds and sharper than its other side by 1.25, seeds
    // too when both its ends lie on theta_u-strong creases: a chamfer's
    // line between a face and a coarse curved surface (core/crease_lines.h).
    bool ended_lines = true;
    // With ended_lines: a side whose across neighbour bends the other way
    // by a like amount explains none of the edge's turning either, as a
    // flat does: a joggle's bend between a face and the ramp whose far bend
    // goes back (core/crease_lines.h).
    bool unlike_sides = true;
    // With ended_lines: an edge of such a line with flats up to sharp
    // creases on both sides (a slot cut into the face beside it) neither
    // makes nor breaks the line; one edge beside a flat must still make it
    // (core/crease_lines.h, flanked edges).
    bool flanked_edges = true;
    // With ended_lines: a piece of their edges with nothing beside them
    // that explains their turning (each side a flat up to a sharp crease,
    // or a bend going back) is where two planar faces meet, no rung
    // (core/crease_lines.h, sheet bends; core/falseness.h, IsRung).
    bool sheet_bends = true;
    // With ended_lines: the two lines of a chamfer one band wide, each
    // the other's across neighbour, whose far sides are a flat up to a
    // sharp crease and a bend going back (a trough's chamfer into the
    // top), are beside a flat, and no rungs (core/chamfer_bands.h).
    bool chamfer_bands = true;
    // With chamfer_bands: the two lines of a raised (or sunk) band whose
    // flanks both go back to quiet ground, a stamped bead's top lines, lie
    // on a chamfer band too (core/chamfer_bands.h, BeadBand).
    bool bead_bands = true;
    // With ended_lines: two sheet bends meeting at a corner (a pocket's
    // rim lines) are each other's next bend, not a transverse facet line
    // the bend must be sharper than (core/crease_lines.h, sheet corners).
    bool sheet_corners = true;
    // With sheet_bends and unlike_sides (it reads a bend going back, as
    // unlike sides do): the floor line of a wall one band wide whose rim
    // is a sheet bend, folding back by a like amount, is crisp (a sunk
    // pocket's drafted walls; core/step_floors.h).
    bool step_floors = true;
    // An edge between two broad planar faces of the part (planar patches
    // whose corners do not lie on two lines, as a facet's do) is no facet
    // line, and crisp when shallow (core/broad_flats.h).
    bool broad_flats = true;
    // A theta_u-strong edge across a crisp candidate excuses its contrast
    // only when it does not meet the candidate (core/edge_contrast.h).
    bool apart_strong_neighbours = true;
    // The face beside an edge that holds the edge's own line going on (a
    // disk fanned from its boundary) lies along it, not across: it shows
    // crisp's contrast no rival (core/edge_across.h).
    bool along_faces = true;
    // A like crease across a face far wider than the edge's straight line
    // is long, beside a sharp crease close on the other side, is the same
    // curve across a plane (a disk's far rim), no rival for crisp's
    // contrast (core/edge_contrast.h, FarAcrossPlane).
    bool far_rims = true;
    // With smooth_turning: a like edge across a wide band that is the
    // edge's own rim going round (a disk's far side) is no facet line
    // beside it (core/disk_rims.h).
    bool disk_rims = true;
    // With smooth_turning: an edge that folds, and stands off its chord,
    // twice as far as the mesh's typical facet line is a prism's corner
    // line, not smooth-turning (core/overfolded_runs.h).
    bool overfolded_runs = true;
    // With smooth_turning: an edge on a curved line that folds, and stands
    // off its chord, three times as far as the line steps along is a bent
    // prism's corner (a hex key's), not smooth-turning (core/bent_runs.h).
    bool bent_runs = true;
    // With smooth_turning: a clean middle folding at most 1 / sqrt(2) of both
    // its like neighbours (a turned part's chamfer line between the
    // chamfer's other line and a bore chamfer's) is no facet run's middle
    // (core/trough_middles.h).
    bool trough_middles = true;
    // With smooth_turning: a run's end with nothing of the round beyond it
    // that folds three times the half step a tangent line of the round
    // would (a wrench flat's line on a coarse shaft) is a crease, and no
    // like neighbour of the run (core/tangent_ends.h).
    bool tangent_ends = true;
    // With crisp_seeds: a closed circle of chords folding alike, in one
    // plane at one radius, that no facet run beside it outfolds, seeds a
    // curve however shallow (core/uniform_circles.h).
    bool uniform_circles = true;
    // With uniform_circles: a circle's chord whose like neighbour, bending
    // the same way one strip of facets across, is a facet line (noisy or
    // smooth-turning) is a ring of a round cut into strips (a dome from
    // its rim), not a crease, however wide the strip
    // (core/uniform_circles.h, NextFacetRing).
    bool next_facet_rings = true;
    // With crisp_seeds: a closed circle of edges whose two sides' vertices
    // lie, in the profile about its axis, on two straight lines meeting at
    // 5 degrees or more (two cones, cylinders or planes), and no round's
    // next facet ring beside it, seeds a curve whatever its chords read
    // (core/profile_circles.h).
    bool profile_circles = true;
    // With profile_circles: a profile circle folding theta_u or more (a
    // 45-degree chamfer's rim read far under its crease on a coarse mesh)
    // seeds a curve too, unless its rings turn as a round's
    // (core/profile_circles.h).
    bool steep_profile_circles = true;
    // With uniform_circles or profile_circles: an edge whose two faces have
    // every vertex on two coaxial circles found as creases is a facet line
    // of the band between them, no crease (core/circle_bands.h).
    bool circle_bands = true;
    // With profile_circles: an open arc of a profile circle, cut off at both
    // ends by edges of theta_u or more (a split collar's chamfer, a flatted
    // shaft's rim), seeds a curve as a closed one does
    // (core/profile_circles.h, ProfileArcs).
    bool profile_arcs = true;
    // With crisp_seeds: the two lines of a plane band across a cylinder
    // (a wrench flat), each folding 2.5 times the cylinder's next facet
    // line beyond it, seed curves: a chord that deep is no facet of that
    // cylinder (core/chord_flats.h).
    bool chord_flats = true;
    // With chord_flats: a line whose walk across the flat meets a hole or
    // pocket's sharp rim before the other line is judged on its own side
    // (core/chord_flats.h, holed flats).
    bool holed_flats = true;
    // With crisp_seeds: a crisp edge whose band (the faces reached across
    // edges below theta_u) lies on one cone or cylinder is a fold of its
    // facets, not crisp (core/revolved_folds.h).
    bool revolved_folds = true;
    // With revolved_folds: a band that lies on one cone or cylinder but
    // turns too little round its axis to tell is widened once and judged
    // again (core/revolved_folds.h, kRevolvedWideRings).
    bool wide_fold_bands = true;
    // A long-false curve most of whose edges' sides, each fitted as a
    // smooth surface of its own, meet at the edge's angle is a crease
    // between two curved surfaces, kept (core/fitted_creases.h).
    bool fitted_creases = true;
    // A grown piece most of whose edges' two sides fit one smooth surface
    // (their fitted tangents meet at a small share of the face angle) is a
    // fold of that surface's facets, dropped (core/smooth_folds.h).
    bool smooth_folds = true;
    // With smooth_folds: an edge whose line leaves it at a corner (its line
    // going on leaves the edge's plane more steeply than its face angle) is
    // not judged a smooth fold (core/smooth_folds.h).
    bool cornered_folds = true;
    // A curve the url rules stop goes on into the edge that continues its
    // shape: about its angle, turning as it turned (core/curve_continuation.h).
    bool curve_continuation = true;
    // A shallow crease framed by two broad flat faces bounded by sharp
    // creases is crisp wherever it ends (core/edge_contrast.h).
    bool framed_creases = true;
    // Strong in a curve looks two positions either side, not one, when
    // curves are broken (core/vertex_strength.h).
    bool wide_curve_strength = true;
    // A curve end where the grown curve turns sharply, with some angle
    // defect behind it, counts as strong for short-falseness
    // (core/turn_corners.h, core/falseness.h).
    bool turn_corners = true;
    // An end where three creases meet as three flat sectors (the angle
    // defect is the spherical excess of their face angles) counts as
    // strong for short-falseness (core/trihedral_corners.h).
    bool trihedral_corners = true;
    // With trihedral_corners: a vertex of three edges is judged by the
    // triangles beyond its three (core/trihedral_corners.h, far_sectors).
    bool three_edge_corners = true;
    // With trihedral_corners: the defect need only be kTrihedralMinDefectDeg,
    // not theta_l: the excess test is the evidence, and small chamfers
    // meet with small excess (core/trihedral_corners.h).
    bool small_defect_corners = true;
    // An end where three or more creases of 30 degrees or more, some below
    // theta_u, meet as flat sectors (the angle defect is the area of the
    // polygon of the sectors' normals) counts as strong for
    // short-falseness: a chamfered block's corners
    // (core/sector_corners.h).
    bool sector_corners = true;
    // An end where the grown curve turns by theta_u or more, at a vertex
    // of flat sectors one of whose creases is shallow (from 8 degrees: a
    // louvre wall's foot, 90 and 90 beside a 25-degree bend), counts as
    // strong for short-falseness (core/turned_sectors.h).
    bool turned_sectors = true;
    // A short piece of few, steep, theta_u-strong edges with no like
    // parallel edge beside it and a strong edge at each end is not
    // short-false, however few its edges (core/lone_crease.h).
    bool lone_creases = true;
    // With lone_creases (and second_look, which judges it): a short piece
    // that starts at a known feature with a lone crease and fades after it
    // (a corner line running into a fillet mitre) is not short
    // (core/lone_crease.h, IsLoneHead).
    bool lone_heads = true;
    // Equally sharp parallel curves are both kept by long-falseness
    // (core/falseness.h).
    bool parallel_curves = true;
    // With parallel_curves: a curve whose every edge is crisp (or of
    // kUniformCreaseDeg) is not long-false (core/falseness.h).
    bool crisp_curves = true;
    // Short weak pieces joining two known curves in their middles are false
    // (core/falseness.h, IsRung).
    bool rungs = true;
    // Long-falseness reads nearness past line points, as a 1-to-4 split
    // leaves it (core/falseness.h, IsLongFalse).
    bool near_past_lines = true;
    // The relaxed step's far end is read past line points, as a 1-to-4
    // split leaves it (core/curve_growing.h, GrowCurve).
    bool relaxed_past_lines = true;
    // A curve that reaches a corner of three or more theta_u-strong creases
    // ends there: it does not grow on into an edge below theta_u
    // (core/corner_stops.h).
    bool corner_stops = true;
    // A vertex strong in angle defect is compared with its neighbours past
    // line points, as a 1-to-4 split leaves them (core/vertex_strength.h).
    bool strength_past_lines = true;
    // A piece long in geometry (in median edge lengths) is not short-false
    // for having few edges (core/falseness.h, IsShortFalse).
    bool short_by_length = true;
    // With short_by_length: short-falseness and the second look count a
    // piece's edges past line points, as a 1-to-4 split leaves the count
    // as it was (core/piece_spans.h).
    bool piece_spans = true;
    // With short_by_length: a clean-ended piece's size is summed edge by
    // edge, each the larger of one and its length in median edges
    // (core/falseness.h, PieceSamples).
    bool edge_samples = true;
    // With edge_samples: a clean-ended piece that runs through line points
    // counts its samples per span (core/curve_detection.cc).
    bool samples_per_span = true;
    // Short pieces dropped before the curves ending at them were known are
    // judged again (core/second_look.h).
    bool second_look = true;
    // With second_look: on noisy ground, two dropped pieces of
    // short_length_edges or more that meet end to end, turning there, make
    // a corner (core/turned_ends.h).
    bool turned_ends = true;
    // With turned_ends: on clean ground too, where the third crease at the
    // corner is one shallow edge no rule seeds (core/turned_ends.h).
    bool clean_turned_ends = true;
    // Two open ends facing each other across a short path as sharp as the
    // curves are joined (core/crease_gaps.h).
    bool crease_gaps = true;
    // An edge sharp as the curves it joins, from one corner of the kept
    // curves to another, closes a face (core/corner_bridges.h).
    bool corner_bridges = true;
    // A shallow straight crease between two corners of kept curves, each a
    // corner of three flat sectors, is a feature (core/corner_connectors.h).
    bool corner_connectors = true;
    // With corner_connectors: a connector may end where three kept curves
    // meet whose defect they leave unexplained, or at a turn of two of
    // small defect (core/corner_connectors.h).
    bool junction_connectors = true;
    // With corner_connectors: two shallow creases that leave a rank-2
    // corner together, each a connector, are kept as a pair where the
    // corner's four sectors are flat (core/corner_connectors.h).
    bool paired_connectors = true;
    // With corner_connectors: a like crease across a plane, beside a sharp
    // crease on the other side, is no rival in the connectors' contrast, as
    // in crisp's (far_rims; core/corner_connectors.h).
    bool far_connectors = true;
    // With corner_connectors and paired_connectors: a connector may end at
    // an open end of a kept curve where it, one more shallow crease and the
    // kept edge meet as three flat sectors (|d| their excess); the two lines
    // are kept together or not at all (core/corner_connectors.h).
    bool open_connectors = true;
    // With corner_connectors: an end where the line and two kept curves
    // meet as three planar sectors (the rest of the star flat to a degree)
    // is a corner however small its defect, which is their excess
    // (core/corner_connectors.h).
    bool planar_connector_ends = true;
    // With corner_connectors: a rival across from a connector that is a
    // round's facet line, the round ending at the connector as at its
    // tangent line and folding there under a third of it, is no rival
    // (core/corner_connectors.h).
    bool round_rivals = true;
    // Rank-2 turns by edge angle alone, tips by theta_u, strength in the
    // merged curve two positions either side (core/feature_topology.h).
    bool topology_rules = true;
    // A rank-2 vertex on a cylinder whose facet edges were read as smooth
    // (inscribed cylinders, smooth_turning) is no turn: the curve through
    // it is the cylinder's rim (core/inscribed_cylinder.h).
    bool cylinder_rims = true;
    // An angle within kDesignedAngleTolerance (relatively) under a threshold
    // reaches it: theta_u, theta_l of all three groups and the crisp floor
    // kCrispMinDeg. A crease designed at a threshold's angle reads a hair
    // either side of it from float32 vertices (core/url_thresholds.h).
    bool designed_angles = true;

    friend bool operator==(const Rules& a, const Rules& b);
  };
  Rules rules;

  // Speed only, not a rule: curves arriving at a vertex of valence >= 64
  // find their continuation through a direction tree (core/hub_index.h)
  // instead of a scan of the star. Results are identical either way
  // (tests/core/detect_test.cc), so Paper() keeps it.
  bool hub_index = true;

  // The paper's values exactly, every rule off, as a named preset.
  static DetectOptions Paper();
  // Every field of Rules false.
  static Rules RulesOff();
  // Each field of Rules with its name (the field's own, e.g.
  // "second_look"), in declaration order.
  struct NamedRule {
    const char* name;
    bool Rules::*field;
  };
  static const std::vector<NamedRule>& RuleFields();

  friend bool operator==(const DetectOptions& a, const DetectOptions& b);
};

// OK, or InvalidArgument naming the first bad field and its value. Requires
// 0 < lower <= upper < 180 in every group, ratio >= 1 (finite), length >= 0.
absl::Status ValidateDetectOptions(const DetectOptions& options);

// Sets the rule called `name` (DetectOptions::RuleFields) to `on`, or
// InvalidArgument naming the unknown rule and the known ones.
absl::Status SetRule(absl::string_view name, bool on,
                     DetectOptions::Rules& rules);

}  // namespace ridgeline

#endif  // RIDGELINE_CORE_DETECT_OPTIONS_H_
