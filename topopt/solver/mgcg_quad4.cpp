// Multigrid-preconditioned CG for Q4 plane elasticity on a structured grid (the 2D sibling of
// mgcg_hex8.cpp; method and numbering in the header). Steps in order:
//   1. level plan and grid layout   2. construction (all allocation)   3. per-solve setup
//   (Galerkin operators, diagonals, coarsest factorisation, eigenvalue estimates)
//   4. operators, smoother, transfers, V-cycle   5. public API and CG (mg/common.hpp).
//
// Measured on mbb (AMD EPYC, AVX-512, one thread), which fixed the choices below:
//   - fine operator: matrix-free 64 multiply-adds per node beats the assembled double 9-point
//     stencil (36 per node but 288 B of coefficients per node, rebuilt every solve);
//   - coarse_work = 2e5 (coarsest level of a few hundred dofs): fewer levels cost more in the
//     coarse factorisation than they save in CG iterations.
#include "topopt/solver/mgcg_quad4.hpp"

#include "core/big_vector.hpp"
#include "core/input_error.hpp"
#include "topopt/solver/mg/band_cholesky.hpp"
#include "topopt/solver/mg/common.hpp"
#include "topopt/solver/mg/quad4_kernels.hpp"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace blue::topopt {
namespace {

using mg::Index;
using Clock = std::chrono::steady_clock;

constexpr int kBatch = 8;                 // SIMD batch of the kernels (doubles)
constexpr int kLanczosSteps = 10;         // eigenvalue estimate of D^-1 A per coarse level and solve
constexpr double kLambdaSafety = 1.1;     // Chebyshev upper bound = 1.1 x Lanczos estimate
constexpr Index kParallelMin = 16384;     // loops over fewer vector entries run on one thread
constexpr Index kSerialElements = 20000;  // grids with fewer elements run on one thread

// top88 local node (0 LL, 1 LR, 2 UR, 3 UL) of internal local node q = dj + 2 di, where dj is
// the offset down the rows (row 0 = top) and di along x from the element's top-left node.
constexpr int kTop88OfInternal[4] = {3, 0, 2, 1};

Index round_up(Index v, Index m) { return (v + m - 1) / m * m; }

// ---------------------------------------------------------------------------------------------
// 1. Level plan and grid layout. Internal axis 0 = top88 row j (from the top, fastest), 1 = x.
// ---------------------------------------------------------------------------------------------

struct Grid2 {
  std::array<int, 2> ne{}, nn{};
  Index L = 0, margin = 0, N = 0, begin = 0, end = 0;
  Index node(int j, int i) const { return margin + j + Index(i) * L; }
};

Grid2 make_grid(const std::array<int, 2>& ne) {
  Grid2 g;
  g.ne = ne;
  g.nn = {ne[0] + 1, ne[1] + 1};
  g.L = g.nn[0] + 1;  // one zero slot between columns
  g.margin = round_up(g.L + 2 + kBatch, Index(kBatch));
  g.begin = g.margin;
  g.end = round_up(g.margin + g.L * g.nn[1], Index(kBatch));
  g.N = g.end + g.margin;
  return g;
}

struct LevelPlan {
  std::vector<std::array<int, 2>> ne;   // per level, internal axes
  std::vector<std::array<int, 2>> fac;  // level l -> l+1 coarsening factor per axis (1 or 2)
};

// Banded factorisation work of a grid's dofs (dofs x bandwidth^2) in the band order below.
double band_work(const std::array<int, 2>& ne) {
  const double n0 = std::min(ne[0], ne[1]) + 1.0, n1 = std::max(ne[0], ne[1]) + 1.0;
  const double bw = 2 * (1 + n0) + 1;
  return 2 * n0 * n1 * bw * bw;
}

LevelPlan plan_levels(const std::array<int, 2>& ne0, const MgcgOptions& o) {
  LevelPlan p;
  p.ne.push_back(ne0);
  // An axis is halved while it keeps >= 2 elements (a coarse grid one element thick locks in
  // bending; see mgcg_hex8.cpp).
  auto halvable = [](int n) { return n >= 3; };
  for (;;) {
    const auto& cur = p.ne.back();
    if (!halvable(cur[0]) && !halvable(cur[1])) break;
    if (o.levels > 0) {
      if (int(p.ne.size()) >= o.levels) break;
    } else if (band_work(cur) <= o.coarse_work) {
      break;
    }
    std::array<int, 2> nx{}, f{};
    for (int a = 0; a < 2; ++a) {
      f[a] = halvable(cur[a]) ? 2 : 1;
      nx[a] = f[a] == 2 ? (cur[a] + 1) / 2 : cur[a];
    }
    p.fac.push_back(f);
    p.ne.push_back(nx);
  }
  return p;
}

// Band ordering of the coarsest level: the axis with fewer nodes fastest.
struct BandOrder {
  std::array<int, 2> axis{0, 1};
  int n0 = 0, dofs = 0, bw = 0;
  int index(int j, int i) const {
    const int c[2] = {j, i};
    return 2 * (c[axis[0]] + n0 * c[axis[1]]);
  }
};

BandOrder make_band_order(const Grid2& g) {
  BandOrder b;
  if (g.nn[1] < g.nn[0]) b.axis = {1, 0};
  b.n0 = g.nn[b.axis[0]];
  b.dofs = 2 * g.nn[0] * g.nn[1];
  b.bw = std::min(b.dofs - 1, 2 * (1 + b.n0) + 1);  // (0,0) to (1,1) of one element, both dofs
  return b;
}

void check_dims(int nelx, int nely) {
  require(nelx >= 1, "mgcg nelx", nelx, "elements", "must be >= 1");
  require(nely >= 1, "mgcg nely", nely, "elements", "must be >= 1");
  const double dofs = 2.0 * (nelx + 1.0) * (nely + 1.0);
  require(dofs < 2e9, "mgcg dofs", dofs, "", "must be < 2e9 (32-bit dof indices)");
}

constexpr int kFineVectors = 10;     // x b res d t freemask + u p q f  (2N each)
constexpr int kMiddleVectors = 6;    // x b res d t freemask
constexpr int kCoarsestVectors = 3;  // x b freemask

// Inverts the nodal 2x2 block (xx, yy, xy at B[t*N + n]) on the free components (mask m); a
// fixed component gets a zero row and column; scalar = true keeps only the diagonal.
inline void invert_block(double* B, Index N, Index n, double m0, double m1, bool scalar) {
  double a00 = B[n], a11 = B[N + n], a01 = scalar ? 0.0 : B[2 * N + n];
  if (m0 == 0.0 || !(a00 > 0)) { a00 = 1; a01 = 0; }
  if (m1 == 0.0 || !(a11 > 0)) { a11 = 1; a01 = 0; }
  const double det = a00 * a11 - a01 * a01;
  double i00 = a11 / det, i11 = a00 / det, i01 = -a01 / det;
  if (!(det > 0) || !std::isfinite(det)) {  // not positive definite: point Jacobi
    i00 = 1 / a00; i11 = 1 / a11; i01 = 0;
  }
  B[n] = i00 * m0;
  B[N + n] = i11 * m1;
  B[2 * N + n] = i01 * m0 * m1;
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// 2. Construction.
// ---------------------------------------------------------------------------------------------

namespace {
struct Level {
  Grid2 g;
  std::array<int, 2> fac{1, 1};       // coarsening factors to level + 1
  BigVector<double> x, b, res, d, t, freemask;
  BigVector<double> dinv;           // smoother's D^-1: 3 x N (xx yy xy)
  BigVector<float> Af;              // 9-point stencil [(s*4 + a*2 + b)*N + n]
  BigVector<double> Ad;
  std::array<Index, 4> off{};         // node offset of internal local node q
  double lo = 0, hi = 0;              // Chebyshev interval of D^-1 A
  int nchild = 0;                     // children of a coarse element and their 4x4 node weights
  std::array<std::array<int, 2>, 4> child{};
  std::array<double, 4 * 16> W{};
  std::array<mg::AxisTransfer, 2> tr; // prolongation / restriction tables per axis
  BigVector<double> tbuf;           // transfers to level + 1: coarse columns x 2 x fine rows
  bool has_stencil() const { return !Af.empty() || !Ad.empty(); }
};
}  // namespace

struct MgcgQuad4Solver::Impl {
  int nelx = 0, nely = 0;
  MgcgQuad4Options opt;
  int threads = 1;
  std::vector<Level> lev;
  int nlev = 0;

  std::array<double, 64> KE{};       // internal local order, row-major
  std::array<double, 12> KEblock{};  // per local node q: xx, yy, xy of its diagonal block
  double fine_lambda_bound = 0;
  std::vector<double> M;             // 4 x 64: P_c^T KE P_c for the children of a level-1 element
  BigVector<double> Ep;            // element moduli at the element's q = 0 node index (N)
  BigVector<char> elem_fixed;      // same layout: element has a fixed dof
  BigVector<double> u, p, q, f;    // CG vectors (r = lev[0].b, z = lev[0].x)

  BandOrder border;
  mg::BandCholesky band;
  std::vector<double> bandvec;
  int pivots_replaced = 0;
  std::vector<double> scratch;       // (nlev + 1) * 64
  bool moduli_set = false;           // set_moduli() has run: the operators are built
  double setup_seconds = 0;          // of the last set_moduli()

  Impl(int nx, int ny, const Eigen::Matrix<double, 8, 8>& KE_unitE, const std::vector<char>& fixed_dof,
       const MgcgQuad4Options& o);

  void set_moduli(const Eigen::VectorXd& E);
  void fine_element_matrix(int j, int i, double* K) const;
  void build_element(int l, int j, int i, double* S);
  void scatter_stencil(int l, int j, int i, const double* K);
  void scatter_band(int j, int i, const double* K);
  void invert_blocks(int l);
  void build_operators();
  void apply_dinv(int l, const double* r, double* z) const;
  void estimate_eigenvalues();

  void apply(int l, const double* x, double* y);
  void smooth(int l, bool x_zero, bool need_residual);
  void restrict_residual(int l);
  void prolong_add(int l);
  void coarse_solve();
  void vcycle(int l);

  // f(n) for every node slot n of level l (both components are the caller's).
  template <typename F>
  void for_nodes(int l, F&& f) const {
    const Grid2& g = lev[l].g;
    mg::parallel_for(g.end - g.begin, threads, kParallelMin / 2, [&](Index t) { f(g.begin + t); });
  }
  // f(b, e) on [begin, end) of level l split into per-thread batch-aligned ranges.
  template <typename F>
  void for_ranges(int l, F&& f) const {
    const Grid2& g = lev[l].g;
    const Index len = g.end - g.begin;
    if (threads == 1 || len < kParallelMin / 2) {
      f(g.begin, g.end);
      return;
    }
#ifdef _OPENMP
#pragma omp parallel num_threads(threads)
    {
      const int nt = omp_get_num_threads(), t = omp_get_thread_num();
      const Index chunk = round_up((len + nt - 1) / nt, Index(kBatch));
      const Index b = std::min(g.end, g.begin + t * chunk), e = std::min(g.end, b + chunk);
      if (e > b) f(b, e);
    }
#else
    f(g.begin, g.end);
#endif
  }
};

MgcgQuad4Solver::Impl::Impl(int nx, int ny, const Eigen::Matrix<double, 8, 8>& KE_unitE,
                            const std::vector<char>& fixed_dof, const MgcgQuad4Options& o)
    : nelx(nx), nely(ny), opt(o) {
  threads = o.threads > 0 ? o.threads : mg::hardware_threads();
  if (o.threads == 0 && Index(nx) * ny < kSerialElements) threads = 1;

  fine_lambda_bound = mg::prepare_element_stiffness(KE_unitE.data(), 4, 2, kTop88OfInternal, o.block_jacobi, KE.data());
  for (int qn = 0; qn < 4; ++qn) {
    KEblock[3 * qn] = KE[(2 * qn) * 8 + 2 * qn];
    KEblock[3 * qn + 1] = KE[(2 * qn + 1) * 8 + 2 * qn + 1];
    KEblock[3 * qn + 2] = KE[(2 * qn) * 8 + 2 * qn + 1];
  }

  const LevelPlan plan = plan_levels({ny, nx}, o);
  nlev = int(plan.ne.size());
  lev.resize(nlev);
  for (int l = 0; l < nlev; ++l) {
    Level& L = lev[l];
    L.g = make_grid(plan.ne[l]);
    const Index n2 = 2 * L.g.N;
    const bool coarsest = l == nlev - 1;
    L.x.assign(n2, 0.0);
    L.b.assign(n2, 0.0);
    L.freemask.assign(n2, 0.0);
    if (!coarsest) {
      L.res.assign(n2, 0.0);
      L.d.assign(n2, 0.0);
      L.t.assign(n2, 0.0);
      L.dinv.assign(3 * L.g.N, 0.0);
      if (l > 0 || !o.fine_matrix_free) {
        if (o.float_coarse_stencils && l > 0) L.Af.assign(36 * L.g.N, 0.0f);
        else L.Ad.assign(36 * L.g.N, 0.0);
      }
      L.fac = plan.fac[l];
    }
    for (int q = 0; q < 4; ++q) L.off[q] = (q & 1) + (q >> 1) * L.g.L;
  }

  for (int l = 0; l + 1 < nlev; ++l) {
    Level& F = lev[l];
    const Level& C = lev[l + 1];
    F.nchild = 0;
    for (int ci = 0; ci < F.fac[1]; ++ci)
      for (int cj = 0; cj < F.fac[0]; ++cj) {
        const int c = F.nchild++;
        F.child[c] = {cj, ci};
        for (int qf = 0; qf < 4; ++qf)
          for (int qc = 0; qc < 4; ++qc)
            F.W[c * 16 + qf * 4 + qc] = mg::child_node_weight(2, F.fac.data(), F.child[c].data(), qf, qc);
      }
    for (int a = 0; a < 2; ++a) F.tr[a] = mg::make_axis_transfer(F.g.nn[a], C.g.nn[a], F.fac[a]);
    F.tbuf.assign(std::size_t(C.g.nn[1]) * 2 * F.g.nn[0], 0.0);
  }

  Level& L0 = lev[0];
  const Grid2& g0 = L0.g;
  const Index n2 = 2 * g0.N;
  Ep.assign(g0.N, 0.0);
  elem_fixed.assign(g0.N, 0);
  u.assign(n2, 0.0); p.assign(n2, 0.0); q.assign(n2, 0.0); f.assign(n2, 0.0);
  const Index ny1 = ny + 1;
  for (int i = 0; i <= nx; ++i)
    for (int j = 0; j <= ny; ++j)
      for (int d = 0; d < 2; ++d)
        if (!fixed_dof[2 * (i * ny1 + j) + d]) L0.freemask[d * g0.N + g0.node(j, i)] = 1.0;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j) {
      bool any = false;
      for (int qn = 0; qn < 4; ++qn)
        for (int d = 0; d < 2; ++d) any = any || L0.freemask[d * g0.N + g0.node(j, i) + L0.off[qn]] == 0.0;
      elem_fixed[g0.node(j, i)] = any;
    }

  if (nlev >= 2) {
    M.assign(4 * 64, 0.0);
    std::array<double, 64> T{};
    for (int c = 0; c < L0.nchild; ++c)
      mg::galerkin_accumulate_q4(KE.data(), L0.W.data() + c * 16, M.data() + c * 64, T.data());
  }

  border = make_band_order(lev[nlev - 1].g);
  band = mg::BandCholesky(border.dofs, border.bw);
  bandvec.assign(border.dofs, 0.0);
  scratch.assign(std::size_t(nlev + 1) * 64, 0.0);
}

// ---------------------------------------------------------------------------------------------
// 3. Per-solve setup.
// ---------------------------------------------------------------------------------------------

void MgcgQuad4Solver::Impl::set_moduli(const Eigen::VectorXd& E) {
  const Grid2& g = lev[0].g;
  for (int i = 0; i < nelx; ++i) std::copy(E.data() + Index(i) * nely, E.data() + Index(i + 1) * nely, Ep.data() + g.node(0, i));
}

void MgcgQuad4Solver::Impl::fine_element_matrix(int j, int i, double* K) const {
  const Level& L0 = lev[0];
  const Index n0 = L0.g.node(j, i);
  const double E = Ep[n0];
  for (int t = 0; t < 64; ++t) K[t] = E * KE[t];
  if (!elem_fixed[n0]) return;
  double m[8];
  for (int qn = 0; qn < 4; ++qn)
    for (int d = 0; d < 2; ++d) m[2 * qn + d] = L0.freemask[d * L0.g.N + n0 + L0.off[qn]];
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 8; ++c) K[r * 8 + c] *= m[r] * m[c];
}

