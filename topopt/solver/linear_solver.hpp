#pragma once
/// The one thing the optimizer asks of a linear solver: given the Young's modulus of every
/// element, solve K(E) U = F for every load case. Which backend runs (a direct sparse Cholesky
/// here, geometric-multigrid CG in 2D and 3D, a distributed one later) is chosen once, by
/// `make_linear_solver`; topopt/simp.cpp never knows which.
///
/// The stiffness is K(E) = sum_e E_e KE (KE the unit-modulus element stiffness of
/// unit_element_stiffness), with the supported dofs eliminated (their displacement is 0).
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "topopt/fe/assembly.hpp"
#include "topopt/problem.hpp"

namespace blue::topopt {

/// Which backend `make_linear_solver` builds.
enum class SolverKind {
  automatic,  ///< when the multigrid solver is built: mgcg in 3D from 64 elements and in 2D from
              ///< 1000 elements (mgcg was faster at every size measured on mbb; below 1000 the
              ///< direct solve is sub-millisecond and exact), else direct
  direct,     ///< sparse Cholesky (CHOLMOD or Eigen SimplicialLLT, symbolic analysis once): the reference
  mgcg,       ///< CG preconditioned by geometric multigrid: topopt/solver/mgcg_hex8.hpp (3D) and
              ///< topopt/solver/mgcg_quad4.hpp (2D); stops at LinearSolverOptions::rtol
};

/// "direct" / "mgcg" / "auto".
const char* to_string(SolverKind kind);

/// Settings of the iterative backends (ignored by the direct one).
struct LinearSolverOptions {
  SolverKind kind = SolverKind::automatic;
  double rtol = 1e-8;        ///< relative residual |f - K u| / |f| to stop CG at [-]
  /// Loose tolerance for the optimizer's early design iterations (OC loop only; 0 = every solve
  /// at rtol): SIMP's update needs the sensitivities only approximately far from the optimum
  /// (Amir, Stolpe & Sigmund, "Efficient use of iterative solvers in nested topology
  /// optimization", SMO 42 (2010)); the last iteration allowed, every iteration once the change
  /// has come within 10 tolx, and the iteration the loop stops on are solved at rtol (simp.hpp).
  double rtol_early = 0;
  int max_iterations = 500;  ///< CG iteration cap per solve [-]
  int threads = 0;           ///< 0: all cores (mgcg: one thread for grids under 20000 elements)
  // Multigrid tuning for benchmarks (0 = the solver's default, see MgcgOptions).
  int mg_smoother_degree = 0;     ///< Chebyshev degree, 1..8
  double mg_chebyshev_ratio = 0;  ///< smoothing interval ratio, > 1
  double mg_coarse_work = 0;      ///< coarsest banded work bound (dofs x bandwidth^2)
};

/// What one call of solve() did.
struct LinearSolveStats {
  int iterations = 0;              ///< CG iterations, summed over load cases (0 for direct)
  double relative_residual = 0.0;  ///< largest over the load cases [-]
  bool converged = true;           ///< false if an iterative solve hit its iteration cap
};

/// A solver for K(E) U = F on one grid with one set of supports.
class LinearSolver {
 public:
  virtual ~LinearSolver() = default;
  /// "direct" or "mgcg".
  virtual const char* name() const = 0;
  /// `E_element` (element_count) [Pa], > 0; `F` (dof_count x load cases) [N]; `U` same size
  /// [m], in: warm start (iterative backends), out: the solution with 0 on supported dofs.
  /// Throws ComputationError if the factorization fails (K not positive definite).
  virtual LinearSolveStats solve(const Eigen::VectorXd& E_element, const Eigen::MatrixXd& F,
                                 Eigen::MatrixXd& U) = 0;
  /// The same with the loads as a sparse matrix (dof_count x load cases): the multigrid backend
  /// reads its entries directly (no dense load matrix; issue 28: 0.4 GB per case at 16M
  /// elements), bit for bit the dense call; the default solves on a dense copy.
  virtual LinearSolveStats solve_sparse(const Eigen::VectorXd& E_element, const Eigen::SparseMatrix<double>& F,
                                        Eigen::MatrixXd& U) {
    const Eigen::MatrixXd dense(F);
    return solve(E_element, dense, U);
  }
  /// Sets the stopping tolerance of later solves (iterative backends; the direct one is exact
  /// and ignores it).
  virtual void set_rtol(double /*rtol*/) {}
};

/// Builds the backend named in `options` (automatic: see SolverKind). `KE` is the unit-modulus
/// element stiffness, `fixed` the per-dof support flags (fixed_dofs()). Throws InputError for
/// mgcg when the multigrid backend is not built.
std::unique_ptr<LinearSolver> make_linear_solver(const Grid& grid, const ElementDofs& edof,
                                                 const Eigen::MatrixXd& KE, const std::vector<char>& fixed,
                                                 const LinearSolverOptions& options);

/// How many solvers make_linear_solver has built in this process (all threads): lets a test
/// show that a follow-up analysis reused a solver instead of building another.
std::uint64_t linear_solvers_built();

/// A solver kept past the run that built it (run_simp's `keep`), with what it was built for and
/// the last displacements: the stress analysis of the optimized design solves on it, warm-started
/// from U, instead of building a second solver (issue 28: at 400 x 200 x 200 elements a second
/// multigrid hierarchy is about 6 GB and a minute of set-up). The operators are rebuilt for the
/// moduli of each solve, so only the grid, the element stiffness and the supports must match.
struct ReusableSolver {
  std::unique_ptr<LinearSolver> solver;  ///< empty: nothing kept
  Grid grid;                             ///< the grid it solves on
  Eigen::MatrixXd KE;                    ///< its unit-modulus element stiffness
  std::vector<std::int64_t> fixed;       ///< its supported dofs (ascending)
  Eigen::MatrixXd U;                     ///< the last solution (dof_count x load cases) [m]: the warm start
  /// Fills grid, KE and fixed (the list of the flagged entries of `fixed_flags`).
  void describe(const Grid& g, const Eigen::MatrixXd& element_stiffness, const std::vector<char>& fixed_flags);
  /// Whether `solver` solves the system of this grid, element stiffness and supports.
  bool solves(const Grid& g, const Eigen::MatrixXd& element_stiffness, const std::vector<char>& fixed_flags) const;
};

/// The backend `automatic` resolves to for this grid.
SolverKind resolve_solver_kind(const Grid& grid, SolverKind requested);

/// Estimate of the peak memory [bytes] of an optimization on `grid` with `load_cases` load
/// cases and the given backend (vectors, element tables, filter, and the factor or multigrid
/// hierarchy). The factor estimate for the direct solver is nnz(L) ~ 1.4 n log2(n) (2D, AMD
/// on a grid) and ~ 1.2 n^(4/3) * dofs-per-node (3D), calibrated on this code's runs.
std::uint64_t estimate_memory_bytes(const Grid& grid, SolverKind kind, int load_cases, double rmin_elements);

/// Physical memory of this machine [bytes] (sysconf), 0 when unknown.
std::uint64_t physical_memory_bytes();

}  // namespace blue::topopt
