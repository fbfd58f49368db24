#pragma once
/// JSON of motions (SI values, the unit in each key), as `blue dynamics motion --json` prints it:
/// {motion, description, total_mass_kg, gravity_m_s2, feasible, max_residual, base_rule, phases
/// [{contacts, feet, duration_s}], reasons, fell, touchdowns [{t_s, phase, impulse_N_s {FOOT: [x,y,z]},
/// held_joints_impulse_N_s {FOOT: [x,y,z]}, energy_lost_J, feasible}] (dynamic base: the impacts
/// that end flights, motion.hpp), peak_tau_Nm {JOINT}, max_foot_moment_Nm {FOOT},
/// max_foot_force_N {FOOT}, joint_stops [{joint, t_s, q_rad, limit_rad}], samples [{t_s, phase,
/// contacts {FOOT: {active, force_N [x,y,z], moment_Nm [x,y,z]}}, com_m [x,y,z], base {xyz_m,
/// rpy_rad}, q_rad {JOINT}, tau_Nm {JOINT}, residual, feasible}]}, world axes (z up). `phase` is
/// the index into `phases`. rpy: URDF's, R = Rz(yaw) Ry(pitch) Rx(roll). Every number is checked
/// finite (ComputationError otherwise: no NaN is printed).
#include <nlohmann/json.hpp>

#include "analysis/dynamics/motion.hpp"

namespace blue::dynamics {

/// The document of one solved motion.
nlohmann::json to_json(const MotionResult& result);

/// The list of a design's motions: [{name, description, source, phases [{contacts, duration_s}],
/// duration_s}].
nlohmann::json motions_list_json(const std::vector<MotionSpec>& motions);

/// URDF roll, pitch, yaw of a rotation [rad].
Eigen::Vector3d rpy_of(const Eigen::Matrix3d& R);

}  // namespace blue::dynamics
