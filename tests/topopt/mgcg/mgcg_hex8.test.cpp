// Tests of topopt/solver/mgcg_hex8.hpp: multigrid-preconditioned CG against a direct sparse
// solve (Eigen SimplicialLDLT on the matrix assembled with top3d's edofMat), and the element
// stiffness used for the tests against top3d's printed lk_H8.
#include "topopt/solver/mgcg_hex8.hpp"

#include "core/input_error.hpp"
#include "tests/topopt/mgcg/mgcg_test_support.hpp"

#include <catch2/catch.hpp>

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace blue::topopt;
using namespace blue::topopt::mgcg_test;

namespace {

struct Compare {
  MgcgStats stats;
  double rel_error = 0;        // ||u - u_direct|| / ||u_direct||
  double rel_energy_error = 0; // |f.u - f.u_direct| / f.u_direct (compliance)
  double rel_residual_check = 0;  // ||f - K u|| / ||f||, recomputed with top3d's edofMat
};

Compare compare_with_direct(const Problem& P, const Eigen::VectorXd& E, MgcgOptions opt) {
  const auto KE = hex8_stiffness_gauss(0.3);
  MgcgHex8Solver solver(P.nelx, P.nely, P.nelz, KE, P.fixed, opt);
  Eigen::VectorXd u;
  Compare c;
  c.stats = solver.solve(E, P.f, u);
  const Eigen::VectorXd ud = direct_solve(P, KE, E);
  c.rel_error = (u - ud).norm() / ud.norm();
  c.rel_energy_error = std::abs(P.f.dot(u) - P.f.dot(ud)) / P.f.dot(ud);
  c.rel_residual_check = residual_norm(P, KE, E, u) / P.f.norm();
  return c;
}

}  // namespace

TEST_CASE("mgcg test element: Gauss-quadrature hex8 stiffness equals top3d's lk_H8",
          "[topopt][mgcg][paper]") {
  // Reference: lk_H8(nu) as printed in top3d.m (Liu & Tovar, SMO 50 (2014) 1175-1196). Both are
  // exact for the unit cube (2x2x2 Gauss integrates the trilinear element exactly).
  for (double nu : {0.3, 0.25, 0.45}) {
    const auto Kg = hex8_stiffness_gauss(nu);
    const auto Kt = top3d_lk_H8(nu);
    const double scale = Kt.cwiseAbs().maxCoeff();
    CHECK((Kg - Kt).cwiseAbs().maxCoeff() <= 1e-13 * scale);
  }
  // Closed form of one entry: k(1)/((nu+1)(1-2nu)) = (32 - 48 nu)/144/((1+nu)(1-2nu)) on the
  // diagonal; for nu = 0.3: 17.6/144/0.52 = 0.235042735...
  CHECK_THAT(hex8_stiffness_gauss(0.3)(0, 0), WithinRel(17.6 / 144.0 / 0.52, 1e-14));
  // Rigid translations are in the null space.
  Eigen::Matrix<double, 24, 1> tx = Eigen::Matrix<double, 24, 1>::Zero();
  for (int n = 0; n < 8; ++n) tx[3 * n] = 1;
  CHECK((hex8_stiffness_gauss(0.3) * tx).norm() <= 1e-14);
}

TEST_CASE("mgcg: uniform cantilever displacements agree with the direct solve",
          "[topopt][mgcg][reference]") {
  MgcgOptions opt;
  opt.rtol = 1e-10;
  // Even, odd and mixed dimensions; (5,3,1) coarsens only x and y; (3,2,2) is one level.
  const int dims[][3] = {{8, 4, 4}, {7, 5, 3}, {9, 3, 5}, {12, 6, 2}, {5, 3, 1}, {3, 2, 2}};
  for (const auto& d : dims) {
    CAPTURE(d[0], d[1], d[2]);
    const Problem P = cantilever(d[0], d[1], d[2]);
    const Compare c = compare_with_direct(P, Eigen::VectorXd::Ones(P.nel()), opt);
    CHECK(c.stats.converged);
    CHECK(c.stats.relative_residual <= opt.rtol);
    CHECK_THAT(c.rel_residual_check, WithinAbs(c.stats.relative_residual, 1e-11));
    // Uniform E: cond(K) ~ 1e3..1e4 on these grids, so rtol = 1e-10 bounds the error by ~1e-6.
    CHECK(c.rel_error <= 1e-6);
    CHECK(c.rel_energy_error <= 1e-9);
  }
}

