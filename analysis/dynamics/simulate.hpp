#pragma once
/// Closed-loop and open-loop simulation of the robot with its actuators.
///
/// Plant: the rigid-body Model with the stance foot pinned, viscous damping β, joint limits
/// as stiff one-sided spring-dampers (τ_lim = -k (q - q_max) - b q̇ while beyond a limit,
/// never pulling), and per joint a DC motor (actuator.hpp) driven by an H-bridge that holds
/// the commanded voltage between control ticks (zero-order hold). The bridge saturates at
/// the supply voltage minus its drop; the controller limits its current command to the
/// driver's current limit. Electrical dynamics: quasi-static current i = (V - kφ N q̇) / R
/// (the electrical time constant L/R of the catalogue motors is 0.23 ms, below the control
/// period) or, with `electrical_dynamics`, L di/dt as a state. The L298N has no current
/// regulation: when gravity drives a joint beyond the motor's no-load speed with the bridge
/// fully on, the braking current is limited only by R + r_d and can exceed the commanded
/// limit (the recorded currents show it). With a series spring
/// (k_s > 0) the rotor's reflected inertia N² J_m is a separate state behind the spring.
///
/// Integrator: Boost.Odeint's controlled Dormand-Prince 5(4) (runge_kutta_dopri5 with the
/// standard error control), restarted at every control tick because the input jumps there.
///
/// Controller, one of two (SimOptions::joint_pd): joint PD with feed-forward (below), or
/// (BLUE paper, "Proposed control") feedback linearization
///   τ = D(q) (q̈d - kp e - kd ė) + C(q, q̇) q̇ + G(q) [+ β q̇],   e = q - qd
/// with kp = p1 p2 and kd = p1 + p2 from the closed-loop poles -p1, -p2, i.e.
/// s² + kd s + kp = (s + p1)(s + p2). The paper's poles 8 and 40 rad/s give kp = 320 s⁻²,
/// kd = 48 s⁻¹, and a 2 % settling time 4 / p1 = 0.5 s. The commanded joint torque becomes a
/// current command i = τ / (η N kφ) (clamped to the driver's current limit) and a voltage
/// command V = R i + kφ N q̇ (clamped by the bridge).
#include <Eigen/Core>
#include <cmath>
#include <string>
#include <vector>

#include "analysis/dynamics/actuator.hpp"
#include "analysis/dynamics/model.hpp"
#include "analysis/dynamics/spec.hpp"

namespace blue::dynamics {

/// Controller gains of s² + kd s + kp with poles at -p1, -p2.
struct Gains {
  double kp = NAN;  ///< [1/s²] = p1 p2
  double kd = NAN;  ///< [1/s]  = p1 + p2
  double settling_time = NAN;  ///< 2 % settling time of the dominant pole, 4 / min(p1, p2) [s]
};
/// Throws InputError unless p1, p2 > 0 (finite).
Gains gains_from_poles(double p1, double p2);

/// The reference at one instant (n x 1 each).
struct Reference {
  Eigen::VectorXd q, qd, qdd;  ///< [rad], [rad/s], [rad/s²]
};

/// q_d(t) = standing + Σ offset + amplitude sin(2π t / period + phase), and derivatives.
void evaluate_reference(const TrajectorySpec& traj, const Eigen::VectorXd& standing, double t, Reference& ref);

/// Most control periods one simulation runs (duration / control period): 2 million is 2000 s at
/// BLUE's 1 kHz; every period records a row of ten n-column matrices, so a longer run is
/// refused (InputError naming this limit) before anything is allocated.
inline constexpr long kMaxSimulationTicks = 2000000;

/// Simulation settings.
struct SimOptions {
  double duration = 1.0;           ///< [s]
  double control_period = 1e-3;    ///< [s]; also the sampling period of the recorded series
  bool controlled = true;          ///< false: zero input (motors open, i = 0)
  Gains gains;                     ///< computed torque: used when controlled and joint_pd is false
  /// Joint PD with inverse-dynamics feed-forward instead of computed torque:
  ///   τ = D(q_d) q̈_d + C(q_d, q̇_d) q̇_d + G(q_d) [+ β q̇_d] + kp (q_d - q) + kd (q̇_d - q̇)
  bool joint_pd = false;
  Eigen::VectorXd kp_joint;        ///< (n) [N·m/rad] > 0, joint_pd only
  Eigen::VectorXd kd_joint;        ///< (n) [N·m·s/rad] >= 0, joint_pd only
  bool compensate_damping = true;  ///< add β q̇ to the control law
  bool electrical_dynamics = false;  ///< integrate L di/dt (needs L > 0)
  double limit_stiffness = 0.0;    ///< [N·m/rad]; 0 disables the joint limits
  double limit_damping = 0.0;      ///< [N·m·s/rad]
  double abs_tol = 1e-7, rel_tol = 1e-7;  ///< integrator tolerances (on rad, rad/s, A)
  int record_every = 1;            ///< record one sample every this many ticks
};

/// Recorded series: one row per sample, one column per joint.
struct SimResult {
  Eigen::VectorXd t;                ///< (s) sample times [s]
  Eigen::MatrixXd q, qd;            ///< (s x n) [rad], [rad/s]
  Eigen::MatrixXd q_ref, qd_ref;    ///< (s x n) reference (zeros when not controlled)
  Eigen::MatrixXd tau_demand;       ///< (s x n) controller's joint torque [N·m]
  Eigen::MatrixXd tau_motor;        ///< (s x n) joint torque the motor delivers [N·m]
  Eigen::MatrixXd current;          ///< (s x n) motor current [A]
  Eigen::MatrixXd voltage;          ///< (s x n) motor terminal voltage [V]
  Eigen::MatrixXi saturated;        ///< (s x n) 1 when the current or voltage command is clipped
  Eigen::VectorXd energy;           ///< (s) kinetic + potential energy of the rigid bodies [J]
  long rhs_evaluations = 0;         ///< dynamics evaluations by the integrator
  long steps = 0;                   ///< accepted integrator steps
  long rejected = 0;                ///< rejected integrator steps
};

/// Simulates from (q0, v0). With `options.controlled`, `traj` is the reference (required).
/// Throws InputError on sizes or an inconsistent option (electrical_dynamics with L = 0),
/// ComputationError if the state becomes non-finite.
SimResult simulate(const Model& model, const std::vector<Actuator>& actuators, const TrajectorySpec* traj,
                   const Eigen::VectorXd& standing, const Eigen::VectorXd& q0, const Eigen::VectorXd& v0,
                   const SimOptions& options);

}  // namespace blue::dynamics
