// Benchmark of the SIMP topology optimizer (issues 3 and 4): time per design iteration against
// the time of one linear solve of the same size, and peak memory.
//   bench_topopt            2D mbb 60x20, 150x50, 300x100 (full runs, sensitivity + density
//                           filter) and 3D cantilever 60x20x4 (direct and mgcg), 80x40x40 and
//                           ~1M elements (mgcg, a few iterations)
//   bench_topopt --quick    2D only, and 3D 60x20x4 with 20 iterations
//   bench_topopt --2d | --3d  one part only
//   bench_topopt --2d --grid 150x50 --solver mgcg   one 2D grid (any size) and/or one solver
//   bench_topopt --top88 NELX NELY VOLFRAC PENAL RMIN FT   one run of top88.m's call (half MBB,
//                           ft 1 sensitivity / 2 density filter), as top88(...) in Octave
//   bench_topopt --top3d NELX NELY NELZ VOLFRAC PENAL RMIN  one run of top3d.m's call (cantilever,
//                           density filter, maxloop 200), as top3d(...) in Octave
//   with --profile: the time of each step of the OC loop (solve, sensitivities, filter, OC ...)
//   with --repeat N: the run N times, best s/iter printed (for a quiet figure on a busy machine);
//   --mg-degree K, --mg-ratio Q, --mg-coarse W: multigrid smoother degree, Chebyshev ratio and
//   coarsest-level work bound (defaults: the solver's)
//   with --history (--top88/--top3d): every design iteration's compliance and CG iterations
// Figures go to stdout as a table; the targets are printed beside them.

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "topopt/fe/assembly.hpp"
#include "topopt/problems/cantilever.hpp"
#include "topopt/problems/mbb.hpp"
#include "topopt/simp.hpp"
#include "topopt/filter/density_filter.hpp"
#include "topopt/solver/direct_cholesky.hpp"
#include "topopt/update/oc_update.hpp"
#include "tools/bench/peak_rss.hpp"

using namespace blue::topopt;
using Clock = std::chrono::steady_clock;

static double peak_rss_mib() { return blue::bench::peak_rss_bytes() / 1048576.0; }

// Time of one numeric factorization + solve (direct) or one MG-CG solve at xPhys = volfrac.
static double one_solve_seconds(const Problem& p, SolverKind kind, int repeats, int* iterations = nullptr) {
  const Grid& g = p.grid;
  const ElementDofs edof = element_dofs(g);
  const Eigen::MatrixXd KE = unit_element_stiffness(g, p.material.poisson_ratio, p.material.thickness);
  LinearSolverOptions o;
  o.kind = kind;
  auto solver = make_linear_solver(g, edof, KE, fixed_dofs(p), o);
  const Eigen::MatrixXd F = load_matrix(p);
  Eigen::MatrixXd U = Eigen::MatrixXd::Zero(F.rows(), F.cols());
  const Eigen::VectorXd E = Eigen::VectorXd::Constant(g.element_count(), std::pow(0.5, 3.0));
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    U.setZero();
    const auto t0 = Clock::now();
    const LinearSolveStats st = solver->solve(E, F, U);
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
    if (iterations) *iterations = st.iterations;
  }
  return best;
}

// --grid NXxNY and --solver direct|mgcg restrict the 2D table (for profiling one case).
static int g_only_nx = 0, g_only_ny = 0;
static const char* g_only_solver = nullptr;
static int g_repeat = 1;
static bool g_profile = false;
static int g_mg_degree = 0;
static double g_mg_ratio = 0, g_mg_coarse = 0;
static bool g_history = false;

