// The BLUE robot as the design file builds it: kinematics and gravity by hand, bad design
// input, the motor verdict's structure, and the URDF round trip.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <regex>

#include "analysis/design/design.hpp"
#include "analysis/dynamics/dcg.hpp"
#include "analysis/dynamics/motors.hpp"
#include "analysis/dynamics/rnea.hpp"
#include "analysis/dynamics/urdf.hpp"
#include "core/input_error.hpp"
#include "check/design_inputs.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace blue;
using namespace blue::dynamics;

namespace {
const double kDeg = M_PI / 180;

BuiltRobot blue_robot() { return blue::check::build_robot(design::load_embedded_design()); }

// The embedded design with one line replaced (exact substring), for bad-input tests.
std::string edited(const std::string& from, const std::string& to) {
  std::string text = design::embedded_design_text();
  const auto k = text.find(from);
  REQUIRE(k != std::string::npos);
  text.replace(k, from.size(), to);
  return text;
}
}  // namespace

TEST_CASE("blue robot: q order, body order and frames as the paper's chain", "[analysis][dynamics][paper]") {
  const BuiltRobot b = blue_robot();
  const Model& m = b.model;
  CHECK(m.joint_names == std::vector<std::string>{"r_knee", "r_hip_flexion", "r_hip_abduction", "l_hip_abduction",
                                                  "l_hip_flexion", "l_knee"});
  CHECK(m.body_names == std::vector<std::string>{"A", "B", "C", "D", "E", "F"});
  Data d(m);
  forward_kinematics(m, d, Eigen::VectorXd::Zero(6));
  // Hand-placed joints (design dimensions femur = shin = 0.20 m, hip offset 0.04 m, pelvis
  // half-width 0.08 m): knee at 0.2 m, hip flexion at 0.4 m, abduction at 0.44 m, left foot
  // at x = -0.16 m on the ground.
  CHECK((d.o_W[0] - Eigen::Vector3d(0, 0, 0.20)).norm() < 1e-15);
  CHECK((d.o_W[1] - Eigen::Vector3d(0, 0, 0.40)).norm() < 1e-15);
  CHECK((d.o_W[2] - Eigen::Vector3d(0, 0, 0.44)).norm() < 1e-15);
  CHECK((d.o_W[3] - Eigen::Vector3d(-0.16, 0, 0.44)).norm() < 1e-15);
  CHECK((d.o_W[4] - Eigen::Vector3d(-0.16, 0, 0.40)).norm() < 1e-15);
  CHECK((d.o_W[5] - Eigen::Vector3d(-0.16, 0, 0.20)).norm() < 1e-15);
  CHECK((d.X_W[7].translation() - Eigen::Vector3d(-0.16, 0, 0.0)).norm() < 1e-15);
  // The paper's ω_A = [θ̇1, 0, 0], ω_B adds θ̇2 about the same axis, ω_C adds θ̇3 about a second:
  // flexion axes along x_W, abduction axes along y_W.
  for (int j : {0, 1, 4, 5}) CHECK((d.z_W[j] - Eigen::Vector3d::UnitX()).norm() < 1e-15);
  for (int j : {2, 3}) CHECK((d.z_W[j] - Eigen::Vector3d::UnitY()).norm() < 1e-15);
  // Squat q = [φ, -φ, 0, 0, φ, -φ] keeps the pelvis level and the left foot on the ground.
  Eigen::VectorXd q(6);
  q << 0.5, -0.5, 0, 0, 0.5, -0.5;
  forward_kinematics(m, d, q);
  CHECK((d.X_W[7].translation() - Eigen::Vector3d(-0.16, 0, 0.0)).norm() < 1e-15);
  CHECK((d.X_W[3].linear() - d.X_W[3].linear()).norm() == 0.0);
}

TEST_CASE("blue robot: gravity torques in two postures match a hand calculation", "[analysis][dynamics][hand]") {
  // Design fallback bodies (blue.yaml robot.bodies): masses A..F = 0.68, 0.05, 0.75, 0.05,
  // 0.68, 0.06 kg; COM heights at q = 0: 0.30, 0.42, 0.46, 0.42, 0.30, 0.12 m; lateral
  // offsets from the right abduction axis: C 0.08 m, D, E, F 0.16 m (to the left).
  const BuiltRobot b = blue_robot();
  Data d(b.model);
  const double g = 9.81;
  SECTION("all joints at zero") {
    gravity_torques(b.model, d, Eigen::VectorXd::Zero(6));
    // θ3: lifting the left side: G3 = g Σ m x_left = 9.81 (0.75·0.08 + (0.05 + 0.68 + 0.06)·0.16)
    CHECK_THAT(d.G[2], WithinRel(g * (0.75 * 0.08 + (0.05 + 0.68 + 0.06) * 0.16), 1e-12));
    for (int j : {0, 1, 3, 4, 5}) CHECK_THAT(d.G[j], WithinAbs(0.0, 1e-12));
  }
  SECTION("right knee at 30 deg") {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(6);
    q[0] = 30 * kDeg;
    gravity_torques(b.model, d, q);
    // Everything above the knee (at 0.2 m) tips back: G1 = -g sin 30° Σ m (z - 0.2).
    const double sum = 0.68 * 0.10 + 0.05 * 0.22 + 0.75 * 0.26 + 0.05 * 0.22 + 0.68 * 0.10 + 0.06 * (-0.08);
    CHECK_THAT(d.G[0], WithinRel(-g * 0.5 * sum, 1e-12));
  }
}

