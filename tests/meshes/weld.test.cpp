// Tests of meshes/weld: the tolerance weld merges exactly the vertices within the tolerance,
// never moves one further than it, and closes a seam whose copies differ in the last float bit.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "core/input_error.hpp"
#include "meshes/cgal/mesh_checks.hpp"
#include "meshes/primitives/primitives.hpp"
#include "meshes/weld.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;
using namespace blue::meshes;

namespace {
// A strip of triangles along x: vertices (k d, 0, 0) and (k d, 1, 0), k = 0..n-1.
TriangleMesh strip(int n, double d) {
  TriangleMesh m;
  m.V.resize(2 * n, 3);
  for (int k = 0; k < n; ++k) {
    m.V.row(2 * k) << k * d, 0, 0;
    m.V.row(2 * k + 1) << k * d, 1, 0;
  }
  m.F.resize(2 * (n - 1), 3);
  for (int k = 0; k + 1 < n; ++k) {
    m.F.row(2 * k) << 2 * k, 2 * k + 2, 2 * k + 1;
    m.F.row(2 * k + 1) << 2 * k + 1, 2 * k + 2, 2 * k + 3;
  }
  return m;
}
}  // namespace

TEST_CASE("weld: a box split along a seam one float ulp apart closes, the volume unchanged to 1e-12", "[meshes][weld][closed-form]") {
  // Box 40 x 30 x 20 mm; the faces of the x > 0 half get their own copies of the vertices on
  // the plane x = 0, 2^-30 m higher in y: one float ulp at |y| = 0.015 m (in [2^-7, 2^-6)).
  TriangleMesh m = make_box({0.04, 0.03, 0.02}, 2);
  const Eigen::Index n = m.V.rows();
  std::vector<int> copy_of(static_cast<std::size_t>(n), -1);
  int copies = 0;
  for (Eigen::Index v = 0; v < n; ++v) {
    if (m.V(v, 0) != 0.0) continue;
    copy_of[static_cast<std::size_t>(v)] = static_cast<int>(m.V.rows());
    m.V.conservativeResize(m.V.rows() + 1, 3);
    m.V.row(m.V.rows() - 1) = m.V.row(v);
    m.V(m.V.rows() - 1, 1) += std::ldexp(1.0, -30);
    ++copies;
  }
  for (Eigen::Index f = 0; f < m.F.rows(); ++f) {
    const double cx = (m.V(m.F(f, 0), 0) + m.V(m.F(f, 1), 0) + m.V(m.F(f, 2), 0)) / 3;
    if (cx <= 0) continue;
    for (int k = 0; k < 3; ++k)
      if (m.F(f, k) < n && copy_of[static_cast<std::size_t>(m.F(f, k))] >= 0) m.F(f, k) = copy_of[static_cast<std::size_t>(m.F(f, k))];
  }
  REQUIRE(copies == 8);  // the 3 x 3 lattice of the x = 0 plane, less its centre (inside): the ring of 8
  const MeshCheck open = check_mesh(m);
  CHECK_FALSE(open.closed);
  CHECK(open.boundary_edges == 2 * 8);
  const WeldReport r = weld_vertices(m, default_weld_tolerance(m));
  CHECK(r.merged_vertices == 8);
  CHECK(r.collapsed_faces == 0);
  CHECK_THAT(r.max_distance, WithinRel(std::ldexp(1.0, -30), 1e-6));  // 1e-6: 0.015 + 2^-30 rounds in double
  CHECK_THAT(r.tolerance, WithinRel(0.02 * std::ldexp(1.0, -22), 1e-15));  // 2^-22 x largest |coordinate| 0.02 m
  CHECK(m.vertex_count() == static_cast<std::size_t>(n));
  const MeshCheck c = check_mesh(m);
  CHECK(c.ok());
  CHECK_THAT(c.volume, WithinRel(0.04 * 0.03 * 0.02, 1e-12));
  CHECK(r.summary().find("welded 8 vertices") != std::string::npos);
  CHECK(r.summary().find("largest distance merged 9.31e-10 m") != std::string::npos);
}

TEST_CASE("weld: no vertex moves further than the tolerance, so a chain of close points is not collapsed", "[meshes][weld]") {
  // Columns 0.5 apart along x (rows 1 apart) with tolerance 0.9: greedy in index order, column
  // 0 takes column 1 (0.5), column 2 is 1.0 from column 0 and becomes a representative taking
  // column 3, and so on: 10 columns -> 5, though every column is within 0.9 of the next.
  TriangleMesh m = strip(10, 0.5);
  const WeldReport r = weld_vertices(m, 0.9);
  CHECK(r.merged_vertices == 10);  // 5 columns x 2 rows merged into their left neighbour
  CHECK(r.max_distance <= 0.9);
  CHECK_THAT(r.max_distance, WithinRel(0.5, 1e-12));
  CHECK(m.vertex_count() == 10);
  // Faces whose corners merged are removed and counted: triangles of merged column pairs.
  CHECK(r.collapsed_faces == 10);
  CHECK(m.triangle_count() == 8);
}

TEST_CASE("weld: a tolerance below every distance changes nothing, and a bad tolerance is refused", "[meshes][weld][errors]") {
  TriangleMesh m = make_sphere(0.01, 16);
  const TriangleMesh before = m;
  const WeldReport r = weld_vertices(m, 1e-9);
  CHECK(r.merged_vertices == 0);
  CHECK(m.V == before.V);
  CHECK(m.F == before.F);
  CHECK_THROWS_WITH(weld_vertices(m, 0.0), Contains("weld tolerance") && Contains("must be > 0"));
  CHECK_THROWS_AS(weld_vertices(m, NAN), blue::InputError);
  CHECK(default_weld_tolerance(TriangleMesh{}) == 0.0);
}