// Galerkin element matrix of element (j, i) of level l into S[l*64], recursively from its
// children (scattering each child into its level's stencil on the way).
void MgcgQuad4Solver::Impl::build_element(int l, int j, int i, double* S) {
  double* K = S + std::size_t(l) * 64;
  double* T = S + std::size_t(nlev) * 64;
  if (l == 0) {
    fine_element_matrix(j, i, K);
    return;
  }
  std::fill(K, K + 64, 0.0);
  const Level& F = lev[l - 1];
  for (int c = 0; c < F.nchild; ++c) {
    const int cj = j * F.fac[0] + F.child[c][0];
    const int ci = i * F.fac[1] + F.child[c][1];
    if (cj >= F.g.ne[0] || ci >= F.g.ne[1]) continue;  // overhang
    if (l == 1 && !elem_fixed[F.g.node(cj, ci)]) {
      const double e = Ep[F.g.node(cj, ci)];
      const double* Mc = M.data() + c * 64;
      for (int t = 0; t < 64; ++t) K[t] += e * Mc[t];
      continue;
    }
    build_element(l - 1, cj, ci, S);
    const double* Kc = S + std::size_t(l - 1) * 64;
    if (l >= 2) scatter_stencil(l - 1, cj, ci, Kc);
    mg::galerkin_accumulate_q4(Kc, F.W.data() + c * 16, K, T);
  }
  for (int r = 0; r < 8; ++r)  // exact symmetry of the stored operator
    for (int c = r + 1; c < 8; ++c) {
      const double s = 0.5 * (K[r * 8 + c] + K[c * 8 + r]);
      K[r * 8 + c] = K[c * 8 + r] = s;
    }
}

