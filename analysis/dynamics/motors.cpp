#include "analysis/dynamics/motors.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <optional>
#include <sstream>

#include "analysis/dynamics/dcg.hpp"
#include "analysis/dynamics/rnea.hpp"
#include "core/format.hpp"
#include "core/input_error.hpp"
#include "core/parallel_tasks.hpp"

namespace blue::dynamics {

namespace {

constexpr double kRpm = 60.0 / (2.0 * M_PI);  // rpm per rad/s
constexpr double kDeg = 180.0 / M_PI;


double continuous_joint_torque(const Actuator& a) {
  return a.torque_at_current(std::min(a.motor.continuous_current, a.driver.continuous_current));
}

// Speed on the envelope (bridge fully on, positive direction) at which the actuator still
// delivers `torque` [N·m] (>= 0): ω = ((Vs - V0) - (R + r_d) i) / (kφ N), i = τ / (η N kφ) + I_nl.
double envelope_speed_at(const Actuator& a, double torque) {
  const double i = current_for_torque(a, torque);
  if (i > a.driver.current_limit) return 0.0;
  const double w = (a.driver.supply_voltage - a.driver.drop_offset - (a.motor.resistance + a.driver.drop_resistance) * i) /
                   (a.motor.ke() * a.reduction());
  return std::max(0.0, w);
}

TrajectoryRun run_trajectory(const Model& model, const std::vector<Actuator>& act, const DynamicsSpec& spec,
                             const TrajectorySpec& traj, const Gains& gains, int record_every) {
  const int n = model.nq();
  TrajectoryRun run;
  run.name = traj.name;
  run.description = traj.description;
  // Closed loop, starting on the reference.
  SimOptions opt;
  opt.duration = traj.duration;
  opt.control_period = spec.control.period;
  opt.controlled = true;
  opt.gains = gains;
  opt.joint_pd = spec.control.type == "joint_pd";
  if (opt.joint_pd) opt.kp_joint = spec.control.kp, opt.kd_joint = spec.control.kd;
  opt.compensate_damping = spec.control.compensate_damping;
  opt.limit_stiffness = spec.robot.limit_stiffness;
  opt.limit_damping = spec.robot.limit_damping;
  opt.record_every = record_every;
  opt.abs_tol = 1e-6;
  opt.rel_tol = 1e-6;
  Reference ref;
  evaluate_reference(traj, spec.robot.standing, 0.0, ref);
  run.sim = simulate(model, act, &traj, spec.robot.standing, ref.q, ref.qd, opt);
  // Inverse-dynamics demand along the reference, at the same instants.
  const long s = run.sim.t.size();
  run.t = run.sim.t;
  run.tau_ref.setZero(s, n);
  run.qd_ref.setZero(s, n);
  Data data(model);
  for (long k = 0; k < s; ++k) {
    evaluate_reference(traj, spec.robot.standing, run.t[k], ref);
    const Eigen::VectorXd& tau = rnea(model, data, ref.q, ref.qd, ref.qdd);
    run.tau_ref.row(k) = (tau + model.damping.cwiseProduct(ref.qd)).transpose();
    run.qd_ref.row(k) = ref.qd.transpose();
  }
  // Statistics.
  run.joint.resize(n);
  for (int j = 0; j < n; ++j) {
    JointDemand& d = run.joint[j];
    const Actuator& a = act[j];
    double ss_tau = 0, ss_e = 0;
    long sat = 0;
    for (long k = 0; k < s; ++k) {
      const double tau = run.tau_ref(k, j), w = run.qd_ref(k, j);
      d.peak_torque = std::max(d.peak_torque, std::abs(tau));
      ss_tau += tau * tau;
      d.peak_speed = std::max(d.peak_speed, std::abs(w));
      d.envelope_ratio = std::max(d.envelope_ratio, envelope_ratio(a, w, tau));
      const double e = run.sim.q(k, j) - run.sim.q_ref(k, j);
      d.peak_tracking_error = std::max(d.peak_tracking_error, std::abs(e));
      ss_e += e * e;
      sat += run.sim.saturated(k, j);
    }
    d.rms_torque = std::sqrt(ss_tau / s);
    d.rms_tracking_error = std::sqrt(ss_e / s);
    d.peak_current = current_for_torque(a, d.peak_torque);
    d.rms_current = current_for_torque(a, d.rms_torque);
    d.saturated_fraction = static_cast<double>(sat) / s;
  }
  return run;
}

ZeroInputResult run_zero_input(const Model& model, const std::vector<Actuator>& act, const DynamicsSpec& spec,
                               int record_every) {
  const int n = model.nq();
  ZeroInputResult z;
  SimOptions opt;
  opt.duration = spec.trajectories.zero_input_duration;
  opt.control_period = spec.control.period;
  opt.controlled = false;
  opt.limit_stiffness = spec.robot.limit_stiffness;
  opt.limit_damping = spec.robot.limit_damping;
  opt.record_every = record_every;
  opt.abs_tol = 1e-7;
  opt.rel_tol = 1e-7;
  z.sim = simulate(model, act, nullptr, spec.robot.standing, spec.robot.standing, Eigen::VectorXd::Zero(n), opt);
  const long last = z.sim.t.size() - 1;
  z.final_q = z.sim.q.row(last).transpose();
  z.final_qd = z.sim.qd.row(last).transpose();
  z.settled = z.final_qd.cwiseAbs().maxCoeff() < 1.0 / kDeg;
  z.at_limit.assign(n, 0);
  for (int j = 0; j < n; ++j) {
    if (z.final_q[j] >= model.limit[j].upper - 1e-3) z.at_limit[j] = 1;
    if (z.final_q[j] <= model.limit[j].lower + 1e-3) z.at_limit[j] = -1;
  }
  // Interpretation, and the published final angles when the design gives them.
  auto where = [&](int j) {
    std::string s = model.joint_names[j] + " ends at " + format_g(z.final_q[j] * kDeg, 3) + " deg";
    if (z.at_limit[j] > 0) s += " (on its upper limit " + format_g(model.limit[j].upper * kDeg, 3) + " deg)";
    if (z.at_limit[j] < 0) s += " (on its lower limit " + format_g(model.limit[j].lower * kDeg, 3) + " deg)";
    return s;
  };
  std::string all = "zero input from standing, " + format_g(opt.duration, 3) + " s: ";
  for (int j = 0; j < n; ++j) all += (j ? "; " : "") + where(j);
  all += z.settled ? " (settled: every |q̇| < 1 deg/s)" : " (still moving at the end)";
  z.notes.push_back(all);
  z.notes.push_back("with the base body pinned, zero motor current and no ground contact, the robot above the "
                    "first joint is a damped pendulum that can only come to rest on a joint limit or hanging below "
                    "it: where a joint rests follows the joint limits");
  z.paper_final = spec.trajectories.zero_input_paper;
  if (!z.paper_final.empty()) {
    std::string s = "published final angles (trajectories.zero_input.paper) vs the model:";
    for (const auto& [j, angle] : z.paper_final)
      s += " " + model.joint_names[j] + " " + format_g(angle * kDeg, 3) + " deg vs " + format_g(z.final_q[j] * kDeg, 3) + " deg;";
    s += " the model has no ground contact, so a publication's 'fell to the ground' is a contact its equations "
         "do not contain";
    z.notes.push_back(s);
  }
  return z;
}

Quantity q_(std::string name, double value, std::string unit) { return Quantity{std::move(name), value, std::move(unit)}; }

// The mirror joint of each joint and the sign that maps one's angle to the other's, as the design
// states them (`mirror:` pairs [right, left, sign]); none when the design states no map or
// switches it off (said in the notes). No names or joint limits are guessed from.
void find_mirror_pairs(const DynamicsSpec& spec, std::vector<int>& counterpart, std::vector<double>& sign,
                       std::vector<std::string>& notes) {
  const int n = static_cast<int>(spec.robot.joints.size());
  counterpart.assign(n, -1);
  sign.assign(n, 1.0);
  if (!spec.mirror.enabled || spec.mirror.pairs.empty()) {
    notes.push_back(std::string("stance: the design ") +
                    (spec.mirror.pairs.empty() ? "states no mirror map (mirror: pairs)" : "switches the mirror map off") +
                    ", so each joint is checked only in its own role with " + spec.robot.base_body + " fixed");
    return;
  }
  for (const MirrorSpec::Pair& p : spec.mirror.pairs) {
    counterpart[p.right] = p.left;
    counterpart[p.left] = p.right;
    sign[p.right] = sign[p.left] = p.sign;
  }
}

// The design's trajectories and standing posture with every pair's roles exchanged.
DynamicsSpec mirrored_spec(const DynamicsSpec& spec, const std::vector<int>& counterpart, const std::vector<double>& sign) {
  DynamicsSpec m = spec;
  const int n = static_cast<int>(counterpart.size());
  for (int j = 0; j < n; ++j)
    if (counterpart[j] >= 0) m.robot.standing[counterpart[j]] = sign[j] * spec.robot.standing[j];
  for (TrajectorySpec& t : m.trajectories.tracking) {
    t.name += " (mirrored: other leg in stance)";
    for (JointMotion& mo : t.motions) {
      const int j = mo.joint;
      if (j < 0 || j >= n || counterpart[j] < 0) continue;
      mo.offset *= sign[j];
      mo.amplitude *= sign[j];
      mo.joint = counterpart[j];
    }
  }
  return m;
}

}  // namespace

ReferenceRuns simulate_reference_runs(const Model& model, const std::vector<Actuator>& act, const DynamicsSpec& spec,
                                      const VerdictOptions& options) {
  // The gains and the mirrored spec as motor_verdict takes them.
  Gains gains = MotorVerdict{}.gains;
  if (spec.control.type == "computed_torque") gains = gains_from_poles(spec.control.pole_dominant, spec.control.pole_fast);
  std::optional<DynamicsSpec> mspec;
  if (options.both_stances) {
    std::vector<int> counterpart;
    std::vector<double> sign;
    std::vector<std::string> notes;
    find_mirror_pairs(spec, counterpart, sign, notes);
    if (std::any_of(counterpart.begin(), counterpart.end(), [](int k) { return k >= 0; }))
      mspec = mirrored_spec(spec, counterpart, sign);
  }
  ReferenceRuns r;
  std::vector<std::function<void()>> tasks;
  if (options.run_zero_input)
    tasks.emplace_back([&] {
      r.zero_input = run_zero_input(model, act, spec, options.record_every);
      r.zero_run = true;
    });
  r.runs.resize(spec.trajectories.tracking.size());
  for (std::size_t i = 0; i < r.runs.size(); ++i)
    tasks.emplace_back([&, i] {
      r.runs[i] = run_trajectory(model, act, spec, spec.trajectories.tracking[i], gains, options.record_every);
    });
  if (mspec) {
    r.mirrored_runs.resize(mspec->trajectories.tracking.size());
    for (std::size_t i = 0; i < r.mirrored_runs.size(); ++i)
      tasks.emplace_back([&, i] {
        r.mirrored_runs[i] = run_trajectory(model, act, *mspec, mspec->trajectories.tracking[i], gains, options.record_every);
      });
  }
  run_tasks(tasks);
  return r;
}

MotorVerdict motor_verdict(const Model& model, const std::vector<Actuator>& act, const DynamicsSpec& spec,
                           const design::Requirements& req, const VerdictOptions& options) {
  const int n = model.nq();
  if (static_cast<int>(act.size()) != n) throw InputError("motor verdict: one actuator per joint is required");
  if (spec.trajectories.tracking.empty()) throw InputError("trajectories.tracking: the motor verdict needs at least one trajectory");
  MotorVerdict v;
  v.joints = model.joint_names;
  v.actuators = act;
  v.pole_dominant = spec.control.pole_dominant;
  v.pole_fast = spec.control.pole_fast;
  v.controller = spec.control.type;
  if (spec.control.type == "computed_torque") v.gains = gains_from_poles(spec.control.pole_dominant, spec.control.pole_fast);
  v.kp_joint = spec.control.kp;
  for (const auto& n : spec.control.notes) v.notes.push_back(n);
  v.kd_joint = spec.control.kd;
  v.motor_name = spec.motor.rating.name;
  v.motor_description = spec.motor.rating.description;
  v.motor_source = spec.motor.rating.source;
  v.driver_source = spec.driver.source;
  v.belt_reduction = act[0].belt_reduction;
  v.standing = spec.robot.standing;
  for (const auto& a : spec.motor.rating.assumptions) v.notes.push_back("motor: " + a);
  // Torque-speed envelopes at the supply voltage, through the reduction.
  for (int j = 0; j < n; ++j) {
    EnvelopeCurve c;
    const double w0 = no_load_joint_speed(act[j]);
    for (int k = 0; k <= 80; ++k) {
      const double w = -1.1 * w0 + 2.2 * w0 * k / 80.0;
      c.speed.push_back(w);
      c.torque_max.push_back(envelope_torque(act[j], w, +1));
      c.torque_min.push_back(envelope_torque(act[j], w, -1));
    }
    v.envelope.push_back(c);
  }
  // Static hold in the standing posture.
  {
    Data data(model);
    gravity_torques(model, data, spec.robot.standing);
    v.static_hold = data.G;
  }
  // The simulations (the zero-input run, each tracking run and its mirror image) are independent
  // (each has its own Data and reads only the const model and specs): they run as tasks on the
  // machine's threads, each writing its own slot, with the same results as in order.
  const bool on_motions = options.motions && !options.motions->empty();
  const bool simulate = options.simulate_references || !on_motions || options.stance_clamped;
  if (!simulate)
    v.notes.push_back("checks-only run: the reference trajectories were not simulated (every check here rests on the "
                      "design's motions on its own feet)");
  std::optional<DynamicsSpec> mspec;
  if (options.both_stances) {
    find_mirror_pairs(spec, v.counterpart, v.mirror_sign, v.notes);
    if (std::any_of(v.counterpart.begin(), v.counterpart.end(), [](int k) { return k >= 0; })) {
      mspec = mirrored_spec(spec, v.counterpart, v.mirror_sign);
      v.notes.push_back("stance: the model fixes " + spec.robot.base_body + "; every left/right joint is also checked "
                        "with the other leg in stance, as the mirror image (each trajectory run with the pairs' motions "
                        "exchanged), and takes the worse of the two; exact for a mirror-symmetric robot");
    }
  }
  if (simulate) {
    ReferenceRuns r = options.take_references ? std::move(*options.take_references)
                      : options.references    ? *options.references
                                              : simulate_reference_runs(model, act, spec, options);
    v.runs = std::move(r.runs);
    v.mirrored_runs = std::move(r.mirrored_runs);
    if (r.zero_run) v.zero_input = std::move(r.zero_input);
  }
  if (v.counterpart.empty()) v.counterpart.assign(n, -1), v.mirror_sign.assign(n, 1.0);
  // The robot as it stands: the demands from the design's motions on its own feet.
  if (on_motions) {
    v.motion_demands = *options.motions;
    std::string names;
    for (const MotionDemand& md : v.motion_demands) names += (names.empty() ? "" : ", ") + md.motion;
    v.notes.push_back("demands: the torque, speed, current and hold checks take the design's motions (" + names +
                      ") on the robot's own feet (floating base, contact inverse dynamics); the reference "
                      "trajectories run on the fixed-base model (" + spec.robot.base_body +
                      " bolted to the world) and give only its figures" +
                      std::string(options.stance_clamped ? " and the tracking checks (the stance foot is clamped)"
                                                         : ": a point or flat foot cannot carry the moment that clamp "
                                                           "supplies, so no verdict rests on them (the tracking checks "
                                                           "need a closed loop on the floating base, which the toolkit "
                                                           "does not simulate)"));
    for (const MotionDemand& md : v.motion_demands)
      if (!md.feasible)
        v.notes.push_back("motion " + md.motion + " is not consistent with its contacts (largest residual " +
                          format_g(md.max_residual, 4) + " N*m or N): its torques are the contact solution's least-squares "
                          "answer, and every check it governs says so");
  }
  const bool tracking_checks = !on_motions || options.stance_clamped;

  // Checks, joint by joint.
  for (int j = 0; j < n; ++j) {
    const Actuator& a = act[j];
    const std::string id = "motor." + model.joint_names[j] + ".";
    const std::string who = model.joint_names[j];
    // Worst over trajectories, remembering which one governs.
    // With the other leg in stance, joint j does what its counterpart does in the mirrored runs.
    const int m = v.counterpart[j];
    auto worst = [&](auto get) {
      double best = -1;
      std::string name;
      for (const auto& r : v.runs) {
        const double x = get(r.joint[j]);
        if (x > best) best = x, name = r.name;
      }
      if (m >= 0)
        for (const auto& r : v.mirrored_runs) {
          const double x = get(r.joint[m]);
          if (x > best) best = x, name = r.name;
        }
      return std::make_pair(best, name);
    };
    // Over the motions instead (on_motions): the value, and where it governs.
    struct Governing {
      double value = -1;
      std::string name;
      const MotionDemand* motion = nullptr;
      MotionInstant at;
    };
    auto worst_motion = [&](auto get) {
      Governing g;
      for (const MotionDemand& md : v.motion_demands) {
        const auto [x, at] = get(md.joint[static_cast<std::size_t>(j)]);
        if (x > g.value || !std::isfinite(x)) {
          g = {x, "motion " + md.motion, &md, at};
          if (!std::isfinite(x)) break;
        }
      }
      return g;
    };
    auto from_runs = [](const std::pair<double, std::string>& p) { return Governing{p.first, p.second, nullptr, {}}; };
    const Governing g_peak = on_motions ? worst_motion([](const MotionJointDemand& d) { return std::make_pair(d.peak_torque, d.peak_torque_at); })
                                        : from_runs(worst([](const JointDemand& d) { return d.peak_torque; }));
    const Governing g_rms = on_motions ? worst_motion([](const MotionJointDemand& d) { return std::make_pair(d.rms_torque, MotionInstant{}); })
                                       : from_runs(worst([](const JointDemand& d) { return d.rms_torque; }));
    const Governing g_speed = on_motions ? worst_motion([](const MotionJointDemand& d) { return std::make_pair(d.peak_speed, d.peak_speed_at); })
                                         : from_runs(worst([](const JointDemand& d) { return d.peak_speed; }));
    const Governing g_env = on_motions ? worst_motion([](const MotionJointDemand& d) { return std::make_pair(d.envelope_ratio, d.envelope_at); })
                                       : from_runs(worst([](const JointDemand& d) { return d.envelope_ratio; }));
    const double peak_tau = g_peak.value, rms_tau = g_rms.value, peak_w = g_speed.value, env = g_env.value;
    const auto [err, err_run] = worst([](const JointDemand& d) { return d.peak_tracking_error; });
    const auto [satf, satf_run] = worst([](const JointDemand& d) { return d.saturated_fraction; });
    const double Kt = a.torque_per_amp();
    const double stall = stall_joint_torque(a);
    const double cont = continuous_joint_torque(a);
    const double w_nl = no_load_joint_speed(a);
    std::vector<Quantity> motor_inputs = {
        q_("η", a.efficiency(), ""), q_("N", a.reduction(), ""), q_("kφ", a.motor.torque_constant, "N*m/A"),
        q_("R", a.motor.resistance, "ohm"), q_("Vs", a.driver.supply_voltage, "V"), q_("V0", a.driver.drop_offset, "V"),
        q_("r_d", a.driver.drop_resistance, "ohm"), q_("I_lim", a.driver.current_limit, "A"),
        q_("I_nl", a.motor.no_load_current, "A")};
    if (std::isfinite(a.motor.back_emf_constant)) motor_inputs.push_back(q_("ke", a.motor.ke(), "V*s/rad"));

    // Root causes: peak torque, envelope and peak current restate one torque limit; RMS torque
    // and RMS current one continuous limit (reports show each once, with its equivalents).
    const std::string torque_cause = who + ": peak torque demand " + format_g(peak_tau, 4) +
                                     " N*m against the actuator's torque limit (stall torque through the reduction " +
                                     format_g(stall, 4) + " N*m, driver peak current " + format_g(a.driver.peak_current, 4) + " A)";
    const std::string torque_action = "raise the actuator's torque (reduction, motor, driver current) or lower the demand";
    const std::string cont_cause = who + ": RMS torque demand " + format_g(rms_tau, 4) + " N*m against the continuous torque " +
                                   format_g(cont, 4) + " N*m (motor and driver continuous current)";
    const std::string cont_action = "raise the continuous torque (reduction, motor, driver) or lower the duty";
    auto set_cause = [](Check& ch, const std::string& cid, const std::string& why, const std::string& what_to_do) {
      ch.cause_id = cid;
      ch.cause = why;
      ch.action = what_to_do;
    };
    // The load each torque check rests on: where its demand is reached, on which feet.
    auto load_of = [&](Check& ch, const Governing& g, double demand) {
      Check::GoverningLoad gl;
      gl.demand = demand;
      gl.capacity = stall;
      gl.capped = demand > stall;
      gl.motion = g.motion ? g.motion->motion : g.name;
      if (g.motion) {
        const auto ph = static_cast<std::size_t>(g.at.phase);
        gl.phase = g.at.phase;
        gl.time = g.at.time;
        gl.phase_contacts = ph < g.motion->phase_contacts.size() ? g.motion->phase_contacts[ph] : "";
        gl.stance_model = ph < g.motion->phase_stance.size() ? g.motion->phase_stance[ph] : "";
        gl.at_stop = g.motion->joint[static_cast<std::size_t>(j)].at_stop;
        ch.load_case = gl.motion + ", phase " + std::to_string(gl.phase) + " (" + gl.phase_contacts + "), t = " +
                       format_g(gl.time, 4) + " s";
        if (!g.motion->feasible)
          ch.notes.push_back("the governing motion " + g.motion->motion + " is not consistent with its contacts "
                             "(residual " + format_g(g.motion->max_residual, 4) + "): the demand is its least-squares answer");
        if (gl.at_stop) ch.notes.push_back("the governing motion " + g.motion->motion + " passes " + who +
                                           "'s joint stop: the verdict rests on a motion beyond the joint's range");
      } else {
        gl.stance_model = "clamped";
        ch.load_case = g.name.empty() ? std::string() : "trajectory " + g.name;
      }
      ch.governing_load = gl;
    };
    auto governing_note = [&](Check& ch, const Governing& g, const char* what) {
      ch.notes.push_back(std::string(what) + (g.motion ? g.name : "trajectory: " + g.name));
    };
    Check c = make_check(id + "peak_torque", who + ": peak joint torque vs stall torque through the reduction", peak_tau,
                         stall, "N*m", Sense::at_most, 0.1);
    c.basis = std::string("inverse dynamics (RNEA + β q̇) along the reference; ") +
              (a.motor.type == "bldc" ? "brushless motor (q-axis DC equivalent) at the bus voltage"
                                      : "DC motor at the supply voltage") +
              " through N = N_gear N_belt";
    c.equation = "max|τ| <= η N kφ (min(I_lim, (Vs - V0) / (R + r_d)) - I_nl)";
    c.inputs = motor_inputs;
    governing_note(c, g_peak, "governing ");
    load_of(c, g_peak, peak_tau);
    set_cause(c, id + "torque_limit", torque_cause, torque_action);
    v.checks.push_back(c);

    c = make_check(id + "rms_torque", who + ": RMS joint torque vs continuous torque", rms_tau, cont, "N*m",
                   Sense::at_most, 0.1);
    c.basis = a.motor.thermal ? "thermal: RMS current within the motor's continuous current (" +
                                    a.motor.continuous_current_model() + ") and the " + a.driver.name + " continuous rating"
                              : std::string("thermal: RMS current within the motor's continuous rating and the driver's DC rating");
    c.equation = "RMS τ <= η N kφ (min(I_cont,motor, I_DC,driver) - I_nl)";
    c.inputs = {q_("η N kφ", Kt, "N*m/A"), q_("I_cont,motor", a.motor.continuous_current, "A"),
                q_("I_DC,driver", a.driver.continuous_current, "A"), q_("I_nl", a.motor.no_load_current, "A")};
    governing_note(c, g_rms, "governing ");
    load_of(c, g_rms, rms_tau);
    set_cause(c, id + "continuous_torque", cont_cause, cont_action);
    v.checks.push_back(c);

    c = make_check(id + "peak_speed", who + ": peak joint speed vs no-load speed at the supply", peak_w * kRpm,
                   w_nl * kRpm, "rpm", Sense::at_most, 0.1);
    c.basis = a.driver.type == "foc" ? "back-EMF limit of the motor at the FOC inverter's voltage limit (SVPWM: line-to-line "
                                       "amplitude up to the bus voltage) through the reduction"
                                     : "back-EMF limit of the DC motor through the reduction";
    if (std::isfinite(a.motor.back_emf_constant)) {  // stated apart from the torque constant (bldc)
      c.equation = "max|q̇d| <= (Vs - V0) / (ke N)";
      c.inputs = {q_("Vs - V0", a.driver.supply_voltage - a.driver.drop_offset, "V"), q_("ke", a.motor.ke(), "V*s/rad"),
                  q_("N", a.reduction(), "")};
    } else {
      c.equation = "max|q̇d| <= (Vs - V0 - (R + r_d) I_nl) / (kφ N)";
      c.inputs = {q_("Vs - V0", a.driver.supply_voltage - a.driver.drop_offset, "V"),
                  q_("kφ", a.motor.torque_constant, "N*m/A"), q_("N", a.reduction(), ""),
                  q_("(R + r_d) I_nl", (a.motor.resistance + a.driver.drop_resistance) * a.motor.no_load_current, "V")};
    }
    governing_note(c, g_speed, "governing ");
    load_of(c, g_speed, peak_tau);
    v.checks.push_back(c);

    c = make_check(id + "envelope", who + ": operating points inside the torque-speed envelope",
                   std::isfinite(env) ? env : 1e6, 1.0, "", Sense::at_most, 0.1);
    c.basis = std::string("steady-state ") + (a.motor.type == "bldc" ? "brushless motor (q-axis DC equivalent)" : "DC motor") +
              " line at the supply voltage minus the " + a.driver.name + " drop, clipped at the current limit";
    c.equation = "max over t of τ(t) / τ_envelope(q̇(t)) <= 1";
    c.inputs = motor_inputs;
    governing_note(c, g_env, "governing ");
    load_of(c, g_env, peak_tau);
    if (!std::isfinite(env)) c.notes.push_back("a demanded torque lies beyond the no-load speed (envelope gives none)");
    set_cause(c, id + "torque_limit", torque_cause, torque_action);
    v.checks.push_back(c);

    const double peak_i = current_for_torque(a, peak_tau), rms_i = current_for_torque(a, rms_tau);
    c = make_check(id + "peak_current", who + ": peak motor current vs " + a.driver.name + " peak current", peak_i,
                   a.driver.peak_current, "A", Sense::at_most, 0.1);
    c.basis = a.driver.source;
    c.equation = "max|i| = max|τ| / (η N kφ) + I_nl <= I_peak,driver";
    c.inputs = {q_("max|τ|", peak_tau, "N*m"), q_("η N kφ", Kt, "N*m/A"), q_("I_nl", a.motor.no_load_current, "A")};
    set_cause(c, id + "torque_limit", torque_cause, torque_action);
    load_of(c, g_peak, peak_tau);
    v.checks.push_back(c);

    const double i_cont = std::min(a.motor.continuous_current, a.driver.continuous_current);
    c = make_check(id + "rms_current", who + ": RMS motor current vs continuous rating", rms_i, i_cont, "A",
                   Sense::at_most, 0.1);
    c.basis = "motor: " + v.motor_source +
              (a.motor.thermal ? " (continuous current: " + a.motor.continuous_current_model() + ")" : std::string()) +
              "; driver: " + (a.driver.name == "L298N" ? std::string("L298 DC rating") : a.driver.name + " continuous rating");
    c.equation = "i(RMS τ) = RMS τ / (η N kφ) + I_nl <= min(I_cont,motor, I_DC,driver)";
    c.inputs = {q_("RMS τ", rms_tau, "N*m"), q_("η N kφ", Kt, "N*m/A"), q_("I_nl", a.motor.no_load_current, "A")};
    set_cause(c, id + "continuous_torque", cont_cause, cont_action);
    load_of(c, g_rms, rms_tau);
    v.checks.push_back(c);

    if (on_motions) {
      // The static hold: the largest torque of the motions that hold the posture still.
      Governing hold;
      for (const MotionDemand& md : v.motion_demands)
        if (md.holds_still && md.joint[static_cast<std::size_t>(j)].peak_torque > hold.value)
          hold = {md.joint[static_cast<std::size_t>(j)].peak_torque, "motion " + md.motion, &md,
                  md.joint[static_cast<std::size_t>(j)].peak_torque_at};
      if (hold.motion) {
        c = make_check(id + "static_hold", who + ": torque holding the posture vs continuous torque", hold.value, cont,
                       "N*m", Sense::at_most, 0.1);
        c.notes.push_back("governing stance: " + hold.name + " (" +
                          hold.motion->phase_contacts[static_cast<std::size_t>(hold.at.phase)] + ")");
        c.basis = "contact inverse dynamics of the floating-base robot on its own feet, the posture held indefinitely";
        c.equation = "max |τ_j| holding still <= η N kφ (min(I_cont,motor, I_DC,driver) - I_nl)";
        c.inputs = {q_("q_standing", spec.robot.standing[j] * kDeg, "deg")};
        load_of(c, hold, hold.value);
        v.checks.push_back(c);
      }
    } else {
      // Standing on the other leg: the counterpart's gravity torque in the mirrored posture.
      double hold = std::abs(v.static_hold[j]);
      std::string hold_stance = "standing on " + spec.robot.base_body;
      if (m >= 0 && mspec) {
        Data data(model);
        gravity_torques(model, data, mspec->robot.standing);
        if (std::abs(data.G[m]) > hold) hold = std::abs(data.G[m]), hold_stance = "standing on the other leg (mirror image)";
      }
      c = make_check(id + "static_hold", who + ": gravity torque standing vs continuous torque", hold,
                     cont, "N*m", Sense::at_most, 0.1);
      c.notes.push_back("governing stance: " + hold_stance);
      c.basis = "G(q) of the Euler-Lagrange model in the design's standing posture, held indefinitely";
      c.equation = "|G_j(q_standing)| <= η N kφ (min(I_cont,motor, I_DC,driver) - I_nl)";
      c.inputs = {q_("q_standing", spec.robot.standing[j] * kDeg, "deg")};
      load_of(c, Governing{hold, hold_stance, nullptr, {}}, hold);
      c.load_case = hold_stance;
      v.checks.push_back(c);
    }
    if (tracking_checks) {
      c = make_check(id + "tracking_error", who + ": closed-loop tracking error with voltage/current limits", err * kDeg,
                     spec.control.tracking_tolerance * kDeg, "deg", Sense::at_most, 0.0);
      c.equation = "max|q - qd| <= tolerance";
      if (spec.control.type == "joint_pd") {
        c.basis = "joint PD with inverse-dynamics feed-forward along the reference; motor saturation applied";
        c.inputs = {q_("kp", spec.control.kp[j], "N*m/rad"), q_("kd", spec.control.kd[j], "N*m*s/rad"),
                    q_("saturated share", satf, "")};
      } else {
        c.basis = "feedback linearization (computed torque), kp, kd from the control poles; motor saturation applied";
        c.inputs = {q_("kp", v.gains.kp, "1/s^2"), q_("kd", v.gains.kd, "1/s"), q_("saturated share", satf, "")};
      }
      c.notes.push_back("governing trajectory: " + err_run);
      load_of(c, Governing{err, err_run, nullptr, {}}, peak_tau);
      if (satf > 0) c.notes.push_back("commands clipped during " + format_g(100 * satf, 3) + " % of " + satf_run);
      v.checks.push_back(c);
    }
    const double w_rms = envelope_speed_at(a, rms_tau);
    c = make_check(id + "min_output_speed", who + ": output speed at the RMS load vs the required output speed",
                   w_rms * kRpm, req.min_output_speed * kRpm, "rpm", Sense::at_least, 0.0);
    c.basis = "requirements.min_output_speed at each actuator output; speed on the envelope at the joint's RMS torque";
    c.equation = "ω = ((Vs - V0) - (R + r_d) (τ_rms / (η N kφ) + I_nl)) / (kφ N) >= ω_req";
    c.inputs = {q_("τ_rms", rms_tau, "N*m"), q_("no-load speed", w_nl * kRpm, "rpm")};
    c.limit_source = SourceRef{"", "requirements.min_output_speed", 0, "", 0};
    load_of(c, g_rms, rms_tau);
    // Below the requirement even unloaded: every joint on this actuator fails for one reason.
    if (w_nl < req.min_output_speed)
      set_cause(c, "motor.no_load_speed", "no-load output speed " + format_g(w_nl * kRpm, 4) + " rpm is below the required " +
                                              format_g(req.min_output_speed * kRpm, 4) + " rpm, whatever the load",
                "raise the no-load output speed: higher supply voltage, lower reduction or a faster motor");
    v.checks.push_back(c);
  }
  return v;
}

BuiltRobot build_robot(const DynamicsSpec& spec, double belt_reduction, std::string belt_reduction_source,
                       const std::vector<NamedInertial>* inertials) {
  BuiltRobot b;
  b.belt_reduction = belt_reduction;
  b.belt_reduction_source = std::move(belt_reduction_source);
  b.actuators = build_actuators(spec, b.belt_reduction);
  b.model = build_model(spec, b.actuators, inertials);
  return b;
}

MotorVerdict run_motor_verdict(const BuiltRobot& b, const DynamicsSpec& spec, const design::Requirements& requirements,
                               bool extracted_inertials, const VerdictOptions& options) {
  MotorVerdict v = motor_verdict(b.model, b.actuators, spec, requirements, options);
  v.belt_reduction_source = b.belt_reduction_source;
  v.inertia_source = extracted_inertials ? "mass-properties extractor" : "design robot.bodies (fallback values)";
  v.notes.push_back("belt reduction " + format_number(b.belt_reduction) + " from " + b.belt_reduction_source);
  v.notes.push_back("body inertials from " + v.inertia_source);
  // (When the reduction is the fallback's own, the two agree and nothing is said.)
  if (!spec.motor.belt_stages.empty()) {
    const double fb = fallback_belt_reduction(spec.motor);
    if (std::abs(fb - b.belt_reduction) > 1e-9 * b.belt_reduction)
      v.notes.push_back("motor.belt_stages gives a reduction of " + format_number(fb) +
                        ", which differs from the transmission section's; the transmission section is used");
  }
  if (spec.control.type == "joint_pd")
    v.notes.push_back("joint PD control with inverse-dynamics feed-forward along the reference (plus β q̇d with "
                      "compensate_damping), and the rotor's reflected inertia N² J_m in D");
  else
    v.notes.push_back("computed-torque control plus β q̇ (compensate_damping), and the rotor's reflected inertia "
                      "N² J_m in D");
  for (const Actuator& a : b.actuators) {
    if (a.motor.type != "bldc") continue;
    // The d-axis voltage ω_e L i_q neglected by the DC-equivalent model, at the no-load speed and peak current.
    const double w_m = no_load_joint_speed(a) * a.reduction();
    const double x = a.motor.pole_pairs * w_m * (a.motor.inductance / std::sqrt(3.0)) * a.driver.current_limit;
    v.notes.push_back("brushless motor " + a.motor.name + ": modelled as its q-axis DC equivalent (V_bus >= √3 R_ph i_q + "
                      "ke ω, τ = kt i_q, i_d = 0); the neglected d-axis voltage p ω L_ph i_q at no-load speed and the "
                      "peak current is " + format_g(x, 3) + " V against a phase voltage limit of " +
                      format_g((a.driver.supply_voltage - a.driver.drop_offset) / std::sqrt(3.0), 3) + " V");
    break;
  }
  v.notes.push_back("the model pins the base body (" + spec.robot.base_body + ") only: in every trajectory the "
                    "far end of the chain carries no ground reaction, so the joints near the base lift the whole "
                    "robot (single support, a worst case for motions a real robot would do in double support)");
  if (!v.actuators.empty()) {
    const Actuator& a = v.actuators[0];
    v.notes.push_back("required output speed " + format_g(requirements.min_output_speed * kRpm, 4) + " rpm: with the belt reduction " +
                      format_g(b.belt_reduction, 4) + " it needs " + format_g(requirements.min_output_speed * kRpm * b.belt_reduction, 4) +
                      " rpm at the gear motor; this motor's no-load joint speed at the supply is " +
                      format_g(no_load_joint_speed(a) * kRpm, 4) + " rpm");
  }
  return v;
}

std::vector<NamedInertial> inertials_from(const mass::MassResult& m, const DynamicsSpec& spec) {
  std::vector<NamedInertial> out;
  const auto& joints = spec.robot.joints;
  if (spec.robot.tree_form) {
    // A joint tree: the mass stage's bodies are URDF links (parts posed in each link's URDF frame),
    // combined per chain body in its link frame.
    std::vector<NamedInertial> by_link;
    for (const mass::BodyResult& b : m.bodies) {
      NamedInertial ni;
      ni.body = b.name;
      ni.inertial.mass = b.mp.mass;
      ni.inertial.p_LLcm_L = b.mp.com;
      ni.inertial.I_LLcm_L = b.mp.inertia_com;
      by_link.push_back(ni);
    }
    const std::vector<Inertial> c = combine_link_inertials(spec.robot, by_link, "bodies.links");
    for (std::size_t i = 0; i < joints.size(); ++i) {
      if (!(c[i + 1].mass > 0))
        throw InputError("bodies: no mass on chain body " + joints[i].body + " (moved by joint " + joints[i].name +
                         "): the bodies: section needs a body for it or for a link merged into it");
      out.push_back(NamedInertial{joints[i].body, c[i + 1]});
    }
    return out;
  }
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const mass::BodyResult* b = m.find(joints[i].body);
    if (!b)
      throw InputError("bodies: no body '" + joints[i].body + "' (moved by joint " + joints[i].name +
                       "); the dynamics model needs one per joint");
    if (b->frame != static_cast<int>(i) + 1)
      throw InputError("bodies: body " + b->name + " is in frame " + std::to_string(b->frame) + ", but joint " +
                       joints[i].name + " (q[" + std::to_string(i) + "]) moves it, so its link frame is " +
                       std::to_string(i + 1) + " (joint order mismatch)");
    NamedInertial ni;
    ni.body = b->name;
    ni.inertial.mass = b->mp.mass;
    ni.inertial.p_LLcm_L = b->mp.com;
    ni.inertial.I_LLcm_L = b->mp.inertia_com;
    out.push_back(ni);
  }
  return out;
}

