// Tests of meshes/primitives: every solid is closed, manifold, outward, and its volume is the
// closed form of the inscribed polyhedron (and tends to the smooth solid's as O(1/n^2)).
#include <catch2/catch.hpp>

#include <cmath>

#include "core/input_error.hpp"
#include "meshes/cgal/mesh_checks.hpp"
#include "meshes/primitives/primitives.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace blue::meshes;

namespace {
void require_sound(const TriangleMesh& m) {
  const MeshCheck c = check_mesh(m);
  INFO("problems: " << (c.problems.empty() ? std::string("none") : c.problems.front()));
  CHECK(c.ok());
  CHECK(c.shells == 1);
}
}  // namespace

TEST_CASE("primitives: box is a sound closed mesh with volume lx*ly*lz at any division", "[meshes][primitives][closed-form]") {
  for (int n : {1, 2, 5}) {
    const TriangleMesh b = make_box({0.03, 0.02, 0.01}, n);
    require_sound(b);
    CHECK(b.triangle_count() == static_cast<std::size_t>(12 * n * n));
    CHECK_THAT(check_mesh(b).volume, WithinRel(0.03 * 0.02 * 0.01, 1e-13));
  }
}

TEST_CASE("primitives: cylinder volume is the inscribed prism's (n/2) r^2 sin(2pi/n) L", "[meshes][primitives][closed-form]") {
  const double r = 0.01, L = 0.05;
  for (int n : {8, 16, 64}) {
    const TriangleMesh c = make_cylinder(r, L, n);
    require_sound(c);
    CHECK_THAT(check_mesh(c).volume, WithinRel(0.5 * n * r * r * std::sin(2 * M_PI / n) * L, 1e-12));
  }
}

TEST_CASE("primitives: tube volume is the outer prism minus the inner prism", "[meshes][primitives][closed-form]") {
  const double ro = 0.01, ri = 0.006, L = 0.02;
  const int n = 32;
  const TriangleMesh t = make_tube(ro, ri, L, n);
  require_sound(t);
  CHECK_THAT(check_mesh(t).volume, WithinRel(0.5 * n * (ro * ro - ri * ri) * std::sin(2 * M_PI / n) * L, 1e-12));
}

TEST_CASE("primitives: sphere volume converges to 4/3 pi r^3 with error falling ~4x per doubling", "[meshes][primitives][closed-form]") {
  const double r = 0.02, exact = 4.0 / 3.0 * M_PI * r * r * r;
  double prev = NAN;
  for (int n : {16, 32, 64, 128}) {
    const TriangleMesh s = make_sphere(r, n);
    require_sound(s);
    const double err = (exact - check_mesh(s).volume) / exact;
    CHECK(err > 0);  // inscribed: always below
    if (std::isfinite(prev)) CHECK_THAT(prev / err, WithinAbs(4.0, 0.3));
    prev = err;
  }
}

TEST_CASE("primitives: extruded plate with two holes has volume (A_outline - A_holes) * L", "[meshes][primitives][closed-form]") {
  const Loop outline = rectangle_loop({0, 0}, 0.06, 0.03);
  const std::vector<Loop> holes{circle_loop({-0.015, 0}, 0.004, 24), circle_loop({0.015, 0}, 0.004, 24)};
  const TriangleMesh p = make_extrusion(outline, holes, 0.005);
  require_sound(p);
  const double a = 0.06 * 0.03 - 2 * 0.5 * 24 * 0.004 * 0.004 * std::sin(2 * M_PI / 24);
  CHECK_THAT(check_mesh(p).volume, WithinRel(a * 0.005, 1e-12));
  // A clockwise outline is accepted the same way.
  Loop cw(outline.rbegin(), outline.rend());
  CHECK_THAT(check_mesh(make_extrusion(cw, holes, 0.005)).volume, WithinRel(a * 0.005, 1e-12));
}

TEST_CASE("primitives: bad sizes and crossing holes are refused with the argument named", "[meshes][primitives][errors]") {
  CHECK_THROWS_WITH(make_box({0.01, -0.01, 0.01}), Catch::Contains("box size y"));
  CHECK_THROWS_WITH(make_cylinder(0.01, 0.02, 2), Catch::Contains("circle segments"));
  CHECK_THROWS_WITH(make_tube(0.01, 0.02, 0.02, 16), Catch::Contains("inner radius"));
  CHECK_THROWS_WITH(make_sphere(0.01, 7), Catch::Contains("even"));
  const Loop outline = rectangle_loop({0, 0}, 0.02, 0.02);
  CHECK_THROWS_AS(make_extrusion(outline, {circle_loop({0.009, 0}, 0.004, 16)}, 0.01), blue::InputError);
}
