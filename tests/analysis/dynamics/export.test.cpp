// The robot files blue writes (URDF, MJCF) carry the robot `blue check` analyses: every body of
// the mass stage, and the reflected rotor inertia of the dynamics Model. Built through the path
// `blue check` uses (mass stage -> inertials_from -> build_robot -> robot_extras).
#include <catch2/catch.hpp>

#include <map>
#include <regex>

#include "analysis/design/design.hpp"
#include "analysis/dynamics/mjcf.hpp"
#include "analysis/dynamics/motors.hpp"
#include "analysis/dynamics/urdf.hpp"
#include "core/input_error.hpp"
#include "analysis/mass/bodies.hpp"
#include "check/design_inputs.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace blue;
using namespace blue::dynamics;

namespace {

struct Exported {
  mass::MassResult mass;
  BuiltRobot robot;
  RobotExtras extras;
};

// The embedded BLUE design as `blue check` exports it (mass stage without the optimized shin).
Exported blue_exported() {
  const design::Design d = design::load_embedded_design();
  Exported e;
  e.mass = blue::check::compute_body_mass_properties(d);
  const std::vector<NamedInertial> in = inertials_from(e.mass, *d.dynamics);
  e.robot = blue::check::build_robot(d, &in);
  e.extras = robot_extras(e.robot, *d.dynamics, &e.mass);
  return e;
}

// Every value of `attr` in elements named `element`, in text order.
std::vector<double> values(const std::string& text, const std::string& element, const std::string& attr) {
  std::vector<double> v;
  const std::regex re("<" + element + "\\b[^>]*\\b" + attr + "=\"([^\"]+)\"");
  for (std::sregex_iterator it(text.begin(), text.end(), re), end; it != end; ++it) v.push_back(std::stod((*it)[1]));
  return v;
}

}  // namespace

TEST_CASE("urdf: the exported robot's total mass equals the mass stage's, the stance shin included",
          "[analysis][dynamics][urdf][regression]") {
  const Exported e = blue_exported();
  const std::string urdf = to_urdf(e.robot.model, "BLUE", e.extras);
  // Independent of the writer's bookkeeping: sum every <mass value> in the text.
  const std::vector<double> masses = values(urdf, "mass", "value");
  CHECK(masses.size() == 7);  // r_shin and A..F
  double total = 0;
  for (double m : masses) total += m;
  CHECK_THAT(total, WithinAbs(e.mass.total_mass, 1e-9));
  CHECK_THAT(exported_mass(e.robot.model, e.extras), WithinAbs(e.mass.total_mass, 1e-9));
  // The massless root link world, then the stance shin with its own inertial, fixed at X_W0.
  CHECK(urdf.find("<link name=\"world\"/>") != std::string::npos);
  CHECK(std::regex_search(urdf, std::regex("<joint name=\"r_shin_fixed\" type=\"fixed\">\\s*<parent link=\"world\"/>"
                                           "\\s*<child link=\"r_shin\"/>")));
  const mass::BodyResult* shin = e.mass.find("r_shin");
  REQUIRE(shin != nullptr);
  REQUIRE(e.extras.base_inertial);
  CHECK(e.extras.base_inertial->mass == shin->mp.mass);
  CHECK(std::regex_search(urdf, std::regex("<link name=\"r_shin\">\\s*<inertial>")));
  // Without the mass stage the base stays massless and the file carries only the moving bodies.
  const RobotExtras bare = robot_extras(e.robot, *design::load_embedded_design().dynamics);
  CHECK_FALSE(bare.base_inertial);
  CHECK(values(to_urdf(e.robot.model, "BLUE", bare), "mass", "value").size() == 6);
}

