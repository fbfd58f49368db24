#include "topopt/solver/linear_solver.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <exception>
#include <functional>
#include <thread>
#include <type_traits>

#include "core/input_error.hpp"
#include "topopt/solver/direct_cholesky.hpp"
#ifdef BLUE_HAVE_MGCG
#include "topopt/solver/mgcg_hex8.hpp"
#include "topopt/solver/mgcg_quad4.hpp"
#endif

namespace blue::topopt {

const char* to_string(SolverKind k) {
  switch (k) {
    case SolverKind::automatic: return "auto";
    case SolverKind::direct: return "direct";
    case SolverKind::mgcg: return "mgcg";
  }
  return "?";
}

namespace {

// Runs f(0) .. f(n - 1) concurrently: f(0) on the calling thread, the others on threads of
// their own. The first exception (in worker order) is rethrown once all have finished.
template <typename F>
void run_workers(int n, F&& f) {
  std::vector<std::exception_ptr> errors(static_cast<std::size_t>(n));
  auto guarded = [&](int w) {
    try {
      f(w);
    } catch (...) {
      errors[static_cast<std::size_t>(w)] = std::current_exception();
    }
  };
  std::vector<std::thread> threads;
  for (int w = 1; w < n; ++w) threads.emplace_back(guarded, w);
  guarded(0);
  for (std::thread& t : threads) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

#ifdef BLUE_HAVE_MGCG
// A multigrid-CG solver (MgcgHex8Solver in 3D, MgcgQuad4Solver in 2D) behind the LinearSolver
// interface: one CG solve per load case, each warm-started from U.
//
// The operators depend on the moduli only, so a worker builds them once per call
// (set_moduli) and solves all its load cases on them. On a grid small enough that the solver
// runs on one thread, several load cases are spread over up to `max_workers` workers, each a
// solver of its own (own operators and work vectors) on its own thread: worker w solves the
// cases l = w, w + W, ... Each case's CG is the same arithmetic whichever worker runs it, so U
// does not depend on the number of workers, bit for bit.
//
// Which is faster depends on the machine's load: W workers run the cases side by side but each
// builds the operators, one worker builds them once but runs the cases in turn; with the other
// cores busy, W workers only add set-ups. Since the count does not change the result, it is
// chosen by measured cost: the first calls time one worker and W workers (wall seconds per CG
// iteration), later calls use the faster, and every kProbeEvery-th call times the other again.
template <typename Solver>
class MgcgBackend final : public LinearSolver {
 public:
  using Factory = std::function<Solver()>;
  MgcgBackend(Factory make, int max_workers) : make_(std::move(make)), max_workers_(max_workers) {
    workers_.push_back(Worker{make_()});
    if (workers_[0].solver.threads() > 1) max_workers_ = 1;  // the solver already uses the cores
  }
  const char* name() const override { return "mgcg"; }
  void set_rtol(double rtol) override {
    for (Worker& w : workers_) w.solver.set_rtol(rtol);
    rtol_ = rtol;
  }
  LinearSolveStats solve(const Eigen::VectorXd& E, const Eigen::MatrixXd& F, Eigen::MatrixXd& U) override {
    return solve_cases(E, F, U);
  }
  LinearSolveStats solve_sparse(const Eigen::VectorXd& E, const Eigen::SparseMatrix<double>& F,
                                Eigen::MatrixXd& U) override {
    return solve_cases(E, F, U);
  }

 private:
  // One body for dense and sparse loads (a case's load: F.col(l), or column l of the sparse F).
  template <typename Loads>
  LinearSolveStats solve_cases(const Eigen::VectorXd& E, const Loads& F, Eigen::MatrixXd& U) {
    if (U.rows() != F.rows() || U.cols() != F.cols()) U = Eigen::MatrixXd::Zero(F.rows(), F.cols());
    const int cases = static_cast<int>(F.cols());
    const int many = std::max(1, std::min(cases, max_workers_));
    const bool parallel = many > 1 && choose_parallel();
    const int nw = parallel ? many : 1;
    while (static_cast<int>(workers_.size()) < nw) {
      workers_.push_back(Worker{make_()});
      if (rtol_ > 0) workers_.back().solver.set_rtol(rtol_);
    }
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<MgcgStats> per_case(static_cast<std::size_t>(cases));
    // Worker w: operators for E, then its share of the cases.
    auto run = [&](int w) {
      Worker& k = workers_[static_cast<std::size_t>(w)];
      k.solver.set_moduli(E);
      // In place on U's column (warm start in, solution out): distinct columns per worker, so
      // no two threads write the same entry.
      for (int l = w; l < cases; l += nw) {
        if constexpr (std::is_same_v<Loads, Eigen::MatrixXd>)
          per_case[static_cast<std::size_t>(l)] = k.solver.solve_in_place(F.col(l), U.col(l));
        else
          per_case[static_cast<std::size_t>(l)] = k.solver.solve_in_place(F, l, U.col(l));
      }
    };
    run_workers(nw, run);
    // Combined in case order, so the stats do not depend on the schedule either.
    LinearSolveStats st;
    for (const MgcgStats& s : per_case) {
      st.iterations += s.iterations;
      st.relative_residual = std::max(st.relative_residual, s.relative_residual);
      st.converged = st.converged && s.converged;
    }
    if (many > 1) {
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      (parallel ? parallel_cost_ : serial_cost_) = wall / (st.iterations + 1);
    }
    return st;
  }

  struct Worker {
    Solver solver;
  };
  static constexpr long kProbeEvery = 20;
  // Whether this call runs the cases on several workers (see the class comment).
  bool choose_parallel() {
    ++calls_;
    if (serial_cost_ < 0) return false;  // not yet measured
    if (parallel_cost_ < 0) return true;
    const bool parallel_faster = parallel_cost_ < serial_cost_;
    return calls_ % kProbeEvery == 0 ? !parallel_faster : parallel_faster;
  }
  Factory make_;
  int max_workers_ = 1;
  std::vector<Worker> workers_;
  long calls_ = 0;
  double rtol_ = 0;  // set_rtol's tolerance (0: the options')
  double serial_cost_ = -1, parallel_cost_ = -1;  // last wall seconds per CG iteration [s]
};

template <typename Options>
int max_case_workers(const Options& m) {
  // threads = 0: one worker per core; an explicit thread count bounds the workers too.
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return m.threads > 0 ? m.threads : cores;
}

template <typename Options>
Options mgcg_options(const LinearSolverOptions& o) {
  Options m;
  m.rtol = o.rtol;
  m.max_iterations = o.max_iterations;
  m.threads = o.threads;
  if (o.mg_smoother_degree > 0) m.smoother_degree = o.mg_smoother_degree;
  if (o.mg_chebyshev_ratio > 0) m.chebyshev_ratio = o.mg_chebyshev_ratio;
  if (o.mg_coarse_work > 0) m.coarse_work = o.mg_coarse_work;
  return m;
}
#endif

// 2D grids from this many elements solve faster with mgcg than with the direct solver
// (measured with tools/bench/topopt --2d --grid: mgcg was faster from 8x4 up; below 1000
// elements the direct solve takes well under a millisecond and is exact, which finite-difference
// gradient checks and exact mirror symmetry of small test designs rely on).
constexpr std::int64_t kMgcg2dMinElements = 1000;

}  // namespace

SolverKind resolve_solver_kind(const Grid& g, SolverKind requested) {
  if (requested != SolverKind::automatic) return requested;
#ifdef BLUE_HAVE_MGCG
  if (g.is3d() && g.element_count() >= 64) return SolverKind::mgcg;
  if (!g.is3d() && g.element_count() >= kMgcg2dMinElements) return SolverKind::mgcg;
#endif
  (void)g;
  return SolverKind::direct;
}

namespace {
std::atomic<std::uint64_t> g_solvers_built{0};
}  // namespace

std::uint64_t linear_solvers_built() { return g_solvers_built.load(); }

void ReusableSolver::describe(const Grid& g, const Eigen::MatrixXd& element_stiffness,
                              const std::vector<char>& fixed_flags) {
  grid = g;
  KE = element_stiffness;
  fixed.clear();
  for (std::size_t i = 0; i < fixed_flags.size(); ++i)
    if (fixed_flags[i]) fixed.push_back(static_cast<std::int64_t>(i));
}

bool ReusableSolver::solves(const Grid& g, const Eigen::MatrixXd& element_stiffness,
                            const std::vector<char>& fixed_flags) const {
  if (!solver || g.nelx != grid.nelx || g.nely != grid.nely || g.nelz != grid.nelz || g.h != grid.h ||
      g.mirror != grid.mirror || element_stiffness.rows() != KE.rows() || element_stiffness.cols() != KE.cols() ||
      element_stiffness != KE || fixed_flags.size() != static_cast<std::size_t>(g.dof_count()))
    return false;
  std::size_t k = 0;
  for (std::size_t i = 0; i < fixed_flags.size(); ++i) {
    if (!fixed_flags[i]) continue;
    if (k >= fixed.size() || fixed[k] != static_cast<std::int64_t>(i)) return false;
    ++k;
  }
  return k == fixed.size();
}

std::unique_ptr<LinearSolver> make_linear_solver(const Grid& g, const ElementDofs& edof, const Eigen::MatrixXd& KE,
                                                 const std::vector<char>& fixed, const LinearSolverOptions& o) {
  const SolverKind k = resolve_solver_kind(g, o.kind);
  ++g_solvers_built;
  if (k == SolverKind::mgcg) {
#ifdef BLUE_HAVE_MGCG
    if (g.is3d()) {
      const MgcgOptions m = mgcg_options<MgcgOptions>(o);
      const Eigen::Matrix<double, 24, 24> ke(KE);
      return std::make_unique<MgcgBackend<MgcgHex8Solver>>(
          [=] { return MgcgHex8Solver(g.nelx, g.nely, g.nelz, ke, fixed, m); }, max_case_workers(m));
    }
    const MgcgQuad4Options m = mgcg_options<MgcgQuad4Options>(o);
    const Eigen::Matrix<double, 8, 8> ke(KE);
    return std::make_unique<MgcgBackend<MgcgQuad4Solver>>(
        [=] { return MgcgQuad4Solver(g.nelx, g.nely, ke, fixed, m); }, max_case_workers(m));
#else
    throw InputError("--solver mgcg: this build has no multigrid solver (topopt/solver/mgcg_hex8.cpp); use direct");
#endif
  }
  return std::make_unique<DirectCholeskySolver>(g, edof, KE, fixed);
}

std::uint64_t estimate_memory_bytes(const Grid& g, SolverKind kind, int load_cases, double rmin) {
  const double nel = static_cast<double>(g.element_count());
  const double ndof = static_cast<double>(g.dof_count());
  const int d = g.dim();
  const double nde = g.is3d() ? 24 : 8;
  // Element vectors (about 16 of them), dof vectors (F, U, work).
  double bytes = nel * 16 * 8 + ndof * 8 * (2.0 * load_cases + 4);
  (void)rmin;  // the filter is a stencil: no stored matrix
  if (resolve_solver_kind(g, kind) == SolverKind::direct) {
    bytes += nel * nde * 4;  // the element-dof table (mgcg runs compute an element's dofs)
    const double pairs = nde * (nde + 1) / 2;
    const double per_row = g.is3d() ? 41.0 : 10.0;  // lower-triangle entries per row of K
    double nnzL;
    if (g.is3d()) nnzL = 1.2 * std::pow(ndof, 4.0 / 3.0) * d / 3.0;
    else nnzL = 1.4 * ndof * std::log2(std::max(2.0, ndof));
    // slots (int per element pair), K (value + index), triplets at setup (16 B each), L (12 B).
    bytes += nel * pairs * 4 + ndof * per_row * 12 + nel * pairs * 16 * 0.5 + nnzL * 12 * 1.3;
  } else {
#ifdef BLUE_HAVE_MGCG
    if (g.is3d()) bytes += static_cast<double>(MgcgHex8Solver::estimate_memory_bytes(g.nelx, g.nely, g.nelz));
    else bytes += static_cast<double>(MgcgQuad4Solver::estimate_memory_bytes(g.nelx, g.nely));
#else
    bytes += ndof * 8 * 12 + nel * 8 * 4;
#endif
  }
  return static_cast<std::uint64_t>(bytes);
}

std::uint64_t physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES);
  const long page = ::sysconf(_SC_PAGE_SIZE);
  if (pages <= 0 || page <= 0) return 0;
  return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page);
}

}  // namespace blue::topopt
