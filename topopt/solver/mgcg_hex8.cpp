// Multigrid-preconditioned CG for hex8 elasticity on a structured grid. The header gives the
// method and the numbering; this file keeps the steps in that order:
//   1. level plan and grid layout   2. construction (all allocation)   3. per-solve setup
//   (Galerkin operators, diagonals, coarsest factorisation, eigenvalue estimates)
//   4. operators, smoother, transfers, V-cycle   5. CG.
#include "topopt/solver/mgcg_hex8.hpp"

#include "core/big_vector.hpp"
#include "core/input_error.hpp"
#include "topopt/solver/mg/band_cholesky.hpp"
#include "topopt/solver/mg/common.hpp"
#include "topopt/solver/mg/kernels.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace blue::topopt {
namespace {

using mg::kBatch;
using Index = std::ptrdiff_t;
using Clock = std::chrono::steady_clock;

constexpr int kLanczosSteps = 10;       // eigenvalue estimate of D^-1 A per level and solve
constexpr double kLambdaSafety = 1.1;   // Chebyshev upper bound = 1.1 x Lanczos estimate
constexpr Index kParallelMin = 4096;    // below this many nodes a loop runs on one thread
constexpr Index kSerialElements = 20000;  // grids with fewer elements run on one thread

int round_up(int v, int m) { return (v + m - 1) / m * m; }
Index round_up(Index v, Index m) { return (v + m - 1) / m * m; }

// top3d local node l (0..7) of internal local node q = dj + 2 di + 4 dk, where (dj, di, dk)
// are offsets along (row, x, z) from the element's (row r, column i, layer k) node. top3d
// l = 0 is (r+1, i, k), 1 = (r+1, i+1, k), 2 = (r, i+1, k), 3 = (r, i, k), 4..7 = same at k+1.
constexpr int kTop3dOfInternal[8] = {3, 0, 2, 1, 7, 4, 6, 5};

// ---------------------------------------------------------------------------------------------
// 1. Level plan and grid layout. Internal axis 0 = top3d row (j, fastest), 1 = x (i), 2 = z (k).
// ---------------------------------------------------------------------------------------------

struct Grid {
  std::array<int, 3> ne{}, nn{};
  int njp = 0;   // node extent along j covered by batches: round_up(nn[0], kBatch)
  int nejp = 0;  // element extent along j covered by batches: round_up(ne[0], kBatch)
  Index L = 0, si = 0, sk = 0, margin = 0, N = 0;
  Index node(int j, int i, int k) const { return margin + j + i * si + Index(k) * sk; }
  Index nodes_real() const { return Index(nn[0]) * nn[1] * nn[2]; }
  Index elements_real() const { return Index(ne[0]) * ne[1] * ne[2]; }
};

Grid make_grid(const std::array<int, 3>& ne) {
  Grid g;
  g.ne = ne;
  for (int a = 0; a < 3; ++a) g.nn[a] = ne[a] + 1;
  g.njp = round_up(g.nn[0], kBatch);
  g.nejp = round_up(ne[0], kBatch);
  // A column holds njp batch slots plus two slots that stay 0: "j = njp" of this column (which
  // the zero-modulus padding elements of the fine level may touch) and "j = -1" of the next, so
  // stencil neighbours off the ends of a column read 0.
  g.L = g.njp + 2;
  g.si = g.L;
  g.sk = g.L * g.nn[1];
  g.margin = round_up(g.sk + g.L + 1 + kBatch, Index(kBatch));
  g.N = round_up(2 * g.margin + g.sk * g.nn[2], Index(kBatch));
  return g;
}

struct LevelPlan {
  std::vector<std::array<int, 3>> ne;   // per level, internal axes
  std::vector<std::array<int, 3>> fac;  // level l -> l+1 coarsening factor per axis (1 or 2)
};

LevelPlan plan_levels(const std::array<int, 3>& ne0, const MgcgOptions& o) {
  LevelPlan p;
  p.ne.push_back(ne0);
  for (;;) {
    const auto& cur = p.ne.back();
    // An axis is halved only while it keeps >= 2 elements: a coarse grid one (trilinear) element
    // thick locks in bending and spoils the coarse correction (measured: 60x20x4 needs 29 CG
    // iterations with a 15x5x1 coarsest grid, 19 with 15x5x2).
    auto halvable = [](int n) { return n >= 3; };
    const bool can = halvable(cur[0]) || halvable(cur[1]) || halvable(cur[2]);
    if (!can) break;
    if (o.levels > 0) {
      if (int(p.ne.size()) >= o.levels) break;
    } else {
      std::array<double, 3> nn = {cur[0] + 1.0, cur[1] + 1.0, cur[2] + 1.0};
      std::sort(nn.begin(), nn.end());
      const double dofs = 3 * nn[0] * nn[1] * nn[2];
      const double bw = 3 * (1 + nn[0] + nn[0] * nn[1]) + 2;
      // Measured (bench_mgcg 30 10 2 --levels 1 / 2, and top3d(30,10,2,0.5,3,1.2)): one level
      // (3069 dofs, bandwidth 113, 3.9e7) costs 6.3 ms of CPU per solve, two levels 5.2 ms with
      // 15 CG iterations: a coarsest factorisation dearer than the fine products is not worth it.
      const double fine_work = double(ne0[0]) * ne0[1] * ne0[2] * 576.0 * 50.0;
      if (dofs * bw * bw <= std::min(o.coarse_work, fine_work)) break;
    }
    std::array<int, 3> nx{}, f{};
    for (int a = 0; a < 3; ++a) {
      f[a] = halvable(cur[a]) ? 2 : 1;
      nx[a] = f[a] == 2 ? (cur[a] + 1) / 2 : cur[a];
    }
    p.fac.push_back(f);
    p.ne.push_back(nx);
  }
  return p;
}

// Band ordering of the coarsest level: axes sorted by node count, the longest slowest.
struct BandOrder {
  std::array<int, 3> axis{};   // axis[0] fastest .. axis[2] slowest
  std::array<int, 3> n{};      // nodes along those
  int dofs = 0, bw = 0;
  int index(int j, int i, int k) const {
    const int c[3] = {j, i, k};
    return 3 * (c[axis[0]] + n[0] * (c[axis[1]] + n[1] * c[axis[2]]));
  }
};

BandOrder make_band_order(const Grid& g) {
  BandOrder b;
  b.axis = {0, 1, 2};
  std::sort(b.axis.begin(), b.axis.end(), [&](int x, int y) { return g.nn[x] < g.nn[y]; });
  for (int t = 0; t < 3; ++t) b.n[t] = g.nn[b.axis[t]];
  b.dofs = 3 * b.n[0] * b.n[1] * b.n[2];
  // Largest index distance between two nodes of one element: (1, 1, 1) in band axes.
  const int reach = 1 + b.n[0] + b.n[0] * b.n[1];
  b.bw = std::min(b.dofs - 1, 3 * reach + 2);
  return b;
}
using mg::check_options;
using mg::hardware_threads;

void check_dims(int nelx, int nely, int nelz) {
  require(nelx >= 1, "mgcg nelx", nelx, "elements", "must be >= 1");
  require(nely >= 1, "mgcg nely", nely, "elements", "must be >= 1");
  require(nelz >= 1, "mgcg nelz", nelz, "elements", "must be >= 1");
  const double dofs = 3.0 * (nelx + 1.0) * (nely + 1.0) * (nelz + 1.0);
  require(dofs < 2e9, "mgcg dofs", dofs, "", "must be < 2e9 (32-bit dof indices)");
}

// Memory of one level as the constructor allocates it.
struct LevelBytes {
  std::size_t vectors = 0, stencil = 0, other = 0;
};

// Number of 3N-vectors per level kind (see Level below).
constexpr int kFineVectors = 12;    // x b res d t dinv(2) freemask + u p q f
constexpr int kMiddleVectors = 8;   // x b res d t dinv(2) freemask
constexpr int kCoarsestVectors = 3; // x b freemask

// Inverts the nodal 3x3 block (6 entries 00 11 22 01 12 02 at B[t*N + n]) in place, on the free
// components only (mask m); fixed components get zero rows and columns. With scalar = true
// only the diagonal is kept (point Jacobi).
inline void invert_block(double* B, Index N, Index n, const double m[3], bool scalar) {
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
  const int ra[6] = {0, 1, 2, 0, 1, 0}, rb[6] = {0, 1, 2, 1, 2, 2};
  for (int t = 0; t < 6; ++t) B[t * N + n] = inv[t] * m[ra[t]] * m[rb[t]];
}

// z = B r at node n (B: 6 x N symmetric blocks), returned in z0..z2.
inline void block_mul(const double* B, Index N, Index n, double r0, double r1, double r2,
                      double& z0, double& z1, double& z2) {
  const double b00 = B[n], b11 = B[N + n], b22 = B[2 * N + n];
  const double b01 = B[3 * N + n], b12 = B[4 * N + n], b02 = B[5 * N + n];
  z0 = b00 * r0 + b01 * r1 + b02 * r2;
  z1 = b01 * r0 + b11 * r1 + b12 * r2;
  z2 = b02 * r0 + b12 * r1 + b22 * r2;
}

// Slab partition of a box of cells for race-free scatter: thread t owns cells with coordinate
// along `axis` in [bounds[t], bounds[t+1]); phase 1 runs all but each slab's last layer, phase 2
// the last layers (at least two layers apart), so no two threads ever write the same node.
struct SlabPlan {
  int axis = 2;
  int threads = 1;
  std::vector<int> bounds;
};

// `work`: fine-grid elements the whole partition covers; below kParallelMin, one thread.
SlabPlan make_slab_plan(const std::array<int, 3>& n, int threads, bool allow_axis0, Index work) {
  SlabPlan p;
  if (work < kParallelMin) threads = 1;  // not worth a parallel region
  int best = -1;
  for (int a : {2, 1, 0}) {
    if (a == 0 && !allow_axis0) continue;
    if (best < 0 || n[a] > n[best]) best = a;
  }
  p.axis = best;
  p.threads = std::max(1, std::min(threads, n[best] / 2));
  p.bounds.resize(p.threads + 1);
  for (int t = 0; t <= p.threads; ++t) p.bounds[t] = int(Index(n[best]) * t / p.threads);
  return p;
}

// Calls f(lo, hi) on boxes of cells [lo, hi) per thread and phase as described above.
template <typename F>
void run_slabs(const SlabPlan& p, const std::array<int, 3>& n, F&& f) {
  std::array<int, 3> lo{0, 0, 0};
  if (p.threads == 1) {
    f(lo, n);
    return;
  }
#ifdef _OPENMP
#pragma omp parallel num_threads(p.threads)
  {
    const int t = omp_get_thread_num();
    std::array<int, 3> a{0, 0, 0}, b = n;
    a[p.axis] = p.bounds[t];
    b[p.axis] = p.bounds[t + 1] - 1;
    if (b[p.axis] > a[p.axis]) f(a, b);
#pragma omp barrier
    a[p.axis] = p.bounds[t + 1] - 1;
    b[p.axis] = p.bounds[t + 1];
    f(a, b);
  }
#else
  f(lo, n);
#endif
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// 2. Construction.
// ---------------------------------------------------------------------------------------------

struct Level {
  Grid g;
  std::array<int, 3> fac{1, 1, 1};  // coarsening factors to level + 1
  BigVectorNoInit<double> x, b, res, d, t, freemask;
  BigVectorNoInit<double> dinv;   // smoother's D^-1: 6 x N, nodal 3x3 blocks (00 11 22 01 12 02)
  BigVectorNoInit<float> Af;      // 27-point stencil, [(s*9 + a*3 + b)*N + n] (middle levels)
  BigVectorNoInit<double> Ad;
  std::array<Index, 8> off{};       // node offset of internal local node q
  std::array<Index, 27> soff{};     // node offset of stencil slot s = (dj+1) + 3(di+1) + 9(dk+1)
  double lo = 0, hi = 0;            // Chebyshev interval of D^-1 A
  // Transfer to level + 1: children c of a coarse element and their 8x8 node weights.
  int nchild = 0;
  std::array<std::array<int, 3>, 8> child{};
  std::array<double, 8 * 64> W{};
  // Prolongation (per fine index: c0, c1, w0, w1) and restriction (per coarse index: up to 3
  // fine indices and weights) tables per axis.
  std::array<std::vector<int>, 3> pc0, pc1, rf;
  std::array<std::vector<double>, 3> pw0, pw1, rw;
  std::array<std::vector<int>, 3> rcount;
  BigVectorNoInit<double> tbuf;  // prolongation: coarse columns x 3 x fine rows
  BigVector<double> rbuf;  // restriction: threads x 3 x fine rows
};

struct MgcgHex8Solver::Impl {
  int nelx = 0, nely = 0, nelz = 0;
  MgcgOptions opt;
  int threads = 1;
  std::vector<Level> lev;
  int nlev = 0;  // number of levels; lev[nlev-1] is the coarsest (direct solve)

  // Fine level.
  std::array<double, 576> KE{};      // internal local order, row-major
  std::array<double, 48> KEblock{};   // per local node q: its 3x3 diagonal block (6 entries)
  double fine_lambda_bound = 0;       // lambda_max(D_e^-1 KE) (x 1.001 for rounding)
  std::vector<double> M;             // 8 x 576: P_c^T KE P_c for the children of a level-1 element
  BigVectorNoInit<double> Ep;  // element moduli, padded: [(k*ne1 + i)*nejp + j]
  BigVectorNoInit<char> elem_fixed;  // same layout: element has a fixed dof
  std::vector<Index> fixed;          // internal indices d*N + n of fixed dofs
  BigVectorNoInit<double> u, p, q, f;  // CG vectors (r = lev[0].b, z = lev[0].x)
  SlabPlan fine_plan, top_plan;

  // Coarsest level.
  BandOrder border;
  mg::BandCholesky band;
  std::vector<double> bandvec;
  int pivots_replaced = 0;
  bool moduli_set = false;           // set_moduli() has run: the operators are built
  double setup_seconds = 0;          // of the last set_moduli()

  std::vector<double> scratch;       // per thread: (nlev + 1) * 576

  Impl(int nx, int ny, int nz, const Eigen::Matrix<double, 24, 24>& KE_unitE,
       const std::vector<char>& fixed_dof, const MgcgOptions& o);

  // 3. setup
  void set_moduli(const Eigen::VectorXd& E);
  void build_operators();
  void build_element(int l, int j, int i, int k, double* S);
  void fine_element_matrix(int j, int i, int k, double* K) const;
  void scatter_stencil(int l, int j, int i, int k, const double* K);
  void scatter_band(int j, int i, int k, const double* K);
  void fine_diagonal();
  void invert_blocks(int l);
  void apply_dinv(int l, const double* r, double* z, double scale) const;
  void estimate_eigenvalues();
  double lanczos_lambda_max(int l);

  // 4. operators
  void apply(int l, const double* x, double* y);
  void smooth(int l, bool x_zero, bool need_residual);
  void restrict_residual(int l);
  void prolong_add(int l);
  void vcycle(int l);
  void coarse_solve();

  // vector helpers (over all 3N entries of level l)
  template <typename F>
  void for_all(Index n, F&& f) const;
  double dot(Index n, const double* a, const double* b) const;
};

template <typename F>
void MgcgHex8Solver::Impl::for_all(Index n, F&& f) const {
#ifdef _OPENMP
#pragma omp parallel for num_threads(threads) schedule(static) if (n > 8 * kParallelMin)
#endif
  for (Index i = 0; i < n; ++i) f(i);
}

double MgcgHex8Solver::Impl::dot(Index n, const double* a, const double* b) const {
  double s = 0;
#ifdef _OPENMP
#pragma omp parallel for num_threads(threads) schedule(static) reduction(+ : s) if (n > 8 * kParallelMin)
#endif
  for (Index i = 0; i < n; ++i) s += a[i] * b[i];
  return s;
}

MgcgHex8Solver::Impl::Impl(int nx, int ny, int nz, const Eigen::Matrix<double, 24, 24>& KE_unitE,
                           const std::vector<char>& fixed_dof, const MgcgOptions& o)
    : nelx(nx), nely(ny), nelz(nz), opt(o) {
  threads = o.threads > 0 ? o.threads : hardware_threads();
  // Small grids run on one thread: a CG iteration takes ~1 ms there, and the ~40 thread
  // synchronisations per iteration would cost more than they save.
  if (o.threads == 0 && Index(nx) * ny * nz < kSerialElements) threads = 1;

  // Element stiffness in internal order; it must be symmetric and finite.
  fine_lambda_bound = mg::prepare_element_stiffness(KE_unitE.data(), 8, 3, kTop3dOfInternal, o.block_jacobi, KE.data());
  for (int qn = 0; qn < 8; ++qn) {
    const int ra[6] = {0, 1, 2, 0, 1, 0}, rb[6] = {0, 1, 2, 1, 2, 2};
    for (int t = 0; t < 6; ++t) KEblock[6 * qn + t] = KE[(3 * qn + ra[t]) * 24 + 3 * qn + rb[t]];
  }

  // Every large array is zeroed by all threads: its first touch (page faults, the kernel's
  // page clearing) is most of the construction time of a large grid.
  auto zero = [&](auto& v, Index n) { mg::zero_in_parallel(v, n, threads); };

  // Levels.
  const LevelPlan plan = plan_levels({ny, nx, nz}, o);
  nlev = int(plan.ne.size());
  lev.resize(nlev);
  for (int l = 0; l < nlev; ++l) {
    Level& L = lev[l];
    L.g = make_grid(plan.ne[l]);
    const Index n3 = 3 * L.g.N;
    const bool coarsest = l == nlev - 1;
    zero(L.x, n3);
    zero(L.b, n3);
    zero(L.freemask, n3);
    if (!coarsest) {
      zero(L.res, n3);
      zero(L.d, n3);
      zero(L.t, n3);
      zero(L.dinv, 6 * L.g.N);
      if (l > 0) {
        if (o.float_coarse_stencils) zero(L.Af, 243 * L.g.N);
        else zero(L.Ad, 243 * L.g.N);
      }
    }
    for (int q = 0; q < 8; ++q)
      L.off[q] = (q & 1) + ((q >> 1) & 1) * L.g.si + ((q >> 2) & 1) * L.g.sk;
    for (int s = 0; s < 27; ++s)
      L.soff[s] = (s % 3 - 1) + ((s / 3) % 3 - 1) * L.g.si + (s / 9 - 1) * L.g.sk;
    if (!coarsest) L.fac = plan.fac[l];
  }

  // Transfer tables between level l and l + 1.
  for (int l = 0; l + 1 < nlev; ++l) {
    Level& F = lev[l];
    const Level& C = lev[l + 1];
    F.nchild = 0;
    for (int ck = 0; ck < F.fac[2]; ++ck)
      for (int ci = 0; ci < F.fac[1]; ++ci)
        for (int cj = 0; cj < F.fac[0]; ++cj) {
          const int c = F.nchild++;
          F.child[c] = {cj, ci, ck};
          const int cc[3] = {cj, ci, ck};
          for (int qf = 0; qf < 8; ++qf)
            for (int qc = 0; qc < 8; ++qc)
              F.W[c * 64 + qf * 8 + qc] = mg::child_node_weight(3, F.fac.data(), cc, qf, qc);
        }
    for (int a = 0; a < 3; ++a) {
      mg::AxisTransfer t = mg::make_axis_transfer(F.g.nn[a], C.g.nn[a], F.fac[a]);
      F.pc0[a] = std::move(t.pc0); F.pc1[a] = std::move(t.pc1);
      F.pw0[a] = std::move(t.pw0); F.pw1[a] = std::move(t.pw1);
      F.rf[a] = std::move(t.rf); F.rw[a] = std::move(t.rw); F.rcount[a] = std::move(t.rcount);
    }
    zero(F.tbuf, Index(C.g.nn[1]) * C.g.nn[2] * 3 * F.g.nn[0]);
    F.rbuf.assign(std::size_t(threads) * 3 * F.g.nn[0], 0.0);
  }

  // Fine level: padded moduli, fixed dofs, CG vectors.
  Level& L0 = lev[0];
  const Grid& g0 = L0.g;
  const Index n3 = 3 * g0.N;
  const Index ne_padded = Index(g0.ne[1]) * g0.ne[2] * g0.nejp;
  zero(Ep, ne_padded);
  zero(elem_fixed, ne_padded);
  zero(u, n3); zero(p, n3); zero(q, n3); zero(f, n3);
  const Index ny1 = ny + 1, nxy = Index(nx + 1) * (ny + 1);
  auto internal = [&](int j, int i, int k, int d) { return d * g0.N + g0.node(j, i, k); };
  auto external = [&](int j, int i, int k, int d) { return 3 * (k * nxy + i * ny1 + j) + d; };
#ifdef _OPENMP
#pragma omp parallel for num_threads(threads) schedule(static)
#endif
  for (int k = 0; k <= nz; ++k)
    for (int i = 0; i <= nx; ++i)
      for (int j = 0; j <= ny; ++j)
        for (int d = 0; d < 3; ++d)
          if (!fixed_dof[external(j, i, k, d)]) L0.freemask[internal(j, i, k, d)] = 1.0;
  for (int k = 0; k <= nz; ++k)
    for (int i = 0; i <= nx; ++i)
      for (int j = 0; j <= ny; ++j)
        for (int d = 0; d < 3; ++d)
          if (fixed_dof[external(j, i, k, d)]) fixed.push_back(internal(j, i, k, d));
#ifdef _OPENMP
#pragma omp parallel for num_threads(threads) schedule(static)
#endif
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) {
        bool any = false;
        for (int qn = 0; qn < 8; ++qn)
          for (int d = 0; d < 3; ++d)
            any = any || L0.freemask[d * g0.N + g0.node(j, i, k) + L0.off[qn]] == 0.0;
        elem_fixed[(Index(k) * g0.ne[1] + i) * g0.nejp + j] = any;
      }

  // Level-1 element matrices of unconstrained children: M_c = P_c^T KE P_c.
  if (nlev >= 2) {
    M.assign(8 * 576, 0.0);
    std::array<double, 576> T{};
    for (int c = 0; c < L0.nchild; ++c)
      mg::galerkin_accumulate(KE.data(), L0.W.data() + c * 64, M.data() + c * 576, T.data());
  }

  // Coarsest level.
  const Level& Lc = lev[nlev - 1];
  border = make_band_order(Lc.g);
  band = mg::BandCholesky(border.dofs, border.bw);
  bandvec.assign(border.dofs, 0.0);

  // Thread plans and scratch.
  fine_plan = make_slab_plan(g0.ne, threads, /*allow_axis0=*/false, g0.elements_real());
  top_plan = make_slab_plan(Lc.g.ne, threads, /*allow_axis0=*/true, g0.elements_real());
  scratch.assign(std::size_t(std::max(fine_plan.threads, top_plan.threads)) * (nlev + 1) * 576, 0.0);
}

// ---------------------------------------------------------------------------------------------
// 3. Per-solve setup.
// ---------------------------------------------------------------------------------------------

void MgcgHex8Solver::Impl::set_moduli(const Eigen::VectorXd& E) {
  const Grid& g = lev[0].g;
  for (int k = 0; k < nelz; ++k)
    for (int i = 0; i < nelx; ++i) {
      const Index src = (Index(k) * nelx + i) * nely;
      double* dst = Ep.data() + (Index(k) * g.ne[1] + i) * g.nejp;
      for (int j = 0; j < nely; ++j) dst[j] = E[src + j];
    }
}

void MgcgHex8Solver::Impl::fine_element_matrix(int j, int i, int k, double* K) const {
  const Level& L0 = lev[0];
  const Index e = (Index(k) * L0.g.ne[1] + i) * L0.g.nejp + j;
  const double E = Ep[e];
  for (int t = 0; t < 576; ++t) K[t] = E * KE[t];
  if (!elem_fixed[e]) return;
  const Index n0 = L0.g.node(j, i, k);
  double m[24];
  for (int qn = 0; qn < 8; ++qn)
    for (int d = 0; d < 3; ++d) m[3 * qn + d] = L0.freemask[d * L0.g.N + n0 + L0.off[qn]];
  for (int r = 0; r < 24; ++r)
    for (int c = 0; c < 24; ++c) K[r * 24 + c] *= m[r] * m[c];
}

void MgcgHex8Solver::Impl::build_element(int l, int j, int i, int k, double* S) {
  double* K = S + std::size_t(l) * 576;
  double* T = S + std::size_t(nlev) * 576;
  if (l == 0) {
    fine_element_matrix(j, i, k, K);
    return;
  }
  std::fill(K, K + 576, 0.0);
  const Level& F = lev[l - 1];
  for (int c = 0; c < F.nchild; ++c) {
    const int cj = j * F.fac[0] + F.child[c][0];
    const int ci = i * F.fac[1] + F.child[c][1];
    const int ck = k * F.fac[2] + F.child[c][2];
    if (cj >= F.g.ne[0] || ci >= F.g.ne[1] || ck >= F.g.ne[2]) continue;  // overhang
    if (l == 1) {
      const Index e = (Index(ck) * F.g.ne[1] + ci) * F.g.nejp + cj;
      if (!elem_fixed[e]) {
        mg::axpy576(Ep[e], M.data() + c * 576, K);
      } else {
        double* Kc = S;  // level-0 slot
        fine_element_matrix(cj, ci, ck, Kc);
        mg::galerkin_accumulate(Kc, F.W.data() + c * 64, K, T);
      }
    } else {
      build_element(l - 1, cj, ci, ck, S);
      const double* Kc = S + std::size_t(l - 1) * 576;
      scatter_stencil(l - 1, cj, ci, ck, Kc);
      mg::galerkin_accumulate(Kc, F.W.data() + c * 64, K, T);
    }
  }
  // Exact symmetry, so that the stored operator (float or double) is exactly symmetric.
  for (int r = 0; r < 24; ++r)
    for (int c = r + 1; c < 24; ++c) {
      const double s = 0.5 * (K[r * 24 + c] + K[c * 24 + r]);
      K[r * 24 + c] = K[c * 24 + r] = s;
    }
}

void MgcgHex8Solver::Impl::scatter_stencil(int l, int j, int i, int k, const double* K) {
  Level& L = lev[l];
  const Index N = L.g.N;
  const Index n0 = L.g.node(j, i, k);
  for (int qa = 0; qa < 8; ++qa) {
    const Index na = n0 + L.off[qa];
    for (int qb = 0; qb < 8; ++qb) {
      const int s = ((qb & 1) - (qa & 1) + 1) + 3 * (((qb >> 1) & 1) - ((qa >> 1) & 1) + 1) +
                    9 * (((qb >> 2) & 1) - ((qa >> 2) & 1) + 1);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) {
          const double v = K[(3 * qa + a) * 24 + 3 * qb + b];
          const Index idx = (Index(s) * 9 + a * 3 + b) * N + na;
          if (!L.Af.empty()) L.Af[idx] += float(v);
          else L.Ad[idx] += v;
        }
    }
  }
}

