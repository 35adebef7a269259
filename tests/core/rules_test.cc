// Every one of Ridgeline's rules (DetectOptions::Rules) is live: on the
// accuracy suite's meshes, or else on a real CAD export outside the suite
// (tests/data/counter.unitsmm.stl, whose threads and rims are what crease
// gaps and rungs are for; tests/data/casting.off, whose flange holes' walls
// are crossed by a two-edge facet-line rung and whose fillets' facet lines
// are short counted past line points (piece spans); the OpenCASCADE hex nut of
// tests/data/kernel_exports, whose chamfer corners and circle are what
// trihedral corners and crisp curves are for; the holdout gear, whose teeth
// are lone creases; the holdout domed cylinder, whose 25-degree rim is a
// uniform circle (and a crease line: BackedUpRule below); plane_holes.obj, 82
// of whose 1362 edges go with turn corners; the OpenCASCADE flange, whose
// tilted chamfer circle needs curve continuation; the holdout ribbed bracket,
// whose rib toes are framed creases; the third holdout's thin chamfer cover,
// whose chamfer lines are a few long edges each and not short by length and
// whose corner patches are corner bridges; the third holdout's fine hex bolt,
// whose chamfer corners are vertices of three edges; its typical knob, whose
// flats are broad flats; its tapered spindle's gmsh mesh, whose groove bottom
// one triangle wide is cut into diagonals between the walls' creases, which
// apart strong neighbours keeps from being crisp; the holdout roof block,
// whose one-edge ridge joins two gable corners; the holdout coarse cone
// transition, whose 30-degree chamfer circle of 13 chords on noisy ground
// needs round lines; the fourth holdout's fine
// gusseted angle, whose gussets' chamfer corners have 19.5 degrees of
// defect, and its fine polygon flange, whose chamfer-corner lines end at
// junctions; its fine bearing housing, whose seat circles fit as
// creases; the fifth holdout's relative hole plate, whose steep chamfer's
// one-edge feet need each other as pairs; the holdout coarse domed
// cylinder, whose bottom rim sees its own far side across the bottom and
// needs disk rims; the fifth holdout's Delaunay flatted shaft, whose clean
// curved faces read as noise without fitted noise, and Delaunay grooved
// sleeve, whose facet folds fit one smooth surface and need smooth folds;
// the Delaunay handwheel needs either of those two, so neither alone; the
// sixth holdout's angular sprocket, whose chain chamfer crosses each tooth-tip
// round in one chord between sharp edges, a sharp line's gap; the seventh
// holdout's graded saddle block, whose cradle chamfer's top line is a short
// ended line between the end faces' outlines; the fifth
// holdout's Delaunay ribbed cap, whose facet circle on one surface of
// revolution is a revolved fold; the seventh holdout's graded flanged
// bushing, whose flange rim's fold bands must be widened; the eighth
// holdout's proportional socket screw, whose hex socket's corner lines are
// overfolded runs; the ninth holdout's gmsh joggle strap, whose bend lines
// have the ramp's other bend, going back, for an unlike side; the seventh
// holdout's loose flanged bushing, whose flange root round repeats its
// stars from vertex to vertex and is no noise; the chamfered box of
// tests/data/chamfered_blocks, whose chamfer lines end at sector corners;
// the sixth holdout's parallel slotted angle, whose two top bends see each
// other across the top face and need far connectors; the holdout coarse
// fillet block, whose pocket corner lines fade into mitres, lone heads; the
// twelfth holdout's coarse button head, whose dome's first facet ring is a
// round's, next facet rings; the sixth holdout's parallel taper gib, whose
// 8-degree crease reads a hair under the crisp floor, designed angles), or
// else on the analytic CAD fixtures under 1% noise (noise_amplitudes.h: at
// that amplitude the noise-scaled floor lets the 18-degree chamfer's ring
// ends seed it), turning it alone off changes the features. A rule that
// changes nothing anywhere is dead code or a switch that is not wired (what
// each rule buys: ridgeline-accuracy
// --rule_off).

