#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

#include "core/input_error.hpp"
#include "topopt/fe/stress.hpp"
#include "topopt/problem.hpp"
#include "topopt/simp.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace blue::topopt;

namespace {

Problem plate(int nelx, int nely, int nelz, double h, double t) {
  Problem p;
  p.name = "validation";
  p.grid = Grid{nelx, nely, nelz, h};
  p.material.youngs_modulus = 3.0e9;  // Pa (PLA-like)
  p.material.poisson_ratio = 0.3;
  p.material.thickness = t;
  return p;
}

StressOptions direct() {
  StressOptions o;
  o.solver.kind = SolverKind::direct;
  return o;
}

// Densities 1, and 0 inside the circle of radius r about c (elements whose centre is inside).
Eigen::VectorXd solid_with_hole(const Grid& g, const Eigen::Vector3d& c, double r) {
  Eigen::VectorXd x = Eigen::VectorXd::Ones(g.element_count());
  for (Eigen::Index e = 0; e < x.size(); ++e) {
    Eigen::Vector3d d = g.element_centre(e) - c;
    d.z() = 0;
    if (d.norm() < r) x[e] = 0.0;
  }
  return x;
}

}  // namespace

TEST_CASE("stress: von Mises of uniaxial, pure shear and hydrostatic states", "[topopt][stress][closed-form]") {
  // Distortion-energy definitions: uniaxial s -> s; pure shear t -> sqrt(3) t; hydrostatic -> 0.
  CHECK_THAT(von_mises_2d(10.0, 0.0, 0.0), WithinRel(10.0, 1e-14));
  CHECK_THAT(von_mises_2d(0.0, 0.0, 2.0), WithinRel(2.0 * std::sqrt(3.0), 1e-14));
  CHECK_THAT(von_mises_2d(5.0, 5.0, 0.0), WithinRel(5.0, 1e-14));  // equibiaxial plane stress
  Eigen::Matrix<double, 6, 1> s;
  s << 7, 7, 7, 0, 0, 0;
  CHECK_THAT(von_mises_3d(s), WithinAbs(0.0, 1e-12));
  s << 3, 0, 0, 0, 0, 0;
  CHECK_THAT(von_mises_3d(s), WithinRel(3.0, 1e-14));
}

TEST_CASE("stress: a strip pulled through pin holes carries F / (W t) away from the holes to 1 %",
          "[topopt][stress][closed-form]") {
  // Saint-Venant: far from the pin holes the section carries the uniform stress F / (W t).
  // Strip 20 x 160 mm, 2 mm thick, 8 mm holes 15 mm from each end (the shin's layout): the
  // upper hole held, 1000 N pulling on the lower hole's bearing half.
  const double h = 1e-3, t = 2e-3, W = 20e-3, F = 1000.0;
  Problem p = plate(20, 160, 0, h, t);
  const Eigen::Vector3d cu(10e-3, 145e-3, 0), cl(10e-3, 15e-3, 0);
  Support s;
  s.nodes = NodeSelection::hole_boundary(cu, 4e-3, 2, Eigen::Vector3d::Zero(), "upper hole");
  p.supports = {s};
  Load pull;
  pull.nodes = NodeSelection::hole_boundary(cl, 4e-3, 2, Eigen::Vector3d(0, -1, 0), "lower hole");
  pull.force = Eigen::Vector3d(0, -F, 0);
  pull.distribution = Load::Distribution::bearing;
  p.load_cases = {LoadCase{"tension", 1.0, {pull}}};
  Eigen::VectorXd x = solid_with_hole(p.grid, cu, 4e-3);
  const Eigen::VectorXd xl = solid_with_hole(p.grid, cl, 4e-3);
  x = x.cwiseMin(xl);
  const StressAnalysis st = analyse_stress(p, x, direct());
  const double nominal = F / (W * t);  // 25 MPa
  int checked = 0;
  for (Eigen::Index e = 0; e < x.size(); ++e) {
    const double y = p.grid.element_centre(e).y();
    if (y < 60e-3 || y > 100e-3) continue;  // >= 2 W from both holes
    CHECK_THAT(st.von_mises_centroid[e], WithinRel(nominal, 0.01));
    ++checked;
  }
  CHECK(checked == 20 * 40);
  // Away from the holes the stress is axial: sigma_yy carries it.
  const Eigen::Index mid = p.grid.element(10, 80);
  CHECK_THAT(st.centroid_stress_case0(mid, 1), WithinRel(nominal, 0.01));
  CHECK_THAT(st.cases[0].total_force, WithinRel(F, 1e-12));
}

