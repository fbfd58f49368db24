#pragma once
/// Internals of the PETSc backend (topopt/petsc/simp_petsc.hpp): the distributed grid, the
/// elasticity solver and the filter. Only the topopt/petsc/*.cpp files include this header
/// (it includes petsc.h).
#include <petscdmda.h>
#include <petscksp.h>

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "topopt/problem.hpp"
#include "topopt/solver/linear_solver.hpp"

namespace blue::topopt::petsc {

/// PETSc log events of the backend's own stages (shown by -log_view): element assembly of K,
/// element energies and sensitivities, filter products, OC update. Registered once.
struct Events {
  PetscLogEvent assemble = 0, energies = 0, filter = 0, oc = 0;
};
const Events& events();

/// Throws ComputationError naming the call if `code` is a PETSc error.
void check(PetscErrorCode code, const char* what);
#define BLUE_PETSC(call) ::blue::topopt::petsc::check((call), #call)

/// The distributed structured grid: element and node DMDAs with the same process grid.
/// Element (i, j, k) has j counted from the bottom (y up) as in Grid::element(i, j, k); the
/// DMDAs index (x, y, z) = (i, j, k). Rank r owns elements [e0, e0 + em) per axis and nodes
/// [n0, n0 + nm); n0 = e0 and nm = em, except on the last rank of an axis (nm = em + 1).
struct DistributedGrid {
  Grid grid;
  DM elements = nullptr;  ///< dof 1, box stencil of width `filter_reach` (>= 1)
  DM nodes = nullptr;     ///< dof 3, box stencil of width 1
  std::array<PetscInt, 3> e0{}, em{};  ///< owned element box
  std::array<PetscInt, 3> n0{}, nm{};  ///< owned node box
  std::array<PetscInt, 3> g0{}, gm{};  ///< ghosted node box (local vectors of `nodes`)
  std::array<PetscInt, 3> eg0{}, egm{};  ///< ghosted element box (local vectors of `elements`)
  PetscInt filter_reach = 1;

  DistributedGrid(const Grid& g, int filter_reach);
  ~DistributedGrid();
  DistributedGrid(const DistributedGrid&) = delete;
  DistributedGrid& operator=(const DistributedGrid&) = delete;

  std::int64_t local_elements() const { return static_cast<std::int64_t>(em[0]) * em[1] * em[2]; }
  /// Index of owned element (i, j, k) in this rank's part of an element vector.
  std::int64_t local_element(PetscInt i, PetscInt j, PetscInt k) const {
    return ((static_cast<std::int64_t>(k - e0[2]) * em[1]) + (j - e0[1])) * em[0] + (i - e0[0]);
  }
  /// Index of node (i, j, k) (inside the ghosted box) in a ghosted local node vector (times 3
  /// + component for a dof).
  std::int64_t ghosted_node(PetscInt i, PetscInt j, PetscInt k) const {
    return ((static_cast<std::int64_t>(k - g0[2]) * gm[1]) + (j - g0[1])) * gm[0] + (i - g0[0]);
  }
  /// Index of owned node (i, j, k) in this rank's part of a global node vector.
  std::int64_t owned_node(PetscInt i, PetscInt j, PetscInt k) const {
    return ((static_cast<std::int64_t>(k - n0[2]) * nm[1]) + (j - n0[1])) * nm[0] + (i - n0[0]);
  }
};

/// The local dofs (ghosted node-vector indices) of owned element (i, j, k) in KE's order
/// (topopt/fe/hex8_stiffness.hpp: the z = k face counter-clockwise from (i, j), then z = k+1).
std::array<PetscInt, 24> element_local_dofs(const DistributedGrid& d, PetscInt i, PetscInt j, PetscInt k);

/// K(E) u = f on the distributed grid by CG + PCMG (see simp_petsc.hpp).
class ElasticitySolver {
 public:
  /// `fixed`: Problem's fixed_dofs() of the whole grid (blue's dof numbering); `KE` the 24 x 24
  /// unit-modulus element stiffness; `diagonal` the value put on supported dofs' diagonal.
  ElasticitySolver(const DistributedGrid& d, const Eigen::Matrix<double, 24, 24>& KE, const std::vector<char>& fixed,
                   double diagonal, const LinearSolverOptions& options);
  ~ElasticitySolver();
  ElasticitySolver(const ElasticitySolver&) = delete;
  ElasticitySolver& operator=(const ElasticitySolver&) = delete;

  /// Assembles K for the element moduli `E` (a global vector of d.elements) [Pa]: row by row,
  /// each rank its own nodes' rows (the adjacent elements' moduli from the ghost layer), so
  /// no entry goes to another rank.
  void assemble(Vec E);
  /// Solves K u = f (u: warm start in, solution out). Returns CG iterations; sets `residual`
  /// to the last ||f - K u|| / ||f|| and `converged`.
  int solve(Vec f, Vec u, double& residual, bool& converged);
  /// Zeroes the supported dofs of a global node vector.
  void zero_fixed(Vec v) const;
  /// Is local ghosted dof `q` supported?
  bool fixed_local(std::int64_t q) const { return fixed_ghosted_[static_cast<std::size_t>(q)] != 0; }
  int levels() const { return levels_; }

 private:
  const DistributedGrid& d_;
  Eigen::Matrix<double, 24, 24> KE_;
  std::vector<char> fixed_ghosted_;  // per ghosted local dof
  std::vector<PetscInt> owned_fixed_local_;  // ghosted local indices of owned supported dofs
  double diagonal_ = 1.0;
  LinearSolverOptions opt_;
  Mat K_ = nullptr;
  Vec E_local_ = nullptr;  // ghosted element moduli
  KSP ksp_ = nullptr;
  std::vector<DM> coarse_;  // coarse node DMDAs (coarsest first)
  std::vector<Mat> interp_;
  int levels_ = 1;
  double bnorm_ = 0;
  bool first_ = true;
  static PetscErrorCode converged_test(KSP, PetscInt, PetscReal, KSPConvergedReason*, void*);
};

/// top88's neighbourhood filter (topopt/filter/density_filter.hpp) on the element DMDA.
class DistributedFilter {
 public:
  DistributedFilter(const DistributedGrid& d, double rmin);
  ~DistributedFilter();
  DistributedFilter(const DistributedFilter&) = delete;
  DistributedFilter& operator=(const DistributedFilter&) = delete;
  /// out = H x / Hs (global element vectors).
  void apply(Vec x, Vec out);
  /// out = H (g / Hs).
  void apply_transpose(Vec g, Vec out);
  /// out = H (x .* dc) / Hs / max(1e-3, x).
  void sensitivity_filter(Vec x, Vec dc, Vec out);

 private:
  void multiply(Vec x, Vec out);  // out = H x
  const DistributedGrid& d_;
  std::vector<int> di_, dj_, dk_;
  std::vector<double> w_;
  Vec Hs_ = nullptr, local_ = nullptr, work_ = nullptr;
};

}  // namespace blue::topopt::petsc