void MgcgHex8Solver::Impl::scatter_band(int j, int i, int k, const double* K) {
  int rows[24];
  for (int qn = 0; qn < 8; ++qn) {
    const int base = border.index(j + (qn & 1), i + ((qn >> 1) & 1), k + ((qn >> 2) & 1));
    for (int d = 0; d < 3; ++d) rows[3 * qn + d] = base + d;
  }
  for (int r = 0; r < 24; ++r)
    for (int c = 0; c < 24; ++c)
      if (rows[r] >= rows[c]) band.add_lower(rows[r], rows[c], K[r * 24 + c]);
}

void MgcgHex8Solver::Impl::fine_diagonal() {
  Level& L0 = lev[0];
  const Grid& g = L0.g;
  double* B = L0.dinv.data();
  for_all(6 * g.N, [&](Index n) { B[n] = 0.0; });
  run_slabs(fine_plan, g.ne, [&](std::array<int, 3> lo, std::array<int, 3> hi) {
    for (int k = lo[2]; k < hi[2]; ++k)
      for (int i = lo[1]; i < hi[1]; ++i)
        mg::hex8_block_diag_column(KEblock.data(), Ep.data() + (Index(k) * g.ne[1] + i) * g.nejp,
                                   B, g.N, g.nejp / kBatch, L0.off.data(), g.node(0, i, k));
  });
  invert_blocks(0);
}

