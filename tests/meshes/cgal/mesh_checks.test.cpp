// Tests of meshes/cgal/mesh_checks: each flaw of a closed mesh is detected and named, and
// repair fixes what it can (and reports it) without changing the volume of a sound solid.
#include <catch2/catch.hpp>

#include <algorithm>

#include "meshes/cgal/mesh_checks.hpp"
#include "meshes/primitives/primitives.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;
using namespace blue::meshes;

namespace {
bool any_contains(const std::vector<std::string>& lines, const std::string& what) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(what) != std::string::npos; });
}
std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}
TriangleMesh without_face(TriangleMesh m, Eigen::Index f) {
  m.F.row(f) = m.F.row(m.F.rows() - 1);
  m.F.conservativeResize(m.F.rows() - 1, 3);
  return m;
}
}  // namespace

TEST_CASE("mesh_checks: a sound box passes every check and has the exact volume", "[meshes][cgal][closed-form]") {
  const MeshCheck c = check_mesh(make_box({0.02, 0.03, 0.04}, 3));
  CHECK(c.ok());
  CHECK(c.bounds_volume());
  CHECK(c.problems.empty());
  CHECK(c.boundary_edges == 0);
  CHECK(c.shells == 1);
  CHECK_THAT(c.volume, WithinRel(0.02 * 0.03 * 0.04, 1e-13));
}

TEST_CASE("mesh_checks: a hole is reported as boundary edges, repair cannot close it", "[meshes][cgal]") {
  TriangleMesh m = without_face(make_box({0.01, 0.01, 0.01}, 2), 5);
  const MeshCheck c = check_mesh(m);
  CHECK_FALSE(c.closed);
  CHECK_FALSE(c.bounds_volume());
  CHECK(c.boundary_edges == 3);
  CHECK(any_contains(c.problems, "open: 3 boundary edges"));
  const RepairReport r = repair_mesh(m);
  CHECK(any_contains(r.actions, "still open"));
  CHECK_FALSE(check_mesh(m).closed);
}

TEST_CASE("mesh_checks: an inside-out mesh is closed but not outward, repair orients it", "[meshes][cgal]") {
  TriangleMesh m = make_sphere(0.01, 16);
  const double v = check_mesh(m).volume;
  m.F.col(1).swap(m.F.col(2));
  MeshCheck c = check_mesh(m);
  CHECK(c.closed);
  CHECK(c.consistently_oriented);
  CHECK_FALSE(c.outward);
  CHECK(c.bounds_volume());  // flipping all faces gives the solid
  CHECK_THAT(c.volume, WithinRel(-v, 1e-12));
  CHECK(any_contains(c.problems, "inside-out"));
  const RepairReport r = repair_mesh(m);
  CHECK(any_contains(r.actions, "oriented"));
  c = check_mesh(m);
  CHECK(c.ok());
  CHECK_THAT(c.volume, WithinRel(v, 1e-12));
}

TEST_CASE("mesh_checks: a flipped half is reported as inconsistent edges and repaired", "[meshes][cgal]") {
  TriangleMesh m = make_sphere(0.01, 16);
  const double v = check_mesh(m).volume;
  for (Eigen::Index f = 0; f < m.F.rows(); ++f)
    if (m.V.row(m.F(f, 0)).z() + m.V.row(m.F(f, 1)).z() + m.V.row(m.F(f, 2)).z() > 0) std::swap(m.F(f, 1), m.F(f, 2));
  MeshCheck c = check_mesh(m);
  CHECK(c.closed);
  CHECK_FALSE(c.consistently_oriented);
  CHECK_FALSE(c.bounds_volume());
  CHECK(c.inconsistent_edges == 16);  // the equator: 16 edges
  CHECK(any_contains(c.problems, "flipped"));
  const RepairReport r = repair_mesh(m);
  INFO(joined(r.actions));
  c = check_mesh(m);
  CHECK(c.ok());
  CHECK_THAT(c.volume, WithinRel(v, 1e-12));
}

