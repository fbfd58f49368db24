#pragma once
/// Multigrid-preconditioned conjugate gradients for linear elasticity on a structured grid of
/// unit elements, in 2D (4-node quadrilaterals, MgcgQuad4Solver in mgcg_quad4.hpp) and 3D (8-node
/// hexahedra, MgcgHex8Solver in mgcg_hex8.hpp): one implementation, MgcgSolver<Dim>, whose
/// element-specific kernels are the only code written per dimension (topopt/solver/mg/). Solves
/// K(E) u = f where K(E) = sum_e E_e KE with one element stiffness KE for unit Young's modulus.
///
/// Method (Tatebe 1993 for MG-preconditioned CG; Amir, Aage & Lazarov, "On multigrid-CG for
/// efficient topology optimization", SMO 49 (2014) for its use with SIMP):
///   - CG on the free dofs (fixed dofs held at 0), preconditioned by one symmetric V-cycle.
///   - levels: the grid is coarsened by 2 along every axis that has >= 3 elements (an odd count
///     n becomes ceil(n/2): the coarse grid overhangs by half a coarse element, and Galerkin
///     projection makes that exact); an axis of 1 or 2 elements is not coarsened (a coarse grid
///     one element thick locks in bending).
///   - prolongation P: bi/trilinear interpolation, zero onto fixed dofs; coarse operators are
///     Galerkin, A_{l+1} = P^T A_l P, computed element by element (exact for nested elements) and
///     stored as assembled 3^Dim-point stencils of nodal Dim x Dim blocks (float by default); the
///     fine level is matrix-free. Galerkin coarse operators keep the SIMP contrast (Emin = 1e-9
///     E0 next to E0) that re-discretised coarse grids would average away.
///   - smoother: Chebyshev polynomial of degree `smoother_degree` in D^-1 A (D = the nodal
///     diagonal blocks of A, or diag A) on [hi / chebyshev_ratio, hi]; on the fine level hi is
///     the element bound max_e lambda_max(D_e^-1 KE) (3.16 for hex8, nu = 0.3, block D), valid for
///     any moduli; on coarse levels hi = 1.1 x a 10-step Lanczos estimate made every solve. The
///     same polynomial pre and post, so the V-cycle is a symmetric positive definite
///     preconditioner.
///   - coarsest level: banded Cholesky of the assembled Galerkin matrix (mg/band_cholesky.hpp).
///   - parallel with OpenMP, SIMD kernels chosen for the running CPU at load time.
/// All storage is allocated by the constructor; solve() allocates nothing.
#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <array>
#include <cstddef>
#include <memory>
#include <type_traits>
#include <vector>

