#pragma once
/// A kinematic tree of rigid bodies with a floating (6-DoF free) or clamped root, in URDF
/// conventions, and its scratch pad. Model built once, Data the scratch pad, algorithms as free
/// functions (tree_algorithms.hpp), as the serial-chain Model of model.hpp (STYLE.md §5).
///
/// Conventions (all SI):
/// - World W: z up; gravity TreeModel::gravity_W.
/// - Body b (b = 0..nb-1, parents before children: parent[b] < b) hangs from its parent through
///   joint b. URDF's rule: the body frame B is the joint frame; at q = 0 it sits at `X_PJ` in the
///   parent's frame (URDF <origin xyz rpy>), and the joint moves it by Rot(axis, q) (revolute) or
///   Trans(axis q) (prismatic) about / along `axis` (a unit vector in B, URDF <axis>):
///     X_PB(q) = X_PJ · Rot(axis, q).
///   A fixed joint has no coordinate.
/// - Body 0 is the root. A free root (RootJoint::free) has the configuration
///   q_base = [p_WB (3) [m], quaternion of R_WB (w, x, y, z) (4)] and the velocity
///   v_base = [ω_B (3) [rad/s], v_B (3) [m/s]]: the root's spatial velocity in its own frame
///   (Featherstone, Rigid Body Dynamics Algorithms (RBDA) 2008, sec. 4.4, a 6-DoF joint with
///   S = 1). Its "acceleration" is d/dt of these body-frame components: ω̇_B and
///   v̇_B = R_WBᵀ p̈_WB - ω_B × v_B. A clamped root (RootJoint::fixed) sits at X_W_root and has
///   no coordinate.
/// - q = [q_base (7, free root only), joint coordinates (nj)]; v = [v_base (6), joint speeds (nj)].
///   The joint coordinates are in the order of `dof`: body b's joint is coordinate dof[b]
///   (independent of the body order, so a tree built from a serial chain keeps the chain's q
///   order; -1 for a fixed joint).
/// - Inertial of body b: mass, centre of mass and inertia about it, in B (URDF <inertial>; the
///   tensor form ixy = -∫ x y dm). A massless body is allowed (mass 0, inertia 0).
/// - Spatial vectors are Featherstone's (angular; linear) 6-vectors in body coordinates.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <string>
#include <vector>

#include "analysis/dynamics/model.hpp"