TEST_CASE("mgcg: random SIMP densities with void (Emin = 1e-9) agree with the direct solve",
          "[topopt][mgcg][reference]") {
  MgcgOptions opt;
  opt.rtol = 1e-10;
  const int dims[][3] = {{8, 4, 4}, {7, 5, 3}, {10, 6, 5}};
  std::uint32_t seed = 1;
  for (const auto& d : dims) {
    for (double void_fraction : {0.3, 0.6}) {
      CAPTURE(d[0], d[1], d[2], void_fraction);
      const Problem P = cantilever(d[0], d[1], d[2]);
      const Eigen::VectorXd E = simp_random_moduli(P.nel(), void_fraction, seed++);
      const Compare c = compare_with_direct(P, E, opt);
      CHECK(c.stats.converged);
      CHECK(c.stats.relative_residual <= opt.rtol);
      CHECK(c.rel_residual_check <= 2 * opt.rtol);
      // Contrast 1e9: the residual bound gives the error only up to cond(K); the compliance
      // (energy) is the quantity the optimiser uses and is accurate to about rtol.
      CHECK(c.rel_energy_error <= 1e-7);
      CHECK(c.rel_error <= 1e-4);
    }
  }
}

TEST_CASE("mgcg: the level count option gives the same solution (1 level = banded direct)",
          "[topopt][mgcg][reference]") {
  const Problem P = cantilever(9, 6, 4);
  const Eigen::VectorXd E = simp_random_moduli(P.nel(), 0.4, 7);
  for (int levels : {1, 2, 3}) {
    CAPTURE(levels);
    MgcgOptions opt;
    opt.rtol = 1e-10;
    opt.levels = levels;
    const Compare c = compare_with_direct(P, E, opt);
    CHECK(c.stats.levels == levels);
    CHECK(c.stats.converged);
    CHECK(c.rel_energy_error <= 1e-7);
    if (levels == 1) CHECK(c.stats.iterations <= 2);  // exact preconditioner
  }
}

TEST_CASE("mgcg: double precision coarse operators give the same solution as float ones",
          "[topopt][mgcg][reference]") {
  const Problem P = cantilever(12, 6, 6);
  const Eigen::VectorXd E = simp_random_moduli(P.nel(), 0.5, 11);
  MgcgOptions opt;
  opt.rtol = 1e-10;
  opt.float_coarse_stencils = false;
  const Compare c = compare_with_direct(P, E, opt);
  CHECK(c.stats.converged);
  CHECK(c.rel_energy_error <= 1e-7);
}

TEST_CASE("mgcg: warm start from the solution needs no iteration, and fixed dofs come back 0",
          "[topopt][mgcg]") {
  const Problem P = cantilever(8, 4, 4);
  const auto KE = hex8_stiffness_gauss(0.3);
  const Eigen::VectorXd E = simp_random_moduli(P.nel(), 0.3, 3);
  MgcgHex8Solver solver(P.nelx, P.nely, P.nelz, KE, P.fixed, {});
  Eigen::VectorXd u;
  const MgcgStats first = solver.solve(E, P.f, u);
  REQUIRE(first.converged);
  REQUIRE(first.iterations > 0);
  const MgcgStats again = solver.solve(E, P.f, u);
  CHECK(again.converged);
  CHECK(again.iterations == 0);
  // A warm start with junk at fixed dofs: those are ignored and returned as 0.
  Eigen::VectorXd w = u;
  for (int d = 0; d < P.ndof(); ++d)
    if (P.fixed[d]) w[d] = 123.0;
  const MgcgStats third = solver.solve(E, P.f, w);
  CHECK(third.converged);
  for (int d = 0; d < P.ndof(); ++d)
    if (P.fixed[d]) CHECK(w[d] == 0.0);
  // A zero load gives u = 0 without iterating.
  Eigen::VectorXd u0 = u;
  const MgcgStats zero = solver.solve(E, Eigen::VectorXd::Zero(P.ndof()), u0);
  CHECK(zero.converged);
  CHECK(zero.iterations == 0);
  CHECK(u0.norm() == 0.0);
}

