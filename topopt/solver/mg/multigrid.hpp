#pragma once
/// Private: the geometric multigrid-CG solver of topopt/solver/mgcg.hpp, written once for both
/// dimensions. Multigrid<Dim> is the whole method (level plan, grid layout, construction, Galerkin
/// operators, smoother, transfers, V-cycle, CG, the public MgcgSolver<Dim> members); the element
/// traits E = Element<Dim> (mgcg_quad4.cpp: Q4, mgcg_hex8.cpp: hex8) supply only what depends on
/// the element:
///   - kPerm[q]: external (top88 / top3d) local node of internal local node q;
///   - make_grid(ne): the node-vector layout of a level (Grid below: margins, column stride,
///     the range the vector kernels sweep, the fine element moduli layout);
///   - the fine-level operator apply_fine(), its nodal diagonal blocks fine_diagonal(), the
///     coarse stencil product apply_stencil(), the nodal block inverse invert_block() and product
///     block_mul(), the Chebyshev steps cheb_first()/cheb_step() (with kFusedChebyshev also the
///     fused steps of smooth()), the element Galerkin product galerkin() and axpy(), the load
///     norm norm2();
///   - the loop lengths below which loops run on one thread (kSerialBelow) and two choices of the
///     method (kParallelGalerkin, kCoarseWithinFineWork).
/// Each trait's arithmetic is that of the former per-dimension solver, so results are bit for
/// bit those of mgcg_quad4.cpp / mgcg_hex8.cpp before they shared this file.
///
/// Threads: a solve's CG runs on one OpenMP team (mg::run_team in common.hpp; every thread runs
/// pcg() and the V-cycle, the loop helpers share the work), with the same loop partitions and
/// serial/parallel choices as one parallel region per loop, so the results do not change.
///
/// Layout ("SoA grid vector"): a level's node c = (c0, c1[, c2]) (axis 0 = the element rows,
/// contiguous) has index n = margin + sum_a c_a stride_a, and a vector holds its Dim
/// displacement components as Dim arrays of N doubles, v[d*N + n]. Every slot that is not a
/// real node holds 0 in every vector. Element-local node q has offset bits (q >> a) & 1 along
/// axis a; stencil slot s has offsets (s / 3^a) % 3 - 1.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstring>
#include <numeric>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "core/big_vector.hpp"
#include "core/input_error.hpp"
#include "topopt/solver/mg/band_cholesky.hpp"
#include "topopt/solver/mg/common.hpp"
#include "topopt/solver/mgcg.hpp"

#ifdef _OPENMP
#include <omp.h>
#endif

namespace blue::topopt::mg {

/// Element traits, specialised in mgcg_quad4.cpp (2) and mgcg_hex8.cpp (3).
template <int Dim>
struct Element;

template <int D>
using Coords = std::array<int, D>;

constexpr int pow3(int d) { return d == 0 ? 1 : 3 * pow3(d - 1); }
inline Index round_up(Index v, Index m) { return (v + m - 1) / m * m; }

/// Node-vector layout of one level (see the file comment).
template <int D>
struct Grid {
  Coords<D> ne{}, nn{};            ///< elements and nodes per axis
  std::array<Index, D> stride{};   ///< node index step per axis (stride[0] = 1)
  Index margin = 0, N = 0;         ///< index of node 0; component stride
  Index begin = 0, end = 0;        ///< node slots the vector kernels sweep (multiples of kBatch)
  int node_batches = 0;            ///< kBatch batches covering a node column (column kernels)
  std::array<Index, D> estride{};  ///< fine element moduli: index step per axis,
  Index eoffset = 0, eslots = 0;   ///< index of element 0 and array size

  Index node(const Coords<D>& c) const {
    Index n = margin;
    for (int a = 0; a < D; ++a) n += c[a] * stride[a];
    return n;
  }
  Index element(const Coords<D>& c) const {
    Index e = eoffset;
    for (int a = 0; a < D; ++a) e += c[a] * estride[a];
    return e;
  }
  Index nodes_real() const { return std::accumulate(nn.begin(), nn.end(), Index(1), std::multiplies<Index>()); }
  Index elements_real() const { return std::accumulate(ne.begin(), ne.end(), Index(1), std::multiplies<Index>()); }
  /// Node columns (all axes but 0).
  Index columns() const { return nodes_real() / nn[0]; }
};

/// Coordinates (axis 0 = 0) of column `col` of a box of n (axis 1 fastest).
template <int D>
Coords<D> column_coords(Index col, const Coords<D>& n) {
  Coords<D> c{};
  for (int a = 1; a < D; ++a) {
    c[a] = int(col % n[a]);
    col /= n[a];
  }
  return c;
}

/// f(c) for every c of the box [0, n) (axis 0 fastest).
template <int D, typename F>
void for_box(const Coords<D>& n, F&& f) {
  Index count = 1;
  for (int a = 0; a < D; ++a) count *= n[a];
  Coords<D> c{};
  for (Index t = 0; t < count; ++t) {
    f(c);
    for (int a = 0; a < D && ++c[a] == n[a]; ++a) c[a] = 0;
  }
}

/// The levels: elements per axis of each and the coarsening factor (1 or 2) per axis between them.
template <int D>
struct LevelPlan {
  std::vector<Coords<D>> ne;
  std::vector<Coords<D>> fac;
};

/// Banded factorisation work (dofs x bandwidth^2) of a grid of ne elements in the band order of
/// BandOrder (axes by node count, the longest slowest).
template <int D>
double band_work(const Coords<D>& ne) {
  std::array<double, D> nn{};
  for (int a = 0; a < D; ++a) nn[a] = ne[a] + 1.0;
  std::sort(nn.begin(), nn.end());
  double dofs = D, reach = 1, step = 1;
  for (int a = 0; a < D; ++a) dofs *= nn[a];
  for (int a = 0; a + 1 < D; ++a) reach += (step *= nn[a]);
  const double bw = D * reach + (D - 1);
  return dofs * bw * bw;
}

/// Band ordering of the coarsest level: axes sorted by node count, the longest slowest.
template <int D>
struct BandOrder {
  Coords<D> axis{};  ///< axis[0] fastest .. axis[D-1] slowest
  Coords<D> n{};     ///< nodes along those
  int dofs = 0, bw = 0;
  int index(const Coords<D>& c) const {
    int r = 0;
    for (int t = D - 1; t >= 0; --t) r = r * n[t] + c[axis[t]];
    return D * r;
  }
};

template <int D>
BandOrder<D> make_band_order(const Grid<D>& g) {
  BandOrder<D> b;
  std::iota(b.axis.begin(), b.axis.end(), 0);
  std::sort(b.axis.begin(), b.axis.end(), [&](int x, int y) { return g.nn[x] < g.nn[y]; });
  int reach = 1, step = 1;
  b.dofs = D;
  for (int t = 0; t < D; ++t) {
    b.n[t] = g.nn[b.axis[t]];
    b.dofs *= b.n[t];
  }
  // Largest index distance between two nodes of one element: (1, .., 1) in band axes.
  for (int t = 0; t + 1 < D; ++t) reach += (step *= b.n[t]);
  b.bw = std::min(b.dofs - 1, D * reach + D - 1);
  return b;
}

/// Slab partition of a box of cells for race-free scatter: thread t owns cells with coordinate
/// along `axis` in [bounds[t], bounds[t+1]); phase 1 runs all but each slab's last layer, phase 2
/// the last layers (at least two layers apart), so no two threads ever write the same node.
struct SlabPlan {
  int axis = 0;
  int threads = 1;
  std::vector<int> bounds;
};

/// `work`: fine-grid elements the whole partition covers; below `min_work`, one thread.
template <int D>
SlabPlan make_slab_plan(const Coords<D>& n, int threads, bool allow_axis0, Index work, Index min_work) {
  SlabPlan p;
  if (work < min_work) threads = 1;  // not worth a parallel region
  int best = -1;
  for (int a = D - 1; a >= 0; --a) {
    if (a == 0 && !allow_axis0) continue;
    if (best < 0 || n[a] > n[best]) best = a;
  }
  p.axis = best;
  p.threads = std::max(1, std::min(threads, n[best] / 2));
  p.bounds.resize(p.threads + 1);
  for (int t = 0; t <= p.threads; ++t) p.bounds[t] = int(Index(n[best]) * t / p.threads);
  return p;
}

/// Calls f(lo, hi) on boxes of cells [lo, hi) per thread and phase as described above.
/// In a team (common.hpp) the team's threads t < p.threads take the slabs, with a barrier after
/// each phase.
template <int D, typename F>
void run_slabs(const SlabPlan& p, const Coords<D>& n, F&& f) {
  if (p.threads == 1) {
    team_serial([&]() { f(Coords<D>{}, n); });
    return;
  }
#ifdef _OPENMP
  auto slab = [&](int t, bool last) {
    Coords<D> a{}, b = n;
    a[p.axis] = last ? p.bounds[t + 1] - 1 : p.bounds[t];
    b[p.axis] = last ? p.bounds[t + 1] : p.bounds[t + 1] - 1;
    if (b[p.axis] > a[p.axis]) f(a, b);
  };
  if (tl_team) {
    const int t = omp_get_thread_num();
    if (t < p.threads) slab(t, false);
#pragma omp barrier
    if (t < p.threads) slab(t, true);
#pragma omp barrier
    return;
  }
#pragma omp parallel num_threads(p.threads)
  {
    const int t = omp_get_thread_num();
    slab(t, false);
#pragma omp barrier
    slab(t, true);
  }
#else
  f(Coords<D>{}, n);
#endif
}

/// Where a level's stencil entry c = (s*D + a)*D + b of node n is stored. Whole arrays (cblock =
/// 0): c*N + n. Column blocks (E::kColumnStencil, issue 28): all entries of one node column (L =
/// stride[1] slots, a column starts at a multiple of L after `shift`) are one contiguous block,
/// entry c's L slots in a row: block(n)*cblock + c*L + pos(n). A column's product then reads one
/// block per neighbour column in order instead of 126-243 arrays N apart (more streams than the
/// hardware prefetchers follow: the product ran at ~10 GB/s, float or double alike).
template <int D>
struct StencilLayout {
  Index N = 0, L = 1, shift = 0, cblock = 0;
  Index size(int entries) const { return cblock ? ((N + shift) / L + 1) * cblock : Index(entries) * N; }
  Index index(int c, Index n) const {
    if (!cblock) return Index(c) * N + n;
    const Index m = n + shift;
    return (m / L) * cblock + Index(c) * L + m % L;
  }
};

/// One grid level: its vectors, smoother, assembled operator and transfer tables to level + 1.
template <int D>
struct Level {
  static constexpr int NQ = 1 << D, NS = pow3(D), NB = D * (D + 1) / 2;
  Grid<D> g;
  Coords<D> fac{};                  ///< coarsening factors to level + 1
  BigVectorNoInit<double> x, b, res, d, t, freemask;
  BigVectorNoInit<double> dinv;     ///< smoother's D^-1: NB x N, nodal blocks
  BigVectorNoInit<float> Af;        ///< stencil, entry (s*D + a)*D + b of node n at sl.index() (float)
  BigVectorNoInit<double> Ad;       ///< the same in double
  std::array<Index, NQ> off{};      ///< node offset of internal local node q
  std::array<Index, NS> soff{};     ///< node offset of stencil slot s
  StencilLayout<D> sl;
  /// Where entry (s, a, b) of node n is: Af/Ad[coff[(s*D + a)*D + b] + n] with whole arrays
  /// (column blocks: + the column's block instead of n, see StencilLayout). With the full stencil
  /// (s*D*D + a*D + b)*N; with E::kHalfStencil only the slots s <= NS/2 are stored, and a slot
  /// s > NS/2 is read as its mirror s' = NS-1-s of the neighbour, transposed (the operator is
  /// exactly symmetric: A(n, n+o)[a][b] = A(n+o, n)[b][a], bit for bit, see build_element).
  std::array<Index, NS * D * D> coff{};
  double lo = 0, hi = 0;            ///< Chebyshev interval of D^-1 A
  int nchild = 0;                   ///< children of a coarse element and their NQ x NQ node weights
  std::array<Coords<D>, NQ> child{};
  std::array<double, NQ * NQ * NQ> W{};
  std::array<AxisTransfer, D> tr;   ///< prolongation / restriction tables per axis
  BigVectorNoInit<double> tbuf;     ///< prolongation: coarse columns x D x fine rows
  BigVector<double> rbuf;           ///< restriction: threads x D x fine rows
  bool has_stencil() const { return !Af.empty() || !Ad.empty(); }
};

/// Entries (row, column) of a nodal D x D block as stored: the diagonal, then the off-diagonals
/// (a, a + k) for k = 1, 2, ... (2D: 00 11 01; 3D: 00 11 22 01 12 02).
template <int D>
struct BlockEntries {
  static constexpr int NB = D * (D + 1) / 2;
  std::array<int, NB> row{}, col{};
  constexpr BlockEntries() {
    int t = 0;
    for (int k = 0; k < D; ++k)
      for (int a = 0; a + k < D; ++a, ++t) {
        row[t] = a;
        col[t] = a + k;
      }
  }
};

/// Loops shorter than these run on one thread.
struct SerialBelow {
  Index entries;  ///< vector entries (the reductions of CG and Lanczos, whole-vector loops)
  Index slots;    ///< node slots (the smoother's and the diagonal's sweeps)
  Index nodes;    ///< real nodes of a level (column loops: transfers, stencils), fine elements (slabs)
};

/// The solver (see the file comment), with the traits E = Element<D>.
template <int D>
struct Multigrid {
  using E = Element<D>;
  static constexpr int NQ = 1 << D;      // element nodes
  static constexpr int NE = NQ * D;      // element dofs
  static constexpr int NK = NE * NE;     // element matrix entries
  static constexpr int NS = pow3(D);     // stencil slots
  static constexpr int NB = D * (D + 1) / 2;  // entries of a nodal block
  static constexpr int kLanczosSteps = 10;     // eigenvalue estimate of D^-1 A per level and solve
  static constexpr double kLambdaSafety = 1.1;  // Chebyshev upper bound = 1.1 x Lanczos estimate
  static constexpr Index kSerialElements = 20000;  // grids with fewer elements run on one thread
  static constexpr BlockEntries<D> kBlock{};
  using C = Coords<D>;
  using Options = typename MgcgSolver<D>::Options;
  using Clock = std::chrono::steady_clock;

