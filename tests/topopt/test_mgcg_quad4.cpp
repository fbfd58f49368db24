// Tests of topopt/solver/mgcg_quad4.hpp (2D multigrid-preconditioned CG) against the direct
// sparse Cholesky backend (topopt/solver/direct_cholesky.hpp, the reference), with residuals
// recomputed independently through top88's edofMat (topopt/fe/assembly.hpp), and the top88
// reference runs of tests/topopt/simp.test.cpp repeated with the mgcg backend.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include "core/input_error.hpp"
#include "topopt/fe/assembly.hpp"
#include "topopt/problems/cantilever.hpp"
#include "topopt/problems/mbb.hpp"
#include "topopt/simp.hpp"
#include "topopt/solver/linear_solver.hpp"
#include "topopt/solver/mgcg_quad4.hpp"

using Catch::Matchers::WithinRel;
using namespace blue::topopt;

namespace {

struct Setup {
  Problem P;
  ElementDofs edof;
  Eigen::Matrix<double, 8, 8> KE;
  std::vector<char> fixed;
  Eigen::VectorXd f;
  explicit Setup(Problem p) : P(std::move(p)) {
    edof = element_dofs(P.grid);
    KE = unit_element_stiffness(P.grid, P.material.poisson_ratio, P.material.thickness);
    fixed = fixed_dofs(P);
    f = load_matrix(P).col(0);
  }
  Eigen::Index nel() const { return P.grid.element_count(); }
  // ||f - K u|| over the free dofs, K assembled element by element with top88's edofMat.
  double residual_norm(const Eigen::VectorXd& E, const Eigen::VectorXd& u) const {
    Eigen::VectorXd r = f;
    for (Eigen::Index e = 0; e < edof.rows(); ++e) {
      Eigen::Matrix<double, 8, 1> ue;
      for (int a = 0; a < 8; ++a) ue[a] = u[edof(e, a)];
      const Eigen::Matrix<double, 8, 1> ke = E[e] * (KE * ue);
      for (int a = 0; a < 8; ++a) r[edof(e, a)] -= ke[a];
    }
    for (std::size_t d = 0; d < fixed.size(); ++d)
      if (fixed[d]) r[Eigen::Index(d)] = 0;
    return r.norm();
  }
  Eigen::VectorXd direct(const Eigen::VectorXd& E) const {
    LinearSolverOptions o;
    o.kind = SolverKind::direct;
    auto s = make_linear_solver(P.grid, edof, KE, fixed, o);
    Eigen::MatrixXd U;
    s->solve(E, f, U);
    return U.col(0);
  }
};

// Modified-SIMP moduli E = Emin + x^3 (1 - Emin), Emin = 1e-9 (top88), of a random SIMP-like
// design: the optimizer's own iterate (this code's run_simp, density filter, direct solver,
// stopped after `iterations` design iterations: grey at 10, mostly 0/1 at 60) with every element
// density multiplied by a seeded random factor in [0.5, 1]. (Element-wise white noise is not a
// SIMP design: its corner-connected solids are hinges and its solid islands float in void, and
// at 60 % voids even the exact banded solve cannot reach rtol 1e-10 in double precision.)
Eigen::VectorXd simp_random_moduli(const Problem& p, int iterations, unsigned seed) {
  SimpOptions o;
  o.volfrac = 0.5;
  o.penal = 3;
  o.rmin = 1.5;
  o.filter = FilterKind::density;
  o.max_iterations = iterations;
  o.solver.kind = SolverKind::direct;
  const SimpResult r = run_simp(p, o);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.5, 1.0);
  Eigen::VectorXd E(r.xPhys.size());
  for (Eigen::Index e = 0; e < E.size(); ++e) {
    const double x = r.xPhys[e] * u(rng);
    E[e] = 1e-9 + x * x * x * (1 - 1e-9);
  }
  return E;
}