void MgcgHex8Solver::Impl::invert_blocks(int l) {
  Level& L = lev[l];
  const Index N = L.g.N;
  double* B = L.dinv.data();
  const double* fm = L.freemask.data();
  const bool scalar = !opt.block_jacobi;
  for_all(N, [&](Index n) {
    const double m[3] = {fm[n], fm[N + n], fm[2 * N + n]};
    invert_block(B, N, n, m, scalar);
  });
}

void MgcgHex8Solver::Impl::build_operators() {
  // Zero the assembled operators.
  for (int l = 1; l + 1 < nlev; ++l) {
    Level& L = lev[l];
    if (!L.Af.empty()) {
      float* a = L.Af.data();
      for_all(Index(L.Af.size()), [&](Index n) { a[n] = 0.0f; });
    } else {
      double* a = L.Ad.data();
      for_all(Index(L.Ad.size()), [&](Index n) { a[n] = 0.0; });
    }
  }
  band.zero();

  // Galerkin operators, one coarsest element's tree at a time (slabs keep scatters race-free).
  const int top = nlev - 1;
  const Grid& gc = lev[top].g;
  run_slabs(top_plan, gc.ne, [&](std::array<int, 3> lo, std::array<int, 3> hi) {
    int tid = 0;
#ifdef _OPENMP
    tid = omp_in_parallel() ? omp_get_thread_num() : 0;
#endif
    double* S = scratch.data() + std::size_t(tid) * (nlev + 1) * 576;
    for (int k = lo[2]; k < hi[2]; ++k)
      for (int i = lo[1]; i < hi[1]; ++i)
        for (int j = lo[0]; j < hi[0]; ++j) {
          build_element(top, j, i, k, S);
          scatter_band(j, i, k, S + std::size_t(top) * 576);
        }
  });

  // Diagonal blocks and free masks of the middle levels (a dof whose row is exactly 0 is fixed).
  for (int l = 1; l + 1 < nlev; ++l) {
    Level& L = lev[l];
    const Index N = L.g.N;
    double* B = L.dinv.data();
    double* fm = L.freemask.data();
    const float* af = L.Af.empty() ? nullptr : L.Af.data();
    const double* ad = L.Ad.empty() ? nullptr : L.Ad.data();
    const int ra[6] = {0, 1, 2, 0, 1, 0}, rb[6] = {0, 1, 2, 1, 2, 2};
    for_all(N, [&](Index n) {
      for (int t = 0; t < 6; ++t) {
        const Index c = (13 * 9 + ra[t] * 3 + rb[t]) * N + n;
        B[t * N + n] = af ? double(af[c]) : ad[c];
      }
      for (int a = 0; a < 3; ++a) fm[a * N + n] = B[a * N + n] > 0 ? 1.0 : 0.0;
    });
    invert_blocks(l);
  }
  if (nlev > 1) fine_diagonal();

  // Coarsest: rows that are exactly 0 (all fine images fixed) become identity rows. (If the
  // coarsest is the fine grid, its mask stays the user's fixed dofs, which are those rows.)
  Level& Lc = lev[top];
  const Grid& g = Lc.g;
  for (int k = 0; k < g.nn[2]; ++k)
    for (int i = 0; i < g.nn[1]; ++i)
      for (int j = 0; j < g.nn[0]; ++j)
        for (int d = 0; d < 3; ++d) {
          const int r = border.index(j, i, k) + d;
          const bool free_dof = band.diagonal(r) > 0;
          if (!free_dof) band.set_diagonal(r, 1.0);
          if (top > 0) Lc.freemask[d * g.N + g.node(j, i, k)] = free_dof ? 1.0 : 0.0;
        }
  pivots_replaced = band.factorize();
}

