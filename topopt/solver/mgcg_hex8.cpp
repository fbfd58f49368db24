// The hex8 element of the multigrid-CG solver (MgcgSolver<3>, method in mgcg.hpp, the solver
// itself in mg/multigrid.hpp): grid layout, fine operator and its diagonal, the 27-point coarse
// stencil product, the nodal 3x3 block inverse, the Chebyshev steps (kernels in
// mg/hex8_kernels.cpp).
//
// Layout: a column of nodes (fixed x, z) holds round_up(nely + 1, 8) batch slots plus two that
// stay 0 ("j = njp" of this column, which the zero-modulus padding elements of the fine level may
// touch, and "j = -1" of the next), so stencil neighbours off the ends of a column read 0. The
// fine operator is applied element by element (scatter form), one column of elements at a time,
// the columns split into slabs that no two threads write at once.
#include "topopt/solver/mgcg_hex8.hpp"

#include "topopt/solver/mg/hex8_kernels.hpp"
#include "topopt/solver/mg/multigrid.hpp"

namespace blue::topopt {
namespace mg {

template <>
struct Element<3> {
  // top3d local node l (0..7) of internal local node q = dj + 2 di + 4 dk, where (dj, di, dk)
  // are offsets along (row, x, z) from the element's (row r, column i, layer k) node. top3d
  // l = 0 is (r+1, i, k), 1 = (r+1, i+1, k), 2 = (r, i+1, k), 3 = (r, i, k), 4..7 = same at k+1.
  static constexpr int kPerm[8] = {3, 0, 2, 1, 7, 4, 6, 5};
  static constexpr SerialBelow kSerialBelow{/*entries=*/32768, /*slots=*/32768, /*nodes=*/4096};
  static constexpr bool kParallelGalerkin = true, kCoarseWithinFineWork = true;
  // Solutions recycled into the warm start on one-thread grids (MgcgOptions::recycle, auto).
  static constexpr int kAutoRecycle = 3;
  // Set-ups that may reuse the coarse operators on those grids (MgcgOptions::coarse_reuse, auto).
  static constexpr int kAutoCoarseReuse = 8;
  // Coarse stencils keep the 14 slots s <= 13 (the centre and the 13 before it) and read the
  // other 13 as mirrors: 126 of 243 entries per node, the same numbers (multigrid.hpp, coff).
  static constexpr bool kHalfStencil = true;
  // Coarse stencils in column blocks (multigrid.hpp, StencilLayout).
  static constexpr bool kColumnStencil = true;
  static bool fine_assembled(const MgcgOptions&) { return false; }
  static constexpr const int* kFlipAxis = kHex8FlipAxis;  // reflections of the fine operator

  static Grid<3> make_grid(const Coords<3>& ne) {
    Grid<3> g;
    g.ne = ne;
    for (int a = 0; a < 3; ++a) g.nn[a] = ne[a] + 1;
    const Index njp = round_up(g.nn[0], kBatch), nejp = round_up(ne[0], kBatch);
    const Index L = njp + 2, sk = L * g.nn[1];
    g.stride = {1, L, sk};
    g.margin = round_up(sk + L + 1 + kBatch, Index(kBatch));
    g.N = round_up(2 * g.margin + sk * g.nn[2], Index(kBatch));
    // The vector kernels sweep the node columns only (the margins hold 0 and are never written):
    // top3d's 30 x 10 x 2 has 1674 such slots of N = 2858.
    g.begin = g.margin;
    g.end = round_up(g.margin + sk * g.nn[2], Index(kBatch));
    g.node_batches = int(njp / kBatch);
    g.estride = {1, nejp, nejp * ne[1]};
    g.eslots = nejp * ne[1] * ne[2];
    return g;
  }

  // f(e, n) for every column (i, k) of fine elements in the thread's slab: e = index of its first
  // element modulus, n = node index of its first element's local node 0.
  template <class MG, typename F>
  static void fine_columns(const MG& m, F&& f) {
    const Grid<3>& g = m.lev[0].g;
    run_slabs<3>(m.fine_plan, g.ne, [&](const Coords<3>& lo, const Coords<3>& hi) {
      for (int k = lo[2]; k < hi[2]; ++k)
        for (int i = lo[1]; i < hi[1]; ++i) f(g.element({0, i, k}), g.node({0, i, k}));
    });
  }