  C nel_ext{};  // elements (nelx, nely[, nelz])
  Options opt;
  int threads = 1;
  std::vector<Level<D>> lev;
  int nlev = 0;  // lev[nlev-1] is the coarsest (direct solve)

  // Fine level.
  std::array<double, NK> KE{};          // internal local order, row-major
  std::array<double, NQ * NB> KEblock{};  // per local node q: its nodal diagonal block
  std::vector<double> KEsym;            // KE's reflection blocks (reflection_blocks); empty: no such symmetry
  double fine_lambda_bound = 0;         // lambda_max(D_e^-1 KE) (x 1.001 for rounding)
  std::vector<double> M;                // NQ x NK: P_c^T KE P_c for the children of a level-1 element
  BigVectorNoInit<double> Ep;           // element moduli (Grid::element layout)
  BigVectorNoInit<char> elem_fixed;     // same layout: element has a fixed dof
  std::vector<Index> fixed;             // internal indices d*N + n of fixed dofs
  std::vector<std::vector<Index>> fixed_by_slab;  // the same per fine_plan slab (see fine_team_apply)
  BigVectorNoInit<double> u, p;         // CG vectors (r = lev[0].b, z = lev[0].x, q = lev[0].d:
                                        // CG's q = A p is dead while the V-cycle uses d; f is
                                        // read from the caller's column into r when needed)
  SlabPlan fine_plan, top_plan;

  // Coarsest level.
  BandOrder<D> border;
  BandCholesky band;
  std::vector<double> bandvec;
  int pivots_replaced = 0;
  // Recycled solutions (MgcgOptions::recycle): the last first-after-set_moduli solutions,
  // internal layout (ring, newest at hist_next - 1).
  int recycle = 0;
  std::vector<BigVectorNoInit<double>> hist;
  int hist_count = 0, hist_next = 0;
  int solves_since_moduli = 0;
  // Coarse reuse (MgcgOptions::coarse_reuse): set_moduli() calls served by the coarse operators
  // now held (0: none built), CG iterations of the first solve on them when fresh, and of the
  // last first solve.
  int coarse_reuse = 0, reuse_slack = 1;
  int coarse_age = 0, fresh_iterations = -1, reuse_iterations = 0;
  bool moduli_set = false;   // set_moduli() has run: the operators are built
  double setup_seconds = 0;  // of the last set_moduli()
  std::vector<double> scratch;  // per thread: (nlev + 1) * NK

  // -------------------------------------------------------------------------------------------
  // 1. Level plan, sizes and checks.
  // -------------------------------------------------------------------------------------------

  // Stencil slots stored per node (all, or with E::kHalfStencil the centre and those before it).
  static constexpr int stencil_slots() { return E::kHalfStencil ? NS / 2 + 1 : NS; }

  // Internal axes: 0 = element rows (y), 1 = x, 2 = z.
  static C internal(const C& ext) {
    C c = ext;
    std::swap(c[0], c[1]);
    return c;
  }
  static Index ndof(const C& ext) {
    Index n = D;
    for (int a = 0; a < D; ++a) n *= ext[a] + 1;
    return n;
  }
  static std::string rule(const char* each, const char* join) {  // "nelx*nely", "(nelx+1)*(nely+1)"
    static const char* names[3] = {"nelx", "nely", "nelz"};
    std::string s;
    for (int a = 0; a < D; ++a) s += std::string(a ? join : "") + (each[0] ? "(" : "") + names[a] + each + (each[0] ? ")" : "");
    return s;
  }
  static void check_dims(const C& ext) {
    static const char* names[3] = {"mgcg nelx", "mgcg nely", "mgcg nelz"};
    double dofs = D;
    for (int a = 0; a < D; ++a) {
      require(ext[a] >= 1, names[a], ext[a], "elements", "must be >= 1");
      dofs *= ext[a] + 1.0;
    }
    require(dofs < 2e9, "mgcg dofs", dofs, "", "must be < 2e9 (32-bit dof indices)");
  }

  static LevelPlan<D> plan_levels(const C& ne0, const Options& o) {
    LevelPlan<D> p;
    p.ne.push_back(ne0);
    // An axis is halved only while it keeps >= 2 elements: a coarse grid one element thick locks
    // in bending and spoils the coarse correction (measured: 60x20x4 needs 29 CG iterations with
    // a 15x5x1 coarsest grid, 19 with 15x5x2).
    auto halvable = [](int n) { return n >= 3; };
    for (;;) {
      const C cur = p.ne.back();
      if (std::none_of(cur.begin(), cur.end(), halvable)) break;
      if (o.levels > 0) {
        if (int(p.ne.size()) >= o.levels) break;
      } else {
        // Measured in 3D (bench_mgcg 30 10 2 --levels 1 / 2, and top3d(30,10,2,0.5,3,1.2)): one
        // level (3069 dofs, bandwidth 113, 3.9e7) costs 6.3 ms of CPU per solve, two levels 5.2 ms
        // with 15 CG iterations: a coarsest factorisation dearer than the fine products is not
        // worth it.
        double limit = o.coarse_work;
        if (E::kCoarseWithinFineWork) {
          double fine_work = ne0[0];
          for (int a = 1; a < D; ++a) fine_work *= ne0[a];
          limit = std::min(limit, fine_work * double(NK) * 50.0);
        }
        if (band_work<D>(cur) <= limit) break;
      }
      C nx{}, fa{};
      for (int a = 0; a < D; ++a) {
        fa[a] = halvable(cur[a]) ? 2 : 1;
        nx[a] = fa[a] == 2 ? (cur[a] + 1) / 2 : cur[a];
      }
      p.fac.push_back(fa);
      p.ne.push_back(nx);
    }
    return p;
  }

  static StencilLayout<D> make_stencil_layout(const Grid<D>& g) {
    StencilLayout<D> s;
    s.N = g.N;
    if (E::kColumnStencil) {
      s.L = g.stride[1];
      s.shift = (s.L - g.margin % s.L) % s.L;
      s.cblock = Index(stencil_slots()) * D * D * s.L;
    }
    return s;
  }

