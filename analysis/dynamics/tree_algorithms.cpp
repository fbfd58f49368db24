#include "analysis/dynamics/tree_algorithms.hpp"

#include <Eigen/Cholesky>
#include <sstream>

#include "core/input_error.hpp"

namespace blue::dynamics {

namespace spatial {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d S;
  S << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return S;
}

Matrix6d plux(const Eigen::Matrix3d& E, const Eigen::Vector3d& r) {
  Matrix6d X;
  X.topLeftCorner<3, 3>() = E;  // RBDA eq. 2.24: X = [E 0; -E r× E]
  X.topRightCorner<3, 3>().setZero();
  X.bottomLeftCorner<3, 3>() = -E * skew(r);
  X.bottomRightCorner<3, 3>() = E;
  return X;
}

Matrix6d crm(const Vector6d& v) {
  Matrix6d X;
  const Eigen::Matrix3d w = skew(v.head<3>());
  X.topLeftCorner<3, 3>() = w;  // RBDA eq. 2.31: v× = [ω× 0; v_O× ω×]
  X.topRightCorner<3, 3>().setZero();
  X.bottomLeftCorner<3, 3>() = skew(v.tail<3>());
  X.bottomRightCorner<3, 3>() = w;
  return X;
}

Matrix6d crf(const Vector6d& v) { return -crm(v).transpose(); }  // RBDA eq. 2.32

Matrix6d inertia(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& I_c) {
  Matrix6d I;
  const Eigen::Matrix3d cx = skew(c);
  I.topLeftCorner<3, 3>() = I_c + m * cx * cx.transpose();  // RBDA eq. 2.63
  I.topRightCorner<3, 3>() = m * cx;
  I.bottomLeftCorner<3, 3>() = m * cx.transpose();
  I.bottomRightCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
  return I;
}

}  // namespace spatial

namespace {

using spatial::crf;
using spatial::crm;
using spatial::plux;
using spatial::skew;

void require_size(const Eigen::VectorXd& x, int n, const char* what) {
  if (x.size() == n) return;
  std::ostringstream s;
  s << "tree: expected " << n << " entries in " << what << ", got " << x.size();
  throw InputError(s.str());
}

// The world's fictitious acceleration -g (RBDA sec. 5.3), in W coordinates.
Vector6d world_acceleration(const TreeModel& model) {
  Vector6d a;
  a << 0, 0, 0, -model.gravity_W;
  return a;
}

// Generalized speed / acceleration of body b's joint (0 for a fixed joint).
double joint_value(const TreeModel& model, const Eigen::VectorXd& x, int b) {
  const int i = velocity_index(model, b);
  return i < 0 ? 0.0 : x[i];
}

// RBDA table 5.1; `a` null: zero acceleration.
void rnea_impl(const TreeModel& model, TreeData& d, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
               const Eigen::VectorXd* a, Eigen::VectorXd& tau) {
  require_size(v, model.nv(), "v");
  if (a) require_size(*a, model.nv(), "a");
  tree_forward_kinematics(model, d, q);
  const bool free = model.root == RootJoint::free;
  // Forward pass: velocities and accelerations (gravity as the world's acceleration -g).
  for (int b = 0; b < model.nb(); ++b) {
    if (b == 0) {
      d.v[0] = free ? Vector6d(v.head<6>()) : Vector6d::Zero();
      d.a[0] = d.X_up[0] * world_acceleration(model);
      if (free && a) d.a[0] += a->head<6>();
    } else {
      const int p = model.bodies[b].parent;
      const double qd = joint_value(model, v, b), qdd = a ? joint_value(model, *a, b) : 0.0;
      d.v[b] = d.X_up[b] * d.v[p] + d.S[b] * qd;
      d.a[b] = d.X_up[b] * d.a[p] + d.S[b] * qdd + crm(d.v[b]) * d.S[b] * qd;
    }
    // Newton-Euler equation of body b (RBDA eq. 5.9).
    d.f[b] = d.I[b] * d.a[b] + crf(d.v[b]) * (d.I[b] * d.v[b]);
  }
  // Backward pass: joint forces, each body's force passed to its parent.
  for (int b = model.nb() - 1; b > 0; --b) {
    const int i = velocity_index(model, b);
    if (i >= 0) tau[i] = d.S[b].dot(d.f[b]) + model.bodies[b].armature * (a ? (*a)[i] : 0.0);
    d.f[model.bodies[b].parent] += d.X_up[b].transpose() * d.f[b];
  }
  if (free) tau.head<6>() = d.f[0];
}

}  // namespace