static void run_2d() {
  std::printf("\n2D half MBB beam, volfrac 0.5, penal 3, rmin = nelx/60*1.5 ... (top88 scaling), OC;\n"
              "direct (CHOLMOD) and mgcg (2D multigrid CG, rtol 1e-8, warm start). one_solve: at x = 0.5\n"
              "from u = 0 (direct: factorization + solve); CG_its: mean per design iteration\n");
  std::printf("%-9s %-11s %-7s %5s %12s %9s %10s %10s %7s %8s %9s\n", "grid", "filter", "solver", "iter",
              "compliance", "total_s", "s/iter", "one_solve", "CG_its", "ratio", "peak_MiB");
  std::vector<std::array<int, 2>> sizes = {{60, 20}, {150, 50}, {300, 100}};
  if (g_only_nx > 0) sizes = {{g_only_nx, g_only_ny}};
  for (auto& s : sizes) {
    const Problem p = mbb_problem(s[0], s[1]);
    for (SolverKind kind : {SolverKind::direct, SolverKind::mgcg}) {
      if (g_only_solver && std::strcmp(g_only_solver, to_string(kind)) != 0) continue;
      const double fs = one_solve_seconds(p, kind, 5);
      for (FilterKind f : {FilterKind::sensitivity, FilterKind::density}) {
        SimpOptions o;
        o.volfrac = 0.5;
        o.penal = 3;
        o.rmin = 1.5 * s[0] / 60.0;  // the same physical radius at every resolution
        if (s[0] == 60) o.rmin = 1.5;
        o.filter = f;
        o.max_iterations = 2000;
        o.solver.kind = kind;
        const SimpResult r = run_simp(p, o);
        std::printf("%3dx%-5d %-11s %-7s %5d %12.4f %9.3f %10.5f %10.5f %7.1f %8.2f %9.1f\n", s[0], s[1],
                    to_string(f), r.solver.c_str(), r.iterations, r.compliance, r.seconds, r.seconds_per_iteration,
                    fs, r.linear_iterations, r.seconds_per_iteration / fs, peak_rss_mib());
      }
    }
  }
  std::printf("targets: 300x100 < 0.06 s/iter, 150x50 < 0.006 s/iter, s/iter <= 3 x (factor+solve)\n");
}

static void run_3d(bool quick) {
  std::printf("\n3D cantilever (top3d), volfrac 0.3, penal 3, rmin 1.5, density filter, OC\n");
  std::printf("%-12s %-7s %9s %5s %12s %9s %10s %11s %8s %9s\n", "grid", "solver", "elements", "iter", "compliance",
              "total_s", "s/iter", "one_solve", "CG_its", "peak_MiB");
  struct Case { int nx, ny, nz, iters; SolverKind kind; };
  std::vector<Case> cases = {{60, 20, 4, quick ? 20 : 200, SolverKind::direct}, {60, 20, 4, quick ? 20 : 200, SolverKind::mgcg}};
  if (!quick) {
    cases.push_back({80, 40, 40, 5, SolverKind::mgcg});
    cases.push_back({200, 100, 50, 3, SolverKind::mgcg});
  }
  for (const Case& c : cases) {
    const Problem p = cantilever_problem(c.nx, c.ny, c.nz);
    SimpOptions o = top3d_simp_options(c.iters);
    o.solver.kind = c.kind;
    int its = 0;
    double one = NAN;
    try {
      one = one_solve_seconds(p, c.kind, c.nx * c.ny * c.nz > 100000 ? 1 : 3, &its);
      const SimpResult r = run_simp(p, o);
      char grid[32];
      std::snprintf(grid, sizeof grid, "%dx%dx%d", c.nx, c.ny, c.nz);
      std::printf("%-12s %-7s %9lld %5d %12.4f %9.3f %10.4f %11.4f %8.1f %9.1f\n", grid, r.solver.c_str(),
                  static_cast<long long>(p.grid.element_count()), r.iterations, r.compliance, r.seconds,
                  r.seconds_per_iteration, one, r.linear_iterations, peak_rss_mib());
      std::fflush(stdout);
    } catch (const std::exception& e) {
      std::printf("%dx%dx%d %s: %s\n", c.nx, c.ny, c.nz, to_string(c.kind), e.what());
    }
  }
  std::printf("targets: 60x20x4 < 0.045 s/iter; 80x40x40 < 2 s/iter; 1M elements < 10 s/iter, < 4 GB\n");
}

static void profile_peer_case(const Problem& p, const SimpOptions& o);

