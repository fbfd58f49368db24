#pragma once
/// Motions with phases on the floating-base tree: per sample the whole robot's q, v, a (base and
/// joints) and the contact inverse dynamics (contact.hpp) with the phase's feet.
///
/// Sources (spec.hpp MotionSpec):
/// - `stand` and `joints` (stated joint angles: the standing posture, or standing + offset +
///   sinusoids as in trajectories:) with the base solved quasi-statically so the contacts hold:
///   at each sample the six base coordinates solve six equations by Newton's method
///   (increments as a body twist, X <- X exp(δ)); then the base velocity and acceleration follow
///   exactly from the same equations differentiated once and twice (A_b v_b = -A_j q̇_j,
///   A_b a_b = -A_j q̈_j - Ȧ v). The six equations:
///   * single support on a point foot: the foot on its ground point (3), the CoM vertically over
///     it (2: statically balanced), the heading (1);
///   * double support on two point feet: the first foot on its ground point (3), the second on
///     the ground (1), the CoM vertically over the line between them (1), the heading (1); the
///     second foot's horizontal position is where it first touched, and a joint motion that
///     would move it (slip) shows as an infeasible sample;
///   * a flat or clamped foot: its sole level on its ground pose (6).
///   The heading keeps the root axis that is most horizontal at the reference pose pointing as
///   it did. Quasi-static: the CoM is placed over the support, not balanced against the
///   inertial forces; a motion fast enough to need a point-foot moment shows that moment as
///   its residual, and is infeasible. A phase without contacts cannot be quasi-static.
/// - `csv` (recorded): t_s, base_x_m, base_y_m, base_z_m, base_roll_rad, base_pitch_rad,
///   base_yaw_rad (the root body's frame in W, URDF rpy: R = Rz(yaw) Ry(pitch) Rx(roll)),
///   <joint>_rad per joint, <foot>_contact (0/1) per foot; uniform time steps; the rpy angles are
///   unwrapped (a jump of 2π between samples is taken as a wrap). Derivatives by a
///   Savitzky-Golay filter: a least-squares quadratic over 2k+1 samples around each sample (the
///   window shifted inside the record at its ends), whose value, slope and curvature give q,
///   q̇, q̈; the base twist and its rate from the rpy rates analytically.
#include <string>
#include <vector>

#include "analysis/dynamics/contact.hpp"
#include "analysis/dynamics/spec.hpp"
#include "analysis/dynamics/tree.hpp"

namespace blue::dynamics {

/// The floating-base robot of a design: the tree (free root at contacts.root) and its feet.
struct StandingRobot {
  TreeModel tree;
  ContactSet contacts;
  std::vector<std::string> notes;
};

/// Builds the tree from the chain (rooted at spec.contacts->root_body, free, reference pose at
/// robot.standing) and the feet from `contacts.feet` (positions in the bodies' link frames).
/// `base_inertial`: the chain base body's inertial in frame {0} (the mass stage's; none: a
/// massless base, said in the notes). Throws InputError when the design has no contacts: section.
StandingRobot build_standing_robot(const DynamicsSpec& spec, const Model& chain,
                                   const std::optional<Inertial>& base_inertial);

/// Solver settings.
struct MotionOptions {
  ContactOptions contact;
  int max_newton_iterations = 50;
  double position_tolerance = 1e-12;  ///< [m] of the quasi-static equations
  double slip_tolerance = 1e-9;       ///< [m] an active foot's distance from its ground point
};

/// One instant.
struct MotionSample {
  double t = 0;                      ///< [s]
  int phase = 0;                     ///< index into MotionResult::phases
  std::vector<bool> active;          ///< (feet) in contact
  Eigen::VectorXd q, v, a;           ///< tree coordinates (tree.hpp)
  Eigen::Isometry3d X_W_root = Eigen::Isometry3d::Identity();
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< [m]
  Eigen::Vector3d com_acc = Eigen::Vector3d::Zero();  ///< c̈ = J_c a + J̇_c v [m/s²]
  ContactSolution contact;           ///< τ, λ, residual, feasibility
  double slip = 0;                   ///< [m] largest distance of an active foot from its ground point
};

/// A joint outside its range during the motion.
struct JointStopHit {
  int joint = -1;                    ///< coordinate index
  double t = NAN;                    ///< first time [s]
  double q = NAN;                    ///< the angle there [rad]
  double limit = NAN;                ///< the stop passed [rad]
};

/// Everything a motion gives: the per-sample series and its summary (the loads for the checks).
struct MotionResult {
  std::string name, description;
  std::vector<PhaseSpec> phases;
  std::vector<std::string> joint_names, foot_names;
  std::vector<ContactKind> foot_kinds;
  double total_mass = NAN;           ///< [kg]
  double gravity = NAN;              ///< |g| [m/s²]
  std::vector<MotionSample> samples;
  bool feasible = true;
  double max_residual = 0;           ///< largest residual over the samples [N·m or N]
  Eigen::VectorXd peak_tau;          ///< (nj) max |τ| [N·m]
  std::vector<double> peak_tau_time; ///< (nj) [s]
  std::vector<double> max_foot_moment;  ///< (feet) max |moment| while in contact [N·m] (0 for a point foot)
  std::vector<double> max_foot_force;   ///< (feet) max |force| [N]
  std::vector<JointStopHit> stops;
  std::vector<std::string> reasons;  ///< distinct reasons for infeasibility, each with its first time
  std::string base_rule;             ///< how the base motion was obtained
};

/// The motion `spec` on `tree` with its feet. Throws InputError for a spec that does not fit the
/// tree (joint or foot indices, a CSV without the columns, non-uniform times) and
/// ComputationError when the quasi-static base equations do not converge.
MotionResult solve_motion(const TreeModel& tree, const ContactSet& contacts, const MotionSpec& spec,
                          const MotionOptions& options = {});

/// Total duration of the phases [s].
double motion_duration(const MotionSpec& spec);

}  // namespace blue::dynamics
