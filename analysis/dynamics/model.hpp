#pragma once
/// Rigid-body model of a serial chain in modified (Craig) Denavit-Hartenberg form, and its
/// scratch pad. As in Pinocchio and MuJoCo (STYLE.md §5): `Model` holds parameters and stays
/// fixed once built; `Data` holds every state-dependent quantity, sized once from a Model, so
/// that no algorithm allocates. Algorithms are free functions `(const Model&, Data&, ...)`.
///
/// Conventions (all SI):
/// - World frame W: the stance-foot contact point, z up (gravity along -z for the BLUE robot).
/// - Frame {0} is fixed to the world (for BLUE: to the stance shin) at pose `X_W0`.
/// - Frame {i} (i = 1..n) is the frame of joint i; joint i turns about z_i. Each joint is given
///   either by a modified-DH row,
///     T_{i-1,i} = RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(theta_i) TransZ(d_i) with
///     theta_i = q_i + theta_offset_i: the matrix printed in the BLUE paper, eq. "GeneralDenavit",
///     and J. J. Craig, Introduction to Robotics, 3rd ed., eq. (3.6);
///   or by a general placement P_i (DhLink::placement: any rigid transform from frame {i-1} to
///   the joint frame at theta_i = 0, whose z is the joint axis),
///     T_{i-1,i} = P_i RotZ(theta_i),
///   the form a URDF joint takes (analysis/dynamics/spec.hpp, tree designs). Both forms may mix
///   in one chain; a DH row gives exactly the numbers it gave before placements existed.
/// - Body i (moved by joint i) is rigidly attached to frame {i}: its inertial parameters are
///   given in frame {i} ("link frame"). Body 0 (the fixed stance shin) does not enter the
///   dynamics.
/// - Inertia tensors are about the body's centre of mass, in the link frame, as the matrix
///   [[Ixx, Ixy, Ixz], [Ixy, Iyy, Iyz], [Ixz, Iyz, Izz]] whose off-diagonal entries are the
///   tensor entries Ixy = -∫ x y dm (the URDF convention).
/// - Names follow Drake's monogram notation: p_LLcm_L = position of the centre of mass of
///   link L from L's origin, expressed in L; X_WB = pose of B in W.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace blue::dynamics {

/// One joint of the chain: a row of a modified-DH table (the previous frame's a and alpha, and
/// this joint's d and theta offset), or a general placement. Joints are revolute.
struct DhLink {
  double a = NAN;             ///< a_{i-1} [m]: distance z_{i-1} -> z_i along x_{i-1} (DH row only)
  double alpha = NAN;         ///< alpha_{i-1} [rad]: angle z_{i-1} -> z_i about x_{i-1} (DH row only)
  double d = NAN;             ///< d_i [m]: distance x_{i-1} -> x_i along z_i (DH row only)
  double theta_offset = 0.0;  ///< theta_i = q_i + theta_offset [rad] (both forms)
  /// General placement P_i: the joint frame at theta_i = 0 in frame {i-1} (rotation orthonormal,
  /// right-handed; translation [m]); when set, T_{i-1,i} = P_i RotZ(theta_i) and a, alpha, d are
  /// not used (leave them NaN).
  std::optional<Eigen::Isometry3d> placement = std::nullopt;
};

/// A joint given by its placement P (see DhLink::placement), theta offset 0.
DhLink placed_link(const Eigen::Isometry3d& placement);

/// Mass properties of one body, in its link frame.
struct Inertial {
  double mass = NAN;                                      ///< m [kg], > 0
  Eigen::Vector3d p_LLcm_L = Eigen::Vector3d::Constant(NAN);  ///< centre of mass in L [m]
  Eigen::Matrix3d I_LLcm_L = Eigen::Matrix3d::Constant(NAN);  ///< inertia about Lcm, in L [kg·m²]
};

/// Range of a joint (used by the simulation's limit spring-dampers and by the URDF export).
struct JointLimit {
  double lower = NAN;     ///< [rad]
  double upper = NAN;     ///< [rad], > lower
  double velocity = NAN;  ///< |q̇| limit [rad/s] (URDF <limit velocity>), > 0
  double effort = NAN;    ///< |τ| limit [N·m] (URDF <limit effort>), > 0
};