TEST_CASE("mgcg: solve_in_place on a load matrix's column is solve() bit for bit and refuses a wrong size",
          "[topopt][mgcg]") {
  // The backend solves every load case in place on F's and U's columns (no copies); its result
  // must be that of solve(f, u) on copies, warm start included. Three levels, so the half
  // (mirrored) coarse stencil of level 1 is applied too.
  const Problem P = cantilever(16, 8, 8);
  const auto KE = hex8_stiffness_gauss(0.3);
  const Eigen::VectorXd E = simp_random_moduli(P.nel(), 0.3, 5);
  MgcgOptions opt;
  opt.levels = 3;
  MgcgHex8Solver solver(P.nelx, P.nely, P.nelz, KE, P.fixed, opt);
  REQUIRE(solver.levels() == 3);
  solver.set_moduli(E);
  Eigen::VectorXd u;
  const MgcgStats ref = solver.solve(P.f, u);
  REQUIRE(ref.converged);
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(P.ndof(), 2), U = Eigen::MatrixXd::Zero(P.ndof(), 2);
  F.col(1) = P.f;
  const MgcgStats st = solver.solve_in_place(F.col(1), U.col(1));
  CHECK(st.iterations == ref.iterations);
  CHECK((U.col(1) - u).cwiseAbs().maxCoeff() == 0.0);
  CHECK(U.col(0).cwiseAbs().maxCoeff() == 0.0);  // the other column untouched
  // Warm start from a perturbed solution: the same iterations and bits as solve() from it.
  Eigen::VectorXd w = 0.5 * u, w2 = w;
  U.col(1) = w;
  const MgcgStats a = solver.solve(P.f, w2);
  const MgcgStats b = solver.solve_in_place(F.col(1), U.col(1));
  CHECK(a.iterations == b.iterations);
  CHECK((U.col(1) - w2).cwiseAbs().maxCoeff() == 0.0);
  Eigen::VectorXd short_u(5);
  CHECK_THROWS_AS(solver.solve_in_place(P.f, short_u), blue::InputError);
}

TEST_CASE("mgcg: a load given as a sparse matrix's column solves bit for bit as the dense column",
          "[topopt][mgcg]") {
  // Issue 28: the SIMP loop hands multigrid its loads as a sparse matrix (no dense load matrix,
  // 0.4 GB per case at 16M elements). Reference: solve_in_place on the dense column, cold and
  // warm-started. Loads on two faces' nodes, one of them partly on fixed dofs (ignored by both).
  const Problem P = cantilever(16, 8, 8);
  const auto KE = hex8_stiffness_gauss(0.3);
  const Eigen::VectorXd E = simp_random_moduli(P.nel(), 0.3, 7);
  MgcgOptions opt;
  opt.levels = 3;
  MgcgHex8Solver solver(P.nelx, P.nely, P.nelz, KE, P.fixed, opt);
  solver.set_moduli(E);
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(P.ndof(), 2);
  F.col(0) = P.f;
  for (Eigen::Index i = 0; i < P.ndof(); i += 37) F(i, 1) = 1.0 + 1e-3 * double(i % 11);
  const Eigen::SparseMatrix<double> Fs = F.sparseView();
  REQUIRE(Fs.nonZeros() < P.ndof() / 10);
  for (int col = 0; col < 2; ++col) {
    CAPTURE(col);
    Eigen::MatrixXd Ud = Eigen::MatrixXd::Zero(P.ndof(), 1), Us = Ud;
    const MgcgStats a = solver.solve_in_place(F.col(col), Ud.col(0));
    const MgcgStats b = solver.solve_in_place(Fs, col, Us.col(0));
    CHECK(a.iterations == b.iterations);
    CHECK(a.relative_residual == b.relative_residual);
    CHECK((Ud - Us).cwiseAbs().maxCoeff() == 0.0);
    Ud *= 0.7;
    Us = Ud;
    const MgcgStats c = solver.solve_in_place(F.col(col), Ud.col(0));
    const MgcgStats d = solver.solve_in_place(Fs, col, Us.col(0));
    CHECK(c.iterations == d.iterations);
    CHECK((Ud - Us).cwiseAbs().maxCoeff() == 0.0);
  }
  Eigen::VectorXd u(P.ndof());
  CHECK_THROWS_AS(solver.solve_in_place(Fs, 2, u), blue::InputError);  // no such column
}

