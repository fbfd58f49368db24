// Banded Cholesky (Golub & Van Loan, Matrix Computations, 4th ed., Alg. 4.3.5 "band Cholesky",
// here right-looking in panels of 8 columns): work n*bw^2/2 multiply-adds, storage n*(bw+1).
#include "topopt/solver/mg/band_cholesky.hpp"

#include "core/input_error.hpp"
#include "topopt/solver/mg/simd.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace blue::topopt::mg {

namespace {
constexpr int kPanel = 8;  // columns factorised together (rank-8 trailing updates)
}  // namespace

BandCholesky::BandCholesky(int n, int bw)
    : n_(n), bw_(bw), w_(std::size_t(bw) + 1), a_(std::size_t(n) * w_, 0.0), d0_(n, 0.0),
      tmp_(std::size_t(kPanel) * (std::size_t(bw) + kPanel), 0.0) {}

std::size_t BandCholesky::storage_bytes(int n, int bw) {
  return (std::size_t(n) * (std::size_t(bw) + 1) + std::size_t(n) + kPanel * (std::size_t(bw) + kPanel)) *
         sizeof(double);
}

void BandCholesky::zero() { std::fill(a_.begin(), a_.end(), 0.0); }

namespace {

using simd::v8d;

// Dot product with 16 partial sums, inlined into the per-CPU clones below (a call per entry of
// the factor cost more than the arithmetic at the bandwidths of the coarsest levels).
__attribute__((always_inline)) inline double dot_inline(const double* __restrict a, const double* __restrict b,
                                                        int n) {
  v8d s0 = {0, 0, 0, 0, 0, 0, 0, 0}, s1 = s0;
  int t = 0;
  for (; t + 16 <= n; t += 16) {
    v8d a0, a1, b0, b1;
    BLUE_LD(a0, a + t); BLUE_LD(b0, b + t);
    BLUE_LD(a1, a + t + 8); BLUE_LD(b1, b + t + 8);
    s0 += a0 * b0;
    s1 += a1 * b1;
  }
  if (t + 8 <= n) {
    v8d a0, b0;
    BLUE_LD(a0, a + t); BLUE_LD(b0, b + t);
    s0 += a0 * b0;
    t += 8;
  }
  s0 += s1;
  double r = 0;
  for (; t < n; ++t) r += a[t] * b[t];
  for (int l = 0; l < 8; ++l) r += s0[l];
  return r;
}

// Right-looking band Cholesky of a (n rows of width w = bw + 1, row i holds columns i - bw .. i)
// in panels of kPanel columns: each panel is copied into tmp (column t of the panel holds rows
// k0 .. k0 + kPanel - 1 + bw, contiguous), factorised there column by column, written back,
// and then the rows below it are updated by all its columns at once, row by row over
// contiguous entries (kPanel multiply-adds per load and store of an entry, no reductions).
// A pivot <= 1e-13 x its assembled diagonal d0 is replaced by d0. tmp: kPanel x (bw + kPanel).
BLUE_MG_CLONES
int factorize_band(double* __restrict a, const double* __restrict d0, int n, int bw, std::size_t w,
                   double* __restrict tmp) {
  int replaced = 0;
  const int h = bw + kPanel;  // rows of a panel column in tmp
  auto at = [&](int i, int j) -> double& { return a[std::size_t(i) * w + (j - i + bw)]; };
  double* ct[kPanel];
  for (int t = 0; t < kPanel; ++t) ct[t] = tmp + std::size_t(t) * h;
  for (int k0 = 0; k0 < n; k0 += kPanel) {
    const int kp = std::min(kPanel, n - k0);      // panel columns k0 .. k0 + kp - 1
    const int rows = std::min(n - k0, h);         // panel rows k0 .. k0 + rows - 1
    // (Row by row: the panel's entries of row k0 + r are contiguous in a, the columns of tmp are
    // not; the other order read a column of a at a stride of w doubles, a quarter of the time.)
    for (int r = 0; r < rows; ++r)
      for (int t = 0; t < kPanel; ++t) ct[t][r] = (t < kp && r >= t && r - t <= bw) ? at(k0 + r, k0 + t) : 0.0;
    for (int t = 0; t < kp; ++t) {
      const int k = k0 + t;
      double s = ct[t][t];
      if (!(s > 1e-13 * d0[k])) {
        s = d0[k];
        ++replaced;
      }
      const double l = std::sqrt(s), inv = 1.0 / l;
      ct[t][t] = l;
      const int rend = std::min(rows, t + bw + 1);  // rows of column k inside the band
      for (int r = t + 1; r < rend; ++r) ct[t][r] *= inv;
      for (int u = t + 1; u < kp && u < rend; ++u) {
        const double lu = ct[t][u];
        for (int r = u; r < rend; ++r) ct[u][r] -= ct[t][r] * lu;
      }
    }
    // The same entries as for t: for r in [t, min(rows, t + bw + 1)), row by row (contiguous in a).
    for (int r = 0; r < rows; ++r) {
      double* row = &a[std::size_t(k0 + r) * w + (k0 - (k0 + r) + bw)];  // at(k0 + r, k0 + t) = row[t]
      for (int t = std::max(0, r - bw); t < kp && t <= r; ++t) row[t] = ct[t][r];
    }
    // Trailing rows i in [k1, k0 + rows): a(i, j) -= sum_t l_i,k0+t l_j,k0+t, j in
    // [max(k1, i - bw), i] (l = 0 outside the band, as stored in tmp).
    const int k1 = k0 + kp;
    for (int i = k1; i < k0 + rows; ++i) {
      double l[kPanel];
      for (int t = 0; t < kPanel; ++t) l[t] = ct[t][i - k0];
      const int jlo = std::max(k1, i - bw);
      double* row = &at(i, jlo);
      const int len = i - jlo + 1, off = jlo - k0;
      int t2 = 0;
      for (; t2 + 8 <= len; t2 += 8) {
        v8d acc;
        BLUE_LD(acc, row + t2);
#pragma GCC unroll 8
        for (int t = 0; t < kPanel; ++t) {
          v8d cv;
          BLUE_LD(cv, ct[t] + off + t2);
          acc -= l[t] * cv;
        }
        BLUE_ST(row + t2, acc);
      }
      for (; t2 < len; ++t2) {
        double v = row[t2];
        for (int t = 0; t < kPanel; ++t) v -= l[t] * ct[t][off + t2];
        row[t2] = v;
      }
    }
  }
  return replaced;
}

// L y = b (inv: the reciprocals of L's diagonal), rows in blocks of 4: the four rows' sums over the columns before the block are
// independent dot products, then a 4 x 4 triangular solve; L^T x = y column-oriented over the
// rows of L.
BLUE_MG_CLONES
void solve_band(const double* __restrict a, const double* __restrict inv, double* __restrict x, int n, int bw,
                std::size_t w) {
  int i0 = 0;
  for (; i0 + 4 <= n; i0 += 4) {
    double s[4];
    for (int r = 0; r < 4; ++r) {
      const int i = i0 + r;
      const double* ri = a + std::size_t(i) * w;
      const int k0 = std::max(0, i - bw);
      s[r] = k0 < i0 ? x[i] - dot_inline(ri + (k0 - i + bw), x + k0, i0 - k0) : x[i];
    }
    for (int r = 0; r < 4; ++r) {
      const int i = i0 + r;
      const double* ri = a + std::size_t(i) * w;
      double v = s[r];
      for (int k = std::max(i0, i - bw); k < i; ++k) v -= ri[k - i + bw] * x[k];
      x[i] = v * inv[i];
    }
  }
  for (int i = i0; i < n; ++i) {
    const double* ri = a + std::size_t(i) * w;
    const int k0 = std::max(0, i - bw);
    x[i] = (x[i] - dot_inline(ri + (k0 - i + bw), x + k0, i - k0)) * inv[i];
  }
  // Backward: L^T x = y, column-oriented over the rows of L, in blocks of 4 rows from the
  // bottom: the block's own triangle first, then its rows' updates of the unknowns above it
  // (independent of each other, so they overlap instead of waiting on each division).
  for (int i1 = n; i1 > 0; i1 -= 4) {
    const int b0 = std::max(0, i1 - 4);
    for (int i = i1 - 1; i >= b0; --i) {
      const double* ri = a + std::size_t(i) * w;
      x[i] *= inv[i];
      const double xi = x[i];
      for (int k = std::max(b0, i - bw); k < i; ++k) x[k] -= ri[k - i + bw] * xi;
    }
    // The block's rows' updates of x[k], k < b0, in the order above (row i1 - 1 first) but all
    // of an entry's at once: one load and store of x[k] per block instead of one per row (each
    // row's stores, one entry apart from the next row's loads, stalled those loads). Row i
    // reaches k >= i - bw: the entries all rows reach, [i1 - 1 - bw, b0), in vectors, the few
    // before them entry by entry.
    const int nb = i1 - b0;
    const double* r[4];
    double xv[4];
    for (int q = 0; q < nb; ++q) {
      const int i = i1 - 1 - q;
      r[q] = a + std::size_t(i) * w + (bw - i);  // r[q][k] = L(i, k)
      xv[q] = x[i];
    }
    const int kall = std::max(0, i1 - 1 - bw);
    for (int k = std::max(0, b0 - bw); k < kall; ++k) {
      double v = x[k];
      for (int q = 0; q < nb; ++q)
        if (k >= i1 - 1 - q - bw) v -= r[q][k] * xv[q];
      x[k] = v;
    }
    int k = kall;
    if (nb == 4) {
      for (; k + 8 <= b0; k += 8) {
        v8d v, l0, l1, l2, l3;
        BLUE_LD(v, x + k);
        BLUE_LD(l0, r[0] + k);
        BLUE_LD(l1, r[1] + k);
        BLUE_LD(l2, r[2] + k);
        BLUE_LD(l3, r[3] + k);
        v -= l0 * xv[0];
        v -= l1 * xv[1];
        v -= l2 * xv[2];
        v -= l3 * xv[3];
        BLUE_ST(x + k, v);
      }
    }
    for (; k < b0; ++k) {
      double v = x[k];
      for (int q = 0; q < nb; ++q) v -= r[q][k] * xv[q];
      x[k] = v;
    }
  }
}

}  // namespace