// One run of a peer's call, the way its .m file runs it: iterations, compliance, s/iter.
static int run_peer_case(bool three_d, const std::vector<double>& a, int repeat) {
  Problem p = three_d ? cantilever_problem(int(a[0]), int(a[1]), int(a[2])) : mbb_problem(int(a[0]), int(a[1]));
  const std::size_t k = three_d ? 3 : 2;
  SimpOptions o;
  o.volfrac = a[k];
  o.penal = a[k + 1];
  o.rmin = a[k + 2];
  o.filter = three_d ? FilterKind::density : (a[k + 3] == 1 ? FilterKind::sensitivity : FilterKind::density);
  o.max_iterations = three_d ? 200 : 100000;  // top3d's maxloop; top88 has none
  o.solver.mg_smoother_degree = g_mg_degree;
  o.solver.mg_chebyshev_ratio = g_mg_ratio;
  o.solver.mg_coarse_work = g_mg_coarse;
  if (g_only_solver) o.solver.kind = !std::strcmp(g_only_solver, "direct") ? SolverKind::direct : SolverKind::mgcg;
  if (g_profile) {
    profile_peer_case(p, o);
    return 0;
  }
  double best = 1e300, best_setup = 1e300;
  SimpResult r;
  for (int t = 0; t < repeat; ++t) {
    r = run_simp(p, o);
    best = std::min(best, r.seconds_per_iteration);
    best_setup = std::min(best_setup, r.setup_seconds);
  }
  if (g_history)
    for (const IterationRecord& it : r.history) std::printf("it %d c %.10g cg %d\n", it.iteration, it.compliance, it.linear_iterations);
  std::printf("%s: %lld elements, solver %s, %d iterations, c = %.4f, vol %.6f, best of %d: %.3f ms/iter, "
              "set-up %.1f ms, CG its/solve %.1f, peak %.1f MiB\n",
              three_d ? "top3d" : "top88", static_cast<long long>(p.grid.element_count()), r.solver.c_str(), r.iterations,
              r.compliance, r.volume_fraction, repeat, best * 1e3, best_setup * 1e3, r.linear_iterations, peak_rss_mib());
  return 0;
}