TEST_CASE("mgcg: a solver that copies another's set-up (copy_moduli_from) solves bit for bit as the one that "
          "built it",
          "[topopt][mgcg]") {
  // Issue 28: the backend solves a design iteration's load cases side by side on two solvers and
  // builds the operators once; the second takes a copy. The claim is identical arithmetic, so
  // the reference is the building solver's own solve (and a fresh solve(E, f, u)), compared bit
  // for bit. Three levels: a float coarse stencil with its Lanczos bound, and the banded
  // coarsest factor, are all copied. The copying solver first had other moduli of its own.
  const Problem P = cantilever(16, 8, 8);
  const auto KE = hex8_stiffness_gauss(0.3);
  const Eigen::VectorXd E = simp_random_moduli(P.nel(), 0.3, 11), E_other = simp_random_moduli(P.nel(), 0.5, 12);
  MgcgOptions opt;
  opt.levels = 3;
  MgcgHex8Solver built(P.nelx, P.nely, P.nelz, KE, P.fixed, opt), copied(P.nelx, P.nely, P.nelz, KE, P.fixed, opt),
      fresh(P.nelx, P.nely, P.nelz, KE, P.fixed, opt);
  REQUIRE(built.levels() == 3);
  CHECK_THROWS_AS(copied.copy_moduli_from(built), blue::InputError);  // nothing built yet
  copied.set_moduli(E_other);
  built.set_moduli(E);
  copied.copy_moduli_from(built);
  Eigen::VectorXd ub, uc, uf;
  const MgcgStats sb = built.solve(P.f, ub), sc = copied.solve(P.f, uc), sf = fresh.solve(E, P.f, uf);
  REQUIRE(sb.converged);
  CHECK(sb.iterations > 0);
  CHECK(sc.iterations == sb.iterations);
  CHECK(sc.relative_residual == sb.relative_residual);
  CHECK(sf.iterations == sb.iterations);
  CHECK((uc - ub).cwiseAbs().maxCoeff() == 0.0);
  CHECK((uf - ub).cwiseAbs().maxCoeff() == 0.0);
  // Warm-started from half the solution: still the same bits.
  Eigen::VectorXd wb = 0.5 * ub, wc = wb;
  const MgcgStats tb = built.solve(P.f, wb), tc = copied.solve(P.f, wc);
  CHECK(tb.iterations == tc.iterations);
  CHECK((wb - wc).cwiseAbs().maxCoeff() == 0.0);
  // Another system is refused: another grid, other supports.
  const Problem Q = cantilever(16, 8, 4);
  MgcgHex8Solver other_grid(Q.nelx, Q.nely, Q.nelz, KE, Q.fixed, opt);
  CHECK_THROWS_AS(other_grid.copy_moduli_from(built), blue::InputError);
  std::vector<char> fixed2 = P.fixed;
  for (std::size_t d = 0; d < fixed2.size(); ++d)
    if (!fixed2[d]) {
      fixed2[d] = 1;
      break;
    }
  MgcgHex8Solver other_supports(P.nelx, P.nely, P.nelz, KE, fixed2, opt);
  CHECK_THROWS_AS(other_supports.copy_moduli_from(built), blue::InputError);
}