TEST_CASE("stress: a plate with a small central hole peaks at Peterson's Kt times the net stress within 10 %",
          "[topopt][stress][textbook]") {
  // Pilkey & Pilkey, Peterson's Stress Concentration Factors, 3rd ed. (Wiley 2008), chart 4.1
  // (Howland's finite-width plate in tension): Ktn = 3.00 - 3.13 (d/W) + 3.66 (d/W)^2 - 1.53 (d/W)^3
  // on the net section, so for d/W = 0.1 Ktn = 2.722 (Kt on the gross section 3.02; Kirsch's 3
  // for d/W -> 0). Quarter model (x, y >= 0) with symmetry rollers: plate W = 400 h wide,
  // 400 h long, hole d = 40 h at the centre, tension along x.
  const double h = 0.25e-3, t = 1e-3;
  Problem p = plate(200, 200, 0, h, t);
  const double a = 20 * h, Wq = 200 * h, sigma = 10e6;  // gross stress 10 MPa
  Support sx, sy;
  sx.nodes = NodeSelection::on_side(Side::xmin, "symmetry x = 0");
  sx.fix_y = false;
  sy.nodes = NodeSelection::on_side(Side::ymin, "symmetry y = 0");
  sy.fix_x = false;
  p.supports = {sx, sy};
  Load pull;
  pull.nodes = NodeSelection::on_side(Side::xmax, "loaded end");
  pull.force = Eigen::Vector3d(sigma * Wq * t, 0, 0);
  p.load_cases = {LoadCase{"tension", 1.0, {pull}}};
  const Eigen::VectorXd x = solid_with_hole(p.grid, Eigen::Vector3d::Zero(), a);
  const StressAnalysis st = analyse_stress(p, x, direct());
  const double dW = 0.1;
  const double ktn = 3.00 - 3.13 * dW + 3.66 * dW * dW - 1.53 * dW * dW * dW;
  const double net = sigma / (1 - dW);
  // Element centroids (the reported value; 2.888 here, +6 %): the staircase hole of 40 elements.
  CHECK_THAT(st.max_von_mises / net, WithinRel(ktn, 0.10));
  // The peak is at the hole's edge across the load (x ~ 0, y ~ a).
  CHECK(st.max_von_mises_at.x() < 0.25 * a);  // within 15 deg of the hoop-stress peak
  CHECK_THAT(st.max_von_mises_at.y(), WithinAbs(a, 3 * h));
  // Far from the hole the stress is the gross stress.
  CHECK_THAT(st.von_mises_centroid[p.grid.element(190, 100)], WithinRel(sigma, 0.02));
}

namespace {

// Cantilever L x H, thickness t, clamped at x = 0 (all dofs), tip force P (-y) spread over the
// free end's nodes.
Problem cantilever(int nelx, int nely, int nelz, double h, double t, double P) {
  Problem p = plate(nelx, nely, nelz, h, t);
  Support clamp;
  clamp.nodes = NodeSelection::on_side(Side::xmin, "clamped end");
  p.supports = {clamp};
  Load tip;
  tip.nodes = NodeSelection::on_side(Side::xmax, "free end");
  tip.force = Eigen::Vector3d(0, -P, 0);
  p.load_cases = {LoadCase{"tip load", 1.0, {tip}}};
  return p;
}

}  // namespace