void MgcgHex8Solver::Impl::apply_dinv(int l, const double* r, double* z, double scale) const {
  const Level& L = lev[l];
  const Index N = L.g.N;
  const double* B = L.dinv.data();
  for_all(N, [&](Index n) {
    double z0, z1, z2;
    block_mul(B, N, n, r[n], r[N + n], r[2 * N + n], z0, z1, z2);
    z[n] = scale * z0;
    z[N + n] = scale * z1;
    z[2 * N + n] = scale * z2;
  });
}

double MgcgHex8Solver::Impl::lanczos_lambda_max(int l) {
  Level& L = lev[l];
  return mg::lanczos_lambda_max(
      3 * L.g.N, kLanczosSteps, L.res.data(), L.d.data(), L.t.data(), L.x.data(), L.freemask.data(), threads,
      8 * kParallelMin, [&](const double* x, double* y) { apply(l, x, y); },
      [&](const double* r, double* z) { apply_dinv(l, r, z, 1.0); });
}

void MgcgHex8Solver::Impl::estimate_eigenvalues() {
  for (int l = 0; l + 1 < nlev; ++l) {
    Level& L = lev[l];
    // Fine level: the element bound lambda_max(D^-1 A) <= max_e lambda_max(D_e^-1 KE_e) (A and D
    // are sums of element terms E_e KE and E_e D_e; masking fixed dofs takes principal
    // submatrices, which can only lower it), independent of E: no Lanczos needed.
    // Coarse levels: 10 Lanczos steps, times 1.1.
    L.hi = l == 0 ? fine_lambda_bound : kLambdaSafety * lanczos_lambda_max(l);
    L.lo = L.hi / opt.chebyshev_ratio;
  }
}