  // Solutions kept for the warm start (MgcgOptions::recycle; auto: E::kAutoRecycle on grids
  // under kSerialElements, those that run on one thread unless told otherwise).
  static int recycle_count(const Options& o, Index nel, int threads) {
    if (o.recycle >= 0) return o.recycle;
    (void)threads;
    return nel < kSerialElements ? E::kAutoRecycle : 0;
  }
  static int solver_threads(const Options& o, Index nel) {
    if (o.threads > 0) return o.threads;
    // Small grids run on one thread: a CG iteration takes ~1 ms there, and the ~40 thread
    // synchronisations per iteration would cost more than they save.
    return nel < kSerialElements ? 1 : hardware_threads();
  }

  static std::size_t estimate_memory_bytes(const C& ext, const Options& o) {
    check_dims(ext);
    check_options(o);
    const LevelPlan<D> plan = plan_levels(internal(ext), o);
    const int nl = int(plan.ne.size());
    const int th = o.threads > 0 ? o.threads : hardware_threads();
    std::size_t bytes = 0;
    for (int l = 0; l < nl; ++l) {
      const Grid<D> g = E::make_grid(plan.ne[l]);
      const std::size_t v = std::size_t(D) * g.N * sizeof(double), blocks = std::size_t(NB) * g.N * sizeof(double);
      const bool coarsest = l == nl - 1;
      // Vectors: x b freemask, and on a smoothed level res d t and D^-1; u p on the fine one.
      bytes += (coarsest ? 3 * v : 6 * v + blocks) + (l == 0 ? (coarsest ? 3 : 2) * v : 0);
      const std::size_t stencil = std::size_t(make_stencil_layout(g).size(stencil_slots() * D * D));
      if (!coarsest && l > 0) bytes += stencil * (o.float_coarse_stencils ? sizeof(float) : sizeof(double));
      if (!coarsest && l == 0 && E::fine_assembled(o)) bytes += stencil * sizeof(double);
      if (!coarsest) {  // transfer buffers (tbuf, rbuf)
        const Grid<D> gn = E::make_grid(plan.ne[l + 1]);
        bytes += std::size_t(gn.columns() + th) * D * g.nn[0] * sizeof(double);
      }
      if (l == 0) {
        bytes += std::size_t(g.eslots) * (sizeof(double) + sizeof(char));
        // Fixed-dof list: counted for supports on the largest face (8 bytes per fixed dof).
        std::size_t face = 0;
        for (int a = 0; a < D; ++a) face = std::max<std::size_t>(face, std::size_t(g.nodes_real() / g.nn[a]));
        bytes += D * face * sizeof(Index);
      }
      if (coarsest) {
        const BandOrder<D> b = make_band_order(g);
        bytes += BandCholesky::storage_bytes(b.dofs, b.bw) + std::size_t(b.dofs) * sizeof(double);
      }
    }
    bytes += std::size_t(th) * (nl + 1) * NK * sizeof(double) + NQ * NK * sizeof(double);
    const int rc = recycle_count(o, Grid<D>{internal(ext)}.elements_real(), solver_threads(o, Grid<D>{internal(ext)}.elements_real()));
    if (rc > 0 && nl > 1) bytes += std::size_t(rc) * D * E::make_grid(plan.ne[0]).N * sizeof(double);
    return bytes;
  }

  // -------------------------------------------------------------------------------------------
  // 2. Construction (all allocation).
  // -------------------------------------------------------------------------------------------

  Multigrid(const C& ext, const double* KE_unitE, const std::vector<char>& fixed_dof, const Options& o)
      : nel_ext(ext), opt(o) {
    const C ne0 = internal(ext);
    const Index nel = Grid<D>{ne0}.elements_real();
    threads = solver_threads(o, nel);

    // Element stiffness in internal order; it must be symmetric and finite.
    fine_lambda_bound = prepare_element_stiffness(KE_unitE, NQ, D, E::kPerm, o.block_jacobi, KE.data());
    for (int qn = 0; qn < NQ; ++qn)
      for (int t = 0; t < NB; ++t)
        KEblock[NB * qn + t] = KE[(D * qn + kBlock.row[t]) * NE + D * qn + kBlock.col[t]];
    KEsym.assign(std::size_t(NQ) * D * D, 0.0);
    if (!reflection_blocks(KE.data(), D, E::kFlipAxis, KEsym.data())) KEsym.clear();

    // Every large array is zeroed by all threads: its first touch (page faults, the kernel's
    // page clearing) is most of the construction time of a large grid.
    auto zero = [&](auto& v, Index n) { zero_in_parallel(v, n, threads); };

    // Levels.
    const LevelPlan<D> plan = plan_levels(ne0, o);
    nlev = int(plan.ne.size());
    lev.resize(nlev);
    for (int l = 0; l < nlev; ++l) {
      Level<D>& L = lev[l];
      L.g = E::make_grid(plan.ne[l]);
      const Index nd = D * L.g.N;
      const bool coarsest = l == nlev - 1;
      zero(L.x, nd);
      zero(L.b, nd);
      zero(L.freemask, nd);
      if (!coarsest) {
        zero(L.res, nd);
        zero(L.d, nd);
        zero(L.t, nd);
        zero(L.dinv, NB * L.g.N);
        L.sl = make_stencil_layout(L.g);
        const Index ns = L.sl.size(stencil_slots() * D * D);
        if (l > 0 && o.float_coarse_stencils) zero(L.Af, ns);
        else if (l > 0 || E::fine_assembled(o)) zero(L.Ad, ns);
        L.fac = plan.fac[l];
      } else if (l == 0) {
        zero(L.d, nd);  // a single level: d is only CG's q
      }
      for (int qn = 0; qn < NQ; ++qn)
        for (int a = 0; a < D; ++a) L.off[qn] += ((qn >> a) & 1) * L.g.stride[a];
      for (int s = 0; s < NS; ++s)
        for (int a = 0, w = 1; a < D; ++a, w *= 3) L.soff[s] += ((s / w) % 3 - 1) * L.g.stride[a];
      for (int s = 0; s < NS; ++s)
        for (int a = 0; a < D; ++a)
          for (int b = 0; b < D; ++b) {
            const bool mirrored = E::kHalfStencil && s > NS / 2;
            const int c = mirrored ? (NS - 1 - s) * D * D + b * D + a : s * D * D + a * D + b;
            Index stored = Index(c) * L.g.N + (mirrored ? L.soff[s] : 0);
            if (L.sl.cblock) {  // column blocks: the neighbour column's block, the row offset in it
              Index col = 0, cstride = 1;
              for (int a2 = 1, w = 3; a2 < D; ++a2, w *= 3) {
                if (mirrored) col += ((s / w) % 3 - 1) * cstride;
                cstride *= L.g.nn[a2];
              }
              stored = col * L.sl.cblock + Index(c) * L.sl.L + (mirrored ? (s % 3 - 1) : 0);
            }
            L.coff[(s * D + a) * D + b] = stored;
          }
    }

    // Transfer tables between level l and l + 1.
    for (int l = 0; l + 1 < nlev; ++l) {
      Level<D>& F = lev[l];
      const Level<D>& Cl = lev[l + 1];
      F.nchild = 0;
      for_box<D>(F.fac, [&](const C& cc) {
        const int c = F.nchild++;
        F.child[c] = cc;
        for (int qf = 0; qf < NQ; ++qf)
          for (int qc = 0; qc < NQ; ++qc)
            F.W[c * NQ * NQ + qf * NQ + qc] = child_node_weight(D, F.fac.data(), cc.data(), qf, qc);
      });
      for (int a = 0; a < D; ++a) F.tr[a] = make_axis_transfer(F.g.nn[a], Cl.g.nn[a], F.fac[a]);
      zero(F.tbuf, Cl.g.columns() * D * F.g.nn[0]);
      F.rbuf.assign(std::size_t(threads) * D * F.g.nn[0], 0.0);
    }

    // Fine level: element moduli, fixed dofs, CG vectors.
    Level<D>& L0 = lev[0];
    const Grid<D>& g0 = L0.g;
    const Index nd = D * g0.N;
    zero(Ep, g0.eslots);
    zero(elem_fixed, g0.eslots);
    zero(u, nd);
    zero(p, nd);
    // One level is a direct solve (CG's first iteration is exact): nothing to recycle, and that
    // level has no work vectors for the projection.
    recycle = nlev > 1 ? recycle_count(o, nel, threads) : 0;
    coarse_reuse = o.coarse_reuse >= 0 ? o.coarse_reuse : (nel < kSerialElements ? E::kAutoCoarseReuse : 0);
    hist.resize(std::size_t(recycle));
    for (auto& h : hist) zero(h, nd);
    for_box<D>(g0.nn, [&](const C& c) {
      const Index ext_node = external_node(c);
      for (int d = 0; d < D; ++d) {
        const Index i = d * g0.N + g0.node(c);
        if (fixed_dof[D * ext_node + d]) fixed.push_back(i);
        else L0.freemask[i] = 1.0;
      }
    });
    for_box<D>(g0.ne, [&](const C& c) {
      bool any = false;
      for (int qn = 0; qn < NQ; ++qn)
        for (int d = 0; d < D; ++d) any = any || L0.freemask[d * g0.N + g0.node(c) + L0.off[qn]] == 0.0;
      elem_fixed[g0.element(c)] = any;
    });

    // Level-1 element matrices of unconstrained children: M_c = P_c^T KE P_c.
    if (nlev >= 2) {
      M.assign(std::size_t(NQ) * NK, 0.0);
      std::array<double, NK> T{};
      for (int c = 0; c < L0.nchild; ++c) E::galerkin(KE.data(), L0.W.data() + c * NQ * NQ, M.data() + c * NK, T.data());
    }

    // Coarsest level.
    const Level<D>& Lc = lev[nlev - 1];
    border = make_band_order(Lc.g);
    band = BandCholesky(border.dofs, border.bw);
    bandvec.assign(border.dofs, 0.0);

    // Thread plans and scratch.
    fine_plan = make_slab_plan<D>(g0.ne, threads, /*allow_axis0=*/false, g0.elements_real(), E::kSerialBelow.nodes);
    top_plan = make_slab_plan<D>(Lc.g.ne, E::kParallelGalerkin ? threads : 1, /*allow_axis0=*/true,
                                 g0.elements_real(), E::kSerialBelow.nodes);
    scratch.assign(std::size_t(std::max(fine_plan.threads, top_plan.threads)) * (nlev + 1) * NK, 0.0);
    // Slab t's fixed dofs: node layers (bounds[t], bounds[t+1]] along the slab axis (slab 0 from 0).
    fixed_by_slab.assign(fine_plan.threads, {});
    for (Index i : fixed) {
      const Index n = i % g0.N;
      const int c = int((n - g0.margin) / g0.stride[fine_plan.axis] % g0.nn[fine_plan.axis]);
      int t = 0;
      while (t + 1 < fine_plan.threads && c > fine_plan.bounds[t + 1]) ++t;
      fixed_by_slab[t].push_back(i);
    }
  }