namespace blue::topopt {

/// Options of the multigrid-CG solvers. Ranges are checked by the constructor (InputError).
struct MgcgOptions {
  double rtol = 1e-8;        ///< stop when ||f - K u||_2 <= rtol ||f||_2 over free dofs [-], (0, 1)
  int max_iterations = 500;  ///< CG iteration limit, >= 1
  int levels = 0;            ///< grid levels incl. the fine one; 0 = auto, else >= 1 (clamped to
                             ///< what the grid allows; 1 = direct banded solve of the fine grid)
  int threads = 0;           ///< OpenMP threads; 0 = all cores, except one for grids under 20000
                             ///< elements. Loops over fewer than 4096 nodes run on one thread. On a
                             ///< machine shared with other busy processes run with
                             ///< OMP_WAIT_POLICY=passive (spinning threads then cost ~20x).
  int smoother_degree = 2;   ///< Chebyshev degree (matrix products per smoothing pass), 1..8
  double chebyshev_ratio = 8.0;   ///< smoothing interval [hi/ratio, hi] [-], > 1
  double coarse_work = 5e7;  ///< auto levels: coarsen until the coarsest level's banded
                             ///< factorisation costs <= this (dofs x bandwidth^2), > 0; in 3D also
                             ///< <= the estimated work of one solve's fine-level products
                             ///< (elements x 576 x 50: ~5 products in each of ~10 CG iterations),
                             ///< so that small grids do not spend their solve in the factorisation
  bool float_coarse_stencils = true;  ///< store coarse operators in float (halves memory and
                                      ///< traffic; preconditioner only, CG stays double)
  bool block_jacobi = true;  ///< smoother preconditioner D = nodal diagonal blocks of A
                             ///< (false: point Jacobi, D = diag A)
  bool fused_smoother = true;  ///< hex8, degree >= 2: the smoother steps that leave out the
                               ///< passes over memory whose results are implied or not read
                               ///< again (the same numbers, bit for bit; false: the plain steps)
  int recycle = -1;          ///< previous solutions kept to improve the warm start, 0..8: the
                             ///< first solve after each set_moduli() starts CG from the best
                             ///< combination (least energy error, a Galerkin projection) of the
                             ///< caller's warm start and the solver's last `recycle` such
                             ///< solutions (not on a one-level grid: a direct solve); -1 =
                             ///< auto: 3 for hex8 grids under 20000 elements, else 0 (the former
                             ///< warm start, bit for bit)
  int coarse_reuse = -1;     ///< set_moduli() calls, 0..1000, that may keep the coarse levels'
                             ///< operators and coarsest factorisation built for an earlier E (the
                             ///< fine level and its smoother always take the new E; CG still
                             ///< solves to rtol), while the first solve after each needs at most
                             ///< one CG iteration more than the first on fresh operators; 0 =
                             ///< rebuild every time; -1 = auto: 8 for hex8 grids under 20000
                             ///< elements, else 0 (the former solves, bit for bit)
};

/// Options of MgcgQuad4Solver: those of MgcgOptions (same meaning and ranges) with the 2D
/// default of coarse_work, plus the fine-level operator form.
struct MgcgQuad4Options : MgcgOptions {
  MgcgQuad4Options() { coarse_work = 2e7; }  // measured on top88 60x20 .. 300x100 (mgcg_quad4.cpp)
  bool fine_matrix_free = true;  ///< false: the fine level is an assembled 9-point stencil too
                                 ///< (rebuilt every solve; same result, for comparison)
};

/// Outcome of one solve.
struct MgcgStats {
  int iterations = 0;            ///< CG iterations (0 if the warm start already satisfied rtol)
  double relative_residual = 0;  ///< true ||f - K u|| / ||f|| at return (free dofs) [-]
  bool converged = false;        ///< relative_residual <= rtol
  int levels = 0;                ///< grid levels used
  double setup_seconds = 0;      ///< Galerkin operators + eigenvalue estimates [s]
  double solve_seconds = 0;      ///< total time of solve() [s]
  int coarse_pivots_replaced = 0;  ///< coarsest Cholesky pivots lost to rounding (normally 0)
  bool coarse_reused = false;      ///< the coarse operators were built for an earlier
                                   ///< set_moduli() (MgcgOptions::coarse_reuse)
};

/// Geometric multigrid-CG solver of K(E) u = f on a fixed grid of Dim = 2 (Q4) or 3 (hex8) unit
/// elements with fixed supports; build once, then call solve() every design iteration with new
/// element moduli. Node, dof and element numbering: top88's (2D, mgcg_quad4.hpp) and top3d's (3D,
/// mgcg_hex8.hpp). Use it through MgcgQuad4Solver / MgcgHex8Solver.
template <int Dim>
class MgcgSolver {
 public:
  static_assert(Dim == 2 || Dim == 3, "MgcgSolver: 2D (Q4) or 3D (hex8)");
  /// Element dofs: 8 (Q4), 24 (hex8).
  static constexpr int kElementDofs = Dim * (1 << Dim);
  using Options = std::conditional_t<Dim == 2, MgcgQuad4Options, MgcgOptions>;
  using ElementMatrix = Eigen::Matrix<double, kElementDofs, kElementDofs>;

  /// nel: elements per axis (nelx, nely[, nelz]), each >= 1. KE_unitE: symmetric element
  /// stiffness for E = 1 in top88's / top3d's local dof order [N/m per unit E]. fixed_dof: size
  /// Dim*(nelx+1)*(nely+1)[*(nelz+1)], 1 = dof held at 0. Throws InputError for bad sizes or
  /// options, and if estimate_memory_bytes() exceeds what the machine has (MemAvailable of
  /// /proc/meminfo, where readable); allocates everything solve() needs.
  MgcgSolver(const std::array<int, Dim>& nel, const ElementMatrix& KE_unitE, const std::vector<char>& fixed_dof,
             const Options& options);
  ~MgcgSolver();
  MgcgSolver(MgcgSolver&&) noexcept;
  MgcgSolver& operator=(MgcgSolver&&) noexcept;
  MgcgSolver(const MgcgSolver&) = delete;
  MgcgSolver& operator=(const MgcgSolver&) = delete;

