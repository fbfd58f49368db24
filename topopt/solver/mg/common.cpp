// Element-independent helpers of the multigrid-CG solvers (see common.hpp).
#include "topopt/solver/mg/common.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>
#include <string>

#include "core/input_error.hpp"
#include "topopt/solver/mg/simd.hpp"

#include <Eigen/Eigenvalues>

#ifdef _OPENMP
#include <omp.h>
#endif

namespace blue::topopt::mg {

int hardware_threads() {
#ifdef _OPENMP
  return std::max(1, omp_get_num_procs());
#else
  return 1;
#endif
}

std::size_t available_memory_bytes() {
  std::ifstream in("/proc/meminfo");
  std::string key;
  std::size_t kb = 0;
  std::string unit;
  while (in >> key >> kb >> unit)
    if (key == "MemAvailable:") return kb * 1024;
  return 0;
}

void check_memory(std::size_t need, const std::string& what) {
  const std::size_t avail = available_memory_bytes();
  if (avail > 0 && need > avail) {
    std::ostringstream m;
    m << what << ": needs about " << double(need) / (1 << 20) << " MiB, but only "
      << double(avail) / (1 << 20) << " MiB are available: use a coarser grid";
    throw InputError(m.str());
  }
}

void check_options(const MgcgOptions& o) {
  require(o.rtol > 0 && o.rtol < 1, "mgcg.rtol", o.rtol, "", "must be in (0, 1)");
  require(o.max_iterations >= 1, "mgcg.max_iterations", o.max_iterations, "", "must be >= 1");
  require(o.levels >= 0, "mgcg.levels", o.levels, "", "must be >= 0 (0 = auto)");
  require(o.threads >= 0, "mgcg.threads", o.threads, "", "must be >= 0 (0 = all cores)");
  require(o.smoother_degree >= 1 && o.smoother_degree <= 8, "mgcg.smoother_degree",
          o.smoother_degree, "", "must be in 1..8");
  require(o.chebyshev_ratio > 1, "mgcg.chebyshev_ratio", o.chebyshev_ratio, "", "must be > 1");
  require(o.coarse_work > 0, "mgcg.coarse_work", o.coarse_work, "", "must be > 0");
  require(o.recycle >= -1 && o.recycle <= 8, "mgcg.recycle", o.recycle, "", "must be in -1..8 (-1 = auto)");
  require(o.coarse_reuse >= -1 && o.coarse_reuse <= 1000, "mgcg.coarse_reuse", o.coarse_reuse, "",
          "must be in -1..1000 (-1 = auto)");
}

bool check_solve_inputs(const Eigen::VectorXd& E, Index nel, const char* nel_rule, const Eigen::VectorXd& f,
                        Index ndof, const char* ndof_rule, const Eigen::VectorXd& u) {
  check_moduli(E, nel, nel_rule);
  return check_rhs(f, ndof, ndof_rule, u);
}

void check_moduli(const Eigen::VectorXd& E, Index nel, const char* nel_rule) {
  if (E.size() != nel) {
    std::ostringstream m;
    m << "mgcg E_element: size " << E.size() << ", expected " << nel_rule << " = " << nel;
    throw InputError(m.str());
  }
  for (Index e = 0; e < nel; ++e)
    if (!(std::isfinite(E[e]) && E[e] > 0)) {
      std::ostringstream m;
      m << "mgcg E_element[" << e << "] = " << E[e] << ": must be finite and > 0";
      throw InputError(m.str());
    }
}

bool check_rhs(const Eigen::Ref<const Eigen::VectorXd>& f, Index ndof, const char* ndof_rule,
               const Eigen::Ref<const Eigen::VectorXd>& u) {
  if (f.size() != ndof) {
    std::ostringstream m;
    m << "mgcg f: size " << f.size() << ", expected " << ndof_rule << " = " << ndof;
    throw InputError(m.str());
  }
  for (Index n = 0; n < ndof; ++n)
    if (!std::isfinite(f[n])) require_finite(f[n], "mgcg f[" + std::to_string(n) + "]", "N");
  if (u.size() != 0 && u.size() != ndof) {
    std::ostringstream m;
    m << "mgcg u (warm start): size " << u.size() << ", expected 0 or " << ndof;
    throw InputError(m.str());
  }
  if (u.size() != ndof) return false;
  for (Index n = 0; n < ndof; ++n)
    if (!std::isfinite(u[n])) return false;
  return true;
}

double prepare_element_stiffness(const double* KE, int nodes, int dofs, const int* perm, bool block, double* out) {
  const int n = nodes * dofs;
  const Eigen::Map<const Eigen::MatrixXd> K0(KE, n, n);
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) {
      const double v = K0(r, c);
      require(std::isfinite(v), "mgcg KE_unitE entry", v, "N/m", "must be finite");
      require(std::abs(v - K0(c, r)) <= 1e-12 * std::abs(K0(r, r)) + 1e-300, "mgcg KE_unitE asymmetry",
              v - K0(c, r), "N/m", "KE must be symmetric");
    }
  Eigen::MatrixXd K(n, n), D = Eigen::MatrixXd::Zero(n, n);
  for (int qa = 0; qa < nodes; ++qa)
    for (int a = 0; a < dofs; ++a)
      for (int qb = 0; qb < nodes; ++qb)
        for (int b = 0; b < dofs; ++b) {
          const int ea = dofs * perm[qa] + a, eb = dofs * perm[qb] + b;
          K(dofs * qa + a, dofs * qb + b) = 0.5 * (K0(ea, eb) + K0(eb, ea));
        }
  for (int r = 0; r < n; ++r) require(K(r, r) > 0, "mgcg KE_unitE diagonal", K(r, r), "N/m", "must be > 0");
  for (int r = 0; r < n; ++r)
    for (int c = 0; c < n; ++c) out[r * n + c] = K(r, c);
  for (int q = 0; q < nodes; ++q)
    for (int a = 0; a < dofs; ++a)
      for (int b = 0; b < dofs; ++b)
        if (block || a == b) D(dofs * q + a, dofs * q + b) = K(dofs * q + a, dofs * q + b);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, D, Eigen::EigenvaluesOnly);
  require(es.info() == Eigen::Success, "mgcg KE_unitE", K(0, 0), "N/m",
          "must be symmetric positive semi-definite with positive diagonal blocks");
  return 1.001 * es.eigenvalues().maxCoeff();
}