  // Index of fine node c in the caller's numbering (top88 / top3d: rows fastest, then x, then z).
  Index external_node(const C& c) const {
    const Grid<D>& g = lev[0].g;
    Index n = 0, w = 1;
    for (int a = 0; a < D; ++a, w *= g.nn[a - 1]) n += c[a] * w;
    return n;
  }

  // Vector helpers: f(i) on [0, n) entries; f(lo, hi) on the node slots [begin, end) of level l.
  template <typename F>
  void for_entries(Index n, F&& fn) const {
    parallel_for(n, threads, E::kSerialBelow.entries, fn);
  }
  template <typename F>
  void ranges(int l, F&& fn) const {
    const Grid<D>& g = lev[l].g;
    parallel_chunks(g.end - g.begin, threads, E::kSerialBelow.slots, [&](Index lo, Index hi) {
      fn(g.begin + lo, g.begin + hi);
      return 0.0;
    });
  }
  template <typename F>
  void for_nodes(int l, F&& fn) const {
    const Grid<D>& g = lev[l].g;
    parallel_for(g.end - g.begin, threads, E::kSerialBelow.slots, [&](Index t) { fn(g.begin + t); });
  }
  // f(col, c) for every node column of level l (c: its coordinates, c[0] = 0).
  template <typename F>
  void for_columns(const Grid<D>& g, F&& fn) const {
    const Index n = g.columns();
    if (threads <= 1 || g.nodes_real() <= E::kSerialBelow.nodes) {
      team_serial([&]() {
        for (Index col = 0; col < n; ++col) fn(col, column_coords<D>(col, g.nn));
      });
      return;
    }
#ifdef _OPENMP
    if (tl_team) {  // in a team: this thread's share of the columns
#pragma omp for schedule(static)
      for (Index col = 0; col < n; ++col) fn(col, column_coords<D>(col, g.nn));
      return;
    }
#pragma omp parallel for num_threads(threads) schedule(static)
#endif
    for (Index col = 0; col < n; ++col) fn(col, column_coords<D>(col, g.nn));
  }

  // -------------------------------------------------------------------------------------------
  // 3. Per-solve set-up: moduli, Galerkin operators, diagonals, coarsest factorisation,
  //    eigenvalue estimates.
  // -------------------------------------------------------------------------------------------

  void load_moduli(const Eigen::VectorXd& Ev) {
    const Grid<D>& g = lev[0].g;
    const Index ncol = g.elements_real() / g.ne[0];
    for (Index col = 0; col < ncol; ++col) {
      const double* src = Ev.data() + col * g.ne[0];
      std::copy(src, src + g.ne[0], Ep.data() + g.element(column_coords<D>(col, g.ne)));
    }
  }

  void fine_element_matrix(const C& c, double* K) const {
    const Level<D>& L0 = lev[0];
    const Index e = L0.g.element(c);
    const double Ee = Ep[e];
    for (int t = 0; t < NK; ++t) K[t] = Ee * KE[t];
    if (!elem_fixed[e]) return;
    const Index n0 = L0.g.node(c);
    double m[NE];
    for (int qn = 0; qn < NQ; ++qn)
      for (int d = 0; d < D; ++d) m[D * qn + d] = L0.freemask[d * L0.g.N + n0 + L0.off[qn]];
    for (int r = 0; r < NE; ++r)
      for (int cc = 0; cc < NE; ++cc) K[r * NE + cc] *= m[r] * m[cc];
  }

  // Galerkin element matrix of element c of level l into S[l*NK], recursively from its children
  // (scattering each child into its level's stencil on the way).
  void build_element(int l, const C& c, double* S) {
    double* K = S + std::size_t(l) * NK;
    double* T = S + std::size_t(nlev) * NK;
    if (l == 0) {
      fine_element_matrix(c, K);
      return;
    }
    std::fill(K, K + NK, 0.0);
    const Level<D>& F = lev[l - 1];
    for (int ch = 0; ch < F.nchild; ++ch) {
      C cc{};
      bool inside = true;
      for (int a = 0; a < D; ++a) {
        cc[a] = c[a] * F.fac[a] + F.child[ch][a];
        inside = inside && cc[a] < F.g.ne[a];
      }
      if (!inside) continue;  // overhang
      if (l == 1 && !elem_fixed[F.g.element(cc)]) {
        E::axpy(Ep[F.g.element(cc)], M.data() + ch * NK, K);
        continue;
      }
      build_element(l - 1, cc, S);
      const double* Kc = S + std::size_t(l - 1) * NK;
      if (l >= 2) scatter_stencil(l - 1, cc, Kc);
      E::galerkin(Kc, F.W.data() + ch * NQ * NQ, K, T);
    }
    // Exact symmetry, so that the stored operator (float or double) is exactly symmetric.
    for (int r = 0; r < NE; ++r)
      for (int cc = r + 1; cc < NE; ++cc) {
        const double s = 0.5 * (K[r * NE + cc] + K[cc * NE + r]);
        K[r * NE + cc] = K[cc * NE + r] = s;
      }
  }

  // Stencil slot of node qb seen from node qa of one element, or -1 where a half stencil stores
  // the pair as its mirror at qb.
  static constexpr std::array<int, NQ * NQ> kPairSlot = []() {
    std::array<int, NQ * NQ> t{};
    for (int qa = 0; qa < NQ; ++qa)
      for (int qb = 0; qb < NQ; ++qb) {
        int s = 0;
        for (int a = 0, w = 1; a < D; ++a, w *= 3) s += (((qb >> a) & 1) - ((qa >> a) & 1) + 1) * w;
        t[qa * NQ + qb] = s < stencil_slots() ? s : -1;
      }
    return t;
  }();

  // Adds element c's matrix K to level l's stencil. Entry c of node n is at sl.index(0, n) +
  // c * (entry stride: L in column blocks, N in whole arrays), so the index is computed once per
  // element node; the additions are those of sl.index() per entry, in the same order.
  void scatter_stencil(int l, const C& c, const double* K) {
    Level<D>& L = lev[l];
    const Index n0 = L.g.node(c);
    const Index cstride = L.sl.cblock ? L.sl.L : L.sl.N;
    auto scatter = [&](auto* A) {
      for (int qa = 0; qa < NQ; ++qa) {
        const Index base = L.sl.index(0, n0 + L.off[qa]);
        for (int qb = 0; qb < NQ; ++qb) {
          const int s = kPairSlot[qa * NQ + qb];
          if (s < 0) continue;  // half stencil: stored as its mirror at qb
          for (int a = 0; a < D; ++a) {
            const double* Kr = K + (D * qa + a) * NE + D * qb;
            auto* Ar = A + base + Index(s * D * D + a * D) * cstride;
            for (int b = 0; b < D; ++b) Ar[b * cstride] += static_cast<std::remove_reference_t<decltype(*A)>>(Kr[b]);
          }
        }
      }
    };
    if (!L.Af.empty()) scatter(L.Af.data());
    else scatter(L.Ad.data());
  }

  void scatter_band(const C& c, const double* K) {
    int rows[NE];
    for (int qn = 0; qn < NQ; ++qn) {
      C cn = c;
      for (int a = 0; a < D; ++a) cn[a] += (qn >> a) & 1;
      const int base = border.index(cn);
      for (int d = 0; d < D; ++d) rows[D * qn + d] = base + d;
    }
    for (int r = 0; r < NE; ++r)
      for (int cc = 0; cc < NE; ++cc)
        if (rows[r] >= rows[cc]) band.add_lower(rows[r], rows[cc], K[r * NE + cc]);
  }

  void invert_blocks(int l) {
    Level<D>& L = lev[l];
    const Index N = L.g.N;
    double* B = L.dinv.data();
    const double* fm = L.freemask.data();
    const bool scalar = !opt.block_jacobi;
    for_nodes(l, [&](Index n) {
      double m[D];
      for (int a = 0; a < D; ++a) m[a] = fm[a * N + n];
      E::invert_block(B, N, n, m, scalar);
    });
  }

  // The fine level's nodal blocks for the current moduli, the coarse levels as they were
  // (coarse reuse, MgcgOptions::coarse_reuse).
  void refresh_fine_only() {
    E::fine_diagonal(*this);
    invert_blocks(0);
  }

