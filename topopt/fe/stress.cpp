#include "topopt/fe/stress.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "core/atomic_file.hpp"
#include "core/input_error.hpp"
#include "topopt/fe/assembly.hpp"

namespace blue::topopt {

double von_mises_2d(double sx, double sy, double txy) {
  return std::sqrt(std::max(0.0, sx * sx - sx * sy + sy * sy + 3 * txy * txy));
}

double von_mises_3d(const Eigen::Matrix<double, 6, 1>& s) {
  const double a = s[0] - s[1], b = s[1] - s[2], c = s[2] - s[0];
  return std::sqrt(std::max(0.0, 0.5 * (a * a + b * b + c * c) + 3 * (s[3] * s[3] + s[4] * s[4] + s[5] * s[5])));
}

namespace {

// Strain-displacement matrix B of a square Q4 (edge h) at natural point (xi, eta); node order
// and dofs as q4_stiffness.hpp: dN/dx = dN/dxi * 2/h.
Eigen::Matrix<double, 3, 8> q4_b(double xi, double eta, double h) {
  const double xn[4] = {-1, 1, 1, -1}, yn[4] = {-1, -1, 1, 1};
  Eigen::Matrix<double, 3, 8> B = Eigen::Matrix<double, 3, 8>::Zero();
  for (int n = 0; n < 4; ++n) {
    const double dx = 0.25 * xn[n] * (1 + eta * yn[n]) * 2.0 / h;
    const double dy = 0.25 * yn[n] * (1 + xi * xn[n]) * 2.0 / h;
    B(0, 2 * n) = dx;
    B(1, 2 * n + 1) = dy;
    B(2, 2 * n) = dy;
    B(2, 2 * n + 1) = dx;
  }
  return B;
}

// B of a cubic H8 (edge h) at (a, b, c); node order and Voigt order as hex8_stiffness.cpp.
Eigen::Matrix<double, 6, 24> h8_b(double a, double b, double c, double h) {
  const double xn[8] = {-1, 1, 1, -1, -1, 1, 1, -1};
  const double yn[8] = {-1, -1, 1, 1, -1, -1, 1, 1};
  const double zn[8] = {-1, -1, -1, -1, 1, 1, 1, 1};
  Eigen::Matrix<double, 6, 24> B = Eigen::Matrix<double, 6, 24>::Zero();
  for (int n = 0; n < 8; ++n) {
    const double dx = 0.125 * xn[n] * (1 + b * yn[n]) * (1 + c * zn[n]) * 2.0 / h;
    const double dy = 0.125 * yn[n] * (1 + a * xn[n]) * (1 + c * zn[n]) * 2.0 / h;
    const double dz = 0.125 * zn[n] * (1 + a * xn[n]) * (1 + b * yn[n]) * 2.0 / h;
    B(0, 3 * n) = dx;
    B(1, 3 * n + 1) = dy;
    B(2, 3 * n + 2) = dz;
    B(3, 3 * n + 1) = dz; B(3, 3 * n + 2) = dy;
    B(4, 3 * n) = dz;     B(4, 3 * n + 2) = dx;
    B(5, 3 * n) = dy;     B(5, 3 * n + 1) = dx;
  }
  return B;
}

// Stress operators S = D0 B at the centroid (row block 0) and at the Gauss points (blocks 1..).
std::vector<Eigen::MatrixXd> stress_operators(const Grid& g, double E, double nu) {
  const double gp = 1.0 / std::sqrt(3.0);
  std::vector<Eigen::MatrixXd> ops;
  if (!g.is3d()) {
    Eigen::Matrix3d D;  // plane stress
    D << 1, nu, 0, nu, 1, 0, 0, 0, (1 - nu) / 2;
    D *= E / (1 - nu * nu);
    ops.push_back(D * q4_b(0, 0, g.h));
    for (double xi : {-gp, gp})
      for (double eta : {-gp, gp}) ops.push_back(D * q4_b(xi, eta, g.h));
  } else {
    Eigen::Matrix<double, 6, 6> D = Eigen::Matrix<double, 6, 6>::Zero();
    const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu)), mu = E / (2 * (1 + nu));
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) D(i, j) = lambda;
      D(i, i) = lambda + 2 * mu;
      D(i + 3, i + 3) = mu;
    }
    ops.push_back(D * h8_b(0, 0, 0, g.h));
    for (double a : {-gp, gp})
      for (double b : {-gp, gp})
        for (double c : {-gp, gp}) ops.push_back(D * h8_b(a, b, c, g.h));
  }
  return ops;
}