void MgcgQuad4Solver::Impl::scatter_stencil(int l, int j, int i, const double* K) {
  Level& L = lev[l];
  const Index N = L.g.N;
  const Index n0 = L.g.node(j, i);
  for (int qa = 0; qa < 4; ++qa) {
    const Index na = n0 + L.off[qa];
    for (int qb = 0; qb < 4; ++qb) {
      const int s = ((qb & 1) - (qa & 1) + 1) + 3 * ((qb >> 1) - (qa >> 1) + 1);
      for (int a = 0; a < 2; ++a)
        for (int b = 0; b < 2; ++b) {
          const double v = K[(2 * qa + a) * 8 + 2 * qb + b];
          const Index idx = (Index(s) * 4 + a * 2 + b) * N + na;
          if (!L.Af.empty()) L.Af[idx] += float(v);
          else L.Ad[idx] += v;
        }
    }
  }
}

void MgcgQuad4Solver::Impl::scatter_band(int j, int i, const double* K) {
  int rows[8];
  for (int qn = 0; qn < 4; ++qn) {
    const int base = border.index(j + (qn & 1), i + (qn >> 1));
    rows[2 * qn] = base;
    rows[2 * qn + 1] = base + 1;
  }
  for (int r = 0; r < 8; ++r)
    for (int c = 0; c < 8; ++c)
      if (rows[r] >= rows[c]) band.add_lower(rows[r], rows[c], K[r * 8 + c]);
}