bool reflection_blocks(const double* KE, int dims, const int* flip_axis, double* blocks) {
  const int nq = 1 << dims, n = nq * dims;
  auto walsh = [](int t, int q) { return (__builtin_popcount(unsigned(t & q)) & 1) ? -1.0 : 1.0; };
  // T = H KE H, H[(t, d), (q, d)] = walsh(t, q).
  std::vector<double> T(std::size_t(n) * n, 0.0), R(std::size_t(n) * n, 0.0);
  for (int r = 0; r < n; ++r)
    for (int t = 0; t < nq; ++t)
      for (int d = 0; d < dims; ++d) {
        double s = 0;
        for (int q = 0; q < nq; ++q) s += KE[r * n + dims * q + d] * walsh(t, q);
        R[r * n + dims * t + d] = s;
      }
  double big = 0;
  for (int t = 0; t < nq; ++t)
    for (int d = 0; d < dims; ++d)
      for (int c = 0; c < n; ++c) {
        double s = 0;
        for (int q = 0; q < nq; ++q) s += walsh(t, q) * R[(dims * q + d) * n + c];
        T[(dims * t + d) * n + c] = s;
        big = std::max(big, std::abs(s));
      }
  auto cls = [&](int t, int d) { return t ^ (1 << flip_axis[d]); };
  for (int t = 0; t < nq; ++t)
    for (int d = 0; d < dims; ++d)
      for (int u = 0; u < nq; ++u)
        for (int e = 0; e < dims; ++e)
          if (cls(t, d) != cls(u, e) && !(std::abs(T[(dims * t + d) * n + dims * u + e]) <= 1e-12 * big)) return false;
  const double scale = 1.0 / double(nq * nq);
  for (int s = 0; s < nq; ++s)
    for (int d = 0; d < dims; ++d)
      for (int e = 0; e < dims; ++e) {
        const int t = s ^ (1 << flip_axis[d]), u = s ^ (1 << flip_axis[e]);
        blocks[(s * dims + d) * dims + e] = T[(dims * t + d) * n + dims * u + e] * scale;
      }
  return true;
}