// Adds one analysed case to the totals: a later case governs only when it is higher.
void add_case(StressAnalysis& r, LoadCaseStress&& c) {
  if (c.max_von_mises > r.max_von_mises) {
    r.max_von_mises = c.max_von_mises;
    r.max_von_mises_at = c.max_von_mises_at;
    r.governing_case = c.name;
  }
  r.max_displacement = std::max(r.max_displacement, c.max_displacement);
  r.max_von_mises_gauss = std::max(r.max_von_mises_gauss, c.max_von_mises_gauss);
  r.cases.push_back(std::move(c));
}

// The safety factor of the governing case against the strength (when the material has one).
void finish_safety_factor(StressAnalysis& r) {
  if (std::isfinite(r.strength)) r.safety_factor = r.max_von_mises > 0 ? r.strength / r.max_von_mises : INFINITY;
}

// Grids from this many elements analyse their element stresses on all threads (below, one: a
// parallel region costs more than the loop).
constexpr Eigen::Index kParallelElements = 20000;
constexpr int kMaxOps = 9;  // stress points per element: the centroid and 8 Gauss points (hex8)

// The element loop of analyse_stress for load case l (Nv stress components, Nd element dofs):
// per element the relaxed stresses at the centroid and the Gauss points, their von Mises, the
// element envelopes in r and the case's maxima in c. Thread t takes the t-th consecutive chunk
// of elements and keeps its chunk's running-maximum records (each element whose centroid value
// exceeds every earlier one of its chunk); the case's maximum and its location then follow from
// the records in chunk order by the sequential rule, so the result is that of one thread, bit
// for bit, at any thread count (an element that raises the whole loop's running maximum also
// raises its chunk's).
template <int Nv, int Nd>
void element_stresses_n(const Grid& g, const Eigen::VectorXd& xPhys, const StressOptions& o,
                        const std::vector<double>& ops, int nops, const Eigen::MatrixXd& U, Eigen::Index l,
                        bool components, StressAnalysis& r, LoadCaseStress& c) {
  const Eigen::Index nel = g.element_count();
  int threads = 1;
#ifdef _OPENMP
  if (nel > kParallelElements) threads = std::max(1, o.solver.threads > 0 ? o.solver.threads : omp_get_max_threads());
#endif
  struct Record {
    Eigen::Index e;
    double v;
  };
  std::vector<std::vector<Record>> records(static_cast<std::size_t>(threads));
  std::vector<double> gauss_max(static_cast<std::size_t>(threads), 0.0);
  const double* col = U.col(l).data();
  auto chunk = [&](int t) {
    const Eigen::Index e0 = nel * t / threads, e1 = nel * (t + 1) / threads;
    std::vector<Record>& rec = records[static_cast<std::size_t>(t)];
    double gmax = 0;
    double ue[Nd];
    std::int32_t dofs[24];
    Eigen::Matrix<double, 6, 1> s6 = Eigen::Matrix<double, 6, 1>::Zero();
    for (Eigen::Index e = e0; e < e1; ++e) {
      element_dof_row(g, e, dofs);
      for (int a = 0; a < Nd; ++a) ue[a] = col[dofs[a]];
      const double relax = std::pow(std::clamp(xPhys[e], 0.0, 1.0), o.stress_exponent);
      // All operators' rows at once, a dof at a time (each sum in the order of the dofs).
      double acc[kMaxOps * Nv];
      for (int k = 0; k < nops * Nv; ++k) acc[k] = 0.0;
      for (int a = 0; a < Nd; ++a) {
        const double* Sa = ops.data() + static_cast<std::size_t>(a) * nops * Nv;
        const double ua = ue[a];
        for (int k = 0; k < nops * Nv; ++k) acc[k] += Sa[k] * ua;
      }
      double gauss = 0, centroid = 0;
      for (int q = 0; q < nops; ++q) {
        double sv[Nv];
        for (int i = 0; i < Nv; ++i) sv[i] = relax * acc[q * Nv + i];
        double vm;
        if constexpr (Nv == 3) {
          vm = von_mises_2d(sv[0], sv[1], sv[2]);
        } else {
          for (int i = 0; i < 6; ++i) s6[i] = sv[i];
          vm = von_mises_3d(s6);
        }
        if (q == 0) {
          centroid = vm;
          if (components)
            for (int i = 0; i < Nv; ++i) r.centroid_stress_case0(e, i) = sv[i];
        } else {
          gauss = std::max(gauss, vm);
        }
      }
      r.von_mises_centroid[e] = std::max(r.von_mises_centroid[e], centroid);
      r.von_mises_gauss[e] = std::max(r.von_mises_gauss[e], gauss);
      gmax = std::max(gmax, gauss);
      if (rec.empty() || centroid > rec.back().v) rec.push_back({e, centroid});
    }
    gauss_max[static_cast<std::size_t>(t)] = gmax;
  };
#ifdef _OPENMP
  if (threads > 1) {
#pragma omp parallel for num_threads(threads) schedule(static, 1)
    for (int t = 0; t < threads; ++t) chunk(t);
  } else {
    chunk(0);
  }
#else
  chunk(0);
#endif
  c.max_von_mises = -1;
  c.max_von_mises_gauss = 0;
  for (int t = 0; t < threads; ++t) {
    c.max_von_mises_gauss = std::max(c.max_von_mises_gauss, gauss_max[static_cast<std::size_t>(t)]);
    for (const Record& rc : records[static_cast<std::size_t>(t)]) {
      if (rc.v > c.max_von_mises) {
        // The location moves only to a clearly higher element: mirror-image elements of a
        // symmetric design tie to round-off, and the first in element order wins on every machine.
        if (c.max_von_mises_element < 0 || rc.v > c.max_von_mises * (1 + 1e-9)) {
          c.max_von_mises_element = rc.e;
          c.max_von_mises_at = g.element_centre(rc.e);
        }
        c.max_von_mises = rc.v;
      }
    }
  }
}