void tree_forward_kinematics(const TreeModel& model, TreeData& d, const Eigen::VectorXd& q) {
  require_size(q, model.nq(), "q");
  for (int b = 0; b < model.nb(); ++b) {
    const TreeBody& body = model.bodies[b];
    Eigen::Isometry3d X_PB;
    if (b == 0) {
      X_PB = root_pose(model, q);
      d.S[0].setZero();
    } else {
      const double qj = model.dof[b] < 0 ? 0.0 : q[model.base_nq() + model.dof[b]];
      X_PB = body.X_PJ;
      d.S[b].setZero();
      if (body.type == TreeJointType::revolute) {
        X_PB.rotate(Eigen::AngleAxisd(qj, body.axis));
        d.S[b].head<3>() = body.axis;
      } else if (body.type == TreeJointType::prismatic) {
        X_PB.translate(body.axis * qj);
        d.S[b].tail<3>() = body.axis;
      }
    }
    d.X_up[b] = plux(X_PB.linear().transpose(), X_PB.translation());
    d.X_WB[b] = b == 0 ? X_PB : d.X_WB[body.parent] * X_PB;
  }
}

const Eigen::VectorXd& tree_rnea(const TreeModel& model, TreeData& d, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  rnea_impl(model, d, q, v, &a, d.tau);
  return d.tau;
}

const Eigen::VectorXd& tree_bias(const TreeModel& model, TreeData& d, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& v) {
  rnea_impl(model, d, q, v, nullptr, d.bias);
  return d.bias;
}

void tree_crba(const TreeModel& model, TreeData& d, const Eigen::VectorXd& q) {
  tree_forward_kinematics(model, d, q);
  const int nb = model.nb();
  // Composite inertias, leaves to root (RBDA table 6.2).
  for (int b = 0; b < nb; ++b) d.Ic[b] = d.I[b];
  for (int b = nb - 1; b > 0; --b)
    d.Ic[model.bodies[b].parent] += d.X_up[b].transpose() * d.Ic[b] * d.X_up[b];
  d.M.setZero();
  const bool free = model.root == RootJoint::free;
  if (free) d.M.topLeftCorner<6, 6>() = d.Ic[0];  // RBDA sec. 9.3: the base block is the whole tree's inertia
  for (int b = 1; b < nb; ++b) {
    const int i = velocity_index(model, b);
    if (i < 0) continue;
    Vector6d F = d.Ic[b] * d.S[b];
    d.M(i, i) = d.S[b].dot(F) + model.bodies[b].armature;
    // Carry the column up to every ancestor joint.
    int j = b;
    while (j != 0) {
      F = d.X_up[j].transpose() * F;
      j = model.bodies[j].parent;
      if (j == 0) {
        if (free) {
          d.M.block<6, 1>(0, i) = F;
          d.M.block<1, 6>(i, 0) = F.transpose();
        }
      } else if (const int k = velocity_index(model, j); k >= 0) {
        d.M(k, i) = d.S[j].dot(F);
        d.M(i, k) = d.M(k, i);
      }
    }
  }
}

