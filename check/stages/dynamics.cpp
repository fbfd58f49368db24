// Stage "dynamics": builds the robot (the dynamics Model, with the mass stage's body inertias;
// once per run, kept in Run::robot for every later stage), simulates the trajectories and
// gives the motor verdict. After a bench fit with `apply: true` the verdict runs on the fitted
// actuator values (applied to the typed spec), and on the design's, for the bench section.
// With `contacts:` and `motions:`, the design's motions are solved on the robot's own feet
// (floating base, contact inverse dynamics) and the verdict's demands come from them, and
// from the gait stage's strides (appended after them: Run::motions).
//   reads  robot, motor, driver, control, trajectories, environment, requirements,
//          the stages' tooth counts and efficiencies (transmission.stages.*.driver_teeth,
//          driven_teeth, efficiency: the belt reduction and η that design.cpp gives the motor
//          spec), contacts, mirror, motions, bodies (the base body's inertial), the file's name
//          (a custom motor's source names its line, a recorded motion its CSV), whether the run
//          is for its checks only (Options::checks_only); the mass, bench and gait stages' results
//   writes Run::robot, Run::motions, Run::motors; the bench section's verdict comparison
#include <algorithm>
#include <exception>
#include <functional>
#include <optional>

#include <fmt/format.h>

#include "analysis/dynamics/motion.hpp"
#include "analysis/dynamics/motion_demand.hpp"
#include "analysis/dynamics/motors.hpp"
#include "analysis/dynamics/urdf.hpp"
#include "analysis/identify/bench_tests.hpp"
#include "check/design_inputs.hpp"
#include "check/stages/stage.hpp"
#include "core/format.hpp"
#include "core/parallel_tasks.hpp"

