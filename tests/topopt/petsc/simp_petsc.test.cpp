// The PETSc backend (topopt/petsc/simp_petsc.hpp) against the single-machine path (run_simp with
// the mgcg backend, itself tested against top3d.m in tests/topopt/simp3d.test.cpp). CTest runs
// this binary under `mpiexec -n 1`, `-n 2` and `-n 4` (tests/topopt/petsc/CMakeLists.txt):
// every rank runs every test case in the same order (the PETSc calls are collective); the
// single-machine reference is computed on every rank.
//
// What "the same" can mean here: both backends stop CG at ||f - K u|| <= rtol ||f||, so each
// analysed compliance agrees to about rtol; OC then amplifies the difference. On the top3d
// cantilever the two histories agree to 1e-10 over the first 40 iterations and drift apart
// after ~50 (measured: 6e-6 at iteration 60, 1.6e-3 at 80, the late iterations oscillating with
// change ~0.01-0.1 as simp3d.test.cpp notes), so that the iteration at which change first drops
// below tolx is decided by rounding there, for mgcg against direct as much as for petsc. The
// tests therefore compare iteration by iteration over 40 iterations (1e-6), a converging shin
// run to the end (same iteration count, compliance 1e-6), and the 200-iteration top3d run by
// top3d's own 1 % (the bound simp3d.test.cpp uses for mgcg).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>

#include "analysis/design/design.hpp"
#include "core/input_error.hpp"
#include "topopt/petsc/memory_estimate.hpp"
#include "topopt/petsc/simp_petsc.hpp"
#include "topopt/problems/cantilever.hpp"
#include "analysis/shin/shin_problem.hpp"
#include "topopt/simp.hpp"
#include "topopt/symmetry.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace blue::topopt;

namespace {

// top3d(60,20,4,0.3,3,1.5)'s settings are topopt::top3d_simp_options (tests/topopt/simp3d.test.cpp).
SimpResult reference(const Problem& p, SimpOptions o) {
  o.solver.kind = SolverKind::mgcg;
  return run_simp(p, o);
}

void check_same_history(const SimpResult& ref, const SimpResult& got, double rel) {
  REQUIRE(got.history.size() == ref.history.size());
  for (std::size_t i = 0; i < ref.history.size(); ++i) {
    INFO("iteration " << ref.history[i].iteration);
    CHECK_THAT(got.history[i].compliance, WithinRel(ref.history[i].compliance, rel));
    // The shin's late iterations (40..50) amplify rounding like the cantilever's after 50: runs
    // measured volume fractions within 2.3e-7 and changes (a max over elements, the most
    // sensitive figure) within 1.4e-3 there, while every compliance stayed within 1e-6 and the
    // iteration counts equal (mgcg's threaded reductions alone move the late figures).
    CHECK_THAT(got.history[i].volume_fraction, WithinAbs(ref.history[i].volume_fraction, 1e-6));
    CHECK_THAT(got.history[i].change, WithinAbs(ref.history[i].change, 5e-3));
  }
}

void check_same_density(const SimpResult& ref, const PetscSimpRun& got, double tol) {
  if (got.rank != 0) return;  // xPhys is gathered on rank 0
  REQUIRE(got.result.xPhys.size() == ref.xPhys.size());
  CHECK((got.result.xPhys - ref.xPhys).cwiseAbs().maxCoeff() <= tol);
  CHECK(got.result.passive == ref.passive);
}

}  // namespace

TEST_CASE("petsc: top3d cantilever 60x20x4, 40 iterations, each compliance equals the mgcg backend's to 1e-6",
          "[topopt][petsc][quick]") {
  const Problem p = cantilever_problem(60, 20, 4);
  const SimpOptions o = top3d_simp_options(40);
  const SimpResult ref = reference(p, o);
  SimpOptions op = o;
  const PetscSimpRun run = run_simp_petsc(p, op);
  INFO("ranks " << run.ranks << ", levels " << run.levels);
  CHECK(run.result.solver == "petsc");
  CHECK(run.levels == 3);  // 60x20x4 -> 30x10x2 -> 15x5x1
  CHECK(run.result.iterations == ref.iterations);
  check_same_history(ref, run.result, 1e-6);
  CHECK_THAT(run.result.compliance, WithinRel(ref.compliance, 1e-6));
  check_same_density(ref, run, 1e-5);  // 2 ranks, measured: 4.5e-6 (densities drift first)
}

TEST_CASE("petsc: top3d cantilever 60x20x4 to top3d's maxloop 200 stays within top3d's 1 % (c = 2416.66)",
          "[topopt][petsc][paper]") {
  // Reference: top3d.m run in GNU Octave (tests/topopt/simp3d.test.cpp): "It.: 200 Obj.: 2416.661681".
  const PetscSimpRun run = run_simp_petsc(cantilever_problem(60, 20, 4), top3d_simp_options(200));
  CHECK(run.result.iterations >= 120);
  CHECK(run.result.iterations <= 200);
  CHECK_THAT(run.result.compliance, WithinRel(2416.661681, 0.01));
  CHECK_THAT(run.result.volume_fraction, WithinAbs(0.3, 1e-3));
}