struct Compare {
  MgcgStats stats;
  double rel_error = 0, rel_energy_error = 0, rel_residual_check = 0;
};

Compare compare_with_direct(const Setup& s, const Eigen::VectorXd& E, const MgcgQuad4Options& opt) {
  MgcgQuad4Solver solver(s.P.grid.nelx, s.P.grid.nely, s.KE, s.fixed, opt);
  Eigen::VectorXd u;
  Compare c;
  c.stats = solver.solve(E, s.f, u);
  const Eigen::VectorXd ud = s.direct(E);
  c.rel_error = (u - ud).norm() / ud.norm();
  c.rel_energy_error = std::abs(s.f.dot(u) - s.f.dot(ud)) / s.f.dot(ud);
  c.rel_residual_check = s.residual_norm(E, u) / s.f.norm();
  UNSCOPED_INFO("mgcg: " << c.stats.levels << " levels, " << c.stats.iterations << " iterations, residual "
                         << c.stats.relative_residual << ", error " << c.rel_error);
  return c;
}

SimpOptions top88_mgcg_options(FilterKind f) {
  SimpOptions o;
  o.volfrac = 0.5;
  o.penal = 3.0;
  o.rmin = 1.5;
  o.filter = f;
  o.solver.kind = SolverKind::mgcg;
  return o;
}

}  // namespace

TEST_CASE("mgcg 2D: uniform-density mbb and cantilever displacements agree with the direct solve",
          "[topopt][mgcg2d][reference]") {
  MgcgQuad4Options opt;
  opt.rtol = 1e-10;
  // Even and odd element counts; 3x2 is a single level (banded direct), 5x3 coarsens once.
  const int dims[][2] = {{60, 20}, {37, 13}, {64, 31}, {5, 3}, {3, 2}};
  for (const auto& d : dims)
    for (int problem = 0; problem < 2; ++problem) {
      CAPTURE(d[0], d[1], problem);
      const Setup s(problem == 0 ? mbb_problem(d[0], d[1]) : cantilever_problem(d[0], d[1]));
      MgcgQuad4Options o = opt;
      if (d[0] <= 5) o.coarse_work = 10;  // a hierarchy even on the tiny grids
      const Compare c = compare_with_direct(s, Eigen::VectorXd::Ones(s.nel()), o);
      CHECK(c.stats.converged);
      CHECK(c.stats.relative_residual <= opt.rtol);
      CHECK(c.rel_residual_check <= 2 * opt.rtol);
      // Uniform E: cond(K) <~ 1e5 here, so rtol = 1e-10 bounds the error by ~1e-5.
      CHECK(c.rel_error <= 1e-5);
      CHECK(c.rel_energy_error <= 1e-9);
    }
}

TEST_CASE("mgcg 2D: randomised SIMP designs with void (Emin = 1e-9) agree with the direct solve",
          "[topopt][mgcg2d][reference]") {
  MgcgQuad4Options opt;
  opt.rtol = 1e-10;
  const int dims[][2] = {{60, 20}, {37, 13}, {41, 27}};
  unsigned seed = 1;
  for (const auto& d : dims)
    for (int problem = 0; problem < 2; ++problem)
      for (int iterations : {10, 60}) {
        CAPTURE(d[0], d[1], problem, iterations);
        const Setup s(problem == 0 ? mbb_problem(d[0], d[1]) : cantilever_problem(d[0], d[1]));
        const Eigen::VectorXd E = simp_random_moduli(s.P, iterations, seed++);
        const Compare c = compare_with_direct(s, E, opt);
        CHECK(c.stats.converged);
        CHECK(c.stats.relative_residual <= opt.rtol);
        CHECK(c.rel_residual_check <= 2 * opt.rtol);
        // Contrast 1e9: the residual bounds the error only up to cond(K); the compliance is
        // what the optimiser uses and is accurate to about rtol.
        CHECK(c.rel_energy_error <= 1e-7);
        CHECK(c.rel_error <= 1e-4);
      }
}