const Eigen::VectorXd& tree_aba(const TreeModel& model, TreeData& d, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& v, const Eigen::VectorXd& tau) {
  require_size(v, model.nv(), "v");
  require_size(tau, model.nv(), "tau");
  tree_forward_kinematics(model, d, q);
  const int nb = model.nb();
  const bool free = model.root == RootJoint::free;
  // Pass 1: velocities, velocity-product accelerations, articulated inertias and bias forces.
  for (int b = 0; b < nb; ++b) {
    if (b == 0) {
      d.v[0] = free ? Vector6d(v.head<6>()) : Vector6d::Zero();
      d.c[0].setZero();
    } else {
      const double qd = joint_value(model, v, b);
      d.v[b] = d.X_up[b] * d.v[model.bodies[b].parent] + d.S[b] * qd;
      d.c[b] = crm(d.v[b]) * d.S[b] * qd;
    }
    d.Ic[b] = d.I[b];
    d.pA[b] = crf(d.v[b]) * (d.I[b] * d.v[b]);
  }
  // Pass 2: articulated-body inertias, leaves to root (RBDA table 7.1).
  for (int b = nb - 1; b > 0; --b) {
    const int i = velocity_index(model, b);
    Matrix6d Ia = d.Ic[b];
    Vector6d pa = d.pA[b];
    if (i >= 0) {
      d.U[b] = d.Ic[b] * d.S[b];
      const double D = d.S[b].dot(d.U[b]) + model.bodies[b].armature;
      if (!(D > 0))
        throw ComputationError("tree aba: joint " + model.bodies[b].joint_name +
                               " moves a massless subtree (articulated inertia " + std::to_string(D) + ")");
      d.Dinv[b] = 1.0 / D;
      d.u[b] = tau[i] - d.S[b].dot(d.pA[b]);
      Ia.noalias() -= d.U[b] * d.Dinv[b] * d.U[b].transpose();
      pa += Ia * d.c[b] + d.U[b] * (d.Dinv[b] * d.u[b]);
    }
    const int p = model.bodies[b].parent;
    d.Ic[p].noalias() += d.X_up[b].transpose() * Ia * d.X_up[b];
    d.pA[p].noalias() += d.X_up[b].transpose() * pa;
  }
  // Pass 3: accelerations, root to leaves (free root: RBDA sec. 9.4).
  const Vector6d a_world = world_acceleration(model);
  if (free) {
    const Eigen::LDLT<Matrix6d> ldlt(d.Ic[0]);
    d.a[0] = ldlt.solve(Vector6d(tau.head<6>() - d.pA[0]));
    d.qdd.head<6>() = d.a[0] - d.X_up[0] * a_world;
  } else {
    d.a[0] = d.X_up[0] * a_world;
  }
  for (int b = 1; b < nb; ++b) {
    d.a[b] = d.X_up[b] * d.a[model.bodies[b].parent] + d.c[b];
    const int i = velocity_index(model, b);
    if (i < 0) continue;
    d.qdd[i] = d.Dinv[b] * (d.u[b] - d.U[b].dot(d.a[b]));
    d.a[b] += d.S[b] * d.qdd[i];
  }
  return d.qdd;
}

void tree_velocity_kinematics(const TreeModel& model, TreeData& d, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& v) {
  require_size(v, model.nv(), "v");
  tree_forward_kinematics(model, d, q);
  for (int b = 0; b < model.nb(); ++b) {
    if (b == 0) {
      d.v[0] = model.root == RootJoint::free ? Vector6d(v.head<6>()) : Vector6d::Zero();
      d.a[0].setZero();
    } else {
      const int p = model.bodies[b].parent;
      const double qd = joint_value(model, v, b);
      d.v[b] = d.X_up[b] * d.v[p] + d.S[b] * qd;
      d.a[b] = d.X_up[b] * d.a[p] + crm(d.v[b]) * d.S[b] * qd;
    }
  }
}

void point_jacobian(const TreeModel& model, const TreeData& d, int body, const Eigen::Vector3d& p_B,
                    Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J) {
  if (J.cols() != model.nv()) throw InputError("tree point_jacobian: J must have nv columns");
  J.setZero();
  const Eigen::Vector3d p = d.X_WB[body] * p_B;
  for (int j = body; j > 0; j = model.bodies[j].parent) {
    const int i = velocity_index(model, j);
    if (i < 0) continue;
    const Eigen::Vector3d axis = d.X_WB[j].linear() * model.bodies[j].axis;
    if (model.bodies[j].type == TreeJointType::revolute) {
      J.block<3, 1>(0, i) = axis.cross(p - d.X_WB[j].translation());
      J.block<3, 1>(3, i) = axis;
    } else {
      J.block<3, 1>(0, i) = axis;
    }
  }
  if (model.root == RootJoint::free) {
    // v_p = R v_B + (R ω_B) × (p - p_0), ω_W = R ω_B.
    const Eigen::Matrix3d& R = d.X_WB[0].linear();
    J.block<3, 3>(0, 0) = -skew(p - d.X_WB[0].translation()) * R;
    J.block<3, 3>(0, 3) = R;
    J.block<3, 3>(3, 0) = R;
  }
}

