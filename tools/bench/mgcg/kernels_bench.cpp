// The multigrid-CG hex8 solver's two dominant kernels on top3d's 30 x 10 x 2 grid, against one
// core's measured FMA peak (issue 28: the bound of the top3d(30,10,2,0.5,3,1.2) row):
//
//   bench_mg_kernels
//
// Prints (each the minimum over many repetitions, so that a shared machine's slices drop out):
//   - peak: 12 independent chains of 8-wide double FMAs (a = a*b + c), GFLOP/s (FMA = 2 flops);
//   - the fine-level product y = K x by reflection blocks (mg::hex8_apply_column_sym) over the
//     60 element columns of 30 x 10 x 2 in the solver's layout (Element<3>::make_grid: columns
//     of round_up(11, 8) + 2 slots), time and GFLOP/s at 324 flops per element (Walsh transforms
//     2 x 72, moduli 24, blocks 8 x 3 x 5, accumulation 36) and dense-equivalent (1152);
//   - the coarsest level's banded solve (mg::BandCholesky) of its size there: 864 dofs,
//     bandwidth 68 (4 n bw flops).
#include "topopt/solver/mg/band_cholesky.hpp"
#include "topopt/solver/mg/hex8_kernels.hpp"
#include "topopt/solver/mg/simd.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

using namespace blue::topopt::mg;
using Clock = std::chrono::steady_clock;

namespace {

typedef double v8d __attribute__((vector_size(64)));

// Compiled for the running CPU as the solver's kernels are (BLUE_MG_CLONES: AVX-512, AVX2+FMA,
// SSE2, chosen at load time).
BLUE_MG_CLONES __attribute__((noinline)) double fma_chains(long iters) {
  constexpr int K = 12;
  v8d a[K], b, c;
  for (int l = 0; l < 8; ++l) {
    b[l] = 0.999999;
    c[l] = 1e-7;
    for (int k = 0; k < K; ++k) a[k][l] = 1.0 + 1e-3 * k + 1e-4 * l;
  }
  for (long i = 0; i < iters; ++i)
#pragma GCC unroll 12
    for (int k = 0; k < K; ++k) a[k] = a[k] * b + c;
  double s = 0;
  for (int k = 0; k < K; ++k)
    for (int l = 0; l < 8; ++l) s += a[k][l];
  return s;
}

template <typename F>
double min_seconds(int reps, int inner, F&& f) {
  double best = 1e300;
  for (int r = 0; r < reps; ++r) {
    const auto t0 = Clock::now();
    for (int i = 0; i < inner; ++i) f();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count() / inner);
  }
  return best;
}

}  // namespace

int main() {
  double sink = 0;
  const long chain = 1000000;
  const double tp = min_seconds(300, 1, [&] { sink += fma_chains(chain); });
  const double peak = double(chain) * 12 * 8 * 2 / tp / 1e9;
  std::printf("FMA peak (one core, 12 chains of 8-wide FMA): %.1f GFLOP/s\n", peak);

  // Fine product, the solver's layout for 30 x 10 x 2 (see Element<3>::make_grid).
  const int nely = 10, nelx = 30, nelz = 2;
  const std::ptrdiff_t njp = 16, nejp = 16, L = njp + 2, sk = L * (nelx + 1);
  const std::ptrdiff_t margin = (sk + L + 1 + 8 + 7) / 8 * 8, N = (2 * margin + sk * (nelz + 1) + 7) / 8 * 8;
  std::ptrdiff_t off[8];
  for (int q = 0; q < 8; ++q) off[q] = (q & 1) + ((q >> 1) & 1) * L + ((q >> 2) & 1) * sk;
  std::vector<double> B(72), E(std::size_t(nejp * nelx * nelz), 0.0), x(std::size_t(3 * N), 0.0), y(x.size(), 0.0);
  for (int t = 0; t < 72; ++t) B[std::size_t(t)] = 0.01 * (t % 9 + 1);
  for (int k = 0; k < nelz; ++k)
    for (int i = 0; i < nelx; ++i)
      for (int j = 0; j < nely; ++j) E[std::size_t(j + nejp * (i + nelx * k))] = 0.5 + 0.01 * j;
  for (int k = 0; k <= nelz; ++k)
    for (int i = 0; i <= nelx; ++i)
      for (int j = 0; j <= nely; ++j)
        for (int d = 0; d < 3; ++d) x[std::size_t(d * N + margin + j + L * i + sk * k)] = 1.0 + 1e-3 * (i + j + k + d);
  const int nb = int(nejp / 8), tail = nely - (nb - 1) * 8;
  const double tf = min_seconds(300, 50, [&] {
    for (int k = 0; k < nelz; ++k)
      for (int i = 0; i < nelx; ++i)
        hex8_apply_column_sym(B.data(), E.data() + nejp * (i + nelx * k), x.data(), y.data(), N, nb, off,
                              margin + L * i + sk * k, tail);
  });
  const double nel = double(nelx) * nely * nelz;
  std::printf("fine product 30x10x2: %.2f us, %.1f ns/element, %.1f GFLOP/s (324 flop/element, %.0f %% of peak), "
              "%.1f GFLOP/s dense-equivalent (1152)\n",
              tf * 1e6, tf * 1e9 / nel, nel * 324 / tf / 1e9, 100 * nel * 324 / tf / 1e9 / peak, nel * 1152 / tf / 1e9);

  // Coarsest banded solve of that grid's level 1 (16 x 6 x 3 nodes).
  const int n = 864, bw = 68;
  BandCholesky band(n, bw);
  for (int i = 0; i < n; ++i) {
    for (int j = std::max(0, i - bw); j < i; ++j) band.add_lower(i, j, 1e-3 * double((i * 7 + j * 13) % 17) - 8e-3);
    band.add_lower(i, i, 20.0);
  }
  band.factorize();
  std::vector<double> b0(static_cast<std::size_t>(n)), v(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) b0[std::size_t(i)] = 1.0 + 1e-3 * i;
  const double ts = min_seconds(300, 20, [&] {
    v = b0;
    band.solve(v.data());
  });
  std::printf("band solve 864 dofs, bandwidth 68: %.2f us, %.1f GFLOP/s\n", ts * 1e6, 4.0 * n * bw / ts / 1e9);
  for (double t : y) sink += t;
  for (double t : v) sink += t;
  std::printf("(checksum %g)\n", sink);
  return 0;
}
