#ifndef RIDGELINE_TESTS_CORE_TEST_MESHES_H_
#define RIDGELINE_TESTS_CORE_TEST_MESHES_H_

// Small meshes with closed-form features for the stage tests, built straight
// into a TriMesh (the stages' input) or into MeshArrays (the detector's).

#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include "core/mesh_arrays.h"
#include "core/tri_mesh.h"

namespace ridgeline::testing {

inline TriMesh ToTriMesh(const MeshArrays& arrays) {
  TriMesh mesh;
  std::vector<TriMesh::VertexHandle> vh;
  for (const auto& p : arrays.positions) {
    vh.push_back(mesh.add_vertex(TriMesh::Point(p[0], p[1], p[2])));
  }
  for (const auto& t : arrays.triangles) {
    mesh.add_face(vh[t[0]], vh[t[1]], vh[t[2]]);
  }
  return mesh;
}
// The cube [0, 1]^3 with every face cut into an n x n grid of squares, two
// triangles each, outward oriented. 12 ridges of n edges at 90 degrees; 8
// corners of defect pi/2.
inline MeshArrays Cube(int n) {
  MeshArrays m;
  std::map<std::array<int, 3>, uint32_t> index;
  auto vertex = [&](std::array<int, 3> g) {
    auto [it, added] =
        index.emplace(g, static_cast<uint32_t>(m.positions.size()));
    if (added) {
      m.positions.push_back(
          {g[0] / double(n), g[1] / double(n), g[2] / double(n)});
    }
    return it->second;
  };
  for (int d = 0; d < 3; ++d) {
    for (int side = 0; side < 2; ++side) {
      // (u, v, d) right-handed for the + side; swapped for the - side.
      int u = (d + 1) % 3, v = (d + 2) % 3;
      if (side == 0) std::swap(u, v);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) {
          auto at = [&](int a, int b) {
            std::array<int, 3> g{};
            g[d] = side * n;
            g[u] = a;
            g[v] = b;
            return vertex(g);
          };
          const uint32_t p00 = at(i, j), p10 = at(i + 1, j),
                         p11 = at(i + 1, j + 1), p01 = at(i, j + 1);
          m.triangles.push_back({p00, p10, p11});
          m.triangles.push_back({p00, p11, p01});
        }
      }
    }
  }
  return m;
}

// The height field z = f(x, y) over [x0, x1] x [y0, y1] on an n x n grid of
// squares, each cut along the same diagonal. Open: its rim is boundary.
inline MeshArrays HeightField(const std::function<double(double, double)>& f,
                              int n, double x0 = -1, double x1 = 1,
                              double y0 = -1, double y1 = 1) {
  MeshArrays m;
  for (int j = 0; j <= n; ++j) {
    for (int i = 0; i <= n; ++i) {
      const double x = x0 + (x1 - x0) * i / n;
      const double y = y0 + (y1 - y0) * j / n;
      m.positions.push_back({x, y, f(x, y)});
    }
  }
  auto id = [&](int i, int j) {
    return static_cast<uint32_t>(j * (n + 1) + i);
  };
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  }
  return m;
}

// A flat regular k-gon fan around the origin: its rim is one boundary loop
// that turns by 2 pi / k at every vertex.
inline MeshArrays Disk(int k) {
  MeshArrays m;
  m.positions.push_back({0, 0, 0});
  for (int i = 0; i < k; ++i) {
    const double a = 2 * M_PI * i / k;
    m.positions.push_back({std::cos(a), std::sin(a), 0});
  }
  for (int i = 0; i < k; ++i) {
    m.triangles.push_back({0, static_cast<uint32_t>(1 + i),
                           static_cast<uint32_t>(1 + (i + 1) % k)});
  }
  return m;
}