Vector6d point_velocity(const TreeModel&, const TreeData& d, int body, const Eigen::Vector3d& p_B) {
  const Vector6d& v = d.v[body];
  Vector6d out;
  const Eigen::Matrix3d& R = d.X_WB[body].linear();
  out.head<3>() = R * (v.tail<3>() + v.head<3>().cross(p_B));
  out.tail<3>() = R * v.head<3>();
  return out;
}

Vector6d point_bias_acceleration(const TreeModel&, const TreeData& d, int body, const Eigen::Vector3d& p_B) {
  // Spatial velocity and acceleration at the point, then the classical acceleration a + ω × v (RBDA sec. 2.11).
  const Vector6d& v = d.v[body];
  const Vector6d& a = d.a[body];
  const Eigen::Vector3d w = v.head<3>();
  const Eigen::Vector3d v_p = v.tail<3>() + w.cross(p_B);
  const Eigen::Vector3d a_p = a.tail<3>() + a.head<3>().cross(p_B);
  const Eigen::Matrix3d& R = d.X_WB[body].linear();
  Vector6d out;
  out.head<3>() = R * (a_p + w.cross(v_p));
  out.tail<3>() = R * a.head<3>();
  return out;
}

Eigen::Vector3d tree_center_of_mass(const TreeModel& model, const TreeData& d) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int b = 0; b < model.nb(); ++b) c += model.bodies[b].inertial.mass * (d.X_WB[b] * model.bodies[b].inertial.p_LLcm_L);
  return c / total_mass(model);
}

void com_jacobian(const TreeModel& model, const TreeData& d, Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> J) {
  if (J.cols() != model.nv()) throw InputError("tree com_jacobian: J must have nv columns");
  J.setZero();
  const double m = total_mass(model);
  for (int b = 0; b < model.nb(); ++b) {
    const double w = model.bodies[b].inertial.mass / m;
    if (w == 0) continue;
    const Eigen::Vector3d p = d.X_WB[b] * model.bodies[b].inertial.p_LLcm_L;
    for (int j = b; j > 0; j = model.bodies[j].parent) {
      const int i = velocity_index(model, j);
      if (i < 0) continue;
      const Eigen::Vector3d axis = d.X_WB[j].linear() * model.bodies[j].axis;
      J.col(i) += w * (model.bodies[j].type == TreeJointType::revolute ? Eigen::Vector3d(axis.cross(p - d.X_WB[j].translation()))
                                                                       : axis);
    }
    if (model.root == RootJoint::free) {
      const Eigen::Matrix3d& R = d.X_WB[0].linear();
      J.block<3, 3>(0, 0) += -w * skew(p - d.X_WB[0].translation()) * R;
      J.block<3, 3>(0, 3) += w * R;
    }
  }
}

Eigen::Vector3d com_bias_acceleration(const TreeModel& model, const TreeData& d) {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  for (int b = 0; b < model.nb(); ++b) {
    const double m = model.bodies[b].inertial.mass;
    if (m != 0) a += m * point_bias_acceleration(model, d, b, model.bodies[b].inertial.p_LLcm_L).head<3>();
  }
  return a / total_mass(model);
}

Vector6d tree_momentum_W(const TreeModel& model, const TreeData& d) {
  Vector6d h = Vector6d::Zero();
  for (int b = 0; b < model.nb(); ++b) {
    // Body momentum I v in body coordinates, carried to W as a force vector (X_W->Bᵀ).
    const Matrix6d X = plux(d.X_WB[b].linear().transpose(), d.X_WB[b].translation());
    h += X.transpose() * (d.I[b] * d.v[b]);
  }
  return h;
}

}  // namespace blue::dynamics