  void build_operators() {
    // Zero the assembled operators.
    for (Level<D>& L : lev) {
      float* af = L.Af.data();
      double* ad = L.Ad.data();
      for_entries(Index(L.Af.size()), [&](Index n) { af[n] = 0.0f; });
      for_entries(Index(L.Ad.size()), [&](Index n) { ad[n] = 0.0; });
    }
    band.zero();

    // Galerkin operators, one coarsest element's tree at a time (slabs keep scatters race-free).
    const int top = nlev - 1;
    const Grid<D>& gc = lev[top].g;
    run_slabs<D>(top_plan, gc.ne, [&](const C& lo, const C& hi) {
      int tid = 0;
#ifdef _OPENMP
      tid = omp_in_parallel() ? omp_get_thread_num() : 0;
#endif
      double* S = scratch.data() + std::size_t(tid) * (nlev + 1) * NK;
      C n{};
      for (int a = 0; a < D; ++a) n[a] = hi[a] - lo[a];
      for_box<D>(n, [&](const C& r) {
        C c{};
        for (int a = 0; a < D; ++a) c[a] = lo[a] + r[a];
        build_element(top, c, S);
        scatter_band(c, S + std::size_t(top) * NK);
      });
    });
    if (top > 0 && lev[0].has_stencil()) {  // optional assembled fine operator
      double* S = scratch.data();
      for_box<D>(lev[0].g.ne, [&](const C& c) {
        fine_element_matrix(c, S);
        scatter_stencil(0, c, S);
      });
    }

    // Diagonal blocks and free masks of the middle levels (a dof whose row is exactly 0 is fixed).
    for (int l = 1; l < top; ++l) {
      Level<D>& L = lev[l];
      const Index N = L.g.N;
      double* B = L.dinv.data();
      double* fm = L.freemask.data();
      const float* af = L.Af.empty() ? nullptr : L.Af.data();
      const double* ad = L.Ad.empty() ? nullptr : L.Ad.data();
      for_nodes(l, [&](Index n) {
        for (int t = 0; t < NB; ++t) {
          const Index c = L.sl.index((NS / 2) * D * D + kBlock.row[t] * D + kBlock.col[t], n);
          B[t * N + n] = af ? double(af[c]) : ad[c];
        }
        for (int a = 0; a < D; ++a) fm[a * N + n] = B[a * N + n] > 0 ? 1.0 : 0.0;
      });
      invert_blocks(l);
    }
    if (top > 0) {
      E::fine_diagonal(*this);
      invert_blocks(0);
    }

    // Coarsest: rows that are exactly 0 (all fine images fixed) become identity rows. (If the
    // coarsest is the fine grid, its mask stays the user's fixed dofs, which are those rows.)
    Level<D>& Lc = lev[top];
    for_box<D>(gc.nn, [&](const C& c) {
      for (int d = 0; d < D; ++d) {
        const int r = border.index(c) + d;
        const bool free_dof = band.diagonal(r) > 0;
        if (!free_dof) band.set_diagonal(r, 1.0);
        if (top > 0) Lc.freemask[d * gc.N + gc.node(c)] = free_dof ? 1.0 : 0.0;
      }
    });
    pivots_replaced = band.factorize();
  }

  void apply_dinv(int l, const double* r, double* z) const {
    const Level<D>& L = lev[l];
    const Index N = L.g.N;
    const double* B = L.dinv.data();
    for_nodes(l, [&](Index n) { E::block_mul(B, N, n, r, z); });
  }

  void estimate_eigenvalues() {
    for (int l = 0; l + 1 < nlev; ++l) {
      Level<D>& L = lev[l];
      // Fine level: the element bound lambda_max(D^-1 A) <= max_e lambda_max(D_e^-1 KE_e) (A and D
      // are sums of element terms E_e KE and E_e D_e; masking fixed dofs takes principal
      // submatrices, which can only lower it), independent of E: no Lanczos needed.
      // Coarse levels: 10 Lanczos steps, times 1.1.
      if (l == 0) {
        L.hi = fine_lambda_bound;
      } else {
        L.hi = kLambdaSafety * lanczos_lambda_max(
                                   D * L.g.N, kLanczosSteps, L.res.data(), L.d.data(), L.t.data(), L.x.data(),
                                   L.freemask.data(), threads, E::kSerialBelow.entries,
                                   [&](const double* x, double* y) { apply(l, x, y); },
                                   [&](const double* r, double* z) { apply_dinv(l, r, z); });
      }
      L.lo = L.hi / opt.chebyshev_ratio;
    }
  }

  void set_moduli(const Eigen::VectorXd& Ev) {
    const auto t0 = Clock::now();
    check_moduli(Ev, Grid<D>{internal(nel_ext)}.elements_real(), rule("", "*").c_str());
    load_moduli(Ev);
    // Coarse reuse: keep the coarse operators while they are young and the last first solve on
    // them took at most reuse_slack (1) CG iterations more than the first one on fresh ones.
    const bool reuse = coarse_reuse > 0 && nlev > 1 && coarse_age > 0 && coarse_age <= coarse_reuse &&
                       reuse_iterations <= fresh_iterations + reuse_slack;
    if (reuse) {
      refresh_fine_only();
      ++coarse_age;
    } else {
      build_operators();
      estimate_eigenvalues();
      coarse_age = 1;
      fresh_iterations = -1;
    }
    setup_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    moduli_set = true;
    solves_since_moduli = 0;
  }

  // set_moduli() as a copy of what `o` (a solver of the same system) computed in its last one:
  // everything set_moduli() writes that a solve reads (the moduli, each level's assembled
  // operator, nodal block inverses, free masks and Chebyshev interval, the coarsest factor).
  // Only reads `o`, which may be solving meanwhile (a solve writes none of these).
  void copy_moduli(const Multigrid& o) {
    if (!o.moduli_set) throw InputError("mgcg: copy_moduli_from a solver that has not run set_moduli(E)");
    bool same = o.nel_ext == nel_ext && o.nlev == nlev && o.KE == KE && o.fixed == fixed &&
                o.opt.block_jacobi == opt.block_jacobi && o.opt.float_coarse_stencils == opt.float_coarse_stencils &&
                o.opt.chebyshev_ratio == opt.chebyshev_ratio && o.Ep.size() == Ep.size() &&
                o.band.size() == band.size() && o.band.bandwidth() == band.bandwidth();
    for (int l = 0; same && l < nlev; ++l) {
      const Level<D>&A = lev[l], &B = o.lev[l];
      same = A.Af.size() == B.Af.size() && A.Ad.size() == B.Ad.size() && A.dinv.size() == B.dinv.size() &&
             A.freemask.size() == B.freemask.size();
    }
    if (!same) throw InputError("mgcg: copy_moduli_from a solver of another grid, element stiffness, supports or options");
    const auto t0 = Clock::now();
    auto copy = [](const auto& from, auto& to) { std::copy(from.begin(), from.end(), to.begin()); };
    copy(o.Ep, Ep);
    for (int l = 0; l < nlev; ++l) {
      const Level<D>& B = o.lev[l];
      Level<D>& A = lev[l];
      copy(B.Af, A.Af);
      copy(B.Ad, A.Ad);
      copy(B.dinv, A.dinv);
      copy(B.freemask, A.freemask);
      A.lo = B.lo;
      A.hi = B.hi;
    }
    band.copy_factor_from(o.band);
    pivots_replaced = o.pivots_replaced;
    setup_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    moduli_set = true;
  }

  // -------------------------------------------------------------------------------------------
  // 4. Operators, smoother, transfers, V-cycle.
  // -------------------------------------------------------------------------------------------

  void apply(int l, const double* x, double* y) {
    if (lev[l].has_stencil()) E::apply_stencil(*this, l, x, y);
    else E::apply_fine(*this, x, y);
  }

  // A coarse level in a team (E::kColumnStencil): each thread takes a fixed share of the node
  // columns for the stencil products and for the node-wise steps, which then need no barrier
  // between a product and the step that reads its output; the columns of a grid are consecutive
  // runs of stride[1] slots (stride[2] = stride[1] * nn[1]).
  bool column_team(int l) const { return E::kColumnStencil && tl_team && l > 0 && lev[l].has_stencil(); }
  struct ColShare {
    Index c0, c1;  ///< node columns [c0, c1)
    Index s0, s1;  ///< their node slots
  };
  ColShare col_share(int l) const {
    const Grid<D>& g = lev[l].g;
    const Index n = g.columns();
    Index T = 1, t = 0;
#ifdef _OPENMP
    T = tl_team->size;
    t = omp_get_thread_num();
#endif
    ColShare s;
    s.c0 = n * t / T;
    s.c1 = n * (t + 1) / T;
    s.s0 = g.margin + s.c0 * g.stride[1];
    s.s1 = g.margin + s.c1 * g.stride[1];
    return s;
  }

  // smooth() on a coarse level in a team (column_team): the same steps on this thread's columns,
  // one barrier per product: a product reads d from the neighbour columns, so the step after it
  // writes the new d over its output t (cheb_step_to) instead of over d, and the next product
  // reads it from there (the buffers alternate). Entered without a barrier after prolong_fine:
  // its first step reads and writes only this thread's slots, which no other thread reads
  // before the next barrier.
  void smooth_columns(int l, bool x_zero, bool need_residual) {
    if constexpr (E::kColumnStencil) {
      Level<D>& L = lev[l];
      const Index N = L.g.N;
      double *x = L.x.data(), *res = L.res.data();
      double *cur = L.d.data(), *out = L.t.data();
      const double* b = L.b.data();
      const double* B = L.dinv.data();
      const double theta = 0.5 * (L.hi + L.lo), delta = 0.5 * (L.hi - L.lo), sigma = theta / delta;
      double rho = 1.0 / sigma;
      const ColShare sh = col_share(l);
      E::cheb_first(B, b, res, cur, x, N, sh.s0, sh.s1, theta, x_zero);
#ifdef _OPENMP
#pragma omp barrier
#endif
      const int k = opt.smoother_degree;
      for (int it = 1; it <= k; ++it) {
        if (it == k && !need_residual) break;
        E::apply_stencil_columns(*this, l, cur, out, sh.c0, sh.c1);
        if (it == k) {
          correct_n(res, out, nullptr, nullptr, N, D, sh.s0, sh.s1);
#ifdef _OPENMP
#pragma omp barrier
#endif
          break;
        }
        const double rho_new = 1.0 / (2.0 * sigma - rho);
        const double c1 = rho_new * rho, c2 = 2.0 * rho_new / delta;
        E::cheb_step_to(B, out, res, cur, x, N, sh.s0, sh.s1, c1, c2);
#ifdef _OPENMP
#pragma omp barrier
#endif
        std::swap(cur, out);
        rho = rho_new;
      }
    } else {
      (void)l;
      (void)x_zero;
      (void)need_residual;
    }
  }

  // The smoother's fused steps (E::kFusedChebyshev, degree >= 2, outside the column teams):
  // smooth() and prolong_fine() leave out the passes over memory whose results are implied or
  // not read again (issue 28), with the same arithmetic, so the results stay bit for bit.
  bool fused_smoother(int l) const {
    return E::kFusedChebyshev && opt.fused_smoother && opt.smoother_degree >= 2 && !column_team(l);
  }