TEST_CASE("urdf: the re-read robot keeps r_shin as its base and the rotors' N^2 J_m as armature",
          "[analysis][dynamics][urdf]") {
  const Exported e = blue_exported();
  const Model& m = e.robot.model;
  const std::string urdf = to_urdf(m, "BLUE", e.extras);
  const Model back = read_urdf(urdf, "blue.urdf", m.joint_names);
  CHECK(back.base_name == "r_shin");
  // Drake reads drake:gear_ratio and drake:rotor_inertia from /robot/transmission/actuator.
  const std::vector<double> N = values(urdf, "drake:gear_ratio", "value");
  const std::vector<double> J = values(urdf, "drake:rotor_inertia", "value");
  REQUIRE(N.size() == 6);
  REQUIRE(J.size() == 6);
  for (int i = 0; i < 6; ++i) {
    CHECK_THAT(N[i], WithinRel(e.robot.actuators[i].reduction(), 1e-15));
    CHECK_THAT(N[i] * N[i] * J[i], WithinRel(m.armature[i], 1e-14));
    CHECK_THAT(back.armature[i], WithinRel(m.armature[i], 1e-14));
    CHECK(m.armature[i] > 0.05);  // the 0.0948 kg*m^2 the dynamics stage puts on the diagonal of D
  }
  CHECK(std::regex_search(urdf, std::regex("<actuator name=\"r_knee_motor\">\\s*<mechanicalReduction>")));
}

TEST_CASE("urdf: extras that do not fit the model are an InputError naming the joint", "[analysis][dynamics][urdf][errors]") {
  const Exported e = blue_exported();
  const Model& m = e.robot.model;
  RobotExtras x = e.extras;
  x.gear_ratio.pop_back();
  CHECK_THROWS_WITH(to_urdf(m, "BLUE", x), Catch::Contains("expected 6 gear ratios"));
  x = e.extras;
  x.rotor_inertia[2] *= 2;
  CHECK_THROWS_WITH(to_urdf(m, "BLUE", x), Catch::Contains("r_hip_abduction") && Catch::Contains("armature"));
  x = e.extras;
  x.gear_ratio[0] = 0;
  CHECK_THROWS_WITH(to_mjcf(m, "BLUE", x), Catch::Contains("r_knee.gear_ratio") && Catch::Contains("must be > 0"));
  x = e.extras;
  x.base_inertial->mass = -1;
  CHECK_THROWS_WITH(to_urdf(m, "BLUE", x), Catch::Contains("base inertial") && Catch::Contains("mass"));
  Model w = m;
  w.tool_name = "world";
  CHECK_THROWS_WITH(to_urdf(w, "BLUE", e.extras), Catch::Contains("'world'"));
  CHECK_THROWS_WITH(to_mjcf(m, "BLUE", e.extras, MjcfOptions{0.0}), Catch::Contains("timestep"));
}

TEST_CASE("mjcf: joints carry armature N^2 J_m, damping and range, and motors the reduction and the stall torque",
          "[analysis][dynamics][mjcf]") {
  const Exported e = blue_exported();
  const Model& m = e.robot.model;
  const std::string x = to_mjcf(m, "BLUE", e.extras, MjcfOptions{0.001});
  const std::vector<double> armature = values(x, "joint", "armature");
  const std::vector<double> damping = values(x, "joint", "damping");
  const std::vector<double> gear = values(x, "motor", "gear");
  REQUIRE(armature.size() == 6);
  REQUIRE(damping.size() == 6);
  REQUIRE(gear.size() == 6);
  double mass = 0;
  for (double v : values(x, "inertial", "mass")) mass += v;
  CHECK_THAT(mass, WithinAbs(e.mass.total_mass, 1e-9));
  const std::regex range("<joint name=\"([a-z_]+)\"[^>]*limited=\"true\" range=\"([^ \"]+) ([^\"]+)\"");
  std::map<std::string, std::pair<double, double>> ranges;
  for (std::sregex_iterator it(x.begin(), x.end(), range), end; it != end; ++it)
    ranges[(*it)[1]] = {std::stod((*it)[2]), std::stod((*it)[3])};
  const std::regex ctrl("<motor name=\"[a-z_]+\" joint=\"[a-z_]+\"[^>]*ctrlrange=\"([^ ]+) ([^\"]+)\"");
  std::vector<double> ctrl_hi;
  for (std::sregex_iterator it(x.begin(), x.end(), ctrl), end; it != end; ++it) ctrl_hi.push_back(std::stod((*it)[2]));
  REQUIRE(ctrl_hi.size() == 6);
  for (int i = 0; i < 6; ++i) {
    const Actuator& a = e.robot.actuators[i];
    CHECK_THAT(armature[i], WithinRel(a.reduction() * a.reduction() * a.motor.rotor_inertia, 1e-14));
    CHECK_THAT(damping[i], WithinRel(m.damping[i], 1e-15));
    CHECK_THAT(gear[i], WithinRel(a.reduction(), 1e-15));
    // MuJoCo applies gear * ctrl at the joint: the largest joint torque is the stall torque at
    // the driver's current limit, η N kφ I_lim when that limit binds (actuator.hpp).
    CHECK_THAT(gear[i] * ctrl_hi[i], WithinRel(stall_joint_torque(a), 1e-14));
    CHECK_THAT(ranges.at(m.joint_names[i]).first, WithinRel(m.limit[i].lower, 1e-15));
    CHECK_THAT(ranges.at(m.joint_names[i]).second, WithinRel(m.limit[i].upper, 1e-15));
  }
  CHECK(x.find("<site name=\"l_foot\"") != std::string::npos);
  CHECK(x.find("gravity=\"0 0 -9.81") != std::string::npos);
}