namespace {

template <class Get>
nlohmann::json series(long s, int stride, Get get) {
  nlohmann::json a = nlohmann::json::array();
  for (long k = 0; k < s; k += stride) a.push_back(get(k));
  return a;
}

}  // namespace

nlohmann::json to_json(const MotorVerdict& v, int max_points) {
  using nlohmann::json;
  json j;
  j["controller"] = v.controller;
  if (v.controller == "joint_pd") {
    j["kp_N_m_per_rad"] = std::vector<double>(v.kp_joint.data(), v.kp_joint.data() + v.kp_joint.size());
    j["kd_N_m_s_per_rad"] = std::vector<double>(v.kd_joint.data(), v.kd_joint.data() + v.kd_joint.size());
  } else {
    j["kp"] = v.gains.kp;
    j["kd"] = v.gains.kd;
    j["kp_unit"] = "1/s^2";
    j["kd_unit"] = "1/s";
    j["poles_rad_s"] = {v.pole_dominant, v.pole_fast};
    j["settling_time_s"] = v.gains.settling_time;
  }
  j["motor"] = {{"name", v.motor_name}, {"description", v.motor_description}, {"source", v.motor_source}};
  if (!v.actuators.empty()) {
    const Actuator& a = v.actuators[0];
    j["motor"]["resistance_ohm"] = a.motor.resistance;
    j["motor"]["torque_constant_Nm_per_A"] = a.motor.torque_constant;
    j["motor"]["gear_ratio"] = a.motor.gear_ratio;
    j["motor"]["gear_efficiency"] = a.motor.gear_efficiency;
    j["motor"]["rotor_inertia_kgm2"] = a.motor.rotor_inertia;
    j["motor"]["inductance_H"] = a.motor.inductance;
    j["motor"]["continuous_current_A"] = a.motor.continuous_current;
    j["motor"]["type"] = a.motor.type;
    j["motor"]["back_emf_constant_V_s_per_rad"] = a.motor.ke();
    j["motor"]["continuous_current_model"] = a.motor.continuous_current_model();
    if (a.motor.thermal) {
      j["motor"]["thermal"] = {{"winding_resistance_ohm", a.motor.thermal->winding_resistance},
                               {"reference_temperature_degC", a.motor.thermal->reference_temperature - 273.15},
                               {"thermal_resistance_K_per_W", a.motor.thermal->thermal_resistance},
                               {"time_constant_s", a.motor.thermal->time_constant},
                               {"ambient_temperature_degC", a.motor.thermal->ambient_temperature - 273.15},
                               {"max_winding_temperature_degC", a.motor.thermal->max_winding_temperature - 273.15}};
    }
    j["driver"] = {{"name", a.driver.name},
                   {"source", a.driver.source},
                   {"supply_voltage_V", a.driver.supply_voltage},
                   {"continuous_current_A", a.driver.continuous_current},
                   {"peak_current_A", a.driver.peak_current},
                   {"current_limit_A", a.driver.current_limit},
                   {"drop_offset_V", a.driver.drop_offset},
                   {"drop_resistance_ohm", a.driver.drop_resistance}};
  }
  j["belt_reduction"] = v.belt_reduction;
  j["belt_reduction_source"] = v.belt_reduction_source;
  j["inertia_source"] = v.inertia_source;
  json joints = json::array();
  for (std::size_t i = 0; i < v.joints.size(); ++i) {
    const Actuator& a = v.actuators[i];
    json e;
    e["name"] = v.joints[i];
    e["motor"] = a.motor.name;
    e["reduction"] = a.reduction();
    e["efficiency"] = a.efficiency();
    e["torque_per_amp_Nm_A"] = a.torque_per_amp();
    e["stall_torque_Nm"] = stall_joint_torque(a);
    e["no_load_speed_rpm"] = no_load_joint_speed(a) * kRpm;
    e["continuous_torque_Nm"] = continuous_joint_torque(a);
    e["continuous_torque_model"] = a.motor.continuous_current_model();
    e["joint_no_load_speed_rad_s"] = no_load_joint_speed(a);
    e["motor_type"] = a.motor.type;
    e["driver_type"] = a.driver.type;
    e["reflected_inertia_kgm2"] = a.reflected_inertia();
    e["standing_deg"] = v.standing.size() ? v.standing[i] * kDeg : 0.0;
    e["static_hold_Nm"] = v.static_hold.size() ? v.static_hold[i] : 0.0;
    const EnvelopeCurve& c = v.envelope[i];
    json env;
    for (std::size_t k = 0; k < c.speed.size(); ++k) {
      env["speed_rpm"].push_back(c.speed[k] * kRpm);
      env["torque_max_Nm"].push_back(c.torque_max[k]);
      env["torque_min_Nm"].push_back(c.torque_min[k]);
    }
    e["envelope"] = env;
    joints.push_back(e);
  }
  j["joints"] = joints;
  json runs = json::array();
  for (const auto& r : v.runs) {
    const long s = r.t.size();
    const int stride = static_cast<int>(std::max<long>(1, (s + max_points - 1) / max_points));
    json jr;
    jr["name"] = r.name;
    jr["description"] = r.description;
    jr["t_s"] = series(s, stride, [&](long k) { return r.t[k]; });
    json per = json::array();
    for (std::size_t i = 0; i < v.joints.size(); ++i) {
      const int c = static_cast<int>(i);
      const JointDemand& d = r.joint[i];
      json pj;
      pj["name"] = v.joints[i];
      pj["q_deg"] = series(s, stride, [&](long k) { return r.sim.q(k, c) * kDeg; });
      pj["q_ref_deg"] = series(s, stride, [&](long k) { return r.sim.q_ref(k, c) * kDeg; });
      pj["error_deg"] = series(s, stride, [&](long k) { return (r.sim.q(k, c) - r.sim.q_ref(k, c)) * kDeg; });
      pj["tau_ref_Nm"] = series(s, stride, [&](long k) { return r.tau_ref(k, c); });
      pj["tau_motor_Nm"] = series(s, stride, [&](long k) { return r.sim.tau_motor(k, c); });
      pj["speed_ref_rpm"] = series(s, stride, [&](long k) { return r.qd_ref(k, c) * kRpm; });
      pj["current_A"] = series(s, stride, [&](long k) { return r.sim.current(k, c); });
      pj["voltage_V"] = series(s, stride, [&](long k) { return r.sim.voltage(k, c); });
      pj["peak_torque_Nm"] = d.peak_torque;
      pj["rms_torque_Nm"] = d.rms_torque;
      pj["peak_speed_rpm"] = d.peak_speed * kRpm;
      pj["peak_current_A"] = d.peak_current;
      pj["rms_current_A"] = d.rms_current;
      pj["envelope_ratio"] = std::isfinite(d.envelope_ratio) ? d.envelope_ratio : 1e6;
      pj["peak_tracking_error_deg"] = d.peak_tracking_error * kDeg;
      pj["rms_tracking_error_deg"] = d.rms_tracking_error * kDeg;
      pj["saturated_fraction"] = d.saturated_fraction;
      per.push_back(pj);
    }
    jr["joints"] = per;
    jr["integrator"] = {{"steps", r.sim.steps}, {"rejected", r.sim.rejected}, {"rhs_evaluations", r.sim.rhs_evaluations}};
    runs.push_back(jr);
  }
  j["trajectories"] = runs;
  // The other leg in stance (VerdictOptions::both_stances): each mirrored run's demand per joint
  // (the series stay out of the document: they are the mirror images' of the runs above).
  json mirrored = json::array();
  for (const auto& r : v.mirrored_runs) {
    json per = json::array();
    for (std::size_t i = 0; i < v.joints.size() && i < r.joint.size(); ++i) {
      const JointDemand& d = r.joint[i];
      per.push_back({{"name", v.joints[i]},
                     {"stands_for", i < v.counterpart.size() && v.counterpart[i] >= 0 ? json(v.joints[v.counterpart[i]]) : json(nullptr)},
                     {"peak_torque_Nm", d.peak_torque},
                     {"rms_torque_Nm", d.rms_torque},
                     {"peak_speed_rpm", d.peak_speed * kRpm},
                     {"peak_tracking_error_deg", d.peak_tracking_error * kDeg}});
    }
    mirrored.push_back({{"name", r.name}, {"joints", per}});
  }
  j["mirrored_trajectories"] = mirrored;
  const ZeroInputResult& z = v.zero_input;
  if (z.sim.t.size() > 0) {
    const long s = z.sim.t.size();
    const int stride = static_cast<int>(std::max<long>(1, (s + max_points - 1) / max_points));
    json jz;
    jz["t_s"] = series(s, stride, [&](long k) { return z.sim.t[k]; });
    json per = json::array();
    for (std::size_t i = 0; i < v.joints.size(); ++i) {
      const int c = static_cast<int>(i);
      per.push_back({{"name", v.joints[i]},
                     {"q_deg", series(s, stride, [&](long k) { return z.sim.q(k, c) * kDeg; })},
                     {"final_deg", z.final_q[c] * kDeg},
                     {"final_speed_deg_s", z.final_qd[c] * kDeg},
                     {"at_limit", z.at_limit[i]}});
    }
    jz["joints"] = per;
    jz["settled"] = z.settled;
    if (!z.paper_final.empty()) {
      nlohmann::json pf = nlohmann::json::object();
      for (const auto& [jj, angle] : z.paper_final) pf[v.joints[jj] + "_deg"] = angle * kDeg;
      jz["paper"] = pf;
    }
    jz["energy_J"] = series(s, stride, [&](long k) { return z.sim.energy[k]; });
    jz["notes"] = z.notes;
    j["zero_input"] = jz;
  }
  json ids = json::array();
  for (const auto& c : v.checks) ids.push_back(c.id);
  j["check_ids"] = ids;
  j["notes"] = v.notes;
  return j;
}

}  // namespace blue::dynamics