TEST_CASE("mgcg 2D: level count, float or double coarse operators and an assembled fine level give the same solution",
          "[topopt][mgcg2d][reference]") {
  const Setup s(cantilever_problem(45, 22));
  const Eigen::VectorXd E = simp_random_moduli(s.P, 30, 7);
  for (int variant = 0; variant < 6; ++variant) {
    CAPTURE(variant);
    MgcgQuad4Options opt;
    opt.rtol = 1e-10;
    if (variant < 3) opt.levels = variant + 1;
    if (variant == 3) opt.float_coarse_stencils = false;
    if (variant == 4) opt.fine_matrix_free = false;
    if (variant == 5) opt.block_jacobi = false;
    const Compare c = compare_with_direct(s, E, opt);
    if (variant < 3) CHECK(c.stats.levels == variant + 1);
    CHECK(c.stats.converged);
    CHECK(c.rel_energy_error <= 1e-7);
    if (variant == 0) CHECK(c.stats.iterations <= 2);  // exact preconditioner
  }
}

TEST_CASE("mgcg 2D: warm start from the solution needs no iteration, and fixed dofs come back 0",
          "[topopt][mgcg2d]") {
  const Setup s(mbb_problem(37, 13));
  const Eigen::VectorXd E = simp_random_moduli(s.P, 30, 3);
  MgcgQuad4Solver solver(s.P.grid.nelx, s.P.grid.nely, s.KE, s.fixed, {});
  Eigen::VectorXd u;
  const MgcgStats first = solver.solve(E, s.f, u);
  REQUIRE(first.converged);
  REQUIRE(first.iterations > 0);
  for (std::size_t d = 0; d < s.fixed.size(); ++d)
    if (s.fixed[d]) CHECK(u[Eigen::Index(d)] == 0.0);
  const MgcgStats again = solver.solve(E, s.f, u);
  CHECK(again.converged);
  CHECK(again.iterations == 0);
  // A warm start with junk at the fixed dofs: ignored, and returned as 0.
  Eigen::VectorXd w = u;
  for (std::size_t d = 0; d < s.fixed.size(); ++d)
    if (s.fixed[d]) w[Eigen::Index(d)] = 123.0;
  const MgcgStats third = solver.solve(E, s.f, w);
  CHECK(third.converged);
  CHECK(third.iterations == 0);
  for (std::size_t d = 0; d < s.fixed.size(); ++d)
    if (s.fixed[d]) CHECK(w[Eigen::Index(d)] == 0.0);
  // A zero load gives u = 0 without iterating.
  const MgcgStats zero = solver.solve(E, Eigen::VectorXd::Zero(s.f.size()), w);
  CHECK(zero.iterations == 0);
  CHECK(w.norm() == 0.0);
}

TEST_CASE("mgcg 2D: CG iterations do not grow with the grid at uniform density (multigrid scaling)",
          "[topopt][mgcg2d]") {
  int its[3];
  for (int k = 0; k < 3; ++k) {
    const int m = 1 << k;
    const Setup s(mbb_problem(60 * m, 20 * m));
    // A hierarchy on every grid (the default coarse_work, 2e7, solves 60x20 directly): coarsest
    // levels of a few hundred dofs, 3 to 5 levels.
    MgcgQuad4Options o;
    o.coarse_work = 2e5;
    MgcgQuad4Solver solver(s.P.grid.nelx, s.P.grid.nely, s.KE, s.fixed, o);
    Eigen::VectorXd u;
    const MgcgStats st = solver.solve(Eigen::VectorXd::Ones(s.nel()), s.f, u);
    REQUIRE(st.converged);
    its[k] = st.iterations;
    std::printf("mgcg 2D: mbb %dx%d uniform: %d levels, %d CG iterations to rtol 1e-8\n", 60 * m, 20 * m,
                st.levels, st.iterations);
  }
  CAPTURE(its[0], its[1], its[2]);
  CHECK(its[2] <= its[0] + 6);
  CHECK(its[1] <= its[0] + 6);
}

