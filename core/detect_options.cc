#include "core/detect_options.h"

#include <cmath>
#include <iterator>
#include <string>

#include "absl/strings/str_cat.h"

namespace ridgeline {
namespace {

absl::Status ValidateGroup(const char* group, double upper_deg,
                           double lower_deg, double ratio) {
  const std::string upper_name = absl::StrCat(group, "_upper_deg");
  const std::string lower_name = absl::StrCat(group, "_lower_deg");
  if (!std::isfinite(lower_deg) || lower_deg <= 0 || lower_deg >= 180) {
    return absl::InvalidArgumentError(absl::StrCat(
        lower_name, " must be in (0, 180) degrees, got ", lower_deg));
  }
  if (!std::isfinite(upper_deg) || upper_deg <= 0 || upper_deg >= 180) {
    return absl::InvalidArgumentError(absl::StrCat(
        upper_name, " must be in (0, 180) degrees, got ", upper_deg));
  }
  if (lower_deg > upper_deg) {
    return absl::InvalidArgumentError(
        absl::StrCat(lower_name, " (", lower_deg, ") must not exceed ",
                     upper_name, " (", upper_deg, ")"));
  }
  if (!std::isfinite(ratio) || ratio < 1) {
    return absl::InvalidArgumentError(absl::StrCat(
        group, "_ratio must be a finite number >= 1, got ", ratio));
  }
  return absl::OkStatus();
}

using Rules = DetectOptions::Rules;

// Every rule by its --rules_off name: a table rather than code, so that a
// rule added to Rules is one line here.
const DetectOptions::NamedRule kRuleFields[] = {
    {"local_noise", &Rules::local_noise},
    {"fitted_noise", &Rules::fitted_noise},
    {"regular_stars", &Rules::regular_stars},
    {"crease_sides", &Rules::crease_sides},
    {"line_averaging", &Rules::line_averaging},
    {"round_lines", &Rules::round_lines},
    {"sharp_line_gaps", &Rules::sharp_line_gaps},
    {"corner_lines", &Rules::corner_lines},
    {"ring_folds", &Rules::ring_folds},
    {"strip_lines", &Rules::strip_lines},
    {"noisy_growing", &Rules::noisy_growing},
    {"noisy_crisp_floor", &Rules::noisy_crisp_floor},
    {"turning_sides", &Rules::turning_sides},
    {"noise_scaled_floor", &Rules::noise_scaled_floor},
    {"smooth_turning", &Rules::smooth_turning},
    {"crisp_seeds", &Rules::crisp_seeds},
    {"crease_lines", &Rules::crease_lines},
    {"ended_lines", &Rules::ended_lines},
    {"unlike_sides", &Rules::unlike_sides},
    {"flanked_edges", &Rules::flanked_edges},
    {"sheet_bends", &Rules::sheet_bends},
    {"chamfer_bands", &Rules::chamfer_bands},
    {"bead_bands", &Rules::bead_bands},
    {"sheet_corners", &Rules::sheet_corners},
    {"step_floors", &Rules::step_floors},
    {"broad_flats", &Rules::broad_flats},
    {"apart_strong_neighbours", &Rules::apart_strong_neighbours},
    {"along_faces", &Rules::along_faces},
    {"far_rims", &Rules::far_rims},
    {"disk_rims", &Rules::disk_rims},
    {"overfolded_runs", &Rules::overfolded_runs},
    {"bent_runs", &Rules::bent_runs},
    {"trough_middles", &Rules::trough_middles},
    {"tangent_ends", &Rules::tangent_ends},
    {"uniform_circles", &Rules::uniform_circles},
    {"next_facet_rings", &Rules::next_facet_rings},
    {"profile_circles", &Rules::profile_circles},
    {"steep_profile_circles", &Rules::steep_profile_circles},
    {"circle_bands", &Rules::circle_bands},
    {"profile_arcs", &Rules::profile_arcs},
    {"chord_flats", &Rules::chord_flats},
    {"holed_flats", &Rules::holed_flats},
    {"revolved_folds", &Rules::revolved_folds},
    {"wide_fold_bands", &Rules::wide_fold_bands},
    {"fitted_creases", &Rules::fitted_creases},
    {"smooth_folds", &Rules::smooth_folds},
    {"cornered_folds", &Rules::cornered_folds},
    {"curve_continuation", &Rules::curve_continuation},
    {"framed_creases", &Rules::framed_creases},
    {"wide_curve_strength", &Rules::wide_curve_strength},
    {"turn_corners", &Rules::turn_corners},
    {"trihedral_corners", &Rules::trihedral_corners},
    {"three_edge_corners", &Rules::three_edge_corners},
    {"small_defect_corners", &Rules::small_defect_corners},
    {"sector_corners", &Rules::sector_corners},
    {"turned_sectors", &Rules::turned_sectors},
    {"lone_creases", &Rules::lone_creases},
    {"lone_heads", &Rules::lone_heads},
    {"parallel_curves", &Rules::parallel_curves},
    {"crisp_curves", &Rules::crisp_curves},
    {"rungs", &Rules::rungs},
    {"near_past_lines", &Rules::near_past_lines},
    {"relaxed_past_lines", &Rules::relaxed_past_lines},
    {"corner_stops", &Rules::corner_stops},
    {"strength_past_lines", &Rules::strength_past_lines},
    {"short_by_length", &Rules::short_by_length},
    {"piece_spans", &Rules::piece_spans},
    {"edge_samples", &Rules::edge_samples},
    {"samples_per_span", &Rules::samples_per_span},
    {"second_look", &Rules::second_look},
    {"turned_ends", &Rules::turned_ends},
    {"clean_turned_ends", &Rules::clean_turned_ends},
    {"crease_gaps", &Rules::crease_gaps},
    {"corner_bridges", &Rules::corner_bridges},
    {"corner_connectors", &Rules::corner_connectors},
    {"junction_connectors", &Rules::junction_connectors},
    {"paired_connectors", &Rules::paired_connectors},
    {"far_connectors", &Rules::far_connectors},
    {"open_connectors", &Rules::open_connectors},
    {"planar_connector_ends", &Rules::planar_connector_ends},
    {"round_rivals", &Rules::round_rivals},
    {"topology_rules", &Rules::topology_rules},
    {"cylinder_rims", &Rules::cylinder_rims},
    {"designed_angles", &Rules::designed_angles},
};

}  // namespace

const std::vector<DetectOptions::NamedRule>& DetectOptions::RuleFields() {
  static const auto* fields = new std::vector<NamedRule>(
      std::begin(kRuleFields), std::end(kRuleFields));
  return *fields;
}

DetectOptions::Rules DetectOptions::RulesOff() {
  Rules off;
  for (const NamedRule& r : RuleFields()) off.*r.field = false;
  return off;
}

bool operator==(const DetectOptions::Rules& a, const DetectOptions::Rules& b) {
  for (const DetectOptions::NamedRule& r : DetectOptions::RuleFields()) {
    if (a.*r.field != b.*r.field) return false;
  }
  return true;
}

absl::Status SetRule(absl::string_view name, bool on,
                     DetectOptions::Rules& rules) {
  std::string known;
  for (const DetectOptions::NamedRule& r : DetectOptions::RuleFields()) {
    if (name == r.name) {
      rules.*r.field = on;
      return absl::OkStatus();
    }
    absl::StrAppend(&known, known.empty() ? "" : ", ", r.name);
  }
  return absl::InvalidArgumentError(
      absl::StrCat("unknown detector rule \"", name, "\"; rules: ", known));
}

DetectOptions DetectOptions::Paper() {
  DetectOptions paper;
  paper.face_angle_upper_deg = 40.0;
  paper.face_angle_lower_deg = 5.0;
  paper.face_angle_ratio = 4.0;
  paper.angle_defect_upper_deg = 80.0;
  paper.angle_defect_lower_deg = 20.0;
  paper.angle_defect_ratio = 3.0;
  paper.edge_angle_upper_deg = 80.0;
  paper.edge_angle_lower_deg = 15.0;
  paper.edge_angle_ratio = 2.0;
  paper.short_length_edges = 6;
  paper.adaptive_rules = false;
  paper.rules = RulesOff();
  return paper;
}

bool operator==(const DetectOptions& a, const DetectOptions& b) {
  return a.face_angle_upper_deg == b.face_angle_upper_deg &&
         a.face_angle_lower_deg == b.face_angle_lower_deg &&
         a.face_angle_ratio == b.face_angle_ratio &&
         a.angle_defect_upper_deg == b.angle_defect_upper_deg &&
         a.angle_defect_lower_deg == b.angle_defect_lower_deg &&
         a.angle_defect_ratio == b.angle_defect_ratio &&
         a.edge_angle_upper_deg == b.edge_angle_upper_deg &&
         a.edge_angle_lower_deg == b.edge_angle_lower_deg &&
         a.edge_angle_ratio == b.edge_angle_ratio &&
         a.short_length_edges == b.short_length_edges &&
         a.adaptive_rules == b.adaptive_rules && a.rules == b.rules &&
         a.hub_index == b.hub_index;
}

absl::Status ValidateDetectOptions(const DetectOptions& options) {
  if (auto s =
          ValidateGroup("face_angle", options.face_angle_upper_deg,
                        options.face_angle_lower_deg, options.face_angle_ratio);
      !s.ok()) {
    return s;
  }
  if (auto s = ValidateGroup("angle_defect", options.angle_defect_upper_deg,
                             options.angle_defect_lower_deg,
                             options.angle_defect_ratio);
      !s.ok()) {
    return s;
  }
  if (auto s =
          ValidateGroup("edge_angle", options.edge_angle_upper_deg,
                        options.edge_angle_lower_deg, options.edge_angle_ratio);
      !s.ok()) {
    return s;
  }
  if (options.short_length_edges < 0) {
    return absl::InvalidArgumentError(absl::StrCat(
        "short_length_edges must be >= 0, got ", options.short_length_edges));
  }
  return absl::OkStatus();
}

}  // namespace ridgeline
