// Tests of the fast path (crba.hpp): CRBA mass matrix, Newton-Euler bias and gravity against
// the independent Jacobian / Christoffel path of dcg.hpp (Spong et al.'s Euler-Lagrange terms)
// at seeded random states, and against the closed form of the two-link arm.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "analysis/design/design.hpp"
#include "analysis/dynamics/crba.hpp"
#include "analysis/dynamics/dcg.hpp"
#include "analysis/dynamics/model.hpp"
#include "analysis/dynamics/motors.hpp"
#include "analysis/dynamics/rnea.hpp"
#include "core/input_error.hpp"
#include "tests/analysis/dynamics/fixtures.hpp"
#include "check/design_inputs.hpp"

using Catch::Matchers::WithinRel;
using namespace blue::dynamics;

namespace {

// The BLUE-like chain with a seventh link (a wrist on the swing foot), so that the kernel's
// run-time-bounds variant (n != 6) sees a long chain with full inertias too.
Model seven_link_model() {
  Model m = test::blue_like_model();
  m.joint_names.push_back("wrist");
  m.body_names.push_back("G");
  m.link.push_back(DhLink{0.12, -M_PI / 3, 0.03, 0.2});
  Inertial b;
  b.mass = 0.2;
  b.p_LLcm_L = Eigen::Vector3d(0.03, -0.01, 0.02);
  b.I_LLcm_L << 4e-4, 2e-5, -1e-5,  //
      2e-5, 3e-4, 3e-5,             //
      -1e-5, 3e-5, 2e-4;
  m.body.push_back(b);
  m.limit.push_back(JointLimit{-2.0, 2.0, 10.0, 10.0});
  m.damping.conservativeResize(7);
  m.damping[6] = 0.01;
  m.armature.conservativeResize(7);
  m.armature[6] = 0.002;
  m.gravity_W = Eigen::Vector3d(0.3, -0.2, -9.81);  // not along an axis of W or {0}
  return m;
}

double max_abs(const Eigen::MatrixXd& a) { return a.cwiseAbs().maxCoeff(); }

// Compares the fast path with compute_dcg at `trials` seeded random states.
void compare_with_christoffel(const Model& model, unsigned seed, int trials) {
  Data ref(model), fast(model), fused(model);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-2.0, 2.0);
  const int n = model.nq();
  for (int trial = 0; trial < trials; ++trial) {
    Eigen::VectorXd q(n), v(n);
    for (int i = 0; i < n; ++i) q[i] = U(rng), v[i] = 1.5 * U(rng);
    compute_dcg(model, ref, q, v);
    crba(model, fast, q);
    const Eigen::VectorXd bias = bias_forces(model, fast, q, v);
    const Eigen::VectorXd G = generalized_gravity(model, fast, q);
    const Eigen::VectorXd lagrange = ref.Cqd + ref.G;
    INFO("trial " << trial << ", q = " << q.transpose() << ", v = " << v.transpose());
    CHECK(max_abs(fast.D - ref.D) <= 1e-12 * max_abs(ref.D));
    CHECK(max_abs(bias - lagrange) <= 1e-12 * max_abs(lagrange));
    CHECK(max_abs(G - ref.G) <= 1e-12 * max_abs(ref.G));
    // The fused pass gives the same three as the separate calls.
    crba_bias(model, fused, q, v);
    CHECK(max_abs(fused.D - fast.D) <= 1e-14 * max_abs(ref.D));
    CHECK(max_abs(fused.bias - bias) <= 1e-14 * max_abs(lagrange));
    CHECK(max_abs(fused.G - G) <= 1e-14 * max_abs(ref.G));
  }
}

}  // namespace

TEST_CASE("crba: M equals compute_dcg's D, and RNEA(q, q̇, 0) equals C q̇ + G, to 1e-12 (6 joints)",
          "[analysis][dynamics][cross-check]") {
  // Two independent algorithms: CRBA / Newton-Euler in link frames, and Σ m Jvᵀ Jv + Jωᵀ I Jω
  // with Christoffel symbols in the world frame (Spong et al. (6.61)).
  compare_with_christoffel(test::blue_like_model(), 17, 50);
}

TEST_CASE("crba: the run-time-bounds kernel agrees with compute_dcg to 1e-12 (7 and 2 joints)",
          "[analysis][dynamics][cross-check]") {
  compare_with_christoffel(seven_link_model(), 23, 50);
  compare_with_christoffel(test::planar_arm(test::PlanarArm{}), 29, 20);
}