void MgcgQuad4Solver::Impl::invert_blocks(int l) {
  Level& L = lev[l];
  const Index N = L.g.N;
  double* B = L.dinv.data();
  const double* fm = L.freemask.data();
  const bool scalar = !opt.block_jacobi;
  for_nodes(l, [&](Index n) { invert_block(B, N, n, fm[n], fm[N + n], scalar); });
}

void MgcgQuad4Solver::Impl::build_operators() {
  for (Level& L : lev) {
    std::fill(L.Af.begin(), L.Af.end(), 0.0f);
    std::fill(L.Ad.begin(), L.Ad.end(), 0.0);
  }
  band.zero();
  const int top = nlev - 1;
  const Grid2& gc = lev[top].g;
  double* S = scratch.data();
  for (int i = 0; i < gc.ne[1]; ++i)
    for (int j = 0; j < gc.ne[0]; ++j) {
      build_element(top, j, i, S);
      scatter_band(j, i, S + std::size_t(top) * 64);
    }
  if (top > 0 && lev[0].has_stencil())  // optional assembled fine operator
    for (int i = 0; i < nelx; ++i)
      for (int j = 0; j < nely; ++j) {
        fine_element_matrix(j, i, S);
        scatter_stencil(0, j, i, S);
      }

  // Diagonal blocks and free masks of the middle levels (a dof whose row is exactly 0 is fixed).
  for (int l = 1; l < top; ++l) {
    Level& L = lev[l];
    const Index N = L.g.N;
    double* B = L.dinv.data();
    double* fm = L.freemask.data();
    const float* af = L.Af.empty() ? nullptr : L.Af.data();
    const double* ad = L.Ad.empty() ? nullptr : L.Ad.data();
    const int ra[3] = {0, 1, 0}, rb[3] = {0, 1, 1};
    for_nodes(l, [&](Index n) {
      for (int t = 0; t < 3; ++t) {
        const Index c = (4 * 4 + ra[t] * 2 + rb[t]) * N + n;
        B[t * N + n] = af ? double(af[c]) : ad[c];
      }
      fm[n] = B[n] > 0 ? 1.0 : 0.0;
      fm[N + n] = B[N + n] > 0 ? 1.0 : 0.0;
    });
    invert_blocks(l);
  }
  if (top > 0) {
    const Grid2& g = lev[0].g;
    mg::quad4_block_diag(KEblock.data(), Ep.data(), lev[0].dinv.data(), g.N, g.L, g.begin, g.end);
    invert_blocks(0);
  }

  // Coarsest: rows that are exactly 0 (all fine images fixed) become identity rows.
  Level& Lc = lev[top];
  for (int i = 0; i < gc.nn[1]; ++i)
    for (int j = 0; j < gc.nn[0]; ++j)
      for (int d = 0; d < 2; ++d) {
        const int r = border.index(j, i) + d;
        const bool free_dof = band.diagonal(r) > 0;
        if (!free_dof) band.set_diagonal(r, 1.0);
        if (top > 0) Lc.freemask[d * gc.N + gc.node(j, i)] = free_dof ? 1.0 : 0.0;
      }
  pivots_replaced = band.factorize();
}