TEST_CASE("mgcg: CG iterations do not grow with the grid (multigrid scaling)",
          "[topopt][mgcg]") {
  // Same cantilever shape at three refinements; a one-level (Jacobi-like) method would need
  // about twice the iterations per refinement. Loose bound: the finest needs at most 1.5x the
  // coarsest's count plus 3.
  const auto KE = hex8_stiffness_gauss(0.3);
  MgcgOptions opt;
  opt.rtol = 1e-8;
  opt.coarse_work = 1e5;  // so that even the smallest grid is a real multigrid hierarchy
  opt.threads = 1;
  int its[3];
  for (int s = 0; s < 3; ++s) {
    const int m = 1 << s;
    const Problem P = cantilever(8 * m, 4 * m, 4 * m);
    MgcgHex8Solver solver(P.nelx, P.nely, P.nelz, KE, P.fixed, opt);
    Eigen::VectorXd u;
    const MgcgStats st = solver.solve(Eigen::VectorXd::Ones(P.nel()), P.f, u);
    REQUIRE(st.converged);
    REQUIRE(st.levels >= 2 + s);
    its[s] = st.iterations;
  }
  CAPTURE(its[0], its[1], its[2]);
  CHECK(its[2] <= 1.5 * its[0] + 3);
  CHECK(its[1] <= 1.5 * its[0] + 3);
}

TEST_CASE("mgcg: two threads give the solution of one thread", "[topopt][mgcg]") {
  // 20x12x18 = 4320 elements: above the size from which the kernels run in parallel when two
  // threads are asked for explicitly.
  const Problem P = cantilever(20, 12, 18);
  const auto KE = hex8_stiffness_gauss(0.3);
  const Eigen::VectorXd E = simp_random_moduli(P.nel(), 0.3, 5);
  Eigen::VectorXd u1, u2;
  MgcgOptions opt;
  opt.rtol = 1e-10;
  opt.threads = 1;
  const MgcgStats s1 = MgcgHex8Solver(P.nelx, P.nely, P.nelz, KE, P.fixed, opt).solve(E, P.f, u1);
  opt.threads = 2;
  const MgcgStats s2 = MgcgHex8Solver(P.nelx, P.nely, P.nelz, KE, P.fixed, opt).solve(E, P.f, u2);
  CHECK(s1.converged);
  CHECK(s2.converged);
  CHECK(std::abs(s1.iterations - s2.iterations) <= 1);
  CHECK((u1 - u2).norm() <= 1e-6 * u1.norm());
  CHECK(residual_norm(P, KE, E, u2) <= 2e-10 * P.f.norm());
}

TEST_CASE("mgcg: three threads give the same bits on every run", "[topopt][mgcg]") {
  // 40x20x20 = 16000 elements, 3 x 24.6k vector entries: the CG reductions run on the threads.
  // One team per solve sums the threads' partial sums in thread order (mg::team_sum), so a
  // solve is reproducible for any thread count; OpenMP's reduction(+), which the solver used
  // before, adds them in arrival order (measured: 3 runs, 3 different results at 3 threads).
  // The reference is the first run itself; the second and third must equal it exactly. Each
  // run is a fresh solver: on a grid this small one solver's later solves start from its
  // recycled solutions (MgcgOptions::recycle) and are other computations.
  const Problem P = cantilever(40, 20, 20);
  const auto KE = hex8_stiffness_gauss(0.3);
  const Eigen::VectorXd E = simp_random_moduli(P.nel(), 0.3, 7);
  MgcgOptions opt;
  opt.threads = 3;
  Eigen::VectorXd u0;
  const MgcgStats s0 = MgcgHex8Solver(P.nelx, P.nely, P.nelz, KE, P.fixed, opt).solve(E, P.f, u0);
  REQUIRE(s0.converged);
  for (int run = 1; run <= 2; ++run) {
    Eigen::VectorXd u;
    const MgcgStats s = MgcgHex8Solver(P.nelx, P.nely, P.nelz, KE, P.fixed, opt).solve(E, P.f, u);
    CHECK(s.iterations == s0.iterations);
    CHECK(s.relative_residual == s0.relative_residual);
    CHECK((u - u0).cwiseAbs().maxCoeff() == 0.0);
  }
  CHECK(residual_norm(P, KE, E, u0) <= 2e-8 * P.f.norm());
}

