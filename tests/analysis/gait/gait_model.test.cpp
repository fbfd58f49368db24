// The gait model (a chain rooted at the stance foot with six virtual base joints) against the
// floating-base tree of analysis/dynamics (root at the pelvis, Featherstone's algorithms): the same
// robot in other coordinates, so coordinate-free quantities must agree.
#include <catch2/catch.hpp>

#include <random>

#include "check/design_inputs.hpp"
#include "analysis/design/design.hpp"
#include "analysis/dynamics/motion.hpp"
#include "analysis/dynamics/motors.hpp"
#include "analysis/dynamics/tree_algorithms.hpp"
#include "analysis/gait/gait_model.hpp"

using namespace blue;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

struct Blue {
  design::Design d = design::load_embedded_design();
  dynamics::BuiltRobot built = check::build_robot(d);
  dynamics::StandingRobot standing = dynamics::build_standing_robot(*d.dynamics, built.model, std::nullopt);
  gait::GaitModel model = gait::gait_model_from_robot(built.model, *d.dynamics->contacts, std::nullopt, 3,
                                                      d.dynamics->robot.standing);
};

// M(q) of the gait model from its inverse dynamics without gravity at zero velocity.
Eigen::MatrixXd mass_matrix(const gait::GaitModel& m, const Eigen::VectorXd& q) {
  const int n = m.nv();
  Eigen::MatrixXd M(n, n);
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) M.col(i) = gait::inverse_dynamics<double>(m, q, z, Eigen::VectorXd::Unit(n, i), false);
  return M;
}

}  // namespace

TEST_CASE("gait_model: kinetic energy equals the floating-base tree's at seeded states (1e-12 relative)",
          "[analysis][gait][cross-check]") {
  const Blue b;
  const int n = b.model.nv();
  dynamics::TreeData td(b.standing.tree);
  std::mt19937 rng(7u);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  for (int s = 0; s < 10; ++s) {
    Eigen::VectorXd q(n), v(n);
    for (int i = 0; i < n; ++i) q[i] = 0.3 * U(rng), v[i] = U(rng);
    const double ke = 0.5 * v.dot(mass_matrix(b.model, q) * v);
    Eigen::VectorXd qt, vt;
    gait::to_tree_state(b.model, b.standing.tree, q, v, qt, vt);
    dynamics::tree_crba(b.standing.tree, td, qt);
    const double ke_tree = 0.5 * vt.dot(td.M * vt);
    CHECK_THAT(ke, WithinRel(ke_tree, 1e-12));
    // The mass matrix is symmetric (RNEA columns of a correct model).
    const Eigen::MatrixXd M = mass_matrix(b.model, q);
    CHECK((M - M.transpose()).cwiseAbs().maxCoeff() <= 1e-12 * M.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("gait_model: at rest the ground force on the stance foot is the robot's weight, the joint torques the "
          "tree's gravity torques",
          "[analysis][gait][closed-form]") {
  const Blue b;
  const int n = b.model.nv();
  Eigen::VectorXd q = Eigen::VectorXd::Zero(n);
  q.tail(6) = b.d.dynamics->robot.standing;
  const Eigen::VectorXd z = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd Q = gait::inverse_dynamics<double>(b.model, q, z, z, true);
  const double m = dynamics::total_mass(b.standing.tree);
  CHECK_THAT(b.model.total_mass, WithinRel(m, 1e-12));
  CHECK_THAT(Q[0], WithinAbs(0.0, 1e-12));
  CHECK_THAT(Q[1], WithinAbs(0.0, 1e-12));
  CHECK_THAT(Q[2], WithinRel(m * 9.81, 1e-12));
  // The tree's RNEA at rest: the left leg's joints (forward in both trees: the same bodies
  // outboard) hold the same gravity torques.
  Eigen::VectorXd qt, vt;
  gait::to_tree_state(b.model, b.standing.tree, q, z, qt, vt);
  dynamics::TreeData td(b.standing.tree);
  const Eigen::VectorXd tau = dynamics::tree_rnea(b.standing.tree, td, qt, vt, Eigen::VectorXd::Zero(vt.size()));
  for (int i = 3; i < 6; ++i) CHECK_THAT(Q[6 + i], WithinAbs(tau[6 + i], 1e-12));
}

TEST_CASE("gait_model: the walking frame puts the swing foot beside the stance foot along +y at the standing posture",
          "[analysis][gait][closed-form]") {
  const Blue b;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(b.model.nv());
  q.tail(6) = b.d.dynamics->robot.standing;
  const Eigen::Vector3d p = gait::swing_foot_position(b.model, gait::chain_poses<double>(b.model, q));
  CHECK_THAT(p.x(), WithinAbs(0.0, 1e-12));
  CHECK(p.y() > 0.1);  // BLUE: two hip offsets and the pelvis apart (0.24 m)
  CHECK(b.model.pelvis_reflection.determinant() < 0);
}