/// The rigid-body parameters of a serial chain with n revolute joints.
struct Model {
  std::vector<std::string> joint_names;  ///< (n) in q order
  std::vector<std::string> body_names;   ///< (n) body moved by joint i ("A" .. "F" for BLUE)
  std::string base_name = "base";        ///< the fixed body carrying frame {0}
  std::string tool_name = "tool";        ///< the fixed end frame (BLUE: the swing foot)
  Eigen::Isometry3d X_W0 = Eigen::Isometry3d::Identity();  ///< pose of frame {0} in W
  std::vector<DhLink> link;              ///< (n) modified DH rows
  Eigen::Isometry3d X_nT = Eigen::Isometry3d::Identity();  ///< tool frame in the last frame {n}
  std::vector<Inertial> body;            ///< (n) inertials, in link frames
  std::vector<JointLimit> limit;         ///< (n)
  Eigen::VectorXd damping;               ///< (n) viscous damping β [N·m·s/rad], >= 0
  Eigen::VectorXd armature;              ///< (n) reflected rotor inertia N² J_m [kg·m²], >= 0,
                                         ///< added to the diagonal of D (MuJoCo's "armature")
  /// (n) Coulomb friction torque F_c [N·m], >= 0, or empty (no friction). Smooth model
  /// τ_f = F_c tanh(q̇ / friction_velocity), opposing the motion (see joint_friction()).
  Eigen::VectorXd friction;
  /// ω_s [rad/s], > 0: the speed at which the smooth Coulomb friction reaches tanh(1) = 76 % of
  /// F_c. A tanh instead of a stick-slip (Karnopp) model keeps the right-hand side smooth, so
  /// the error-controlled integrator needs no events and a fit's cost is differentiable in F_c;
  /// the price is a slow creep (q̇ ≈ ω_s τ / F_c) where a real joint would stick.
  double friction_velocity = 0.02;
  Eigen::Vector3d gravity_W{0.0, 0.0, -9.81};  ///< [m/s²]

  /// Number of joints n.
  int nq() const { return static_cast<int>(link.size()); }
};

/// Validates a model: sizes agree, DH values finite (or a placement finite with an orthonormal,
/// right-handed rotation), masses > 0, inertia tensors symmetric,
/// positive definite and satisfying the triangle inequality, limits ordered. Throws
/// InputError naming the body or joint, the value and the rule.
void validate(const Model& model);

namespace detail {
/// Plain 3-vector and symmetric 3x3 (xx, yy, zz, xy, xz, yz) of the link-frame recursions.
struct V3 {
  double x, y, z;
};
struct Sym3 {
  double xx, yy, zz, xy, xz, yz;
};
/// Work of the link-frame recursions (recursive_kernel.hpp) for one frame {i}.
struct LinkWork {
  double ct, st, ca, sa, a, d;  ///< cos θ_i, sin θ_i, cos α_{i-1}, sin α_{i-1}, a_{i-1} [m], d_i [m]
  double ry;                    ///< placement rows only: (a, ry, d) = P_iᵀ p_i, the offset in the rotated frame [m]
  V3 w, wd, vd;                 ///< ω [rad/s], ω̇ [rad/s²], v̇ of the origin [m/s²] (gravity included), in {i}
  V3 f, nt;                     ///< force [N] and moment [N·m] on body i from body i-1, in {i}
  V3 ag;                        ///< -g in {i} [m/s²]
  V3 hc;                        ///< first moment of bodies i..n about the origin of {i}, in {i} [kg·m]
  Sym3 Ic;                      ///< rotational inertia of bodies i..n about the origin of {i}, in {i} [kg·m²]
  double mc;                    ///< mass of bodies i..n [kg]
};
/// Throws InputError "dynamics: expected n entries in <what>, got m" unless v has nq() entries.
void require_size(const Model& model, const Eigen::VectorXd& v, const char* what);
}  // namespace detail

/// Everything that depends on the state, allocated once for a given model.
struct Data {
  /// Allocates every buffer for `model` (n joints); NaN-filled so that use before compute
  /// shows.
  explicit Data(const Model& model);

