#include <catch2/catch.hpp>

#include <queue>

#include "analysis/design/design.hpp"
#include "tests/topopt/shin_design_text.hpp"
#include "core/input_error.hpp"
#include "analysis/shin/shin_problem.hpp"
#include "topopt/simp.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace blue::topopt;

namespace {

std::string replace_once(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  REQUIRE(at != std::string::npos);
  return s.replace(at, from.size(), to);
}

// Flood fill over face-neighbours of the elements with density > 0.5, from element `seed`.
std::vector<char> solid_component(const Grid& g, const Eigen::VectorXd& x, std::int64_t seed) {
  std::vector<char> seen(static_cast<std::size_t>(g.element_count()), 0);
  std::queue<std::array<int, 3>> q;
  const Eigen::Vector3d c = g.element_centre(seed) / g.h;
  q.push({int(c.x()), int(c.y()), g.is3d() ? int(c.z()) : 0});
  seen[static_cast<std::size_t>(seed)] = 1;
  const int nz = g.is3d() ? g.nelz : 1;
  while (!q.empty()) {
    const auto [i, j, k] = q.front();
    q.pop();
    const int d[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (const auto& o : d) {
      const int a = i + o[0], b = j + o[1], cc = k + o[2];
      if (a < 0 || b < 0 || cc < 0 || a >= g.nelx || b >= g.nely || cc >= nz) continue;
      const auto e = g.element(a, b, cc);
      if (seen[static_cast<std::size_t>(e)] || x[e] <= 0.5) continue;
      seen[static_cast<std::size_t>(e)] = 1;
      q.push({a, b, cc});
    }
  }
  return seen;
}

}  // namespace

TEST_CASE("shin: the embedded design's shin section carries the paper's 8 mm holes, 150 N and 90 % PLA",
          "[topopt][shin][paper]") {
  const blue::design::Design d = blue::test::paper_single_load_design();
  REQUIRE(d.shin.has_value());
  const blue::analysis::ShinSpec& s = *d.shin;
  CHECK_THAT(s.upper_hole.diameter, WithinRel(8e-3, 1e-12));  // paper: preservation diameter 8 mm
  CHECK_THAT(s.lower_hole.diameter, WithinRel(8e-3, 1e-12));
  CHECK_THAT(s.load, WithinRel(150.0, 1e-12));                // paper: 150 N at the lower hole
  CHECK_THAT(s.infill, WithinRel(0.9, 1e-12));                // paper: 90 % infill
  CHECK_THAT(s.youngs_modulus, WithinRel(0.9 * s.material.youngs_modulus, 1e-12));
  CHECK(s.upper_hole.y > s.lower_hole.y);
}

TEST_CASE("shin: a hole outside the domain or an unknown key is refused with file and line",
          "[topopt][shin]") {
  const std::string text = blue::test::paper_single_load_design_text();
  const std::string bad = replace_once(text, "lower: {x: shin_width/2, y: shin_end_margin", "lower: {x: 38 mm, y: shin_end_margin");
  CHECK_THROWS_AS(blue::design::load_design_text(bad, "bad.yaml"), blue::InputError);
  CHECK_THROWS_WITH(blue::design::load_design_text(bad, "bad.yaml"), Contains("outside the domain") && Contains("bad.yaml:"));
  const std::string typo = replace_once(text, "  ring_width: 3 mm", "  ring_widht: 3 mm");
  CHECK_THROWS_WITH(blue::design::load_design_text(typo, "typo.yaml"), Contains("ring_width"));
  const std::string neg = replace_once(text, "  ring_width: 3 mm", "  ring_width: -3 mm");
  CHECK_THROWS_AS(blue::design::load_design_text(neg, "neg.yaml"), blue::InputError);
}

TEST_CASE("shin: an element size that gives more than 100000 elements along a side is refused before any cast",
          "[topopt][shin][errors]") {
  blue::analysis::ShinSpec s = *blue::test::paper_single_load_design().shin;
  s.element_size = 1e-303;  // 40 mm / 1e-303 m = 4e301 elements: used to wrap to nelx = 0
  CHECK_THROWS_WITH(shin_problem(s, false), Contains("elements along the width") &&
                                                Contains("at most 100000"));
  s.element_size = 1e-3;
  s.width = 1e300;
  CHECK_THROWS_AS(shin_problem(s, false), blue::InputError);
}

TEST_CASE("shin: the 2D and 3D problems carry 150 N on the lower hole and solid rings around both holes",
          "[topopt][shin]") {
  const blue::analysis::ShinSpec s = *blue::test::paper_single_load_design().shin;
  for (bool three : {false, true}) {
    const Problem p = shin_problem(s, three);
    validate(p);
    const Eigen::MatrixXd F = load_matrix(p);
    const int d = p.grid.dim();
    double fx = 0, fy = 0;
    for (Eigen::Index i = 0; i < F.rows(); i += d) { fx += F(i, 0); fy += F(i + 1, 0); }
    CHECK_THAT(fx, WithinAbs(0.0, 1e-9));
    CHECK_THAT(fy, WithinRel(-150.0, 1e-12));
    const std::vector<signed char> st = passive_elements(p);
    int solid = 0, voids = 0;
    for (signed char v : st) { solid += v > 0; voids += v < 0; }
    CHECK(solid > 0);
    CHECK(voids > 0);
    // The hole centres are void, a point 5.5 mm from the lower centre (inside the 4..7 mm ring) is solid.
    const double h = p.grid.h;
    auto elem_at = [&](double x, double y) {
      return p.grid.element(int(x / h), int(y / h), three ? p.grid.nelz / 2 : 0);
    };
    CHECK(st[static_cast<std::size_t>(elem_at(s.lower_hole.x + 0.1 * h, s.lower_hole.y + 0.1 * h))] == -1);
    CHECK(st[static_cast<std::size_t>(elem_at(s.lower_hole.x + 5.5e-3, s.lower_hole.y))] == 1);
  }
}

TEST_CASE("shin: the optimized 2D shin is one connected solid joining both rings and keeps the holes",
          "[topopt][shin]") {
  const blue::analysis::ShinSpec s = *blue::test::paper_single_load_design().shin;
  const Problem p = shin_problem(s, false, 20);  // 2 mm elements: 20 x 80, fast
  SimpOptions o;
  o.volfrac = s.volume_fraction;
  o.penal = s.penal;
  o.rmin = shin_rmin_elements(s, p);
  o.filter = FilterKind::density;
  o.max_iterations = 150;
  const SimpResult r = run_simp(p, o);
  CHECK_THAT(r.volume_fraction, WithinAbs(s.volume_fraction, 2e-3));
  const Grid& g = p.grid;
  const auto lower_ring = g.element(int((s.lower_hole.x + 5.5e-3) / g.h), int(s.lower_hole.y / g.h));
  const auto upper_ring = g.element(int((s.upper_hole.x + 5.5e-3) / g.h), int(s.upper_hole.y / g.h));
  const auto lower_hole = g.element(int(s.lower_hole.x / g.h), int(s.lower_hole.y / g.h));
  CHECK(r.xPhys[lower_ring] == 1.0);
  CHECK(r.xPhys[lower_hole] == 0.0);
  const std::vector<char> comp = solid_component(g, r.xPhys, lower_ring);
  CHECK(comp[static_cast<std::size_t>(upper_ring)]);
  CHECK(std::isfinite(r.compliance));
  CHECK(r.compliance > 0);
}