TEST_CASE("petsc: the embedded BLUE shin (20x80x5, three load cases, passive rings) converges like mgcg: same "
          "iterations, compliance 1e-6, same density",
          "[topopt][petsc][shin]") {
  const blue::design::Design d = blue::design::load_design_text(blue::design::embedded_design_text(), "blue.yaml");
  REQUIRE(d.shin);
  const Problem p = shin_problem(*d.shin, true);
  SimpOptions o = shin_simp_options(*d.shin, p, false);
  REQUIRE(o.filter == FilterKind::density);
  o.max_iterations = 1000;
  const SimpResult ref = reference(p, o);
  REQUIRE(ref.converged);
  const PetscSimpRun run = run_simp_petsc(p, o);
  CHECK(run.result.converged);
  CHECK(run.result.iterations == ref.iterations);
  CHECK_THAT(run.result.compliance, WithinRel(ref.compliance, 1e-6));
  check_same_history(ref, run.result, 1e-6);
  check_same_density(ref, run, 1e-5);
}

TEST_CASE("petsc: a symmetric half (cantilever 24x8x4 about z, mirrored filter) equals mgcg on the same half",
          "[topopt][petsc][quick]") {
  const Problem half = halve_by_symmetry(cantilever_problem(24, 8, 4), {2});
  REQUIRE(half.grid.mirror[2]);
  SimpOptions o = top3d_simp_options(15);
  o.rmin = 2.5;  // neighbours two elements away: the mirror images across the plane count
  const SimpResult ref = reference(half, o);
  const PetscSimpRun run = run_simp_petsc(half, o);
  CHECK(run.result.iterations == ref.iterations);
  check_same_history(ref, run.result, 1e-6);
  check_same_density(ref, run, 1e-6);
}

TEST_CASE("petsc: the sensitivity filter and passive solid/void boxes follow run_simp", "[topopt][petsc][quick]") {
  Problem p = cantilever_problem(16, 8, 4);
  PassiveShape solid, hole;
  solid.kind = hole.kind = PassiveShape::Kind::box;
  solid.box_min = Eigen::Vector3d(0, 0, 0);
  solid.box_max = Eigen::Vector3d(2, 8, 4);
  hole.solid = false;
  hole.box_min = Eigen::Vector3d(6, 3, 0);
  hole.box_max = Eigen::Vector3d(9, 5, 4);
  p.passive = {solid, hole};
  SimpOptions o = top3d_simp_options(12);
  o.filter = FilterKind::sensitivity;
  const SimpResult ref = reference(p, o);
  const PetscSimpRun run = run_simp_petsc(p, o);
  check_same_history(ref, run.result, 1e-6);
  check_same_density(ref, run, 1e-6);
}

TEST_CASE("petsc: options the backend does not have are refused with the option named", "[topopt][petsc][quick]") {
  const Problem p = cantilever_problem(8, 4, 2);
  SimpOptions o = top3d_simp_options(2);
  o.filter = FilterKind::heaviside;
  CHECK_THROWS_WITH(run_simp_petsc(p, o), Catch::Contains("heaviside"));
  o = top3d_simp_options(2);
  o.optimizer = OptimizerKind::mma;
  CHECK_THROWS_WITH(run_simp_petsc(p, o), Catch::Contains("--optimizer mma"));
  o = top3d_simp_options(2);
  o.filter = FilterKind::density;
  o.build_direction = "+y";
  CHECK_THROWS_WITH(run_simp_petsc(p, o), Catch::Contains("--build-dir"));
  CHECK_THROWS_WITH(run_simp_petsc(cantilever_problem(8, 4), top3d_simp_options(2)), Catch::Contains("3D grids only"));
}

TEST_CASE("petsc: the per-rank memory guard refuses a run above the limit before allocating", "[topopt][petsc][quick]") {
  const Problem p = cantilever_problem(60, 20, 4);
  SimpOptions o = top3d_simp_options(1);
  o.memory_limit_bytes = 1024 * 1024;  // 1 MiB: below PETSc's own footprint
  CHECK_THROWS_AS(run_simp_petsc(p, o), blue::InputError);
  CHECK_THROWS_WITH(run_simp_petsc(p, o), Catch::Contains("per rank"));
}

TEST_CASE("petsc memory estimate: per-rank bytes fall with the ranks and grow with the grid", "[topopt][petsc][quick]") {
  Grid g;
  g.nelx = 160;
  g.nely = 80;
  g.nelz = 80;
  g.h = 1;
  const auto one = estimate_petsc_memory_per_rank_bytes(g, 1, 1);
  const auto two = estimate_petsc_memory_per_rank_bytes(g, 2, 1);
  CHECK(two < one);
  CHECK(two > one / 2);  // the replicated set-up arrays and the baseline do not shrink
  Grid big = g;
  big.nelx *= 2;
  CHECK(estimate_petsc_memory_per_rank_bytes(big, 2, 1) > two);
  // 1M elements on one rank: the assembled fine matrix alone is ~3.1 GB (81 x 12 B per dof row).
  CHECK(one < 6ull * 1024 * 1024 * 1024);
}