TEST_CASE("stress: a full-density cantilever matches Mc/I at mid-span and Timoshenko's tip deflection within 5 %",
          "[topopt][stress][textbook]") {
  // Timoshenko & Gere, Mechanics of Materials: sigma = M y / I, I = t H^3 / 12, M = P (L - x);
  // tip deflection P L^3 / (3 E I) (Euler-Bernoulli) + P L / (kappa G A) (shear, kappa = 5/6).
  // L / H = 10, so the shear term is 0.8 % of the bending one.
  const double h = 0.5e-3, t = 2e-3, P = 10.0;
  const int nelx = 160, nely = 16;
  const Problem p = cantilever(nelx, nely, 0, h, t, P);
  const Eigen::VectorXd x = Eigen::VectorXd::Ones(p.grid.element_count());
  const StressAnalysis st = analyse_stress(p, x, direct());
  const double L = nelx * h, H = nely * h, E = p.material.youngs_modulus, nu = p.material.poisson_ratio;
  const double I = t * H * H * H / 12, A = t * H, G = E / (2 * (1 + nu));
  const double tip = P * L * L * L / (3 * E * I) + P * L / (5.0 / 6.0 * G * A);
  CHECK_THAT(st.cases[0].load_displacement, WithinRel(tip, 0.05));
  // The loaded nodes are the free end's: their largest |u| is the tip deflection too (the axial
  // part of the end's rotation is below 1 % of it at L / H = 10), and no node moves more.
  CHECK_THAT(st.cases[0].max_load_point_displacement, WithinRel(tip, 0.05));
  CHECK(st.cases[0].max_load_point_displacement == st.cases[0].max_displacement);
  CHECK_THAT(st.cases[0].max_load_point_displacement_at.x(), WithinAbs(L, 1e-12));
  // Mid-span column (element centres at x = (nelx/2 + 0.5) h): sigma_xx = M y / I with
  // M = P (L - x) and y from the neutral axis (a downward tip load puts the top fibre in tension).
  const int i = nelx / 2;
  const double xm = (i + 0.5) * h, M = P * (L - xm), Mc_I = M * (H / 2) / I;
  for (int j = 0; j < nely; ++j) {
    const double y = (j + 0.5) * h - H / 2;
    const double sxx = st.centroid_stress_case0(p.grid.element(i, j), 0);
    CHECK_THAT(sxx, WithinAbs(M * y / I, 0.05 * Mc_I));
  }
  // The extreme fibre: the top two centroids extrapolated linearly to y = H / 2.
  const double s1 = st.centroid_stress_case0(p.grid.element(i, nely - 1), 0);
  const double s2 = st.centroid_stress_case0(p.grid.element(i, nely - 2), 0);
  CHECK_THAT(s1 + (s1 - s2) * 0.5, WithinRel(Mc_I, 0.05));
  // The largest stress is at the clamp (largest moment), not at mid-span.
  CHECK(st.max_von_mises_at.x() < 0.1 * L);
}

TEST_CASE("stress: the same thin cantilever in hex8 agrees with 2D plane stress", "[topopt][stress][closed-form]") {
  // A thin plate (thickness b = H / 4, free faces in z) is in plane stress (sigma_zz = 0 at the
  // free faces and small across a thin plate), so H8 and plane-stress Q4 meshes of the same
  // element size give the same deflection and bending stress (to the z-clamping at the root).
  const double h = 1e-3, P = 10.0;
  const int nelx = 80, nely = 8, nelz = 2;
  const Problem p2 = cantilever(nelx, nely, 0, h, nelz * h, P);
  const Problem p3 = cantilever(nelx, nely, nelz, h, NAN, P);
  const StressAnalysis s2 = analyse_stress(p2, Eigen::VectorXd::Ones(p2.grid.element_count()), direct());
  const StressAnalysis s3 = analyse_stress(p3, Eigen::VectorXd::Ones(p3.grid.element_count()), direct());
  CHECK_THAT(s3.cases[0].load_displacement, WithinRel(s2.cases[0].load_displacement, 0.02));
  const int i = nelx / 2;
  for (int j : {0, nely - 1}) {
    const double sxx2 = s2.centroid_stress_case0(p2.grid.element(i, j), 0);
    for (int k = 0; k < nelz; ++k)
      CHECK_THAT(s3.centroid_stress_case0(p3.grid.element(i, j, k), 0), WithinRel(sxx2, 0.02));
  }
  // And both match beam theory at mid-span (top centroid, y = H/2 - h/2).
  const double L = nelx * h, H = nely * h, I = nelz * h * H * H * H / 12;
  const double M = P * (L - (i + 0.5) * h);
  CHECK_THAT(s2.centroid_stress_case0(p2.grid.element(i, nely - 1), 0), WithinRel(M * (H / 2 - h / 2) / I, 0.05));
}

