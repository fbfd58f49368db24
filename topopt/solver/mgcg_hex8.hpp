#pragma once
/// Multigrid-preconditioned conjugate gradients for linear elasticity on a structured grid of
/// unit 8-node hexahedra (SIMP topology optimisation in 3D): MgcgSolver<3> (method in mgcg.hpp)
/// with top3d's numbering. Solves K(E) u = f, K(E) = sum_e E_e KE, KE for unit Young's modulus.
///
/// Numbering (exactly top3d.m, Liu & Tovar, "An efficient 3D topology optimization code
/// written in Matlab", SMO 50 (2014), whose edofMat construction this reproduces):
///   - grid: nelx x nely x nelz elements, (nelx+1) x (nely+1) x (nelz+1) nodes. In top3d the
///     "row" index runs down the y axis: row r = 0 is the top (y = nely), row r = nely the
///     bottom (y = 0); x = column index, z = layer index.
///   - node id (0-based) of the node at column i (x = i), row r, layer k:
///       node = k*(nelx+1)*(nely+1) + i*(nely+1) + r        (rows fastest, then x, then z)
///     i.e. top3d's 1-based id il*(nely+1) + (nely+1-jl) + kl*(nelx+1)*(nely+1) with jl = y.
///   - dofs of node n: 3n + 0 (u_x), 3n + 1 (u_y, positive = +y = up), 3n + 2 (u_z).
///   - element id (0-based) of the element in column i, row r (between node rows r, r+1),
///     layer k:  e = k*nelx*nely + i*nely + r           (the element-density order of top3d's
///     xPhys(:), rows fastest).
///   - the element's 8 local nodes, in KE's order (top3d's edofMat columns 3l..3l+2), with
///     n0 = node(i, r, k), ny1 = nely+1, nxy = (nelx+1)*(nely+1):
///       l = 0: n0 + 1          (x = i,   y low,  z = k)      l = 4..7: l - 4 plus nxy
///       l = 1: n0 + 1 + ny1    (x = i+1, y low,  z = k)                (z = k+1)
///       l = 2: n0 + ny1        (x = i+1, y high, z = k)
///       l = 3: n0              (x = i,   y high, z = k)
///     which is the usual counter-clockwise hex8 order (-1,-1,-1), (1,-1,-1), (1,1,-1),
///     (-1,1,-1), then z = +1, and the node order of top3d's lk_H8.
///
/// Internally the node rows (top3d's row index, fastest) are axis 0, x axis 1 and z axis 2; the
/// element kernels are in mg/hex8_kernels.hpp.
#include "topopt/solver/mgcg.hpp"

namespace blue::topopt {

/// Geometric multigrid-CG solver of K(E) u = f on a fixed nelx x nely x nelz hex8 grid with fixed
/// supports (MgcgSolver<3>); build once, then call solve() every design iteration.
class MgcgHex8Solver : public MgcgSolver<3> {
 public:
  /// nelx, nely, nelz >= 1 elements. KE_unitE: 24x24 symmetric element stiffness for E = 1 in
  /// top3d's local dof order (see the file comment) [N/m per unit E]. fixed_dof: size
  /// 3*(nelx+1)*(nely+1)*(nelz+1), 1 = dof held at 0 (top3d dof numbering). Throws as
  /// MgcgSolver's constructor.
  MgcgHex8Solver(int nelx, int nely, int nelz, const Eigen::Matrix<double, 24, 24>& KE_unitE,
                 const std::vector<char>& fixed_dof, const MgcgOptions& options = {})
      : MgcgSolver<3>({nelx, nely, nelz}, KE_unitE, fixed_dof, options) {}
  /// MgcgSolver<3>::estimate_memory_bytes of this grid.
  static std::size_t estimate_memory_bytes(int nelx, int nely, int nelz, const MgcgOptions& options = {}) {
    return MgcgSolver<3>::estimate_memory_bytes({nelx, nely, nelz}, options);
  }
};

}  // namespace blue::topopt
