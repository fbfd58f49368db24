// Benchmark of the PETSc backend (topopt/petsc/simp_petsc.hpp) on top3d's cantilever settings
// (volfrac 0.3, penal 3, rmin 1.5, density filter, OC) at a given grid:
//
//   mpirun -n K bench_petsc NELX NELY NELZ [--iters N] [--runs R] [--rtol R] [--mgcg]
//
// Each run does N design iterations (tolx 1e-9: never stops early). Per run: the mean wall time
// of design iterations 2..N (iteration 1 includes PETSc's symbolic set-up), per design
// iteration [s] and per element-iteration [us], mean CG iterations, the set-up time, and the
// peak resident size of the largest rank (VmHWM) next to the per-rank estimate. The line
// "best" is the run with the lowest time per iteration. --mgcg (1 rank only) runs the same
// optimization with the single-machine mgcg backend for comparison. tools/bench/petsc/
// compare_peer.sh runs this next to TopOpt_in_PETSc on the same grid and ranks.
#include <mpi.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "tools/bench/peak_rss.hpp"
#include "topopt/petsc/simp_petsc.hpp"
#include "topopt/problems/cantilever.hpp"
#include "topopt/simp.hpp"

using namespace blue::topopt;
using blue::bench::peak_rss_bytes;

namespace {

struct Figures {
  double per_iteration = 0, setup = 0, cg = 0;
};

Figures figures(const SimpResult& r) {
  Figures f;
  double t = 0, cg = 0;
  int n = 0;
  for (std::size_t i = 1; i < r.history.size(); ++i) {
    t += r.history[i].seconds;
    cg += r.history[i].linear_iterations;
    ++n;
  }
  if (n == 0 && !r.history.empty()) {
    t = r.history[0].seconds;
    cg = r.history[0].linear_iterations;
    n = 1;
  }
  f.per_iteration = n ? t / n : 0;
  f.cg = n ? cg / n : 0;
  f.setup = r.setup_seconds;
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: mpirun -n K bench_petsc NELX NELY NELZ [--iters N] [--runs R] [--rtol R] [--mgcg]\n");
    return 2;
  }
  const int nx = std::atoi(argv[1]), ny = std::atoi(argv[2]), nz = std::atoi(argv[3]);
  int iters = 5, runs = 3;
  double rtol = 1e-8;
  bool mgcg = false;
  for (int a = 4; a < argc; ++a) {
    if (!std::strcmp(argv[a], "--iters") && a + 1 < argc) iters = std::atoi(argv[++a]);
    else if (!std::strcmp(argv[a], "--runs") && a + 1 < argc) runs = std::atoi(argv[++a]);
    else if (!std::strcmp(argv[a], "--rtol") && a + 1 < argc) rtol = std::atof(argv[++a]);
    else if (!std::strcmp(argv[a], "--mgcg")) mgcg = true;
    else {
      std::fprintf(stderr, "bench_petsc: unknown argument %s\n", argv[a]);
      return 2;
    }
  }
  const int rank = petsc_rank(), ranks = petsc_ranks();
  const Problem p = cantilever_problem(nx, ny, nz);
  SimpOptions o = top3d_simp_options(iters);
  o.tolx = 1e-9;
  o.solver.rtol = rtol;
  const double nel = static_cast<double>(p.grid.element_count());
  if (rank == 0)
    std::printf("bench_petsc: cantilever %d x %d x %d (%.0f elements), %d ranks, %d design iterations, rtol %g, best of %d\n",
                nx, ny, nz, nel, ranks, iters, rtol, runs);
  Figures best;
  best.per_iteration = 1e300;
  for (int run = 0; run < runs; ++run) {
    const PetscSimpRun r = run_simp_petsc(p, o);
    const Figures f = figures(r.result);
    double rss = peak_rss_bytes(), rss_max = 0;
    MPI_Allreduce(&rss, &rss_max, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
    if (rank == 0)
      std::printf("run %d: petsc %d ranks, %d levels: %.4f s/iteration, %.3f us/element-iteration, %.1f CG/iteration, "
                  "set-up %.3f s, c = %.6f, peak RSS %.0f MiB/rank (estimate %.0f MiB)\n",
                  run + 1, ranks, r.levels, f.per_iteration, 1e6 * f.per_iteration / nel, f.cg, f.setup,
                  r.result.compliance, rss_max / 1048576.0, r.memory_estimate_per_rank_bytes / 1048576.0);
    if (f.per_iteration < best.per_iteration) best = f;
  }
  if (rank == 0)
    std::printf("best: petsc %d ranks %d x %d x %d: %.4f s/iteration, %.3f us/element-iteration, %.1f CG/iteration\n",
                ranks, nx, ny, nz, best.per_iteration, 1e6 * best.per_iteration / nel, best.cg);
  if (mgcg && ranks == 1) {
    SimpOptions om = o;
    om.solver.kind = SolverKind::mgcg;
    Figures bm;
    bm.per_iteration = 1e300;
    for (int run = 0; run < runs; ++run) {
      const Figures f = figures(run_simp(p, om));
      if (f.per_iteration < bm.per_iteration) bm = f;
    }
    std::printf("best: mgcg (1 process, all cores) %d x %d x %d: %.4f s/iteration, %.3f us/element-iteration, %.1f CG/iteration\n",
                nx, ny, nz, bm.per_iteration, 1e6 * bm.per_iteration / nel, bm.cg);
  }
  return 0;
}
