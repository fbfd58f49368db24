#pragma once
/// The bench test simulated with the design's model: one joint moves, every other joint is held
/// (the bench fixture) at the design's standing angle, or at the mean of its logged angle when
/// the log has a column for it. With the other joints fixed (q̇ = q̈ = 0 for them) the
/// tested joint j obeys row j of the robot's equations of motion:
///   (D_jj(q) + N² J_m) q̈_j + [C(q, q̇) q̇ + G(q)]_j = τ_m - b q̇_j - F_c tanh(q̇_j / ω_s) + τ_lim
/// (D and C q̇ + G by CRBA / RNEA of the full chain, crba.hpp; the joint-limit spring-damper
/// as in simulate.hpp; the smooth Coulomb friction of model.hpp). The motor (actuator.hpp):
/// quasi-static current i = (V - kφ N q̇) / R, τ_m = η N kφ i.
///
/// - Open-loop log (`<joint>_V`): V is the logged terminal voltage, held from its row to the
///   next (zero-order hold, as a PWM duty set at each sample). Initial state: the first logged
///   angle, and the slope at t0 of a least-squares quadratic through the samples of the first
///   50 ms (a start from rest under acceleration gives ~0).
/// - Closed-loop log (`<joint>_ref_*`): the design's controller (simulate.hpp: feedback
///   linearization with the design's D, C q̇ + G, β, kφ, the current limit and the bridge's
///   saturation) tracks the logged reference, linearly interpolated; its speed and acceleration
///   come from a local quadratic least-squares fit over ±20 ms. The controller runs at
///   control.period and reads the simulated (not quantized) angle. Initial state: the first
///   logged angle and the reference's speed (the controller was tracking before the log began). The controller keeps the
///   design's parameters when the plant's are changed: it is the program on the robot.
///
/// Integrator: Boost.Odeint's controlled Dormand-Prince 5(4), restarted where the input jumps.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "analysis/dynamics/actuator.hpp"
#include "analysis/dynamics/model.hpp"
#include "analysis/dynamics/motors.hpp"
#include "analysis/dynamics/simulate.hpp"
#include "analysis/dynamics/spec.hpp"
#include "analysis/identify/bench_log.hpp"

namespace blue::identify {

/// The tested joint's parameters that a fit may change (SI).
struct JointParameters {
  double damping = NAN;          ///< b [N·m·s/rad], >= 0
  double friction = NAN;         ///< F_c [N·m], >= 0
  double rotor_inertia = NAN;    ///< J_m about the motor shaft [kg·m²], >= 0 (joint sees N² J_m)
  double torque_constant = NAN;  ///< kφ [N·m/A] = back-EMF constant [V·s/rad], > 0
};

/// Everything fixed in a bench simulation.
struct BenchSetup {
  dynamics::Model model;             ///< the design's model (design parameters)
  dynamics::Actuator actuator;       ///< the tested joint's actuator (design parameters)
  int joint = -1;                    ///< tested joint index
  std::string joint_name;
  Eigen::VectorXd hold;              ///< (n) angles of the held joints [rad] (entry `joint` unused)
  JointParameters design;            ///< the design's values of the tested joint
  dynamics::Gains gains;             ///< the design's controller (closed-loop logs)
  double control_period = NAN;       ///< [s]
  bool compensate_damping = true;
  double limit_stiffness = 0.0, limit_damping = 0.0;  ///< joint-limit spring-damper
  std::vector<std::string> notes;    ///< which joints are held where
};

/// Builds the setup from the design's robot (model and actuators as the check builds them:
/// dynamics::build_robot; check/design_inputs.hpp builds it from a Design), its dynamics spec
/// and the log (which decides the held angles of the logged other joints). `where` (the design
/// file's name) prefixes messages. Throws InputError for a series-elastic actuator.
BenchSetup make_bench_setup(const dynamics::BuiltRobot& robot, const dynamics::DynamicsSpec& spec,
                            const BenchLog& log, const std::string& where);

/// The simulated run at the log's sample times.
struct BenchRun {
  std::vector<double> q;        ///< (rows) simulated angle of the tested joint [rad]
  std::vector<double> voltage;  ///< (rows) terminal voltage [V] (logged one in open loop)
  std::vector<double> current;  ///< (rows) motor current [A]
  long rhs_evaluations = 0;
};

/// Where the tested joint starts: the estimate above is the default; a fit refines it (the true
/// start lies within an encoder step of the first logged angle).
struct InitialState {
  double q = NAN;  ///< [rad]
  double v = NAN;  ///< [rad/s]
};
InitialState default_initial_state(const BenchLog& log);

/// Simulates the log's test with the tested joint's parameters `p`, from `start` (nullptr: the
/// default above). Throws ComputationError if the state becomes non-finite or the integrator's
/// step collapses.
BenchRun simulate_bench(const BenchSetup& setup, const JointParameters& p, const BenchLog& log,
                        const InitialState* start = nullptr);

}  // namespace blue::identify
