// The kinematic tree with a floating base (tree.hpp, tree_algorithms.hpp, chain_tree.hpp):
// checked against the serial modified-DH chain (an independent code path: Craig's link-frame
// Newton-Euler and Walker-Orin CRBA), against itself by a second algorithm (ABA against
// CRBA + RNEA), and against finite differences of its own forward kinematics. MuJoCo's
// numbers for the free base are in mujoco.test.cpp.
#include <catch2/catch.hpp>

#include <random>

#include "analysis/dynamics/chain_tree.hpp"
#include "analysis/dynamics/crba.hpp"
#include "analysis/dynamics/rnea.hpp"
#include "analysis/dynamics/tree_algorithms.hpp"
#include "core/input_error.hpp"
#include "fixtures.hpp"

using namespace blue;
using namespace blue::dynamics;

namespace {

Inertial some_base_inertial() {
  Inertial in;
  in.mass = 0.21;
  in.p_LLcm_L = Eigen::Vector3d(0.09, 0.003, -0.002);
  in.I_LLcm_L << 1.1e-4, 2e-6, -1e-6, 2e-6, 8.0e-4, 3e-6, -1e-6, 3e-6, 7.5e-4;
  return in;
}

// A random state of the tree: root pose and twist (free root), joints inside their ranges.
struct State {
  Eigen::VectorXd q, v, a;
};
State random_state(const TreeModel& t, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  State s;
  Eigen::VectorXd joints(t.nj());
  for (int b = 1; b < t.nb(); ++b)
    if (t.dof[b] >= 0) {
      const JointLimit& l = t.bodies[b].limit;
      joints[t.dof[b]] = std::isfinite(l.lower) ? l.lower + (l.upper - l.lower) * 0.5 * (u(rng) + 1) : u(rng);
    }
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(u(rng), u(rng), 0.3 + u(rng));
  X.linear() = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized().toRotationMatrix();
  s.q = tree_configuration(t, X, joints);
  s.v = Eigen::VectorXd(t.nv());
  s.a = Eigen::VectorXd(t.nv());
  for (int i = 0; i < t.nv(); ++i) s.v[i] = 3 * u(rng), s.a[i] = 10 * u(rng);
  return s;
}

}  // namespace

TEST_CASE("tree: a clamped root at the chain's base reproduces the serial chain's RNEA, CRBA and bias forces to "
          "1e-12 on random states",
          "[analysis][dynamics][tree][second-algorithm]") {
  // The reference is the serial code of rnea.cpp / crba.cpp (Craig's link-frame recursions),
  // written independently of the spatial-algebra tree.
  Model chain = test::blue_like_model();
  chain.X_W0 = Eigen::Translation3d(0.01, -0.02, 0.03) * Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()) *
               chain.X_W0;
  ChainTreeOptions opt;
  opt.base_inertial = some_base_inertial();  // a clamped base's mass must not matter
  const TreeModel t = tree_from_chain(chain, opt);
  REQUIRE(t.nv() == 6);
  Data data(chain);
  TreeData td(t);
  std::mt19937 rng(2026u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0;
  for (int s = 0; s < 20; ++s) {
    Eigen::VectorXd q(6), v(6), a(6);
    for (int i = 0; i < 6; ++i) q[i] = 2 * u(rng), v[i] = 3 * u(rng), a[i] = 10 * u(rng);
    const Eigen::VectorXd tau_chain = rnea(chain, data, q, v, a);
    const Eigen::VectorXd tau_tree = tree_rnea(t, td, q, v, a);
    crba(chain, data, q);
    tree_crba(t, td, q);
    const Eigen::VectorXd h_chain = bias_forces(chain, data, q, v);
    const Eigen::VectorXd h_tree = tree_bias(t, td, q, v);
    INFO("state " << s);
    for (int i = 0; i < 6; ++i) {
      CHECK(std::abs(tau_tree[i] - tau_chain[i]) <= 1e-12);
      CHECK(std::abs(h_tree[i] - h_chain[i]) <= 1e-12);
      for (int j = 0; j < 6; ++j) CHECK(std::abs(td.M(i, j) - data.D(i, j)) <= 1e-12);
    }
    worst = std::max({worst, (tau_tree - tau_chain).cwiseAbs().maxCoeff(), (td.M - data.D).cwiseAbs().maxCoeff()});
  }
  WARN("clamped tree vs serial chain: max difference " << worst);
}

