#pragma once
/// Multigrid-preconditioned conjugate gradients for plane linear elasticity on a structured grid
/// of square 4-node (Q4) elements, for SIMP topology optimisation in 2D: MgcgSolver<2> (method in
/// mgcg.hpp) with top88's numbering. Solves K(E) u = f, K(E) = sum_e E_e KE, KE for unit Young's
/// modulus (plane-stress thickness included).
///
/// Numbering (exactly top88.m, Andreassen et al., "Efficient topology optimization in MATLAB
/// using 88 lines of code", SMO 43 (2011), and topopt/problem.hpp):
///   - grid: nelx x nely elements, (nelx+1) x (nely+1) nodes; node (i, j) (x = i, y = j from the
///     bottom) is node = i*(nely+1) + (nely - j) (columns of nodes numbered from the top), with
///     dofs 2 node (u_x) and 2 node + 1 (u_y, + = up);
///   - element (i, j) (lower-left node (i, j)) is element = i*nely + (nely - 1 - j);
///   - KE's local node order is top88's: lower-left, lower-right, upper-right, upper-left, dofs
///     (x, y) per node (topopt/fe/q4_stiffness.hpp).
///
/// Internally the node rows (from the top, fastest) are axis 0 and x axis 1; the fine level is
/// matrix-free in gather form (per node, the rows of its two dofs summed over its four elements:
/// 64 multiply-adds per node, SIMD over 8 consecutive nodes of a column; mg/quad4_kernels.hpp).
#include "topopt/solver/mgcg.hpp"

namespace blue::topopt {

/// Geometric multigrid-CG solver of K(E) u = f on a fixed nelx x nely Q4 grid with fixed
/// supports (MgcgSolver<2>); build once, then call solve() every design iteration.
class MgcgQuad4Solver : public MgcgSolver<2> {
 public:
  /// nelx, nely >= 1 elements. KE_unitE: 8x8 symmetric element stiffness for E = 1 in top88's
  /// local dof order [N/m per unit E]. fixed_dof: size 2*(nelx+1)*(nely+1), 1 = dof held at 0.
  /// Throws as MgcgSolver's constructor.
  MgcgQuad4Solver(int nelx, int nely, const Eigen::Matrix<double, 8, 8>& KE_unitE,
                  const std::vector<char>& fixed_dof, const MgcgQuad4Options& options = {})
      : MgcgSolver<2>({nelx, nely}, KE_unitE, fixed_dof, options) {}
  /// MgcgSolver<2>::estimate_memory_bytes of this grid.
  static std::size_t estimate_memory_bytes(int nelx, int nely, const MgcgQuad4Options& options = {}) {
    return MgcgSolver<2>::estimate_memory_bytes({nelx, nely}, options);
  }
};

}  // namespace blue::topopt