// A UV sphere of radius 1 with `rings` latitude bands and `segments`
// longitudes: smooth, no features at any resolution that is not absurd.
inline MeshArrays Sphere(int rings, int segments) {
  MeshArrays m;
  m.positions.push_back({0, 0, 1});
  for (int r = 1; r < rings; ++r) {
    const double t = M_PI * r / rings;
    for (int s = 0; s < segments; ++s) {
      const double p = 2 * M_PI * s / segments;
      m.positions.push_back(
          {std::sin(t) * std::cos(p), std::sin(t) * std::sin(p), std::cos(t)});
    }
  }
  m.positions.push_back({0, 0, -1});
  const uint32_t south = static_cast<uint32_t>(m.positions.size() - 1);
  auto id = [&](int r, int s) {
    return static_cast<uint32_t>(1 + (r - 1) * segments + (s % segments));
  };
  for (int s = 0; s < segments; ++s) {
    m.triangles.push_back({0, id(1, s), id(1, s + 1)});
    m.triangles.push_back({south, id(rings - 1, s + 1), id(rings - 1, s)});
  }
  for (int r = 1; r + 1 < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      m.triangles.push_back({id(r, s), id(r + 1, s), id(r + 1, s + 1)});
      m.triangles.push_back({id(r, s), id(r + 1, s + 1), id(r, s + 1)});
    }
  }
  return m;
}

// A closed cone: apex (0, 0, height), base circle of radius 1 in z = 0 with
// k segments, and a flat base fanned from its centre (the last vertex).
// The apex has defect 2 pi (1 - sin(half angle)); the base rim is a ridge.
inline MeshArrays Cone(int k, double height) {
  MeshArrays m;
  m.positions.push_back({0, 0, height});
  for (int i = 0; i < k; ++i) {
    const double a = 2 * M_PI * i / k;
    m.positions.push_back({std::cos(a), std::sin(a), 0});
  }
  m.positions.push_back({0, 0, 0});
  const uint32_t centre = static_cast<uint32_t>(k + 1);
  for (int i = 0; i < k; ++i) {
    const uint32_t a = 1 + i, b = 1 + (i + 1) % k;
    m.triangles.push_back({0, a, b});
    m.triangles.push_back({centre, b, a});
  }
  return m;
}

// A closed prism: the polygon `profile` (counter-clockwise in z = 0) swept
// to z = height in one strip of two triangles per side, capped by fans from
// the profile's centroid. A regular k-gon profile is a k-facet cylinder.
inline MeshArrays Prism(const std::vector<std::array<double, 2>>& profile,
                        double height) {
  MeshArrays m;
  const uint32_t k = static_cast<uint32_t>(profile.size());
  double cx = 0, cy = 0;
  for (const auto& p : profile) {
    cx += p[0] / k;
    cy += p[1] / k;
  }
  for (double z : {0.0, height}) {
    for (const auto& p : profile) m.positions.push_back({p[0], p[1], z});
  }
  m.positions.push_back({cx, cy, 0});
  m.positions.push_back({cx, cy, height});
  const uint32_t bottom = 2 * k, top = 2 * k + 1;
  for (uint32_t i = 0; i < k; ++i) {
    const uint32_t j = (i + 1) % k;
    m.triangles.push_back({i, j, k + j});
    m.triangles.push_back({i, k + j, k + i});
    m.triangles.push_back({bottom, j, i});
    m.triangles.push_back({top, k + i, k + j});
  }
  return m;
}

inline std::vector<std::array<double, 2>> RegularPolygon(int k) {
  std::vector<std::array<double, 2>> p;
  for (int i = 0; i < k; ++i) {
    p.push_back({std::cos(2 * M_PI * i / k), std::sin(2 * M_PI * i / k)});
  }
  return p;
}

// The index of the edge between mesh vertices a and b (-1 if none).
inline int EdgeBetween(const TriMesh& mesh, int a, int b) {
  const auto h =
      mesh.find_halfedge(TriMesh::VertexHandle(a), TriMesh::VertexHandle(b));
  return h.is_valid() ? mesh.edge_handle(h).idx() : -1;
}

}  // namespace ridgeline::testing

#endif  // RIDGELINE_TESTS_CORE_TEST_MESHES_H_
