#pragma once
/// What a motion asks of each actuator: the per-joint statistics of a solved motion
/// (motion.hpp; contact inverse dynamics on the design's feet) in the form the motor verdict
/// and the structural checks read. The joint torque demand is the contact inverse dynamics'
/// τ plus the joint's viscous damping β q̇ (as along the clamped trajectories: the motor
/// overcomes the damping too).
#include <string>
#include <vector>

#include "analysis/dynamics/actuator.hpp"
#include "analysis/dynamics/model.hpp"
#include "analysis/dynamics/motion.hpp"

namespace blue::dynamics {

/// Where in a motion a statistic is reached.
struct MotionInstant {
  double time = 0;  ///< [s]
  int phase = 0;    ///< index into the motion's phases
};

/// One joint over one motion.
struct MotionJointDemand {
  double peak_torque = 0;      ///< max |τ + β q̇| [N·m]
  MotionInstant peak_torque_at;
  double rms_torque = 0;       ///< over the samples (uniform in time) [N·m]
  double peak_speed = 0;       ///< max |q̇| [rad/s]
  MotionInstant peak_speed_at;
  double envelope_ratio = 0;   ///< max τ / τ_envelope(q̇) [-]
  MotionInstant envelope_at;
  double peak_current = 0, rms_current = 0;  ///< [A]
  bool at_stop = false;        ///< the motion passes this joint's stop
};

/// One motion's demand, joints in the chain's q order.
struct MotionDemand {
  std::string motion;
  bool feasible = true;
  double max_residual = 0;                  ///< [N·m or N]
  bool holds_still = false;                 ///< a `stand` motion: the posture held (the static hold case)
  std::vector<std::string> phase_contacts;  ///< per phase, as written ("both", "right", ...)
  std::vector<std::string> phase_stance;    ///< per phase: the contact model of its feet ("point",
                                            ///< "flat", "clamped", "point+flat"; "none" in flight)
  std::vector<MotionJointDemand> joint;     ///< (n) chain q order
  bool any_stop = false;
};

/// The demand of `motion` on the chain `model`'s joints (matched by name) with their actuators
/// (act: one per chain joint). Throws ComputationError when a chain joint is not in the motion.
MotionDemand motion_demand(const MotionResult& motion, const MotionSpec& spec, const Model& model,
                           const std::vector<Actuator>& act);

}  // namespace blue::dynamics