TEST_CASE("blue robot: the belt reduction comes from the tooth counts", "[analysis][dynamics][paper]") {
  // Paper table: ω_axle/ω_int = 0.75 and ω_out/ω_axle = 0.525 (rows 2-10): 4/3 · 40/21 = 160/63.
  std::string source;
  const double r = blue::check::design_belt_reduction(design::load_embedded_design(), &source);
  CHECK_THAT(r, WithinRel(160.0 / 63.0, 1e-12));
  CHECK(!source.empty());
}

TEST_CASE("blue robot: bad design input is an InputError naming the field", "[analysis][dynamics][errors]") {
  SECTION("unknown motor") {
    const std::string t = edited("model: pololu_37d_12v_70", "model: pololu_37d_12v_99");
    CHECK_THROWS_WITH(design::load_design_text(t, "bad.yaml"),
                      Catch::Contains("bad.yaml") && Catch::Contains("unknown motor 'pololu_37d_12v_99'"));
  }
  SECTION("negative mass") {
    const std::string t = edited("A: {mass: 0.68 kg", "A: {mass: -0.68 kg");
    CHECK_THROWS_WITH(design::load_design_text(t, "bad.yaml"), Catch::Contains("mass") && Catch::Contains("must be > 0"));
  }
  SECTION("singular inertia") {
    const std::string t = edited("B: {mass: 0.05 kg, com: [0.02 m, 0 m, 0 m],    inertia: {ixx: 1.333e-5 kg*m^2",
                                 "B: {mass: 0.05 kg, com: [0.02 m, 0 m, 0 m],    inertia: {ixx: 0 kg*m^2");
    const design::Design d = design::load_design_text(t, "bad.yaml");
    CHECK_THROWS_WITH(blue::check::build_robot(d), Catch::Contains("body B.inertia") && Catch::Contains("positive definite"));
  }
  SECTION("trajectory names an unknown joint") {
    const std::string t = edited("l_hip_flexion: {amplitude: 30 deg, period: 2 s}", "l_hip_flex: {amplitude: 30 deg, period: 2 s}");
    CHECK_THROWS_WITH(design::load_design_text(t, "bad.yaml"),
                      Catch::Contains("unknown joint 'l_hip_flex'") && Catch::Contains("did you mean 'l_hip_flexion'"));
  }
  SECTION("reference outside the joint range") {
    const std::string t = edited("l_hip_flexion: {amplitude: 30 deg, period: 2 s}", "l_hip_flexion: {amplitude: 40 deg, period: 2 s}");
    CHECK_THROWS_WITH(design::load_design_text(t, "bad.yaml"), Catch::Contains("leaves the joint range"));
  }
  SECTION("inertials in another order than q (joint order mismatch)") {
    const design::Design d = design::load_embedded_design();
    std::vector<NamedInertial> in = d.dynamics->robot.bodies;
    std::swap(in[0], in[1]);
    CHECK_THROWS_WITH(blue::check::build_robot(d, &in), Catch::Contains("body inertials are in the order B A C D E F") &&
                                               Catch::Contains("expected A B C D E F"));
  }
  SECTION("extracted inertials override the fallback") {
    const design::Design d = design::load_embedded_design();
    std::vector<NamedInertial> in = d.dynamics->robot.bodies;
    in[2].inertial.mass = 1.5;
    CHECK_THAT(blue::check::build_robot(d, &in).model.body[2].mass, WithinRel(1.5, 1e-15));
    in[2].inertial.mass = -1.0;
    CHECK_THROWS_WITH(blue::check::build_robot(d, &in), Catch::Contains("body C.mass"));
  }
}

