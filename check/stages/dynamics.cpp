// Stage "dynamics": builds the robot (the dynamics Model, with the mass stage's body inertias;
// once per run, kept in Run::robot for every later stage), simulates the trajectories and
// gives the motor verdict. After a bench fit with `apply: true` the verdict runs on the fitted
// actuator values (applied to the typed spec), and on the design's, for the bench section.
//   reads  robot, motor, driver, control, trajectories, environment, requirements,
//          the stages' tooth counts and efficiencies (transmission.stages.*.driver_teeth,
//          driven_teeth, efficiency: the belt reduction and η that design.cpp gives the motor spec), the file's name (a custom motor's source
//          names its line); the mass and bench stages' results
//   writes Run::robot, Run::motors; the bench section's verdict comparison
#include <algorithm>

#include <fmt/format.h>

#include "analysis/dynamics/motors.hpp"
#include "analysis/identify/bench_tests.hpp"
#include "check/design_inputs.hpp"
#include "check/stages/stage.hpp"
#include "core/format.hpp"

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

void stage_dynamics(Context& ctx, StageRecord& rec) {
  if (!ctx.design.dynamics) return skip(rec, "the design has no robot/motor/control sections");
  const auto in = inertials(ctx);
  if (!in) ctx.note(rec.key, "no mass-properties result: the dynamics used the design's fallback inertias");
  std::string reduction_source;
  const double reduction = design_belt_reduction(ctx.design, &reduction_source);
  ctx.run.robot = dynamics::build_robot(*ctx.design.dynamics, reduction, reduction_source, in ? &*in : nullptr);
  const std::optional<dynamics::DynamicsSpec> fitted = fitted_spec(ctx);
  const dynamics::DynamicsSpec& spec = fitted ? *fitted : *ctx.design.dynamics;
  dynamics::MotorVerdict v =
      fitted ? dynamics::run_motor_verdict(dynamics::build_robot(spec, reduction, reduction_source, in ? &*in : nullptr),
                                           spec, ctx.design.requirements, in.has_value())
             : dynamics::run_motor_verdict(*ctx.run.robot, spec, ctx.design.requirements, in.has_value());
  if (fitted) {
    identify::BenchTestsResult& b = *ctx.results().bench;
    std::string used;
    for (const identify::AppliedValue& a : b.applied)
      used += (used.empty() ? "" : "; ") + a.path + " = " + format_quantity(a.fitted, identify::parameter_unit(a.parameter)) +
              " (design " + format_quantity(a.design, identify::parameter_unit(a.parameter)) + ", from " + a.from + ")";
    ctx.note(rec.key, "motor verdict on the bench-fitted values: " + used);
    const dynamics::MotorVerdict by_design =
        dynamics::run_motor_verdict(*ctx.run.robot, *ctx.design.dynamics, ctx.design.requirements, in.has_value());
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
  rec.detail = std::to_string(v.joints.size()) + " joints, " + std::to_string(v.runs.size()) +
               " reference trajectories, inertias from " + v.inertia_source +
               (fitted ? ", bench-fitted actuator values" : "");
  ctx.results().motors = std::move(v);
}

}  // namespace

const Stage kDynamicsStage{
    "dynamics", "Dynamics, simulations and motor verdict",
    /*reads=*/{"robot", "motor", "driver", "control", "trajectories", "environment", "requirements",
                "transmission.stages.*.driver_teeth", "transmission.stages.*.driven_teeth",
                "transmission.stages.*.efficiency", "file"},
    /*after=*/{"mass", "bench"}, stage_dynamics,
    /*writes=*/[](const Run& from, Run& to) {
      to.robot = from.robot;
      to.motors = from.motors;
      // The bench section's comparison of the verdicts (the bench stage's own fields stay its).
      if (from.bench) {
        if (!to.bench) to.bench.emplace();
        to.bench->verdict_comparison = from.bench->verdict_comparison;
      }
    }};

}  // namespace blue::check
