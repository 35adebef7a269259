#ifndef RIDGELINE_TESTS_CORE_KERNEL_SET_RATCHETS_H_
#define RIDGELINE_TESTS_CORE_KERNEL_SET_RATCHETS_H_

// What the CAD-kernel holdout tests (cad_holdout*_test.cc) share: a set's
// meshes scored by ScoreKernelMeshes, pooled per part and over one
// tessellation style, each part held to its ratchet. Each test keeps its own
// ratchets and the story of its figures.

#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "gtest/gtest.h"
#include "tests/fixtures/kernel_meshes.h"

namespace ridgeline {

// A part's edge F1 and false edges pooled over its meshes: a floor and a
// ceiling (raise the one, lower the other when the detector improves).
struct PartRatchet {
  std::string part;
  double min_f1;
  int max_false_edges;
};

inline std::vector<std::string> RatchetedParts(
    const std::vector<PartRatchet>& ratchets) {
  std::vector<std::string> parts;
  for (const PartRatchet& r : ratchets) parts.push_back(r.part);
  return parts;
}

// Ridgeline and the 40-degree threshold pooled over all of a set's meshes
// and over those of one style (the mesh name's last '_' part).
struct KernelSetFigures {
  EdgeScore pooled, pooled_40, style, style_40;
};

// Prints each mesh's and part's figures, expects truth on every mesh and
// each part within its ratchet, and pools them. `style` may be empty
// (style and style_40 stay empty).
inline KernelSetFigures PoolAndCheckParts(
    const std::vector<KernelMeshFigures>& figures,
    const std::vector<PartRatchet>& ratchets, const std::string& style) {
  std::map<std::string, EdgeScore> by_part;
  KernelSetFigures out;
  for (const KernelMeshFigures& m : figures) {
    EXPECT_GT(m.truth_edges, 0) << m.name;
    std::printf("%-30s P %.3f R %.3f F1 %.3f   40 deg: F1 %.3f\n",
                m.name.c_str(), m.score.Precision(), m.score.Recall(),
                m.score.F1(), m.threshold_40.F1());
    const size_t cut = m.name.rfind('_');
    by_part[m.name.substr(0, cut)] += m.score;
    out.pooled += m.score;
    out.pooled_40 += m.threshold_40;
    if (!style.empty() && m.name.substr(cut + 1) == style) {
      out.style += m.score;
      out.style_40 += m.threshold_40;
    }
  }
  for (const PartRatchet& r : ratchets) {
    const EdgeScore& s = by_part[r.part];
    std::printf("%-20s F1 %.4f, %lld false edges\n", r.part.c_str(), s.F1(),
                static_cast<long long>(s.false_positives));
    EXPECT_GE(s.F1(), r.min_f1) << r.part;
    EXPECT_LE(s.false_positives, r.max_false_edges) << r.part;
  }
  std::printf("pooled P %.4f R %.4f F1 %.4f; 40 deg: F1 %.4f\n",
              out.pooled.Precision(), out.pooled.Recall(), out.pooled.F1(),
              out.pooled_40.F1());
  if (!style.empty()) {
    std::printf("%s meshes: F1 %.4f; 40 deg: F1 %.4f\n", style.c_str(),
                out.style.F1(), out.style_40.F1());
  }
  return out;
}

// Ridgeline and the 40-degree threshold pooled over one style's meshes.
struct StyleFigures {
  EdgeScore score, score_40;
};

// Scores `parts` of the set in `dir` meshed in `style`, appends them to
// `all` and pools them.
inline StyleFigures ScoreStyle(const std::string& dir,
                               const std::vector<std::string>& parts,
                               const std::string& style,
                               std::vector<KernelMeshFigures>* all) {
  StyleFigures out;
  const auto figures = ScoreKernelMeshes(dir, parts, {style});
  EXPECT_TRUE(figures.ok()) << figures.status();
  if (!figures.ok()) return out;
  for (const KernelMeshFigures& m : *figures) {
    out.score += m.score;
    out.score_40 += m.threshold_40;
  }
  all->insert(all->end(), figures->begin(), figures->end());
  std::printf("%s meshes: F1 %.6f; 40 deg: F1 %.6f\n", style.c_str(),
              out.score.F1(), out.score_40.F1());
  return out;
}

}  // namespace ridgeline

#endif  // RIDGELINE_TESTS_CORE_KERNEL_SET_RATCHETS_H_
