// Every one of Ridgeline's rules (DetectOptions::Rules) is live: turning it
// alone off changes the features of its witness (kWitnesses below: a case
// of the accuracy suite, a real CAD export or kernel-set mesh in tests/data,
// one split 1-to-4, or an analytic CAD fixture under 1% noise). A rule that
// changes nothing anywhere is dead code or a switch that is not wired (what
// each rule buys: ridgeline-accuracy --rule_off). A rule that another rule
// now backs up everywhere is tested with that backup off instead
// (kBackedUp).

#include <algorithm>
#include <iostream>
#include <map>
#include <optional>
#include <set>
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

// Each rule's witness: a case whose features change when that rule alone
// is off (with, where it is known, what the rule finds there). The test
// runs one detection with every rule on per witness, shared by the rules
// it witnesses, and one with the rule off per rule. A witness that no
// longer shows its rule fails, naming the rule (and the case the search
// below finds instead, if any). Only a rule with no witness here falls back
// to the search of every case, which passes slowly and prints the case to
// name; a rule that no case shows fails.
struct RuleWitness {
  const char* rule;
  // A file under RIDGELINE_TEST_DATA_DIR ("/..."), else a suite case
  // (BuildAccuracySuite's names), else a CAD fixture (CadFixtures) under
  // normal noise of `amplitude` (0: kNoiseAmplitudes[0]) at `seed`.
  const char* mesh;
  bool split = false;    // The file split 1-to-4 (MidpointSubdivide).
  uint64_t seed = 0;     // 0: no noise.
  double amplitude = 0;  // Relative to the fixture's size, as WithNormalNoise.
};
const RuleWitness kWitnesses[] = {
    {"crisp_seeds", "chamfer10_n8"},
    {"local_noise", "chamfer18_n8_noise5"},
    {"line_averaging", "chamfer18_n8_noise5"},
    {"ring_folds", "chamfer18_n8_noise5"},
    // Since strip_lines reads the 18-degree chamfer's noisy lines whole, the
    // 25-degree chamfer shows noisy growing and the 6-facet cylinder smooth
    // turning.
    {"noisy_growing", "chamfer25_n12_noise5"},
    {"noisy_crisp_floor", "chamfer18_n8_noise5"},
    {"smooth_turning", "cylinder_6"},
    {"strip_lines", "chamfer10_n8_noise5"},
    {"second_look", "chamfer18_n8_noise5"},
    {"topology_rules", "cylinder_6_noise5"},
    {"parallel_curves", "export_block_round_c30_k3"},
    {"samples_per_span", "export_block_round_c60_k3_x4"},
    {"crisp_curves", "export_boss_48_k4_c60"},
    {"cylinder_rims", "abc_00007974_5"},
    {"rungs", "idler_riser.stl"},
    {"corner_connectors", "octagonal_pocket.stl"},
    {"junction_connectors", "octagonal_pocket.stl"},
    // The louvres' far-end wall feet, two 90-degree creases beside the
    // 25-degree bend where the wall's outline folds back.
    {"turned_sectors", "/cad_holdout12/louvred_panel_chordal.stl"},
    {"along_faces", "/cad_holdout7/shaft_collar_loose.stl"},
    // The flange holes' walls, crossed by a two-edge facet-line rung, and
    // the fillets' facet lines, short counted past line points.
    {"short_by_length", "/casting.off"},
    {"piece_spans", "/casting.off"},
    {"sharp_line_gaps", "/plane_holes.obj"},
    {"corner_lines", "/plane_holes.obj"},
    {"framed_creases", "/plane_holes.obj"},
    {"wide_curve_strength", "/plane_holes.obj"},
    // 82 of its 1362 edges go with turn corners.
    {"turn_corners", "/plane_holes.obj"},
    {"lone_creases", "/plane_holes.obj"},
    // The OpenCASCADE flange's tilted chamfer circle.
    {"curve_continuation", "/kernel_exports/flange_typical.stl"},
    // The thin chamfer cover's corner patches.
    {"corner_bridges", "/cad_holdout3/thin_chamfer_cover_typical.stl"},
    {"uniform_circles", "/cad_holdout3/hex_bolt_fine.stl"},
    // The typical knob's flats.
    {"broad_flats", "/cad_holdout3/knob_typical.stl"},
    {"profile_circles", "/cad_holdout3/tapered_spindle_gmsh.stl"},
    {"steep_profile_circles", "/cad_holdout3/tapered_spindle_gmsh.stl"},
    // The chamfer diagonals between its 13- and 14-chord rims.
    {"circle_bands", "/cad_holdout/pulley_coarse.stl"},
    // 72 edges kept; no mesh above shows it once uniform circles may have
    // noisy chords and grow round themselves.
    {"fitted_creases", "/cad_holdout4/bearing_housing_typical.stl"},
    // The relative hole plate's steep chamfer, whose one-edge feet need
    // each other as pairs.
    {"paired_connectors", "/cad_holdout5/hole_sizes_relative.stl"},
    {"round_lines", "/cad_holdout/domed_cylinder_coarse.stl"},
    // Its bottom rim sees its own far side across the bottom: disk rims.
    {"disk_rims", "/cad_holdout/domed_cylinder_coarse.stl"},
    {"crease_gaps", "/cad_holdout/domed_cylinder_coarse.stl"},
    {"tangent_ends", "/cad_holdout5/flatted_shaft_delaunay.stl"},
    {"fitted_noise", "/cad_holdout7/saddle_block_graded.stl"},
    // The graded saddle block's cradle chamfer top line, a short ended line
    // between the end faces' outlines.
    {"ended_lines", "/cad_holdout7/saddle_block_graded.stl"},
    {"chamfer_bands", "/cad_holdout7/saddle_block_graded.stl"},
    // The Delaunay ribbed cap's facet circle on one surface of revolution.
    {"revolved_folds", "/cad_holdout5/ribbed_cap_delaunay.stl"},
    {"profile_arcs", "/cad_holdout7/flanged_bushing_graded.stl"},
    // The flange rim's fold bands, which must be widened.
    {"wide_fold_bands", "/cad_holdout7/flanged_bushing_graded.stl"},
    // The proportional socket screw's hex socket corner lines.
    {"overfolded_runs", "/cad_holdout8/socket_screw_proportional.stl"},
    // The fine bent hex key's corner circles round the bend.
    {"bent_runs", "/cad_holdout14/hex_key_fine10.stl"},
    // The strap's joggle bends, each beside the ramp's other bend going
    // back.
    {"unlike_sides", "/cad_holdout9/joggle_strap_curvature.stl"},
    // The tab's 35-degree bend line, its middle edge between the slot's end
    // and the free end's outline.
    {"flanked_edges", "/cad_holdout10/bent_tab_curvature.stl"},
    // The strap's BRepMesh bends, one edge from one side outline to the
    // other (rungs by their ends).
    {"sheet_bends", "/cad_holdout9/joggle_strap_chordal.stl"},
    // The loose bushing's flange root round.
    {"regular_stars", "/cad_holdout7/flanged_bushing_loose.stl"},
    // The upright's two 30-degree bends, each the other's like rival across
    // the top face.
    {"far_connectors", "/cad_holdout6/slotted_angle_parallel.stl"},
    // The dead centre's four 26-degree wrench-flat lines.
    {"chord_flats", "/cad_holdout9/dead_center_chordal.stl"},
    // The coarse slotted nut's slot wall lines, grown on past the slot
    // floor's corners into facet lines of the bore.
    {"corner_stops", "/turned_chamfers/slotted_nut_30x4_dialog.stl"},
    // The fillet block's pocket corner lines, each a 90-degree edge running
    // on into a fading mitre.
    {"lone_heads", "/cad_holdout/fillet_sizes_coarse.stl"},
    // The coarse button head's dome ring beside its noisy next facet ring,
    // no circle.
    {"next_facet_rings", "/cad_holdout12/button_head_screw_coarse.stl"},
    // The gib's 8-degree crease, one of whose four edges reads 7.9999985, a
    // hair under the crisp floor.
    {"designed_angles", "/cad_holdout6/taper_gib_parallel.stl"},
    // The loose saddle's two 30-degree bottom-chamfer feet, ending at the
    // open end of the corner's 41-degree mitre.
    {"open_connectors", "/cad_holdout7/saddle_block_loose.stl"},
    // The spanner's chamfer mitres where the handle meets the end ring, whose
    // outline ends are three planar sectors of 3.7-7.7 degrees of defect
    // (planar_connector_ends), and the vertical line between them, whose
    // rival is the ring's next facet line (round_rivals).
    {"planar_connector_ends", "/cad_holdout14/spanner_angle20.stl"},
    {"round_rivals", "/cad_holdout14/spanner_angle20.stl"},
    // The hex standoff's flat lines, one edge each from chamfer to chamfer,
    // whose lines go on down the chamfers (cornered_folds), and the lines of
    // its two cross-holed flats (holed_flats).
    {"cornered_folds", "/cad_holdout13/hex_standoff_angle20.stl"},
    {"holed_flats", "/cad_holdout13/hex_standoff_angle20.stl"},
    // The clamp's bead top lines (bead_bands; on the fine10 mesh: on the
    // angle20 one, profile circles' groove rims find them too since
    // session 19), the angle20 washer's groove-chamfer crease vertices
    // (crease_sides) and the coarse washer's chamfer arcs at the grooves'
    // corners (clean_turned_ends).
    {"bead_bands", "/cad_holdout13/saddle_clamp_fine10.stl"},
    {"crease_sides", "/cad_holdout13/thrust_washer_angle20.stl"},
    {"clean_turned_ends", "/cad_holdout13/thrust_washer_coarse.stl"},
    // The con_rod's pocket rims, each meeting the next rim line at the
    // pocket's corners (sheet_corners), and the coarse mesh's floor lines
    // (step_floors; at angle20 the other rules take them too).
    {"sheet_corners", "/cad_holdout14/con_rod_angle20.stl"},
    {"step_floors", "/cad_holdout14/con_rod_coarse.stl"},
    // turning_sides changes no 1% fixture: the 5% noisy cylinder_48 (the
    // eleventh CAD fixture: seed 1 + 10, as RunNoiseAmplitudes numbers
    // them), whose false facet line it removes.
    {"turning_sides", "cylinder_48", false, 11, 0.05},
    // Under 1% noise (noise_amplitudes.h). With corner_lines
    // (core/line_corners.h) noise_scaled_floor changes no fixture of the
    // default seed, so the seed is of kNoiseSeeds' second run (seed 1,
    // fixture 3 takes 4, as RunNoiseAmplitudes numbers them).
    {"noise_scaled_floor", "chamfer10_n8", false, 4},
    {"turned_ends", "chamfer10_n8", false, 4},
    // Neither need change a whole mesh: split 1-to-4, block's rounded box
    // edges reach their corners with relaxed_past_lines
    // (core/curve_growing.h).
    {"relaxed_past_lines", "/block.off", true},
    {"edge_samples", "/block.off", true},
    // Neither need change a whole mesh; split 1-to-4, the adaptive cam
    // changes with near_past_lines (core/falseness.h) off and the coarse
    // tapered spindle with strength_past_lines off (so does crank.off
    // split, whose facet arc beside its gear rim is long-false with them,
    // but it is a hundred times their size).
    {"near_past_lines", "/cad_holdout4/cam_adapt.stl", true},
    {"strength_past_lines", "/cad_holdout3/tapered_spindle_coarse.stl", true},
};