TEST_CASE("mjcf: a floating base needs the stance body's inertia and a root body inside the chain",
          "[analysis][dynamics][mjcf][errors]") {
  const Exported e = blue_exported();
  const Model& m = e.robot.model;
  MjcfOptions opt;
  opt.floating_base = true;
  const std::string x = to_mjcf(m, "BLUE", e.extras, opt);
  CHECK(std::regex_search(x, std::regex("<body name=\"C\"[^>]*>\\s*<freejoint name=\"floating_base\"/>")));
  CHECK(values(x, "geom", "size").size() == 3);  // the ground plane and two foot spheres
  RobotExtras bare = e.extras;
  bare.base_inertial.reset();
  CHECK_THROWS_WITH(to_mjcf(m, "BLUE", bare, opt), Catch::Contains("--floating-base") && Catch::Contains("r_shin"));
  opt.root_body = 7;
  CHECK_THROWS_WITH(to_mjcf(m, "BLUE", e.extras, opt), Catch::Contains("root_body = 7"));
  opt.root_body = -1;
  opt.foot_radius = 0;
  CHECK_THROWS_WITH(to_mjcf(m, "BLUE", e.extras, opt), Catch::Contains("foot_radius"));
}

TEST_CASE("mjcf: the contact softness is written on the feet and the ground only when stated, and a time constant "
          "under 2 timesteps is refused",
          "[analysis][dynamics][mjcf][errors]") {
  const Exported e = blue_exported();
  const Model& m = e.robot.model;
  MjcfOptions opt;
  opt.floating_base = true;
  CHECK(values(to_mjcf(m, "BLUE", e.extras, opt), "geom", "solref").empty());  // default: MuJoCo's own
  opt.timestep = 2e-4;
  opt.contact_time_constant = 0.002;
  opt.contact_solimp = {0.99, 0.999, 1e-4, 0.5, 2};
  const std::string x = to_mjcf(m, "BLUE", e.extras, opt);
  CHECK(values(x, "geom", "solref") == std::vector<double>{0.002, 0.002, 0.002});  // ground, two feet
  CHECK(values(x, "geom", "solimp") == std::vector<double>{0.99, 0.99, 0.99});
  opt.contact_time_constant = 3e-4;
  CHECK_THROWS_WITH(to_mjcf(m, "BLUE", e.extras, opt),
                    Catch::Contains("mjcf.contact_time_constant") && Catch::Contains("2 timesteps"));
  opt.contact_time_constant = 0.002;
  opt.contact_solimp[0] = 1.5;
  CHECK_THROWS_WITH(to_mjcf(m, "BLUE", e.extras, opt), Catch::Contains("contact_solimp"));
}