void MgcgQuad4Solver::Impl::apply_dinv(int l, const double* r, double* z) const {
  const Level& L = lev[l];
  const Index N = L.g.N;
  const double* B = L.dinv.data();
  for_nodes(l, [&](Index n) {
    const double r0 = r[n], r1 = r[N + n];
    z[n] = B[n] * r0 + B[2 * N + n] * r1;
    z[N + n] = B[2 * N + n] * r0 + B[N + n] * r1;
  });
}

void MgcgQuad4Solver::Impl::estimate_eigenvalues() {
  for (int l = 0; l + 1 < nlev; ++l) {
    Level& L = lev[l];
    if (l == 0) {
      L.hi = fine_lambda_bound;  // element bound, valid for any moduli (see mgcg_hex8.cpp)
    } else {
      L.hi = kLambdaSafety *
             mg::lanczos_lambda_max(
                 2 * L.g.N, kLanczosSteps, L.res.data(), L.d.data(), L.t.data(), L.x.data(),
                 L.freemask.data(), threads, kParallelMin, [&](const double* x, double* y) { apply(l, x, y); },
                 [&](const double* r, double* z) { apply_dinv(l, r, z); });
    }
    L.lo = L.hi / opt.chebyshev_ratio;
  }
}

// ---------------------------------------------------------------------------------------------
// 4. Operators, smoother, transfers, V-cycle.
// ---------------------------------------------------------------------------------------------