double hash_uniform(std::uint64_t i) {
  std::uint64_t z = i + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return double(z >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

double tridiagonal_max_eigenvalue(const double* a, const double* b, int m) {
  double hi = 0, lo = 0;
  for (int i = 0; i < m; ++i) {
    const double r = (i > 0 ? std::abs(b[i - 1]) : 0.0) + (i + 1 < m ? std::abs(b[i]) : 0.0);
    hi = std::max(hi, a[i] + r);
    lo = std::min(lo, a[i] - r);
  }
  // count(x) = number of eigenvalues < x.
  auto count = [&](double x) {
    int c = 0;
    double d = 1;
    for (int i = 0; i < m; ++i) {
      d = a[i] - x - (i > 0 ? b[i - 1] * b[i - 1] / d : 0.0);
      if (d == 0) d = -1e-300;
      if (d < 0) ++c;
    }
    return c;
  };
  for (int it = 0; it < 200 && hi - lo > 1e-12 * std::max(1.0, std::abs(hi)); ++it) {
    const double mid = 0.5 * (lo + hi);
    if (count(mid) >= m) hi = mid; else lo = mid;
  }
  return hi;
}

double lanczos_max_from_cg(const double* alpha, const double* beta, int m) {
  if (m == 0) return 1.0;
  std::vector<double> a(m), b(m);
  for (int i = 0; i < m; ++i) {
    a[i] = 1.0 / alpha[i] + (i > 0 ? beta[i - 1] / alpha[i - 1] : 0.0);
    b[i] = std::sqrt(std::max(0.0, beta[i])) / alpha[i];
  }
  return tridiagonal_max_eigenvalue(a.data(), b.data(), m);
}

AxisTransfer make_axis_transfer(int nf, int nc, int fac) {
  AxisTransfer t;
  t.pc0.resize(nf); t.pc1.resize(nf); t.pw0.resize(nf); t.pw1.resize(nf);
  for (int fi = 0; fi < nf; ++fi) {
    if (fac == 1 || fi % 2 == 0) {
      const int c = fac == 1 ? fi : fi / 2;
      t.pc0[fi] = t.pc1[fi] = c; t.pw0[fi] = 1; t.pw1[fi] = 0;
    } else {
      t.pc0[fi] = fi / 2; t.pc1[fi] = fi / 2 + 1; t.pw0[fi] = t.pw1[fi] = 0.5;
    }
  }
  t.rf.assign(3 * nc, 0); t.rw.assign(3 * nc, 0.0); t.rcount.assign(nc, 0);
  for (int fi = 0; fi < nf; ++fi) {
    auto add = [&](int c, double w) {
      if (w == 0) return;
      const int k = t.rcount[c]++;
      t.rf[3 * c + k] = fi; t.rw[3 * c + k] = w;
    };
    add(t.pc0[fi], t.pw0[fi]);
    if (t.pc1[fi] != t.pc0[fi]) add(t.pc1[fi], t.pw1[fi]);
  }
  return t;
}

double child_node_weight(int dims, const int* fac, const int* child, int qf, int qc) {
  double w = 1;
  for (int a = 0; a < dims; ++a) {
    const int pos = child[a] + ((qf >> a) & 1);  // fine position in the coarse element
    const int bc = (qc >> a) & 1;
    if (fac[a] == 2) w *= bc ? pos / 2.0 : 1.0 - pos / 2.0;
    else w *= (pos == bc) ? 1.0 : 0.0;
  }
  return w;
}

using simd::v8d;

BLUE_MG_CLONES
double dot_n(const double* __restrict a, const double* __restrict b, Index n) {
  v8d s0 = {0, 0, 0, 0, 0, 0, 0, 0}, s1 = s0;
  Index t = 0;
  for (; t + 16 <= n; t += 16) {
    v8d a0, a1, b0, b1;
    BLUE_LD(a0, a + t); BLUE_LD(b0, b + t);
    BLUE_LD(a1, a + t + 8); BLUE_LD(b1, b + t + 8);
    s0 += a0 * b0;
    s1 += a1 * b1;
  }
  s0 += s1;
  double r = 0;
  for (int l = 0; l < 8; ++l) r += s0[l];
  for (; t < n; ++t) r += a[t] * b[t];
  return r;
}

BLUE_MG_CLONES
void sub_n(double* __restrict r, const double* __restrict f, const double* __restrict q, Index n) {
  for (Index t = 0; t < n; ++t) r[t] = f[t] - q[t];
}

BLUE_MG_CLONES
void sub_from_n(double* __restrict r, const double* __restrict q, Index n) {
  for (Index t = 0; t < n; ++t) r[t] -= q[t];
}

BLUE_MG_CLONES
void xpby_n(double* __restrict p, const double* __restrict z, double beta, Index n) {
  for (Index t = 0; t < n; ++t) p[t] = z[t] + beta * p[t];
}

BLUE_MG_CLONES
double cg_update_n(double* __restrict u, double* __restrict r, const double* __restrict p,
                   const double* __restrict q, double alpha, Index n) {
  v8d s = {0, 0, 0, 0, 0, 0, 0, 0};
  Index t = 0;
  for (; t + 8 <= n; t += 8) {
    v8d uu, rr, pp, qq;
    BLUE_LD(uu, u + t); BLUE_LD(rr, r + t); BLUE_LD(pp, p + t); BLUE_LD(qq, q + t);
    uu += alpha * pp;
    rr -= alpha * qq;
    s += rr * rr;
    BLUE_ST(u + t, uu);
    BLUE_ST(r + t, rr);
  }
  double sum = 0;
  for (int l = 0; l < 8; ++l) sum += s[l];
  for (; t < n; ++t) {
    u[t] += alpha * p[t];
    r[t] -= alpha * q[t];
    sum += r[t] * r[t];
  }
  return sum;
}

BLUE_MG_CLONES
void correct_n(double* __restrict res, const double* __restrict a, double* __restrict x,
               const double* __restrict t, Index N, int comps, Index begin, Index end) {
  for (int c = 0; c < comps; ++c) {
    const Index o = c * N;
    for (Index n = begin + o; n < end + o; ++n) res[n] -= a[n];
    if (x)
      for (Index n = begin + o; n < end + o; ++n) x[n] += t[n];
  }
}

#undef BLUE_LD
#undef BLUE_ST

}  // namespace blue::topopt::mg
