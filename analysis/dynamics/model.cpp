#include "analysis/dynamics/model.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/input_error.hpp"

namespace blue::dynamics {

namespace {

std::string body_field(const Model& m, int i, const char* what) {
  std::ostringstream s;
  s << "body " << (i < static_cast<int>(m.body_names.size()) ? m.body_names[i] : std::to_string(i))
    << "." << what;
  return s.str();
}

std::string joint_field(const Model& m, int i, const char* what) {
  std::ostringstream s;
  s << "joint " << (i < static_cast<int>(m.joint_names.size()) ? m.joint_names[i] : std::to_string(i))
    << "." << what;
  return s.str();
}

}  // namespace

void validate(const Model& m) {
  const int n = m.nq();
  if (n < 1) throw InputError("dynamics model: needs at least one joint, got 0");
  auto size_ok = [&](std::size_t got, const char* what) {
    if (static_cast<int>(got) != n) {
      std::ostringstream s;
      s << "dynamics model: " << what << " has " << got << " entries, expected " << n
        << " (one per joint, in q order)";
      throw InputError(s.str());
    }
  };
  size_ok(m.joint_names.size(), "joint_names");
  size_ok(m.body_names.size(), "body_names");
  size_ok(m.body.size(), "body inertials");
  size_ok(m.limit.size(), "joint limits");
  size_ok(static_cast<std::size_t>(m.damping.size()), "damping");
  size_ok(static_cast<std::size_t>(m.armature.size()), "armature");
  if (m.friction.size() != 0) size_ok(static_cast<std::size_t>(m.friction.size()), "friction");
  require(std::isfinite(m.friction_velocity) && m.friction_velocity > 0, "friction_velocity", m.friction_velocity,
          "rad/s", "must be > 0");
  for (int i = 0; i < 3; ++i) require_finite(m.gravity_W[i], "gravity", "m/s^2");
  for (int i = 0; i < n; ++i) {
    const DhLink& l = m.link[i];
    if (l.placement) {
      const Eigen::Matrix4d& P = l.placement->matrix();
      for (int k = 0; k < 16; ++k) require_finite(P.data()[k], joint_field(m, i, "placement"), "m");
      const Eigen::Matrix3d R = l.placement->linear();
      const double err = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
      require(err <= 1e-9, joint_field(m, i, "placement rotation (|RᵀR - 1|)"), err, "",
              "must be a rotation (orthonormal columns)");
      require(R.determinant() > 0, joint_field(m, i, "placement rotation (det R)"), R.determinant(), "",
              "must be a proper rotation (det R = +1, not a reflection)");
    } else {
      require_finite(l.a, joint_field(m, i, "a"), "m");
      require_finite(l.alpha, joint_field(m, i, "alpha"), "rad");
      require_finite(l.d, joint_field(m, i, "d"), "m");
    }
    require_finite(l.theta_offset, joint_field(m, i, "theta_offset"), "rad");
    const Inertial& b = m.body[i];
    require(std::isfinite(b.mass) && b.mass > 0, body_field(m, i, "mass"), b.mass, "kg", "must be > 0");
    for (int k = 0; k < 3; ++k) require_finite(b.p_LLcm_L[k], body_field(m, i, "com"), "m");
    const Eigen::Matrix3d& I = b.I_LLcm_L;
    for (int k = 0; k < 9; ++k) require_finite(I.data()[k], body_field(m, i, "inertia"), "kg*m^2");
    const double scale = I.cwiseAbs().maxCoeff();
    require((I - I.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * std::max(scale, 1e-300),
            body_field(m, i, "inertia.xy/xz/yz"), (I - I.transpose()).cwiseAbs().maxCoeff(), "kg*m^2",
            "inertia tensor must be symmetric");
    const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues();
    require(ev.minCoeff() > 1e-12 * std::max(scale, 1e-300) && ev.minCoeff() > 0,
            body_field(m, i, "inertia (smallest principal moment)"), ev.minCoeff(), "kg*m^2",
            "inertia tensor must be positive definite (a singular or negative tensor is not a body)");
    // Principal moments of a real body obey the triangle inequality I1 + I2 >= I3.
    require(ev[0] + ev[1] >= ev[2] * (1 - 1e-9), body_field(m, i, "inertia (I1 + I2 - I3)"),
            ev[0] + ev[1] - ev[2], "kg*m^2", "principal moments must satisfy I1 + I2 >= I3");
    const JointLimit& lim = m.limit[i];
    require_finite(lim.lower, joint_field(m, i, "lower"), "rad");
    require_finite(lim.upper, joint_field(m, i, "upper"), "rad");
    require(lim.upper > lim.lower, joint_field(m, i, "upper"), lim.upper, "rad", "must be > lower");
    require(std::isfinite(lim.velocity) && lim.velocity > 0, joint_field(m, i, "velocity"), lim.velocity,
            "rad/s", "must be > 0");
    require(std::isfinite(lim.effort) && lim.effort > 0, joint_field(m, i, "effort"), lim.effort, "N*m",
            "must be > 0");
    require(std::isfinite(m.damping[i]) && m.damping[i] >= 0, joint_field(m, i, "damping"), m.damping[i],
            "N*m*s/rad", "must be >= 0");
    require(std::isfinite(m.armature[i]) && m.armature[i] >= 0, joint_field(m, i, "armature"),
            m.armature[i], "kg*m^2", "must be >= 0");
    if (m.friction.size() != 0)
      require(std::isfinite(m.friction[i]) && m.friction[i] >= 0, joint_field(m, i, "friction"), m.friction[i],
              "N*m", "must be >= 0");
  }
}

Data::Data(const Model& model) : n(model.nq()) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  X_W.assign(n + 2, Eigen::Isometry3d::Identity());
  z_W.assign(n, Eigen::Vector3d::Constant(nan));
  o_W.assign(n, Eigen::Vector3d::Constant(nan));
  p_WBcm.assign(n, Eigen::Vector3d::Constant(nan));
  I_W.assign(n, Eigen::Matrix3d::Constant(nan));
  Jv.assign(n, Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, n));
  Jw.assign(n, Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, n));
  Jvd = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, n);
  Jwd = Eigen::Matrix<double, 3, Eigen::Dynamic>::Zero(3, n);
  IJw.assign(n, Eigen::Vector3d::Zero());
  IJwd.assign(n, Eigen::Vector3d::Zero());
  IdJw.assign(n, Eigen::Vector3d::Zero());
  D = Eigen::MatrixXd::Constant(n, n, nan);
  C = Eigen::MatrixXd::Constant(n, n, nan);
  Ddot = Eigen::MatrixXd::Constant(n, n, nan);
  E = Eigen::MatrixXd::Constant(n, n, nan);
  G = Eigen::VectorXd::Constant(n, nan);
  Cqd = Eigen::VectorXd::Constant(n, nan);
  tau = Eigen::VectorXd::Constant(n, nan);
  bias = Eigen::VectorXd::Constant(n, nan);
  qdd = Eigen::VectorXd::Constant(n, nan);
  rhs = Eigen::VectorXd::Constant(n, nan);
  // Sized by a factorization, not by LLT(n): Eigen 3.4's LLT(Index) and LLT() leave m_info
  // uninitialised, and assigning such an object reads it (UBSan: invalid ComputationInfo).
  llt.compute(Eigen::MatrixXd::Identity(n, n));
  detail::LinkWork nan_work;
  std::fill_n(reinterpret_cast<double*>(&nan_work), sizeof(nan_work) / sizeof(double), nan);
  link_work.assign(n + 2, nan_work);
  alpha_seen.assign(n, nan);
  cos_alpha.assign(n, nan);
  sin_alpha.assign(n, nan);
}

