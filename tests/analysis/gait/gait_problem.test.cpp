// One BLUE walking step by trapezoidal collocation and IPOPT, checked on the solution itself
// (dynamics, contact, periodicity, touchdown), against the impact map of analysis/dynamics, and
// by replaying its CSV through the contact inverse dynamics of motion.hpp (source: csv).
// A small problem (11 knots) so that it runs in seconds; the design's fallback inertials (no mass
// stage): the stance shin r_shin is then massless (the left shin is not), so the two legs differ by
// 0.06 kg; periodicity through the mirror is a condition on the states and holds all the same.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>

#include "analysis/design/design.hpp"
#include "analysis/dynamics/impact.hpp"
#include "analysis/dynamics/motion.hpp"
#include "analysis/dynamics/motors.hpp"
#include "analysis/gait/gait_output.hpp"
#include "analysis/gait/gait_problem.hpp"

using namespace blue;
using Catch::Matchers::WithinAbs;

namespace {

struct Solved {
  design::Design d = design::load_embedded_design();
  dynamics::BuiltRobot built = dynamics::build_robot(d);
  dynamics::StandingRobot standing = dynamics::build_standing_robot(*d.dynamics, built.model, std::nullopt);
  gait::GaitProblem problem;
  gait::GaitResult r;
  Solved() {
    REQUIRE(!d.dynamics->gaits.empty());
    gait::GaitSpec g = d.dynamics->gaits.front();
    g.knots = 11;
    problem = gait::make_gait_problem(*d.dynamics, built, std::nullopt, g);
    r = gait::solve_gait(problem);
    std::cout << "gait " << g.name << " (11 knots): " << r.status << ", " << r.iterations << " iterations, " << r.seconds
              << " s, violation " << r.constraint_violation << ", cost " << r.cost << " N^2 m^2 s, dynamics residual "
              << r.max_dynamics_residual << ", periodicity " << r.max_periodicity_error << "\n  peak |tau| [N m]: "
              << r.peak_tau.transpose() << "\n  stall [N m]:       " << r.stall_torque.transpose() << '\n';
  }
};

const Solved& solved() {
  static const Solved s;
  return s;
}

}  // namespace

TEST_CASE("gait_problem: BLUE's default walk converges and its knots satisfy the dynamics, the contact, the "
          "periodicity and the touchdown (1e-6)",
          "[analysis][gait][solution]") {
  const Solved& s = solved();
  const gait::GaitResult& r = s.r;
  REQUIRE(r.converged);
  CHECK(r.constraint_violation <= 1e-6);
  // M a + h = S'tau + J'lambda at every knot [N, N*m].
  CHECK(r.max_dynamics_residual <= 1e-6);
  // Unilateral and inside the cone |f_xy| <= mu f_z at every knot [N].
  CHECK(r.min_normal_force >= 0.0);
  CHECK(r.min_friction_margin >= -1e-6);
  // The mirrored post-impact state is the initial one [rad, rad/s].
  CHECK(r.max_periodicity_error <= 1e-6);
  // Touchdown at the step length on the floor, the swing foot above the floor and clear at mid-step [m].
  CHECK(r.touchdown_error <= 1e-6);
  CHECK(r.min_swing_height >= -1e-6);
  CHECK(r.mid_swing_height >= s.problem.spec.clearance - 1e-6);
  for (int i = 0; i < s.problem.model.nj(); ++i) CHECK(r.peak_tau[i] <= r.stall_torque[i] * (1 + 1e-6));
}

TEST_CASE("gait_problem: the impact at touchdown is analysis/dynamics' impact map (impulse and joint speed jumps to 1e-6)",
          "[analysis][gait][cross-check]") {
  const Solved& s = solved();
  const gait::GaitResult& r = s.r;
  REQUIRE(r.converged);
  const int N = static_cast<int>(r.t.size());
  Eigen::VectorXd qt, vt;
  gait::to_tree_state(s.problem.model, s.standing.tree, r.q.row(N - 1).transpose(), r.v.row(N - 1).transpose(), qt, vt);
  dynamics::TreeData td(s.standing.tree);
  const int swing = s.standing.contacts.index(s.problem.model.swing_foot);
  std::vector<bool> active(s.standing.contacts.feet.size(), false);
  active[swing] = true;
  const dynamics::ImpactResult im = dynamics::impact_map(s.standing.tree, td, s.standing.contacts, active, qt, vt);
  for (int i = 0; i < 3; ++i) CHECK_THAT(im.impulse_W[swing][i], WithinAbs(r.impulse[i], 1e-6));
  for (int i = 0; i < 6; ++i) CHECK_THAT(im.joint_speed_jump[i], WithinAbs(r.v_plus[6 + i] - r.v(N - 1, 6 + i), 1e-6));
  CHECK(im.feasible);
}

TEST_CASE("gait_problem: the CSV replayed as a recorded motion gives the gait's joint torques (within 5 % of the "
          "largest stall torque)",
          "[analysis][gait][replay]") {
  const Solved& s = solved();
  const gait::GaitResult& r = s.r;
  REQUIRE(r.converged);
  namespace fs = std::filesystem;
  const fs::path path = fs::temp_directory_path() / "blue_gait_replay_test.csv";
  const double period = 0.001;
  { std::ofstream(path) << gait::gait_csv(r, s.problem.model, s.standing.tree, s.standing.contacts, period); }
  dynamics::MotionSpec ms;
  ms.name = "replay";
  ms.source = dynamics::MotionSource::csv;
  ms.csv_path = path.string();
  ms.where = "test";
  const dynamics::MotionResult m = dynamics::solve_motion(s.standing.tree, s.standing.contacts, ms);
  fs::remove(path);
  const int per = gait::samples_per_interval(r, period);
  REQUIRE(static_cast<int>(m.samples.size()) == per * (static_cast<int>(r.t.size()) - 1) + 1);
  double worst = 0;
  for (std::size_t k = 0; k < r.t.size(); ++k) {
    const auto& sample = m.samples[k * per];
    for (int i = 0; i < 6; ++i) worst = std::max(worst, std::abs(sample.contact.tau[i] - r.tau(static_cast<int>(k), i)));
  }
  std::cout << "replay: largest |tau_replay - tau_gait| at the knots " << worst << " N m, max residual "
            << m.max_residual << '\n';
  CHECK(worst <= 0.05 * r.stall_torque.maxCoeff());
}
