#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>

#include "core/input_error.hpp"
#include "topopt/problems/cantilever.hpp"
#include "topopt/problems/mbb.hpp"
#include "topopt/simp.hpp"
#include "topopt/solver/linear_solver.hpp"
#include "topopt/solver/mgcg_hex8.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace blue::topopt;

namespace {

SimpOptions top88_options(FilterKind f) {
  SimpOptions o;
  o.volfrac = 0.5;
  o.penal = 3.0;
  o.rmin = 1.5;
  o.filter = f;
  return o;
}

// Central-difference check of evaluate_compliance's gradient at a seeded random design.
void check_gradient(const Problem& p, const SimpOptions& o, double beta) {
  const Eigen::Index n = p.grid.element_count();
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.2, 0.9);
  Eigen::VectorXd x(n);
  for (Eigen::Index e = 0; e < n; ++e) x[e] = u(rng);
  const ComplianceEvaluation ev = evaluate_compliance(p, o, x, beta);
  const double scale = ev.dc_dx.cwiseAbs().maxCoeff();
  REQUIRE(scale > 0);
  const double h = 1e-6;
  for (Eigen::Index e = 0; e < n; ++e) {
    Eigen::VectorXd xp = x, xm = x;
    xp[e] += h;
    xm[e] -= h;
    const double fd = (evaluate_compliance(p, o, xp, beta).compliance - evaluate_compliance(p, o, xm, beta).compliance) / (2 * h);
    INFO("element " << e << " filter " << to_string(o.filter));
    CHECK_THAT(ev.dc_dx[e], WithinAbs(fd, 2e-6 * scale));
  }
}

}  // namespace

TEST_CASE("simp: mbb 60x20 with the sensitivity filter matches top88.m (94 iterations, c = 203.19)",
          "[topopt][simp][paper]") {
  // Reference: top88.m (Andreassen et al. 2011), typed from the paper's listing and run as
  // top88(60,20,0.5,3,1.5,1) in GNU Octave 7.3.0 (Debian bookworm) on this machine:
  // "It.: 94 Obj.: 203.1924576" (last printed line), mean(xPhys) = 0.499970.
  const SimpResult r = run_simp(mbb_problem(60, 20), top88_options(FilterKind::sensitivity));
  CHECK(r.iterations == 94);
  CHECK_THAT(r.compliance, WithinRel(203.1924576, 0.01));
  CHECK_THAT(r.compliance, WithinRel(203.1924576, 1e-6));  // in fact the same to 7 digits
  CHECK_THAT(r.volume_fraction, WithinAbs(0.499970, 1e-5));
  CHECK(r.converged);
  CHECK(r.history.size() == 94u);
}

TEST_CASE("simp: mbb 60x20 with the density filter matches top88.m (127 iterations, c = 218.80)",
          "[topopt][simp][paper]") {
  // Reference: top88(60,20,0.5,3,1.5,2) in GNU Octave 7.3.0, the paper's listing:
  // "It.: 127 Obj.: 218.8032211", mean(xPhys) = 0.499981.
  const SimpResult r = run_simp(mbb_problem(60, 20), top88_options(FilterKind::density));
  CHECK(r.iterations == 127);
  CHECK_THAT(r.compliance, WithinRel(218.8032211, 0.01));
  CHECK_THAT(r.compliance, WithinRel(218.8032211, 1e-6));
  CHECK_THAT(r.volume_fraction, WithinAbs(0.499981, 1e-5));
  CHECK(r.converged);
}

TEST_CASE("simp: compliance gradients match central finite differences for every filter",
          "[topopt][simp][closed-form]") {
  Problem p = mbb_problem(10, 5);
  // A second, weighted load case and a passive solid and void element make it less trivial.
  Load f2;
  f2.nodes = NodeSelection::nearest(Eigen::Vector3d(10, 5, 0));
  f2.force = Eigen::Vector3d(0.3, -0.5, 0);
  p.load_cases.push_back(LoadCase{"second", 0.7, {f2}});
  PassiveShape solid;
  solid.kind = PassiveShape::Kind::rectangle;
  solid.box_min = Eigen::Vector3d(6, 1, 0);
  solid.box_max = Eigen::Vector3d(7, 2, 0);
  PassiveShape hole;
  hole.kind = PassiveShape::Kind::circle;
  hole.solid = false;
  hole.centre = Eigen::Vector3d(3, 2.5, 0);
  hole.radius_outer = 0.8;
  p.passive = {solid, hole};
  for (FilterKind f : {FilterKind::none, FilterKind::sensitivity, FilterKind::density, FilterKind::heaviside}) {
    SimpOptions o = top88_options(f);
    o.rmin = 2.2;
    check_gradient(p, o, 4.0);
  }
}

