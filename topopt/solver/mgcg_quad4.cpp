// The Q4 element of the multigrid-CG solver (MgcgSolver<2>, method in mgcg.hpp, the solver
// itself in mg/multigrid.hpp): grid layout, the matrix-free fine operator (gather form) and its
// diagonal, the 9-point coarse stencil product, the nodal 2x2 block inverse, the Chebyshev steps
// (kernels in mg/quad4_kernels.cpp).
//
// Measured on mbb (AMD EPYC, AVX-512, one thread), which fixed the choices below:
//   - fine operator: matrix-free 64 multiply-adds per node beats the assembled double 9-point
//     stencil (36 per node but 288 B of coefficients per node, rebuilt every solve);
//   - coarse_work = 2e7 (coarsest level of a few thousand dofs, factorised once per solve by the
//     panel band Cholesky): top88(150,50,0.5,3,2,2) 23.9 -> 8.3 CG iterations per solve, 2.93 ->
//     1.60 s of CPU for its 391 design iterations (2e5, a few hundred dofs, 4 levels, was the
//     optimum of the former dot-product band Cholesky); 60x20 becomes one banded direct level.
#include "topopt/solver/mgcg_quad4.hpp"

#include "topopt/solver/mg/multigrid.hpp"
#include "topopt/solver/mg/quad4_kernels.hpp"

namespace blue::topopt {
namespace mg {

template <>
struct Element<2> {
  // top88 local node (0 LL, 1 LR, 2 UR, 3 UL) of internal local node q = dj + 2 di, where dj is
  // the offset down the rows (row 0 = top) and di along x from the element's top-left node.
  static constexpr int kPerm[4] = {3, 0, 2, 1};
  // 2D grids are small: the Galerkin operators are built on one thread.
  static constexpr bool kParallelGalerkin = false, kCoarseWithinFineWork = false;
  static constexpr int kAutoRecycle = 0;  // MgcgOptions::recycle auto: off (2D results unchanged)
  static constexpr int kAutoCoarseReuse = 0;  // MgcgOptions::coarse_reuse auto: off (the same)
  static constexpr bool kHalfStencil = false;  // the 9-point stencil is stored whole
  static constexpr bool kFusedChebyshev = false;  // the plain smoother steps (multigrid.hpp, smooth())
  static constexpr bool kColumnStencil = false;  // in whole arrays (its kernels sweep node ranges)
  static constexpr SerialBelow kSerialBelow{/*entries=*/16384, /*slots=*/8192, /*nodes=*/8192};
  static bool fine_assembled(const MgcgQuad4Options& o) { return !o.fine_matrix_free; }
  static constexpr int kFlipAxis[2] = {1, 0};  // reflection of axis a flips component 1 - a

  // One zero slot between node columns; margins of at least L + 2 + 8 slots so that the 9
  // neighbours of every swept slot are inside the arrays. An element's modulus sits at the node
  // index of its internal local node 0.
  static Grid<2> make_grid(const Coords<2>& ne) {
    Grid<2> g;
    g.ne = ne;
    g.nn = {ne[0] + 1, ne[1] + 1};
    const Index L = g.nn[0] + 1;
    g.stride = {1, L};
    g.margin = round_up(L + 2 + kBatch, Index(kBatch));
    g.begin = g.margin;
    g.end = round_up(g.margin + L * g.nn[1], Index(kBatch));
    g.N = g.end + g.margin;
    g.estride = g.stride;
    g.eoffset = g.margin;
    g.eslots = g.N;
    return g;
  }

  template <class MG>
  static void apply_fine(const MG& m, const double* x, double* y) {
    const Grid<2>& g = m.lev[0].g;
    if (!m.KEsym.empty() && m.threads == 1 && g.stride[1] >= kBatch) {  // element form: one sweep
      quad4_apply_sym(m.KEsym.data(), m.Ep.data(), m.lev[0].freemask.data(), x, y, g.N, g.stride[1], g.begin, g.end);
      return;
    }
    m.ranges(0, [&](Index lo, Index hi) {
      quad4_apply(m.KE.data(), m.Ep.data(), m.lev[0].freemask.data(), x, y, g.N, g.stride[1], lo, hi);
    });
  }

  template <class MG>
  static void fine_diagonal(MG& m) {
    const Grid<2>& g = m.lev[0].g;
    double* B = m.lev[0].dinv.data();
    m.ranges(0, [&](Index lo, Index hi) { quad4_block_diag(m.KEblock.data(), m.Ep.data(), B, g.N, g.stride[1], lo, hi); });
  }

  template <class MG>
  static void apply_stencil(const MG& m, int l, const double* x, double* y) {
    const auto& L = m.lev[l];
    const Index N = L.g.N, stride = L.g.stride[1];
    m.ranges(l, [&](Index lo, Index hi) {
      if (!L.Af.empty()) stencil9_apply<float>(L.Af.data(), x, y, N, stride, lo, hi);
      else stencil9_apply<double>(L.Ad.data(), x, y, N, stride, lo, hi);
    });
  }

  // Inverts the nodal 2x2 block (xx, yy, xy at B[t*N + n]) on the free components (mask m); a
  // fixed component gets a zero row and column; scalar = true keeps only the diagonal.
  static void invert_block(double* B, Index N, Index n, const double* m, bool scalar) {
    double a00 = B[n], a11 = B[N + n], a01 = scalar ? 0.0 : B[2 * N + n];
    if (m[0] == 0.0 || !(a00 > 0)) { a00 = 1; a01 = 0; }
    if (m[1] == 0.0 || !(a11 > 0)) { a11 = 1; a01 = 0; }
    const double det = a00 * a11 - a01 * a01;
    double i00 = a11 / det, i11 = a00 / det, i01 = -a01 / det;
    if (!(det > 0) || !std::isfinite(det)) {  // not positive definite: point Jacobi
      i00 = 1 / a00; i11 = 1 / a11; i01 = 0;
    }
    B[n] = i00 * m[0];
    B[N + n] = i11 * m[1];
    B[2 * N + n] = i01 * m[0] * m[1];
  }

  // z = B r at node n (B: xx yy xy).
  static void block_mul(const double* B, Index N, Index n, const double* r, double* z) {
    const double r0 = r[n], r1 = r[N + n];
    z[n] = B[n] * r0 + B[2 * N + n] * r1;
    z[N + n] = B[2 * N + n] * r0 + B[N + n] * r1;
  }

  // The 2D first step scales by 1/theta (a product), the 3D one divides.
  static void cheb_first(const double* B, const double* b, double* res, double* d, double* x, Index N, Index lo,
                         Index hi, double theta, bool x_zero) {
    q4_cheb_first(B, b, res, d, x, N, lo, hi, 1.0 / theta, x_zero);
  }
  static void cheb_step(const double* B, const double* t, double* res, double* d, double* x, Index N, Index lo,
                        Index hi, double c1, double c2) {
    q4_cheb_step(B, t, res, d, x, N, lo, hi, c1, c2);
  }
  static void galerkin(const double* Kc, const double* W, double* K, double* T) {
    galerkin_accumulate_q4(Kc, W, K, T);
  }
  static void axpy(double s, const double* M, double* K) {
    for (int t = 0; t < 64; ++t) K[t] += s * M[t];
  }
  // ||f||^2 by the SIMD dot product (8 partial sums).
  static double norm2(const double* f, Index n, int threads) { return parallel_dot(n, f, f, threads, kSerialBelow.entries); }
};

}  // namespace mg

template class MgcgSolver<2>;

}  // namespace blue::topopt