void MgcgQuad4Solver::Impl::apply(int l, const double* x, double* y) {
  const Level& L = lev[l];
  const Grid2& g = L.g;
  if (!L.Af.empty()) {
    for_ranges(l, [&](Index b, Index e) { mg::stencil9_apply<float>(L.Af.data(), x, y, g.N, g.L, b, e); });
  } else if (!L.Ad.empty()) {
    for_ranges(l, [&](Index b, Index e) { mg::stencil9_apply<double>(L.Ad.data(), x, y, g.N, g.L, b, e); });
  } else {  // fine level, matrix-free
    for_ranges(l, [&](Index b, Index e) {
      mg::quad4_apply(KE.data(), Ep.data(), L.freemask.data(), x, y, g.N, g.L, b, e);
    });
  }
}

// Chebyshev smoothing of A x = b on level l (Saad, Iterative Methods for Sparse Linear Systems,
// 2nd ed., Alg. 12.1, preconditioned by D^-1). res holds b - A x on entry unless x_zero, and on
// exit if need_residual.
void MgcgQuad4Solver::Impl::smooth(int l, bool x_zero, bool need_residual) {
  Level& L = lev[l];
  const Index N = L.g.N;
  double *x = L.x.data(), *res = L.res.data(), *d = L.d.data(), *t = L.t.data();
  const double* b = L.b.data();
  const double* B = L.dinv.data();
  const double theta = 0.5 * (L.hi + L.lo), delta = 0.5 * (L.hi - L.lo), sigma = theta / delta;
  double rho = 1.0 / sigma;
  for_ranges(l, [&](Index lo, Index hi) { mg::q4_cheb_first(B, b, res, d, x, N, lo, hi, 1.0 / theta, x_zero); });
  const int k = opt.smoother_degree;
  for (int it = 1; it <= k; ++it) {
    if (it == k && !need_residual) break;
    apply(l, d, t);
    if (it == k) {
      for_ranges(l, [&](Index lo, Index hi) { mg::q4_correct(res, t, nullptr, nullptr, N, lo, hi); });
      break;
    }
    const double rho_new = 1.0 / (2.0 * sigma - rho);
    const double c1 = rho_new * rho, c2 = 2.0 * rho_new / delta;
    for_ranges(l, [&](Index lo, Index hi) { mg::q4_cheb_step(B, t, res, d, x, N, lo, hi, c1, c2); });
    rho = rho_new;
  }
}

// b_coarse = mask * P^T res, separably: per coarse column, first along x (whole fine columns,
// contiguous: vectorised), then down the rows (up to three fine rows per coarse row).
void MgcgQuad4Solver::Impl::restrict_residual(int l) {
  Level& F = lev[l];
  Level& C = lev[l + 1];
  const Grid2 &gf = F.g, &gc = C.g;
  const double* r = F.res.data();
  double* b = C.b.data();
  const double* fm = C.freemask.data();
  const mg::AxisTransfer &tj = F.tr[0], &ti = F.tr[1];
  const int nf0 = gf.nn[0];
  double* col = F.tbuf.data();  // 2 x fine rows
  for (int I = 0; I < gc.nn[1]; ++I) {
    for (int d = 0; d < 2; ++d) {
      double* c = col + d * nf0;
      const double* rd = r + d * gf.N;
      {
        const double* r0 = rd + gf.node(0, ti.rf[3 * I]);
        const double w0 = ti.rw[3 * I];
        for (int j = 0; j < nf0; ++j) c[j] = w0 * r0[j];
      }
      for (int a = 1; a < ti.rcount[I]; ++a) {
        const double* ra = rd + gf.node(0, ti.rf[3 * I + a]);
        const double wa = ti.rw[3 * I + a];
        for (int j = 0; j < nf0; ++j) c[j] += wa * ra[j];
      }
    }
    const Index m0 = gc.node(0, I);
    for (int J = 0; J < gc.nn[0]; ++J) {
      double s0 = 0, s1 = 0;
      for (int c = 0; c < tj.rcount[J]; ++c) {
        const int fj = tj.rf[3 * J + c];
        const double w = tj.rw[3 * J + c];
        s0 += w * col[fj];
        s1 += w * col[nf0 + fj];
      }
      const Index m = m0 + J;
      b[m] = s0 * fm[m];
      b[gc.N + m] = s1 * fm[gc.N + m];
    }
  }
}