TEST_CASE("simp: the sensitivity filter is top88's H(x.*dc)./Hs./max(1e-3,x) of the raw gradient",
          "[topopt][simp][paper]") {
  const Problem p = mbb_problem(8, 4);
  SimpOptions o = top88_options(FilterKind::sensitivity);
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(32, 0.1, 0.9);
  const ComplianceEvaluation ev = evaluate_compliance(p, o, x);
  // Hand-computed filter for the interior element (i, j) = (3, 1) of the 8x4 grid (rmin 1.5).
  const Grid& g = p.grid;
  double num = 0, den = 0;
  for (int di = -1; di <= 1; ++di)
    for (int dj = -1; dj <= 1; ++dj) {
      const double w = 1.5 - std::sqrt(double(di * di + dj * dj));
      const auto e = g.element(3 + di, 1 + dj);
      num += w * x[e] * ev.dc_dx[e];
      den += w;
    }
  const auto c = g.element(3, 1);
  CHECK_THAT(ev.dc_filtered[c], WithinRel(num / den / std::max(1e-3, x[c]), 1e-12));
}

TEST_CASE("simp: a symmetric beam under a central load gives a mirror-symmetric design",
          "[topopt][simp][closed-form]") {
  Problem p = mbb_problem(40, 20);
  p.name = "full beam";
  Support pin, roller;
  pin.nodes = NodeSelection::nearest(Eigen::Vector3d(0, 0, 0));
  roller.nodes = NodeSelection::nearest(Eigen::Vector3d(40, 0, 0));
  roller.fix_x = false;
  p.supports = {pin, roller};
  p.load_cases[0].loads[0].nodes = NodeSelection::nearest(Eigen::Vector3d(20, 20, 0));
  for (FilterKind f : {FilterKind::sensitivity, FilterKind::density}) {
    SimpOptions o = top88_options(f);
    o.max_iterations = 40;
    const SimpResult r = run_simp(p, o);
    double asym = 0;
    for (int j = 0; j < 20; ++j)
      for (int i = 0; i < 20; ++i)
        asym = std::max(asym, std::abs(r.xPhys[p.grid.element(i, j)] - r.xPhys[p.grid.element(39 - i, j)]));
    INFO("filter " << to_string(f));
    CHECK(asym < 1e-6);
  }
}

TEST_CASE("simp: the volume constraint holds at the end for OC, MMA, CCSAQ and heaviside",
          "[topopt][simp]") {
  const Problem p = mbb_problem(60, 20);
  struct Case { FilterKind f; OptimizerKind o; };
  for (Case c : {Case{FilterKind::density, OptimizerKind::oc}, Case{FilterKind::density, OptimizerKind::mma},
                 Case{FilterKind::density, OptimizerKind::ccsaq}, Case{FilterKind::heaviside, OptimizerKind::oc}}) {
    SimpOptions o = top88_options(c.f);
    o.optimizer = c.o;
    o.max_iterations = 300;
    const SimpResult r = run_simp(p, o);
    INFO(to_string(c.f) << " / " << to_string(c.o) << ": c = " << r.compliance << " after " << r.iterations);
    CHECK(r.volume_fraction <= 0.5 + 1e-3);
    CHECK(r.volume_fraction >= 0.5 - 5e-3);
    // Not a reference, a sanity band around top88's density-filter optimum (218.8): the other
    // updates land near it, the projected (black-and-white) design a little below it.
    CHECK(r.compliance < 1.08 * 218.8);
    CHECK(r.compliance > 0.80 * 218.8);
    if (c.f == FilterKind::heaviside) {
      int grey = 0;
      for (Eigen::Index e = 0; e < r.xPhys.size(); ++e) grey += r.xPhys[e] > 0.1 && r.xPhys[e] < 0.9;
      CHECK(grey < 0.05 * r.xPhys.size());  // projection makes the design (nearly) black and white
    }
  }
}

TEST_CASE("simp: passive solid and void elements stay at 1 and 0", "[topopt][simp]") {
  Problem p = cantilever_problem(40, 20);
  PassiveShape hole;
  hole.kind = PassiveShape::Kind::circle;
  hole.solid = false;
  hole.centre = Eigen::Vector3d(12, 10, 0);
  hole.radius_outer = 4;
  PassiveShape ring = hole;
  ring.kind = PassiveShape::Kind::ring;
  ring.solid = true;
  ring.centre = Eigen::Vector3d(28, 10, 0);
  ring.radius_inner = 3;
  ring.radius_outer = 5;
  p.passive = {hole, ring};
  const std::vector<signed char> state = passive_elements(p);
  int solid = 0, voids = 0;
  for (signed char s : state) { solid += s > 0; voids += s < 0; }
  REQUIRE(solid > 20);
  REQUIRE(voids > 20);
  for (FilterKind f : {FilterKind::sensitivity, FilterKind::density, FilterKind::heaviside})
    for (OptimizerKind opt : {OptimizerKind::oc, OptimizerKind::mma}) {
      SimpOptions o = top88_options(f);
      o.optimizer = opt;
      o.max_iterations = 25;
      const SimpResult r = run_simp(p, o);
      for (std::size_t e = 0; e < state.size(); ++e)
        if (state[e]) REQUIRE(r.xPhys[static_cast<Eigen::Index>(e)] == (state[e] > 0 ? 1.0 : 0.0));
    }
}

