#pragma once
/// Featherstone's algorithms on a kinematic tree (tree.hpp) with a free or clamped root, in
/// spatial (6D) algebra (R. Featherstone, Rigid Body Dynamics Algorithms (RBDA), Springer 2008):
/// - tree_rnea: inverse dynamics, recursive Newton-Euler (RBDA table 5.1), gravity as the
///   fictitious acceleration -g of the world (RBDA sec. 5.3). With a free root its six base rows
///   are the spatial force [n; f] (root frame) that a 6-DoF actuator at the root would have to
///   supply: zero for a physical motion without contacts.
/// - tree_crba: the joint-space inertia matrix M(q) (RBDA table 6.2; with a free root the
///   base block is the composite inertia of the whole tree, sec. 9.3).
/// - tree_aba: forward dynamics, the articulated-body algorithm (RBDA table 7.1, floating base
///   as in sec. 9.4: the root's acceleration a_0 = (I^A_0)⁻¹ (τ_0 - p^A_0)).
/// - Jacobians of sites and of the centre of mass, their bias accelerations J̇ v, and the spatial
///   momentum of the tree.
/// Every function takes (const TreeModel&, TreeData&, ...) and allocates nothing (the Jacobian
/// outputs are caller-sized buffers). Armature (reflected rotor inertia) is added to M's
/// diagonal, to rnea's armature·q̈ and to aba's joint inertia, as the serial chain does.
/// Sizes are checked: InputError "tree: expected N entries in q, got M".
#include "analysis/dynamics/tree.hpp"

namespace blue::dynamics {

/// Body poses X_WB and the Plücker transforms X_up at configuration q.
void tree_forward_kinematics(const TreeModel& model, TreeData& data, const Eigen::VectorXd& q);

/// Generalized forces [N·m, N] that produce accelerations a at (q, v): M a + C v + g-terms,
/// without joint damping. Returns data.tau (nv).
const Eigen::VectorXd& tree_rnea(const TreeModel& model, TreeData& data, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& v, const Eigen::VectorXd& a);

/// h(q, v) = C v + g-terms by RNEA with a = 0, into data.bias (returned).
const Eigen::VectorXd& tree_bias(const TreeModel& model, TreeData& data, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd& v);

/// M(q) (nv x nv, armature on the joint diagonal) into data.M.
void tree_crba(const TreeModel& model, TreeData& data, const Eigen::VectorXd& q);

/// Accelerations a = M⁻¹ (tau - h) by ABA into data.qdd (returned). tau has nv entries (base
/// rows: a spatial force on the root in root coordinates, zero for an unactuated base).
/// Throws ComputationError when a joint moves a massless subtree (its articulated inertia is 0).
const Eigen::VectorXd& tree_aba(const TreeModel& model, TreeData& data, const Eigen::VectorXd& q,
                                const Eigen::VectorXd& v, const Eigen::VectorXd& tau);

/// Velocities and velocity-product accelerations (a = 0, no gravity) of every body into data.v
/// and data.a, after the poses: the state every Jacobian bias below reads.
void tree_velocity_kinematics(const TreeModel& model, TreeData& data, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& v);

/// Jacobian J (6 x nv) of a point fixed in body `body` at p_B (body coordinates), after
/// tree_forward_kinematics: rows 0-2 the point's linear velocity in W, rows 3-5 the body's
/// angular velocity in W.
void point_jacobian(const TreeModel& model, const TreeData& data, int body, const Eigen::Vector3d& p_B,
                    Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J);

/// J̇ v of the same point after tree_velocity_kinematics: rows 0-2 the point's classical
/// acceleration in W at zero generalized acceleration, rows 3-5 the body's angular acceleration.
Vector6d point_bias_acceleration(const TreeModel& model, const TreeData& data, int body,
                                 const Eigen::Vector3d& p_B);

/// Linear velocity (rows 0-2) and angular velocity (3-5) in W of that point (after
/// tree_velocity_kinematics).
Vector6d point_velocity(const TreeModel& model, const TreeData& data, int body, const Eigen::Vector3d& p_B);

/// Centre of mass of the tree in W [m] (after tree_forward_kinematics).
Eigen::Vector3d tree_center_of_mass(const TreeModel& model, const TreeData& data);

/// CoM Jacobian (3 x nv) into J (after tree_forward_kinematics).
void com_jacobian(const TreeModel& model, const TreeData& data, Eigen::Ref<Eigen::Matrix<double, 3, Eigen::Dynamic>> J);

/// CoM acceleration at zero generalized acceleration, J̇_c v [m/s²] (after tree_velocity_kinematics).
Eigen::Vector3d com_bias_acceleration(const TreeModel& model, const TreeData& data);

/// Spatial momentum of the whole tree about the world origin, in W: [angular (3) [kg·m²/s],
/// linear (3) [kg·m/s]] (after tree_velocity_kinematics).
Vector6d tree_momentum_W(const TreeModel& model, const TreeData& data);

/// The velocity-space index of body b's joint coordinate (base_nv + dof[b]), or -1.
inline int velocity_index(const TreeModel& model, int b) {
  return model.dof[b] < 0 ? -1 : model.base_nv() + model.dof[b];
}

namespace spatial {
/// Cross-product matrix [v]× of a 3-vector.
Eigen::Matrix3d skew(const Eigen::Vector3d& v);
/// Plücker motion transform from frame A to frame B, B at r (A coordinates), E = R_ABᵀ (RBDA eq. 2.24).
Matrix6d plux(const Eigen::Matrix3d& E, const Eigen::Vector3d& r);
/// Motion cross product v× (RBDA eq. 2.31) and force cross product v×* = -(v×)ᵀ.
Matrix6d crm(const Vector6d& v);
Matrix6d crf(const Vector6d& v);
/// Spatial inertia about the frame origin from mass m, COM c and inertia I_c about the COM (RBDA eq. 2.63).
Matrix6d inertia(double m, const Eigen::Vector3d& c, const Eigen::Matrix3d& I_c);
}  // namespace spatial

}  // namespace blue::dynamics
