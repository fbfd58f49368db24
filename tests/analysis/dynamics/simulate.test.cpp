// Tests of the simulation and the controller (analysis/dynamics/simulate.hpp).
#include <catch2/catch.hpp>

#include <cmath>

#include "analysis/dynamics/dcg.hpp"
#include "analysis/dynamics/simulate.hpp"
#include "core/input_error.hpp"
#include "tests/analysis/dynamics/fixtures.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace blue::dynamics;

namespace {
// Actuators that can deliver anything: a huge supply and current limit.
std::vector<Actuator> strong_actuators(int n) {
  Actuator a;
  a.motor = derive_motor(find_motor("pololu_37d_12v_70", "test"));
  a.driver = l298n_driver(1e6);
  a.driver.current_limit = 1e6;
  a.driver.peak_current = 1e6;
  a.belt_reduction = 2.5;
  return std::vector<Actuator>(n, a);
}
}  // namespace

TEST_CASE("control: the paper's poles 8 and 40 rad/s give kp = 320, kd = 48, ts = 0.5 s", "[analysis][dynamics][paper]") {
  // BLUE paper, "Proposed control": dominant pole (s-8), a pole five times faster (s-40),
  // ts = 0.5 s, kp = 320, kd = 48. (s + 8)(s + 40) = s² + 48 s + 320.
  const Gains g = gains_from_poles(8.0, 40.0);
  CHECK_THAT(g.kp, WithinRel(320.0, 1e-15));
  CHECK_THAT(g.kd, WithinRel(48.0, 1e-15));
  CHECK_THAT(g.settling_time, WithinRel(0.5, 1e-15));
  CHECK_THROWS_AS(gains_from_poles(-8.0, 40.0), blue::InputError);
}

TEST_CASE("simulate: energy is conserved with zero damping, zero input and no limits", "[analysis][dynamics][conservation]") {
  Model model = test::blue_like_model();
  model.damping.setZero();
  const int n = model.nq();
  SimOptions opt;
  opt.duration = 1.0;
  opt.control_period = 1e-3;
  opt.controlled = false;
  opt.limit_stiffness = 0.0;
  opt.abs_tol = 1e-10;
  opt.rel_tol = 1e-10;
  const Eigen::VectorXd q0 = Eigen::VectorXd::LinSpaced(n, 0.3, -0.2);
  const Eigen::VectorXd v0 = Eigen::VectorXd::LinSpaced(n, 0.5, -1.0);
  const SimResult r = simulate(model, strong_actuators(n), nullptr, q0, q0, v0, opt);
  const double E0 = r.energy[0];
  const double range = (r.energy.array() - E0).abs().maxCoeff();
  // The energy swaps between kinetic and potential by several J; the drift is at the
  // integrator's tolerance.
  Data d(model);
  compute_dcg(model, d, q0, v0);
  const double KE0 = kinetic_energy(d, v0);
  CHECK(KE0 > 0.01);
  CHECK(range < 1e-6 * (std::abs(E0) + KE0));
  CHECK(r.steps > 0);
}

TEST_CASE("simulate: small oscillations of a pendulum have the closed-form period", "[analysis][dynamics][closed-form]") {
  // One link, COM at lc from the axis, gravity in the plane: ω² = m g lc / (I + m lc²).
  test::PlanarArm p;
  Model model = test::planar_arm(p);
  // Keep only the first link.
  model.link.resize(1);
  model.body.resize(1);
  model.limit.resize(1);
  model.joint_names.resize(1);
  model.body_names.resize(1);
  model.damping = Eigen::VectorXd::Zero(1);
  model.armature = Eigen::VectorXd::Zero(1);
  const double w = std::sqrt(p.m1 * p.g * p.lc1 / (p.I1 + p.m1 * p.lc1 * p.lc1));
  SimOptions opt;
  opt.duration = 2 * M_PI / w;  // one period
  opt.control_period = opt.duration / 2000;
  opt.controlled = false;
  opt.abs_tol = opt.rel_tol = 1e-11;
  // Hanging down is q = -π/2 (x1 along -y0); start 0.01 rad away, at rest.
  Eigen::VectorXd q0(1), v0(1);
  q0 << -M_PI / 2 + 0.01;
  v0 << 0.0;
  const SimResult r = simulate(model, strong_actuators(1), nullptr, q0, q0, v0, opt);
  const long last = r.t.size() - 1;
  CHECK_THAT(r.q(last, 0), WithinAbs(q0[0], 2e-6));      // back where it started after one period
  CHECK_THAT(r.q(last / 2, 0), WithinAbs(-M_PI / 2 - 0.01, 2e-6));  // opposite side at half a period
}

