#pragma once
/// The verdict on the motors: for every actuator, from the design's reference trajectories
/// (hip sweep, squat, a sinusoid per joint), is the chosen motor + belt + driver good
/// enough? Also the paper's zero-input experiment from standing.
///
/// Demands come from inverse dynamics along each reference (RNEA + β q̇d: the torque needed
/// to follow it exactly); the closed-loop simulation (feedback linearization with the
/// motors' voltage and current limits) gives the tracking error and shows saturation.
/// Checks, per joint (ids motor.<joint>.<quantity>, values in N·m, rpm, A, deg):
///   peak_torque       max |τ|                     <= stall joint torque η N kφ min(I_lim, (Vs-V0)/(R+r_d))
///   rms_torque        max over trajectories RMS τ  <= continuous joint torque η N kφ min(I_cont,motor, I_DC,driver)
///   peak_speed        max |q̇d|                    <= no-load joint speed (Vs - V0) / (kφ N)
///   envelope          max τ / τ_envelope(q̇)  [-]  <= 1 (operating points inside the torque-speed envelope)
///   peak_current      max |i| = |τ| / (η N kφ)     <= driver repetitive peak current
///   rms_current       RMS i                        <= min(motor continuous, driver DC) current
///   static_hold       |G(q_standing)|             <= continuous joint torque
///   tracking_error    max |q - qd| closed loop    <= control.tracking_tolerance
///   min_output_speed  speed on the envelope at the joint's RMS torque >= requirements.min_output_speed
/// (requirements.max_operating_torque is judged once, on the largest demand over every joint:
/// requirement.operating_torque in the transmission checks.)
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <vector>

#include "core/check_result.hpp"
#include "analysis/design/requirements.hpp"
#include "analysis/dynamics/actuator.hpp"
#include "analysis/dynamics/model.hpp"
#include "analysis/dynamics/motion_demand.hpp"
#include "analysis/dynamics/simulate.hpp"
#include "analysis/dynamics/spec.hpp"
#include "analysis/mass/bodies.hpp"

