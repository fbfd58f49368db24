// The demand of a solved motion on each actuator: see motion_demand.hpp.
#include "analysis/dynamics/motion_demand.hpp"

#include <algorithm>
#include <cmath>

#include "core/input_error.hpp"

namespace blue::dynamics {

MotionDemand motion_demand(const MotionResult& r, const MotionSpec& spec, const Model& model,
                           const std::vector<Actuator>& act) {
  const int n = model.nq();
  if (static_cast<int>(act.size()) != n) throw ComputationError("motion demand: one actuator per joint is required");
  MotionDemand d;
  d.motion = r.name;
  d.feasible = r.feasible;
  d.max_residual = r.max_residual;
  d.holds_still = spec.source == MotionSource::stand;
  for (const PhaseSpec& p : r.phases) {
    d.phase_contacts.push_back(p.contacts);
    std::vector<std::string> kinds;
    for (int f : p.feet)
      if (f >= 0 && f < static_cast<int>(r.foot_kinds.size())) {
        const std::string k = to_string(r.foot_kinds[static_cast<std::size_t>(f)]);
        if (std::find(kinds.begin(), kinds.end(), k) == kinds.end()) kinds.push_back(k);
      }
    std::string s;
    for (const std::string& k : kinds) s += (s.empty() ? "" : "+") + k;
    d.phase_stance.push_back(kinds.empty() ? "none" : s);
  }
  // Chain joint j is the motion's coordinate col[j] (velocity index 6 + col[j]: free root).
  std::vector<int> col(static_cast<std::size_t>(n), -1);
  for (int j = 0; j < n; ++j) {
    const auto it = std::find(r.joint_names.begin(), r.joint_names.end(), model.joint_names[static_cast<std::size_t>(j)]);
    if (it == r.joint_names.end())
      throw ComputationError("motion demand: joint '" + model.joint_names[static_cast<std::size_t>(j)] +
                             "' is not in motion '" + r.name + "'");
    col[static_cast<std::size_t>(j)] = static_cast<int>(it - r.joint_names.begin());
  }
  d.joint.resize(static_cast<std::size_t>(n));
  const std::size_t s = r.samples.size();
  for (int j = 0; j < n; ++j) {
    MotionJointDemand& o = d.joint[static_cast<std::size_t>(j)];
    const Actuator& a = act[static_cast<std::size_t>(j)];
    const int c = col[static_cast<std::size_t>(j)];
    const double beta = model.damping.size() == n ? model.damping[j] : 0.0;
    double ss = 0;
    for (const MotionSample& m : r.samples) {
      const double w = m.v[6 + c];
      const double tau = m.contact.tau[c] + beta * w;
      const MotionInstant at{m.t, m.phase};
      if (std::abs(tau) > o.peak_torque) o.peak_torque = std::abs(tau), o.peak_torque_at = at;
      if (std::abs(w) > o.peak_speed) o.peak_speed = std::abs(w), o.peak_speed_at = at;
      const double e = envelope_ratio(a, w, tau);
      if (e > o.envelope_ratio || !std::isfinite(e)) o.envelope_ratio = e, o.envelope_at = at;
      ss += tau * tau;
    }
    o.rms_torque = s ? std::sqrt(ss / static_cast<double>(s)) : 0.0;
    o.peak_current = current_for_torque(a, o.peak_torque);
    o.rms_current = current_for_torque(a, o.rms_torque);
    for (const JointStopHit& h : r.stops)
      if (h.joint == c) o.at_stop = true;
    d.any_stop = d.any_stop || o.at_stop;
  }
  return d;
}

}  // namespace blue::dynamics
