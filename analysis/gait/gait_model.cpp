#include "analysis/gait/gait_model.hpp"

#include <fmt/format.h>

#include "analysis/dynamics/tree_algorithms.hpp"
#include "core/input_error.hpp"

namespace blue::gait {

namespace {

using dynamics::ContactKind;
using dynamics::FootSpec;

// The chain with the walking frame turned by R_h (a rotation about z) from the design's world.
GaitModel build(const dynamics::Model& chain, const FootSpec& stance, const FootSpec& swing,
                const std::optional<dynamics::Inertial>& base_inertial, int pelvis_chain_body,
                const Eigen::Matrix3d& R_h) {
  GaitModel m;
  const int n = chain.nq();
  m.gravity_W = R_h * chain.gravity_W;
  // Virtual joints: prismatic x, y, z, then revolute z, y, x, all at the stance foot.
  const Eigen::Vector3d axes[6] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitZ(),
                                   Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY(), Eigen::Vector3d::UnitX()};
  for (int j = 0; j < 6; ++j) {
    ChainJoint J;
    J.prismatic = j < 3;
    J.axis = axes[j];
    m.joints.push_back(J);
    m.mass.push_back(0.0);
    m.com.push_back(Eigen::Vector3d::Zero());
    m.inertia.push_back(Eigen::Matrix3d::Zero());
  }
  // Frame {0} in body 5 (the stance shin's body frame, origin at the foot point).
  Eigen::Isometry3d X_50 = Eigen::Isometry3d::Identity();
  X_50.linear() = R_h * chain.X_W0.linear();
  X_50.translation() = -(X_50.linear() * stance.position);
  m.X_SP0 = X_50;
  if (base_inertial) {
    m.mass[5] = base_inertial->mass;
    m.com[5] = X_50 * base_inertial->p_LLcm_L;
    m.inertia[5] = X_50.linear() * base_inertial->I_LLcm_L * X_50.linear().transpose();
  }
  // The design's joints: T_k(q) = T_k(0) RotZ(q) (modified DH, model.hpp).
  for (int k = 1; k <= n; ++k) {
    ChainJoint J;
    J.F = dynamics::dh_transform(chain.link[k - 1], 0.0);
    if (k == 1) J.F = X_50 * J.F;
    J.axis = Eigen::Vector3d::UnitZ();
    J.armature = chain.armature.size() ? chain.armature[k - 1] : 0.0;
    m.joints.push_back(J);
    m.mass.push_back(chain.body[k - 1].mass);
    m.com.push_back(chain.body[k - 1].p_LLcm_L);
    m.inertia.push_back(chain.body[k - 1].I_LLcm_L);
  }
  m.p_swing = swing.position;
  m.pelvis = 5 + pelvis_chain_body;
  // The pelvis's plane of symmetry: normal along the line from its own joint axis origin to the
  // next joint's (BLUE: between the two hip-abduction axes), as tests/analysis/dynamics/mirror.
  if (pelvis_chain_body < n) {
    const Eigen::Vector3d d = dynamics::dh_transform(chain.link[pelvis_chain_body], 0.0).translation();
    if (d.norm() > 1e-9) {
      const Eigen::Vector3d nrm = d.normalized();
      m.pelvis_reflection = Eigen::Matrix3d::Identity() - 2 * nrm * nrm.transpose();
      m.pelvis_lateral = nrm;
    }
  }
  m.R_WD = R_h;
  m.joint_names = chain.joint_names;
  m.stance_foot = stance.name;
  m.swing_foot = swing.name;
  m.total_mass = 0;
  for (double x : m.mass) m.total_mass += x;
  return m;
}

}  // namespace

GaitModel gait_model_from_robot(const dynamics::Model& chain, const dynamics::ContactsSpec& contacts,
                                const std::optional<dynamics::Inertial>& base_inertial, int pelvis_chain_body,
                                const Eigen::VectorXd& standing) {
  const FootSpec* stance = nullptr;
  const FootSpec* swing = nullptr;
  const std::string last = chain.body_names.empty() ? "" : chain.body_names.back();
  for (const auto& f : contacts.feet) {
    if (f.body == chain.base_name) stance = &f;
    if (f.body == last) swing = &f;
  }
  if (!stance || !swing)
    throw InputError("gait: the synthesis needs a foot on each end of the chain (contacts.feet on " + chain.base_name +
                     " and on " + last + ")");
  for (const FootSpec* f : {stance, swing})
    if (f->kind != ContactKind::point)
      throw InputError(f->where + ": gait: foot " + f->name + " is " + dynamics::to_string(f->kind) +
                       "; the gait synthesis handles point feet only (contact: point)");
  if (pelvis_chain_body < 0 || pelvis_chain_body > chain.nq())
    throw InputError(fmt::format("gait: pelvis chain body {} out of range 0..{}", pelvis_chain_body, chain.nq()));
  // The heading: at the standing posture (stance shin as in the design) the swing foot lies along +y.
  const GaitModel m0 = build(chain, *stance, *swing, base_inertial, pelvis_chain_body, Eigen::Matrix3d::Identity());
  if (standing.size() != chain.nq())
    throw InputError(fmt::format("gait: expected {} standing joint angles, got {}", chain.nq(), standing.size()));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(m0.nv());
  q.tail(chain.nq()) = standing;
  const Eigen::Vector3d p = swing_foot_position(m0, chain_poses<double>(m0, q));
  if (std::hypot(p.x(), p.y()) < 1e-6)
    throw InputError("gait: at the standing posture the swing foot is straight above or below the stance foot; no "
                     "walking direction");
  const double beta = M_PI / 2 - std::atan2(p.y(), p.x());
  GaitModel m = build(chain, *stance, *swing, base_inertial, pelvis_chain_body,
                      Eigen::AngleAxisd(beta, Eigen::Vector3d::UnitZ()).toRotationMatrix());
  // The pelvis's up direction at the standing posture (stance shin vertical).
  m.pelvis_up = chain_poses<double>(m, q).R[m.pelvis].transpose() * Eigen::Vector3d::UnitZ();
  return m;
}

void to_tree_state(const GaitModel& m, const dynamics::TreeModel& tree, const Eigen::VectorXd& q,
                   const Eigen::VectorXd& v, Eigen::VectorXd& q_tree, Eigen::VectorXd& v_tree) {
  const ChainPoses<double> X = chain_poses<double>(m, q);
  const int b = m.pelvis;
  Eigen::Isometry3d X_WP = Eigen::Isometry3d::Identity();
  X_WP.linear() = X.R[b];
  X_WP.translation() = X.p[b];
  const Eigen::VectorXd joints = q.tail(m.nj());
  q_tree = dynamics::tree_configuration(tree, X_WP, joints);
  // Pelvis origin velocity and angular velocity in W.
  Eigen::Vector3d w = Eigen::Vector3d::Zero(), vp = Eigen::Vector3d::Zero();
  for (int j = 0; j <= b; ++j) {
    const Eigen::Vector3d e = X.R[j] * m.joints[j].axis;
    if (m.joints[j].prismatic) {
      vp += e * v[j];
    } else {
      w += e * v[j];
      vp += e.cross(X.p[b] - X.p[j]) * v[j];
    }
  }
  v_tree.resize(tree.nv());
  v_tree.head<3>() = X.R[b].transpose() * w;
  v_tree.segment<3>(3) = X.R[b].transpose() * vp;
  v_tree.tail(m.nj()) = v.tail(m.nj());
}

}  // namespace blue::gait
