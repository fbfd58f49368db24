// Brushless motors, FOC drivers, the winding thermal model and joint PD control
// (analysis/dynamics/actuator.hpp, spec.hpp, simulate.hpp), on examples/brushless-biped.yaml.
#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>

#include "analysis/design/design.hpp"
#include "analysis/design/overrides.hpp"
#include "analysis/dynamics/actuator.hpp"
#include "analysis/dynamics/motors.hpp"
#include "analysis/dynamics/simulate.hpp"
#include "core/input_error.hpp"
#include "core/units.hpp"
#include "check/design_inputs.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace blue;
using namespace blue::dynamics;

namespace {

const std::string kExample = std::string(BLUE_SOURCE_DIR) + "/examples/brushless-biped.yaml";

std::string example_text() {
  std::ifstream f(kExample);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The example design with one exact substring replaced.
std::string edited(const std::string& from, const std::string& to) {
  std::string t = example_text();
  const auto at = t.find(from);
  REQUIRE(at != std::string::npos);
  return t.replace(at, from.size(), to);
}

}  // namespace

TEST_CASE("units: a motor's speed constant in rpm/V and a thermal resistance in K/W parse to SI",
          "[analysis][dynamics][closed-form]") {
  // 300 rpm/V = 300 * 2 pi / 60 rad/s per volt = 10 pi.
  CHECK_THAT(units::parse_as("300 rpm/V", units::dim::angular_velocity / units::dim::voltage),
             WithinRel(10.0 * M_PI, 1e-14));
  CHECK_THAT(units::parse_as("5 K/W", units::dim::temperature / units::dim::power), WithinRel(5.0, 1e-14));
  CHECK_THROWS_WITH(units::parse("5 degC/W"), Contains("must stand alone"));
}

TEST_CASE("brushless: 300 rpm/V on a 24 V FOC bus through 9:1 gives a joint no-load speed of 83.8 rad/s",
          "[analysis][dynamics][closed-form]") {
  // Hobby-motor KV convention: no-load speed = KV x V_bus = 300 x 24 = 7200 rpm = 753.98 rad/s at
  // the motor, 753.98 / 9 = 83.776 rad/s at the joint (no inverter drop stated).
  const design::Design d = design::load_design_file(kExample);
  const BuiltRobot b = blue::check::build_robot(d);
  REQUIRE(b.actuators.size() == 6);
  for (const Actuator& a : b.actuators) {
    CHECK(a.motor.type == "bldc");
    CHECK(a.driver.type == "foc");
    CHECK_THAT(a.reduction(), WithinRel(9.0, 1e-12));
    CHECK_THAT(no_load_joint_speed(a), WithinRel(7200.0 * 2 * M_PI / 60 / 9, 1e-12));
    CHECK_THAT(no_load_joint_speed(a), WithinAbs(83.8, 0.05));
    // Torque and back-EMF constants stay apart: kt = 0.0276 N*m/A as stated, ke = 1 / KV.
    CHECK_THAT(a.motor.torque_constant, WithinRel(0.0276, 1e-12));
    CHECK_THAT(a.motor.ke(), WithinRel(1.0 / (10.0 * M_PI), 1e-12));
  }
  SECTION("a stated inverter drop lowers it by drop / (ke N)") {
    const std::string t = edited("  continuous_current: 12 A          # assumed: the inverter's continuous rating",
                                 "  continuous_current: 12 A\n  voltage_drop: 0.5 V");
    const BuiltRobot b2 = blue::check::build_robot(design::load_design_text(t, "drop.yaml"));
    CHECK_THAT(no_load_joint_speed(b2.actuators[0]), WithinRel(23.5 * 10.0 * M_PI / 9.0, 1e-12));
  }
}

TEST_CASE("thermal model: the continuous current is sqrt((T_max - T_amb) / (R_th k_p R(T_max)))",
          "[analysis][dynamics][closed-form]") {
  // Closed form with copper's alpha20 = 0.00393 1/K (IEC 60028): R(120 degC) = 0.1 ohm x
  // (1 + 0.00393 x 95) = 0.137335 ohm; k_p = 3/2 for a three-phase winding and q-axis amplitude;
  // I = sqrt(95 / (5 x 1.5 x 0.137335)) = sqrt(92.232) = 9.6037 A.
  ThermalModel t;
  t.winding_resistance = 0.1;
  t.reference_temperature = 298.15;
  t.thermal_resistance = 5.0;
  t.time_constant = 60.0;
  t.ambient_temperature = 298.15;
  t.max_winding_temperature = 393.15;
  t.power_factor = 1.5;
  CHECK_THAT(winding_resistance_at(t, 393.15), WithinRel(0.137335, 1e-12));
  CHECK_THAT(thermal_continuous_current(t), WithinRel(std::sqrt(95.0 / (5.0 * 1.5 * 0.137335)), 1e-12));
  CHECK_THAT(thermal_continuous_current(t), WithinRel(9.6037, 1e-4));
  // Transient: at twice the continuous current the winding reaches T_max after
  // -tau ln(1 - 1/4) = 60 s x 0.28768 = 17.26 s.
  CHECK_THAT(thermal_time_to_max(t, 2 * thermal_continuous_current(t)), WithinRel(-60.0 * std::log(0.75), 1e-12));
  CHECK(std::isinf(thermal_time_to_max(t, 0.5 * thermal_continuous_current(t))));
  t.max_winding_temperature = 290.0;
  CHECK_THROWS_WITH(thermal_continuous_current(t), Contains("max_winding_temperature") && Contains("above the ambient"));
}

TEST_CASE("brushless: the example's continuous torque comes from the thermal model, not 25 % of stall",
          "[analysis][dynamics][closed-form]") {
  // Line-to-line 0.2 ohm = 0.1 ohm per phase (wye); the thermal model above gives 9.6037 A,
  // below the inverter's 12 A; joint torque = eta N kt I = 0.98^2 x 9 x 0.0276 x 9.6037.
  const design::Design d = design::load_design_file(kExample);
  const BuiltRobot b = blue::check::build_robot(d);
  const Actuator& a = b.actuators[0];
  REQUIRE(a.motor.thermal);
  CHECK(a.motor.continuous_current_basis == "thermal model");
  CHECK_THAT(a.motor.thermal->winding_resistance, WithinRel(0.1, 1e-12));
  CHECK_THAT(a.motor.continuous_current, WithinRel(9.6037, 1e-4));
  CHECK_THAT(a.motor.resistance, WithinRel(std::sqrt(3.0) * 0.1, 1e-12));  // DC-equivalent sqrt(3) R_ph
  CHECK_THAT(a.torque_per_amp() * a.motor.continuous_current,
             WithinRel(0.98 * 0.98 * 9 * 0.0276 * 9.6037, 1e-4));
  CHECK_THAT(a.motor.continuous_current_model(), Contains("thermal model") && Contains("IEC 60028"));
}

TEST_CASE("brushless: the motor, driver and controller keys are checked like every other input",
          "[analysis][dynamics][errors]") {
  SECTION("kv and back_emf_constant together") {
    const std::string t = edited("  kv: 300 rpm/V", "  kv: 300 rpm/V\n  back_emf_constant: 0.03 V*s/rad");
    CHECK_THROWS_WITH(design::load_design_text(t, "bad.yaml"),
                      Contains("bad.yaml:") && Contains("exactly one of kv"));
  }
  SECTION("a dc_gear key on a bldc motor") {
    const std::string t = edited("  kv: 300 rpm/V", "  kv: 300 rpm/V\n  gear_ratio: 5");
    CHECK_THROWS_WITH(design::load_design_text(t, "bad.yaml"), Contains("gear_ratio") && Contains("only for type: dc_gear"));
  }
  SECTION("an unnamed winding convention") {
    const std::string t = edited("  winding_convention: line_to_line", "  winding_convention: star");
    CHECK_THROWS_WITH(design::load_design_text(t, "bad.yaml"), Contains("winding_convention") && Contains("line_to_line"));
  }
  SECTION("a misspelt thermal key gets the nearest one") {
    const std::string t = edited("    thermal_resistance: 5 K/W", "    thermal_resistence: 5 K/W");
    CHECK_THROWS_WITH(design::load_design_text(t, "bad.yaml"), Contains("thermal_resistance"));
  }
  SECTION("a joint_pd gain map that misses a joint") {
    const std::string t = edited("  kp: 30 N*m/rad", "  kp: {r_knee: 30 N*m/rad}");
    CHECK_THROWS_WITH(design::load_design_text(t, "bad.yaml"), Contains("control.kp") && Contains("r_hip_flexion"));
  }
  SECTION("poles on a joint_pd controller are not used, and the notes say so") {
    const std::string t = edited("  kp: 30 N*m/rad", "  poles: [8 rad/s, 40 rad/s]\n  kp: 30 N*m/rad");
    const design::Design d = design::load_design_text(t, "poles.yaml");
    REQUIRE(d.dynamics->control.notes.size() == 1);
    CHECK_THAT(d.dynamics->control.notes[0], Contains("poles.yaml:") && Contains("not used"));
  }
  SECTION("an L298N name on a foc driver") {
    const std::string t = edited("  model: FOC inverter (example)", "  model: l298n");
    CHECK_THROWS_WITH(design::load_design_text(t, "bad.yaml"), Contains("l298n is an H-bridge"));
  }
  SECTION("an h_bridge key on a foc driver") {
    const std::string t = edited("  bus_voltage: 24 V", "  bus_voltage: 24 V\n  drop_resistance: 0.1 ohm");
    CHECK_THROWS_WITH(design::load_design_text(t, "bad.yaml"), Contains("drop_resistance"));
  }
}

TEST_CASE("joint PD with inverse-dynamics feed-forward tracks a reference the actuators can follow",
          "[analysis][dynamics][closed-form]") {
  // With an exact feed-forward (the same model) and a start on the reference, the error stays
  // at the integrator's level; the PD only rejects what the zero-order hold leaves.
  const design::Design d = design::load_design_file(kExample);
  const BuiltRobot b = blue::check::build_robot(d);
  const DynamicsSpec& spec = *d.dynamics;
  REQUIRE(spec.control.type == "joint_pd");
  TrajectorySpec slow;
  slow.name = "slow";
  slow.duration = 1.0;
  slow.motions.push_back(JointMotion{4, 0.0, 10.0 * M_PI / 180, 2.0, 0.0});  // l_hip_flexion ±10 deg
  SimOptions opt;
  opt.duration = 1.0;
  opt.control_period = 1e-3;
  opt.joint_pd = true;
  opt.kp_joint = spec.control.kp;
  opt.kd_joint = spec.control.kd;
  opt.limit_stiffness = spec.robot.limit_stiffness;
  opt.limit_damping = spec.robot.limit_damping;
  Reference ref;
  evaluate_reference(slow, spec.robot.standing, 0.0, ref);
  const SimResult r = simulate(b.model, b.actuators, &slow, spec.robot.standing, ref.q, ref.qd, opt);
  const double err = (r.q - r.q_ref).cwiseAbs().maxCoeff();
  CHECK(err < 0.2 * M_PI / 180);  // well inside the 2 deg tolerance
  CHECK(r.saturated.sum() == 0);  // inside the actuators' limits throughout
}

TEST_CASE("brushless: the motor JSON names the thermal model, the joint no-load speed and the driver",
          "[analysis][dynamics][regression]") {
  const design::Design d = design::load_design_file(kExample);
  VerdictOptions o;
  o.run_zero_input = false;
  o.both_stances = false;
  o.record_every = 50;
  const MotorVerdict v = blue::check::run_motor_verdict(d, nullptr, o);
  const nlohmann::json j = to_json(v, 20);
  CHECK(j["controller"] == "joint_pd");
  CHECK(!j.contains("poles_rad_s"));
  const auto& joint = j["joints"][0];
  CHECK_THAT(joint["joint_no_load_speed_rad_s"].get<double>(), WithinAbs(83.8, 0.05));
  CHECK_THAT(joint["continuous_torque_model"].get<std::string>(), Contains("thermal model"));
  CHECK_THAT(joint["continuous_torque_Nm"].get<double>(), WithinRel(0.98 * 0.98 * 9 * 0.0276 * 9.6037, 1e-4));
  // Driver text from the driver's own name, never the L298N's.
  for (const Check& c : v.checks) {
    CHECK_THAT(c.title, !Contains("L298"));
    CHECK_THAT(c.basis, !Contains("L298"));
  }
}

TEST_CASE("brushless: --set turns the embedded design's gear motor and L298N into a bldc motor on a FOC drive",
          "[analysis][dynamics][closed-form]") {
  // BLUE's belt reduction is 4/3 x 40/21 = 160/63; 300 rpm/V on 24 V: 7200 rpm = 240 pi rad/s
  // at the motor, 240 pi x 63/160 = 296.88 rad/s at the joint.
  std::vector<design::Override> o;
  for (const char* s : {"motor.type=bldc", "motor.model=custom", "motor.kv=300rpm/V", "motor.torque_constant=0.0276N*m/A",
                        "motor.phase_resistance=0.1ohm", "motor.winding_convention=phase", "motor.pole_pairs=7",
                        "motor.continuous_current=10A", "driver.type=foc", "driver.model=FOC test inverter",
                        "driver.supply_voltage=24V", "driver.current_limit=12A", "driver.continuous_current=12A"})
    o.push_back(design::parse_override(s));
  const design::Design d = design::load_embedded_design(o);
  const BuiltRobot b = blue::check::build_robot(d);
  CHECK(b.actuators[0].motor.type == "bldc");
  CHECK(b.actuators[0].driver.name == "FOC test inverter");
  CHECK_THAT(no_load_joint_speed(b.actuators[0]), WithinRel(240.0 * M_PI * 63.0 / 160.0, 1e-12));
  CHECK(b.actuators[0].motor.continuous_current_basis == "stated");
}
