#include "analysis/dynamics/contact.hpp"

#include <Eigen/SVD>
#include <fmt/format.h>
#include <sstream>

#include "analysis/dynamics/tree_algorithms.hpp"
#include "core/input_error.hpp"

namespace blue::dynamics {

const char* to_string(ContactKind kind) {
  switch (kind) {
    case ContactKind::point: return "point";
    case ContactKind::flat: return "flat";
    case ContactKind::clamped: return "clamped";
  }
  return "?";
}

int ContactSet::index(const std::string& name) const {
  for (std::size_t i = 0; i < feet.size(); ++i)
    if (feet[i].name == name) return static_cast<int>(i);
  return -1;
}

int contact_rows(ContactKind kind) { return kind == ContactKind::point ? 3 : 6; }

void validate(const TreeModel& tree, const ContactSet& c) {
  for (std::size_t i = 0; i < c.feet.size(); ++i) {
    const FootContact& f = c.feet[i];
    const std::string where = "foot " + (f.name.empty() ? std::to_string(i) : f.name);
    if (f.name.empty()) throw InputError(where + ": has no name");
    for (std::size_t k = 0; k < i; ++k)
      if (c.feet[k].name == f.name) throw InputError(where + ": name appears twice");
    if (f.body < 0 || f.body >= tree.nb())
      throw InputError(where + ".body = " + std::to_string(f.body) + ": not a body of the tree (0.." +
                       std::to_string(tree.nb() - 1) + ")");
    if (f.kind != ContactKind::clamped)
      require(std::isfinite(f.friction) && f.friction > 0, where + ".friction", f.friction, "", "must be > 0");
    if (f.kind == ContactKind::flat) {
      const std::size_t n = f.polygon.size();
      if (n < 3) throw InputError(where + ".polygon: a flat foot needs a support polygon of at least 3 vertices");
      for (std::size_t k = 0; k < n; ++k) {
        const Eigen::Vector2d e1 = f.polygon[(k + 1) % n] - f.polygon[k];
        const Eigen::Vector2d e2 = f.polygon[(k + 2) % n] - f.polygon[(k + 1) % n];
        if (e1.x() * e2.y() - e1.y() * e2.x() <= 0)
          throw InputError(where + ".polygon: vertices must form a convex polygon, counter-clockwise (vertex " +
                           std::to_string((k + 1) % n) + " turns the wrong way)");
      }
    }
  }
}

void contact_jacobian(const TreeModel& tree, const TreeData& data, const ContactSet& c, const std::vector<bool>& active,
                      Eigen::MatrixXd& J, Eigen::VectorXd& Jdot_v) {
  int rows = 0;
  for (std::size_t i = 0; i < c.feet.size(); ++i)
    if (active[i]) rows += contact_rows(c.feet[i].kind);
  J.resize(rows, tree.nv());
  Jdot_v.resize(rows);
  Eigen::Matrix<double, 6, Eigen::Dynamic> Jp(6, tree.nv());
  int r = 0;
  for (std::size_t i = 0; i < c.feet.size(); ++i) {
    if (!active[i]) continue;
    const FootContact& f = c.feet[i];
    const Eigen::Vector3d p_B = f.X_BF.translation();
    point_jacobian(tree, data, f.body, p_B, Jp);
    const Vector6d bias = point_bias_acceleration(tree, data, f.body, p_B);
    const int k = contact_rows(f.kind);
    J.middleRows(r, k) = Jp.topRows(k);
    Jdot_v.segment(r, k) = bias.head(k);
    r += k;
  }
}

namespace {

// Minimum-norm least squares x = pinv(A) b by SVD, and the null-space basis of A.
void min_norm(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, double rel_tol, Eigen::VectorXd& x,
              Eigen::MatrixXd* null_space) {
  const int n = static_cast<int>(A.cols());
  if (A.rows() == 0 || n == 0) {
    x = Eigen::VectorXd::Zero(n);
    if (null_space) *null_space = Eigen::MatrixXd::Identity(n, n);
    return;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::VectorXd& s = svd.singularValues();
  const double cut = rel_tol * (s.size() ? s[0] : 0.0);
  int rank = 0;
  while (rank < s.size() && s[rank] > cut && s[rank] > 0) ++rank;
  x = Eigen::VectorXd::Zero(n);
  for (int k = 0; k < rank; ++k) x += svd.matrixV().col(k) * (svd.matrixU().col(k).dot(b) / s[k]);
  if (null_space) *null_space = svd.matrixV().rightCols(n - rank);
}

}  // namespace

ContactSolution contact_inverse_dynamics(const TreeModel& tree, TreeData& d, const ContactSet& c,
                                         const std::vector<bool>& active, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                                         const ContactOptions& opt) {
  if (tree.root != RootJoint::free)
    throw InputError("contact inverse dynamics: the tree's root is clamped; contact forces need a free root");
  if (active.size() != c.feet.size()) {
    std::ostringstream s;
    s << "contact inverse dynamics: expected " << c.feet.size() << " contact flags (one per foot), got "
      << active.size();
    throw InputError(s.str());
  }
  const int nj = tree.nj();
  // M a + h by RNEA (armature included); the base rows are the whole robot's Newton-Euler equations.
  const Eigen::VectorXd Mah = tree_rnea(tree, d, q, v, a);
  tree_velocity_kinematics(tree, d, q, v);
  Eigen::MatrixXd J;
  Eigen::VectorXd Jdv;
  contact_jacobian(tree, d, c, active, J, Jdv);
  const int nl = static_cast<int>(J.rows());
  // Weighted unknowns λ = D x: forces in N, moments as m / L.
  Eigen::VectorXd w(nl);
  {
    int r = 0;
    for (std::size_t i = 0; i < c.feet.size(); ++i) {
      if (!active[i]) continue;
      const int k = contact_rows(c.feet[i].kind);
      for (int j = 0; j < k; ++j) w[r + j] = j < 3 ? 1.0 : opt.moment_length;
      r += k;
    }
  }
  const Eigen::MatrixXd A = J.leftCols<6>().transpose() * w.asDiagonal();  // base rows: moment (0-2), force (3-5)
  const Eigen::VectorXd b = Mah.head<6>();
  // 1. Newton's law exactly; 2. Euler's law in least squares within it; 3. minimum norm.
  Eigen::VectorXd x_f, z;
  Eigen::MatrixXd N;
  min_norm(A.bottomRows<3>(), b.tail<3>(), 1e-12, x_f, &N);
  const Eigen::MatrixXd C = A.topRows<3>() * N;
  min_norm(C, b.head<3>() - A.topRows<3>() * x_f, 1e-9, z, nullptr);
  const Eigen::VectorXd lambda = w.asDiagonal() * (x_f + N * z);
  // Joint torques from the joint rows; what is left in the base rows is the residual.
  const Eigen::VectorXd gen = Mah - J.transpose() * lambda;
  ContactSolution out;
  out.tau = gen.tail(nj);
  const Eigen::Matrix3d& R0 = d.X_WB[0].linear();
  out.residual_moment_W = R0 * gen.head<3>();
  out.residual_force_W = R0 * gen.segment<3>(3);
  out.residual = std::max(out.residual_moment_W.norm(), out.residual_force_W.norm());
  // Per foot: wrench, centre of pressure, friction use, foot acceleration; feasibility.
  const double weight = total_mass(tree) * tree.gravity_W.norm();
  const double tol_w = opt.tolerance * std::max(weight, 1e-300);
  const double tol_a = opt.tolerance * std::max(tree.gravity_W.norm(), 1.0);
  if (out.residual_moment_W.norm() > tol_w)
    out.reasons.push_back(fmt::format("the contacts cannot carry a moment of {:.4g} N*m (world [{:.4g}, {:.4g}, {:.4g}])",
                                      out.residual_moment_W.norm(), out.residual_moment_W.x(), out.residual_moment_W.y(),
                                      out.residual_moment_W.z()));
  if (out.residual_force_W.norm() > tol_w)
    out.reasons.push_back(fmt::format("the contacts cannot carry a force of {:.4g} N (no foot in contact)",
                                      out.residual_force_W.norm()));
  const Eigen::VectorXd foot_acc = J * a + Jdv;
  out.feet.resize(c.feet.size());
  int r = 0;
  for (std::size_t i = 0; i < c.feet.size(); ++i) {
    FootWrench& fw = out.feet[i];
    fw.active = active[i];
    if (!active[i]) continue;
    const FootContact& f = c.feet[i];
    const int k = contact_rows(f.kind);
    fw.force_W = lambda.segment<3>(r);
    if (k == 6) fw.moment_W = lambda.segment<3>(r + 3);
    fw.foot_acceleration = foot_acc.segment(r, k).norm();
    r += k;
    if (fw.foot_acceleration > tol_a)
      out.reasons.push_back(fmt::format("{}: the motion accelerates the foot in contact ({:.4g} m/s^2)", f.name,
                                        fw.foot_acceleration));
    if (f.kind == ContactKind::clamped) continue;
    const double fz = fw.force_W.z();
    if (fz < -tol_w) out.reasons.push_back(fmt::format("{}: the foot would have to pull ({:.4g} N)", f.name, fz));
    const double ft = fw.force_W.head<2>().norm();
    fw.friction_use = fz > 0 ? ft / (f.friction * fz) : (ft > tol_w ? INFINITY : 0.0);
    if (ft > f.friction * std::max(fz, 0.0) + tol_w)
      out.reasons.push_back(fmt::format("{}: outside the friction cone (|f_t| = {:.4g} N > mu f_z = {:.4g} N)", f.name,
                                        ft, f.friction * std::max(fz, 0.0)));
    if (f.kind == ContactKind::flat && fz > tol_w) {
      // Centre of pressure on the ground: the point about which the foot's moment has no x, y part.
      const Eigen::Vector3d cop_W(-fw.moment_W.y() / fz, fw.moment_W.x() / fz, 0.0);
      const Eigen::Matrix3d R_WF = d.X_WB[f.body].linear() * f.X_BF.linear();
      const Eigen::Vector3d cop_F = R_WF.transpose() * cop_W;
      fw.cop_F = cop_F.head<2>();
      const std::size_t n = f.polygon.size();
      for (std::size_t e = 0; e < n; ++e) {
        const Eigen::Vector2d p0 = f.polygon[e], p1 = f.polygon[(e + 1) % n];
        const Eigen::Vector2d edge = p1 - p0, rel = fw.cop_F - p0;
        if (edge.x() * rel.y() - edge.y() * rel.x() < -opt.tolerance * edge.norm()) {
          out.reasons.push_back(fmt::format("{}: the centre of pressure ({:.4g}, {:.4g}) m leaves the support polygon",
                                            f.name, fw.cop_F.x(), fw.cop_F.y()));
          break;
        }
      }
    } else if (f.kind == ContactKind::flat && fw.moment_W.head<2>().norm() > tol_w) {
      out.reasons.push_back(fmt::format("{}: an unloaded flat foot cannot carry a moment ({:.4g} N*m)", f.name,
                                        fw.moment_W.head<2>().norm()));
    }
  }
  out.feasible = out.reasons.empty();
  return out;
}

}  // namespace blue::dynamics