std::string WitnessName(const RuleWitness& w) {
  std::string name = w.mesh;
  if (w.split) name += " split 1-to-4";
  if (w.seed != 0) name += " noise seed " + std::to_string(w.seed);
  if (w.amplitude != 0) name += " amplitude " + std::to_string(w.amplitude);
  return name;
}

// The witnesses' meshes, each built once; the suite only if a witness (or
// the search) needs it.
class WitnessMeshes {
 public:
  absl::StatusOr<MeshArrays> Get(const RuleWitness& w) {
    const std::string dir = RIDGELINE_TEST_DATA_DIR;
    if (w.mesh[0] == '/') {
      auto mesh = ReadMeshFile(dir + w.mesh);
      if (!mesh.ok() || !w.split) return mesh;
      return MidpointSubdivide(*mesh).mesh;
    }
    if (w.seed != 0) {
      for (const Fixture& f : CadFixtures()) {
        if (f.name == w.mesh) {
          const double amplitude =
              w.amplitude != 0 ? w.amplitude : kNoiseAmplitudes[0];
          return WithNormalNoise(f, amplitude, w.seed).mesh;
        }
      }
      return absl::NotFoundError(w.mesh);
    }
    const auto suite = Suite();
    if (!suite.ok()) return suite.status();
    for (const AccuracyCase& c : **suite) {
      if (c.name == w.mesh) return c.mesh;
    }
    return absl::NotFoundError(w.mesh);
  }
  absl::StatusOr<const std::vector<AccuracyCase>*> Suite() {
    if (!suite_.has_value()) {
      suite_ = BuildAccuracySuite(RIDGELINE_TEST_DATA_DIR);
    }
    if (!suite_->ok()) return suite_->status();
    return &**suite_;
  }