  /// E_element: Young's modulus per element, top88 / top3d element order, size nelx*nely[*nelz],
  /// each finite and > 0 [Pa, or any unit consistent with KE]. f: load vector, size ndof [N]; its
  /// entries at fixed dofs are ignored. u: warm start in (size ndof, or empty = start from 0),
  /// solution out (size ndof, 0 at fixed dofs) [m]. Throws InputError for bad sizes/values. Not
  /// converging within max_iterations is not an exception: see MgcgStats::converged.
  MgcgStats solve(const Eigen::VectorXd& E_element, const Eigen::VectorXd& f, Eigen::VectorXd& u);

  /// The two halves of the solve above, for several load cases on one stiffness: set_moduli()
  /// builds the operators, smoother bounds and coarsest factorisation for E_element (checked as
  /// above; with MgcgOptions::coarse_reuse the coarse ones may be kept from an earlier E), and
  /// every solve(f, u) after it reuses them. The set-up is deterministic in the sequence of E
  /// and solves, so set_moduli(E) + solve(f, u) gives bit for bit the result of solve(E, f, u).
  void set_moduli(const Eigen::VectorXd& E_element);
  /// set_moduli() by copying: takes the operators, smoother bounds and coarsest factorisation
  /// that `built` made in its last set_moduli() instead of computing them again (issue 28: the
  /// load cases of one design iteration solved side by side on two solvers, one set-up). `built`
  /// must be a solver of the same grid, element stiffness, supports and options; its operators
  /// are only read, so it may solve on another thread meanwhile. Afterwards solve(f, u) is bit
  /// for bit what `built`'s solve(f, u) is (the set-up is deterministic in E). Throws InputError
  /// if `built` has not run set_moduli() or was made for another system.
  void copy_moduli_from(const MgcgSolver& built);
  /// See set_moduli(); throws InputError if it has not run. MgcgStats::setup_seconds is that of
  /// the last set_moduli().
  MgcgStats solve(const Eigen::VectorXd& f, Eigen::VectorXd& u);
  /// The same on caller-owned columns (e.g. of a load and a displacement matrix), without copies:
  /// u must have ndof entries; it is the warm start if all are finite (else ignored) and
  /// receives the solution. Bit for bit solve(f, u) on copies of the two.
  MgcgStats solve_in_place(const Eigen::Ref<const Eigen::VectorXd>& f, Eigen::Ref<Eigen::VectorXd> u);
  /// The same with f as column `column` of a sparse matrix of ndof rows (loads on a few nodes:
  /// no dense load vector anywhere; issue 28, 0.4 GB at 16M elements). Bit for bit the dense
  /// form on F.col(column) made dense.
  MgcgStats solve_in_place(const Eigen::SparseMatrix<double>& F, Eigen::Index column, Eigen::Ref<Eigen::VectorXd> u);

  /// Changes the CG stopping tolerance of later solves (MgcgOptions::rtol, in (0, 1); InputError
  /// otherwise); nothing else of the solver changes.
  void set_rtol(double rtol);

  /// Bytes the constructor allocates for this grid and these options (within a few percent;
  /// the benchmark tools/bench/mgcg compares it with the measured peak). Throws InputError for
  /// bad sizes or options.
  static std::size_t estimate_memory_bytes(const std::array<int, Dim>& nel, const Options& options);

  /// Grid levels this solver uses (fine grid included).
  int levels() const;
  /// Threads the solver runs on.
  int threads() const;
  /// Elements per axis (x, y[, z]) of level l, 0 = fine.
  std::array<int, Dim> level_elements(int l) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

extern template class MgcgSolver<2>;
extern template class MgcgSolver<3>;

}  // namespace blue::topopt