// --profile with --top88/--top3d: the OC loop of run_simp() (density filter, no passive
// elements: top88 ft = 2 / top3d) rebuilt from the same library calls with a clock around each
// step, so that the time per iteration splits into: moduli E = Emin + x^p (E0 - Emin), the
// linear solve, element energies and dc, the filter's chain rule, the OC update, the density
// filter and the change. Its iterations and c are printed to show it is the same run.
static void profile_peer_case(const Problem& p, const SimpOptions& o) {
  const Grid& g = p.grid;
  const Eigen::Index nel = g.element_count();
  const ElementDofs edof = element_dofs(g);
  const Eigen::MatrixXd KE = unit_element_stiffness(g, p.material.poisson_ratio, p.material.thickness);
  const Eigen::MatrixXd F = load_matrix(p);
  auto solver = make_linear_solver(g, edof, KE, fixed_dofs(p), o.solver);
  NeighbourhoodFilter filter(g, o.rmin);
  const double E0 = p.material.youngs_modulus, Emin = p.material.emin_ratio * E0;
  const std::vector<char> active(static_cast<std::size_t>(nel), 1);
  Eigen::VectorXd dv;
  filter.apply_transpose(Eigen::VectorXd::Ones(nel), dv);
  Eigen::VectorXd x = Eigen::VectorXd::Constant(nel, o.volfrac), xPhys = x, xnew, E(nel), ce(nel), dc(nel), tmp(nel);
  Eigen::MatrixXd U = Eigen::MatrixXd::Zero(F.rows(), F.cols());
  OcSettings oc;
  oc.move = o.move;
  OcWorkspace ow;
  enum { kE, kSolve, kSens, kChain, kOc, kFilter, kChange, kPhases };
  const char* names[kPhases] = {"moduli E(x)", "linear solve", "energies + dc", "filter chain rule", "OC update",
                                "density filter", "change"};
  double t[kPhases] = {};
  auto tick = [](Clock::time_point& t0) {
    const auto t1 = Clock::now();
    const double s = std::chrono::duration<double>(t1 - t0).count();
    t0 = t1;
    return s;
  };
  double change = 1, c = 0;
  int loop = 0;
  const auto start = Clock::now();
  while (change > o.tolx && loop < o.max_iterations) {
    ++loop;
    auto t0 = Clock::now();
    for (Eigen::Index e = 0; e < nel; ++e) E[e] = Emin + std::pow(xPhys[e], o.penal) * (E0 - Emin);
    t[kE] += tick(t0);
    solver->solve(E, F, U);
    t[kSolve] += tick(t0);
    dc.setZero();
    c = 0;
    for (Eigen::Index l = 0; l < F.cols(); ++l) {
      element_energies(edof, KE, U.col(l), ce);
      c += E.dot(ce);
      for (Eigen::Index e = 0; e < nel; ++e) dc[e] -= o.penal * (E0 - Emin) * std::pow(xPhys[e], o.penal - 1) * ce[e];
    }
    t[kSens] += tick(t0);
    filter.apply_transpose(dc, tmp);
    dc = tmp;
    t[kChain] += tick(t0);
    oc_update(x, dc, dv, active, 0.0, o.volfrac * double(nel), oc, xnew, ow);
    t[kOc] += tick(t0);
    change = (xnew - x).cwiseAbs().maxCoeff();
    x.swap(xnew);
    t[kChange] += tick(t0);
    filter.apply(x, xPhys);
    t[kFilter] += tick(t0);
  }
  const double total = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf("profile (%s, %d iterations, c = %.4f): %.3f ms/iter\n", solver->name(), loop, c, total / loop * 1e3);
  for (int k = 0; k < kPhases; ++k)
    std::printf("  %-20s %8.3f ms/iter  %5.1f %%\n", names[k], t[k] / loop * 1e3, 100 * t[k] / total);
}

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  bool quick = false, do2 = true, do3 = true, peer_3d = false;
  std::vector<double> peer_args;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--quick")) quick = true;
    else if (!std::strcmp(argv[i], "--2d")) do3 = false;
    else if (!std::strcmp(argv[i], "--3d")) do2 = false;
    else if (!std::strcmp(argv[i], "--grid") && i + 1 < argc) std::sscanf(argv[++i], "%dx%d", &g_only_nx, &g_only_ny);
    else if (!std::strcmp(argv[i], "--solver") && i + 1 < argc) g_only_solver = argv[++i];
    else if (!std::strcmp(argv[i], "--repeat") && i + 1 < argc) g_repeat = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--profile")) g_profile = true;
    else if (!std::strcmp(argv[i], "--mg-degree") && i + 1 < argc) g_mg_degree = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--mg-ratio") && i + 1 < argc) g_mg_ratio = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--mg-coarse") && i + 1 < argc) g_mg_coarse = std::atof(argv[++i]);
    else if (!std::strcmp(argv[i], "--history")) g_history = true;
    else if ((!std::strcmp(argv[i], "--top88") || !std::strcmp(argv[i], "--top3d"))) {
      const bool three_d = argv[i][5] == '3';
      const int n = 6;  // top88: nelx nely volfrac penal rmin ft; top3d: nelx nely nelz volfrac penal rmin
      if (i + n > argc - 1) {
        std::fprintf(stderr, "bench_topopt: %s needs %d numbers\n", argv[i], n);
        return 2;
      }
      peer_3d = three_d;
      for (int t = 1; t <= n; ++t) peer_args.push_back(std::atof(argv[i + t]));
      i += n;
    }
  }
  if (!peer_args.empty()) {
    try {
      return run_peer_case(peer_3d, peer_args, std::max(1, g_repeat));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_topopt: %s\n", e.what());
      return 1;
    }
  }
  try {
    if (do2) run_2d();
    if (do3) run_3d(quick);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_topopt: %s\n", e.what());
    return 1;
  }
  return 0;
}