TEST_CASE("simp: a full-density slender cantilever has the Timoshenko-beam compliance within 2 %",
          "[topopt][simp][closed-form]") {
  // Plane-stress cantilever L = 200, H = 10 (L/H = 20), t = 1, E = 1, nu = 0.3, clamped at x = 0,
  // tip shear P = 1 spread uniformly over the end nodes. Beam theory (Timoshenko, kappa = 5/6):
  // delta = P L^3 / (3 E I) + P L / (kappa G A), I = t H^3 / 12, G = E / (2 (1 + nu)); c = P delta.
  const double L = 200, H = 10, E = 1, nu = 0.3, P = 1;
  Problem p = cantilever_problem(200, 10);
  p.load_cases[0].loads[0].nodes = NodeSelection::on_side(Side::xmax, "end");
  p.load_cases[0].loads[0].force = Eigen::Vector3d(0, -P, 0);
  const double I = H * H * H / 12, G = E / (2 * (1 + nu));
  const double delta = P * L * L * L / (3 * E * I) + P * L / (5.0 / 6.0 * G * H);
  SimpOptions o = top88_options(FilterKind::none);
  const ComplianceEvaluation ev = evaluate_compliance(p, o, Eigen::VectorXd::Ones(p.grid.element_count()));
  CHECK_THAT(ev.compliance, WithinRel(P * delta, 0.02));
}

TEST_CASE("simp: bad inputs are refused with InputError naming the field", "[topopt][simp]") {
  const Problem p = mbb_problem(20, 10);
  auto fails_with = [&](SimpOptions o, const std::string& what) {
    try {
      run_simp(p, o);
      FAIL("no InputError for " << what);
    } catch (const blue::InputError& e) {
      CHECK_THAT(e.what(), Contains(what));
    }
  };
  SimpOptions o = top88_options(FilterKind::density);
  o.volfrac = 0.0;
  fails_with(o, "volfrac");
  o.volfrac = 1.2;
  fails_with(o, "volfrac");
  o.volfrac = 0.5;
  o.rmin = 0.0;
  fails_with(o, "rmin");
  o.rmin = -1.0;
  fails_with(o, "rmin");
  o.rmin = 1.5;
  o.volfrac = 1.0;  // (0, 1] includes 1
  CHECK_NOTHROW(run_simp(p, [&] { SimpOptions q = o; q.max_iterations = 2; return q; }()));
  CHECK_THROWS_WITH(run_simp(mbb_problem(1, 10), top88_options(FilterKind::density)), Contains("nelx"));
  CHECK_THROWS_AS(run_simp(mbb_problem(1, 10), top88_options(FilterKind::density)), blue::InputError);
  Problem q = mbb_problem(20, 10);
  PassiveShape hole;
  hole.kind = PassiveShape::Kind::circle;
  hole.solid = false;
  hole.centre = Eigen::Vector3d(19, 5, 0);
  hole.radius_outer = 3;  // sticks out of the 20 x 10 domain
  q.passive = {hole};
  CHECK_THROWS_WITH(run_simp(q, top88_options(FilterKind::density)), Contains("outside the domain"));
  CHECK_THROWS_AS(parse_filter("median"), blue::InputError);
  CHECK_THROWS_AS(parse_optimizer("sgd"), blue::InputError);
}

TEST_CASE("simp: a grid that cannot fit in memory is refused with the estimate", "[topopt][simp]") {
  const Problem p = mbb_problem(20000, 20000);
  SimpOptions o = top88_options(FilterKind::density);
  o.memory_limit_bytes = 1ull << 30;
  CHECK_THROWS_WITH(run_simp(p, o), Contains("GiB"));
  CHECK(estimate_memory_bytes(p.grid, SolverKind::direct, 1, 1.5) > (1ull << 34));
}