TEST_CASE("mgcg: the fused smoother steps give the plain steps' solution bit for bit", "[topopt][mgcg]") {
  // MgcgOptions::fused_smoother leaves out passes over memory whose results are implied (res = b
  // and x = d after a first step from 0) or dead (res and d after the post-smoother's last step),
  // and folds the prolongation's res -= A t into the next step, with the same arithmetic: the
  // reference is the same solve with the plain steps (fused_smoother = false). 40x20x20 with
  // random SIMP moduli: 4 levels, the fine level's steps on 1 and 2 threads, degrees 2 and 3
  // (3 runs a middle step between the first and the last).
  const Problem P = cantilever(40, 20, 20);
  const auto KE = hex8_stiffness_gauss(0.3);
  const Eigen::VectorXd E = simp_random_moduli(P.nel(), 0.3, 11);
  for (int threads : {1, 2})
    for (int degree : {2, 3}) {
      MgcgOptions opt;
      opt.threads = threads;
      opt.smoother_degree = degree;
      opt.fused_smoother = false;
      Eigen::VectorXd u_plain, u_fused;
      const MgcgStats sp = MgcgHex8Solver(P.nelx, P.nely, P.nelz, KE, P.fixed, opt).solve(E, P.f, u_plain);
      opt.fused_smoother = true;
      MgcgHex8Solver fused(P.nelx, P.nely, P.nelz, KE, P.fixed, opt);
      REQUIRE(fused.levels() >= 3);
      const MgcgStats sf = fused.solve(E, P.f, u_fused);
      INFO("threads " << threads << ", degree " << degree);
      REQUIRE(sp.converged);
      CHECK(sf.iterations == sp.iterations);
      CHECK(sf.relative_residual == sp.relative_residual);
      CHECK((u_fused - u_plain).cwiseAbs().maxCoeff() == 0.0);
      CHECK(residual_norm(P, KE, E, u_fused) <= 2e-8 * P.f.norm());
    }
}

TEST_CASE("mgcg: bad sizes and moduli throw InputError naming the field",
          "[topopt][mgcg]") {
  const Problem P = cantilever(4, 2, 2);
  const auto KE = hex8_stiffness_gauss(0.3);
  std::vector<char> short_fixed(P.fixed.begin(), P.fixed.end() - 1);
  CHECK_THROWS_AS(MgcgHex8Solver(4, 2, 2, KE, short_fixed), blue::InputError);
  CHECK_THROWS_AS(MgcgHex8Solver(0, 2, 2, KE, P.fixed), blue::InputError);
  MgcgOptions bad;
  bad.rtol = 0;
  CHECK_THROWS_WITH(MgcgHex8Solver(4, 2, 2, KE, P.fixed, bad),
                    Catch::Matchers::Contains("mgcg.rtol"));
  MgcgHex8Solver solver(4, 2, 2, KE, P.fixed);
  Eigen::VectorXd u;
  Eigen::VectorXd E = Eigen::VectorXd::Ones(P.nel());
  E[5] = 0.0;
  CHECK_THROWS_WITH(solver.solve(E, P.f, u), Catch::Matchers::Contains("E_element[5]"));
  CHECK_THROWS_WITH(solver.solve(Eigen::VectorXd::Ones(3), P.f, u),
                    Catch::Matchers::Contains("E_element: size 3"));
  CHECK_THROWS_WITH(solver.solve(Eigen::VectorXd::Ones(P.nel()), Eigen::VectorXd::Ones(5), u),
                    Catch::Matchers::Contains("mgcg f: size 5"));
}

