// The stated mirror map (design `mirror:`) against the robot's geometry: on the floating-base tree
// rooted at the pelvis, the configuration with each pair's angles exchanged (q_right = sign ·
// q_left) must be the reflection of the original in the pelvis's plane of symmetry (the plane
// half-way between the two hip-abduction axes' origins, normal to the line joining them).
#include <catch2/catch.hpp>

#include <iostream>
#include <random>

#include "analysis/design/design.hpp"
#include "analysis/dynamics/chain_tree.hpp"
#include "analysis/dynamics/motors.hpp"
#include "analysis/dynamics/tree_algorithms.hpp"
#include "check/design_inputs.hpp"

using namespace blue;
using namespace blue::dynamics;

namespace {

// Largest distance between the mirror-image configuration's body origins and the reflections of
// the original's, over seeded joint angles, for the given pairs.
double mirror_error(const Model& chain, const std::vector<MirrorSpec::Pair>& pairs, unsigned seed) {
  ChainTreeOptions opt;
  opt.root = RootJoint::free;
  opt.root_body = chain.nq() / 2;
  const TreeModel t = tree_from_chain(chain, opt);
  TreeData d(t);
  const int n = chain.nq();
  // Plane of symmetry from the abduction axes' origins at q = 0 (pelvis frame = root frame).
  Eigen::VectorXd q0 = tree_configuration(t, Eigen::Isometry3d::Identity(), Eigen::VectorXd::Zero(n));
  tree_forward_kinematics(t, d, q0);
  const Eigen::Vector3d o_r = d.X_WB[t.body_index(chain.body_names[pairs.back().right])].translation();
  const Eigen::Vector3d o_l = d.X_WB[t.body_index(chain.body_names[pairs.back().left])].translation();
  const Eigen::Vector3d nrm = (o_l - o_r).normalized(), mid = 0.5 * (o_l + o_r);
  auto reflect = [&](const Eigen::Vector3d& p) { return Eigen::Vector3d(p - 2 * nrm * nrm.dot(p - mid)); };
  std::vector<int> other(n, -1);
  std::vector<double> sign(n, 1.0);
  for (const auto& p : pairs) other[p.right] = p.left, other[p.left] = p.right, sign[p.right] = sign[p.left] = p.sign;
  std::mt19937 rng(seed);
  double worst = 0;
  for (int s = 0; s < 10; ++s) {
    Eigen::VectorXd q(n), qm(n);
    for (int i = 0; i < n; ++i) q[i] = std::uniform_real_distribution<double>(chain.limit[i].lower, chain.limit[i].upper)(rng);
    for (int i = 0; i < n; ++i) qm[other[i]] = sign[i] * q[i];
    tree_forward_kinematics(t, d, tree_configuration(t, Eigen::Isometry3d::Identity(), q));
    std::vector<Eigen::Vector3d> p(n + 1);
    for (int k = 0; k < t.nb(); ++k) p[k] = d.X_WB[k] * t.bodies[k].X_BL.inverse().translation();  // link-frame origins
    const Eigen::Vector3d tool = d.X_WB[t.sites[0].body] * t.sites[0].X_BS.translation();
    const Eigen::Vector3d base_foot = d.X_WB[t.body_index(chain.base_name)] *
                                      chain_point_in_tree(t, chain, 0, chain.X_W0.inverse().translation());
    tree_forward_kinematics(t, d, tree_configuration(t, Eigen::Isometry3d::Identity(), qm));
    const Eigen::Vector3d tool_m = d.X_WB[t.sites[0].body] * t.sites[0].X_BS.translation();
    const Eigen::Vector3d base_foot_m = d.X_WB[t.body_index(chain.base_name)] *
                                        chain_point_in_tree(t, chain, 0, chain.X_W0.inverse().translation());
    // The left foot of the mirror image is the reflection of the right foot, and the other way round.
    worst = std::max({worst, (tool_m - reflect(base_foot)).norm(), (base_foot_m - reflect(tool)).norm()});
  }
  return worst;
}

}  // namespace

TEST_CASE("mirror: BLUE's stated pairs and signs map each configuration onto its mirror image (feet to 1e-12 m)",
          "[analysis][dynamics][mirror][closed-form]") {
  const design::Design d = design::load_embedded_design();
  const BuiltRobot b = blue::check::build_robot(d);
  const MirrorSpec& m = d.dynamics->mirror;
  REQUIRE(m.enabled);
  REQUIRE(m.pairs.size() == 3);
  const double err = mirror_error(b.model, m.pairs, 1u);
  std::cout << "stated mirror map: max foot distance from the reflection " << err << " m\n";
  // Every other choice of signs is wrong (the check can fail).
  for (int flip = 0; flip < 3; ++flip) {
    std::vector<MirrorSpec::Pair> p = m.pairs;
    p[flip].sign = -p[flip].sign;
    std::cout << "  with the sign of pair " << flip << " flipped: " << mirror_error(b.model, p, 1u) << " m\n";
  }
  CHECK(err <= 1e-12);
}

TEST_CASE("mirror: examples/mini-biped.yaml's stated pairs map its configurations onto their reflections",
          "[analysis][dynamics][mirror][closed-form]") {
  const design::Design d = design::load_design_file(std::string(BLUE_SOURCE_DIR) + "/examples/mini-biped.yaml");
  const BuiltRobot b = blue::check::build_robot(d);
  REQUIRE(d.dynamics->mirror.enabled);
  CHECK(mirror_error(b.model, d.dynamics->mirror.pairs, 2u) <= 1e-12);
}

TEST_CASE("mirror: without a stated map (or with enabled: false) the motor verdict mirrors nothing and says so",
          "[analysis][dynamics][mirror][stances]") {
  for (const char* edit : {"", "enabled: false"}) {
    std::string text = design::embedded_design_text();
    const auto at = text.find("\nmirror:");
    REQUIRE(at != std::string::npos);
    const auto end = text.find("\nmotions:", at);
    if (std::string(edit).empty()) {
      text.erase(at, end - at);
    } else {
      const auto e = text.find("enabled: true", at);
      text.replace(e, std::string("enabled: true").size(), edit);
    }
    const design::Design d = design::load_design_text(text, "blue.yaml");
    VerdictOptions o;
    o.run_zero_input = false;
    const MotorVerdict v = blue::check::run_motor_verdict(d, nullptr, o);
    INFO("edit '" << edit << "'");
    CHECK(v.mirrored_runs.empty());
    for (int k : v.counterpart) CHECK(k == -1);
    bool said = false;
    for (const auto& n : v.notes) said = said || n.find("checked only in its own role") != std::string::npos;
    CHECK(said);
  }
}