TEST_CASE("stress: intermediate densities carry the relaxed stress x^q of the solid one", "[topopt][stress]") {
  // Le et al. 2010, eq. 8: sigma = x^q D0 B u. A uniform bar of density x under a given force
  // has u ~ 1 / x^p, so sigma ~ x^(q - p) sigma_solid; q = p gives the solid stress.
  const double F = 100.0;
  Problem p = plate(20, 4, 0, 1e-3, 1e-3);
  Support s;
  s.nodes = NodeSelection::on_side(Side::xmin);
  s.fix_y = false;
  Support pin;
  pin.nodes = NodeSelection::nearest(Eigen::Vector3d::Zero());
  p.supports = {s, pin};
  Load ld;
  ld.nodes = NodeSelection::on_side(Side::xmax);
  ld.force = Eigen::Vector3d(F, 0, 0);
  p.load_cases = {LoadCase{"pull", 1.0, {ld}}};
  const Eigen::VectorXd solid = Eigen::VectorXd::Ones(p.grid.element_count());
  const Eigen::VectorXd half = Eigen::VectorXd::Constant(p.grid.element_count(), 0.5);
  StressOptions o = direct();
  const double s1 = analyse_stress(p, solid, o).von_mises_centroid[p.grid.element(5, 2)];
  const double sh = analyse_stress(p, half, o).von_mises_centroid[p.grid.element(5, 2)];
  CHECK_THAT(sh / s1, WithinRel(std::pow(0.5, 0.5 - 3.0), 1e-6));
  o.stress_exponent = 3.0;
  const double sq = analyse_stress(p, half, o).von_mises_centroid[p.grid.element(5, 2)];
  CHECK_THAT(sq / s1, WithinRel(1.0, 1e-6));
}

TEST_CASE("stress: safety factor is the strength over the peak von Mises", "[topopt][stress]") {
  Problem p = cantilever(40, 8, 0, 1e-3, 2e-3, 10.0);
  p.material.strength = 40e6;
  const StressAnalysis st = analyse_stress(p, Eigen::VectorXd::Ones(p.grid.element_count()), direct());
  CHECK_THAT(st.safety_factor, WithinRel(40e6 / st.max_von_mises, 1e-14));
  CHECK_THAT(st.max_von_mises, WithinRel(st.von_mises_centroid.maxCoeff(), 1e-14));
  CHECK(st.max_von_mises_gauss > st.max_von_mises);  // the clamp's corner is singular
  p.material.strength = NAN;
  CHECK(std::isnan(analyse_stress(p, Eigen::VectorXd::Ones(p.grid.element_count()), direct()).safety_factor));
}

TEST_CASE("stress: cases analysed in two parts and joined by append_load_cases equal one analysis of all cases",
          "[topopt][stress]") {
  // A graded cantilever (densities 0.3 .. 1) under a tip load, a pull and a push: the envelopes,
  // governing case, maxima and safety factor of [tip] + [pull, push] are those of all three
  // at once, exactly (each case is solved on its own; the envelopes are maxima). The multigrid
  // backend (40 x 30 = 1200 elements) and the direct one both.
  Problem p = cantilever(40, 30, 0, 1e-3, 2e-3, 10.0);
  p.material.strength = 40e6;
  Load pull;
  pull.nodes = NodeSelection::on_side(Side::xmax, "free end");
  pull.force = Eigen::Vector3d(200.0, 0, 0);
  Load push = pull;
  push.force = Eigen::Vector3d(-50.0, 30.0, 0);
  p.load_cases.push_back(LoadCase{"pull", 1.0, {pull}});
  p.load_cases.push_back(LoadCase{"push", 1.0, {push}});
  Eigen::VectorXd x(p.grid.element_count());
  for (Eigen::Index e = 0; e < x.size(); ++e) x[e] = 0.3 + 0.7 * static_cast<double>(e % 17) / 16.0;
  for (const SolverKind kind : {SolverKind::mgcg, SolverKind::direct}) {
    CAPTURE(to_string(kind));
    StressOptions o;
    o.solver.kind = kind;
    const StressAnalysis all = analyse_stress(p, x, o);
    Problem first = p, rest = p;
    first.load_cases.resize(1);
    rest.load_cases.erase(rest.load_cases.begin());
    StressAnalysis joined = analyse_stress(first, x, o);
    append_load_cases(joined, analyse_stress(rest, x, o));
    REQUIRE(joined.cases.size() == 3);
    for (std::size_t l = 0; l < 3; ++l) {
      CHECK(joined.cases[l].name == all.cases[l].name);
      CHECK(joined.cases[l].max_von_mises == all.cases[l].max_von_mises);
      CHECK(joined.cases[l].compliance == all.cases[l].compliance);
    }
    CHECK(joined.von_mises_centroid == all.von_mises_centroid);
    CHECK(joined.von_mises_gauss == all.von_mises_gauss);
    CHECK(joined.centroid_stress_case0 == all.centroid_stress_case0);
    CHECK(joined.max_von_mises == all.max_von_mises);
    CHECK(joined.max_von_mises_gauss == all.max_von_mises_gauss);
    CHECK(joined.max_von_mises_at == all.max_von_mises_at);
    CHECK(joined.governing_case == all.governing_case);
    CHECK(joined.max_displacement == all.max_displacement);
    CHECK(joined.safety_factor == all.safety_factor);
    // Different grids are refused.
    const Problem other = cantilever(20, 30, 0, 1e-3, 2e-3, 10.0);
    CHECK_THROWS_AS(append_load_cases(joined, analyse_stress(other, Eigen::VectorXd::Ones(600), o)),
                    blue::InputError);
  }
}