  // Chebyshev smoothing of A x = b on level l (Saad, Iterative Methods for Sparse Linear Systems,
  // 2nd ed., Alg. 12.1, preconditioned by D^-1). res holds b - A x on entry unless x_zero, and on
  // exit if need_residual. corrected: prolong_fine(l, true) left d = A t for res -= d (only with
  // fused_smoother(l)).
  void smooth(int l, bool x_zero, bool need_residual, bool corrected = false) {
    if constexpr (E::kColumnStencil) {
      if (column_team(l)) {
        smooth_columns(l, x_zero, need_residual);
        return;
      }
    }
    Level<D>& L = lev[l];
    const Index N = L.g.N;
    double *x = L.x.data(), *res = L.res.data(), *d = L.d.data(), *t = L.t.data();
    const double* b = L.b.data();
    const double* B = L.dinv.data();
    const double theta = 0.5 * (L.hi + L.lo), delta = 0.5 * (L.hi - L.lo), sigma = theta / delta;
    double rho = 1.0 / sigma;
    const int k = opt.smoother_degree;
    if constexpr (E::kFusedChebyshev) {
      if (fused_smoother(l)) {
        // First step: from 0 only d = D^-1 b / theta (res = b and x = d stay implied until the
        // next step writes them); from x, res -= d (A t) in the same pass when corrected.
        if (x_zero) ranges(l, [&](Index lo, Index hi) { E::cheb_first_d(B, b, d, N, lo, hi, theta); });
        else if (corrected)
          ranges(l, [&](Index lo, Index hi) { E::cheb_first_corrected(B, res, d, x, N, lo, hi, theta); });
        else ranges(l, [&](Index lo, Index hi) { E::cheb_first(B, b, res, d, x, N, lo, hi, theta, false); });
        for (int it = 1; it <= k; ++it) {
          if (it == k && !need_residual) break;
          apply(l, d, t);
          if (it == k) {
            ranges(l, [&](Index lo, Index hi) { correct_n(res, t, nullptr, nullptr, N, D, lo, hi); });
            break;
          }
          const double rho_new = 1.0 / (2.0 * sigma - rho);
          const double c1 = rho_new * rho, c2 = 2.0 * rho_new / delta;
          if (x_zero && it == 1)  // res = b - t, x = d + the new d
            ranges(l, [&](Index lo, Index hi) { E::cheb_step_from_b(B, t, b, res, d, x, N, lo, hi, c1, c2); });
          else if (!need_residual && it == k - 1)  // the last step: res and d are not read again
            ranges(l, [&](Index lo, Index hi) { E::cheb_step_x(B, t, res, d, x, N, lo, hi, c1, c2); });
          else
            ranges(l, [&](Index lo, Index hi) { E::cheb_step(B, t, res, d, x, N, lo, hi, c1, c2); });
          rho = rho_new;
        }
        return;
      }
    }
    (void)corrected;
    // d = D^-1 res / theta; x += d (x = d when starting from 0).
    ranges(l, [&](Index lo, Index hi) { E::cheb_first(B, b, res, d, x, N, lo, hi, theta, x_zero); });
    for (int it = 1; it <= k; ++it) {
      if (it == k && !need_residual) break;
      apply(l, d, t);
      if (it == k) {
        ranges(l, [&](Index lo, Index hi) { correct_n(res, t, nullptr, nullptr, N, D, lo, hi); });
        break;
      }
      const double rho_new = 1.0 / (2.0 * sigma - rho);
      const double c1 = rho_new * rho, c2 = 2.0 * rho_new / delta;
      ranges(l, [&](Index lo, Index hi) { E::cheb_step(B, t, res, d, x, N, lo, hi, c1, c2); });
      rho = rho_new;
    }
  }

  // b_coarse = mask * P^T res, separably: per coarse column, first the weighted sum of its fine
  // columns (up to 3 per axis), whole columns at a time (contiguous: vectorised), then down the
  // rows (up to three fine rows per coarse row).
  void restrict_residual(int l) {
    Level<D>& F = lev[l];
    Level<D>& Cl = lev[l + 1];
    const Grid<D>&gf = F.g, &gc = Cl.g;
    const double* r = F.res.data();
    double* b = Cl.b.data();
    const double* fm = Cl.freemask.data();
    const int nf0 = gf.nn[0];
    const AxisTransfer& tj = F.tr[0];
    for_columns(gc, [&](Index, const C& cc) {
      int tid = 0;
#ifdef _OPENMP
      tid = omp_in_parallel() ? omp_get_thread_num() : 0;
#endif
      double* col = F.rbuf.data() + std::size_t(tid) * D * nf0;
      // The fine columns of this coarse column: every combination of children along axes >= 1.
      C cnt{};
      cnt[0] = 1;
      for (int a = 1; a < D; ++a) cnt[a] = F.tr[a].rcount[cc[a]];
      bool first = true;
      for_box<D>(cnt, [&](const C& t) {
        C fc{};
        double w = 1;
        for (int a = D - 1; a >= 1; --a) {
          fc[a] = F.tr[a].rf[3 * cc[a] + t[a]];
          w = a == D - 1 ? F.tr[a].rw[3 * cc[a] + t[a]] : w * F.tr[a].rw[3 * cc[a] + t[a]];
        }
        const Index n0 = gf.node(fc);
        for (int d = 0; d < D; ++d) {
          double* c = col + d * nf0;
          const double* rs = r + d * gf.N + n0;
          if (first)
            for (int j = 0; j < nf0; ++j) c[j] = w * rs[j];
          else
            for (int j = 0; j < nf0; ++j) c[j] += w * rs[j];
        }
        first = false;
      });
      const Index m0 = gc.node(cc);
      for (int J = 0; J < gc.nn[0]; ++J) {
        double s[D] = {};
        for (int t = 0; t < tj.rcount[J]; ++t) {
          const int fj = tj.rf[3 * J + t];
          const double w = tj.rw[3 * J + t];
          for (int d = 0; d < D; ++d) s[d] += w * col[d * nf0 + fj];
        }
        const Index m = m0 + J;
        for (int d = 0; d < D; ++d) b[d * gc.N + m] = s[d] * fm[d * gc.N + m];
      }
    });
  }

  // t = mask * P x_coarse; x += t; res -= A t. P separably: every coarse column interpolated down
  // the fine rows once (tbuf), then each fine column is the weighted sum of its (up to 2^(D-1))
  // parent columns, contiguous and vectorised, added to x on the way.
  void prolong_add(int l) {
    prolong_coarse(l);
    prolong_fine(l);
  }

  // Every coarse column interpolated down the fine rows (tbuf).
  void prolong_coarse(int l) {
    Level<D>& F = lev[l];
    const Level<D>& Cl = lev[l + 1];
    const Grid<D>&gf = F.g, &gc = Cl.g;
    const double* xc = Cl.x.data();
    const int nf0 = gf.nn[0];
    double* cb = F.tbuf.data();
    const AxisTransfer& tj = F.tr[0];
    const int *pj0 = tj.pc0.data(), *pj1 = tj.pc1.data();
    const double *wj0 = tj.pw0.data(), *wj1 = tj.pw1.data();
    for_columns(gc, [&](Index cc, const C& c) {
      for (int d = 0; d < D; ++d) {
        const double* xs = xc + d * gc.N + gc.node(c);
        double* o = cb + (std::size_t(cc) * D + d) * nf0;
        for (int j = 0; j < nf0; ++j) o[j] = wj0[j] * xs[pj0[j]] + wj1[j] * xs[pj1[j]];
      }
    });
  }

  // The fine columns from tbuf (t, x += t), then res -= A t.
  void prolong_fine(int l) {
    constexpr int NP = 1 << (D - 1);  // parent columns of a fine column
    Level<D>& F = lev[l];
    const Level<D>& Cl = lev[l + 1];
    const Grid<D>&gf = F.g, &gc = Cl.g;
    double *t = F.t.data(), *x = F.x.data();
    const double* fm = F.freemask.data();
    const int nf0 = gf.nn[0];
    const double* cb = F.tbuf.data();
    auto fine_column = [&](const C& c) {
      // Parent p: bit a-1 of p picks pc0 or pc1 along axis a >= 1; weight = product over axes.
      std::array<Index, NP> pcol{};
      std::array<double, NP> pw{};
      for (int pp = 0; pp < NP; ++pp) {
        Index idx = 0, stride = 1;
        double w = 1;
        for (int a = D - 1; a >= 1; --a) {
          const bool one = (pp >> (a - 1)) & 1;
          const double wa = one ? F.tr[a].pw1[c[a]] : F.tr[a].pw0[c[a]];
          w = a == D - 1 ? wa : w * wa;
        }
        for (int a = 1; a < D; ++a) {
          const bool one = (pp >> (a - 1)) & 1;
          idx += (one ? F.tr[a].pc1[c[a]] : F.tr[a].pc0[c[a]]) * stride;
          stride *= gc.nn[a];
        }
        pcol[pp] = idx;
        pw[pp] = w;
      }
      const Index n0 = gf.node(c);
      for (int d = 0; d < D; ++d) {
        const double* a[NP];
        for (int pp = 0; pp < NP; ++pp) a[pp] = cb + (std::size_t(pcol[pp]) * D + d) * nf0;
        double* td = t + d * gf.N + n0;
        double* xd = x + d * gf.N + n0;
        const double* md = fm + d * gf.N + n0;
        for (int j = 0; j < nf0; ++j) {
          double s = pw[0] * a[0][j];
#pragma GCC unroll 4
          for (int pp = 1; pp < NP; ++pp) s += pw[pp] * a[pp][j];
          td[j] = s * md[j];
          xd[j] += td[j];
        }
      }
    };
    double* d = F.d.data();
    double* res = F.res.data();
    if constexpr (E::kColumnStencil) {
      if (column_team(l)) {  // this thread's columns; no barrier at the end (see smooth_columns)
        const ColShare sh = col_share(l);
        for (Index col = sh.c0; col < sh.c1; ++col) fine_column(column_coords<D>(col, gf.nn));
#ifdef _OPENMP
#pragma omp barrier
#endif
        E::apply_stencil_columns(*this, l, t, d, sh.c0, sh.c1);
        correct_n(res, d, nullptr, nullptr, gf.N, D, sh.s0, sh.s1);
        return;
      }
    }
    for_columns(gf, [&](Index, const C& c) { fine_column(c); });
    apply(l, t, d);
    if (fused_smoother(l)) return;  // res -= d in the post-smoother's first step (smooth(l, .., true))
    ranges(l, [&](Index lo, Index hi) { correct_n(res, d, nullptr, nullptr, gf.N, D, lo, hi); });
  }