void element_stresses(const Grid& g, const Eigen::VectorXd& xPhys, const StressOptions& o,
                      const std::vector<double>& ops, int nops, const Eigen::MatrixXd& U, Eigen::Index l,
                      bool components, StressAnalysis& r, LoadCaseStress& c) {
  if (g.is3d()) element_stresses_n<6, 24>(g, xPhys, o, ops, nops, U, l, components, r, c);
  else element_stresses_n<3, 8>(g, xPhys, o, ops, nops, U, l, components, r, c);
}

}  // namespace

StressAnalysis analyse_stress(const Problem& p, const Eigen::VectorXd& xPhys, const StressOptions& o,
                              ReusableSolver* reuse) {
  validate(p);
  const Grid& g = p.grid;
  const Eigen::Index nel = g.element_count();
  if (xPhys.size() != nel)
    throw InputError("stress analysis: the density field has " + std::to_string(xPhys.size()) +
                     " entries, expected " + std::to_string(nel) + " (one per element)");
  require(std::isfinite(o.penal) && o.penal >= 1, "stress analysis penal", o.penal, "", "must be >= 1");
  require(std::isfinite(o.stress_exponent) && o.stress_exponent > 0 && o.stress_exponent <= o.penal,
          "stress exponent q", o.stress_exponent, "", "must be in (0, p]");

  // FE solve of every load case with the optimizer's stiffness interpolation.
  const double E0 = p.material.youngs_modulus, Emin = p.material.emin_ratio * E0;
  const Eigen::MatrixXd KE = unit_element_stiffness(g, p.material.poisson_ratio, p.material.thickness);
  const Eigen::MatrixXd F = load_matrix(p);
  Eigen::MatrixXd U;
  bool reused = false;
  {
    Eigen::VectorXd E(nel);
#pragma omp parallel for schedule(static) if (nel > kParallelElements)
    for (Eigen::Index e = 0; e < nel; ++e) {
      const double x = std::clamp(xPhys[e], 0.0, 1.0);
      E[e] = Emin + std::pow(x, o.penal) * (E0 - Emin);
    }
    const std::vector<char> fixed = fixed_dofs(p);
    if (reuse && reuse->solves(g, KE, fixed)) {
      // The caller's solver (its operators are rebuilt for these moduli), warm-started.
      U = std::move(reuse->U);
      if (U.rows() != g.dof_count() || U.cols() != F.cols()) U = Eigen::MatrixXd::Zero(g.dof_count(), F.cols());
      reuse->solver->set_rtol(o.solver.rtol);
      reuse->solver->solve(E, F, U);
      reused = true;
    } else {
      // The element-dof table only for the direct solver (the stress loop computes an element's dofs).
      const ElementDofs edof = resolve_solver_kind(g, o.solver.kind) == SolverKind::direct ? element_dofs(g) : ElementDofs();
      auto solver = make_linear_solver(g, edof, KE, fixed, o.solver);
      U = Eigen::MatrixXd::Zero(g.dof_count(), F.cols());
      solver->solve(E, F, U);
    }
  }

  StressAnalysis r;
  r.solver_reused = reused;
  r.grid = g;
  r.strength = p.material.strength;
  {
    char b[160];
    std::snprintf(b, sizeof b, "relaxed stress x^q D0 B u at centroid and Gauss points, q = %g, p = %g (Le et al. 2010)",
                  o.stress_exponent, o.penal);
    r.interpolation = b;
  }
  const std::vector<Eigen::MatrixXd> ops = stress_operators(g, E0, p.material.poisson_ratio);
  const int d = g.dim();
  const int nops = static_cast<int>(ops.size());
  if (nops > kMaxOps) throw std::logic_error("stress analysis: more stress points than kMaxOps");
  // Per element dof a, the column a of every operator (operator q's rows at q * rows).
  std::vector<double> ops_flat;
  for (Eigen::Index a = 0; a < ops[0].cols(); ++a)
    for (const Eigen::MatrixXd& m : ops)
      for (Eigen::Index i = 0; i < m.rows(); ++i) ops_flat.push_back(m(i, a));
  r.von_mises_centroid = Eigen::VectorXd::Zero(nel);
  r.von_mises_gauss = Eigen::VectorXd::Zero(nel);
  if (o.centroid_components) r.centroid_stress_case0.resize(nel, d == 2 ? 3 : 6);
  r.max_von_mises = -1;
  r.max_von_mises_gauss = 0;
  r.max_displacement = 0;
  for (Eigen::Index l = 0; l < F.cols(); ++l) {
    LoadCaseStress c;
    c.name = p.load_cases[static_cast<std::size_t>(l)].name;
    c.compliance = ensure_finite(F.col(l).dot(U.col(l)), "stress analysis", "compliance");
    // Resultant of the nodal forces and the work-equivalent displacement at the load.
    Eigen::Vector3d resultant = Eigen::Vector3d::Zero();
    for (Eigen::Index i = 0; i < F.rows(); ++i) resultant[i % d] += F(i, l);
    c.total_force = resultant.norm();
    c.load_displacement = c.total_force > 0 ? c.compliance / c.total_force : NAN;
    // Largest nodal displacement, anywhere and at the loaded nodes.
    c.max_displacement = 0;
    c.max_load_point_displacement = 0;
    for (std::int64_t n = 0; n < g.node_count(); ++n) {
      const double u = U.col(l).segment(d * n, d).norm();
      if (u > c.max_displacement) {
        c.max_displacement = u;
        c.max_displacement_at = g.node_position(n);
      }
      if (u > c.max_load_point_displacement && F.col(l).segment(d * n, d).squaredNorm() > 0) {
        c.max_load_point_displacement = u;
        c.max_load_point_displacement_at = g.node_position(n);
      }
    }
    // Element stresses: relaxed x^q sigma0 at the centroid and the Gauss points, the elements
    // split into one consecutive chunk per thread (element_stresses).
    element_stresses(g, xPhys, o, ops_flat, nops, U, l, l == 0 && o.centroid_components, r, c);
    ensure_finite(c.max_von_mises, "stress analysis", "max von Mises stress");
    if (std::isfinite(r.strength) && c.max_von_mises > 0) c.safety_factor = r.strength / c.max_von_mises;
    else if (std::isfinite(r.strength)) c.safety_factor = INFINITY;
    add_case(r, std::move(c));
  }
  finish_safety_factor(r);
  if (reused) reuse->U = std::move(U);
  return r;
}