TEST_CASE("stress: the optimized design analysed on the optimizer's kept solver gives a fresh solve's stresses and "
          "builds no second solver",
          "[topopt][stress][reuse]") {
  // Issue 28: `blue topopt` analyses the result's stresses on run_simp's solver (multigrid CG,
  // warm-started from the last displacements) instead of building a second one. Reference: the
  // same analysis on a new solver (the existing path). Both CG solves stop at ||f - K u|| <=
  // 1e-8 ||f|| from different starting points, so the results differ by the solves' errors:
  // allowed 1e-6 relative on the compliance and the peak von Mises, 1e-5 of the peak on every
  // element (measured on this 3D grid: 9e-10 of the peak on the worst element, 1.4e-10 on the
  // peak, 2e-12 on the compliance; the margin covers other machines' rounding).
  // The direct backend refactorises the same matrix: the same numbers exactly.
  struct Case {
    const char* name;
    Problem p;
    SolverKind kind;
  };
  std::vector<Case> cases;
  cases.push_back({"3D mgcg", cantilever(24, 12, 6, 1e-3, 1.0, 10.0), SolverKind::mgcg});
  cases.push_back({"2D direct", cantilever(30, 10, 0, 1e-3, 2e-3, 10.0), SolverKind::direct});
  for (Case& c : cases) {
    CAPTURE(c.name);
    c.p.material.strength = 40e6;
    SimpOptions so;
    so.volfrac = 0.4;
    so.max_iterations = 6;
    so.filter = FilterKind::density;
    so.solver.kind = c.kind;
    ReusableSolver kept;
    const SimpResult r = run_simp(c.p, so, {}, &kept);
    REQUIRE(kept.solver);
    REQUIRE(kept.U.rows() == c.p.grid.dof_count());
    StressOptions o;
    o.penal = so.penal;
    o.solver = so.solver;
    const std::uint64_t built = linear_solvers_built();
    const StressAnalysis reused = analyse_stress(c.p, r.xPhys, o, &kept);
    CHECK(linear_solvers_built() == built);  // no second solver
    CHECK(reused.solver_reused);
    CHECK(kept.U.rows() == c.p.grid.dof_count());  // the displacements handed back
    const StressAnalysis fresh = analyse_stress(c.p, r.xPhys, o);
    CHECK(linear_solvers_built() == built + 1);
    CHECK_FALSE(fresh.solver_reused);
    REQUIRE(fresh.cases.size() == 1);
    REQUIRE(reused.cases.size() == 1);
    if (c.kind == SolverKind::direct) {
      CHECK(reused.cases[0].compliance == fresh.cases[0].compliance);
      CHECK(reused.von_mises_centroid == fresh.von_mises_centroid);
      CHECK(reused.max_von_mises == fresh.max_von_mises);
    } else {
      CHECK_THAT(reused.cases[0].compliance, WithinRel(fresh.cases[0].compliance, 1e-6));
      CHECK_THAT(reused.max_von_mises, WithinRel(fresh.max_von_mises, 1e-6));
      CHECK_THAT(reused.safety_factor, WithinRel(fresh.safety_factor, 1e-6));
      CHECK_THAT(reused.max_displacement, WithinRel(fresh.max_displacement, 1e-6));
      const double worst = (reused.von_mises_centroid - fresh.von_mises_centroid).cwiseAbs().maxCoeff();
      CHECK(worst <= 1e-5 * fresh.max_von_mises);
    }
    CHECK(reused.governing_case == fresh.governing_case);
    CHECK(reused.max_von_mises_at == fresh.max_von_mises_at);
    // Another system (the supports moved to the other end) is not solved on the kept solver.
    Problem other = c.p;
    other.supports[0].nodes = NodeSelection::on_side(Side::xmax, "other end");
    other.load_cases[0].loads[0].nodes = NodeSelection::on_side(Side::xmin, "other tip");
    const StressAnalysis moved = analyse_stress(other, r.xPhys, o, &kept);
    CHECK_FALSE(moved.solver_reused);
    CHECK(linear_solvers_built() == built + 2);
  }
}

