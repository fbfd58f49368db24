#include "analysis/dynamics/tree.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>
#include <sstream>

#include "core/input_error.hpp"

namespace blue::dynamics {

namespace {

int find_name(const std::vector<std::string>& names, const std::string& name) {
  const auto it = std::find(names.begin(), names.end(), name);
  return it == names.end() ? -1 : static_cast<int>(it - names.begin());
}

std::string field(const TreeBody& b, const char* what) { return "tree body " + b.name + "." + what; }

void validate_inertial(const TreeBody& b) {
  const Inertial& in = b.inertial;
  require(std::isfinite(in.mass) && in.mass >= 0, field(b, "mass"), in.mass, "kg", "must be >= 0");
  for (int k = 0; k < 3; ++k) require_finite(in.p_LLcm_L[k], field(b, "com"), "m");
  const Eigen::Matrix3d& I = in.I_LLcm_L;
  for (int k = 0; k < 9; ++k) require_finite(I.data()[k], field(b, "inertia"), "kg*m^2");
  const double scale = std::max(I.cwiseAbs().maxCoeff(), 1e-300);
  require((I - I.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * scale, field(b, "inertia"),
          (I - I.transpose()).cwiseAbs().maxCoeff(), "kg*m^2", "inertia tensor must be symmetric");
  const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
  require(ev.minCoeff() >= -1e-12 * scale, field(b, "inertia (smallest principal moment)"), ev.minCoeff(), "kg*m^2",
          "inertia tensor must be positive semidefinite");
}

}  // namespace

int TreeModel::body_index(const std::string& name) const {
  for (int b = 0; b < nb(); ++b)
    if (bodies[b].name == name) return b;
  return -1;
}
int TreeModel::joint_index(const std::string& name) const { return find_name(joint_names, name); }
int TreeModel::site_index(const std::string& name) const {
  for (std::size_t s = 0; s < sites.size(); ++s)
    if (sites[s].name == name) return static_cast<int>(s);
  return -1;
}

void finalize(TreeModel& m) {
  if (m.bodies.empty()) throw InputError("tree: needs at least one body (the root), got 0");
  const int nb = m.nb();
  // Coordinates in body order unless the builder chose an order.
  if (m.dof.empty()) {
    m.joint_names.clear();
    m.dof.assign(nb, -1);
    for (int b = 1; b < nb; ++b)
      if (m.bodies[b].type != TreeJointType::fixed) {
        m.dof[b] = static_cast<int>(m.joint_names.size());
        m.joint_names.push_back(m.bodies[b].joint_name);
      }
  }
  if (static_cast<int>(m.dof.size()) != nb) {
    std::ostringstream s;
    s << "tree: dof has " << m.dof.size() << " entries, expected " << nb << " (one per body)";
    throw InputError(s.str());
  }
  std::vector<int> seen(m.joint_names.size(), 0);
  for (int b = 0; b < nb; ++b) {
    const TreeBody& body = m.bodies[b];
    if (body.name.empty()) throw InputError("tree: body " + std::to_string(b) + " has no name");
    for (int c = 0; c < b; ++c)
      if (m.bodies[c].name == body.name) throw InputError("tree: body name '" + body.name + "' appears twice");
    if (b == 0) {
      if (body.parent != -1) throw InputError("tree: the root body " + body.name + " must have parent -1");
      if (m.dof[0] != -1) throw InputError("tree: the root body " + body.name + " has no joint coordinate");
    } else {
      if (body.parent < 0 || body.parent >= b)
        throw InputError("tree body " + body.name + ".parent = " + std::to_string(body.parent) +
                         ": must be an earlier body (0.." + std::to_string(b - 1) + ")");
      const bool moving = body.type != TreeJointType::fixed;
      const int d = m.dof[b];
      if (moving != (d >= 0))
        throw InputError("tree body " + body.name + ": a " + (moving ? "moving" : "fixed") +
                         " joint must " + (moving ? "" : "not ") + "have a coordinate");
      if (moving) {
        if (d >= static_cast<int>(m.joint_names.size()) || seen[d]++)
          throw InputError("tree body " + body.name + ".dof = " + std::to_string(d) + ": out of range or used twice");
        if (m.joint_names[d] != body.joint_name)
          throw InputError("tree body " + body.name + ": joint '" + body.joint_name + "' is coordinate " +
                           std::to_string(d) + ", named '" + m.joint_names[d] + "'");
        require(std::abs(body.axis.norm() - 1.0) < 1e-12, field(body, "axis (norm)"), body.axis.norm(), "",
                "the joint axis must be a unit vector");
        require(std::isfinite(body.armature) && body.armature >= 0, field(body, "armature"), body.armature,
                "kg*m^2", "must be >= 0");
      }
      for (int k = 0; k < 16; ++k) require_finite(body.X_PJ.matrix().data()[k], field(body, "origin"), "m");
    }
    validate_inertial(body);
  }
  for (std::size_t d = 0; d < seen.size(); ++d)
    if (!seen[d]) throw InputError("tree: joint coordinate " + std::to_string(d) + " (" + m.joint_names[d] +
                                   ") belongs to no body");
  for (const TreeSite& s : m.sites)
    if (s.body < 0 || s.body >= nb) throw InputError("tree site " + s.name + ": body index out of range");
  for (int k = 0; k < 3; ++k) require_finite(m.gravity_W[k], "tree.gravity", "m/s^2");
  if (m.root == RootJoint::free)
    require(total_mass(m) > 0, "tree total mass", total_mass(m), "kg", "a free root needs a positive mass");
}

double total_mass(const TreeModel& model) {
  double s = 0;
  for (const TreeBody& b : model.bodies) s += b.inertial.mass;
  return s;
}

Eigen::VectorXd tree_configuration(const TreeModel& model, const Eigen::Isometry3d& X, const Eigen::VectorXd& joints) {
  if (joints.size() != model.nj()) {
    std::ostringstream s;
    s << "tree: expected " << model.nj() << " joint coordinates, got " << joints.size();
    throw InputError(s.str());
  }
  Eigen::VectorXd q(model.nq());
  if (model.root == RootJoint::free) {
    const Eigen::Quaterniond r(X.linear());
    q.head<3>() = X.translation();
    q.segment<4>(3) << r.w(), r.x(), r.y(), r.z();
  }
  q.tail(model.nj()) = joints;
  return q;
}

Eigen::Isometry3d root_pose(const TreeModel& model, const Eigen::VectorXd& q) {
  if (model.root == RootJoint::fixed) return model.X_W_root;
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = q.head<3>();
  X.linear() = Eigen::Quaterniond(q[3], q[4], q[5], q[6]).normalized().toRotationMatrix();
  return X;
}

TreeData::TreeData(const TreeModel& model) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const int nb = model.nb(), nv = model.nv();
  X_up.assign(nb, Matrix6d::Constant(nan));
  X_WB.assign(nb, Eigen::Isometry3d::Identity());
  S.assign(nb, Vector6d::Zero());
  v.assign(nb, Vector6d::Constant(nan));
  a.assign(nb, Vector6d::Constant(nan));
  c.assign(nb, Vector6d::Constant(nan));
  f.assign(nb, Vector6d::Constant(nan));
  I.assign(nb, Matrix6d::Constant(nan));
  Ic.assign(nb, Matrix6d::Constant(nan));
  pA.assign(nb, Vector6d::Constant(nan));
  U.assign(nb, Vector6d::Constant(nan));
  Dinv.assign(nb, nan);
  u.assign(nb, nan);
  M = Eigen::MatrixXd::Constant(nv, nv, nan);
  tau = Eigen::VectorXd::Constant(nv, nan);
  bias = Eigen::VectorXd::Constant(nv, nan);
  qdd = Eigen::VectorXd::Constant(nv, nan);
  IA_root_inv = Matrix6d::Constant(nan);
  // The bodies' spatial inertias are constant in body coordinates.
  for (int b = 0; b < nb; ++b) {
    const Inertial& in = model.bodies[b].inertial;
    const Eigen::Vector3d c_B = in.p_LLcm_L;
    Eigen::Matrix3d cx;
    cx << 0, -c_B.z(), c_B.y(), c_B.z(), 0, -c_B.x(), -c_B.y(), c_B.x(), 0;
    I[b].topLeftCorner<3, 3>() = in.I_LLcm_L + in.mass * cx * cx.transpose();
    I[b].topRightCorner<3, 3>() = in.mass * cx;
    I[b].bottomLeftCorner<3, 3>() = in.mass * cx.transpose();
    I[b].bottomRightCorner<3, 3>() = in.mass * Eigen::Matrix3d::Identity();
  }
}

}  // namespace blue::dynamics