void append_load_cases(StressAnalysis& r, StressAnalysis&& more) {
  if (r.cases.empty()) {
    r = std::move(more);
    return;
  }
  if (r.grid.element_count() != more.grid.element_count() || r.grid.dim() != more.grid.dim() ||
      r.von_mises_centroid.size() != more.von_mises_centroid.size())
    throw InputError("stress analysis: cannot join analyses of different grids (" +
                     std::to_string(r.grid.element_count()) + " and " + std::to_string(more.grid.element_count()) +
                     " elements)");
  // Element envelopes: the maxima analyse_stress keeps over its cases.
  for (Eigen::Index e = 0; e < r.von_mises_centroid.size(); ++e) {
    r.von_mises_centroid[e] = std::max(r.von_mises_centroid[e], more.von_mises_centroid[e]);
    r.von_mises_gauss[e] = std::max(r.von_mises_gauss[e], more.von_mises_gauss[e]);
  }
  // Case by case in order, as analyse_stress's loop (a later case governs only when higher).
  for (LoadCaseStress& c : more.cases) add_case(r, std::move(c));
  finish_safety_factor(r);
}

void write_stress_csv(const std::string& path, const StressAnalysis& st, const Eigen::VectorXd& xPhys) {
  const Grid& g = st.grid;
  if (xPhys.size() != g.element_count() || st.von_mises_centroid.size() != g.element_count())
    throw InputError("stress CSV " + path + ": density and stress fields do not match the grid");
  std::ostringstream out;
  out << (g.is3d() ? "x_mm,y_mm,z_mm,density,von_mises_Pa\n" : "x_mm,y_mm,density,von_mises_Pa\n");
  char b[160];
  const int nz = g.is3d() ? g.nelz : 1;
  // Rows x fastest, then y from the foot / bottom, then z (the density CSV's order).
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < g.nely; ++j)
      for (int i = 0; i < g.nelx; ++i) {
        const std::int64_t e = g.element(i, j, k);
        const Eigen::Vector3d c = g.element_centre(e) * 1e3;
        const double vm = ensure_finite(st.von_mises_centroid[e], "stress CSV", "von Mises stress");
        if (g.is3d())
          std::snprintf(b, sizeof b, "%.6g,%.6g,%.6g,%.6g,%.6g\n", c.x(), c.y(), c.z(), xPhys[e], vm);
        else
          std::snprintf(b, sizeof b, "%.6g,%.6g,%.6g,%.6g\n", c.x(), c.y(), xPhys[e], vm);
        out << b;
      }
  write_text_atomically(path, out.str());
}