namespace blue::check {
namespace {

// The dynamics spec with the bench stage's applied values (as `--set` would write them:
// 9 significant digits), or nullopt when there are none.
std::optional<dynamics::DynamicsSpec> fitted_spec(const Context& ctx) {
  if (!ctx.run.bench || ctx.run.bench->applied.empty()) return std::nullopt;
  dynamics::DynamicsSpec s = *ctx.design.dynamics;
  for (const identify::AppliedValue& a : ctx.run.bench->applied) {
    const double v = std::stod(fmt::format("{:.9g}", a.fitted));
    switch (a.parameter) {
      case identify::Parameter::damping: s.robot.damping = v; break;
      case identify::Parameter::friction: s.robot.friction = v; break;
      case identify::Parameter::rotor_inertia: s.motor.rating.rotor_inertia = v; break;
      case identify::Parameter::torque_constant: s.motor.torque_constant = v; break;
    }
  }
  return s;
}

// The design's motions on its own feet (the robot as it stands): the floating-base tree of the
// run's robot, each motion solved by contact inverse dynamics; empty without `contacts:` or
// `motions:`. The standing robot is kept (Run::standing) when there are motions or gaits.
std::vector<dynamics::MotionResult> solve_design_motions(Context& ctx, const std::string& stage) {
  const dynamics::DynamicsSpec& spec = *ctx.design.dynamics;
  std::vector<dynamics::MotionResult> out;
  const bool gaits = ctx.run.gaits && !ctx.run.gaits->empty();
  if (!spec.contacts || (spec.motions.empty() && !gaits)) return out;
  const dynamics::RobotExtras extras =
      dynamics::robot_extras(*ctx.run.robot, spec, ctx.run.mass ? &*ctx.run.mass : nullptr);
  const dynamics::StandingRobot& sr =
      ctx.run.standing.emplace(dynamics::build_standing_robot(spec, ctx.run.robot->model, extras.base_inertial));
  add_notes(ctx, stage, sr.notes);
  if (spec.motions.empty()) return out;
  for (const dynamics::MotionSpec& m : spec.motions) ctx.report(stage, "motion " + m.name);
  if (ctx.design_motions.valid()) return ctx.design_motions.get();  // started beside the gait's solve
  return solve_motions(sr, *ctx.run.robot, spec.motions, 0);
}

}  // namespace

std::vector<dynamics::MotionResult> solve_motions(const dynamics::StandingRobot& sr, const dynamics::BuiltRobot& robot,
                                                  const std::vector<dynamics::MotionSpec>& motions, unsigned threads) {
  // The touchdown impact map knows the design's series springs (and the rotors behind them).
  dynamics::MotionOptions options;
  options.impact = dynamics::impact_options_for(sr.tree, robot.model, robot.actuators);
  // The motions are independent: each into its own slot; the first failing motion in the
  // design's order is the one reported (as a loop would).
  const std::size_t n = motions.size();
  std::vector<std::optional<dynamics::MotionResult>> solved(n);
  std::vector<std::exception_ptr> failed(n);
  std::vector<std::function<void()>> tasks;
  for (std::size_t i = 0; i < n; ++i)
    tasks.emplace_back([&, i] {
      try {
        solved[i] = dynamics::solve_motion(sr.tree, sr.contacts, motions[i], options);
      } catch (...) {
        failed[i] = std::current_exception();
      }
    });
  run_tasks(tasks, threads);
  std::vector<dynamics::MotionResult> out;
  for (std::size_t i = 0; i < n; ++i) {
    if (failed[i]) std::rethrow_exception(failed[i]);
    out.push_back(std::move(*solved[i]));
  }
  return out;
}

namespace {

// The gaits' strides (the gait stage), after the design's motions.
void append_gait_motions(const Context& ctx, std::vector<dynamics::MotionResult>& motions) {
  if (!ctx.run.gaits) return;
  for (const GaitRun& g : *ctx.run.gaits) motions.insert(motions.end(), g.motions.begin(), g.motions.end());
}

// Each motion's demand on the actuators of `robot` (the design's, or the bench-fitted ones); the
// motions after the design's are the gaits' strides (samples given: spec source csv, not a hold).
std::vector<dynamics::MotionDemand> demands_of(const Context& ctx, const dynamics::BuiltRobot& robot) {
  std::vector<dynamics::MotionDemand> out;
  if (!ctx.run.motions) return out;
  const std::vector<dynamics::MotionSpec>& specs = ctx.design.dynamics->motions;
  dynamics::MotionSpec gait;
  gait.source = dynamics::MotionSource::csv;
  for (std::size_t i = 0; i < ctx.run.motions->size(); ++i)
    out.push_back(dynamics::motion_demand((*ctx.run.motions)[i], i < specs.size() ? specs[i] : gait, robot.model,
                                          robot.actuators));
  return out;
}

// True when the foot on the chain's fixed body (robot.base_body) is bolted: the clamped
// closed loop is then the robot's own.
bool stance_clamped(const dynamics::DynamicsSpec& spec) {
  if (!spec.contacts) return true;
  for (const dynamics::FootSpec& f : spec.contacts->feet)
    if (f.body == spec.robot.base_body) return f.kind == dynamics::ContactKind::clamped;
  return false;
}

// True when a foot stands on the chain's fixed body (robot.base_body): the shin's `from:
// dynamics` cases then come from the motions, not from the reference trajectories.
bool base_body_has_foot(const dynamics::DynamicsSpec& spec) {
  if (!spec.contacts) return false;
  for (const dynamics::FootSpec& f : spec.contacts->feet)
    if (f.body == spec.robot.base_body) return true;
  return false;
}

void stage_dynamics(Context& ctx, StageRecord& rec) {
  if (!ctx.design.dynamics) return skip(rec, "the design has no robot/motor/control sections");
  const auto in = inertials(ctx);
  if (!in) ctx.note(rec.key, "no mass-properties result: the dynamics used the design's fallback inertias");
  std::string reduction_source;
  const double reduction = design_belt_reduction(ctx.design, &reduction_source);
  ctx.run.robot = dynamics::build_robot(*ctx.design.dynamics, reduction, reduction_source, in ? &*in : nullptr);
  std::vector<dynamics::MotionResult> motions = solve_design_motions(ctx, rec.key);
  append_gait_motions(ctx, motions);
  if (!motions.empty()) ctx.run.motions = std::move(motions);
  const std::optional<dynamics::DynamicsSpec> fitted = fitted_spec(ctx);
  const dynamics::DynamicsSpec& spec = fitted ? *fitted : *ctx.design.dynamics;
  dynamics::VerdictOptions options;
  options.stance_clamped = stance_clamped(spec);
  std::vector<dynamics::MotionDemand> design_demands = demands_of(ctx, *ctx.run.robot);
  // A checks-only run skips the reference trajectories when no check rests on them: the
  // motors' demands, the belts' loads and the shin's cases all come from the motions.
  options.simulate_references =
      !ctx.options.checks_only || design_demands.empty() || options.stance_clamped || !base_body_has_foot(spec);
  // The reference simulations on the design's robot and spec, when the gait stage started them.
  std::optional<dynamics::ReferenceRuns> references;
  if (ctx.reference_runs.valid()) references = ctx.reference_runs.get();
  dynamics::MotorVerdict v;
  if (fitted) {
    const dynamics::BuiltRobot fitted_robot = dynamics::build_robot(spec, reduction, reduction_source, in ? &*in : nullptr);
    const std::vector<dynamics::MotionDemand> fitted_demands = demands_of(ctx, fitted_robot);
    options.motions = &fitted_demands;
    v = dynamics::run_motor_verdict(fitted_robot, spec, ctx.design.requirements, in.has_value(), options);
  } else {
    options.motions = &design_demands;
    // The only verdict on the design's robot: the reference series move into it, not copied.
    options.take_references = references ? &*references : nullptr;
    v = dynamics::run_motor_verdict(*ctx.run.robot, spec, ctx.design.requirements, in.has_value(), options);
    options.take_references = nullptr;
  }
  if (fitted) {
    options.motions = &design_demands;
    options.references = references ? &*references : nullptr;  // the design's robot and spec
    identify::BenchTestsResult& b = *ctx.results().bench;
    std::string used;
    for (const identify::AppliedValue& a : b.applied)
      used += (used.empty() ? "" : "; ") + a.path + " = " + format_quantity(a.fitted, identify::parameter_unit(a.parameter)) +
              " (design " + format_quantity(a.design, identify::parameter_unit(a.parameter)) + ", from " + a.from + ")";
    ctx.note(rec.key, "motor verdict on the bench-fitted values: " + used);
    const dynamics::MotorVerdict by_design =
        dynamics::run_motor_verdict(*ctx.run.robot, *ctx.design.dynamics, ctx.design.requirements, in.has_value(), options);
    for (const Check& c : v.checks) {
      const auto same = std::find_if(by_design.checks.begin(), by_design.checks.end(),
                                     [&](const Check& o) { return o.id == c.id; });
      if (same == by_design.checks.end()) continue;
      b.verdict_comparison.push_back({c.id, c.unit, same->value, c.value, same->verdict, c.verdict});
    }
    for (Check& c : v.checks) c.notes.push_back("model values from the bench fit: " + used);
  }
  add_checks(ctx.results(), rec, v.checks);
  add_notes(ctx, rec.key, v.notes);
  add_notes(ctx, rec.key, v.zero_input.notes);
  rec.detail = std::to_string(v.joints.size()) + " joints, " +
               (ctx.run.motions ? std::to_string(ctx.run.motions->size()) + " motions on the design's feet, " : std::string()) +
               std::to_string(v.runs.size()) + " reference trajectories, inertias from " + v.inertia_source +
               (fitted ? ", bench-fitted actuator values" : "");
  ctx.results().motors = std::move(v);
}

}  // namespace

const Stage kDynamicsStage{
    "dynamics", "Dynamics, simulations and motor verdict",
    /*reads=*/{"robot", "motor", "driver", "control", "trajectories", "environment", "requirements",
                "transmission.stages.*.driver_teeth", "transmission.stages.*.driven_teeth",
                "transmission.stages.*.efficiency", "contacts", "mirror", "motions", "bodies", "file",
                "options.checks_only"},
    /*after=*/{"mass", "bench", "gait"}, stage_dynamics,
    /*writes=*/[](const Run& from, Run& to) {
      to.robot = from.robot;
      to.motions = from.motions;
      to.standing = from.standing;
      to.motors = from.motors;
      // The bench section's comparison of the verdicts (the bench stage's own fields stay its).
      if (from.bench) {
        if (!to.bench) to.bench.emplace();
        to.bench->verdict_comparison = from.bench->verdict_comparison;
      }
    }};

}  // namespace blue::check