// t = mask * P x_coarse; x += t; res -= A t. P separably: every coarse column interpolated down
// the fine rows once (tbuf), then each fine column is a weighted sum of its (at most two) parent
// columns, contiguous and vectorised. Same arithmetic per entry as the tensor-product form.
void MgcgQuad4Solver::Impl::prolong_add(int l) {
  Level& F = lev[l];
  const Level& C = lev[l + 1];
  const Grid2 &gf = F.g, &gc = C.g;
  const double* xc = C.x.data();
  double* t = F.t.data();
  const double* fm = F.freemask.data();
  const mg::AxisTransfer &tj = F.tr[0], &ti = F.tr[1];
  const int nf0 = gf.nn[0];
  double* cb = F.tbuf.data();
  for (int I = 0; I < gc.nn[1]; ++I)
    for (int d = 0; d < 2; ++d) {
      const double* x = xc + d * gc.N + gc.node(0, I);
      double* o = cb + (std::size_t(I) * 2 + d) * nf0;
      for (int j = 0; j < nf0; ++j) o[j] = tj.pw0[j] * x[tj.pc0[j]] + tj.pw1[j] * x[tj.pc1[j]];
    }
  for (int i = 0; i < gf.nn[1]; ++i) {
    const double wi0 = ti.pw0[i], wi1 = ti.pw1[i];
    const Index n0 = gf.node(0, i);
    for (int d = 0; d < 2; ++d) {
      const double* a0 = cb + (std::size_t(ti.pc0[i]) * 2 + d) * nf0;
      const double* a1 = cb + (std::size_t(ti.pc1[i]) * 2 + d) * nf0;
      double* td = t + d * gf.N + n0;
      const double* md = fm + d * gf.N + n0;
      for (int j = 0; j < nf0; ++j) td[j] = (wi0 * a0[j] + wi1 * a1[j]) * md[j];
    }
  }
  double* d = F.d.data();
  apply(l, t, d);
  double *x = F.x.data(), *res = F.res.data();
  for_ranges(l, [&](Index lo, Index hi) { mg::q4_correct(res, d, x, t, gf.N, lo, hi); });
}

void MgcgQuad4Solver::Impl::coarse_solve() {
  Level& C = lev[nlev - 1];
  const Grid2& g = C.g;
  for (int i = 0; i < g.nn[1]; ++i)
    for (int j = 0; j < g.nn[0]; ++j) {
      const int r = border.index(j, i);
      const Index n = g.node(j, i);
      for (int d = 0; d < 2; ++d) bandvec[r + d] = C.b[d * g.N + n] * C.freemask[d * g.N + n];
    }
  band.solve(bandvec.data());
  for (int i = 0; i < g.nn[1]; ++i)
    for (int j = 0; j < g.nn[0]; ++j) {
      const int r = border.index(j, i);
      const Index n = g.node(j, i);
      for (int d = 0; d < 2; ++d) C.x[d * g.N + n] = bandvec[r + d] * C.freemask[d * g.N + n];
    }
}