 private:
  std::optional<absl::StatusOr<std::vector<AccuracyCase>>> suite_;
};

// The first case of the search that shows each of `rules`, by rule name:
// the suite, every witness mesh, then the CAD fixtures under 1% noise over
// kNoiseSeeds (as RunNoiseAmplitudes numbers them: fixture k takes seed +
// k). Slow: one detection per rule on each case until it shows.
std::map<std::string, std::string> Search(
    WitnessMeshes& meshes, std::vector<const DetectOptions::NamedRule*> rules) {
  std::map<std::string, std::string> found;
  const auto record = [&](const MeshArrays& mesh, const std::string& name) {
    const auto still = RulesWithNoEffect(mesh, name, rules);
    for (const DetectOptions::NamedRule* r : rules) {
      if (std::find(still.begin(), still.end(), r) == still.end()) {
        found[r->name] = name;
      }
    }
    rules = still;
  };
  const auto suite = meshes.Suite();
  EXPECT_TRUE(suite.ok()) << suite.status();
  if (suite.ok()) {
    for (const AccuracyCase& c : **suite) {
      if (rules.empty()) return found;
      record(c.mesh, c.name);
    }
  }
  std::set<std::string> seen;
  for (const RuleWitness& w : kWitnesses) {
    if (rules.empty()) return found;
    if (!seen.insert(WitnessName(w)).second) continue;
    const auto mesh = meshes.Get(w);
    if (mesh.ok()) record(*mesh, WitnessName(w));
  }
  for (const uint64_t first : kNoiseSeeds) {
    uint64_t seed = first;
    for (const Fixture& f : CadFixtures()) {
      if (rules.empty()) return found;
      const Fixture noisy = WithNormalNoise(f, kNoiseAmplitudes[0], seed);
      record(noisy.mesh, f.name + " noise seed " + std::to_string(seed++));
    }
  }
  return found;
}