  void coarse_solve() {
    Level<D>& Cl = lev[nlev - 1];
    const Grid<D>& g = Cl.g;
    for_box<D>(g.nn, [&](const C& c) {
      const int r = border.index(c);
      const Index n = g.node(c);
      for (int d = 0; d < D; ++d) bandvec[r + d] = Cl.b[d * g.N + n] * Cl.freemask[d * g.N + n];
    });
    band.solve(bandvec.data());
    for_box<D>(g.nn, [&](const C& c) {
      const int r = border.index(c);
      const Index n = g.node(c);
      for (int d = 0; d < D; ++d) Cl.x[d * g.N + n] = bandvec[r + d] * Cl.freemask[d * g.N + n];
    });
  }

  // The fine product y = A x in a team with slabs (fine_plan.threads > 1): f(lo, hi) scatters the
  // elements of the box [lo, hi) into y. Each thread first zeroes the node layers [bounds[t],
  // bounds[t+1]) of its slab (the last one up to the last node layer), which no other thread
  // writes before the phase barrier; after its phase 2 the node layers (bounds[t], bounds[t+1]]
  // (slab 0 from 0) are final, and it zeroes their fixed dofs: 2 barriers instead of 4. The
  // slots outside the node columns are 0 in every vector and never written. The sums are those
  // of run_slabs (same slabs, same phases).
  template <typename F>
  void fine_team_apply(double* y, F&& scatter) const {
#ifdef _OPENMP
    const Grid<D>& g = lev[0].g;
    const SlabPlan& plan = fine_plan;
    const int t = omp_get_thread_num();
    if (t < plan.threads) {
      const int a = plan.axis;
      const int z0 = plan.bounds[t], z1 = t + 1 == plan.threads ? g.nn[a] : plan.bounds[t + 1];
      // Runs of node columns: axis a's layers [z0, z1) within each index of the axes above a.
      Index outer = 1;
      for (int b = a + 1; b < D; ++b) outer *= g.nn[b];
      const Index run = Index(z1 - z0) * g.stride[a];
      for (Index o = 0; o < outer; ++o) {
        C c{};
        c[a] = z0;
        Index rest = o;
        for (int b = a + 1; b < D; ++b) {
          c[b] = int(rest % g.nn[b]);
          rest /= g.nn[b];
        }
        const Index n0 = g.node(c);
        for (int d = 0; d < D; ++d) std::fill(y + d * g.N + n0, y + d * g.N + n0 + run, 0.0);
      }
      C lo{}, hi = g.ne;
      lo[a] = plan.bounds[t];
      hi[a] = plan.bounds[t + 1] - 1;
      if (hi[a] > lo[a]) scatter(lo, hi);
    }
#pragma omp barrier
    if (t < plan.threads) {
      C lo{}, hi = g.ne;
      lo[plan.axis] = plan.bounds[t + 1] - 1;
      hi[plan.axis] = plan.bounds[t + 1];
      scatter(lo, hi);
      for (Index idx : fixed_by_slab[t]) y[idx] = 0.0;
    }
#pragma omp barrier
#else
    (void)y;
    (void)scatter;
#endif
  }

  // Level l and all coarser ones run every loop on one thread (common.hpp's thresholds).
  bool serial_level(int l) const {
    const Grid<D>& g = lev[l].g;
    return (l > 0 || fine_plan.threads == 1) && g.nodes_real() <= E::kSerialBelow.nodes &&
           g.end - g.begin <= E::kSerialBelow.slots && D * g.N <= E::kSerialBelow.entries;
  }

  // In a team, the V-cycle from the first level that runs on one thread down is one `single`
  // (one barrier for all the small levels and the coarsest solve).
  void vcycle(int l) {
    if (tl_team && (l == nlev - 1 || serial_level(l))) {
      team_serial([&]() { vcycle(l); });
      return;
    }
    if (l == nlev - 1) {
      coarse_solve();
      return;
    }
    smooth(l, /*x_zero=*/true, /*need_residual=*/true);
    if (column_team(l) && (l + 1 == nlev - 1 || serial_level(l + 1))) {
      // The coarser levels run on one thread anyway: restriction, their V-cycle and the coarse
      // half of the prolongation in one single.
      team_serial([&]() {
        restrict_residual(l);
        vcycle(l + 1);
        prolong_coarse(l);
      });
      prolong_fine(l);
    } else {
      restrict_residual(l);
      vcycle(l + 1);
      prolong_add(l);
    }
    smooth(l, /*x_zero=*/false, /*need_residual=*/false, /*corrected=*/fused_smoother(l));
  }

  // -------------------------------------------------------------------------------------------
  // 5. CG.
  // -------------------------------------------------------------------------------------------

  // Copies between the caller's dof vector and the internal layout (fixed dofs 0).
  template <typename F>
  void for_fine_nodes(F&& fn) const {
    const Grid<D>& g = lev[0].g;
    for_columns(g, [&](Index, const C& c0) {
      C c = c0;
      for (c[0] = 0; c[0] < g.nn[0]; ++c[0]) fn(D * external_node(c), g.node(c));
    });
  }

  MgcgStats solve(const Eigen::VectorXd& fext, Eigen::VectorXd& uext) {
    const auto t0 = Clock::now();
    if (!moduli_set) throw InputError("mgcg: solve(f, u) before set_moduli(E)");
    const Index nd_ext = ndof(nel_ext);
    const bool warm = check_rhs(fext, nd_ext, (std::to_string(D) + "*" + rule("+1", "*")).c_str(), uext);
    if (uext.size() != nd_ext) uext.resize(nd_ext);
    return solve_into(fext, uext, warm, t0);
  }

  // The same on a caller's column of ndof entries (warm start in, solution out): no copies.
  MgcgStats solve_in_place(const Eigen::Ref<const Eigen::VectorXd>& fext, Eigen::Ref<Eigen::VectorXd> uext) {
    const auto t0 = Clock::now();
    if (!moduli_set) throw InputError("mgcg: solve(f, u) before set_moduli(E)");
    const Index nd_ext = ndof(nel_ext);
    const std::string nd_rule = std::to_string(D) + "*" + rule("+1", "*");
    require(uext.size() == nd_ext, "mgcg u (in place)", double(uext.size()), "entries", ("must be " + nd_rule).c_str());
    const bool warm = check_rhs(fext, nd_ext, nd_rule.c_str(), uext);
    return solve_into(fext, uext, warm, t0);
  }

  // The same with the load in column `col` of a sparse matrix whose rows are the caller's dofs.
  MgcgStats solve_in_place(const Eigen::SparseMatrix<double>& F, Index col, Eigen::Ref<Eigen::VectorXd> uext) {
    const auto t0 = Clock::now();
    if (!moduli_set) throw InputError("mgcg: solve(f, u) before set_moduli(E)");
    const Index nd_ext = ndof(nel_ext);
    const std::string nd_rule = std::to_string(D) + "*" + rule("+1", "*");
    require(F.rows() == nd_ext, "mgcg F rows", double(F.rows()), "", ("must be " + nd_rule).c_str());
    require(col >= 0 && col < F.cols(), "mgcg F column", double(col), "", "must be a column of F");
    require(uext.size() == nd_ext, "mgcg u (in place)", double(uext.size()), "entries", ("must be " + nd_rule).c_str());
    for (Eigen::SparseMatrix<double>::InnerIterator it(F, col); it; ++it)
      require_finite(it.value(), "mgcg f[" + std::to_string(it.row()) + "]", "N");
    bool warm = true;
    for (Index n = 0; n < nd_ext && warm; ++n) warm = std::isfinite(uext[n]);
    const Grid<D>& g = lev[0].g;
    const double* fm = lev[0].freemask.data();
    const Index nd = D * g.N;
    // f into r: zeros, then the column's entries at their internal slots (the dense load's values).
    auto load_f = [&](double* r) {
      for_entries(nd, [&](Index i) { r[i] = 0.0; });
      for (Eigen::SparseMatrix<double>::InnerIterator it(F, col); it; ++it) {
        const Index node = Index(it.row()) / D;
        const int d = int(Index(it.row()) % D);
        C c{};
        Index rest = node;
        for (int a = 0; a < D; ++a) {
          c[a] = int(rest % g.nn[a]);
          rest /= g.nn[a];
        }
        const Index k = d * g.N + g.node(c);
        r[k] = it.value() * fm[k];
      }
    };
    return solve_with(load_f, uext, warm, t0);
  }

  // solve()'s body: uext has ndof entries (read when warm).
  MgcgStats solve_into(const Eigen::Ref<const Eigen::VectorXd>& fext, Eigen::Ref<Eigen::VectorXd> uext, bool warm,
                       Clock::time_point t0) {
    const Grid<D>& g = lev[0].g;
    const Index nd = D * g.N;
    const double* fm = lev[0].freemask.data();
    auto load_f = [&](double* r) {
      for_entries(nd, [&](Index i) { r[i] = 0.0; });
      for_fine_nodes([&](Index ext, Index n) {
        for (int d = 0; d < D; ++d) r[d * g.N + n] = fext[ext + d] * fm[d * g.N + n];
      });
    };
    return solve_with(load_f, uext, warm, t0);
  }