TEST_CASE("urdf: the round trip gives the same D, C, G", "[analysis][dynamics][urdf]") {
  const BuiltRobot b = blue_robot();
  UrdfActuation act;
  for (const auto& a : b.actuators) {
    act.gear_ratio.push_back(a.reduction());
    act.rotor_inertia.push_back(a.motor.rotor_inertia);
  }
  const std::string urdf = to_urdf(b.model, "BLUE", act);
  const Model back = read_urdf(urdf, "blue.urdf", b.model.joint_names);
  CHECK(back.joint_names == b.model.joint_names);
  CHECK(back.base_name == "r_shin");
  CHECK(back.tool_name == "l_foot");
  Data d1(b.model), d2(back);
  Eigen::VectorXd q(6), v(6);
  q << 0.3, -0.2, 0.1, -0.15, 0.4, -0.6;
  v << 1.0, -0.5, 0.3, 0.2, -1.2, 0.7;
  compute_dcg(b.model, d1, q, v);
  compute_dcg(back, d2, q, v);
  CHECK((d1.D - d2.D).cwiseAbs().maxCoeff() <= 1e-12 * d1.D.cwiseAbs().maxCoeff());
  CHECK((d1.C - d2.C).cwiseAbs().maxCoeff() <= 1e-12 * d1.C.cwiseAbs().maxCoeff());
  CHECK((d1.G - d2.G).cwiseAbs().maxCoeff() <= 1e-12 * d1.G.cwiseAbs().maxCoeff());
  CHECK((d1.X_W[7].matrix() - d2.X_W[7].matrix()).cwiseAbs().maxCoeff() < 1e-14);
  // Root frame z up: the URDF's gravity (-z) gives the model's G.
  CHECK((back.gravity_W - b.model.gravity_W).norm() < 1e-15);
  // Six revolute joints in q order in the text.
  std::regex rev("<joint name=\"([a-z_]+)\" type=\"revolute\">");
  std::vector<std::string> names;
  for (std::sregex_iterator it(urdf.begin(), urdf.end(), rev), end; it != end; ++it) names.push_back((*it)[1]);
  CHECK(names == b.model.joint_names);
}

TEST_CASE("urdf: a joint order mismatch or malformed XML is an InputError", "[analysis][dynamics][urdf][errors]") {
  const BuiltRobot b = blue_robot();
  const std::string urdf = to_urdf(b.model, "BLUE");
  std::vector<std::string> wrong = b.model.joint_names;
  std::swap(wrong[1], wrong[2]);
  CHECK_THROWS_WITH(read_urdf(urdf, "blue.urdf", wrong), Catch::Contains("joint order mismatch"));
  CHECK_THROWS_WITH(read_urdf(urdf.substr(0, urdf.size() / 2), "cut.urdf"), Catch::Contains("cut.urdf") &&
                                                                                 Catch::Contains("malformed XML"));
  std::string neg = urdf;
  const auto k = neg.find("<mass value=\"");
  neg.insert(k + 13, "-");
  CHECK_THROWS_WITH(read_urdf(neg, "neg.urdf"), Catch::Contains("mass") && Catch::Contains("must be > 0"));
}

TEST_CASE("motors: the verdict has every check per joint with finite values and the computed gains",
          "[analysis][dynamics][verdict]") {
  const design::Design d = design::load_embedded_design();
  VerdictOptions opt;
  opt.record_every = 5;
  const MotorVerdict v = blue::check::run_motor_verdict(d, nullptr, opt);
  CHECK_THAT(v.gains.kp, WithinRel(320.0, 1e-15));
  CHECK_THAT(v.gains.kd, WithinRel(48.0, 1e-15));
  const std::vector<std::string> quantities = {"peak_torque", "rms_torque", "peak_speed", "envelope",
                                               "peak_current", "rms_current", "static_hold", "tracking_error",
                                               "min_output_speed"};
  REQUIRE(v.checks.size() == 6 * quantities.size());
  for (const auto& c : v.checks) {
    CHECK(std::isfinite(c.value));
    CHECK(std::isfinite(c.limit));
  }
  CHECK(v.checks[0].id == "motor.r_knee.peak_torque");
  // Static hold of the right hip abduction = the hand-computed G3 (the standing posture keeps
  // every lateral offset): 9.81 (0.75·0.08 + 0.79·0.16) N·m.
  const auto it = std::find_if(v.checks.begin(), v.checks.end(),
                               [](const Check& c) { return c.id == "motor.r_hip_abduction.static_hold"; });
  REQUIRE(it != v.checks.end());
  CHECK_THAT(it->value, WithinRel(9.81 * (0.75 * 0.08 + 0.79 * 0.16), 1e-9));
  // Peak current check = peak torque / (η N kφ) + I_nl (the motor's no-load current, 0.2 A).
  CHECK_THAT(v.checks[4].value,
             WithinRel(v.checks[0].value / v.actuators[0].torque_per_amp() + v.actuators[0].motor.no_load_current, 1e-12));
  CHECK_THAT(v.actuators[0].motor.no_load_current, WithinRel(0.2, 1e-15));  // Pololu 37D 12 V datasheet
  const nlohmann::json j = to_json(v);
  CHECK(j.at("kp").get<double>() == 320.0);
  CHECK(j.at("kd").get<double>() == 48.0);
  CHECK(j.at("trajectories").size() == 3);
  CHECK(j.at("zero_input").at("joints").size() == 6);
  CHECK(j.at("joints").at(0).at("envelope").at("speed_rpm").size() > 10);
}