// The rules of `rules` that their witness `w` shows not.
std::vector<const DetectOptions::NamedRule*> CheckWitness(
    WitnessMeshes& meshes, const RuleWitness& w,
    const std::vector<const DetectOptions::NamedRule*>& rules) {
  const auto mesh = meshes.Get(w);
  EXPECT_TRUE(mesh.ok()) << WitnessName(w) << ": " << mesh.status();
  if (!mesh.ok()) return rules;
  return RulesWithNoEffect(*mesh, WitnessName(w), rules);
}

const DetectOptions::NamedRule* NamedRuleOf(const std::string& name) {
  for (const auto& r : DetectOptions::RuleFields()) {
    if (r.name == name) return &r;
  }
  return nullptr;
}

TEST(RulesTest, EveryRuleOffChangesSomeCase) {
  // The witnesses in table order, each with the rules it witnesses.
  std::vector<std::pair<const RuleWitness*,
                        std::vector<const DetectOptions::NamedRule*>>>
      groups;
  std::set<std::string> named;
  for (const RuleWitness& w : kWitnesses) {
    const DetectOptions::NamedRule* r = NamedRuleOf(w.rule);
    EXPECT_TRUE(r != nullptr) << "a witness for no rule: " << w.rule;
    EXPECT_FALSE(IsBackedUp(w.rule)) << w.rule << " is in kBackedUp";
    EXPECT_TRUE(named.insert(w.rule).second) << w.rule << " named twice";
    if (r == nullptr) continue;
    auto g = std::find_if(groups.begin(), groups.end(), [&](const auto& other) {
      return WitnessName(*other.first) == WitnessName(w);
    });
    if (g == groups.end()) {
      groups.push_back({&w, {r}});
    } else {
      g->second.push_back(r);
    }
  }
  WitnessMeshes meshes;
  std::vector<const DetectOptions::NamedRule*> stale, unnamed;
  for (const auto& [w, rules] : groups) {
    for (const auto* r : CheckWitness(meshes, *w, rules)) {
      ADD_FAILURE() << r->name << ": its witness " << WitnessName(*w)
                    << " is the same with it off";
      stale.push_back(r);
    }
  }
  for (const auto& r : DetectOptions::RuleFields()) {
    if (!IsBackedUp(r.name) && named.count(r.name) == 0) unnamed.push_back(&r);
  }
  std::vector<const DetectOptions::NamedRule*> lost = stale;
  lost.insert(lost.end(), unnamed.begin(), unnamed.end());
  if (lost.empty()) return;
  const auto found = Search(meshes, lost);
  for (const DetectOptions::NamedRule* r : lost) {
    const auto it = found.find(r->name);
    if (it == found.end()) {
      ADD_FAILURE() << r->name
                    << " changes no case of the suite, no witness's mesh and "
                       "no noisy CAD fixture";
    } else {
      // A stale witness has failed above; an unnamed rule passes, slowly.
      std::cout << "rules_test: " << r->name << " is shown by " << it->second
                << ": name it in kWitnesses\n";
    }
  }
}

}  // namespace
}  // namespace ridgeline