// ---------------------------------------------------------------------------------------------
// 4. Operators, smoother, transfers, V-cycle.
// ---------------------------------------------------------------------------------------------

void MgcgHex8Solver::Impl::apply(int l, const double* x, double* y) {
  Level& L = lev[l];
  const Grid& g = L.g;
  if (l == 0) {
    for_all(3 * g.N, [&](Index n) { y[n] = 0.0; });
    run_slabs(fine_plan, g.ne, [&](std::array<int, 3> lo, std::array<int, 3> hi) {
      for (int k = lo[2]; k < hi[2]; ++k)
        for (int i = lo[1]; i < hi[1]; ++i)
          mg::hex8_apply_column(KE.data(), Ep.data() + (Index(k) * g.ne[1] + i) * g.nejp, x, y,
                                g.N, g.nejp / kBatch, L.off.data(), g.node(0, i, k));
    });
    for (Index idx : fixed) y[idx] = 0.0;
    return;
  }
  const Index ncol = Index(g.nn[1]) * g.nn[2];
  const int nb = g.njp / kBatch;
  const float* af = L.Af.empty() ? nullptr : L.Af.data();
  const double* ad = L.Ad.empty() ? nullptr : L.Ad.data();
#ifdef _OPENMP
#pragma omp parallel for num_threads(threads) schedule(static) if (g.nodes_real() > kParallelMin)
#endif
  for (Index c = 0; c < ncol; ++c) {
    const int i = int(c % g.nn[1]), k = int(c / g.nn[1]);
    if (af) mg::stencil_apply_column<float>(af, x, y, g.N, nb, L.soff.data(), g.node(0, i, k));
    else mg::stencil_apply_column<double>(ad, x, y, g.N, nb, L.soff.data(), g.node(0, i, k));
  }
}

