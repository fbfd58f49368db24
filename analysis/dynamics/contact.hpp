#pragma once
/// Foot contacts of a floating-base tree and the contact inverse dynamics of one instant.
///
/// A foot is a frame F on a body (origin: the contact point, or the sole's reference point;
/// z: the sole's outward normal). The ground is the level plane z = 0 of W, normal +z_W.
/// Each foot states its contact model:
/// - `point`: a 3D force at the point, no moment; unilateral (f_z >= 0) and inside the
///   friction cone |f_xy| <= μ f_z.
/// - `flat`: force and moment at F's origin; f_z >= 0, |f_xy| <= μ f_z, and the centre of
///   pressure inside the support polygon (vertices in F's x-y plane). Torsional friction (m_z)
///   is not bounded.
/// - `clamped`: a bolted foot, any force and moment (today's fixed-base model).
///
/// Contact inverse dynamics: given q, v, a of the whole robot (base and joints) and the active
/// contacts, find τ (joint torques) and λ (contact wrenches, world axes at each foot) with
///   M a + h = Sᵀ τ + Jᵀ λ.
/// The joint rows give τ once λ is known; the six base rows are the Newton-Euler equations of
/// the whole robot and decide λ. The rule, in this order:
///   1. Newton's law: the base force rows (Σ f = m c̈ - m g) hold exactly (always possible with
///      one active contact);
///   2. Euler's law: within that, the base moment rows in the least-squares sense — what is left
///      is the moment the contacts cannot carry (a point foot off the line of action, a line of
///      two point feet that the CoM is not over): the motion's residual [N·m];
///   3. what the two laws leave open (double support: the internal force along the line between
///      two point feet; with flat feet, more) takes the minimum norm
///      Σ |f|² + |m|² / L², L = ContactOptions::moment_length.
/// Minimum norm is chosen because it is linear, unique and continuous in time, adds no
/// internal squeeze that no controller of a real robot is asked for, and equals the load split
/// of a symmetric stance; a friction-cone QP would instead pick a different split only where
/// this one leaves a cone, and the check below reports exactly that case instead of hiding it.
/// A solution is infeasible when the residual exceeds ContactOptions::tolerance, a foot pulls
/// (f_z < 0), leaves its friction cone or its support polygon, or an active foot accelerates
/// (J a + J̇ v ≠ 0: the motion moves a foot that is supposed to hold). Each reason is reported.
#include <string>
#include <vector>

#include "analysis/dynamics/tree.hpp"

namespace blue::dynamics {

/// Contact model of a foot.
enum class ContactKind { point, flat, clamped };

/// "point", "flat", "clamped".
const char* to_string(ContactKind kind);

/// One foot.
struct FootContact {
  std::string name;                 ///< "r_foot"
  int body = -1;                    ///< tree body
  Eigen::Isometry3d X_BF = Eigen::Isometry3d::Identity();  ///< foot frame in the body frame
  ContactKind kind = ContactKind::point;
  double friction = NAN;            ///< μ [-] (point, flat), > 0
  std::vector<Eigen::Vector2d> polygon;  ///< flat: convex support polygon in F's x-y plane [m], counter-clockwise
};

/// The robot's feet.
struct ContactSet {
  std::vector<FootContact> feet;
  int index(const std::string& name) const;  ///< -1 when absent
};

/// Checks a contact set against its tree: bodies in range, μ > 0 for point and flat feet, a flat
/// foot's polygon convex with >= 3 vertices. Throws InputError naming the foot and the rule.
void validate(const TreeModel& tree, const ContactSet& contacts);

/// Tolerances and weights of contact_inverse_dynamics.
struct ContactOptions {
  double moment_length = 0.1;  ///< L [m] of the minimum-norm rule: moments weigh |m|/L against forces
  /// Relative tolerance: residual moments up to tolerance · m g · 1 m, pulls and cone violations up to
  /// tolerance · m g, foot accelerations up to tolerance · g count as zero.
  double tolerance = 1e-9;
};

/// The wrench on one foot, world axes, at the foot frame's origin.
struct FootWrench {
  bool active = false;
  Eigen::Vector3d force_W = Eigen::Vector3d::Zero();   ///< [N] ground on foot
  Eigen::Vector3d moment_W = Eigen::Vector3d::Zero();  ///< [N·m] about the foot origin
  Eigen::Vector2d cop_F = Eigen::Vector2d::Zero();     ///< flat: centre of pressure in F's x-y [m] (when f_z > 0)
  double friction_use = 0;   ///< |f_xy| / (μ f_z) [-] (point, flat; 0 when unloaded)
  double foot_acceleration = 0;  ///< |J a + J̇ v| of the foot [m/s²] (and [rad/s²] for flat, clamped)
};

/// The result of one instant.
struct ContactSolution {
  Eigen::VectorXd tau;                 ///< (nj) joint torques [N·m or N], coordinate order
  std::vector<FootWrench> feet;        ///< (feet) one per foot of the set
  Eigen::Vector3d residual_force_W = Eigen::Vector3d::Zero();   ///< base force rows left [N] (round-off)
  Eigen::Vector3d residual_moment_W = Eigen::Vector3d::Zero();  ///< moment the contacts cannot carry [N·m]
  double residual = 0;                 ///< max(|residual_force|, |residual_moment|) [N, N·m]
  bool feasible = true;
  std::vector<std::string> reasons;    ///< why not, one line each
};

/// Contact inverse dynamics at (q, v, a) with the feet `active[i]` in contact (see above).
/// Throws InputError on sizes (q: nq, v and a: nv, active: one per foot) or a tree without a
/// free root (a clamped root leaves the contact forces undetermined).
ContactSolution contact_inverse_dynamics(const TreeModel& tree, TreeData& data, const ContactSet& contacts,
                                         const std::vector<bool>& active, const Eigen::VectorXd& q,
                                         const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                                         const ContactOptions& options = {});

/// Rows of a foot's constraint: 3 (point) or 6 (flat, clamped).
int contact_rows(ContactKind kind);

/// The stacked Jacobian (rows: each active foot's linear, then for 6-row feet angular,
/// velocity in W) and its bias J̇ v, after tree_velocity_kinematics.
void contact_jacobian(const TreeModel& tree, const TreeData& data, const ContactSet& contacts,
                      const std::vector<bool>& active, Eigen::MatrixXd& J, Eigen::VectorXd& Jdot_v);

}  // namespace blue::dynamics