TEST_CASE("mesh_checks: duplicate and zero-area faces are counted, repair removes them with the volume unchanged", "[meshes][cgal]") {
  TriangleMesh m = make_box({0.01, 0.02, 0.03}, 2);
  const double v = check_mesh(m).volume;
  const Eigen::Index nf = m.F.rows(), nv = m.V.rows();
  // Duplicate of face 0; a face with a repeated vertex; a zero-area sliver on an edge midpoint.
  m.F.conservativeResize(nf + 2, 3);
  m.F.row(nf) = m.F.row(0);
  m.F.row(nf + 1) << m.F(1, 0), m.F(1, 0), m.F(1, 1);
  MeshCheck c = check_mesh(m);
  CHECK(c.duplicate_faces == 1);
  CHECK(c.degenerate_faces == 1);
  CHECK_FALSE(c.manifold);  // the duplicated face puts 3 faces on its edges
  CHECK_FALSE(c.ok());
  CHECK(any_contains(c.problems, "duplicate"));
  CHECK(any_contains(c.problems, "degenerate"));
  const RepairReport r = repair_mesh(m);
  INFO(joined(r.actions));
  CHECK(any_contains(r.actions, "duplicate"));
  CHECK(any_contains(r.actions, "repeated vertex"));
  c = check_mesh(m);
  CHECK(c.ok());
  CHECK_THAT(c.volume, WithinRel(v, 1e-12));
  (void)nv;
}

TEST_CASE("mesh_checks: two disjoint boxes are two shells, still a sound solid", "[meshes][cgal]") {
  TriangleMesh a = make_box({0.01, 0.01, 0.01}), b = make_box({0.01, 0.01, 0.01});
  b.V.col(0).array() += 0.05;
  append(a, b);
  const MeshCheck c = check_mesh(a);
  CHECK(c.shells == 2);
  CHECK(c.ok());
  CHECK(any_contains(c.notes, "2 shells"));
  CHECK_THAT(c.volume, WithinRel(2e-6, 1e-12));
}

TEST_CASE("mesh_checks: a cavity (inward shell inside an outward one) is a sound solid", "[meshes][cgal]") {
  TriangleMesh a = make_box({0.02, 0.02, 0.02}), b = make_box({0.01, 0.01, 0.01});
  b.F.col(1).swap(b.F.col(2));
  append(a, b);
  const MeshCheck c = check_mesh(a);
  CHECK(c.ok());
  CHECK(c.cavities == 1);
  CHECK_THAT(c.volume, WithinRel(8e-6 - 1e-6, 1e-12));
}

TEST_CASE("mesh_checks: overlapping boxes are self-intersecting, touching faces of one box are not", "[meshes][cgal]") {
  TriangleMesh a = make_box({0.02, 0.02, 0.02}), b = make_box({0.02, 0.02, 0.02});
  b.V.array() += 0.005;
  append(a, b);
  MeshCheck c = check_mesh(a);
  CHECK(c.self_intersecting);
  CHECK(c.self_intersecting_pairs > 0);
  CHECK_FALSE(c.bounds_volume());
  CHECK(any_contains(c.problems, "self-intersecting"));
  c = check_mesh(a, /*check_self_intersections=*/false);
  CHECK_FALSE(c.self_intersections_checked);
  CHECK(any_contains(c.notes, "not checked"));
  CHECK_FALSE(check_mesh(make_sphere(0.01, 32)).self_intersecting);
}

TEST_CASE("mesh_checks: out-of-range face indices are an input error", "[meshes][cgal][errors]") {
  TriangleMesh m = make_box({0.01, 0.01, 0.01});
  m.F(3, 1) = 99;
  CHECK_THROWS_WITH(check_mesh(m), Contains("face 3 corner 1 = 99"));
}

TEST_CASE("mesh_checks: coincident vertices that split the topology are reported, repair merges them", "[meshes][cgal]") {
  TriangleMesh m = make_box({0.01, 0.01, 0.01});
  // Give face 0 its own copy of its first vertex (same position): seams open.
  const Eigen::Index nv = m.V.rows();
  m.V.conservativeResize(nv + 1, 3);
  m.V.row(nv) = m.V.row(m.F(0, 0));
  m.F(0, 0) = static_cast<int>(nv);
  MeshCheck c = check_mesh(m);
  CHECK(c.coincident_vertices == 1);
  CHECK_FALSE(c.closed);
  const RepairReport r = repair_mesh(m);
  CHECK(any_contains(r.actions, "merged 1 vertices"));
  CHECK(check_mesh(m).ok());
}

