// The stance shin's loads from the dynamics (analysis/loads/stance_loads.hpp), checked two
// independent ways: statics (the base carries the weight and its moment), and recursive
// Newton-Euler (the knee torque RNEA needs equals the base wrench's moment about the knee axis).
#include <catch2/catch.hpp>

#include <cmath>

#include "analysis/design/design.hpp"
#include "analysis/dynamics/model.hpp"
#include "analysis/dynamics/motors.hpp"
#include "analysis/dynamics/rnea.hpp"
#include "core/input_error.hpp"
#include "analysis/loads/stance_loads.hpp"
#include "check/design_inputs.hpp"

using namespace blue;

namespace {

dynamics::Model blue_model_without_armature() {
  dynamics::Model m = blue::check::build_robot(design::load_embedded_design()).model;
  m.armature.setZero();  // the rotors' reaction is not part of the base wrench (stance_loads.hpp)
  return m;
}

// q_j(t) = A_j sin(w_j t + phi_j), sampled every dt, with its exact derivatives.
struct Sines {
  Eigen::VectorXd t;
  Eigen::MatrixXd q, qd, qdd;
};
Sines sines(int n, double dt, int samples) {
  Sines s;
  s.t.resize(samples);
  s.q.resize(samples, n);
  s.qd.resize(samples, n);
  s.qdd.resize(samples, n);
  for (int k = 0; k < samples; ++k) {
    const double t = k * dt;
    s.t[k] = t;
    for (int j = 0; j < n; ++j) {
      const double A = 0.2 + 0.05 * j, w = 3.0 + 1.7 * j, phi = 0.4 * j;
      s.q(k, j) = A * std::sin(w * t + phi);
      s.qd(k, j) = A * w * std::cos(w * t + phi);
      s.qdd(k, j) = -A * w * w * std::sin(w * t + phi);
    }
  }
  return s;
}

}  // namespace

TEST_CASE("Base wrench at rest is the weight of the moving bodies and its moment about the foot (statics)",
          "[loads][stance]") {
  const dynamics::Model m = blue_model_without_armature();
  const int n = m.nq();
  Eigen::VectorXd t(3);
  t << 0.0, 0.01, 0.02;
  Eigen::MatrixXd q = Eigen::MatrixXd::Constant(3, n, 0.1), qd = Eigen::MatrixXd::Zero(3, n);
  const auto w = loads::base_wrench_series(m, t, q, qd);
  dynamics::Data d(m);
  dynamics::forward_kinematics(m, d, q.row(1).transpose());
  const double M = dynamics::total_mass(m);
  const Eigen::Vector3d c = dynamics::center_of_mass_W(m, d);
  // F = -M g (the base pushes up), M_O = -c x M g.
  CHECK((w[1].force + M * m.gravity_W).norm() < 1e-12);
  CHECK((w[1].moment + c.cross(M * m.gravity_W)).norm() < 1e-12);
}

TEST_CASE("Base wrench about the first joint's axis equals the RNEA torque of that joint along a trajectory",
          "[loads][stance]") {
  const dynamics::Model m = blue_model_without_armature();
  const int n = m.nq();
  const double dt = 1e-4;
  const Sines s = sines(n, dt, 2001);
  const auto w = loads::base_wrench_series(m, s.t, s.q, s.qd);
  dynamics::Data d(m);
  double worst = 0, scale = 0;
  for (int k = 1; k < 2000; k += 37) {
    const Eigen::VectorXd q = s.q.row(k).transpose(), v = s.qd.row(k).transpose(), a = s.qdd.row(k).transpose();
    const double tau0 = dynamics::rnea(m, d, q, v, a)[0];
    dynamics::forward_kinematics(m, d, q);
    // The base's moment on the chain about joint 0's axis through its origin.
    const Eigen::Vector3d n0 = w[static_cast<std::size_t>(k)].moment - d.o_W[0].cross(w[static_cast<std::size_t>(k)].force);
    worst = std::max(worst, std::abs(d.z_W[0].dot(n0) - tau0));
    scale = std::max(scale, std::abs(tau0));
  }
  // Central differences at dt = 0.1 ms: error O(dt^2 w^3 A), far below 1e-5 of the torque.
  CHECK(scale > 0.1);
  CHECK(worst < 1e-5 * scale);
}

TEST_CASE("Stance hole loads name their peaks and refuse an empty run list", "[loads][stance]") {
  const dynamics::Model m = blue_model_without_armature();
  CHECK_THROWS_AS(loads::stance_hole_loads(m, {}, Eigen::Isometry3d::Identity(), Eigen::Vector3d::Zero(), "stance"),
                  InputError);
  const int n = m.nq();
  const Sines s = sines(n, 1e-3, 300);
  dynamics::TrajectoryRun run;
  run.name = "sines";
  run.sim.t = s.t;
  run.sim.q_ref = s.q;  // the reference motion is what is loaded
  run.sim.qd_ref = s.qd;
  run.sim.q = Eigen::MatrixXd::Zero(s.q.rows(), n);  // a closed loop that lost track is not
  run.sim.qd = Eigen::MatrixXd::Zero(s.q.rows(), n);
  const auto loads = loads::stance_hole_loads(m, {run}, Eigen::Isometry3d::Identity(), Eigen::Vector3d(0.05, 0, 0),
                                              "stance");
  REQUIRE(loads.size() >= 2);
  CHECK(loads[0].name == "stance_peak_moment");
  CHECK(loads[1].name == "stance_peak_force");
  CHECK(loads[0].trajectory == "sines");
  // Domain frame = frame {0}: the moment about the hole is R_W0^T (M_O - p_hole x F), p_hole = X_W0 (0.05, 0, 0);
  // its z is the largest of all samples.
  const auto series = loads::base_wrench_series(m, s.t, s.q, s.qd);
  const Eigen::Vector3d p_hole = m.X_W0 * Eigen::Vector3d(0.05, 0, 0);
  double best = 0;
  for (const auto& w : series)
    best = std::max(best, std::abs((m.X_W0.linear().transpose() * (w.moment - p_hole.cross(w.force))).z()));
  CHECK(std::abs(loads[0].moment.z()) == Approx(best).epsilon(1e-12));
  Eigen::MatrixXd short_q = s.q.topRows(2);
  CHECK_THROWS_AS(loads::base_wrench_series(m, s.t.head(2), short_q, s.qd.topRows(2)), InputError);
}