TEST_CASE("mgcg 2D: two threads give the solution of one thread", "[topopt][mgcg2d]") {
  const Setup s(mbb_problem(200, 100));  // 20000 elements: the parallel loops run
  const Eigen::VectorXd E = simp_random_moduli(s.P, 5, 5);
  Eigen::VectorXd u1, u2;
  MgcgQuad4Options o1, o2;
  o1.threads = 1;
  o2.threads = 2;
  MgcgQuad4Solver s1(s.P.grid.nelx, s.P.grid.nely, s.KE, s.fixed, o1);
  MgcgQuad4Solver s2(s.P.grid.nelx, s.P.grid.nely, s.KE, s.fixed, o2);
  const MgcgStats a = s1.solve(E, s.f, u1), b = s2.solve(E, s.f, u2);
  CHECK(a.converged);
  CHECK(b.converged);
  CHECK(s2.threads() == 2);
  CHECK((u1 - u2).norm() <= 1e-6 * u1.norm());
}

TEST_CASE("mgcg 2D: bad sizes, moduli and options throw InputError", "[topopt][mgcg2d]") {
  const Setup s(mbb_problem(8, 4));
  using blue::InputError;
  CHECK_THROWS_AS(MgcgQuad4Solver(0, 4, s.KE, s.fixed), InputError);
  CHECK_THROWS_AS(MgcgQuad4Solver(8, 4, s.KE, std::vector<char>(3, 0)), InputError);
  MgcgQuad4Options bad;
  bad.rtol = 0;
  CHECK_THROWS_AS(MgcgQuad4Solver(8, 4, s.KE, s.fixed, bad), InputError);
  MgcgQuad4Solver solver(8, 4, s.KE, s.fixed);
  Eigen::VectorXd u;
  Eigen::VectorXd E = Eigen::VectorXd::Ones(s.nel());
  E[3] = 0;
  CHECK_THROWS_AS(solver.solve(E, s.f, u), InputError);
  CHECK_THROWS_AS(solver.solve(Eigen::VectorXd::Ones(5), s.f, u), InputError);
  CHECK_THROWS_AS(solver.solve(Eigen::VectorXd::Ones(s.nel()), Eigen::VectorXd::Ones(3), u), InputError);
}

TEST_CASE("mgcg 2D: mbb 60x20 with the sensitivity filter and mgcg matches top88.m (94 iterations, c = 203.1924576)",
          "[topopt][mgcg2d][paper]") {
  // Reference: top88(60,20,0.5,3,1.5,1) in GNU Octave 7.3.0, as in simp.test.cpp.
  const SimpResult r = run_simp(mbb_problem(60, 20), top88_mgcg_options(FilterKind::sensitivity));
  CHECK(r.solver == "mgcg");
  CHECK(r.iterations == 94);
  CHECK_THAT(r.compliance, WithinRel(203.1924576, 1e-4));
  CHECK(r.converged);
}

TEST_CASE("mgcg 2D: mbb 60x20 with the density filter and mgcg matches top88.m (127 iterations, c = 218.8032211)",
          "[topopt][mgcg2d][paper]") {
  // Reference: top88(60,20,0.5,3,1.5,2) in GNU Octave 7.3.0, as in simp.test.cpp.
  const SimpResult r = run_simp(mbb_problem(60, 20), top88_mgcg_options(FilterKind::density));
  CHECK(r.solver == "mgcg");
  CHECK(r.iterations == 127);
  CHECK_THAT(r.compliance, WithinRel(218.8032211, 1e-4));
  CHECK(r.converged);
}

