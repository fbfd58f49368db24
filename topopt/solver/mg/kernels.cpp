// Compute kernels of the multigrid-CG hex8 solver. Written with GCC/Clang vector extensions
// (one "v8d" = kBatch doubles) so that the compiler maps a batch onto whatever SIMD width the
// target has; on x86-64 each hot kernel is compiled three times (AVX-512, AVX2+FMA, SSE2) and
// the loader picks the best one for the running CPU (GCC target_clones / ifunc), so the build
// stays portable and needs no -march flag.
#include "topopt/solver/mg/kernels.hpp"

#include "topopt/solver/mg/common.hpp"
#include "topopt/solver/mg/simd.hpp"

namespace blue::topopt::mg {
namespace {

using simd::CoefLoad;
using simd::v8d;
static_assert(kBatch == 8, "kernels are written for 8-wide batches");

template <typename Coef>
inline void stencil_column_impl(const Coef* __restrict A, const double* __restrict x,
                                double* __restrict y, std::ptrdiff_t N, int nbatch,
                                const std::ptrdiff_t* soff, std::ptrdiff_t base) {
  for (int jb = 0; jb < nbatch; ++jb) {
    const std::ptrdiff_t n = base + std::ptrdiff_t(jb) * kBatch;
    v8d acc0 = {0, 0, 0, 0, 0, 0, 0, 0}, acc1 = acc0, acc2 = acc0;
    for (int s = 0; s < 27; ++s) {
      const std::ptrdiff_t m = n + soff[s];
      v8d x0, x1, x2;
      BLUE_LD(x0, x + m);
      BLUE_LD(x1, x + N + m);
      BLUE_LD(x2, x + 2 * N + m);
      const Coef* a = A + std::ptrdiff_t(s) * 9 * N + n;
      v8d c;
      CoefLoad<Coef>::load(c, a + 0 * N); acc0 += c * x0;
      CoefLoad<Coef>::load(c, a + 1 * N); acc0 += c * x1;
      CoefLoad<Coef>::load(c, a + 2 * N); acc0 += c * x2;
      CoefLoad<Coef>::load(c, a + 3 * N); acc1 += c * x0;
      CoefLoad<Coef>::load(c, a + 4 * N); acc1 += c * x1;
      CoefLoad<Coef>::load(c, a + 5 * N); acc1 += c * x2;
      CoefLoad<Coef>::load(c, a + 6 * N); acc2 += c * x0;
      CoefLoad<Coef>::load(c, a + 7 * N); acc2 += c * x1;
      CoefLoad<Coef>::load(c, a + 8 * N); acc2 += c * x2;
    }
    BLUE_ST(y + n, acc0);
    BLUE_ST(y + N + n, acc1);
    BLUE_ST(y + 2 * N + n, acc2);
  }
}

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
                                   std::ptrdiff_t base) {
  stencil_column_impl<double>(A, x, y, N, nbatch, soff, base);
}

BLUE_MG_CLONES
static void stencil_apply_column_f(const float* A, const double* x, double* y,
                                   std::ptrdiff_t N, int nbatch, const std::ptrdiff_t* soff,
                                   std::ptrdiff_t base) {
  stencil_column_impl<float>(A, x, y, N, nbatch, soff, base);
}

template <>
void stencil_apply_column<double>(const double* A, const double* x, double* y,
                                  std::ptrdiff_t N, int nbatch, const std::ptrdiff_t* soff,
                                  std::ptrdiff_t base) {
  stencil_apply_column_d(A, x, y, N, nbatch, soff, base);
}

template <>
void stencil_apply_column<float>(const float* A, const double* x, double* y, std::ptrdiff_t N,
                                 int nbatch, const std::ptrdiff_t* soff, std::ptrdiff_t base) {
  stencil_apply_column_f(A, x, y, N, nbatch, soff, base);
}

BLUE_MG_CLONES
void galerkin_accumulate(const double* __restrict Kc, const double* __restrict W,
                         double* __restrict Kout, double* __restrict T) {
  simd::galerkin_accumulate_impl<8, 3>(Kc, W, Kout, T);
}

double dot(const double* a, const double* b, int n) { return dot_n(a, b, n); }

BLUE_MG_CLONES
void axpy576(double s, const double* __restrict M, double* __restrict Kout) {
  for (int t = 0; t < 576; ++t) Kout[t] += s * M[t];
}

#undef BLUE_LD
#undef BLUE_ST

}  // namespace blue::topopt::mg
