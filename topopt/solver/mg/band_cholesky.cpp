// Banded Cholesky, row-oriented (Golub & Van Loan, Matrix Computations, 4th ed., Alg. 4.3.5
// "band Cholesky"): work n*bw^2/2 multiply-adds, storage n*(bw+1).
#include "topopt/solver/mg/band_cholesky.hpp"

#include "core/input_error.hpp"
#include "topopt/solver/mg/simd.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace blue::topopt::mg {

BandCholesky::BandCholesky(int n, int bw)
    : n_(n), bw_(bw), w_(std::size_t(bw) + 1), a_(std::size_t(n) * w_, 0.0), d0_(n, 0.0) {}

std::size_t BandCholesky::storage_bytes(int n, int bw) {
  return (std::size_t(n) * (std::size_t(bw) + 1) + std::size_t(n)) * sizeof(double);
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

// Row-oriented band Cholesky of a (n rows of width w = bw + 1); d0: assembled diagonal.
BLUE_MG_CLONES
int factorize_band(double* __restrict a, const double* __restrict d0, int n, int bw, std::size_t w) {
  int replaced = 0;
  for (int i = 0; i < n; ++i) {
    double* ri = a + std::size_t(i) * w;  // ri[p] = A(i, i - bw + p)
    const int c0 = std::max(0, i - bw);
    for (int c = c0; c <= i; ++c) {
      const double* rc = a + std::size_t(c) * w;
      // s = A(i, c) - sum_{k = c0}^{c-1} L(i, k) L(c, k)   (c - bw <= i - bw <= c0)
      double s = ri[c - i + bw] - dot_inline(ri + (c0 - i + bw), rc + (c0 - c + bw), c - c0);
      if (c < i) {
        ri[c - i + bw] = s / rc[bw];
      } else {
        const double d = d0[i];
        if (!(s > 1e-13 * d)) {
          s = d;
          ++replaced;
        }
        ri[bw] = std::sqrt(s);
      }
    }
  }
  return replaced;
}

BLUE_MG_CLONES
void solve_band(const double* __restrict a, double* __restrict x, int n, int bw, std::size_t w) {
  // Forward: L y = b.
  for (int i = 0; i < n; ++i) {
    const double* ri = a + std::size_t(i) * w;
    const int k0 = std::max(0, i - bw);
    x[i] = (x[i] - dot_inline(ri + (k0 - i + bw), x + k0, i - k0)) / ri[bw];
  }
  // Backward: L^T x = y, column-oriented over the rows of L.
  for (int i = n - 1; i >= 0; --i) {
    const double* ri = a + std::size_t(i) * w;
    x[i] /= ri[bw];
    const double xi = x[i];
    const int k0 = std::max(0, i - bw);
    double* xk = x + k0;
    const double* rk = ri + (k0 - i + bw);
    const int m = i - k0;
    for (int k = 0; k < m; ++k) xk[k] -= rk[k] * xi;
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
  return factorize_band(a_.data(), d0_.data(), n_, bw_, w_);
}

void BandCholesky::solve(double* x) const { solve_band(a_.data(), x, n_, bw_, w_); }

#undef BLUE_LD
#undef BLUE_ST

}  // namespace blue::topopt::mg