TEST_CASE("mesh_checks: a solid inside another solid (same orientation) is an overlap, not a cavity", "[meshes][cgal]") {
  TriangleMesh a = make_box({0.02, 0.02, 0.02}), b = make_box({0.01, 0.01, 0.01});
  append(a, b);
  const MeshCheck c = check_mesh(a);
  CHECK(c.nested_shells == 1);
  CHECK_FALSE(c.bounds_volume());
  CHECK(any_contains(c.problems, "volume counted twice"));
}

TEST_CASE("mesh_checks: soup self-intersection count agrees with CGAL PMP::self_intersections", "[meshes][cgal][independent]") {
  // Second algorithm: CGAL's own Surface_mesh self-intersection test (same predicates, but
  // its own adjacency handling), on meshes where both apply.
  TriangleMesh a = make_box({0.02, 0.02, 0.02}, 2), b = make_sphere(0.012, 24);
  b.V.col(0).array() += 0.01;
  append(a, b);
  const auto pmp = pmp_self_intersection_count(a);
  REQUIRE(pmp.has_value());
  CHECK(*pmp > 0);
  CHECK(check_mesh(a).self_intersecting_pairs == *pmp);
  const auto none = pmp_self_intersection_count(make_sphere(0.01, 32));
  REQUIRE(none.has_value());
  CHECK(*none == 0);
}

TEST_CASE("mesh_checks: the two-thread self-intersection grid finds what CGAL PMP finds (60k faces)", "[meshes][cgal][independent]") {
  // From 20,000 faces the grid search runs on a second thread beside the other checks, and
  // both threads take its tasks (chunks of cells).
  TriangleMesh a = make_sphere(0.02, 176), b = make_sphere(0.02, 176);
  b.V.col(0).array() += 0.025;  // overlap across the median split plane
  append(a, b);
  REQUIRE(a.triangle_count() > 50000);
  const auto pmp = pmp_self_intersection_count(a);
  REQUIRE(pmp.has_value());
  const MeshCheck c = check_mesh(a);
  CHECK(*pmp > 100);
  CHECK(c.self_intersecting_pairs == *pmp);
}

namespace {
// Centroid of face f of `m` [m].
Eigen::RowVector3d centroid(const TriangleMesh& m, Eigen::Index f) {
  return (m.V.row(m.F(f, 0)) + m.V.row(m.F(f, 1)) + m.V.row(m.F(f, 2))) / 3.0;
}
}  // namespace

TEST_CASE("mesh_checks: faces far larger than the grid cells are tested too (count as CGAL PMP's)", "[meshes][cgal][independent]") {
  // A coarse sphere (faces ~20 mm) through a fine one of the same radius (faces ~1.6 mm,
  // 39,600 of them): the grid cells are sized by the mean face (~3 mm), so most coarse faces span
  // more than 64 cells and take the box-intersection path against all the others.
  TriangleMesh a = make_sphere(0.05, 16), b = make_sphere(0.05, 200);
  b.V.col(0).array() += 0.03;
  append(a, b);
  const auto pmp = pmp_self_intersection_count(a);
  REQUIRE(pmp.has_value());
  CHECK(*pmp > 0);
  const MeshCheck c = check_mesh(a);
  CHECK(c.self_intersecting_pairs == *pmp);
  REQUIRE(c.self_intersection_examples.size() == 5);
  CHECK(std::is_sorted(c.self_intersection_examples.begin(), c.self_intersection_examples.end()));
}

TEST_CASE("mesh_checks: a fine detail crowded into few grid cells is tested too (count as CGAL PMP's)", "[meshes][cgal][independent]") {
  // 3,968 faces of ~0.1 m set the grid's cell size; a 0.1 mm sphere of 19,320 faces through one
  // of them falls into one or two cells: too many pairs for the grid, so the whole mesh takes the
  // box-intersection path.
  TriangleMesh a = make_sphere(1.0, 64), b = make_sphere(1e-4, 140);
  b.V.rowwise() += centroid(a, 1000);
  append(a, b);
  const auto pmp = pmp_self_intersection_count(a);
  REQUIRE(pmp.has_value());
  CHECK(*pmp > 0);
  CHECK(check_mesh(a).self_intersecting_pairs == *pmp);
}