#include <string>
#include <utility>
#include <vector>

#include "absl/status/status.h"
#include "absl/status/statusor.h"
#include "core/detect.h"
#include "core/mesh_file_reader.h"
#include "gtest/gtest.h"
#include "tests/fixtures/accuracy_suite.h"
#include "tests/fixtures/analytic_fixtures.h"
#include "tests/fixtures/fixture_transforms.h"
#include "tests/fixtures/noise_amplitudes.h"
#include "tests/fixtures/noise_seeds.h"

namespace ridgeline {
namespace {

bool SameFeatures(const DetectionResult& a, const DetectionResult& b) {
  if (a.edges.size() != b.edges.size() ||
      a.corners.size() != b.corners.size() ||
      a.curves.size() != b.curves.size()) {
    return false;
  }
  for (size_t i = 0; i < a.edges.size(); ++i) {
    if (a.edges[i].v0 != b.edges[i].v0 || a.edges[i].v1 != b.edges[i].v1) {
      return false;
    }
  }
  for (size_t i = 0; i < a.corners.size(); ++i) {
    if (a.corners[i].vertex != b.corners[i].vertex ||
        a.corners[i].kind != b.corners[i].kind) {
      return false;
    }
  }
  return true;
}

// The rules in `rules` whose turning off leaves `mesh`'s features as they
// are with every rule on.
std::vector<const DetectOptions::NamedRule*> RulesWithNoEffect(
    const MeshArrays& mesh, const std::string& name,
    const std::vector<const DetectOptions::NamedRule*>& rules) {
  std::vector<const DetectOptions::NamedRule*> still;
  if (rules.empty()) return still;
  const auto defaults = DetectFeatures(mesh, DetectOptions{});
  EXPECT_TRUE(defaults.ok()) << name << ": " << defaults.status();
  if (!defaults.ok()) return rules;
  for (const DetectOptions::NamedRule* r : rules) {
    DetectOptions options;
    options.rules.*r->field = false;
    const auto off = DetectFeatures(mesh, options);
    EXPECT_TRUE(off.ok()) << name << ": " << off.status();
    if (!off.ok() || SameFeatures(*defaults, *off)) still.push_back(r);
  }
  return still;
}

// A rule whose every case another rule now also finds: it is a fallback,
// live only with that other rule off. uniform_circles (core/uniform_circles.h)
// seeds the holdout domed cylinder's 25-degree rim, which crease_lines alone
// found before; crease_lines is kept for shallow creases that are not closed
// circles, which uniform_circles cannot see. revolved_folds
// (core/revolved_folds.h) also finds the groove-bottom diagonals of the gmsh
// tapered spindle (a cylinder band between two wall creases), which
// apart_strong_neighbours alone kept from being crisp, and the Delaunay
// grooved sleeve's bore folds, which smooth_folds alone dropped; both are
// kept for bands that are no surface of revolution. profile_circles
// (core/profile_circles.h), split-invariant, finds the 60-degree-chamfered
// boss's shallow rim on its 1-to-4 split export, which far_rims alone kept
// crisp; far_rims is kept for rims no profile circle is (an open arc, a
// side that is no line in the profile).
// sector_corners backs up the trihedral corner rules (below).
struct BackedUpRule {
  const char* rule;
  const char* backup;  // The rule that also finds its cases.
  const char* mesh;    // Under RIDGELINE_TEST_DATA_DIR, or a suite case.
  // A third rule that also finds the case, off in both runs (null: none).
  const char* also_off = nullptr;
};
const BackedUpRule kBackedUp[] = {
    {"crease_lines", "uniform_circles",
     "/cad_holdout/domed_cylinder_typical.stl"},
    {"apart_strong_neighbours", "revolved_folds",
     "/cad_holdout3/tapered_spindle_gmsh.stl"},
    {"smooth_folds", "revolved_folds",
     "/cad_holdout5/grooved_sleeve_delaunay.stl"},
    {"far_rims", "profile_circles", "export_boss_48_k4_c60_x4"},
    // sector_corners (core/sector_corners.h) asks of any three to six
    // creases of 30 degrees or more what trihedral corners ask of exactly
    // three of theta_u, with the far-edge evidence of a three-edge vertex
    // and the 8-degree defect floor: it finds every trihedral corner
    // again. The trihedral rule and its two refinements are kept as the
    // narrower test, and live with sector_corners off.
    {"trihedral_corners", "sector_corners",
     "/kernel_exports/hex_nut_typical.stl"},
    {"three_edge_corners", "sector_corners", "/cad_holdout3/hex_bolt_fine.stl"},
    // turned_sectors (core/turned_sectors.h) asks the sector test, with a
    // lower crease floor, at the ends where a curve turns sharply: the
    // chamfered box's corners are such ends. sector_corners is kept for
    // the corners a curve reaches without turning (its own end, or a
    // crease going on straight through).
    {"sector_corners", "turned_sectors",
     "/chamfered_blocks/chamfer_box_coarse.stl"},
    // turned_sectors (core/turned_sectors.h) asks the sector test too,
    // with a lower crease floor, where the curve turns sharply: the
    // gusset's chamfer ends are such turns, so it is off in both runs.
    {"small_defect_corners", "sector_corners",
     "/cad_holdout4/gusseted_angle_fine.stl", "turned_sectors"},
    // tangent_ends (core/tangent_ends.h) reads the tube end's 60-degree rim
    // chamfer line as no tangent end of the run through the 30-degree line
    // (it folds 3.7 times its share, beside the outer wall), so the 30 is
    // no middle there either: trough middles' one case. The trough rule is
    // kept as the narrower test (a trough's neighbours need no flat beyond
    // them) and lives with tangent_ends off.
    {"trough_middles", "tangent_ends", "/turned_chamfers/tube_end_chordal.stl"},
};

bool IsBackedUp(const std::string& name) {
  for (const BackedUpRule& b : kBackedUp) {
    if (name == b.rule) return true;
  }
  return false;
}

bool* RuleField(DetectOptions& options, const std::string& name) {
  for (const auto& r : DetectOptions::RuleFields()) {
    if (r.name == name) return &(options.rules.*r.field);
  }
  ADD_FAILURE() << "no rule " << name;
  return nullptr;
}

// The mesh of b: a file under RIDGELINE_TEST_DATA_DIR or a suite case.
absl::StatusOr<MeshArrays> BackedUpMesh(const BackedUpRule& b) {
  if (b.mesh[0] == '/') {
    return ReadMeshFile(std::string(RIDGELINE_TEST_DATA_DIR) + b.mesh);
  }
  auto suite = BuildAccuracySuite(RIDGELINE_TEST_DATA_DIR);
  if (!suite.ok()) return suite.status();
  for (AccuracyCase& c : *suite) {
    if (c.name == b.mesh) return std::move(c.mesh);
  }
  return absl::NotFoundError(b.mesh);
}

TEST(RulesTest, BackedUpRulesMatterWithTheirBackupOff) {
  for (const BackedUpRule& b : kBackedUp) {
    const auto mesh = BackedUpMesh(b);
    ASSERT_TRUE(mesh.ok()) << mesh.status();
    DetectOptions without_backup, without_both;
    bool* backup = RuleField(without_backup, b.backup);
    bool* backup2 = RuleField(without_both, b.backup);
    bool* rule = RuleField(without_both, b.rule);
    ASSERT_TRUE(backup && backup2 && rule);
    *backup = *backup2 = *rule = false;
    if (b.also_off != nullptr) {
      bool* one_also = RuleField(without_backup, b.also_off);
      bool* both_also = RuleField(without_both, b.also_off);
      ASSERT_TRUE(one_also && both_also);
      *one_also = *both_also = false;
    }
    const auto one = DetectFeatures(*mesh, without_backup);
    const auto both = DetectFeatures(*mesh, without_both);
    ASSERT_TRUE(one.ok() && both.ok());
    EXPECT_FALSE(SameFeatures(*one, *both)) << b.rule << " on " << b.mesh;
  }
}

TEST(RulesTest, EveryRuleOffChangesSomeCase) {
  auto suite = BuildAccuracySuite(RIDGELINE_TEST_DATA_DIR);
  ASSERT_TRUE(suite.ok()) << suite.status();
  std::vector<const DetectOptions::NamedRule*> untested;
  for (const auto& r : DetectOptions::RuleFields()) {
    if (!IsBackedUp(r.name)) untested.push_back(&r);
  }
  // Case by case, so that the test stops as soon as every rule has shown
  // that it matters.
  for (const AccuracyCase& c : *suite) {
    untested = RulesWithNoEffect(c.mesh, c.name, untested);
  }
  const std::string dir = RIDGELINE_TEST_DATA_DIR;
  const std::vector<std::string> outside = {
      // turned_sectors (first: no suite case shows it, so every case
      // before it runs it once more): the louvres' far-end wall feet, two
      // 90-degree
      // creases beside the 25-degree bend where the wall's outline folds
      // back.
      dir + "/cad_holdout12/louvred_panel_chordal.stl",
      dir + "/counter.unitsmm.stl", dir + "/casting.off",
      dir + "/kernel_exports/hex_nut_typical.stl",
      dir + "/cad_holdout/gear_typical.stl",
      dir + "/cad_holdout/domed_cylinder_typical.stl", dir + "/plane_holes.obj",
      dir + "/kernel_exports/flange_typical.stl",
      dir + "/cad_holdout/ribbed_bracket_typical.stl",
      dir + "/cad_holdout3/thin_chamfer_cover_typical.stl",
      dir + "/cad_holdout3/hex_bolt_fine.stl",
      dir + "/cad_holdout3/knob_typical.stl",
      dir + "/cad_holdout3/tapered_spindle_gmsh.stl",
      dir + "/cad_holdout/roof_block_typical.stl",
      dir + "/cad_holdout/cone_transition_coarse.stl",
      // circle_bands: the chamfer diagonals between its 13- and 14-chord
      // rims.
      dir + "/cad_holdout/pulley_coarse.stl",
      dir + "/cad_holdout4/gusseted_angle_fine.stl",
      dir + "/cad_holdout4/polygon_flange_fine.stl",
      dir + "/cad_holdout4/bearing_housing_fine.stl",
      // fitted_creases keeps 72 edges here; no mesh above shows it once
      // uniform circles may have noisy chords and grow round themselves.
      dir + "/cad_holdout4/bearing_housing_typical.stl",
      dir + "/cad_holdout5/hole_sizes_relative.stl",
      dir + "/cad_holdout/domed_cylinder_coarse.stl",
      dir + "/cad_holdout5/flatted_shaft_delaunay.stl",
      dir + "/cad_holdout5/grooved_sleeve_delaunay.stl",
      dir + "/cad_holdout6/sprocket_angular.stl",
      dir + "/cad_holdout7/saddle_block_graded.stl",
      dir + "/cad_holdout5/ribbed_cap_delaunay.stl",
      dir + "/cad_holdout7/flanged_bushing_graded.stl",
      // profile_circles: the loose arbor's 10-degree taper circle.
      dir + "/cad_holdout7/taper_arbor_loose.stl",
      dir + "/cad_holdout8/socket_screw_proportional.stl",
      // unlike_sides: the strap's joggle bends, each beside the ramp's
      // other bend going back.
      dir + "/cad_holdout9/joggle_strap_curvature.stl",
      // flanked_edges: the tab's 35-degree bend line, its middle edge
      // between the slot's end and the free end's outline.
      dir + "/cad_holdout10/bent_tab_curvature.stl",
      // sheet_bends: the strap's BRepMesh bends, one edge from one side
      // outline to the other (rungs by their ends).
      dir + "/cad_holdout9/joggle_strap_chordal.stl",
      // regular_stars: the loose bushing's flange root round.
      dir + "/cad_holdout7/flanged_bushing_loose.stl",
      // sector_corners: the chamfered box's corners, where two 45-degree
      // chamfer lines meet two 35.3-degree corner-triangle edges.
      dir + "/chamfered_blocks/chamfer_box_coarse.stl",
      // far_connectors: the upright's two 30-degree bends, each the
      // other's like rival across the top face.
      dir + "/cad_holdout6/slotted_angle_parallel.stl",
      // chord_flats: the dead centre's four 26-degree wrench-flat lines.
      dir + "/cad_holdout9/dead_center_chordal.stl",

      // corner_stops: the coarse slotted nut's slot wall lines, grown on
      // past the slot floor's corners into facet lines of the bore.
      dir + "/turned_chamfers/slotted_nut_30x4_dialog.stl",
      // lone_heads: the fillet block's pocket corner lines, each a
      // 90-degree edge running on into a fading mitre.
      dir + "/cad_holdout/fillet_sizes_coarse.stl",
      // tangent_ends: the upright's 60-degree corner-cut lines, which no
      // round of its 30-degree bends' curvature ends in.
      dir + "/cad_holdout6/slotted_angle_angular.stl",
      // next_facet_rings: the coarse button head's dome ring beside its
      // noisy next facet ring, no circle.
      dir + "/cad_holdout12/button_head_screw_coarse.stl",
      // designed_angles: the gib's 8-degree crease, one of whose four
      // edges reads 7.9999985, a hair under the crisp floor.
      dir + "/cad_holdout6/taper_gib_parallel.stl"};
  for (const std::string& file : outside) {
    if (untested.empty()) break;
    const auto mesh = ReadMeshFile(file);
    ASSERT_TRUE(mesh.ok()) << mesh.status();
    untested = RulesWithNoEffect(*mesh, file, untested);
  }
  // As RunNoiseAmplitudes numbers its seeds: fixture k takes seed + k. Over
  // its seeds, not the default one alone: with corner_lines
  // (core/line_corners.h) noise_scaled_floor changes no fixture of the
  // default seed at 1%, but still 22 ring edges over the eight.
  for (const uint64_t first : kNoiseSeeds) {
    uint64_t seed = first;
    for (const Fixture& f : CadFixtures()) {
      if (untested.empty()) break;
      const Fixture noisy = WithNormalNoise(f, kNoiseAmplitudes[0], seed++);
      untested = RulesWithNoEffect(noisy.mesh, noisy.name, untested);
    }
  }
  // relaxed_past_lines (core/curve_growing.h) need change no whole mesh:
  // split 1-to-4, block's rounded box edges reach their corners with it.
  if (!untested.empty()) {
    const auto block = ReadMeshFile(dir + "/block.off");
    ASSERT_TRUE(block.ok()) << block.status();
    untested = RulesWithNoEffect(MidpointSubdivide(*block).mesh,
                                 "block.off split 1-to-4", untested);
  }
  // near_past_lines (core/falseness.h) need change no whole mesh: split
  // 1-to-4, crank's facet arc beside its gear rim is long-false with it.
  if (!untested.empty()) {
    const auto crank = ReadMeshFile(dir + "/crank.off");
    ASSERT_TRUE(crank.ok()) << crank.status();
    untested = RulesWithNoEffect(MidpointSubdivide(*crank).mesh,
                                 "crank.off split 1-to-4", untested);
  }
  // turning_sides (core/turning_sides.h) changes no 1% fixture: its
  // witness is the 5% noisy cylinder_48 at noise seed 1 (fixture k takes
  // 1 + k), whose false facet line it removes.
  uint64_t seed = 1;
  for (const Fixture& f : CadFixtures()) {
    if (untested.empty()) break;
    if (f.name == "cylinder_48") {
      const Fixture noisy = WithNormalNoise(f, 0.05, seed);
      untested = RulesWithNoEffect(noisy.mesh, noisy.name, untested);
    }
    ++seed;
  }
  for (const DetectOptions::NamedRule* r : untested) {
    ADD_FAILURE() << r->name
                  << " changes no case of the suite nor the meshes outside it";
  }
}

}  // namespace
}  // namespace ridgeline
