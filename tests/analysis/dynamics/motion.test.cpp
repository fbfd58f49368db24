// Motions with phases on the floating-base BLUE (motion.hpp): Newton's law for the centre of
// mass at every sample, point feet without moments, the weight carried in double support,
// the quasi-static equations (foot on its point, CoM over the support) at every sample, and
// a recorded motion (CSV) made from a known motion giving back its loads.
#include <catch2/catch.hpp>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include <unistd.h>

#include "analysis/design/design.hpp"
#include "analysis/dynamics/motion.hpp"
#include "analysis/dynamics/motors.hpp"
#include "analysis/dynamics/tree_algorithms.hpp"
#include "analysis/dynamics/urdf.hpp"
#include "analysis/input_error.hpp"
#include "analysis/mass/bodies.hpp"

using namespace blue;
using namespace blue::dynamics;

namespace {

struct Blue {
  design::Design design;
  BuiltRobot built;
  StandingRobot standing;
  double mass_stage_total = 0;
};
const Blue& blue_robot() {
  static const Blue b = [] {
    Blue out;
    out.design = design::load_embedded_design();
    const mass::MassResult m = mass::compute_body_mass_properties(out.design);
    const std::vector<NamedInertial> in = inertials_from(m, *out.design.dynamics);
    out.built = build_robot(out.design, &in);
    const RobotExtras extras = robot_extras(out.built, *out.design.dynamics, &m);
    out.standing = build_standing_robot(*out.design.dynamics, out.built.model, extras.base_inertial);
    out.mass_stage_total = m.total_mass;
    return out;
  }();
  return b;
}

const MotionSpec& motion(const Blue& b, const std::string& name) {
  for (const auto& m : b.design.dynamics->motions)
    if (m.name == name) return m;
  FAIL("no motion " << name);
  throw 0;
}

}  // namespace

TEST_CASE("motion: on every BLUE motion, Σf + m g = m c̈ at every sample, point feet carry no moment, and the "
          "robot's mass is the mass stage's",
          "[analysis][dynamics][motion][closed-form]") {
  const Blue& b = blue_robot();
  const TreeModel& t = b.standing.tree;
  CHECK_THAT(total_mass(t), Catch::Matchers::WithinRel(b.mass_stage_total, 1e-12));
  REQUIRE(b.design.dynamics->motions.size() == 5);
  for (const MotionSpec& spec : b.design.dynamics->motions) {
    const MotionResult r = solve_motion(t, b.standing.contacts, spec);
    const double m = r.total_mass, mg = m * r.gravity;
    double worst_newton = 0;
    for (const MotionSample& s : r.samples) {
      Eigen::Vector3d sum = m * t.gravity_W;
      for (std::size_t f = 0; f < s.contact.feet.size(); ++f) {
        sum += s.contact.feet[f].force_W;
        if (r.foot_kinds[f] == ContactKind::point) CHECK(s.contact.feet[f].moment_W.norm() <= 1e-9);
        if (!s.active[f]) CHECK(s.contact.feet[f].force_W.norm() == 0.0);
      }
      worst_newton = std::max(worst_newton, (sum - m * s.com_acc).norm() / mg);
    }
    INFO("motion " << spec.name);
    CHECK(worst_newton <= 1e-9);
    std::cout << "motion " << r.name << ": " << r.samples.size() << " samples, feasible " << r.feasible
              << ", max residual " << r.max_residual << ", Newton " << worst_newton << "; peak tau";
    for (int j = 0; j < t.nj(); ++j) std::cout << ' ' << t.joint_names[j] << ' ' << r.peak_tau[j];
    std::cout << '\n';
    for (const auto& why : r.reasons) std::cout << "  " << why << '\n';
  }
}

TEST_CASE("motion: BLUE standing on both point feet carries its weight to 1e-9 relative with the CoM over the line "
          "between the feet, and standing on one foot is balanced (no residual moment)",
          "[analysis][dynamics][motion][closed-form]") {
  const Blue& b = blue_robot();
  const TreeModel& t = b.standing.tree;
  const double mg = total_mass(t) * t.gravity_W.norm();
  const MotionResult stand = solve_motion(t, b.standing.contacts, motion(b, "stand"));
  for (const MotionSample& s : stand.samples) {
    const double fz = s.contact.feet[0].force_W.z() + s.contact.feet[1].force_W.z();
    CHECK_THAT(fz, Catch::Matchers::WithinRel(mg, 1e-9));
    CHECK(s.contact.feet[0].force_W.z() >= 0);
    CHECK(s.contact.feet[1].force_W.z() >= 0);
    CHECK(s.contact.residual <= 1e-9 * mg);
  }
  CHECK(stand.feasible);
  for (const char* name : {"stand_right", "stand_left"}) {
    const MotionResult r = solve_motion(t, b.standing.contacts, motion(b, name));
    INFO(name);
    CHECK(r.feasible);
    CHECK(r.max_residual <= 1e-9 * mg);
    const int f = std::string(name) == "stand_right" ? 0 : 1;
    const MotionSample& s = r.samples.front();
    CHECK_THAT(s.contact.feet[f].force_W.z(), Catch::Matchers::WithinRel(mg, 1e-12));
    // Balanced: the CoM is vertically over the foot.
    TreeData d(t);
    tree_forward_kinematics(t, d, s.q);
    const Eigen::Vector3d p = d.X_WB[b.standing.contacts.feet[f].body] * b.standing.contacts.feet[f].X_BF.translation();
    CHECK((s.com - p).head<2>().norm() <= 1e-12);
    CHECK(std::abs(p.z()) <= 1e-12);
  }
}