  template <class MG>
  static void apply_fine(const MG& m, const double* x, double* y) {
    const Grid<3>& g = m.lev[0].g;
    const int nb = int(g.estride[1] / kBatch), tail = g.ne[0] - (nb - 1) * kBatch;
    auto column = [&](Index e, Index n) {
      if (!m.KEsym.empty())
        hex8_apply_column_sym(m.KEsym.data(), m.Ep.data() + e, x, y, g.N, nb, m.lev[0].off.data(), n, tail);
      else hex8_apply_column(m.KE.data(), m.Ep.data() + e, x, y, g.N, nb, m.lev[0].off.data(), n);
    };
    if (tl_team && m.fine_plan.threads > 1) {  // one team: zeroing and fixed dofs inside the slabs
      m.fine_team_apply(y, [&](const Coords<3>& lo, const Coords<3>& hi) {
        for (int k = lo[2]; k < hi[2]; ++k)
          for (int i = lo[1]; i < hi[1]; ++i) column(g.element({0, i, k}), g.node({0, i, k}));
      });
      return;
    }
    // The node columns only: the margins are 0 in every vector and never written (1674 of
    // top3d 30 x 10 x 2's N = 2858 slots per component).
    m.ranges(0, [&](Index lo, Index hi) {
      for (int d = 0; d < 3; ++d) std::fill(y + d * g.N + lo, y + d * g.N + hi, 0.0);
    });
    fine_columns(m, column);
    team_serial([&]() {
      for (Index idx : m.fixed) y[idx] = 0.0;
    });
  }

  template <class MG>
  static void fine_diagonal(MG& m) {
    const Grid<3>& g = m.lev[0].g;
    const int nb = int(g.estride[1] / kBatch);
    double* B = m.lev[0].dinv.data();
    m.for_entries(6 * g.N, [&](Index n) { B[n] = 0.0; });
    fine_columns(m, [&](Index e, Index n) {
      hex8_block_diag_column(m.KEblock.data(), m.Ep.data() + e, B, g.N, nb, m.lev[0].off.data(), n);
    });
  }

  template <class MG>
  static void stencil_column(const MG& m, int l, const double* x, double* y, const Coords<3>& c) {
    const auto& L = m.lev[l];
    const Grid<3>& g = L.g;
    const Index n = g.node(c), cb = L.sl.index(0, n);
    if (!L.Af.empty())
      stencil_apply_column<float>(L.Af.data(), x, y, g.N, g.node_batches, L.soff.data(), L.coff.data(), n, cb);
    else
      stencil_apply_column<double>(L.Ad.data(), x, y, g.N, g.node_batches, L.soff.data(), L.coff.data(), n, cb);
  }
  template <class MG>
  static void apply_stencil(const MG& m, int l, const double* x, double* y) {
    m.for_columns(m.lev[l].g, [&](Index, const Coords<3>& c) { stencil_column(m, l, x, y, c); });
  }
  // y = A x on the node columns [c0, c1) of level l only (a team thread's share, multigrid.hpp).
  template <class MG>
  static void apply_stencil_columns(const MG& m, int l, const double* x, double* y, Index c0, Index c1) {
    const Grid<3>& g = m.lev[l].g;
    for (Index col = c0; col < c1; ++col) stencil_column(m, l, x, y, column_coords<3>(col, g.nn));
  }

