#include "analysis/loads/actuator_loads.hpp"

#include <algorithm>
#include <cstdio>

#include "analysis/dynamics/motors.hpp"
#include "core/input_error.hpp"

namespace blue::loads {

std::size_t ActuatorLoads::governing() const {
  if (cases.empty()) throw ComputationError("actuator loads: no load case");
  for (std::size_t i = 0; i < cases.size(); ++i)
    if (cases[i].is_demand) return i;
  std::size_t g = 0;
  for (std::size_t i = 1; i < cases.size(); ++i)
    if (cases[i].input_torque > cases[g].input_torque) g = i;
  return g;
}

ActuatorLoads actuator_loads_from(const dynamics::MotorVerdict& v) {
  ActuatorLoads out;
  if (v.actuators.empty()) throw ComputationError("actuator loads: the motor verdict has no actuator");
  // 1) The stall case: the weakest-geared joint sets nothing here; every joint shares one
  //    transmission, so the largest stall torque at the belt input governs.
  std::size_t stall_joint = 0;
  double stall_in = -1;
  for (std::size_t j = 0; j < v.actuators.size(); ++j) {
    const dynamics::Actuator& a = v.actuators[j];
    const double at_input = dynamics::stall_joint_torque(a) / (a.belt_reduction * a.belt_efficiency);
    if (at_input > stall_in) {
      stall_in = at_input;
      stall_joint = j;
    }
  }
  const dynamics::Actuator& sa = v.actuators[stall_joint];
  out.belt_reduction = sa.belt_reduction;
  out.belt_efficiency = sa.belt_efficiency;
  out.capability_torque = stall_in;
  out.capability_joint_torque = dynamics::stall_joint_torque(sa);
  out.top_speed = dynamics::no_load_joint_speed(sa) * sa.belt_reduction;
  out.capability_at = [sa](double input_speed) {
    const double n_belt = sa.belt_reduction;
    return std::max(0.0, dynamics::envelope_torque(sa, input_speed / n_belt, +1)) / (n_belt * sa.belt_efficiency);
  };

  // 2) The dynamics peak over every motion (or, without motions, every trajectory) and joint,
  //    limited to the actuator.
  double peak = -1, peak_speed = 0;
  std::string where;
  Check::GoverningLoad gl;
  if (!v.motion_demands.empty()) {
    for (const auto& md : v.motion_demands)
      for (std::size_t j = 0; j < md.joint.size() && j < v.joints.size(); ++j)
        if (md.joint[j].peak_torque > peak) {
          peak = md.joint[j].peak_torque;
          // The speed at the belt input: the joint's peak speed over the motion (conservative).
          peak_speed = md.joint[j].peak_speed;
          where = "motion " + md.motion + " (" + v.joints[j] + ")";
          const auto ph = static_cast<std::size_t>(md.joint[j].peak_torque_at.phase);
          gl.motion = md.motion;
          gl.phase = md.joint[j].peak_torque_at.phase;
          gl.time = md.joint[j].peak_torque_at.time;
          gl.phase_contacts = ph < md.phase_contacts.size() ? md.phase_contacts[ph] : "";
          gl.stance_model = ph < md.phase_stance.size() ? md.phase_stance[ph] : "";
          gl.at_stop = md.joint[j].at_stop;
        }
  } else {
    // (The mirrored runs, the other leg in stance, load the same actuator type.)
    for (const auto* runs : {&v.runs, &v.mirrored_runs})
      for (const auto& run : *runs)
        for (std::size_t j = 0; j < run.joint.size() && j < v.joints.size(); ++j)
          if (run.joint[j].peak_torque > peak) {
            peak = run.joint[j].peak_torque;
            peak_speed = run.joint[j].peak_speed;
            where = "trajectory " + run.name + " (" + v.joints[j] + ")";
            gl.motion = run.name;
            gl.stance_model = "clamped";
          }
  }
  if (peak >= 0) {
    out.demand_joint_torque = peak;
    out.demand_case = "dynamics peak, " + where;
    LoadCase c;
    c.name = out.demand_case;
    c.joint_torque = std::min(peak, out.capability_joint_torque);
    c.input_torque = c.joint_torque / (out.belt_reduction * out.belt_efficiency);
    c.input_speed = peak_speed * out.belt_reduction;
    if (peak > out.capability_joint_torque) {
      char buf[256];
      std::snprintf(buf, sizeof buf,
                    "the %s demands %.4g N*m at the joint, more than the actuator delivers (%.4g N*m at the "
                    "driver's current limit): the transmission sees at most the latter",
                    where.c_str(), peak, out.capability_joint_torque);
      out.notes.push_back(buf);
      c.name += ", limited to the actuator";
    }
    c.is_demand = true;
    gl.demand = peak;
    gl.capacity = out.capability_joint_torque;
    gl.capped = peak > out.capability_joint_torque;
    out.governing_load = gl;
    out.cases.push_back(c);
  }
  LoadCase s;
  s.name = "motor torque at driver current limit";
  s.input_torque = out.capability_torque;
  s.joint_torque = out.capability_joint_torque;
  s.input_speed = 0.0;
  out.cases.push_back(s);
  return out;
}

}  // namespace blue::loads