TEST_CASE("control: with unsaturated motors the error decays as (s + 8)(s + 40)", "[analysis][dynamics][closed-form]") {
  // e(0) = e0, ė(0) = 0: e(t) = e0 (40 e^{-8t} - 8 e^{-40t}) / 32. Feedback linearization is
  // exact up to the zero-order hold of the 0.1 ms control period (a lag of about T/2, i.e. a
  // relative error of order p2 T / 2 = 2e-3 at the fast pole), hence the 1e-3 e0 tolerance.
  Model model = test::blue_like_model();
  const int n = model.nq();
  TrajectorySpec hold;
  hold.name = "hold";
  hold.duration = 0.4;
  const Eigen::VectorXd standing = Eigen::VectorXd::LinSpaced(n, 0.1, -0.1);
  const double e0 = 0.05;
  Eigen::VectorXd q0 = standing;
  q0.array() += e0;
  SimOptions opt;
  opt.duration = 0.4;
  opt.control_period = 1e-4;
  opt.controlled = true;
  opt.gains = gains_from_poles(8, 40);
  opt.abs_tol = opt.rel_tol = 1e-9;
  const SimResult r = simulate(model, strong_actuators(n), &hold, standing, q0, Eigen::VectorXd::Zero(n), opt);
  for (double t : {0.05, 0.1, 0.2, 0.4}) {
    const long k = std::lround(t / opt.control_period);
    const double e = e0 * (40 * std::exp(-8 * t) - 8 * std::exp(-40 * t)) / 32;
    for (int j = 0; j < n; ++j) CHECK_THAT(r.q(k, j) - standing[j], WithinAbs(e, 1e-3 * e0));
  }
  CHECK(r.saturated.sum() == 0);
}

TEST_CASE("simulate: a voltage-limited motor saturates and cannot follow a fast reference",
          "[analysis][dynamics][saturation]") {
  Model model = test::blue_like_model();
  const int n = model.nq();
  std::vector<Actuator> act = strong_actuators(n);
  for (auto& a : act) a.driver = l298n_driver(12.0);
  TrajectorySpec fast;
  fast.name = "fast";
  fast.duration = 0.5;
  fast.motions.push_back(JointMotion{4, 0.0, 0.5, 0.25, 0.0});  // 0.5 rad at 4 Hz: 12.6 rad/s peak
  SimOptions opt;
  opt.duration = 0.5;
  opt.gains = gains_from_poles(8, 40);
  const Eigen::VectorXd standing = Eigen::VectorXd::Zero(n);
  Reference ref;
  evaluate_reference(fast, standing, 0.0, ref);
  const SimResult r = simulate(model, act, &fast, standing, ref.q, ref.qd, opt);
  CHECK(r.saturated.col(4).sum() > 10);
  // While motoring (torque and speed of one sign) the delivered torque stays inside the
  // torque-speed envelope at the sample's speed. (Driven beyond its no-load speed with the
  // bridge fully on, the motor brakes with a current only R limits: the L298N has no current
  // regulation, so that quadrant can exceed the commanded current limit.)
  long motoring = 0;
  for (long k = 0; k < r.t.size(); ++k) {
    const double w = r.qd(k, 4), tm = r.tau_motor(k, 4);
    if (tm * w < 0) continue;
    ++motoring;
    CHECK(tm <= envelope_torque(act[4], w, +1) + 1e-9);
    CHECK(tm >= envelope_torque(act[4], w, -1) - 1e-9);
  }
  CHECK(motoring > 100);
  CHECK((r.q.col(4) - r.q_ref.col(4)).cwiseAbs().maxCoeff() > 0.05);
}