namespace blue::dynamics {

/// Per-joint statistics of one trajectory (SI).
struct JointDemand {
  double peak_torque = 0, rms_torque = 0;    ///< [N·m]
  double peak_speed = 0;                     ///< [rad/s]
  double peak_current = 0, rms_current = 0;  ///< [A]
  double envelope_ratio = 0;                 ///< max τ / τ_envelope [-]
  double peak_tracking_error = 0;            ///< closed loop [rad]
  double rms_tracking_error = 0;             ///< closed loop [rad]
  double saturated_fraction = 0;             ///< share of control ticks with a clipped command [-]
};

/// One reference trajectory: demand (inverse dynamics) and closed-loop run.
struct TrajectoryRun {
  std::string name, description;
  Eigen::VectorXd t;            ///< (s) [s] sample times of both series
  Eigen::MatrixXd tau_ref;      ///< (s x n) inverse-dynamics torque along the reference [N·m]
  Eigen::MatrixXd qd_ref;       ///< (s x n) reference speed [rad/s]
  SimResult sim;                ///< closed loop with saturation
  std::vector<JointDemand> joint;  ///< (n)
};

/// The zero-input experiment: motors open (i = 0), damping β, joint limits, from standing.
struct ZeroInputResult {
  SimResult sim;
  Eigen::VectorXd final_q;      ///< (n) [rad] where each joint ends
  Eigen::VectorXd final_qd;     ///< (n) [rad/s]
  bool settled = false;         ///< every |q̇| < 1 deg/s at the end
  std::vector<int> at_limit;    ///< (n) -1 at lower limit, +1 at upper, 0 free
  /// Published final angles to compare with (design `trajectories.zero_input.paper`):
  /// (joint index, angle [rad]); empty when the design gives none.
  std::vector<std::pair<int, double>> paper_final;
  std::vector<std::string> notes;  ///< why the model agrees or not
};

/// Torque-speed envelope of one actuator at the joint, both directions.
struct EnvelopeCurve {
  std::vector<double> speed;         ///< [rad/s], from -no-load to +no-load
  std::vector<double> torque_max;    ///< largest positive torque [N·m]
  std::vector<double> torque_min;    ///< most negative torque [N·m]
};

/// Everything the motor verdict found.
struct MotorVerdict {
  std::vector<Check> checks;              ///< ids motor.<joint>.<quantity>, joint order
  std::string controller = "computed_torque";  ///< control.type
  Gains gains;                            ///< kp, kd computed from the poles (NaN for joint_pd)
  Eigen::VectorXd kp_joint, kd_joint;     ///< joint_pd gains [N·m/rad], [N·m·s/rad] (empty otherwise)
  double pole_dominant = NAN, pole_fast = NAN;  ///< [rad/s]
  std::vector<std::string> joints;        ///< (n) names in q order
  std::vector<Actuator> actuators;        ///< (n)
  std::string motor_name, motor_description, motor_source, driver_source;
  double belt_reduction = NAN;            ///< N_belt [-]
  std::string belt_reduction_source;      ///< "transmission.stages (belt module)" or "motor.belt_stages (fallback)"
  std::string inertia_source;             ///< "design robot.bodies (fallback)" or "mass-properties extractor"
  std::vector<EnvelopeCurve> envelope;    ///< (n)
  Eigen::VectorXd standing;               ///< [rad]
  Eigen::VectorXd static_hold;            ///< G(q_standing) [N·m]
  std::vector<TrajectoryRun> runs;
  /// The trajectories mirrored (the other leg in stance, see VerdictOptions::both_stances),
  /// in the order of `runs`; empty when the joints have no left/right pairs.
  std::vector<TrajectoryRun> mirrored_runs;
  /// counterpart[j]: the index of joint j's mirror joint (-1: none), and the sign that maps
  /// its angle (q_mirror = sign * q).
  std::vector<int> counterpart;
  std::vector<double> mirror_sign;
  ZeroInputResult zero_input;
  /// The motions' demands the checks used (VerdictOptions::motions), in the design's order.
  std::vector<MotionDemand> motion_demands;
  std::vector<std::string> notes;         ///< assumptions and paper disagreements
};

struct ReferenceRuns;

/// Options of the verdict run.
struct VerdictOptions {
  bool run_zero_input = true;
  /// Simulate the reference trajectories (trajectories.tracking, their mirror images and the
  /// zero-input run). false, for a run wanted for its checks only: allowed only when no check
  /// rests on them (the demands come from `motions` and the stance foot is not clamped, so
  /// there are no tracking checks); the verdict then has no runs and says so in a note.
  bool simulate_references = true;
  /// Check each joint with either leg in stance: the model fixes one foot (robot.base_body), so
  /// the other leg's joints would only ever be swing joints. For each left/right pair the design
  /// states (`mirror: {enabled: true, pairs: [[right, left, sign], ...]}`; no map, or
  /// `enabled: false`: no mirroring) the other stance is the mirror image: the same model
  /// runs each trajectory with the pair's motions exchanged (and signs mirrored), and a joint's
  /// checks take the worse of its own run and its counterpart's mirrored run. Exact for a
  /// mirror-symmetric robot (said in the notes).
  bool both_stances = true;
  int record_every = 1;        ///< keep every k-th control tick in the recorded series
  /// The design's motions on its own feet (motion_demand.hpp), or nullptr. When given and not
  /// empty, the torque, speed, current and hold checks take their demands from these motions
  /// (the robot as it stands), not from the clamped-shin trajectories, which then only give the
  /// paper's figures (and the tracking checks, only when the stance foot is `clamped`).
  const std::vector<MotionDemand>* motions = nullptr;
  /// The stance foot on robot.base_body is bolted (`clamped`): the clamped-shin closed loop is
  /// the robot's own, so its tracking checks stay verdicts beside the motions.
  bool stance_clamped = false;
  /// The reference simulations, already run (simulate_reference_runs on the same model,
  /// actuators and spec with these options), or nullptr: the verdict runs them.
  const ReferenceRuns* references = nullptr;
  /// As `references`, from a caller that has no further use for them: the verdict moves their
  /// series into its result instead of copying them (the same result). Takes precedence.
  ReferenceRuns* take_references = nullptr;
};

/// The simulations of a verdict that need only the model, its actuators and the spec: the
/// zero-input run (VerdictOptions::run_zero_input), each tracking trajectory and, with
/// both_stances and a mirror map, each one's mirror image. Independent tasks on the machine's
/// threads, each writing its own slot (the same results as in order). They do not depend on the
/// motions: a caller may run them beside other work and hand them to the verdict.
struct ReferenceRuns {
  bool zero_run = false;         ///< zero_input holds the zero-input run
  ZeroInputResult zero_input;
  std::vector<TrajectoryRun> runs, mirrored_runs;
};
ReferenceRuns simulate_reference_runs(const Model& model, const std::vector<Actuator>& actuators, const DynamicsSpec& spec,
                                      const VerdictOptions& options);

/// The verdict from a built model and actuators (for tests and the CLI). `requirements` are
/// the paper's ≤ 2 N·m and ≥ 70 rpm.
MotorVerdict motor_verdict(const Model& model, const std::vector<Actuator>& actuators, const DynamicsSpec& spec,
                           const design::Requirements& requirements, const VerdictOptions& options = {});

/// The model and actuators exactly as run_motor_verdict builds them.
struct BuiltRobot {
  Model model;
  std::vector<Actuator> actuators;
  double belt_reduction = NAN;
  std::string belt_reduction_source;
};

/// Builds model and actuators from the dynamics spec, the belt reduction N (over every stage)
/// and where it came from ("transmission.stages (belt module)"), and the inertials (the
/// mass-properties extractor's per-body results, in q order, or nullptr for the spec's
/// fallback values).
BuiltRobot build_robot(const DynamicsSpec& spec, double belt_reduction, std::string belt_reduction_source,
                       const std::vector<NamedInertial>* inertials = nullptr);

/// The verdict on a built robot (built once: the check keeps it), with its notes (belt
/// reduction and inertia sources, the control law, the pinned base). `extracted_inertials`:
/// the model's inertials came from the mass-properties extractor (else the spec's fallbacks).
MotorVerdict run_motor_verdict(const BuiltRobot& robot, const DynamicsSpec& spec,
                               const design::Requirements& requirements, bool extracted_inertials,
                               const VerdictOptions& options = {});

/// The mass-properties extractor's per-body results as the Model's inertials, in q order
/// (body of joint i = robot.joints[i].body). Throws InputError when a body is missing or its
/// link frame is not the frame of the joint that moves it (joint order mismatch).
std::vector<NamedInertial> inertials_from(const mass::MassResult& mass, const DynamicsSpec& spec);

/// The `motors` JSON section: {kp, kd, poles_rad_s, settling_time_s, motor{...}, driver{...},
/// belt_reduction, joints[{name, reduction, torque_per_amp_Nm_A, stall_torque_Nm,
/// no_load_speed_rpm, continuous_torque_Nm, static_hold_Nm, envelope{speed_rpm, torque_max_Nm,
/// torque_min_Nm}}], trajectories[{name, description, t_s, per joint {q_deg, q_ref_deg,
/// error_deg, tau_ref_Nm, tau_motor_Nm, speed_rpm, current_A, saturated_fraction, peaks}}],
/// zero_input{t_s, q_deg per joint, final_deg, paper{theta1_deg, theta3_deg}, settled, notes},
/// check_ids, notes}. Series are decimated to at most `max_points` samples.
nlohmann::json to_json(const MotorVerdict& verdict, int max_points = 400);

}  // namespace blue::dynamics