int BandCholesky::factorize() {
  for (int i = 0; i < n_; ++i) {
    d0_[i] = diagonal(i);
    if (!(d0_[i] > 0.0))
      throw blue::ComputationError("mgcg coarsest level: diagonal entry " + std::to_string(i) + " = " +
                                   std::to_string(d0_[i]) +
                                   " is not positive (element stiffness not positive semi-definite?)");
  }
  const int replaced = factorize_band(a_.data(), d0_.data(), n_, bw_, w_, tmp_.data());
  for (int i = 0; i < n_; ++i) d0_[i] = 1.0 / a_[std::size_t(i) * w_ + bw_];  // the solves multiply by these
  return replaced;
}

void BandCholesky::copy_factor_from(const BandCholesky& o) {
  if (o.n_ != n_ || o.bw_ != bw_)
    throw blue::InputError("band Cholesky: copy of a factor of size " + std::to_string(o.n_) + " and bandwidth " +
                           std::to_string(o.bw_) + " into one of " + std::to_string(n_) + " and " + std::to_string(bw_));
  std::copy(o.a_.begin(), o.a_.end(), a_.begin());
  std::copy(o.d0_.begin(), o.d0_.end(), d0_.begin());
}

void BandCholesky::solve(double* x) const { solve_band(a_.data(), d0_.data(), x, n_, bw_, w_); }

#undef BLUE_LD
#undef BLUE_ST

}  // namespace blue::topopt::mg
