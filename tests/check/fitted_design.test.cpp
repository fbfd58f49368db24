// Tests of analysis/identify/fitted_design.hpp: fitted values written into the design's text.
#include <catch2/catch.hpp>

#include <sstream>

#include "analysis/design/design.hpp"
#include "analysis/dynamics/motors.hpp"
#include "check/fitted_design.hpp"
#include "core/input_error.hpp"
#include "check/design_inputs.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;
using namespace blue;
using namespace blue::identify;

namespace {
Estimate estimate(Parameter p, double design, double value, bool excited) {
  Estimate e;
  e.parameter = p;
  e.design = design;
  e.value = value;
  e.std = 0.001;
  e.excited = excited;
  return e;
}
int count_lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }
std::string line_with(const std::string& text, const std::string& start) {
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);)
    if (l.rfind(start, 0) == 0) return l;
  return "";
}
}  // namespace

TEST_CASE("fitted_design: fitted values replace the design's, with old -> new, log and date, comments kept",
          "[analysis][identify]") {
  const std::string& text = design::embedded_design_text();
  FitResult r;
  r.joint = "l_hip_flexion";
  r.estimates = {estimate(Parameter::damping, 0.05, 0.0812, true), estimate(Parameter::friction, 0.0, 0.0593, true),
                 estimate(Parameter::torque_constant, 0.0105, 0.0110, true),
                 estimate(Parameter::rotor_inertia, 3e-6, 9e-6, false)};
  const std::string out = blue::check::fitted_design_text(text, "blue.yaml", r, "hip.csv", "2026-12-19");
  const std::string damping = line_with(out, "  damping: ");
  CHECK_THAT(damping, Contains("damping: 0.0812 N*m*s/rad  # fitted: 0.05 -> 0.0812 N*m*s/rad") &&
                          Contains("from hip.csv (l_hip_flexion, 2026-12-19)") && Contains("was: assumed: viscous"));
  CHECK_THAT(line_with(out, "  friction: "), Contains("friction: 0.0593 N*m  # fitted: 0 -> 0.0593 N*m"));
  CHECK_THAT(line_with(out, "  torque_constant: "), Contains("0.011 N*m/A"));
  // New keys go beside their neighbours: friction after damping, torque_constant after model.
  const std::size_t at_damping = out.find("\n  damping: "), at_friction = out.find("\n  friction: ");
  CHECK(at_friction > at_damping);
  CHECK(out.find('\n', at_damping + 1) == at_friction);
  CHECK(out.find("\n  torque_constant: ") == out.find('\n', out.find("\n  model: pololu") + 1));
  // Two keys added (friction, torque_constant), one replaced; the not-identified rotor inertia untouched.
  CHECK(count_lines(out) == count_lines(text) + 2);
  CHECK(out.find("9e-06") == std::string::npos);
  // Every other line is as it was: the joint-limit damping has the same key name one level deeper.
  CHECK(line_with(out, "    damping: 2 N*m*s/rad") == line_with(text, "    damping: 2 N*m*s/rad"));
  const design::Design d = design::load_design_text(out, "fitted.yaml");
  CHECK_THAT(d.dynamics->robot.damping, WithinRel(0.0812, 1e-12));
  CHECK_THAT(d.dynamics->robot.friction, WithinRel(0.0593, 1e-12));
  const dynamics::BuiltRobot b = blue::check::build_robot(d);
  CHECK_THAT(b.actuators[4].motor.torque_constant, WithinRel(0.0110, 1e-12));
  CHECK_THAT(b.model.friction[2], WithinRel(0.0593, 1e-12));
}

TEST_CASE("fitted_design: the design defaults keep friction zero and the datasheet torque constant",
          "[analysis][identify][regression]") {
  const design::Design d = design::load_embedded_design();
  CHECK(d.dynamics->robot.friction == 0.0);
  const dynamics::BuiltRobot b = blue::check::build_robot(d);
  CHECK(b.model.friction.size() == 0);  // no friction vector: the dynamics are as before
  const dynamics::DcMotor m = dynamics::derive_motor(d.dynamics->motor.rating);
  CHECK(b.actuators[0].motor.torque_constant == m.torque_constant);
}

TEST_CASE("fitted_design: a flow-style robot section is refused with its line", "[analysis][identify][errors]") {
  FitResult r;
  r.joint = "l_hip_flexion";
  r.estimates = {estimate(Parameter::damping, 0.05, 0.08, true)};
  CHECK_THROWS_WITH(blue::check::fitted_design_text("design: {name: x}\nrobot: {damping: 0.05 N*m*s/rad}\n", "x.yaml", r, "hip.csv",
                                       "2026-12-19"),
                    Contains("x.yaml:2:") && Contains("flow style"));
}
