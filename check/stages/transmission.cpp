// Stage "transmission": belt stages, speed/torque table, requirements, shafts and printed parts
// (analysis/belt, analysis/shaft, analysis/stress), on the loads from the dynamics
// (analysis/loads).
//   reads  transmission, requirements, printed_parts, materials, environment; the dynamics
//          stage's motor verdict (peak demands and the actuators' limits)
//   writes Run::transmission
#include "analysis/belt/belt_checks.hpp"
#include "analysis/loads/actuator_loads.hpp"
#include "check/design_inputs.hpp"
#include "check/stages/stage.hpp"
#include "core/format.hpp"

namespace blue::check {
namespace {

void stage_transmission(Context& ctx, StageRecord& rec) {
  if (!ctx.design.transmission) return skip(rec, "the design has no transmission: section");
  // The loads flow from the dynamics: its peak demand and the actuator's own limit.
  std::optional<loads::ActuatorLoads> loads;
  if (ctx.results().motors && !ctx.results().motors->actuators.empty())
    loads = loads::actuator_loads_from(*ctx.results().motors);
  else
    ctx.note(rec.key, "no dynamics result: belts, shafts and printed parts are checked on the design's operating point");
  if (loads && loads->governing_load)
    ctx.note(rec.key, "governing load (one rule for every motor and structural check): the demand is the largest joint "
                      "torque the design's motions ask of an actuator (" +
                      std::string(ctx.results().motions ? "contact inverse dynamics on the robot's own feet"
                                                        : "the fixed-base reference trajectories: the design states "
                                                          "no contacts") +
                      "), the capacity what that actuator delivers at its driver's current limit, and a component is "
                      "checked on the smaller of the two (governing: demand or capacity)");
  belt::TransmissionResult t = run_transmission_checks(ctx.design, loads ? &*loads : nullptr);
  if (!ctx.design.transmission->has_operating_table()) rec.title = "Belt stages, requirements, shafts and printed parts";
  add_checks(ctx.results(), rec, t.checks);
  add_notes(ctx, rec.key, t.notes);
  if (t.transmission_shaft) add_notes(ctx, rec.key, t.transmission_shaft->notes);
  if (t.internal_shaft) add_notes(ctx, rec.key, t.internal_shaft->notes);
  rec.detail = std::to_string(t.stages.size()) + " belt stages, governing load: " +
               t.load_cases[t.governing_case].name + ", overall ratio " + format_number(t.overall_ratio, 4) + ", " +
               (t.rows.empty() ? std::string() : std::to_string(t.rows.size()) + " table rows, ") +
               std::to_string(t.checks.size()) + " checks";
  ctx.results().transmission = std::move(t);
}

}  // namespace

const Stage kTransmissionStage{
    "transmission", "Belt stages, speed/torque table, requirements, shafts and printed parts",
    /*reads=*/{"transmission", "requirements", "printed_parts", "materials", "environment"},
    /*after=*/{"dynamics"}, stage_transmission,
    /*writes=*/[](const Run& from, Run& to) { to.transmission = from.transmission; }};

}  // namespace blue::check