TEST_CASE("simp: the multigrid memory estimate counts the hierarchy, U and the element vectors and covers the measured peaks",
          "[topopt][simp][mgcg]") {
  // Lower bound from the layout of a multigrid run (issue 28): the solver's own estimate
  // (MgcgHex8Solver), U (a double per dof) and the loop's 8 element vectors; the estimate adds
  // the load case's vector, flags, 5 % and a 20 MB process baseline, so it stays under 1.25x the
  // bound plus that baseline. Measured peaks (VmHWM of `blue topopt 3d --nelx .. --max-iter 3`,
  // topopt/README.md): 80x40x40 97176 kB, 400x200x200 7531700 kB; the estimate must not be
  // below them (the guard refuses runs by it) and within 10 % above.
  auto estimate = [](int nx, int ny, int nz) {
    return double(estimate_memory_bytes(Grid{nx, ny, nz, 1e-3}, SolverKind::mgcg, 1, 1.5));
  };
  using N3 = std::array<int, 3>;
  for (const N3& n : {N3{80, 40, 40}, N3{200, 100, 100}, N3{400, 200, 200}}) {
    const double nel = double(n[0]) * n[1] * n[2], ndof = 3.0 * (n[0] + 1) * (n[1] + 1) * (n[2] + 1);
    const double lower = double(MgcgHex8Solver::estimate_memory_bytes(n[0], n[1], n[2])) + ndof * 8 + 8 * nel * 8;
    INFO(n[0] << "x" << n[1] << "x" << n[2]);
    CHECK(estimate(n[0], n[1], n[2]) >= lower);
    CHECK(estimate(n[0], n[1], n[2]) <= 1.25 * lower + 20e6);
  }
  const double peak128k = 97176.0 * 1024, peak16m = 7531700.0 * 1024;
  CHECK(estimate(80, 40, 40) >= peak128k);
  CHECK(estimate(80, 40, 40) <= 1.1 * peak128k);
  CHECK(estimate(400, 200, 200) >= peak16m);
  CHECK(estimate(400, 200, 200) <= 1.1 * peak16m);
}

TEST_CASE("simp: a loose CG tolerance before the last iterations keeps top88's result with fewer CG iterations",
          "[topopt][simp][mgcg]") {
  // Reference: top88(60,20,0.5,3,1.5,2) in GNU Octave 7.3.0 (the case above): 127 iterations,
  // "Obj.: 218.8032211". 60 x 20 = 1200 elements selects the multigrid-CG solver; a coarsest
  // level of a few hundred dofs keeps it a hierarchy (by default 60 x 20 is one banded direct
  // level, which needs no CG iterations to save).
  SimpOptions tight = top88_options(FilterKind::density);
  tight.solver.kind = SolverKind::mgcg;
  tight.solver.mg_coarse_work = 2e5;
  SimpOptions loose = tight;
  loose.solver.rtol_early = 1e-3;
  const SimpResult a = run_simp(mbb_problem(60, 20), tight);
  const SimpResult b = run_simp(mbb_problem(60, 20), loose);
  REQUIRE(a.converged);
  REQUIRE(b.converged);
  // The design path moves by far less than the update's own step: the same optimum, to
  // well below the 4 digits a report prints, within an iteration or two.
  CHECK(std::abs(b.iterations - a.iterations) <= 2);
  CHECK_THAT(b.compliance, WithinRel(218.8032211, 1e-4));
  CHECK_THAT(b.volume_fraction, WithinAbs(0.499981, 1e-4));
  CHECK((b.xPhys - a.xPhys).cwiseAbs().maxCoeff() < 0.05);
  // Fewer CG iterations in all.
  CHECK(b.linear_iterations * b.iterations < 0.7 * a.linear_iterations * a.iterations);
  // The loop stops by the change only after a solve at the final tolerance: the stopping
  // iteration's CG ran to 1e-8, which from a warm start takes more iterations than any loose
  // (1e-3) one took (those after a change > 2 tolx; measured: at most 8 against 18).
  REQUIRE(b.history.size() >= 3u);
  int loose_max = 0;
  for (std::size_t i = 1; i + 1 < b.history.size(); ++i)
    if (b.history[i - 1].change > 2 * loose.tolx) loose_max = std::max(loose_max, b.history[i].linear_iterations);
  CHECK(b.history.back().linear_iterations > loose_max);
  // A capped run solves its last allowed iteration at the final tolerance too: its compliance
  // is that of the all-tight run's design analysed at rtol to within the loose path's drift.
  loose.max_iterations = 30;
  tight.max_iterations = 30;
  const SimpResult c = run_simp(mbb_problem(60, 20), loose), d = run_simp(mbb_problem(60, 20), tight);
  CHECK_FALSE(c.converged);
  CHECK_THAT(c.compliance, WithinRel(d.compliance, 1e-3));
  int capped_loose_max = 0;
  for (std::size_t i = 0; i + 1 < c.history.size(); ++i)
    capped_loose_max = std::max(capped_loose_max, c.history[i].linear_iterations);
  CHECK(c.history.back().linear_iterations > capped_loose_max);
  // Refused outside [0, 1).
  loose.solver.rtol_early = 1.5;
  CHECK_THROWS_WITH(run_simp(mbb_problem(60, 20), loose), Contains("rtol_early"));
}
