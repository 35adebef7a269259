// GCC 12 flags OpenMesh's property push_back (a default-constructed Vec3d)
// as maybe-uninitialized once add_vertex is inlined; it must be silenced
// before OpenMesh is included.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include "core/circle_walk.h"

#include <cstdint>
#include <vector>

#include "gtest/gtest.h"
#include "tests/fixtures/mesh_builders.h"

namespace ridgeline {
namespace {

using HalfedgeHandle = TriMesh::HalfedgeHandle;

// A rule that goes on along marked edges: each step on to the first edge
// ahead (not the edge it came by) marked 2, else one marked 1, else none.
// Walks start on edges marked `start_mark` or more; it keeps loops as
// `keep` says and counts its walks.
struct MarkedRule {
  const TriMesh& mesh;
  std::vector<uint8_t> mark;
  int min_edges = 0;
  bool keep = true;
  uint8_t start_mark = 1;
  int walks = 0;

  bool Start(int e) const { return mark[e] >= start_mark; }
  void Begin(HalfedgeHandle) { ++walks; }
  HalfedgeHandle Next(HalfedgeHandle h) const {
    HalfedgeHandle best;
    int best_mark = 0;
    for (auto out : mesh.voh_range(mesh.to_vertex_handle(h))) {
      const int g = mesh.edge_handle(out).idx();
      if (g == mesh.edge_handle(h).idx() || mark[g] <= best_mark) continue;
      best = out, best_mark = mark[g];
    }
    return best;
  }
  bool Keep(const std::vector<HalfedgeHandle>&) const { return keep; }
};

// A k-facet prism: its bottom ring is vertices 0..k-1, its top k..2k-1.
struct Prism {
  explicit Prism(int k)
      : k(k), mesh(ToTriMesh(PrismMesh(RegularPolygon(k), 1))) {}
  int k;
  TriMesh mesh;

  MarkedRule RingRule() const {
    MarkedRule rule{mesh, std::vector<uint8_t>(mesh.n_edges(), 0)};
    for (int i = 0; i < k; ++i)
      rule.mark[EdgeBetween(mesh, i, (i + 1) % k)] = 2;
    return rule;
  }
  HalfedgeHandle From(int a, int b) const {
    return mesh.find_halfedge(TriMesh::VertexHandle(a),
                              TriMesh::VertexHandle(b));
  }
};

// Every halfedge of a closed walk leaves where the one before arrived, and
// the last arrives at the first's start.
void ExpectChained(const TriMesh& mesh,
                   const std::vector<HalfedgeHandle>& loop) {
  for (size_t i = 0; i < loop.size(); ++i) {
    EXPECT_EQ(mesh.to_vertex_handle(loop[i]),
              mesh.from_vertex_handle(loop[(i + 1) % loop.size()]));
  }
}

TEST(CircleWalkTest, AWalkRoundARingClosesAtItsStart) {
  const Prism prism(12);
  MarkedRule rule = prism.RingRule();
  CircleWalk walk(prism.mesh);
  std::vector<HalfedgeHandle> loop;
  ASSERT_TRUE(walk.Loop(prism.From(3, 4), rule, loop));
  EXPECT_EQ(loop.size(), 12u);
  EXPECT_EQ(loop.front(), prism.From(3, 4));
  ExpectChained(prism.mesh, loop);
  // The other way round too, and again with the same marks (a new walk).
  ASSERT_TRUE(walk.Loop(prism.From(4, 3), rule, loop));
  EXPECT_EQ(loop.size(), 12u);
  EXPECT_EQ(prism.mesh.to_vertex_handle(loop.back()).idx(), 4);
}

TEST(CircleWalkTest, AWalkFailsAtADeadEnd) {
  const Prism prism(12);
  MarkedRule rule = prism.RingRule();
  rule.mark[EdgeBetween(prism.mesh, 7, 8)] = 0;
  CircleWalk walk(prism.mesh);
  std::vector<HalfedgeHandle> loop;
  EXPECT_FALSE(walk.Loop(prism.From(3, 4), rule, loop));
  EXPECT_FALSE(walk.Loop(prism.From(4, 3), rule, loop));
}

// A walk along a spoke into the ring goes round it and back to the spoke's
// foot, a vertex it met already: it ran into a loop it is not on.
TEST(CircleWalkTest, AWalkFailsWhenItMeetsAVertexTwice) {
  const Prism prism(12);
  MarkedRule rule = prism.RingRule();
  rule.mark[EdgeBetween(prism.mesh, 12, 0)] = 1;
  CircleWalk walk(prism.mesh);
  std::vector<HalfedgeHandle> loop;
  EXPECT_FALSE(walk.Loop(prism.From(12, 0), rule, loop));
  EXPECT_EQ(loop.size(), 13u);  // The spoke and the whole ring.
}

TEST(CircleWalkTest, AWalkOfMoreThanTheMostEdgesFails) {
  for (int k : {kCircleMaxEdges, kCircleMaxEdges + 1}) {
    const Prism prism(k);
    MarkedRule rule = prism.RingRule();
    CircleWalk walk(prism.mesh);
    std::vector<HalfedgeHandle> loop;
    EXPECT_EQ(walk.Loop(prism.From(0, 1), rule, loop), k == kCircleMaxEdges);
  }
}

// A closed loop's edges are walked once, kept or not; a failed walk marks
// only its start, so each of an open path's edges starts a walk.
TEST(CircleWalkTest, EachClosedLoopIsWalkedOnce) {
  const Prism prism(12);
  for (bool keep : {true, false}) {
    MarkedRule rule = prism.RingRule();
    rule.keep = keep;
    const std::vector<std::vector<int>> found = WalkCircles(prism.mesh, rule);
    EXPECT_EQ(rule.walks, 1);
    ASSERT_EQ(found.size(), keep ? 1u : 0u);
    if (keep) {
      std::vector<HalfedgeHandle> loop;
      for (int h : found[0]) loop.emplace_back(h);
      EXPECT_EQ(loop.size(), 12u);
      ExpectChained(prism.mesh, loop);
    }
  }
  MarkedRule open = prism.RingRule();
  open.mark[EdgeBetween(prism.mesh, 7, 8)] = 0;
  EXPECT_TRUE(WalkCircles(prism.mesh, open).empty());
  EXPECT_EQ(open.walks, 11);
}

// A closed loop shorter than the rule's min_edges is a failed walk: its
// other edges start walks of their own. Edges the rule does not start on
// start none.
TEST(CircleWalkTest, AShortLoopIsAFailedWalk) {
  const Prism prism(12);
  MarkedRule rule = prism.RingRule();
  rule.min_edges = 13;
  EXPECT_TRUE(WalkCircles(prism.mesh, rule).empty());
  EXPECT_EQ(rule.walks, 12);
  MarkedRule none = prism.RingRule();
  none.start_mark = 3;
  EXPECT_TRUE(WalkCircles(prism.mesh, none).empty());
  EXPECT_EQ(none.walks, 0);
}

}  // namespace
}  // namespace ridgeline
