#include "core/contrast_rules_of.h"

namespace ridgeline {

// The edge-contrast rules that `rules` turn on, field by field: a list in
// the struct's order silently swaps two switches when a field is added in
// the middle (unlike_sides and overfolded_runs were so swapped).
ContrastRules ContrastRulesOf(const DetectOptions::Rules& rules) {
  ContrastRules c;
  c.framed_creases = rules.framed_creases;
  c.crease_lines = rules.crisp_seeds && rules.crease_lines;
  c.broad_flats = rules.broad_flats;
  c.apart_strong_neighbours = rules.apart_strong_neighbours;
  c.along_faces = rules.along_faces;
  c.noise_scaled_floor = rules.noise_scaled_floor;
  c.far_rims = rules.far_rims;
  c.disk_rims = rules.disk_rims;
  c.turning_sides = rules.noisy_crisp_floor && rules.turning_sides;
  c.ended_lines = rules.ended_lines;
  c.unlike_sides = rules.ended_lines && rules.unlike_sides;
  c.flanked_edges = rules.ended_lines && rules.flanked_edges;
  c.sheet_bends = rules.ended_lines && rules.sheet_bends;
  c.chamfer_bands = rules.ended_lines && rules.chamfer_bands;
  c.bead_bands = c.chamfer_bands && rules.bead_bands;
  c.sheet_corners = rules.ended_lines && rules.sheet_corners;
  c.step_floors = c.sheet_bends && c.unlike_sides && rules.step_floors;
  c.overfolded_runs = rules.smooth_turning && rules.overfolded_runs;
  c.bent_runs = rules.smooth_turning && rules.bent_runs;
  c.trough_middles = rules.trough_middles;
  c.tangent_ends = rules.smooth_turning && rules.tangent_ends;
  return c;
}

}  // namespace ridgeline