void add_stress_json(nlohmann::json& j, const StressAnalysis& st) {
  auto at_mm = [&](const Eigen::Vector3d& p) {
    nlohmann::json v = {p.x() * 1e3, p.y() * 1e3};
    if (st.grid.is3d()) v.push_back(p.z() * 1e3);
    return v;
  };
  auto sf = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json("unloaded"); };
  j["max_von_mises_Pa"] = st.max_von_mises;
  j["max_von_mises_at_mm"] = at_mm(st.max_von_mises_at);
  j["max_von_mises_load_case"] = st.governing_case;
  j["max_von_mises_gauss_Pa"] = st.max_von_mises_gauss;
  if (!std::isnan(st.strength)) {
    j["strength_Pa"] = st.strength;
    j["safety_factor"] = sf(st.safety_factor);
  }
  j["max_displacement_mm"] = st.max_displacement * 1e3;
  j["stress_interpolation"] = st.interpolation;
  nlohmann::json cases = nlohmann::json::array();
  for (const LoadCaseStress& c : st.cases) {
    nlohmann::json e;
    e["name"] = c.name;
    e["compliance"] = c.compliance;
    e["max_von_mises_Pa"] = c.max_von_mises;
    e["max_von_mises_gauss_Pa"] = c.max_von_mises_gauss;
    e["max_von_mises_at_mm"] = at_mm(c.max_von_mises_at);
    if (!std::isnan(st.strength)) e["safety_factor"] = sf(c.safety_factor);
    e["max_displacement_mm"] = c.max_displacement * 1e3;
    if (std::isfinite(c.load_displacement)) e["load_displacement_mm"] = c.load_displacement * 1e3;
    e["load_point_displacement_mm"] = c.max_load_point_displacement * 1e3;
    cases.push_back(e);
  }
  j["load_cases"] = cases;
}


}  // namespace blue::topopt