TEST_CASE("tree: with a free root (at the base or at the middle body), ABA inverts M a + h from CRBA and RNEA, and "
          "RNEA equals M a + h, on random states",
          "[analysis][dynamics][tree][second-algorithm]") {
  const Model chain = test::blue_like_model();
  for (int root_body : {0, 3, 6}) {
    ChainTreeOptions opt;
    opt.root = RootJoint::free;
    opt.root_body = root_body;
    opt.base_inertial = some_base_inertial();
    const TreeModel t = tree_from_chain(chain, opt);
    REQUIRE(t.nv() == 12);
    REQUIRE(t.nq() == 13);
    TreeData td(t);
    std::mt19937 rng(17u + root_body);
    for (int s = 0; s < 10; ++s) {
      const State st = random_state(t, rng);
      tree_crba(t, td, st.q);
      const Eigen::MatrixXd M = td.M;
      const Eigen::VectorXd h = tree_bias(t, td, st.q, st.v);
      const Eigen::VectorXd tau = tree_rnea(t, td, st.q, st.v, st.a);
      const Eigen::VectorXd Mah = M * st.a + h;
      const Eigen::VectorXd a = tree_aba(t, td, st.q, st.v, Mah);
      INFO("root body " << root_body << ", state " << s);
      CHECK((tau - Mah).cwiseAbs().maxCoeff() <= 1e-11);
      CHECK((a - st.a).cwiseAbs().maxCoeff() <= 1e-9);
      CHECK((M - M.transpose()).cwiseAbs().maxCoeff() <= 1e-15);
      // The base block is the composite inertia of the whole robot: its mass entries are the total mass.
      CHECK_THAT(M(3, 3), Catch::Matchers::WithinRel(total_mass(t), 1e-12));
    }
  }
}

TEST_CASE("tree: the joint block of the free-root M at the chain's base is the fixed-base D, and the base rows of "
          "RNEA at rest under gravity are the weight",
          "[analysis][dynamics][tree][closed-form]") {
  // Featherstone 2008, sec. 9.3: the joint block of the floating-base inertia is the fixed-base
  // mass matrix. A robot at rest with every acceleration zero needs from its base the wrench
  // that holds its weight: force m g up, moment (c - p_0) × (m g up) about the root origin.
  const Model chain = test::blue_like_model();
  ChainTreeOptions opt;
  opt.root = RootJoint::free;
  opt.base_inertial = some_base_inertial();
  const TreeModel t = tree_from_chain(chain, opt);
  TreeData td(t);
  Data data(chain);
  std::mt19937 rng(5u);
  const State st = random_state(t, rng);
  tree_crba(t, td, st.q);
  crba(chain, data, st.q.tail(6));
  CHECK((td.M.bottomRightCorner(6, 6) - data.D).cwiseAbs().maxCoeff() <= 1e-12);
  const Eigen::VectorXd tau = tree_rnea(t, td, st.q, Eigen::VectorXd::Zero(12), Eigen::VectorXd::Zero(12));
  const Eigen::Isometry3d X = root_pose(t, st.q);
  const double m = total_mass(t);
  const Eigen::Vector3d up_force = -m * t.gravity_W;
  const Eigen::Vector3d c = tree_center_of_mass(t, td);
  const Eigen::Vector3d f_W = X.linear() * tau.segment<3>(3);
  const Eigen::Vector3d n_W = X.linear() * tau.head<3>();
  CHECK((f_W - up_force).norm() <= 1e-12);
  CHECK((n_W - (c - X.translation()).cross(up_force)).norm() <= 1e-12);
}

