// The motor verdict with either leg in stance (VerdictOptions::both_stances): left/right pairs,
// the mirrored trajectories, and the worse of the two stances in each joint's checks.
#include <catch2/catch.hpp>

#include <algorithm>

#include "analysis/design/design.hpp"
#include "analysis/dynamics/motors.hpp"
#include "check/design_inputs.hpp"

using namespace blue;

namespace {
const Check& verdict_check(const dynamics::MotorVerdict& v, const std::string& id) {
  const auto it = std::find_if(v.checks.begin(), v.checks.end(), [&](const Check& c) { return c.id == id; });
  REQUIRE(it != v.checks.end());
  return *it;
}
int joint(const dynamics::MotorVerdict& v, const std::string& name) {
  return static_cast<int>(std::find(v.joints.begin(), v.joints.end(), name) - v.joints.begin());
}
}  // namespace

TEST_CASE("both stances: BLUE's left/right pairs and their signs follow from the joint limits",
          "[dynamics][stances]") {
  const design::Design d = design::load_embedded_design();
  dynamics::VerdictOptions o;
  o.run_zero_input = false;
  const dynamics::MotorVerdict v = blue::check::run_motor_verdict(d, nullptr, o);
  // blue.yaml: r_knee [0, 120] deg and l_knee [-120, 0] deg are mirror images (sign -1); the
  // abduction ranges are equal, [-45, 45] deg (sign +1: "θ3 > 0 abducts the right hip, θ4 > 0 the left").
  CHECK(v.counterpart[joint(v, "r_knee")] == joint(v, "l_knee"));
  CHECK(v.mirror_sign[joint(v, "r_knee")] == -1.0);
  CHECK(v.counterpart[joint(v, "l_hip_flexion")] == joint(v, "r_hip_flexion"));
  CHECK(v.mirror_sign[joint(v, "l_hip_flexion")] == -1.0);
  CHECK(v.counterpart[joint(v, "r_hip_abduction")] == joint(v, "l_hip_abduction"));
  CHECK(v.mirror_sign[joint(v, "r_hip_abduction")] == 1.0);
  REQUIRE(v.mirrored_runs.size() == v.runs.size());

  // hip_sweep moves l_hip_flexion only: its mirror moves r_hip_flexion by the opposite angle.
  const int l = joint(v, "l_hip_flexion"), r = joint(v, "r_hip_flexion");
  const auto& orig = v.runs[0].sim.q_ref;
  const auto& mirr = v.mirrored_runs[0].sim.q_ref;
  REQUIRE(orig.rows() == mirr.rows());
  for (Eigen::Index k = 0; k < orig.rows(); k += 97) CHECK(mirr(k, r) == Approx(-orig(k, l)).margin(1e-12));
}

TEST_CASE("both stances: the standing posture is mirror-symmetric, so each abduction motor holds the same torque",
          "[dynamics][stances]") {
  const design::Design d = design::load_embedded_design();
  dynamics::VerdictOptions both, one;
  both.run_zero_input = one.run_zero_input = false;
  one.both_stances = false;
  const dynamics::MotorVerdict vb = blue::check::run_motor_verdict(d, nullptr, both);
  const dynamics::MotorVerdict v1 = blue::check::run_motor_verdict(d, nullptr, one);
  // Right foot fixed only: the left abduction motor holds almost nothing (it carries the swing leg).
  CHECK(verdict_check(v1, "motor.l_hip_abduction.static_hold").value < 0.25 * verdict_check(v1, "motor.r_hip_abduction.static_hold").value);
  CHECK(v1.mirrored_runs.empty());
  // Either stance: the left motor holds the robot when it stands on the left leg, as the right one does.
  CHECK(verdict_check(vb, "motor.l_hip_abduction.static_hold").value ==
        Approx(verdict_check(vb, "motor.r_hip_abduction.static_hold").value).epsilon(1e-9));
  // A joint's checks are never better than with one stance.
  for (const Check& c : v1.checks) {
    const Check& b = verdict_check(vb, c.id);
    INFO(c.id);
    if (c.sense == Sense::at_most) CHECK(b.value >= c.value - 1e-12);
  }
}
