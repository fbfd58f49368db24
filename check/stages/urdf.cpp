// Stage "urdf": robot.urdf and robot.xml (MJCF) from the run's dynamics Model
// (analysis/dynamics/urdf, mjcf), as `blue export urdf` and `blue export mjcf`: the mass
// stage's base body included. write_artifacts() writes both files.
//   reads  design (its name), robot, motor, driver, control, trajectories, environment; the
//          dynamics stage's robot and the mass stage's bodies
//   writes Run::urdf, Run::mjcf
#include "analysis/dynamics/mjcf.hpp"
#include "analysis/dynamics/urdf.hpp"
#include "check/stages/stage.hpp"

namespace blue::check {
namespace {

void stage_urdf(Context& ctx, StageRecord& rec) {
  if (!ctx.design.dynamics) return skip(rec, "the design has no robot section");
  if (!ctx.run.robot) return skip(rec, "no dynamics model");
  const dynamics::BuiltRobot& b = *ctx.run.robot;
  const dynamics::RobotExtras extras =
      dynamics::robot_extras(b, *ctx.design.dynamics, ctx.results().mass ? &*ctx.results().mass : nullptr);
  const std::string name = ctx.design.name.empty() ? "robot" : ctx.design.name;
  std::string text = dynamics::to_urdf(b.model, name, extras);
  dynamics::MjcfOptions mjcf_options;
  mjcf_options.timestep = ctx.design.dynamics->control.period;
  // (No byte count: the last digits of round-off terms vary between machines.)
  rec.detail = std::to_string(b.model.link.size()) + " joints, robot.urdf and robot.xml";
  ctx.run.mjcf = dynamics::to_mjcf(b.model, name, extras, mjcf_options);
  ctx.run.urdf = std::move(text);
}

}  // namespace

const Stage kUrdfStage{"urdf", "Robot description (robot.urdf, robot.xml)",
                       /*reads=*/{"design.name", "robot", "motor", "driver", "control", "trajectories", "environment"},
                       /*after=*/{"dynamics", "mass"}, stage_urdf,
                       /*writes=*/[](const Run& from, Run& to) {
                         to.urdf = from.urdf;
                         to.mjcf = from.mjcf;
                       }};

}  // namespace blue::check