DhLink placed_link(const Eigen::Isometry3d& placement) {
  DhLink l;
  l.placement = placement;
  return l;
}

Eigen::Isometry3d dh_transform(const DhLink& l, double q) {
  const double th = q + l.theta_offset;
  if (l.placement) {
    // T = P RotZ(θ).
    Eigen::Isometry3d T = *l.placement;
    T.linear() = l.placement->linear() * Eigen::AngleAxisd(th, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    return T;
  }
  // Paper eq. "GeneralDenavit" = Craig (3.6).
  const double ct = std::cos(th), st = std::sin(th), ca = std::cos(l.alpha), sa = std::sin(l.alpha);
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() << ct, -st, 0.0,  //
      st * ca, ct * ca, -sa,   //
      st * sa, ct * sa, ca;
  T.translation() << l.a, -sa * l.d, ca * l.d;
  return T;
}

void forward_kinematics(const Model& model, Data& data, const Eigen::VectorXd& q) {
  const int n = model.nq();
  if (q.size() != n) {
    std::ostringstream s;
    s << "forward kinematics: expected " << n << " joint angles (q in the order";
    for (const auto& j : model.joint_names) s << ' ' << j;
    s << "), got " << q.size();
    throw InputError(s.str());
  }
  data.X_W[0] = model.X_W0;
  for (int i = 0; i < n; ++i) {
    const Eigen::Isometry3d T = dh_transform(model.link[i], q[i]);
    data.X_W[i + 1] = data.X_W[i] * T;
    const Eigen::Isometry3d& X = data.X_W[i + 1];
    data.z_W[i] = X.linear().col(2);
    data.o_W[i] = X.translation();
    data.p_WBcm[i] = X * model.body[i].p_LLcm_L;
    data.I_W[i].noalias() = X.linear() * model.body[i].I_LLcm_L * X.linear().transpose();
  }
  data.X_W[n + 1] = data.X_W[n] * model.X_nT;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> frame_jacobian_world(const Model& model, const Data& data,
                                                              int frame) {
  const int n = model.nq();
  if (frame < 1 || frame > n + 1) {
    std::ostringstream s;
    s << "frame_jacobian: frame " << frame << " out of range 1.." << n + 1;
    throw InputError(s.str());
  }
  Eigen::Matrix<double, 6, Eigen::Dynamic> J = Eigen::Matrix<double, 6, Eigen::Dynamic>::Zero(6, n);
  const Eigen::Vector3d p = data.X_W[frame].translation();
  const int last = std::min(frame, n);  // joints 1..last move the frame
  for (int j = 0; j < last; ++j) {
    J.block<3, 1>(0, j) = data.z_W[j].cross(p - data.o_W[j]);
    J.block<3, 1>(3, j) = data.z_W[j];
  }
  return J;
}

Eigen::Matrix<double, 6, Eigen::Dynamic> frame_jacobian_body(const Model& model, const Data& data,
                                                             int frame) {
  Eigen::Matrix<double, 6, Eigen::Dynamic> J = frame_jacobian_world(model, data, frame);
  const Eigen::Matrix3d Rt = data.X_W[frame].linear().transpose();
  J.topRows<3>() = Rt * J.topRows<3>();
  J.bottomRows<3>() = Rt * J.bottomRows<3>();
  return J;
}

double kinetic_energy(const Data& data, const Eigen::VectorXd& v) {
  double e = 0;  // ½ vᵀ D v without a temporary (called in the simulation loop)
  for (int j = 0; j < v.size(); ++j)
    for (int i = 0; i < v.size(); ++i) e += v[i] * data.D(i, j) * v[j];
  return 0.5 * e;
}

double potential_energy(const Model& model, const Data& data) {
  double V = 0;
  for (int i = 0; i < model.nq(); ++i) V -= model.body[i].mass * model.gravity_W.dot(data.p_WBcm[i]);
  return V;
}

double total_mass(const Model& model) {
  double m = 0;
  for (const auto& b : model.body) m += b.mass;
  return m;
}

Eigen::Vector3d center_of_mass_W(const Model& model, const Data& data) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int i = 0; i < model.nq(); ++i) c += model.body[i].mass * data.p_WBcm[i];
  return c / total_mass(model);
}

namespace detail {
void require_size(const Model& model, const Eigen::VectorXd& v, const char* what) {
  if (v.size() == model.nq()) return;
  std::ostringstream s;
  s << "dynamics: expected " << model.nq() << " entries in " << what << ", got " << v.size();
  throw InputError(s.str());
}
}  // namespace detail

}  // namespace blue::dynamics