TEST_CASE("stress: without centroid_components the stresses are the same and the component table is empty",
          "[topopt][stress]") {
  // `blue topopt` does not keep the element_count x 6 component table (0.77 GB at 16M
  // elements); the von Mises values must not depend on it. Reference: the analysis with it.
  const Problem p = cantilever(30, 10, 0, 1e-3, 2e-3, 10.0);
  const Eigen::VectorXd x = Eigen::VectorXd::Constant(p.grid.element_count(), 0.7);
  StressOptions o = direct();
  const StressAnalysis with = analyse_stress(p, x, o);
  o.centroid_components = false;
  const StressAnalysis without = analyse_stress(p, x, o);
  CHECK(with.centroid_stress_case0.rows() == p.grid.element_count());
  CHECK(without.centroid_stress_case0.size() == 0);
  CHECK(without.von_mises_centroid == with.von_mises_centroid);
  CHECK(without.max_von_mises == with.max_von_mises);
}

TEST_CASE("stress: the element loop on several threads gives the one-thread stresses and maximum bit for bit",
          "[topopt][stress]") {
  // topopt/fe/stress.cpp runs the element loop in consecutive chunks on all threads from 20000
  // elements and merges the chunks' running-maximum records in chunk order. The reference is
  // the same analysis on one thread (an independent run of the sequential loop): every
  // element's values, the maximum, its element and location, for a graded cantilever under a
  // tip load and a uniform bar pulled along x (whose equal stresses make ties for the maximum).
  // 210 x 100 = 21000 elements, the direct solver (its solution does not depend on the count).
  Problem p = cantilever(210, 100, 0, 1e-3, 2e-3, 10.0);
  Load pull;
  pull.nodes = NodeSelection::on_side(Side::xmax, "free end");
  pull.force = Eigen::Vector3d(200.0, 0, 0);
  p.load_cases.push_back(LoadCase{"pull", 1.0, {pull}});
  Eigen::VectorXd graded(p.grid.element_count());
  for (Eigen::Index e = 0; e < graded.size(); ++e) graded[e] = 0.3 + 0.7 * static_cast<double>(e % 13) / 12.0;
  const Eigen::VectorXd solid = Eigen::VectorXd::Ones(p.grid.element_count());
  for (const Eigen::VectorXd* x : std::vector<const Eigen::VectorXd*>{&graded, &solid}) {
    StressOptions one = direct();
    one.solver.threads = 1;
    const StressAnalysis a = analyse_stress(p, *x, one);
    for (const int threads : {2, 3}) {
      CAPTURE(threads, x == &solid);
      StressOptions many = direct();
      many.solver.threads = threads;
      const StressAnalysis b = analyse_stress(p, *x, many);
      CHECK(b.von_mises_centroid == a.von_mises_centroid);
      CHECK(b.von_mises_gauss == a.von_mises_gauss);
      CHECK(b.centroid_stress_case0 == a.centroid_stress_case0);
      CHECK(b.max_von_mises == a.max_von_mises);
      CHECK(b.max_von_mises_gauss == a.max_von_mises_gauss);
      CHECK(b.max_von_mises_at == a.max_von_mises_at);
      CHECK(b.governing_case == a.governing_case);
      REQUIRE(b.cases.size() == a.cases.size());
      for (std::size_t l = 0; l < a.cases.size(); ++l) {
        CHECK(b.cases[l].max_von_mises == a.cases[l].max_von_mises);
        CHECK(b.cases[l].max_von_mises_element == a.cases[l].max_von_mises_element);
        CHECK(b.cases[l].max_von_mises_gauss == a.cases[l].max_von_mises_gauss);
        CHECK(b.cases[l].max_displacement == a.cases[l].max_displacement);
      }
    }
  }
}