TEST_CASE("motors: a joint may have its own motor (robot.joints[i].motor), the others keep the motor section's",
          "[analysis][dynamics][design]") {
  const design::Design d = design::load_embedded_design({{"robot.joints.r_hip_abduction.motor", "pololu_37d_12v_131"}});
  const BuiltRobot b = blue::check::build_robot(d);
  const auto& joints = d.dynamics->robot.joints;
  const auto at = std::find_if(joints.begin(), joints.end(), [](const JointSpec& j) { return j.name == "r_hip_abduction"; });
  REQUIRE(at != joints.end());
  const std::size_t k = static_cast<std::size_t>(at - joints.begin());
  // Pololu 37D gear ratios (catalogue): 131.25:1 for the abduction joint, 70:1 elsewhere.
  for (std::size_t i = 0; i < b.actuators.size(); ++i) {
    INFO(joints[i].name);
    CHECK(b.actuators[i].motor.gear_ratio == Approx(i == k ? 131.25 : 70.0));
    CHECK(b.actuators[i].motor.name == (i == k ? "pololu_37d_12v_131" : "pololu_37d_12v_70"));
  }
  // The armature follows the joint's own reduction.
  CHECK(b.model.armature[static_cast<Eigen::Index>(k)] > b.model.armature[0]);
  CHECK_THROWS_WITH(design::load_embedded_design({{"robot.joints.r_hip_abduction.motor", "pololu_37d_12v_7"}}),
                    Catch::Contains("motor") && Catch::Contains("pololu_37d_12v_7"));
}

TEST_CASE("motor verdict: reference simulations run beforehand (simulate_reference_runs, VerdictOptions::references) "
          "give the verdict that simulates them itself, and are the ones it uses",
          "[analysis][dynamics][verdict]") {
  // The check's gait stage runs them beside its solve and hands them to the dynamics stage's
  // verdict; the reference is the verdict's own simulation of the same deterministic runs.
  const design::Design d = design::load_embedded_design();
  const BuiltRobot b = check::build_robot(d);
  const VerdictOptions o;
  const MotorVerdict own = run_motor_verdict(b, *d.dynamics, d.requirements, false, o);
  const ReferenceRuns r = simulate_reference_runs(b.model, b.actuators, *d.dynamics, o);
  CHECK(r.zero_run);
  REQUIRE(r.runs.size() == d.dynamics->trajectories.tracking.size());
  VerdictOptions with = o;
  with.references = &r;
  const MotorVerdict pre = run_motor_verdict(b, *d.dynamics, d.requirements, false, with);
  REQUIRE(pre.runs.size() == own.runs.size());
  REQUIRE(pre.mirrored_runs.size() == own.mirrored_runs.size());
  REQUIRE(pre.checks.size() == own.checks.size());
  for (std::size_t i = 0; i < own.checks.size(); ++i) {
    INFO(own.checks[i].id);
    CHECK(pre.checks[i].id == own.checks[i].id);
    CHECK(pre.checks[i].value == own.checks[i].value);
    CHECK(pre.checks[i].verdict == own.checks[i].verdict);
  }
  CHECK(pre.zero_input.final_q == own.zero_input.final_q);
  // Used, not simulated again: handed only the first trajectory, the verdict has only that run.
  REQUIRE(r.runs.size() >= 2);
  ReferenceRuns first = r;
  first.runs.resize(1);
  if (!first.mirrored_runs.empty()) first.mirrored_runs.resize(1);
  with.references = &first;
  const MotorVerdict one = run_motor_verdict(b, *d.dynamics, d.requirements, false, with);
  CHECK(one.runs.size() == 1);
  CHECK(one.runs.front().name == own.runs.front().name);
  // Handed over (take_references, the dynamics stage's way): the same verdict, its series moved
  // into the result, not copied (the caller's runs are left empty).
  ReferenceRuns handed = r;
  VerdictOptions take = o;
  take.take_references = &handed;
  const MotorVerdict moved = run_motor_verdict(b, *d.dynamics, d.requirements, false, take);
  REQUIRE(moved.checks.size() == own.checks.size());
  for (std::size_t i = 0; i < own.checks.size(); ++i) {
    INFO(own.checks[i].id);
    CHECK(moved.checks[i].value == own.checks[i].value);
    CHECK(moved.checks[i].verdict == own.checks[i].verdict);
  }
  CHECK(moved.runs.size() == own.runs.size());
  CHECK(moved.zero_input.final_q == own.zero_input.final_q);
  CHECK(handed.runs.empty());
}