TEST_CASE("mgcg: memory estimate scales with the grid and counts the fine-level vectors",
          "[topopt][mgcg]") {
  // Lower bound from first principles: the fine level holds 11 vectors of 3 doubles per node.
  const double small = double(MgcgHex8Solver::estimate_memory_bytes(40, 20, 20));
  const double big = double(MgcgHex8Solver::estimate_memory_bytes(80, 40, 40));
  CHECK(big >= 11.0 * 3 * 8 * 81 * 41 * 41);
  CHECK(big / small > 5.0);   // 8x the elements; padding of node columns is relatively larger
                              // on the smaller grid
  CHECK(big / small < 9.0);
  CHECK(MgcgHex8Solver(16, 8, 8, hex8_stiffness_gauss(0.3), cantilever(16, 8, 8).fixed).levels() >= 2);
}

namespace {
// A drifting SIMP design sequence: moduli Emin + x^3 (1 - Emin) of densities that start random
// (void fraction 0.3) and move per step either by a fresh random amount in [-0.05, 0.05] per
// element (smooth = false: old solutions predict little) or by 0.005 along a fixed random
// direction +-1 per element (smooth = true: a steady trend, as the SIMP loop's designs move).
std::vector<Eigen::VectorXd> drifting_moduli(int nel, int steps, std::uint32_t seed, bool smooth) {
  std::vector<Eigen::VectorXd> out;
  const Eigen::VectorXd E0 = simp_random_moduli(nel, 0.3, seed);
  Eigen::VectorXd x = E0.cwiseMax(1e-9).array().pow(1.0 / 3.0).matrix(), dir(nel);
  std::uint32_t s = seed;
  auto uniform = [&]() {  // [-0.5, 0.5), Numerical Recipes' LCG
    s = s * 1664525u + 1013904223u;
    return double(s >> 8) / double(1u << 24) - 0.5;
  };
  for (int e = 0; e < nel; ++e) dir[e] = uniform() < 0 ? -1.0 : 1.0;
  for (int k = 0; k < steps; ++k) {
    for (int e = 0; e < nel; ++e) x[e] = std::min(1.0, std::max(1e-3, x[e] + (smooth ? 0.005 * dir[e] : 0.1 * uniform())));
    out.push_back((1e-9 + x.array().pow(3.0) * (1 - 1e-9)).matrix());
  }
  return out;
}
}  // namespace