TEST_CASE("simulate: a joint limit stops a falling joint near the limit", "[analysis][dynamics][limits]") {
  Model model = test::blue_like_model();
  const int n = model.nq();
  for (auto& l : model.limit) l = JointLimit{-0.3, 0.3, 10, 10};
  SimOptions opt;
  opt.duration = 3.0;
  opt.controlled = false;
  opt.limit_stiffness = 500;
  opt.limit_damping = 5;
  const Eigen::VectorXd q0 = Eigen::VectorXd::Constant(n, 0.05);
  const SimResult r = simulate(model, strong_actuators(n), nullptr, q0, q0, Eigen::VectorXd::Zero(n), opt);
  // Never far past a limit: gravity torques here are < 3 N·m, so < 3/500 rad of penetration
  // plus the overshoot of the impact.
  CHECK(r.q.cwiseAbs().maxCoeff() < 0.3 + 0.05);
}

TEST_CASE("simulate: bad options are InputErrors", "[analysis][dynamics][errors]") {
  Model model = test::blue_like_model();
  const int n = model.nq();
  SimOptions opt;
  opt.controlled = true;  // without a trajectory
  CHECK_THROWS_WITH(simulate(model, strong_actuators(n), nullptr, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n),
                             Eigen::VectorXd::Zero(n), opt),
                    Catch::Contains("needs a reference trajectory"));
  opt.controlled = false;
  CHECK_THROWS_WITH(simulate(model, strong_actuators(n), nullptr, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(5),
                             Eigen::VectorXd::Zero(n), opt),
                    Catch::Contains("expected 6 entries in q0"));
}

TEST_CASE("simulate: Coulomb friction decelerates a free rotor at F_c / I (closed form) and defaults to none",
          "[analysis][dynamics][closed-form]") {
  // One link turning about a vertical axis (gravity along the axis: no gravity torque), zero
  // input, no viscous damping. Above a few ω_s the smooth friction F_c tanh(q̇/ω_s) is F_c to
  // 1e-9, so q̇(t) = v0 - (F_c / I_zz,O) t, I_zz,O = I_zz + m lc² (parallel axes).
  test::PlanarArm p;
  Model model = test::planar_arm(p);
  model.link.resize(1);
  model.body.resize(1);
  model.limit.resize(1);
  model.joint_names.resize(1);
  model.body_names.resize(1);
  model.damping = Eigen::VectorXd::Zero(1);
  model.armature = Eigen::VectorXd::Zero(1);
  model.gravity_W = Eigen::Vector3d(0, 0, -9.81);  // along the joint axis z0
  const double I = p.I1 + p.m1 * p.lc1 * p.lc1;
  SimOptions opt;
  opt.duration = 0.5;
  opt.control_period = 1e-3;
  opt.controlled = false;
  opt.abs_tol = opt.rel_tol = 1e-10;
  Eigen::VectorXd q0(1), v0(1);
  q0 << 0.0;
  v0 << 3.0;  // rad/s
  // Without friction (the default: an empty friction vector) the speed stays.
  const SimResult free = simulate(model, strong_actuators(1), nullptr, q0, q0, v0, opt);
  CHECK_THAT(free.qd(free.t.size() - 1, 0), WithinAbs(3.0, 1e-9));
  model.friction = Eigen::VectorXd::Constant(1, 0.05);  // N·m
  validate(model);
  const SimResult r = simulate(model, strong_actuators(1), nullptr, q0, q0, v0, opt);
  const long last = r.t.size() - 1;
  const double decel = 0.05 / I;  // rad/s² (≈ 0.67 for this arm: still moving at 0.5 s)
  CHECK_THAT(r.qd(last, 0), WithinRel(3.0 - decel * 0.5, 1e-7));
  CHECK_THAT(r.q(last, 0), WithinRel(3.0 * 0.5 - 0.5 * decel * 0.25, 1e-7));
  // Friction opposes the motion in both directions.
  v0 << -3.0;
  const SimResult back = simulate(model, strong_actuators(1), nullptr, q0, q0, v0, opt);
  CHECK_THAT(back.qd(last, 0), WithinRel(-3.0 + decel * 0.5, 1e-7));
  model.friction[0] = -0.1;
  CHECK_THROWS_AS(validate(model), blue::InputError);
}