void MgcgQuad4Solver::Impl::vcycle(int l) {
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

MgcgQuad4Solver::MgcgQuad4Solver(int nelx, int nely, const Eigen::Matrix<double, 8, 8>& KE_unitE,
                                 const std::vector<char>& fixed_dof, MgcgQuad4Options options) {
  check_dims(nelx, nely);
  mg::check_options(options);
  const std::size_t ndof = std::size_t(2) * (nelx + 1) * (nely + 1);
  if (fixed_dof.size() != ndof) {
    std::ostringstream m;
    m << "mgcg fixed_dof: size " << fixed_dof.size() << ", expected 2*(nelx+1)*(nely+1) = " << ndof;
    throw InputError(m.str());
  }
  mg::check_memory(estimate_memory_bytes(nelx, nely, options),
                   "mgcg grid " + std::to_string(nelx) + "x" + std::to_string(nely));
  impl_ = std::make_unique<Impl>(nelx, nely, KE_unitE, fixed_dof, options);
}

MgcgQuad4Solver::~MgcgQuad4Solver() = default;
MgcgQuad4Solver::MgcgQuad4Solver(MgcgQuad4Solver&&) noexcept = default;
MgcgQuad4Solver& MgcgQuad4Solver::operator=(MgcgQuad4Solver&&) noexcept = default;

int MgcgQuad4Solver::levels() const { return impl_->nlev; }
int MgcgQuad4Solver::threads() const { return impl_->threads; }

std::array<int, 2> MgcgQuad4Solver::level_elements(int l) const {
  require(l >= 0 && l < impl_->nlev, "mgcg level", l, "", "must be in 0..levels()-1");
  const auto& ne = impl_->lev[l].g.ne;
  return {ne[1], ne[0]};
}

std::size_t MgcgQuad4Solver::estimate_memory_bytes(int nelx, int nely, MgcgQuad4Options o) {
  check_dims(nelx, nely);
  mg::check_options(o);
  const LevelPlan plan = plan_levels({nely, nelx}, o);
  const int nlev = int(plan.ne.size());
  std::size_t bytes = 0;
  for (int l = 0; l < nlev; ++l) {
    const Grid2 g = make_grid(plan.ne[l]);
    const std::size_t v = std::size_t(2) * g.N * sizeof(double);
    const bool coarsest = l == nlev - 1;
    if (l == 0) bytes += (coarsest ? kCoarsestVectors + 4 : kFineVectors) * v + g.N * (sizeof(double) + 1);
    else bytes += (coarsest ? kCoarsestVectors : kMiddleVectors) * v;
    if (!coarsest) {
      bytes += std::size_t(3) * g.N * sizeof(double);
      bytes += std::size_t(make_grid(plan.ne[l + 1]).nn[1]) * 2 * g.nn[0] * sizeof(double);  // tbuf
      if (l > 0) bytes += std::size_t(36) * g.N * (o.float_coarse_stencils ? sizeof(float) : sizeof(double));
      else if (!o.fine_matrix_free) bytes += std::size_t(36) * g.N * sizeof(double);
    } else {
      const BandOrder b = make_band_order(g);
      bytes += mg::BandCholesky::storage_bytes(b.dofs, b.bw) + std::size_t(b.dofs) * sizeof(double);
    }
  }
  return bytes;
}

MgcgStats MgcgQuad4Solver::solve(const Eigen::VectorXd& E_element, const Eigen::VectorXd& fext,
                                 Eigen::VectorXd& uext) {
  const auto t0 = Clock::now();
  const Index ndof = 2 * Index(impl_->nelx + 1) * (impl_->nely + 1);
  mg::check_solve_inputs(E_element, Index(impl_->nelx) * impl_->nely, "nelx*nely", fext, ndof,
                         "2*(nelx+1)*(nely+1)", uext);
  set_moduli(E_element);
  MgcgStats st = solve(fext, uext);
  st.solve_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return st;
}

void MgcgQuad4Solver::set_moduli(const Eigen::VectorXd& E_element) {
  Impl& S = *impl_;
  const auto t0 = Clock::now();
  mg::check_moduli(E_element, Index(S.nelx) * S.nely, "nelx*nely");
  S.set_moduli(E_element);
  S.build_operators();
  S.estimate_eigenvalues();
  S.setup_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  S.moduli_set = true;
}

MgcgStats MgcgQuad4Solver::solve(const Eigen::VectorXd& fext, Eigen::VectorXd& uext) {
  Impl& S = *impl_;
  const auto t0 = Clock::now();
  if (!S.moduli_set) throw InputError("mgcg: solve(f, u) before set_moduli(E)");
  const Index ndof = 2 * Index(S.nelx + 1) * (S.nely + 1);
  const bool warm = mg::check_rhs(fext, ndof, "2*(nelx+1)*(nely+1)", uext);

  MgcgStats st;
  st.levels = S.nlev;
  st.coarse_pivots_replaced = S.pivots_replaced;
  st.setup_seconds = S.setup_seconds;

  Level& L0 = S.lev[0];
  const Grid2& g = L0.g;
  const Index n2 = 2 * g.N;
  const Index ny1 = S.nely + 1;
  double *u = S.u.data(), *f = S.f.data();
  const double* fm = L0.freemask.data();
  std::fill(S.u.begin(), S.u.end(), 0.0);
  for (int i = 0; i <= S.nelx; ++i)
    for (int j = 0; j <= S.nely; ++j) {
      const Index ext = 2 * (i * ny1 + j);
      const Index n = g.node(j, i);
      for (int d = 0; d < 2; ++d) {
        f[d * g.N + n] = fext[ext + d] * fm[d * g.N + n];
        if (warm) u[d * g.N + n] = uext[ext + d] * fm[d * g.N + n];
      }
    }

  const double fnorm = std::sqrt(mg::parallel_dot(n2, f, f, S.threads, kParallelMin));
  if (fnorm == 0) {
    uext.setZero(ndof);
    st.converged = true;
    st.solve_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return st;
  }
  const double tol = S.opt.rtol * fnorm;
  const mg::PcgResult cg = mg::pcg(
      n2, u, f, L0.b.data(), L0.x.data(), S.p.data(), S.q.data(), tol, S.opt.max_iterations, S.threads,
      kParallelMin, [&](const double* x, double* y) { S.apply(0, x, y); }, [&]() { S.vcycle(0); });
  st.iterations = cg.iterations;
  st.relative_residual = cg.rnorm / fnorm;
  st.converged = cg.rnorm <= tol;

  uext.resize(ndof);
  for (int i = 0; i <= S.nelx; ++i)
    for (int j = 0; j <= S.nely; ++j) {
      const Index ext = 2 * (i * ny1 + j);
      const Index n = g.node(j, i);
      for (int d = 0; d < 2; ++d) uext[ext + d] = u[d * g.N + n];
    }
  st.solve_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return st;
}

}  // namespace blue::topopt