namespace blue::dynamics {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Joint types of the tree (URDF's revolute/continuous, prismatic and fixed).
enum class TreeJointType { revolute, prismatic, fixed };

/// How the root body is held: a 6-DoF free joint (floating base), or clamped to the world.
enum class RootJoint { free, fixed };

/// One body of the tree and the joint it hangs from.
struct TreeBody {
  std::string name;                ///< body (link) name, unique
  std::string joint_name;          ///< joint name (unique among joints; empty for the root)
  int parent = -1;                 ///< parent body index (< own index); -1: the root
  TreeJointType type = TreeJointType::fixed;
  Eigen::Isometry3d X_PJ = Eigen::Isometry3d::Identity();  ///< joint frame in the parent at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();         ///< unit, in the body frame
  Inertial inertial;               ///< about the COM, in the body frame
  double armature = 0.0;           ///< reflected rotor inertia N² J_m [kg·m²] (revolute) or mass [kg]
  JointLimit limit;                ///< joint range (NaN: none stated)
  /// When the tree was built from a modified-DH chain: the pose of the chain's link frame in
  /// this body frame (identity for a forward joint; the frame change of a reversed one).
  Eigen::Isometry3d X_BL = Eigen::Isometry3d::Identity();
  /// true when the joint runs against the chain's direction (child and parent exchanged): its
  /// coordinate keeps the chain's q and sign, and its torque is the chain's joint torque (the
  /// torque on the chain's child body about the chain joint's +z axis; on the tree child it is
  /// -τ about that axis, i.e. +τ about the tree axis `axis` = -z).
  bool reversed = false;
};

/// A named frame rigidly attached to a body (a foot point, a tool point).
struct TreeSite {
  std::string name;
  int body = -1;
  Eigen::Isometry3d X_BS = Eigen::Isometry3d::Identity();  ///< site in the body frame
};

/// The tree's parameters (fixed once built).
struct TreeModel {
  std::vector<TreeBody> bodies;    ///< parents before children; bodies[0] is the root
  RootJoint root = RootJoint::free;
  Eigen::Isometry3d X_W_root = Eigen::Isometry3d::Identity();  ///< clamped root's pose; free: reference pose
  std::vector<int> dof;            ///< (nb) joint coordinate of body b, or -1 (root, fixed joints)
  std::vector<std::string> joint_names;  ///< (nj) names in coordinate order
  std::vector<TreeSite> sites;
  Eigen::Vector3d gravity_W{0.0, 0.0, -9.81};  ///< [m/s²]

  int nb() const { return static_cast<int>(bodies.size()); }
  int nj() const { return static_cast<int>(joint_names.size()); }
  int base_nq() const { return root == RootJoint::free ? 7 : 0; }
  int base_nv() const { return root == RootJoint::free ? 6 : 0; }
  int nq() const { return base_nq() + nj(); }
  int nv() const { return base_nv() + nj(); }
  /// Index of the body, joint coordinate or site of that name, or -1.
  int body_index(const std::string& name) const;
  int joint_index(const std::string& name) const;
  int site_index(const std::string& name) const;
};

/// Fills `dof` and `joint_names` from the bodies (every revolute/prismatic joint gets the next
/// coordinate, in body order) unless `dof` is already set, then validates: parents before
/// children, unique names, unit axes, finite poses, masses >= 0, inertias symmetric positive
/// semidefinite, a free root with a positive total mass, a coordinate for every moving joint.
/// Throws InputError naming the body, the value and the rule.
void finalize(TreeModel& model);

/// Total mass [kg] of every body of the tree.
double total_mass(const TreeModel& model);

/// The configuration q of a tree: the root pose (free root) and the joint coordinates.
Eigen::VectorXd tree_configuration(const TreeModel& model, const Eigen::Isometry3d& X_W_root,
                                   const Eigen::VectorXd& joints);
/// The root pose of a configuration (the clamped pose for a fixed root).
Eigen::Isometry3d root_pose(const TreeModel& model, const Eigen::VectorXd& q);

/// Everything that depends on the state, allocated once for a model.
struct TreeData {
  explicit TreeData(const TreeModel& model);
  // Kinematics (tree_forward_kinematics, and every algorithm).
  std::vector<Matrix6d> X_up;              ///< (nb) Plücker transform parent -> body (world -> root)
  std::vector<Eigen::Isometry3d> X_WB;     ///< (nb) body poses in W
  std::vector<Vector6d> S;                 ///< (nb) joint motion subspace in the body (1-DoF joints)
  std::vector<Vector6d> v, a, c;           ///< (nb) spatial velocity, acceleration, v × S q̇
  std::vector<Vector6d> f;                 ///< (nb) spatial force across the joint, body coordinates
  std::vector<Matrix6d> I;                 ///< (nb) spatial inertia about the body origin, body coordinates
  std::vector<Matrix6d> Ic;                ///< (nb) composite / articulated inertia
  std::vector<Vector6d> pA;                ///< (nb) articulated bias force
  std::vector<Vector6d> U;                 ///< (nb) I^A S
  std::vector<double> Dinv, u;             ///< (nb) 1 / (Sᵀ I^A S + armature), τ - Sᵀ p^A
  Eigen::MatrixXd M;                       ///< (nv x nv) joint-space inertia matrix (crba)
  Eigen::VectorXd tau;                     ///< (nv) rnea output (base rows: the root wrench)
  Eigen::VectorXd bias;                    ///< (nv) C v + g terms (rnea at zero acceleration)
  Eigen::VectorXd qdd;                     ///< (nv) aba output
  Matrix6d IA_root_inv;                    ///< work of aba
};

}  // namespace blue::dynamics
