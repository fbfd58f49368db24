#include "analysis/dynamics/motion_json.hpp"

#include <algorithm>

#include "core/input_error.hpp"

namespace blue::dynamics {

namespace {

using nlohmann::json;

double fin(double v, const char* what) { return ensure_finite(v, "dynamics motion", what); }

json vec3(const Eigen::Vector3d& v, const char* what) { return json::array({fin(v.x(), what), fin(v.y(), what), fin(v.z(), what)}); }

const char* source_name(MotionSource s) {
  switch (s) {
    case MotionSource::stand: return "stand";
    case MotionSource::joints: return "joints";
    case MotionSource::csv: return "csv";
  }
  return "?";
}

}  // namespace

Eigen::Vector3d rpy_of(const Eigen::Matrix3d& R) {
  return Eigen::Vector3d(std::atan2(R(2, 1), R(2, 2)), std::asin(std::clamp(-R(2, 0), -1.0, 1.0)),
                         std::atan2(R(1, 0), R(0, 0)));
}

json to_json(const MotionResult& r) {
  json j;
  j["motion"] = r.name;
  j["description"] = r.description;
  j["total_mass_kg"] = fin(r.total_mass, "total mass");
  j["gravity_m_s2"] = fin(r.gravity, "gravity");
  j["feasible"] = r.feasible;
  j["max_residual"] = fin(r.max_residual, "residual");
  j["base_rule"] = r.base_rule;
  json phases = json::array();
  for (const PhaseSpec& p : r.phases) {
    json feet = json::array();
    for (int f : p.feet) feet.push_back(r.foot_names[f]);
    phases.push_back({{"contacts", p.contacts}, {"feet", feet}, {"duration_s", fin(p.duration, "phase duration")}});
  }
  j["phases"] = phases;
  j["reasons"] = r.reasons;
  j["fell"] = r.fell;
  json touchdowns = json::array();
  for (const Touchdown& td : r.touchdowns) {
    json impulse = json::object(), held = json::object();
    for (std::size_t f = 0; f < r.foot_names.size(); ++f)
      if (td.active[f]) {
        impulse[r.foot_names[f]] = vec3(td.impact.impulse_W[f], "touchdown impulse");
        held[r.foot_names[f]] = vec3(td.held_impulse_W[f], "touchdown impulse");
      }
    touchdowns.push_back({{"t_s", fin(td.t, "touchdown time")},
                          {"phase", td.phase},
                          {"impulse_N_s", impulse},
                          {"held_joints_impulse_N_s", held},
                          {"energy_lost_J", fin(td.impact.energy_before - td.impact.energy_after, "impact energy")},
                          {"feasible", td.impact.feasible}});
  }
  j["touchdowns"] = touchdowns;
  json peak = json::object(), peak_t = json::object(), fm = json::object(), ff = json::object(), kinds = json::object();
  for (std::size_t k = 0; k < r.joint_names.size(); ++k) {
    peak[r.joint_names[k]] = fin(r.peak_tau[static_cast<int>(k)], "peak torque");
    peak_t[r.joint_names[k]] = fin(r.peak_tau_time[k], "peak torque time");
  }
  for (std::size_t f = 0; f < r.foot_names.size(); ++f) {
    fm[r.foot_names[f]] = fin(r.max_foot_moment[f], "foot moment");
    ff[r.foot_names[f]] = fin(r.max_foot_force[f], "foot force");
    kinds[r.foot_names[f]] = to_string(r.foot_kinds[f]);
  }
  j["peak_tau_Nm"] = peak;
  j["peak_tau_time_s"] = peak_t;
  j["max_foot_moment_Nm"] = fm;
  j["max_foot_force_N"] = ff;
  j["contact_models"] = kinds;
  json stops = json::array();
  for (const JointStopHit& s : r.stops)
    stops.push_back({{"joint", r.joint_names[s.joint]}, {"t_s", fin(s.t, "stop time")}, {"q_rad", fin(s.q, "stop angle")},
                     {"limit_rad", fin(s.limit, "stop")}});
  j["joint_stops"] = stops;
  json samples = json::array();
  for (const MotionSample& s : r.samples) {
    json c = json::object();
    for (std::size_t f = 0; f < r.foot_names.size(); ++f)
      c[r.foot_names[f]] = {{"active", static_cast<bool>(s.active[f])},
                            {"force_N", vec3(s.contact.feet[f].force_W, "foot force")},
                            {"moment_Nm", vec3(s.contact.feet[f].moment_W, "foot moment")}};
    json q = json::object(), tau = json::object();
    const int base = static_cast<int>(s.q.size()) - static_cast<int>(r.joint_names.size());
    for (std::size_t k = 0; k < r.joint_names.size(); ++k) {
      q[r.joint_names[k]] = fin(s.q[base + static_cast<int>(k)], "joint angle");
      tau[r.joint_names[k]] = fin(s.contact.tau[static_cast<int>(k)], "joint torque");
    }
    samples.push_back({{"t_s", fin(s.t, "time")},
                       {"phase", s.phase},
                       {"contacts", c},
                       {"com_m", vec3(s.com, "centre of mass")},
                       {"base", {{"xyz_m", vec3(s.X_W_root.translation(), "base position")},
                                 {"rpy_rad", vec3(rpy_of(s.X_W_root.linear()), "base rpy")}}},
                       {"q_rad", q},
                       {"tau_Nm", tau},
                       {"residual", fin(s.contact.residual, "residual")},
                       {"feasible", s.contact.feasible}});
  }
  j["samples"] = samples;
  return j;
}

json motions_list_json(const std::vector<MotionSpec>& motions) {
  json a = json::array();
  for (const MotionSpec& m : motions) {
    json phases = json::array();
    for (const PhaseSpec& p : m.phases) phases.push_back({{"contacts", p.contacts}, {"duration_s", p.duration}});
    a.push_back({{"name", m.name},
                 {"description", m.description},
                 {"source", source_name(m.source)},
                 {"phases", phases},
                 {"duration_s", motion_duration(m)}});
  }
  return a;
}

}  // namespace blue::dynamics