// Chebyshev smoothing of A x = b on level l (Saad, Iterative Methods for Sparse Linear Systems,
// 2nd ed., Alg. 12.1, preconditioned by D^-1). res holds b - A x on entry unless x_zero, and on
// exit if need_residual.
void MgcgHex8Solver::Impl::smooth(int l, bool x_zero, bool need_residual) {
  Level& L = lev[l];
  const Index N = L.g.N;
  double *x = L.x.data(), *res = L.res.data(), *d = L.d.data(), *t = L.t.data();
  const double* b = L.b.data();
  const double* B = L.dinv.data();
  const double theta = 0.5 * (L.hi + L.lo), delta = 0.5 * (L.hi - L.lo), sigma = theta / delta;
  double rho = 1.0 / sigma;
  // d = D^-1 res / theta; x += d (x = d when starting from 0).
  mg::parallel_chunks(N, threads, 8 * kParallelMin, [&](Index lo, Index hi) {
    mg::hex8_cheb_first(B, b, res, d, x, N, lo, hi, theta, x_zero);
    return 0.0;
  });
  const int k = opt.smoother_degree;
  for (int it = 1; it <= k; ++it) {
    if (it == k && !need_residual) break;
    apply(l, d, t);
    if (it == k) {
      for_all(3 * N, [&](Index n) { res[n] -= t[n]; });
      break;
    }
    const double rho_new = 1.0 / (2.0 * sigma - rho);
    const double c1 = rho_new * rho, c2 = 2.0 * rho_new / delta;
    mg::parallel_chunks(N, threads, 8 * kParallelMin, [&](Index lo, Index hi) {
      mg::hex8_cheb_step(B, t, res, d, x, N, lo, hi, c1, c2);
      return 0.0;
    });
    rho = rho_new;
  }
}

// b_coarse = mask * P^T res, separably: per coarse column (I, K), first the weighted sum of its
// (up to 9) fine columns, whole columns at a time (contiguous: vectorised), then down the rows
// (up to three fine rows per coarse row).
void MgcgHex8Solver::Impl::restrict_residual(int l) {
  Level& F = lev[l];
  Level& C = lev[l + 1];
  const Grid &gf = F.g, &gc = C.g;
  const Index ncol = Index(gc.nn[1]) * gc.nn[2];
  const double* r = F.res.data();
  double* b = C.b.data();
  const double* fm = C.freemask.data();
  const int nf0 = gf.nn[0];
#ifdef _OPENMP
#pragma omp parallel for num_threads(threads) schedule(static) if (gc.nodes_real() > kParallelMin)
#endif
  for (Index cc = 0; cc < ncol; ++cc) {
    int tid = 0;
#ifdef _OPENMP
    tid = omp_in_parallel() ? omp_get_thread_num() : 0;
#endif
    double* col = F.rbuf.data() + std::size_t(tid) * 3 * nf0;
    const int I = int(cc % gc.nn[1]), K = int(cc / gc.nn[1]);
    bool first = true;
    for (int tk = 0; tk < F.rcount[2][K]; ++tk) {
      const int fk = F.rf[2][3 * K + tk];
      const double wk = F.rw[2][3 * K + tk];
      for (int ti = 0; ti < F.rcount[1][I]; ++ti) {
        const int fi = F.rf[1][3 * I + ti];
        const double w = wk * F.rw[1][3 * I + ti];
        const Index n0 = gf.node(0, fi, fk);
        for (int d = 0; d < 3; ++d) {
          double* c = col + d * nf0;
          const double* rs = r + d * gf.N + n0;
          if (first)
            for (int j = 0; j < nf0; ++j) c[j] = w * rs[j];
          else
            for (int j = 0; j < nf0; ++j) c[j] += w * rs[j];
        }
        first = false;
      }
    }
    const Index m0 = gc.node(0, I, K);
    for (int J = 0; J < gc.nn[0]; ++J) {
      double s0 = 0, s1 = 0, s2 = 0;
      for (int tj = 0; tj < F.rcount[0][J]; ++tj) {
        const int fj = F.rf[0][3 * J + tj];
        const double w = F.rw[0][3 * J + tj];
        s0 += w * col[fj];
        s1 += w * col[nf0 + fj];
        s2 += w * col[2 * nf0 + fj];
      }
      const Index m = m0 + J;
      b[m] = s0 * fm[m];
      b[gc.N + m] = s1 * fm[gc.N + m];
      b[2 * gc.N + m] = s2 * fm[2 * gc.N + m];
    }
  }
}

