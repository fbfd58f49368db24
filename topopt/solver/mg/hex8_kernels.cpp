// Compute kernels of the multigrid-CG hex8 solver. Written with GCC/Clang vector extensions
// (one "v8d" = kBatch doubles) so that the compiler maps a batch onto whatever SIMD width the
// target has; on x86-64 each hot kernel is compiled three times (AVX-512, AVX2+FMA, SSE2) and
// the loader picks the best one for the running CPU (GCC target_clones / ifunc), so the build
// stays portable and needs no -march flag.
#include "topopt/solver/mg/hex8_kernels.hpp"

#include "topopt/solver/mg/common.hpp"
#include "topopt/solver/mg/simd.hpp"

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>
#endif

namespace blue::topopt::mg {
namespace {

using simd::CoefLoad;
using simd::v8d;
static_assert(kBatch == 8, "kernels are written for 8-wide batches");

template <typename Coef>
inline void stencil_column_impl(const Coef* __restrict A, const double* __restrict x,
                                double* __restrict y, std::ptrdiff_t N, int nbatch,
                                const std::ptrdiff_t* soff, const std::ptrdiff_t* coff,
                                std::ptrdiff_t base, std::ptrdiff_t cbase) {
  for (int jb = 0; jb < nbatch; ++jb) {
    const std::ptrdiff_t n = base + std::ptrdiff_t(jb) * kBatch;
    const Coef* a = A + cbase + std::ptrdiff_t(jb) * kBatch;
    v8d acc0 = {0, 0, 0, 0, 0, 0, 0, 0}, acc1 = acc0, acc2 = acc0;
    for (int s = 0; s < 27; ++s) {
      const std::ptrdiff_t m = n + soff[s];
      v8d x0, x1, x2;
      BLUE_LD(x0, x + m);
      BLUE_LD(x1, x + N + m);
      BLUE_LD(x2, x + 2 * N + m);
      const std::ptrdiff_t* o = coff + 9 * s;
      v8d c;
      CoefLoad<Coef>::load(c, a + o[0]); acc0 += c * x0;
      CoefLoad<Coef>::load(c, a + o[1]); acc0 += c * x1;
      CoefLoad<Coef>::load(c, a + o[2]); acc0 += c * x2;
      CoefLoad<Coef>::load(c, a + o[3]); acc1 += c * x0;
      CoefLoad<Coef>::load(c, a + o[4]); acc1 += c * x1;
      CoefLoad<Coef>::load(c, a + o[5]); acc1 += c * x2;
      CoefLoad<Coef>::load(c, a + o[6]); acc2 += c * x0;
      CoefLoad<Coef>::load(c, a + o[7]); acc2 += c * x1;
      CoefLoad<Coef>::load(c, a + o[8]); acc2 += c * x2;
    }
    BLUE_ST(y + n, acc0);
    BLUE_ST(y + N + n, acc1);
    BLUE_ST(y + 2 * N + n, acc2);
  }
}

#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define BLUE_MG_AVX512_STENCIL 1
#if !defined(__clang__)
#pragma GCC diagnostic push
// GCC 12's _mm512_cvtps_pd passes _mm512_undefined_pd() as the unused merge source.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
// The float stencil product for AVX-512F (chosen at run time, __builtin_cpu_supports): the same
// sums in the same order per node as stencil_column_impl<float> (an FMA per entry), but each
// entry converted by one vcvtps2pd from memory (GCC 12 splits __builtin_convertvector of 8
// floats into two halves and a merge, 5 instructions, the product's bottleneck) and two batches
// at a time (6 independent FMA chains instead of 3, a chain being 81 dependent FMAs).
template <int NBAT>
__attribute__((target("avx512f"), always_inline)) inline void stencil_f_avx512_batches(
    const float* __restrict a, const double* __restrict x, double* __restrict y, std::ptrdiff_t N, std::ptrdiff_t n,
    const std::ptrdiff_t* soff, const std::ptrdiff_t* coff) {
  __m512d acc[NBAT][3];
  for (int b = 0; b < NBAT; ++b)
    for (int c = 0; c < 3; ++c) acc[b][c] = _mm512_setzero_pd();
  for (int s = 0; s < 27; ++s) {
    const std::ptrdiff_t m = n + soff[s];
    const std::ptrdiff_t* o = coff + 9 * s;
    __m512d xs[NBAT][3];
    for (int b = 0; b < NBAT; ++b)
      for (int c = 0; c < 3; ++c) xs[b][c] = _mm512_loadu_pd(x + c * N + m + 8 * b);
    for (int k = 0; k < 9; ++k) {
      const float* ck = a + o[k];
      for (int b = 0; b < NBAT; ++b) {
        const __m512d cv = _mm512_cvtps_pd(_mm256_loadu_ps(ck + 8 * b));
        acc[b][k / 3] = _mm512_fmadd_pd(cv, xs[b][k % 3], acc[b][k / 3]);
      }
    }
  }
  for (int b = 0; b < NBAT; ++b)
    for (int c = 0; c < 3; ++c) _mm512_storeu_pd(y + c * N + n + 8 * b, acc[b][c]);
}

__attribute__((target("avx512f"))) void stencil_column_f_avx512(const float* A, const double* x, double* y,
                                                               std::ptrdiff_t N, int nbatch,
                                                               const std::ptrdiff_t* soff,
                                                               const std::ptrdiff_t* coff, std::ptrdiff_t base,
                                                               std::ptrdiff_t cbase) {
  int jb = 0;
  for (; jb + 2 <= nbatch; jb += 2)
    stencil_f_avx512_batches<2>(A + cbase + std::ptrdiff_t(jb) * kBatch, x, y, N, base + std::ptrdiff_t(jb) * kBatch,
                                soff, coff);
  if (jb < nbatch)
    stencil_f_avx512_batches<1>(A + cbase + std::ptrdiff_t(jb) * kBatch, x, y, N, base + std::ptrdiff_t(jb) * kBatch,
                                soff, coff);
}
#if !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#endif

}  // namespace

BLUE_MG_CLONES
void hex8_apply_column(const double* __restrict KE, const double* __restrict E,
                       const double* __restrict x, double* __restrict y, std::ptrdiff_t N,
                       int nbatch, const std::ptrdiff_t* off, std::ptrdiff_t base) {
  constexpr int RB = 8;  // rows per register block: 8 independent FMA chains
  for (int jb = 0; jb < nbatch; ++jb) {
    const std::ptrdiff_t n0 = base + std::ptrdiff_t(jb) * kBatch;
    // Gather the batch's 24 element dofs, scaled by the element moduli.
    v8d e, U[24];
    BLUE_LD(e, E + std::ptrdiff_t(jb) * kBatch);
    for (int q = 0; q < 8; ++q)
      for (int d = 0; d < 3; ++d) {
        BLUE_LD(U[3 * q + d], x + d * N + n0 + off[q]);
        U[3 * q + d] *= e;
      }
    // Y = KE * U, row blocks of RB, scattered straight into y.
    for (int r = 0; r < 24; r += RB) {
      v8d a[RB];
      for (int t = 0; t < RB; ++t) a[t] = U[0] * KE[(r + t) * 24];
      for (int c = 1; c < 24; ++c)
        for (int t = 0; t < RB; ++t) a[t] += U[c] * KE[(r + t) * 24 + c];
      for (int t = 0; t < RB; ++t) {
        const int row = r + t;
        double* p = y + (row % 3) * N + n0 + off[row / 3];
        v8d old;
        BLUE_LD(old, p);
        old += a[t];
        BLUE_ST(p, old);
      }
    }
  }
}

// In-place Walsh transform over the 8 local nodes of each component: X[q][d] becomes
// sum_p (-1)^popcount(p & q) X[p][d] (its own inverse up to a factor 8).
template <typename V>
__attribute__((always_inline)) inline void walsh8(V (&X)[8][3]) {
#pragma GCC unroll 3
  for (int b = 1; b < 8; b <<= 1)
#pragma GCC unroll 8
    for (int q = 0; q < 8; ++q)
      if (!(q & b))
#pragma GCC unroll 3
        for (int d = 0; d < 3; ++d) {
          const V a = X[q][d], c = X[q | b][d];
          X[q][d] = a + c;
          X[q | b][d] = a - c;
        }
}

// One batch of W elements of the reflection-block product (V = W doubles): gathers the batch's
// 24 dofs at node n0 + (pair offset) + (q & 1), transforms, multiplies by the blocks scaled by
// the moduli e, transforms back; X then holds the 24 outputs per lane.
template <typename V>
__attribute__((always_inline)) inline void sym_batch(const double* __restrict B, const V& e, const double* __restrict x,
                                                     std::ptrdiff_t N, std::ptrdiff_t n0, const std::ptrdiff_t* o,
                                                     V (&X)[8][3]) {
  constexpr int f0 = 1 << kHex8FlipAxis[0], f1 = 1 << kHex8FlipAxis[1], f2 = 1 << kHex8FlipAxis[2];
#pragma GCC unroll 8
  for (int q = 0; q < 8; ++q)
#pragma GCC unroll 3
    for (int d = 0; d < 3; ++d) std::memcpy(&X[q][d], x + d * N + n0 + o[q >> 1] + (q & 1), sizeof(V));
  walsh8(X);
#pragma GCC unroll 8
  for (int s = 0; s < 8; ++s) {
    const V z0 = X[s ^ f0][0] * e, z1 = X[s ^ f1][1] * e, z2 = X[s ^ f2][2] * e;
    const double* b = B + 9 * s;
    X[s ^ f0][0] = b[0] * z0 + b[1] * z1 + b[2] * z2;
    X[s ^ f1][1] = b[3] * z0 + b[4] * z1 + b[5] * z2;
    X[s ^ f2][2] = b[6] * z0 + b[7] * z1 + b[8] * z2;
  }
  walsh8(X);
}

// The 4-wide last batch of hex8_apply_column_sym at node n0 (moduli E): c7[3p + d] = the
// previous batch's lane 7 of pair p's dj = 1 node, component d (0 if none).
BLUE_MG_CLONES __attribute__((noinline)) static void sym_tail4(const double* __restrict B, const double* __restrict E,
                                                              const double* __restrict x, double* __restrict y,
                                                              std::ptrdiff_t N, std::ptrdiff_t n0,
                                                              const std::ptrdiff_t* o, const double* c7) {
  typedef double v4d __attribute__((vector_size(4 * sizeof(double))));
  v4d e, X[8][3];
  std::memcpy(&e, E, sizeof(v4d));
  sym_batch<v4d>(B, e, x, N, n0, o, X);
  for (int p = 0; p < 4; ++p)
    for (int d = 0; d < 3; ++d) {
      double* ptr = y + d * N + n0 + o[p];
      const v4d c = X[2 * p + 1][d];
      const v4d shifted = {c7[3 * p + d], c[0], c[1], c[2]};
      v4d old;
      std::memcpy(&old, ptr, sizeof(v4d));
      old += X[2 * p][d] + shifted;
      std::memcpy(ptr, &old, sizeof(v4d));
      ptr[4] += c[3];
    }
}

// The nodes (dj = 0, 1) of an element column pair are one row apart: the dj = 1 node's
// contributions are shifted up one lane (lane 0 from the previous batch's lane 7) and added to
// the dj = 0 node's, so that each batch writes 8 slots that the next batch does not (no store
// to load forwarding across overlapping vectors). A last batch of at most 4 real elements
// (tail; the others have modulus 0 and add exact zeros) runs 4 lanes wide: the same sums in
// its real lanes, half the work (top3d's 10-element columns: 8 + 2).
BLUE_MG_CLONES
void hex8_apply_column_sym(const double* __restrict B, const double* __restrict E,
                           const double* __restrict x, double* __restrict y, std::ptrdiff_t N,
                           int nbatch, const std::ptrdiff_t* off, std::ptrdiff_t base, int tail) {
  typedef long long v8l __attribute__((vector_size(8 * sizeof(long long))));
  [[maybe_unused]] const v8l up = {7, 8, 9, 10, 11, 12, 13, 14};  // (prev, cur) -> prev[7], cur[0..6]
  std::ptrdiff_t o[4];
  for (int p = 0; p < 4; ++p) o[p] = off[2 * p];  // the dj = 0 node of pair p (q = 2p, 2p + 1)
  v8d carry[4][3];
  for (int p = 0; p < 4; ++p)
    for (int d = 0; d < 3; ++d) carry[p][d] = v8d{0, 0, 0, 0, 0, 0, 0, 0};
  const int full = nbatch > 0 && tail <= 4 ? nbatch - 1 : nbatch;
  for (int jb = 0; jb < full; ++jb) {
    const std::ptrdiff_t n0 = base + std::ptrdiff_t(jb) * kBatch;
    v8d e, X[8][3];
    BLUE_LD(e, E + std::ptrdiff_t(jb) * kBatch);
    sym_batch<v8d>(B, e, x, N, n0, o, X);
#pragma GCC unroll 4
    for (int p = 0; p < 4; ++p)
#pragma GCC unroll 3
      for (int d = 0; d < 3; ++d) {
        double* ptr = y + d * N + n0 + o[p];
        v8d old;
        BLUE_LD(old, ptr);
        old += X[2 * p][d] + BLUE_SHIFT_IN(carry[p][d], X[2 * p + 1][d], up);
        BLUE_ST(ptr, old);
        carry[p][d] = X[2 * p + 1][d];
      }
  }
  if (full < nbatch) {  // the 4-wide last batch (its own function: registers of its own)
    double c7[12];
    for (int p = 0; p < 4; ++p)
      for (int d = 0; d < 3; ++d) c7[3 * p + d] = carry[p][d][7];
    sym_tail4(B, E + std::ptrdiff_t(full) * kBatch, x, y, N, base + std::ptrdiff_t(full) * kBatch, o, c7);
    return;
  }
  // The last batch's lane 7 of the dj = 1 nodes: the slot after the column's last batch.
  const std::ptrdiff_t n1 = base + std::ptrdiff_t(nbatch) * kBatch;
  for (int p = 0; p < 4; ++p)
    for (int d = 0; d < 3; ++d) y[d * N + n1 + o[p]] += carry[p][d][7];
}

BLUE_MG_CLONES
void hex8_block_diag_column(const double* __restrict KE_block, const double* __restrict E,
                            double* __restrict B, std::ptrdiff_t N, int nbatch,
                            const std::ptrdiff_t* off, std::ptrdiff_t base) {
  for (int jb = 0; jb < nbatch; ++jb) {
    const std::ptrdiff_t n0 = base + std::ptrdiff_t(jb) * kBatch;
    v8d e;
    BLUE_LD(e, E + std::ptrdiff_t(jb) * kBatch);
    for (int q = 0; q < 8; ++q)
      for (int t = 0; t < 6; ++t) {
        double* p = B + t * N + n0 + off[q];
        v8d old;
        BLUE_LD(old, p);
        old += e * KE_block[6 * q + t];
        BLUE_ST(p, old);
      }
  }
}

BLUE_MG_CLONES
static void stencil_apply_column_d(const double* A, const double* x, double* y,
                                   std::ptrdiff_t N, int nbatch, const std::ptrdiff_t* soff,
                                   const std::ptrdiff_t* coff, std::ptrdiff_t base, std::ptrdiff_t cbase) {
  stencil_column_impl<double>(A, x, y, N, nbatch, soff, coff, base, cbase);
}

BLUE_MG_CLONES
static void stencil_apply_column_f(const float* A, const double* x, double* y,
                                   std::ptrdiff_t N, int nbatch, const std::ptrdiff_t* soff,
                                   const std::ptrdiff_t* coff, std::ptrdiff_t base, std::ptrdiff_t cbase) {
  stencil_column_impl<float>(A, x, y, N, nbatch, soff, coff, base, cbase);
}

template <>
void stencil_apply_column<double>(const double* A, const double* x, double* y,
                                  std::ptrdiff_t N, int nbatch, const std::ptrdiff_t* soff,
                                  const std::ptrdiff_t* coff, std::ptrdiff_t base, std::ptrdiff_t cbase) {
  stencil_apply_column_d(A, x, y, N, nbatch, soff, coff, base, cbase);
}

template <>
void stencil_apply_column<float>(const float* A, const double* x, double* y, std::ptrdiff_t N,
                                 int nbatch, const std::ptrdiff_t* soff, const std::ptrdiff_t* coff,
                                 std::ptrdiff_t base, std::ptrdiff_t cbase) {
#ifdef BLUE_MG_AVX512_STENCIL
  static const bool avx512 = __builtin_cpu_supports("avx512f");
  if (avx512) {
    stencil_column_f_avx512(A, x, y, N, nbatch, soff, coff, base, cbase);
    return;
  }
#endif
  stencil_apply_column_f(A, x, y, N, nbatch, soff, coff, base, cbase);
}

BLUE_MG_CLONES
void galerkin_accumulate(const double* __restrict Kc, const double* __restrict W,
                         double* __restrict Kout, double* __restrict T) {
  simd::galerkin_accumulate_impl<8, 3>(Kc, W, Kout, T);
}

double dot(const double* a, const double* b, int n) { return dot_n(a, b, n); }

// The first Chebyshev step for a zero (XZero: res = b, x = d) or a given start (x += d).
template <bool XZero>
__attribute__((always_inline)) inline void cheb_first_impl(const double* __restrict B, const double* __restrict b,
                                                           double* __restrict res, double* __restrict d,
                                                           double* __restrict x, std::ptrdiff_t N, std::ptrdiff_t begin,
                                                           std::ptrdiff_t end, double theta) {
  const double *b00 = B, *b11 = B + N, *b22 = B + 2 * N, *b01 = B + 3 * N, *b12 = B + 4 * N, *b02 = B + 5 * N;
  double *r0 = res, *r1 = res + N, *r2 = res + 2 * N;
  double *d0 = d, *d1 = d + N, *d2 = d + 2 * N, *x0 = x, *x1 = x + N, *x2 = x + 2 * N;
  for (std::ptrdiff_t n = begin; n < end; ++n) {
    const double a0 = XZero ? b[n] : r0[n], a1 = XZero ? b[N + n] : r1[n], a2 = XZero ? b[2 * N + n] : r2[n];
    if (XZero) {
      r0[n] = a0; r1[n] = a1; r2[n] = a2;
    }
    const double z0 = (b00[n] * a0 + b01[n] * a1 + b02[n] * a2) / theta;
    const double z1 = (b01[n] * a0 + b11[n] * a1 + b12[n] * a2) / theta;
    const double z2 = (b02[n] * a0 + b12[n] * a1 + b22[n] * a2) / theta;
    d0[n] = z0; d1[n] = z1; d2[n] = z2;
    if (XZero) {
      x0[n] = z0; x1[n] = z1; x2[n] = z2;
    } else {
      x0[n] += z0; x1[n] += z1; x2[n] += z2;
    }
  }
}

BLUE_MG_CLONES
void hex8_cheb_first(const double* __restrict B, const double* __restrict b, double* __restrict res,
                     double* __restrict d, double* __restrict x, std::ptrdiff_t N, std::ptrdiff_t begin,
                     std::ptrdiff_t end, double theta, bool x_zero) {
  if (x_zero) cheb_first_impl<true>(B, b, res, d, x, N, begin, end, theta);
  else cheb_first_impl<false>(B, b, res, d, x, N, begin, end, theta);
}

BLUE_MG_CLONES
void hex8_cheb_step(const double* __restrict B, const double* __restrict t, double* __restrict res,
                    double* __restrict d, double* __restrict x, std::ptrdiff_t N, std::ptrdiff_t begin,
                    std::ptrdiff_t end, double c1, double c2) {
  const double *b00 = B, *b11 = B + N, *b22 = B + 2 * N, *b01 = B + 3 * N, *b12 = B + 4 * N, *b02 = B + 5 * N;
  double *r0 = res, *r1 = res + N, *r2 = res + 2 * N;
  double *d0 = d, *d1 = d + N, *d2 = d + 2 * N, *x0 = x, *x1 = x + N, *x2 = x + 2 * N;
  for (std::ptrdiff_t n = begin; n < end; ++n) {
    const double a0 = r0[n] - t[n], a1 = r1[n] - t[N + n], a2 = r2[n] - t[2 * N + n];
    r0[n] = a0; r1[n] = a1; r2[n] = a2;
    const double z0 = b00[n] * a0 + b01[n] * a1 + b02[n] * a2;
    const double z1 = b01[n] * a0 + b11[n] * a1 + b12[n] * a2;
    const double z2 = b02[n] * a0 + b12[n] * a1 + b22[n] * a2;
    const double e0 = c1 * d0[n] + c2 * z0, e1 = c1 * d1[n] + c2 * z1, e2 = c1 * d2[n] + c2 * z2;
    d0[n] = e0; d1[n] = e1; d2[n] = e2;
    x0[n] += e0; x1[n] += e1; x2[n] += e2;
  }
}

BLUE_MG_CLONES
void hex8_cheb_step_to(const double* __restrict B, double* __restrict t, double* __restrict res,
                       const double* __restrict d, double* __restrict x, std::ptrdiff_t N, std::ptrdiff_t begin,
                       std::ptrdiff_t end, double c1, double c2) {
  const double *b00 = B, *b11 = B + N, *b22 = B + 2 * N, *b01 = B + 3 * N, *b12 = B + 4 * N, *b02 = B + 5 * N;
  double *r0 = res, *r1 = res + N, *r2 = res + 2 * N, *t0 = t, *t1 = t + N, *t2 = t + 2 * N;
  const double *d0 = d, *d1 = d + N, *d2 = d + 2 * N;
  double *x0 = x, *x1 = x + N, *x2 = x + 2 * N;
  for (std::ptrdiff_t n = begin; n < end; ++n) {
    const double a0 = r0[n] - t0[n], a1 = r1[n] - t1[n], a2 = r2[n] - t2[n];
    r0[n] = a0; r1[n] = a1; r2[n] = a2;
    const double z0 = b00[n] * a0 + b01[n] * a1 + b02[n] * a2;
    const double z1 = b01[n] * a0 + b11[n] * a1 + b12[n] * a2;
    const double z2 = b02[n] * a0 + b12[n] * a1 + b22[n] * a2;
    const double e0 = c1 * d0[n] + c2 * z0, e1 = c1 * d1[n] + c2 * z1, e2 = c1 * d2[n] + c2 * z2;
    t0[n] = e0; t1[n] = e1; t2[n] = e2;
    x0[n] += e0; x1[n] += e1; x2[n] += e2;
  }
}

// The smoother steps with fewer passes over memory (multigrid.hpp, smooth()): each computes what
// the steps above compute, with the same expressions, and leaves out reads and writes that the
// caller does not need.
BLUE_MG_CLONES
void hex8_cheb_first_d(const double* __restrict B, const double* __restrict b, double* __restrict d, std::ptrdiff_t N,
                       std::ptrdiff_t begin, std::ptrdiff_t end, double theta) {
  const double *b00 = B, *b11 = B + N, *b22 = B + 2 * N, *b01 = B + 3 * N, *b12 = B + 4 * N, *b02 = B + 5 * N;
  double *d0 = d, *d1 = d + N, *d2 = d + 2 * N;
  for (std::ptrdiff_t n = begin; n < end; ++n) {
    const double a0 = b[n], a1 = b[N + n], a2 = b[2 * N + n];
    d0[n] = (b00[n] * a0 + b01[n] * a1 + b02[n] * a2) / theta;
    d1[n] = (b01[n] * a0 + b11[n] * a1 + b12[n] * a2) / theta;
    d2[n] = (b02[n] * a0 + b12[n] * a1 + b22[n] * a2) / theta;
  }
}

BLUE_MG_CLONES
void hex8_cheb_first_corrected(const double* __restrict B, double* __restrict res, double* __restrict d,
                               double* __restrict x, std::ptrdiff_t N, std::ptrdiff_t begin, std::ptrdiff_t end,
                               double theta) {
  const double *b00 = B, *b11 = B + N, *b22 = B + 2 * N, *b01 = B + 3 * N, *b12 = B + 4 * N, *b02 = B + 5 * N;
  double *r0 = res, *r1 = res + N, *r2 = res + 2 * N;
  double *d0 = d, *d1 = d + N, *d2 = d + 2 * N, *x0 = x, *x1 = x + N, *x2 = x + 2 * N;
  for (std::ptrdiff_t n = begin; n < end; ++n) {
    const double a0 = r0[n] - d0[n], a1 = r1[n] - d1[n], a2 = r2[n] - d2[n];
    r0[n] = a0; r1[n] = a1; r2[n] = a2;
    const double z0 = (b00[n] * a0 + b01[n] * a1 + b02[n] * a2) / theta;
    const double z1 = (b01[n] * a0 + b11[n] * a1 + b12[n] * a2) / theta;
    const double z2 = (b02[n] * a0 + b12[n] * a1 + b22[n] * a2) / theta;
    d0[n] = z0; d1[n] = z1; d2[n] = z2;
    x0[n] += z0; x1[n] += z1; x2[n] += z2;
  }
}

BLUE_MG_CLONES
void hex8_cheb_step_from_b(const double* __restrict B, const double* __restrict t, const double* __restrict b,
                           double* __restrict res, double* __restrict d, double* __restrict x, std::ptrdiff_t N,
                           std::ptrdiff_t begin, std::ptrdiff_t end, double c1, double c2) {
  const double *b00 = B, *b11 = B + N, *b22 = B + 2 * N, *b01 = B + 3 * N, *b12 = B + 4 * N, *b02 = B + 5 * N;
  double *r0 = res, *r1 = res + N, *r2 = res + 2 * N;
  double *d0 = d, *d1 = d + N, *d2 = d + 2 * N, *x0 = x, *x1 = x + N, *x2 = x + 2 * N;
  for (std::ptrdiff_t n = begin; n < end; ++n) {
    const double a0 = b[n] - t[n], a1 = b[N + n] - t[N + n], a2 = b[2 * N + n] - t[2 * N + n];
    r0[n] = a0; r1[n] = a1; r2[n] = a2;
    const double z0 = b00[n] * a0 + b01[n] * a1 + b02[n] * a2;
    const double z1 = b01[n] * a0 + b11[n] * a1 + b12[n] * a2;
    const double z2 = b02[n] * a0 + b12[n] * a1 + b22[n] * a2;
    const double p0 = d0[n], p1 = d1[n], p2 = d2[n];
    const double e0 = c1 * p0 + c2 * z0, e1 = c1 * p1 + c2 * z1, e2 = c1 * p2 + c2 * z2;
    d0[n] = e0; d1[n] = e1; d2[n] = e2;
    x0[n] = p0 + e0; x1[n] = p1 + e1; x2[n] = p2 + e2;
  }
}

BLUE_MG_CLONES
void hex8_cheb_step_x(const double* __restrict B, const double* __restrict t, const double* __restrict res,
                      const double* __restrict d, double* __restrict x, std::ptrdiff_t N, std::ptrdiff_t begin,
                      std::ptrdiff_t end, double c1, double c2) {
  const double *b00 = B, *b11 = B + N, *b22 = B + 2 * N, *b01 = B + 3 * N, *b12 = B + 4 * N, *b02 = B + 5 * N;
  const double *r0 = res, *r1 = res + N, *r2 = res + 2 * N;
  const double *d0 = d, *d1 = d + N, *d2 = d + 2 * N;
  double *x0 = x, *x1 = x + N, *x2 = x + 2 * N;
  for (std::ptrdiff_t n = begin; n < end; ++n) {
    const double a0 = r0[n] - t[n], a1 = r1[n] - t[N + n], a2 = r2[n] - t[2 * N + n];
    const double z0 = b00[n] * a0 + b01[n] * a1 + b02[n] * a2;
    const double z1 = b01[n] * a0 + b11[n] * a1 + b12[n] * a2;
    const double z2 = b02[n] * a0 + b12[n] * a1 + b22[n] * a2;
    const double e0 = c1 * d0[n] + c2 * z0, e1 = c1 * d1[n] + c2 * z1, e2 = c1 * d2[n] + c2 * z2;
    x0[n] += e0; x1[n] += e1; x2[n] += e2;
  }
}

BLUE_MG_CLONES
void axpy576(double s, const double* __restrict M, double* __restrict Kout) {
  for (int t = 0; t < 576; ++t) Kout[t] += s * M[t];
}

#undef BLUE_LD
#undef BLUE_ST

}  // namespace blue::topopt::mg