  // Inverts the nodal 3x3 block (entries 00 11 22 01 12 02 at B[t*N + n]) in place, on the free
  // components only (mask m); fixed components get zero rows and columns. With scalar = true
  // only the diagonal is kept (point Jacobi).
  static void invert_block(double* B, Index N, Index n, const double* m, bool scalar) {
    double a[3][3];
    a[0][0] = B[n]; a[1][1] = B[N + n]; a[2][2] = B[2 * N + n];
    a[0][1] = a[1][0] = scalar ? 0.0 : B[3 * N + n];
    a[1][2] = a[2][1] = scalar ? 0.0 : B[4 * N + n];
    a[0][2] = a[2][0] = scalar ? 0.0 : B[5 * N + n];
    for (int r = 0; r < 3; ++r)
      if (m[r] == 0.0 || !(a[r][r] > 0))
        for (int c = 0; c < 3; ++c) a[r][c] = a[c][r] = (r == c) ? 1.0 : 0.0;
    const double c00 = a[1][1] * a[2][2] - a[1][2] * a[2][1];
    const double c01 = a[0][2] * a[2][1] - a[0][1] * a[2][2];
    const double c02 = a[0][1] * a[1][2] - a[0][2] * a[1][1];
    const double c11 = a[0][0] * a[2][2] - a[0][2] * a[2][0];
    const double c12 = a[0][2] * a[1][0] - a[0][0] * a[1][2];
    const double c22 = a[0][0] * a[1][1] - a[0][1] * a[1][0];
    const double det = a[0][0] * c00 + a[0][1] * c01 + a[0][2] * c02;
    double inv[6] = {c00 / det, c11 / det, c22 / det, c01 / det, c12 / det, c02 / det};
    if (!(det > 0) || !std::isfinite(det)) {  // not positive definite: fall back to point Jacobi
      for (int t = 0; t < 3; ++t) inv[t] = a[t][t] > 0 ? 1.0 / a[t][t] : 0.0;
      inv[3] = inv[4] = inv[5] = 0.0;
    }
    constexpr BlockEntries<3> e{};
    for (int t = 0; t < 6; ++t) B[t * N + n] = inv[t] * m[e.row[t]] * m[e.col[t]];
  }

  // z = B r at node n (B: 6 x N symmetric blocks).
  static void block_mul(const double* B, Index N, Index n, const double* r, double* z) {
    const double b00 = B[n], b11 = B[N + n], b22 = B[2 * N + n];
    const double b01 = B[3 * N + n], b12 = B[4 * N + n], b02 = B[5 * N + n];
    const double r0 = r[n], r1 = r[N + n], r2 = r[2 * N + n];
    z[n] = b00 * r0 + b01 * r1 + b02 * r2;
    z[N + n] = b01 * r0 + b11 * r1 + b12 * r2;
    z[2 * N + n] = b02 * r0 + b12 * r1 + b22 * r2;
  }

  static void cheb_first(const double* B, const double* b, double* res, double* d, double* x, Index N, Index lo,
                         Index hi, double theta, bool x_zero) {
    hex8_cheb_first(B, b, res, d, x, N, lo, hi, theta, x_zero);
  }
  static void cheb_step(const double* B, const double* t, double* res, double* d, double* x, Index N, Index lo,
                        Index hi, double c1, double c2) {
    hex8_cheb_step(B, t, res, d, x, N, lo, hi, c1, c2);
  }
  static void cheb_step_to(const double* B, double* t, double* res, const double* d, double* x, Index N, Index lo,
                           Index hi, double c1, double c2) {
    hex8_cheb_step_to(B, t, res, d, x, N, lo, hi, c1, c2);
  }
  // Fused smoother steps (multigrid.hpp, smooth()).
  static constexpr bool kFusedChebyshev = true;
  static void cheb_first_d(const double* B, const double* b, double* d, Index N, Index lo, Index hi, double theta) {
    hex8_cheb_first_d(B, b, d, N, lo, hi, theta);
  }
  static void cheb_first_corrected(const double* B, double* res, double* d, double* x, Index N, Index lo, Index hi,
                                   double theta) {
    hex8_cheb_first_corrected(B, res, d, x, N, lo, hi, theta);
  }
  static void cheb_step_from_b(const double* B, const double* t, const double* b, double* res, double* d, double* x,
                               Index N, Index lo, Index hi, double c1, double c2) {
    hex8_cheb_step_from_b(B, t, b, res, d, x, N, lo, hi, c1, c2);
  }
  static void cheb_step_x(const double* B, const double* t, const double* res, const double* d, double* x, Index N,
                          Index lo, Index hi, double c1, double c2) {
    hex8_cheb_step_x(B, t, res, d, x, N, lo, hi, c1, c2);
  }
  static void galerkin(const double* Kc, const double* W, double* K, double* T) { galerkin_accumulate(Kc, W, K, T); }
  static void axpy(double s, const double* M, double* K) { axpy576(s, M, K); }

  // ||f||^2 as a plain (OpenMP-reduced) sum.
  static double norm2(const double* f, Index n, int threads) {
    double s = 0;
#ifdef _OPENMP
#pragma omp parallel for num_threads(threads) schedule(static) reduction(+ : s) if (n > kSerialBelow.entries)
#endif
    for (Index i = 0; i < n; ++i) s += f[i] * f[i];
    (void)threads;
    return s;
  }
};

}  // namespace mg

template class MgcgSolver<3>;

}  // namespace blue::topopt