// t = mask * P x_coarse; x += t; res -= A t. P separably: every coarse column interpolated down
// the fine rows once (tbuf), then each fine column is the weighted sum of its (up to four) parent
// columns, contiguous and vectorised.
void MgcgHex8Solver::Impl::prolong_add(int l) {
  Level& F = lev[l];
  const Level& C = lev[l + 1];
  const Grid &gf = F.g, &gc = C.g;
  const double* xc = C.x.data();
  double* t = F.t.data();
  const double* fm = F.freemask.data();
  const int nf0 = gf.nn[0];
  double* cb = F.tbuf.data();
  const int* pj0 = F.pc0[0].data();
  const int* pj1 = F.pc1[0].data();
  const double* wj0 = F.pw0[0].data();
  const double* wj1 = F.pw1[0].data();
  const Index nccol = Index(gc.nn[1]) * gc.nn[2];
#ifdef _OPENMP
#pragma omp parallel num_threads(threads) if (gf.nodes_real() > kParallelMin)
#endif
  {
#ifdef _OPENMP
#pragma omp for schedule(static)
#endif
    for (Index cc = 0; cc < nccol; ++cc) {
      const int I = int(cc % gc.nn[1]), K = int(cc / gc.nn[1]);
      for (int d = 0; d < 3; ++d) {
        const double* x = xc + d * gc.N + gc.node(0, I, K);
        double* o = cb + (std::size_t(cc) * 3 + d) * nf0;
        for (int j = 0; j < nf0; ++j) o[j] = wj0[j] * x[pj0[j]] + wj1[j] * x[pj1[j]];
      }
    }
    const Index ncol = Index(gf.nn[1]) * gf.nn[2];
#ifdef _OPENMP
#pragma omp for schedule(static)
#endif
    for (Index col = 0; col < ncol; ++col) {
      const int i = int(col % gf.nn[1]), k = int(col / gf.nn[1]);
      const Index c00 = F.pc0[1][i] + Index(F.pc0[2][k]) * gc.nn[1], c10 = F.pc1[1][i] + Index(F.pc0[2][k]) * gc.nn[1];
      const Index c01 = F.pc0[1][i] + Index(F.pc1[2][k]) * gc.nn[1], c11 = F.pc1[1][i] + Index(F.pc1[2][k]) * gc.nn[1];
      const double wi0 = F.pw0[1][i], wi1 = F.pw1[1][i], wk0 = F.pw0[2][k], wk1 = F.pw1[2][k];
      const double w00 = wk0 * wi0, w10 = wk0 * wi1, w01 = wk1 * wi0, w11 = wk1 * wi1;
      const Index n0 = gf.node(0, i, k);
      for (int d = 0; d < 3; ++d) {
        const double* a00 = cb + (std::size_t(c00) * 3 + d) * nf0;
        const double* a10 = cb + (std::size_t(c10) * 3 + d) * nf0;
        const double* a01 = cb + (std::size_t(c01) * 3 + d) * nf0;
        const double* a11 = cb + (std::size_t(c11) * 3 + d) * nf0;
        double* td = t + d * gf.N + n0;
        const double* md = fm + d * gf.N + n0;
        for (int j = 0; j < nf0; ++j) td[j] = (w00 * a00[j] + w10 * a10[j] + w01 * a01[j] + w11 * a11[j]) * md[j];
      }
    }
  }
  const Index n3 = 3 * gf.N;
  double* d = F.d.data();
  apply(l, t, d);
  double *x = F.x.data(), *res = F.res.data();
  for_all(n3, [&](Index n) {
    x[n] += t[n];
    res[n] -= d[n];
  });
}

void MgcgHex8Solver::Impl::coarse_solve() {
  Level& C = lev[nlev - 1];
  const Grid& g = C.g;
  for (int k = 0; k < g.nn[2]; ++k)
    for (int i = 0; i < g.nn[1]; ++i)
      for (int j = 0; j < g.nn[0]; ++j) {
        const int r = border.index(j, i, k);
        const Index n = g.node(j, i, k);
        for (int d = 0; d < 3; ++d) bandvec[r + d] = C.b[d * g.N + n] * C.freemask[d * g.N + n];
      }
  band.solve(bandvec.data());
  for (int k = 0; k < g.nn[2]; ++k)
    for (int i = 0; i < g.nn[1]; ++i)
      for (int j = 0; j < g.nn[0]; ++j) {
        const int r = border.index(j, i, k);
        const Index n = g.node(j, i, k);
        for (int d = 0; d < 3; ++d) C.x[d * g.N + n] = bandvec[r + d] * C.freemask[d * g.N + n];
      }
}

void MgcgHex8Solver::Impl::vcycle(int l) {
  if (l == nlev - 1) {
    coarse_solve();
    return;
  }
  smooth(l, /*x_zero=*/true, /*need_residual=*/true);
  restrict_residual(l);
  vcycle(l + 1);
  prolong_add(l);
  smooth(l, /*x_zero=*/false, /*need_residual=*/false);
}

// ---------------------------------------------------------------------------------------------
// 5. Public API and CG.
// ---------------------------------------------------------------------------------------------

MgcgHex8Solver::MgcgHex8Solver(int nelx, int nely, int nelz,
                               const Eigen::Matrix<double, 24, 24>& KE_unitE,
                               const std::vector<char>& fixed_dof, MgcgOptions options) {
  check_dims(nelx, nely, nelz);
  check_options(options);
  const std::size_t ndof = std::size_t(3) * (nelx + 1) * (nely + 1) * (nelz + 1);
  if (fixed_dof.size() != ndof) {
    std::ostringstream m;
    m << "mgcg fixed_dof: size " << fixed_dof.size() << ", expected 3*(nelx+1)*(nely+1)*(nelz+1) = "
      << ndof;
    throw InputError(m.str());
  }
  mg::check_memory(estimate_memory_bytes(nelx, nely, nelz, options),
                   "mgcg grid " + std::to_string(nelx) + "x" + std::to_string(nely) + "x" + std::to_string(nelz));
  impl_ = std::make_unique<Impl>(nelx, nely, nelz, KE_unitE, fixed_dof, options);
}

MgcgHex8Solver::~MgcgHex8Solver() = default;
MgcgHex8Solver::MgcgHex8Solver(MgcgHex8Solver&&) noexcept = default;
MgcgHex8Solver& MgcgHex8Solver::operator=(MgcgHex8Solver&&) noexcept = default;

int MgcgHex8Solver::levels() const { return impl_->nlev; }
int MgcgHex8Solver::threads() const { return impl_->threads; }

std::array<int, 3> MgcgHex8Solver::level_elements(int l) const {
  require(l >= 0 && l < impl_->nlev, "mgcg level", l, "", "must be in 0..levels()-1");
  const auto& ne = impl_->lev[l].g.ne;
  return {ne[1], ne[0], ne[2]};
}