TEST_CASE("mgcg: recycled solutions and reused coarse operators still solve to rtol",
          "[topopt][mgcg]") {
  // Issue 28 (small 3D grids, MgcgOptions::recycle and coarse_reuse, on by default under 20000
  // elements): over drifting design sequences warm-started like the SIMP loop, every solve
  // must still meet ||f - K u|| <= rtol ||f|| (recomputed here with top3d's edofMat, not the
  // solver's kernels) and agree with the former solver's (recycle = coarse_reuse = 0), and the
  // coarse operators must be reused on some set-ups. On a steady trend the two save CG
  // iterations (measured 24x8x4, 12 steps: 232 against 285); on random element-wise drift,
  // where old solutions predict little, they may cost only a little (measured 346 against 320).
  const Problem P = cantilever(24, 8, 4);
  const auto KE = hex8_stiffness_gauss(0.3);
  for (const bool smooth : {true, false}) {
    CAPTURE(smooth);
    const std::vector<Eigen::VectorXd> Es = drifting_moduli(P.nel(), 12, 11, smooth);
    MgcgOptions off;
    off.recycle = 0;
    off.coarse_reuse = 0;
    MgcgHex8Solver fresh(P.nelx, P.nely, P.nelz, KE, P.fixed, off);
    MgcgHex8Solver recycling(P.nelx, P.nely, P.nelz, KE, P.fixed, {});
    Eigen::VectorXd u_off = Eigen::VectorXd::Zero(P.ndof()), u_new = u_off;
    int its_off = 0, its_new = 0, reused = 0;
    for (std::size_t k = 0; k < Es.size(); ++k) {
      CAPTURE(k);
      const MgcgStats a = fresh.solve(Es[k], P.f, u_off);
      const MgcgStats b = recycling.solve(Es[k], P.f, u_new);
      REQUIRE(a.converged);
      REQUIRE(b.converged);
      CHECK(!a.coarse_reused);
      its_off += a.iterations;
      its_new += b.iterations;
      reused += b.coarse_reused ? 1 : 0;
      CHECK(residual_norm(P, KE, Es[k], u_new) <= 2e-8 * P.f.norm());
      CHECK((u_new - u_off).norm() <= 1e-6 * u_off.norm());
    }
    INFO("CG iterations " << its_new << " against " << its_off);
    CHECK(reused >= 3);
    if (smooth) CHECK(its_new < its_off);
    else CHECK(double(its_new) <= 1.1 * double(its_off));
  }
  // A grid whose only level is the banded direct solve (top3d 8 x 4 x 2: 405 dofs) has nothing
  // to recycle or reuse; a sequence of solves with the defaults must still work.
  const Problem Q = cantilever(8, 4, 2);
  MgcgHex8Solver one(Q.nelx, Q.nely, Q.nelz, KE, Q.fixed, {});
  REQUIRE(one.levels() == 1);
  Eigen::VectorXd u = Eigen::VectorXd::Zero(Q.ndof());
  for (const Eigen::VectorXd& E : drifting_moduli(Q.nel(), 4, 3, true)) {
    const MgcgStats st = one.solve(E, Q.f, u);
    CHECK(st.converged);
    CHECK(!st.coarse_reused);
    CHECK(residual_norm(Q, KE, E, u) <= 2e-8 * Q.f.norm());
  }
}

TEST_CASE("mgcg: grids from 20000 elements and explicit zeros keep the former solves bit for bit",
          "[topopt][mgcg]") {
  // The recycling and coarse reuse defaults stop at 20000 elements (the grids that run on all
  // cores: 128k and 16M keep their results); on a small grid recycle = coarse_reuse = 0 must
  // be the former solver, which the auto defaults of a 20250-element grid must equal too.
  const auto KE = hex8_stiffness_gauss(0.3);
  for (const auto& dims : {std::array<int, 3>{30, 27, 25}, std::array<int, 3>{12, 6, 4}}) {
    const Problem P = cantilever(dims[0], dims[1], dims[2]);
    const bool big = P.nel() >= 20000;
    CAPTURE(P.nel());
    const std::vector<Eigen::VectorXd> Es = drifting_moduli(P.nel(), big ? 3 : 6, 5, true);
    MgcgOptions off;
    off.recycle = 0;
    off.coarse_reuse = 0;
    off.threads = 1;
    MgcgOptions dflt;
    dflt.threads = 1;
    MgcgHex8Solver a(P.nelx, P.nely, P.nelz, KE, P.fixed, off);
    MgcgHex8Solver b(P.nelx, P.nely, P.nelz, KE, P.fixed, big ? dflt : off);
    Eigen::VectorXd ua = Eigen::VectorXd::Zero(P.ndof()), ub = ua;
    for (const Eigen::VectorXd& E : Es) {
      const MgcgStats sa = a.solve(E, P.f, ua);
      const MgcgStats sb = b.solve(E, P.f, ub);
      CHECK(sa.iterations == sb.iterations);
      CHECK(!sb.coarse_reused);
      CHECK((ua - ub).cwiseAbs().maxCoeff() == 0.0);
    }
  }
  MgcgOptions bad;
  bad.recycle = 9;
  const Problem Q = cantilever(4, 2, 2);
  CHECK_THROWS_WITH(MgcgHex8Solver(4, 2, 2, KE, Q.fixed, bad), Catch::Matchers::Contains("mgcg.recycle"));
  bad.recycle = -1;
  bad.coarse_reuse = -2;
  CHECK_THROWS_WITH(MgcgHex8Solver(4, 2, 2, KE, Q.fixed, bad), Catch::Matchers::Contains("mgcg.coarse_reuse"));
}