TEST_CASE("mgcg 2D: automatic picks direct under 1000 elements (40x20) and mgcg from there (60x20)",
          "[topopt][mgcg2d]") {
  Grid small{40, 20, 0, 1.0}, large{60, 20, 0, 1.0};
  CHECK(resolve_solver_kind(small, SolverKind::automatic) == SolverKind::direct);
  CHECK(resolve_solver_kind(large, SolverKind::automatic) == SolverKind::mgcg);
  CHECK(estimate_memory_bytes(large, SolverKind::mgcg, 1, 1.5) < estimate_memory_bytes(large, SolverKind::direct, 1, 1.5));
}

TEST_CASE("mgcg 2D: set_moduli once then solve(f, u) per load case gives bit for bit solve(E, f, u)",
          "[topopt][mgcg2d]") {
  // The operators depend on E only, so building them once for several right-hand sides must not
  // change any solution (the optimizer relies on it for its load cases). Exact comparison: the
  // claim is identical arithmetic, not closeness.
  const Setup s(mbb_problem(60, 20));
  const Eigen::VectorXd E = simp_random_moduli(s.P, 10, 3);
  const Eigen::VectorXd f2 = Eigen::VectorXd::Ones(s.f.size());  // a second load case
  MgcgQuad4Solver once(s.P.grid.nelx, s.P.grid.nely, s.KE, s.fixed), each(s.P.grid.nelx, s.P.grid.nely, s.KE, s.fixed);
  Eigen::VectorXd u;
  CHECK_THROWS_AS(once.solve(s.f, u), blue::InputError);  // no moduli yet
  Eigen::VectorXd a1, a2, b1, b2;
  once.set_moduli(E);
  const MgcgStats sa1 = once.solve(s.f, a1), sa2 = once.solve(f2, a2);
  const MgcgStats sb1 = each.solve(E, s.f, b1), sb2 = each.solve(E, f2, b2);
  CHECK(sa1.iterations == sb1.iterations);
  CHECK(sa2.iterations == sb2.iterations);
  CHECK(a1 == b1);
  CHECK(a2 == b2);
}

TEST_CASE("mgcg 2D: load cases solved concurrently by several workers equal one worker's, bit for bit",
          "[topopt][mgcg2d]") {
  // LinearSolverOptions::threads = 0 lets the backend spread the cases of a small grid over the
  // cores (one solver each: the first builds the operators, the others copy them, issue 28);
  // threads = 1 solves them one after another on one solver. The backend's second call always
  // runs the cases side by side (on a machine of two or more cores: its first call timed one
  // worker, the second times several), and the moduli change between calls, as between design
  // iterations, so each copy is of new operators. 160 x 40 elements: two levels, as the BLUE
  // shin's 40 x 160 in `blue check` (a 60 x 20 grid is one banded direct level).
  const Setup s(mbb_problem(160, 40));
  {
    MgcgQuad4Solver probe(s.P.grid.nelx, s.P.grid.nely, s.KE, s.fixed);
    REQUIRE(probe.levels() == 2);
  }
  Eigen::MatrixXd F(s.f.size(), 3);
  F.col(0) = s.f;
  F.col(1) = Eigen::VectorXd::Ones(s.f.size());
  F.col(2) = -0.5 * s.f + 0.1 * F.col(1);
  LinearSolverOptions serial, spread;
  serial.kind = spread.kind = SolverKind::mgcg;
  serial.threads = 1;
  auto one = make_linear_solver(s.P.grid, s.edof, s.KE, s.fixed, serial);
  auto many = make_linear_solver(s.P.grid, s.edof, s.KE, s.fixed, spread);
  Eigen::MatrixXd U1, U2;
  for (int design_iteration = 0; design_iteration < 4; ++design_iteration) {  // warm starts too
    CAPTURE(design_iteration);
    const Eigen::VectorXd E = simp_random_moduli(s.P, 10, 4 + design_iteration);
    const LinearSolveStats a = one->solve(E, F, U1), b = many->solve(E, F, U2);
    CHECK(a.iterations == b.iterations);
    CHECK(a.relative_residual == b.relative_residual);
    CHECK(U1 == U2);
  }
}