std::size_t MgcgHex8Solver::estimate_memory_bytes(int nelx, int nely, int nelz, MgcgOptions o) {
  check_dims(nelx, nely, nelz);
  check_options(o);
  const LevelPlan plan = plan_levels({nely, nelx, nelz}, o);
  const int nlev = int(plan.ne.size());
  const int threads = o.threads > 0 ? o.threads : hardware_threads();
  std::size_t bytes = 0;
  for (int l = 0; l < nlev; ++l) {
    const Grid g = make_grid(plan.ne[l]);
    const std::size_t v = std::size_t(3) * g.N * sizeof(double);
    if (l == 0 && nlev > 1) bytes += kFineVectors * v;
    else if (l == 0) bytes += (kCoarsestVectors + 4) * v;
    else if (l + 1 < nlev) bytes += kMiddleVectors * v;
    else bytes += kCoarsestVectors * v;
    if (l > 0 && l + 1 < nlev)
      bytes += std::size_t(243) * g.N * (o.float_coarse_stencils ? sizeof(float) : sizeof(double));
    if (l + 1 < nlev) {  // transfer buffers (tbuf, rbuf)
      const Grid gn = make_grid(plan.ne[l + 1]);
      bytes += (std::size_t(gn.nn[1]) * gn.nn[2] + threads) * 3 * g.nn[0] * sizeof(double);
    }
    if (l == 0) {
      const std::size_t ecount = std::size_t(g.ne[1]) * g.ne[2] * g.nejp;
      bytes += ecount * (sizeof(double) + sizeof(char));
      // Fixed-dof list: counted for supports on the largest face (8 bytes per fixed dof).
      const std::size_t face = std::size_t(std::max({g.nn[0] * g.nn[1], g.nn[1] * g.nn[2],
                                                     g.nn[0] * g.nn[2]}));
      bytes += 3 * face * sizeof(Index);
    }
    if (l == nlev - 1) {
      const BandOrder b = make_band_order(g);
      bytes += mg::BandCholesky::storage_bytes(b.dofs, b.bw) + std::size_t(b.dofs) * sizeof(double);
    }
  }
  bytes += std::size_t(threads) * (nlev + 1) * 576 * sizeof(double) + 8 * 576 * sizeof(double);
  return bytes;
}

MgcgStats MgcgHex8Solver::solve(const Eigen::VectorXd& E_element, const Eigen::VectorXd& fext,
                                Eigen::VectorXd& uext) {
  const auto t0 = Clock::now();
  const Impl& S = *impl_;
  const Index nel = Index(S.nelx) * S.nely * S.nelz;
  const Index ndof = 3 * Index(S.nelx + 1) * (S.nely + 1) * (S.nelz + 1);
  mg::check_solve_inputs(E_element, nel, "nelx*nely*nelz", fext, ndof, "3*(nelx+1)*(nely+1)*(nelz+1)", uext);
  set_moduli(E_element);
  MgcgStats st = solve(fext, uext);
  st.solve_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return st;
}

void MgcgHex8Solver::set_moduli(const Eigen::VectorXd& E_element) {
  Impl& S = *impl_;
  const auto t0 = Clock::now();
  mg::check_moduli(E_element, Index(S.nelx) * S.nely * S.nelz, "nelx*nely*nelz");
  // Moduli, Galerkin operators, diagonals, coarsest factorisation, eigenvalue estimates.
  S.set_moduli(E_element);
  S.build_operators();
  S.estimate_eigenvalues();
  S.setup_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  S.moduli_set = true;
}

MgcgStats MgcgHex8Solver::solve(const Eigen::VectorXd& fext, Eigen::VectorXd& uext) {
  Impl& S = *impl_;
  const auto t0 = Clock::now();
  if (!S.moduli_set) throw InputError("mgcg: solve(f, u) before set_moduli(E)");
  const Index ndof = 3 * Index(S.nelx + 1) * (S.nely + 1) * (S.nelz + 1);
  const bool warm = mg::check_rhs(fext, ndof, "3*(nelx+1)*(nely+1)*(nelz+1)", uext);

  MgcgStats st;
  st.levels = S.nlev;
  st.coarse_pivots_replaced = S.pivots_replaced;
  st.setup_seconds = S.setup_seconds;

  // Load f and u into the internal layout (fixed dofs 0).
  Level& L0 = S.lev[0];
  const Grid& g = L0.g;
  const Index n3 = 3 * g.N;
  const Index ny1 = S.nely + 1, nxy = Index(S.nelx + 1) * (S.nely + 1);
  double *u = S.u.data(), *f = S.f.data(), *r = L0.b.data(), *z = L0.x.data();
  double *p = S.p.data(), *q = S.q.data();
  const double* fm = L0.freemask.data();
  std::fill(S.u.begin(), S.u.end(), 0.0);
  std::fill(S.f.begin(), S.f.end(), 0.0);
#ifdef _OPENMP
#pragma omp parallel for num_threads(S.threads) schedule(static)
#endif
  for (int k = 0; k <= S.nelz; ++k)
    for (int i = 0; i <= S.nelx; ++i)
      for (int j = 0; j <= S.nely; ++j) {
        const Index ext = 3 * (k * nxy + i * ny1 + j);
        const Index n = g.node(j, i, k);
        for (int d = 0; d < 3; ++d) {
          f[d * g.N + n] = fext[ext + d] * fm[d * g.N + n];
          if (warm) u[d * g.N + n] = uext[ext + d] * fm[d * g.N + n];
        }
      }

  const double fnorm = std::sqrt(S.dot(n3, f, f));
  if (fnorm == 0) {
    uext.setZero(ndof);
    st.converged = true;
    st.solve_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return st;
  }
  // Preconditioned CG (mg/common.hpp), r = lev[0].b, z = lev[0].x.
  const mg::PcgResult cg = mg::pcg(
      n3, u, f, r, z, p, q, S.opt.rtol * fnorm, S.opt.max_iterations, S.threads, 8 * kParallelMin,
      [&](const double* x, double* y) { S.apply(0, x, y); }, [&]() { S.vcycle(0); });
  st.iterations = cg.iterations;
  st.relative_residual = cg.rnorm / fnorm;
  st.converged = cg.rnorm <= S.opt.rtol * fnorm;

  // Write u back in top3d layout.
  uext.resize(ndof);
#ifdef _OPENMP
#pragma omp parallel for num_threads(S.threads) schedule(static)
#endif
  for (int k = 0; k <= S.nelz; ++k)
    for (int i = 0; i <= S.nelx; ++i)
      for (int j = 0; j <= S.nely; ++j) {
        const Index ext = 3 * (k * nxy + i * ny1 + j);
        const Index n = g.node(j, i, k);
        for (int d = 0; d < 3; ++d) uext[ext + d] = u[d * g.N + n];
      }
  st.solve_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return st;
}

}  // namespace blue::topopt