  // Recycling (MgcgOptions::recycle): u becomes the combination u = V c of the basis V = (u if
  // warm, the kept solutions newest first) that minimises the energy error ||u - K^-1 f||_K,
  // i.e. (V^T K V) c = V^T f (a Galerkin projection onto span V; Wang, de Sturler & Paulino,
  // IJNME 69 (2007) recycle Krylov subspaces across design iterations the same way). The
  // caller's warm start is in V, so the start is never worse than it in the energy norm;
  // nearly parallel solutions (late design iterations) are handled by a pseudo-inverse of the
  // unit-diagonal scaled Gram matrix. r holds f (masked). Costs one fine product per vector.
  void project_warm_start(bool warm) {
    const Index nd = D * lev[0].g.N;
    std::array<const double*, 9> v{};
    int m = 0;
    if (warm) v[m++] = u.data();
    for (int k = 0; k < hist_count; ++k) {
      const double* h = hist[std::size_t((hist_next - 1 - k + recycle) % recycle)].data();
      // The caller's warm start is usually the last solution itself (the SIMP loop's U).
      if (!(warm && k == 0 && std::memcmp(h, u.data(), sizeof(double) * std::size_t(nd)) == 0)) v[m++] = h;
    }
    if (m == 0 || (warm && m == 1)) return;  // nothing to combine
    const double* f = lev[0].b.data();
    // Fixed maximum sizes: no heap allocation in solve().
    using Mat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 9, 9>;
    using Vec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 9, 1>;
    Mat G(m, m);
    Vec g(m), s(m);
    double* w = lev[0].d.data();  // A v_j; d (CG's q, the V-cycle's) is free until CG starts
    for (int j = 0; j < m; ++j) {
      apply(0, v[j], w);
      for (int i = 0; i <= j; ++i) G(i, j) = G(j, i) = dot_n(v[i], w, nd);
      g[j] = dot_n(v[j], f, nd);
    }
    for (int i = 0; i < m; ++i) s[i] = G(i, i) > 0 ? 1.0 / std::sqrt(G(i, i)) : 0.0;
    const Mat Gs = s.asDiagonal() * G * s.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Mat> eig(Gs);
    if (eig.info() != Eigen::Success) return;
    const Vec lam = eig.eigenvalues();
    const double cut = 1e-12 * lam.cwiseAbs().maxCoeff();
    Vec c = Vec::Zero(m);
    const Vec gs = s.cwiseProduct(g);
    for (int k = 0; k < m; ++k)
      if (lam[k] > cut) c += eig.eigenvectors().col(k) * (eig.eigenvectors().col(k).dot(gs) / lam[k]);
    c = s.cwiseProduct(c);
    // Energy functional J(u) = u^T K u / 2 - f^T u of the combination against the warm start's.
    const double J = 0.5 * c.dot(G * c) - c.dot(g);
    const double J0 = warm ? 0.5 * G(0, 0) - g[0] : 0.0;
    if (!(J < J0) || !c.allFinite()) return;
    double* t = lev[0].t.data();  // free until the V-cycle
    for (Index i = 0; i < nd; ++i) {
      double acc = 0;
      for (int k = 0; k < m; ++k) acc += c[k] * v[k][i];
      t[i] = acc;
    }
    std::copy(t, t + nd, u.data());
  }

  // The solve, with load_f(r) writing f into r (all D N slots) in the internal layout.
  template <typename LoadF>
  MgcgStats solve_with(LoadF& load_f, Eigen::Ref<Eigen::VectorXd> uext, bool warm, Clock::time_point t0) {
    MgcgStats st;
    st.levels = nlev;
    st.coarse_pivots_replaced = pivots_replaced;
    st.coarse_reused = coarse_age > 1;
    st.setup_seconds = setup_seconds;

    // u into the internal layout; f into r (= lev[0].b) whenever CG forms its true residual
    // (no vector of its own: the caller's column is read again instead).
    const Grid<D>& g = lev[0].g;
    const Index nd = D * g.N;
    const double* fm = lev[0].freemask.data();
    std::fill(u.begin(), u.end(), 0.0);
    if (warm)
      for_fine_nodes([&](Index ext, Index n) {
        for (int d = 0; d < D; ++d) u[d * g.N + n] = uext[ext + d] * fm[d * g.N + n];
      });
    load_f(lev[0].b.data());

    const double fnorm = std::sqrt(E::norm2(lev[0].b.data(), nd, threads));
    if (fnorm == 0) {
      uext.setZero();
      st.converged = true;
      st.solve_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
      return st;
    }
    const bool first_case = ++solves_since_moduli == 1;
    if (recycle > 0 && first_case) project_warm_start(warm);  // reads r = f, writes u
    // Preconditioned CG (mg/common.hpp), r = lev[0].b, z = lev[0].x.
    // All of CG on one team of threads (one parallel region per solve; every thread runs pcg).
    const double tol = opt.rtol * fnorm;
    PcgResult cg;
    run_team(threads, [&]() {
      const PcgResult r = pcg(
          nd, u.data(), load_f, /*r_holds_f=*/true, lev[0].b.data(), lev[0].x.data(), p.data(), lev[0].d.data(),
          tol, opt.max_iterations, threads, E::kSerialBelow.entries,
          [&](const double* x, double* y) { apply(0, x, y); }, [&]() { vcycle(0); });
#ifdef _OPENMP
      if (omp_get_thread_num() == 0) cg = r;
#else
      cg = r;
#endif
    });
    if (first_case) {
      if (fresh_iterations < 0) fresh_iterations = cg.iterations;
      reuse_iterations = cg.iterations;
    }
    if (recycle > 0 && first_case) {
      auto& h = hist[std::size_t(hist_next)];
      std::copy(u.begin(), u.begin() + nd, h.begin());
      hist_next = (hist_next + 1) % recycle;
      hist_count = std::min(hist_count + 1, recycle);
    }
    st.iterations = cg.iterations;
    st.relative_residual = cg.rnorm / fnorm;
    st.converged = cg.rnorm <= tol;

    // Write u back in the caller's layout.
    for_fine_nodes([&](Index ext, Index n) {
      for (int d = 0; d < D; ++d) uext[ext + d] = u[d * g.N + n];
    });
    st.solve_seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return st;
  }
};

}  // namespace blue::topopt::mg

namespace blue::topopt {

// The public members of MgcgSolver<Dim> (mgcg.hpp), instantiated by mgcg_quad4.cpp and
// mgcg_hex8.cpp after their Element<Dim>.

template <int Dim>
struct MgcgSolver<Dim>::Impl : mg::Multigrid<Dim> {
  using mg::Multigrid<Dim>::Multigrid;
};

template <int Dim>
MgcgSolver<Dim>::MgcgSolver(const std::array<int, Dim>& nel, const ElementMatrix& KE_unitE,
                            const std::vector<char>& fixed_dof, const Options& options) {
  using MG = mg::Multigrid<Dim>;
  MG::check_dims(nel);
  mg::check_options(options);
  const std::size_t nd = std::size_t(MG::ndof(nel));
  if (fixed_dof.size() != nd) {
    std::ostringstream m;
    m << "mgcg fixed_dof: size " << fixed_dof.size() << ", expected " << Dim << "*" << MG::rule("+1", "*")
      << " = " << nd;
    throw InputError(m.str());
  }
  std::string grid = "mgcg grid ";
  for (int a = 0; a < Dim; ++a) grid += (a ? "x" : "") + std::to_string(nel[a]);
  mg::check_memory(estimate_memory_bytes(nel, options), grid);
  impl_ = std::make_unique<Impl>(nel, KE_unitE.data(), fixed_dof, options);
}

template <int Dim>
MgcgSolver<Dim>::~MgcgSolver() = default;
template <int Dim>
MgcgSolver<Dim>::MgcgSolver(MgcgSolver&&) noexcept = default;
template <int Dim>
MgcgSolver<Dim>& MgcgSolver<Dim>::operator=(MgcgSolver&&) noexcept = default;

template <int Dim>
int MgcgSolver<Dim>::levels() const {
  return impl_->nlev;
}
template <int Dim>
int MgcgSolver<Dim>::threads() const {
  return impl_->threads;
}

template <int Dim>
std::array<int, Dim> MgcgSolver<Dim>::level_elements(int l) const {
  require(l >= 0 && l < impl_->nlev, "mgcg level", l, "", "must be in 0..levels()-1");
  return Impl::internal(impl_->lev[l].g.ne);  // the swap of axes 0 and 1 is its own inverse
}

template <int Dim>
std::size_t MgcgSolver<Dim>::estimate_memory_bytes(const std::array<int, Dim>& nel, const Options& options) {
  return Impl::estimate_memory_bytes(nel, options);
}

template <int Dim>
MgcgStats MgcgSolver<Dim>::solve(const Eigen::VectorXd& E_element, const Eigen::VectorXd& fext,
                                 Eigen::VectorXd& uext) {
  const auto t0 = Impl::Clock::now();
  const std::array<int, Dim>& nel = impl_->nel_ext;
  mg::check_solve_inputs(E_element, mg::Grid<Dim>{nel}.elements_real(), Impl::rule("", "*").c_str(), fext,
                         Impl::ndof(nel), (std::to_string(Dim) + "*" + Impl::rule("+1", "*")).c_str(), uext);
  set_moduli(E_element);
  MgcgStats st = solve(fext, uext);
  st.solve_seconds = std::chrono::duration<double>(Impl::Clock::now() - t0).count();
  return st;
}

template <int Dim>
void MgcgSolver<Dim>::set_moduli(const Eigen::VectorXd& E_element) {
  impl_->set_moduli(E_element);
}

template <int Dim>
void MgcgSolver<Dim>::copy_moduli_from(const MgcgSolver& built) {
  impl_->copy_moduli(*built.impl_);
}

template <int Dim>
MgcgStats MgcgSolver<Dim>::solve(const Eigen::VectorXd& fext, Eigen::VectorXd& uext) {
  return impl_->solve(fext, uext);
}

template <int Dim>
MgcgStats MgcgSolver<Dim>::solve_in_place(const Eigen::Ref<const Eigen::VectorXd>& f, Eigen::Ref<Eigen::VectorXd> u) {
  return impl_->solve_in_place(f, u);
}

template <int Dim>
MgcgStats MgcgSolver<Dim>::solve_in_place(const Eigen::SparseMatrix<double>& F, Eigen::Index column,
                                          Eigen::Ref<Eigen::VectorXd> u) {
  return impl_->solve_in_place(F, column, u);
}

template <int Dim>
void MgcgSolver<Dim>::set_rtol(double rtol) {
  require(rtol > 0 && rtol < 1, "mgcg.rtol", rtol, "", "must be in (0, 1)");
  impl_->opt.rtol = rtol;
}

}  // namespace blue::topopt