TEST_CASE("crba: the BLUE design's model agrees with compute_dcg to 1e-12", "[analysis][dynamics][cross-check]") {
  const BuiltRobot b = blue::check::build_robot(blue::design::load_embedded_design());
  compare_with_christoffel(b.model, 31, 50);
}

TEST_CASE("crba: 2-link planar arm D and G match the closed form of Spong et al.", "[analysis][dynamics][closed-form]") {
  // Spong, Hutchinson & Vidyasagar, Robot Modeling and Control (2006), sec. 7.4.2, eqs.
  // (7.80)-(7.87); C q̇ = (h q̇2 (2 q̇1 + q̇2), -h q̇1²) with h = -m2 l1 lc2 sin q2.
  const test::PlanarArm p;
  const Model model = test::planar_arm(p);
  Data data(model);
  const double q1 = 0.3, q2 = -0.7, qd1 = 1.1, qd2 = -0.4;
  Eigen::VectorXd q(2), v(2);
  q << q1, q2;
  v << qd1, qd2;
  crba_bias(model, data, q, v);
  const double c2 = std::cos(q2), s2 = std::sin(q2);
  const double d11 = p.m1 * p.lc1 * p.lc1 + p.m2 * (p.l1 * p.l1 + p.lc2 * p.lc2 + 2 * p.l1 * p.lc2 * c2) +
                     p.I1 + p.I2;
  const double d12 = p.m2 * (p.lc2 * p.lc2 + p.l1 * p.lc2 * c2) + p.I2;
  const double d22 = p.m2 * p.lc2 * p.lc2 + p.I2;
  const double h = -p.m2 * p.l1 * p.lc2 * s2;
  const double g1 = (p.m1 * p.lc1 + p.m2 * p.l1) * p.g * std::cos(q1) + p.m2 * p.lc2 * p.g * std::cos(q1 + q2);
  const double g2 = p.m2 * p.lc2 * p.g * std::cos(q1 + q2);
  CHECK_THAT(data.D(0, 0), WithinRel(d11, 1e-12));
  CHECK_THAT(data.D(0, 1), WithinRel(d12, 1e-12));
  CHECK_THAT(data.D(1, 0), WithinRel(d12, 1e-12));
  CHECK_THAT(data.D(1, 1), WithinRel(d22, 1e-12));
  CHECK_THAT(data.G[0], WithinRel(g1, 1e-12));
  CHECK_THAT(data.G[1], WithinRel(g2, 1e-12));
  CHECK_THAT(data.bias[0], WithinRel(h * qd2 * (2 * qd1 + qd2) + g1, 1e-12));
  CHECK_THAT(data.bias[1], WithinRel(-h * qd1 * qd1 + g2, 1e-12));
}

TEST_CASE("crba: forward dynamics on the fast path inverts Newton-Euler inverse dynamics",
          "[analysis][dynamics][cross-check]") {
  // τ = RNEA(q, q̇, q̈) + β q̇, then q̈ back from D⁻¹ (τ - C q̇ - G - β q̇) with D from CRBA.
  const Model model = seven_link_model();
  Data data(model);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(-2.0, 2.0);
  for (int trial = 0; trial < 10; ++trial) {
    Eigen::VectorXd q(7), v(7), acc(7);
    for (int i = 0; i < 7; ++i) q[i] = U(rng), v[i] = U(rng), acc[i] = 4 * U(rng);
    const Eigen::VectorXd tau = rnea(model, data, q, v, acc) + model.damping.cwiseProduct(v);
    const Eigen::VectorXd& qdd = forward_dynamics(model, data, q, v, tau);
    CHECK((qdd - acc).cwiseAbs().maxCoeff() <= 1e-10 * acc.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("crba: a q or q̇ of the wrong size is an InputError that says expected and got",
          "[analysis][dynamics][errors]") {
  const Model model = test::blue_like_model();
  Data data(model);
  const Eigen::VectorXd q5 = Eigen::VectorXd::Zero(5), q6 = Eigen::VectorXd::Zero(6);
  CHECK_THROWS_WITH(crba(model, data, q5), Catch::Contains("expected 6 entries in q, got 5"));
  CHECK_THROWS_WITH(generalized_gravity(model, data, q5), Catch::Contains("expected 6 entries in q, got 5"));
  CHECK_THROWS_WITH(crba_bias(model, data, q6, q5), Catch::Contains("expected 6 entries in q̇, got 5"));
}