TEST_CASE("tree: site and CoM Jacobians and their bias accelerations match finite differences of the forward "
          "kinematics",
          "[analysis][dynamics][tree][finite-difference]") {
  const Model chain = test::blue_like_model();
  ChainTreeOptions opt;
  opt.root = RootJoint::free;
  opt.root_body = 3;
  opt.base_inertial = some_base_inertial();
  const TreeModel t = tree_from_chain(chain, opt);
  TreeData td(t);
  std::mt19937 rng(99u);
  const State st = random_state(t, rng);
  const int site = t.site_index(chain.tool_name);
  REQUIRE(site >= 0);
  const TreeSite& s = t.sites[site];
  const Eigen::Vector3d p_B = s.X_BS.translation();
  // Integrate the configuration along v (and v along a) for a step h: x(t+h).
  auto integrate = [&](const Eigen::VectorXd& q, const Eigen::VectorXd& v, double h) {
    Eigen::VectorXd out = q;
    Eigen::Isometry3d X = root_pose(t, q);
    Vector6d tw = v.head<6>() * h;
    const double ang = tw.head<3>().norm();
    Eigen::Isometry3d dX = Eigen::Isometry3d::Identity();
    if (ang > 0) dX.linear() = Eigen::AngleAxisd(ang, tw.head<3>() / ang).toRotationMatrix();
    dX.translation() = tw.tail<3>();  // first order in h is enough for the central difference below
    X = X * dX;
    out = tree_configuration(t, X, q.tail(t.nj()) + v.tail(t.nj()) * h);
    return out;
  };
  auto site_pos = [&](const Eigen::VectorXd& q) {
    tree_forward_kinematics(t, td, q);
    return Eigen::Vector3d(td.X_WB[s.body] * p_B);
  };
  auto com = [&](const Eigen::VectorXd& q) {
    tree_forward_kinematics(t, td, q);
    return tree_center_of_mass(t, td);
  };
  tree_velocity_kinematics(t, td, st.q, st.v);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J(6, t.nv());
  Eigen::Matrix<double, 3, Eigen::Dynamic> Jc(3, t.nv());
  point_jacobian(t, td, s.body, p_B, J);
  com_jacobian(t, td, Jc);
  const Vector6d bias = point_bias_acceleration(t, td, s.body, p_B);
  const Eigen::Vector3d cbias = com_bias_acceleration(t, td);
  const Vector6d vel = point_velocity(t, td, s.body, p_B);
  // Velocity: a central difference along the exact motion of each generalized speed direction.
  const double h = 1e-6;
  const Eigen::Vector3d fd_v = (site_pos(integrate(st.q, st.v, h)) - site_pos(integrate(st.q, st.v, -h))) / (2 * h);
  const Eigen::Vector3d fd_c = (com(integrate(st.q, st.v, h)) - com(integrate(st.q, st.v, -h))) / (2 * h);
  CHECK(((J * st.v).head<3>() - fd_v).norm() <= 1e-7);
  CHECK((vel.head<3>() - fd_v).norm() <= 1e-7);
  CHECK((Jc * st.v - fd_c).norm() <= 1e-7);
  // Acceleration at zero generalized acceleration: d/dt (J v) with v held constant, i.e. the
  // second difference of the position along the motion x(t) with constant generalized speeds.
  // The root's body-frame twist held constant is the screw motion X(t) = X exp(t ξ).
  auto along = [&](double tau) {
    Eigen::Isometry3d X = root_pose(t, st.q);
    const Vector6d xi = st.v.head<6>();
    // exp of the twist by many small steps (accurate to 1e-12 over |tau| <= 1e-3).
    const int steps = 200;
    for (int k = 0; k < steps; ++k) {
      Eigen::Isometry3d dX = Eigen::Isometry3d::Identity();
      const Eigen::Vector3d w = xi.head<3>() * tau / steps;
      if (w.norm() > 0) dX.linear() = Eigen::AngleAxisd(w.norm(), w / w.norm()).toRotationMatrix();
      // Translation of a screw step to second order: v dt + ½ ω × v dt².
      dX.translation() = xi.tail<3>() * tau / steps + 0.5 * w.cross(xi.tail<3>() * tau / steps);
      X = X * dX;
    }
    return tree_configuration(t, X, st.q.tail(t.nj()) + st.v.tail(t.nj()) * tau);
  };
  const double h2 = 1e-3;
  const Eigen::Vector3d fd_a = (site_pos(along(h2)) - 2 * site_pos(along(0)) + site_pos(along(-h2))) / (h2 * h2);
  const Eigen::Vector3d fd_ca = (com(along(h2)) - 2 * com(along(0)) + com(along(-h2))) / (h2 * h2);
  CHECK((bias.head<3>() - fd_a).norm() <= 1e-4 * std::max(1.0, fd_a.norm()));
  CHECK((cbias - fd_ca).norm() <= 1e-4 * std::max(1.0, fd_ca.norm()));
}

TEST_CASE("tree: bad trees are refused with the body and the rule", "[analysis][dynamics][tree][errors]") {
  const Model chain = test::blue_like_model();
  CHECK_THROWS_WITH(tree_from_chain(chain, ChainTreeOptions{7, RootJoint::free, {}, {}}),
                    Catch::Contains("root_body = 7") && Catch::Contains("0..6"));
  TreeModel t = tree_from_chain(chain);
  t.bodies[2].parent = 4;
  CHECK_THROWS_WITH(finalize(t), Catch::Contains("tree body") && Catch::Contains("must be an earlier body"));
  TreeModel u = tree_from_chain(chain);
  u.bodies[1].inertial.mass = -1;
  CHECK_THROWS_WITH(finalize(u), Catch::Contains(".mass = -1") && Catch::Contains(">= 0"));
  TreeData d(tree_from_chain(chain));
  CHECK_THROWS_WITH(tree_rnea(tree_from_chain(chain), d, Eigen::VectorXd::Zero(5), Eigen::VectorXd::Zero(6),
                              Eigen::VectorXd::Zero(6)),
                    Catch::Contains("expected 6 entries in q, got 5"));
}