  int n = 0;
  // Kinematics (forward_kinematics): frames {0}..{n} then the tool frame, n + 2 poses in W.
  std::vector<Eigen::Isometry3d> X_W;    ///< (n+2) X_W[i] = pose of frame {i}; X_W[n+1] = tool
  std::vector<Eigen::Vector3d> z_W;      ///< (n) axis of joint i in W (unit)
  std::vector<Eigen::Vector3d> o_W;      ///< (n) a point on the axis of joint i (frame origin) [m]
  std::vector<Eigen::Vector3d> p_WBcm;   ///< (n) centre of mass of body i in W [m]
  std::vector<Eigen::Matrix3d> I_W;      ///< (n) inertia of body i about its COM, in W [kg·m²]
  std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> Jv;  ///< (n) COM linear Jacobian, 3 x n
  std::vector<Eigen::Matrix<double, 3, Eigen::Dynamic>> Jw;  ///< (n) angular Jacobian, 3 x n
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jvd, Jwd;  ///< work: time derivatives of one body's Jacobians
  std::vector<Eigen::Vector3d> IJw, IJwd, IdJw;       ///< (n) work: inertia times Jacobian columns
  // Euler-Lagrange terms (compute_dcg / mass_matrix / gravity).
  Eigen::MatrixXd D;      ///< (n x n) mass matrix [kg·m²], armature included (dcg.hpp or crba.hpp)
  Eigen::MatrixXd C;      ///< (n x n) Christoffel Coriolis matrix [kg·m²/s]
  Eigen::MatrixXd Ddot;   ///< (n x n) dD/dt along q̇ [kg·m²/s]
  Eigen::MatrixXd E;      ///< (n x n) column k = (∂D/∂q_k) q̇ [kg·m²/s]
  Eigen::VectorXd G;      ///< (n) gravity torques ∂V/∂q [N·m]
  Eigen::VectorXd Cqd;    ///< (n) C(q, q̇) q̇ [N·m]
  // Newton-Euler (rnea) and forward dynamics.
  Eigen::VectorXd tau;    ///< (n) RNEA joint torques [N·m]
  Eigen::VectorXd bias;   ///< (n) C q̇ + G from RNEA with q̈ = 0 [N·m]
  Eigen::VectorXd qdd;    ///< (n) forward-dynamics accelerations [rad/s²]
  Eigen::VectorXd rhs;    ///< (n) work vector
  Eigen::LLT<Eigen::MatrixXd> llt;  ///< Cholesky factor of D
  // Link-frame recursions (rnea.hpp, crba.hpp), n + 2 frames; for n = 6 the kernel keeps this
  // work on its stack instead.
  std::vector<detail::LinkWork> link_work;
  // cos / sin of each row's α, recomputed only when α differs from alpha_seen (NaN at first).
  std::vector<double> alpha_seen, cos_alpha, sin_alpha;
};

/// Smooth Coulomb friction torque of joint i at speed v [rad/s]: F_c,i tanh(v / ω_s) [N·m]
/// (0 when the model has no friction). The equations of motion subtract it like β q̇.
inline double joint_friction(const Model& model, int i, double v) {
  if (model.friction.size() == 0) return 0.0;
  return model.friction[i] * std::tanh(v / model.friction_velocity);
}

/// The homogeneous transform T_{i-1,i} of one joint at joint angle q [rad]: the modified-DH row's
/// matrix, or P RotZ(q + theta_offset) for a placement.
Eigen::Isometry3d dh_transform(const DhLink& link, double q);

/// Forward kinematics of every frame: fills data.X_W, z_W, o_W, p_WBcm, I_W.
/// Throws InputError if q does not have n entries ("expected 6 joint angles, got 5").
void forward_kinematics(const Model& model, Data& data, const Eigen::VectorXd& q);

/// Geometric Jacobian (6 x n) of the origin of frame {frame} (1..n, or n+1 = tool) after
/// forward_kinematics: rows 0-2 linear velocity [m/s per rad/s], rows 3-5 angular velocity,
/// both expressed in W ("world" Jacobian). Throws InputError for a frame index out of range.
Eigen::Matrix<double, 6, Eigen::Dynamic> frame_jacobian_world(const Model& model, const Data& data,
                                                              int frame);
/// The same Jacobian expressed in the frame itself (the body Jacobian: linear velocity of
/// the frame origin and angular velocity, in frame {frame} coordinates).
Eigen::Matrix<double, 6, Eigen::Dynamic> frame_jacobian_body(const Model& model, const Data& data,
                                                             int frame);

/// Kinetic energy ½ q̇ᵀ D q̇ [J] (armature included) and potential energy Σ -m gᵀ p_cm [J]
/// after forward_kinematics + compute_dcg / mass_matrix at the same q.
double kinetic_energy(const Data& data, const Eigen::VectorXd& v);
double potential_energy(const Model& model, const Data& data);

/// Total mass [kg] and centre of mass in W [m] of the moving bodies (after FK).
double total_mass(const Model& model);
Eigen::Vector3d center_of_mass_W(const Model& model, const Data& data);

}  // namespace blue::dynamics
