// The MJCF export loaded by MuJoCo (an independent rigid-body code: CRBA mass matrix, RNE bias
// forces): MuJoCo's M equals blue's D with the reflected rotor inertia, and its bias forces
// equal blue's C q̇ + G. Without MuJoCo at configure time every test here prints
// "BLUE_TEST_SKIPPED: ..." and CTest reports it as skipped (SKIP_REGULAR_EXPRESSION).
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>

#include <unistd.h>

#include "analysis/design/design.hpp"
#include "analysis/dynamics/dcg.hpp"
#include "analysis/dynamics/chain_tree.hpp"
#include "analysis/dynamics/mjcf.hpp"
#include "analysis/dynamics/motion.hpp"
#include "analysis/dynamics/tree_algorithms.hpp"
#include "analysis/dynamics/motors.hpp"
#include "analysis/dynamics/rnea.hpp"
#include "analysis/mass/bodies.hpp"
#include "fixtures.hpp"
#include "check/design_inputs.hpp"

#ifdef BLUE_HAVE_MUJOCO
#include <mujoco/mujoco.h>
#endif

using namespace blue;
using namespace blue::dynamics;

namespace {

#ifdef BLUE_HAVE_MUJOCO

// The MJCF of `model` written to a temporary file and compiled by MuJoCo.
struct Loaded {
  mjModel* m = nullptr;
  mjData* d = nullptr;
  ~Loaded() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }
};

void load(Loaded& out, const Model& model, const RobotExtras& extras, const std::string& tag,
          const MjcfOptions& options = {}) {
  namespace fs = std::filesystem;
  const fs::path path = fs::temp_directory_path() / ("blue-mjcf-" + tag + "-" + std::to_string(::getpid()) + ".xml");
  write_mjcf(path.string(), model, "test", extras, options);
  char error[1000] = "";
  out.m = mj_loadXML(path.string().c_str(), nullptr, error, sizeof error);
  fs::remove(path);
  INFO("MuJoCo: " << error);
  REQUIRE(out.m != nullptr);
  out.d = mj_makeData(out.m);
  // Contacts, joint limits and equality constraints are not part of M or the bias forces;
  // switched off so that nothing but the rigid-body terms can differ.
  out.m->opt.disableflags |= mjDSBL_CONSTRAINT;
}

// At `states` seeded states inside the joint ranges: MuJoCo's qM (mj_fullM) against D, and
// qfrc_bias against C q̇ + G (compute_dcg) and against RNEA with q̈ = 0.
void compare(const Model& model, const Loaded& mj, int states, unsigned seed) {
  const int n = model.nq();
  REQUIRE(mj.m->nq == n);
  REQUIRE(mj.m->nv == n);
  Data data(model);
  std::mt19937 rng(seed);
  std::vector<double> M(static_cast<std::size_t>(n * n));
  double worst_M = 0, worst_bias = 0;
  for (int s = 0; s < states; ++s) {
    Eigen::VectorXd q(n), v(n);
    for (int i = 0; i < n; ++i) {
      std::uniform_real_distribution<double> in_range(model.limit[i].lower, model.limit[i].upper);
      std::uniform_real_distribution<double> speed(-3.0, 3.0);  // rad/s
      q[i] = in_range(rng);
      v[i] = speed(rng);
      mj.d->qpos[i] = q[i];
      mj.d->qvel[i] = v[i];
    }
    mj_forward(mj.m, mj.d);
    mj_fullM(mj.m, M.data(), mj.d->qM);
    compute_dcg(model, data, q, v);
    const Eigen::VectorXd bias = data.Cqd + data.G;
    const Eigen::VectorXd bias_rnea = rnea(model, data, q, v, Eigen::VectorXd::Zero(n));
    INFO("state " << s << ": q = " << q.transpose() << " rad, v = " << v.transpose() << " rad/s");
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        CHECK(std::abs(M[static_cast<std::size_t>(i * n + j)] - data.D(i, j)) <= 1e-9);
        worst_M = std::max(worst_M, std::abs(M[static_cast<std::size_t>(i * n + j)] - data.D(i, j)));
      }
      CHECK(std::abs(mj.d->qfrc_bias[i] - bias[i]) <= 1e-9);
      CHECK(std::abs(mj.d->qfrc_bias[i] - bias_rnea[i]) <= 1e-9);
      worst_bias = std::max(worst_bias, std::abs(mj.d->qfrc_bias[i] - bias[i]));
    }
  }
  std::cout << "MuJoCo " << mj_versionString() << " vs blue over " << states << " states: max |M - D| = " << worst_M
            << " kg*m^2, max |qfrc_bias - (C qd + G)| = " << worst_bias << " N*m\n";
}

// Joint i of the Model (0-based) set to q[i] and q̇[i] in MuJoCo, found by name (the floating
// model orders its joints by the tree, not by q).
void set_joints(const Model& model, const Loaded& mj, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  for (int i = 0; i < model.nq(); ++i) {
    const int id = mj_name2id(mj.m, mjOBJ_JOINT, model.joint_names[i].c_str());
    REQUIRE(id >= 0);
    mj.d->qpos[mj.m->jnt_qposadr[id]] = q[i];
    mj.d->qvel[mj.m->jnt_dofadr[id]] = v[i];
  }
}

Eigen::Isometry3d body_pose(const Loaded& mj, int body) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Map<const Eigen::Vector3d>(mj.d->xpos + 3 * body);
  X.linear() = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(mj.d->xmat + 9 * body);
  return X;
}

#endif

// The BLUE design as `blue check --out` writes robot.xml.
struct BlueExport {
  BuiltRobot robot;
  RobotExtras extras;
  double mass_stage_total = 0;
};
BlueExport blue_export() {
  const design::Design d = design::load_embedded_design();
  const mass::MassResult m = blue::check::compute_body_mass_properties(d);
  const std::vector<NamedInertial> in = inertials_from(m, *d.dynamics);
  BlueExport e;
  e.robot = blue::check::build_robot(d, &in);
  e.extras = robot_extras(e.robot, *d.dynamics, &m);
  e.mass_stage_total = m.total_mass;
  return e;
}

}  // namespace

TEST_CASE("mjcf: MuJoCo's mass matrix equals blue's D including the rotor inertia N^2 J_m, and its bias forces "
          "equal C q̇ + G, on the BLUE design",
          "[analysis][dynamics][mjcf][mujoco][tool]") {
#ifndef BLUE_HAVE_MUJOCO
  std::cout << "BLUE_TEST_SKIPPED: MuJoCo (libmujoco-dev) was not found when the build was configured; "
               "install it (tools/install-deps.sh) and re-run cmake\n";
  return;
#else
  const BlueExport e = blue_export();
  Loaded mj;
  load(mj, e.robot.model, e.extras, "blue");
  // MuJoCo's own view of the file: armature, gear, total mass (the stance shin included).
  for (int i = 0; i < mj.m->nv; ++i) {
    CHECK_THAT(mj.m->dof_armature[i], Catch::Matchers::WithinRel(e.robot.model.armature[i], 1e-14));
    CHECK_THAT(mj.m->actuator_gear[6 * i], Catch::Matchers::WithinRel(e.robot.actuators[i].reduction(), 1e-14));
  }
  CHECK_THAT(mj_getTotalmass(mj.m), Catch::Matchers::WithinAbs(e.mass_stage_total, 1e-9));
  // Gravity: MuJoCo's world is z up, the Model's world frame too.
  CHECK(mj.m->opt.gravity[2] == e.robot.model.gravity_W.z());
  compare(e.robot.model, mj, 8, 20261217u);
#endif
}

TEST_CASE("mjcf: MuJoCo's M and bias forces equal blue's on a chain with non-diagonal inertias and a rotated base",
          "[analysis][dynamics][mjcf][mujoco][tool]") {
#ifndef BLUE_HAVE_MUJOCO
  std::cout << "BLUE_TEST_SKIPPED: MuJoCo (libmujoco-dev) was not found when the build was configured\n";
  return;
#else
  // The BLUE chain with asymmetric, non-diagonal inertials and armature (fixtures.hpp), its
  // base frame turned and moved off the origin so that X_W0 is exercised in full.
  Model model = test::blue_like_model();
  model.X_W0 = Eigen::Translation3d(0.01, -0.02, 0.03) * Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()) *
               model.X_W0;
  Loaded mj;
  load(mj, model, RobotExtras{}, "chain");
  compare(model, mj, 8, 7u);
#endif
}

TEST_CASE("mjcf: MuJoCo's M and bias forces equal blue's on a chain whose joints are given by general "
          "placements (URDF-like origins, no DH row)", "[analysis][dynamics][mjcf][mujoco][placement][tool]") {
#ifndef BLUE_HAVE_MUJOCO
  std::cout << "BLUE_TEST_SKIPPED: MuJoCo (libmujoco-dev) was not found when the build was configured\n";
  return;
#else
  // Each joint placed by a seeded rotation about a random axis and a 5-20 cm offset: frames no DH
  // row can write (the offsets have a y component in the rotated frame), through the kernel's
  // placement branch and the MJCF writer's T(q = 0).
  Model model = test::blue_like_model();
  std::mt19937 rng(20261224u);
  std::uniform_real_distribution<double> u(-1.0, 1.0), len(0.05, 0.2);
  for (DhLink& l : model.link) {
    Eigen::Isometry3d P = Eigen::Isometry3d::Identity();
    P.linear() = Eigen::AngleAxisd(3.0 * u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()).toRotationMatrix();
    P.translation() = len(rng) * Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    l = placed_link(P);
  }
  Loaded mj;
  load(mj, model, RobotExtras{}, "placement");
  compare(model, mj, 8, 11u);
#endif
}

TEST_CASE("mjcf: with --floating-base every body's pose, centre of mass and inertia relative to the pelvis are "
          "blue's at seeded joint angles, and both point feet touch the ground at q = 0",
          "[analysis][dynamics][mjcf][mujoco][tool]") {
#ifndef BLUE_HAVE_MUJOCO
  std::cout << "BLUE_TEST_SKIPPED: MuJoCo (libmujoco-dev) was not found when the build was configured\n";
  return;
#else
  const BlueExport e = blue_export();
  const Model& model = e.robot.model;
  const int n = model.nq();
  MjcfOptions opt;
  opt.floating_base = true;
  Loaded mj;
  load(mj, model, e.extras, "floating", opt);
  REQUIRE(mj.m->nq == 7 + n);
  REQUIRE(mj.m->nv == 6 + n);
  CHECK_THAT(mj_getTotalmass(mj.m), Catch::Matchers::WithinAbs(e.mass_stage_total, 1e-9));
  const int root = floating_root(model);
  REQUIRE(root == 3);  // body C, the pelvis between the two hip-abduction joints
  // Body k of the Model (0 = the stance shin) by name in MuJoCo.
  std::vector<int> id(static_cast<std::size_t>(n + 1));
  for (int k = 0; k <= n; ++k) {
    id[k] = mj_name2id(mj.m, mjOBJ_BODY, (k == 0 ? model.base_name : model.body_names[k - 1]).c_str());
    REQUIRE(id[k] > 0);
  }
  CHECK(mj.m->body_parentid[id[root]] == 0);  // the pelvis hangs from the world, through the free joint
  // q = 0: the feet are the lowest points, one radius above the ground plane.
  mj_forward(mj.m, mj.d);
  const int stance = mj_name2id(mj.m, mjOBJ_GEOM, (model.base_name + "_contact").c_str());
  const int swing = mj_name2id(mj.m, mjOBJ_GEOM, (model.tool_name + "_contact").c_str());
  REQUIRE(stance >= 0);
  REQUIRE(swing >= 0);
  Data data(model);
  forward_kinematics(model, data, Eigen::VectorXd::Zero(n));
  const Eigen::Vector3d lift(0, 0, opt.foot_radius);
  CHECK((Eigen::Map<const Eigen::Vector3d>(mj.d->geom_xpos + 3 * stance) - lift).norm() < 1e-14);
  CHECK((Eigen::Map<const Eigen::Vector3d>(mj.d->geom_xpos + 3 * swing) - (data.X_W[n + 1].translation() + lift)).norm() <
        1e-14);
  // Seeded joint angles: poses, COMs and inertias of all bodies, seen from the pelvis.
  std::mt19937 rng(42u);
  double worst = 0;
  for (int s = 0; s < 8; ++s) {
    Eigen::VectorXd q(n);
    for (int i = 0; i < n; ++i) q[i] = std::uniform_real_distribution<double>(model.limit[i].lower, model.limit[i].upper)(rng);
    set_joints(model, mj, q, Eigen::VectorXd::Zero(n));
    mj_forward(mj.m, mj.d);
    forward_kinematics(model, data, q);
    INFO("state " << s << ": q = " << q.transpose() << " rad");
    const Eigen::Isometry3d mj_root = body_pose(mj, id[root]).inverse();
    const Eigen::Isometry3d blue_root = data.X_W[root].inverse();
    for (int k = 0; k <= n; ++k) {
      const Eigen::Isometry3d a = mj_root * body_pose(mj, id[k]);
      const Eigen::Isometry3d b = blue_root * data.X_W[k];
      const double pose_error = (a.matrix() - b.matrix()).cwiseAbs().maxCoeff();
      // Centre of mass and inertia about it, both in the pelvis frame.
      const Inertial& in = k == 0 ? *e.extras.base_inertial : model.body[k - 1];
      const Eigen::Vector3d com_mj = mj_root * Eigen::Map<const Eigen::Vector3d>(mj.d->xipos + 3 * id[k]);
      const Eigen::Vector3d com_blue = b * in.p_LLcm_L;
      const Eigen::Matrix3d R_mj =
          mj_root.linear() * Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(mj.d->ximat + 9 * id[k]);
      const Eigen::Matrix3d I_mj =
          R_mj * Eigen::Map<const Eigen::Vector3d>(mj.m->body_inertia + 3 * id[k]).asDiagonal() * R_mj.transpose();
      const Eigen::Matrix3d I_blue = b.linear() * in.I_LLcm_L * b.linear().transpose();
      CHECK(pose_error < 1e-12);
      CHECK((com_mj - com_blue).norm() < 1e-12);
      CHECK((I_mj - I_blue).cwiseAbs().maxCoeff() < 1e-15);
      CHECK_THAT(mj.m->body_mass[id[k]], Catch::Matchers::WithinRel(in.mass, 1e-15));
      worst = std::max(worst, pose_error);
    }
  }
  std::cout << "floating base: max pose difference to blue's forward kinematics " << worst << "\n";
#endif
}

TEST_CASE("mjcf: with the free joint at the stance shin, MuJoCo's joint block of M and its joint bias forces at "
          "rest of the base are blue's fixed-base D and C q̇ + G",
          "[analysis][dynamics][mjcf][mujoco][tool]") {
#ifndef BLUE_HAVE_MUJOCO
  std::cout << "BLUE_TEST_SKIPPED: MuJoCo (libmujoco-dev) was not found when the build was configured\n";
  return;
#else
  // A floating base whose free body is the fixed-base model's base: with the base at rest, the
  // joint rows of the floating model's M and bias forces do not depend on the base's freedom
  // (Featherstone 2008, sec. 9.3: the joint block of the floating-base CRBA is the fixed-base
  // mass matrix), so they must equal blue's D and C q̇ + G, the rotors included.
  const BlueExport e = blue_export();
  const Model& model = e.robot.model;
  const int n = model.nq();
  MjcfOptions opt;
  opt.floating_base = true;
  opt.root_body = 0;
  Loaded mj;
  load(mj, model, e.extras, "floating0", opt);
  std::mt19937 rng(11u);
  Data data(model);
  std::vector<double> M(static_cast<std::size_t>(mj.m->nv * mj.m->nv));
  for (int s = 0; s < 6; ++s) {
    Eigen::VectorXd q(n), v(n);
    for (int i = 0; i < n; ++i) {
      q[i] = std::uniform_real_distribution<double>(model.limit[i].lower, model.limit[i].upper)(rng);
      v[i] = std::uniform_real_distribution<double>(-3.0, 3.0)(rng);
    }
    // The base at its fixed-base pose (X_W0 lifted by the foot radius: a translation changes
    // neither M nor the bias forces), at rest.
    mj_resetData(mj.m, mj.d);
    set_joints(model, mj, q, v);
    mj_forward(mj.m, mj.d);
    mj_fullM(mj.m, M.data(), mj.d->qM);
    compute_dcg(model, data, q, v);
    INFO("state " << s);
    for (int i = 0; i < n; ++i) {
      const int di = mj.m->jnt_dofadr[mj_name2id(mj.m, mjOBJ_JOINT, model.joint_names[i].c_str())];
      for (int j = 0; j < n; ++j) {
        const int dj = mj.m->jnt_dofadr[mj_name2id(mj.m, mjOBJ_JOINT, model.joint_names[j].c_str())];
        CHECK(std::abs(M[static_cast<std::size_t>(di * mj.m->nv + dj)] - data.D(i, j)) <= 1e-9);
      }
      CHECK(std::abs(mj.d->qfrc_bias[di] - (data.Cqd[i] + data.G[i])) <= 1e-9);
    }
  }
#endif
}

TEST_CASE("tree: the free-base tree (rooted at the pelvis, and at the stance shin) gives MuJoCo's mass matrix "
          "(mj_fullM) and bias forces (qfrc_bias) of the exported floating-base MJCF on random states",
          "[analysis][dynamics][tree][mujoco][tool]") {
#ifndef BLUE_HAVE_MUJOCO
  std::cout << "BLUE_TEST_SKIPPED: MuJoCo (libmujoco-dev) was not found when the build was configured\n";
  return;
#else
  // MuJoCo's free joint: qpos = [p_WB, quat_WB (w x y z)], qvel = [ṗ_WB (world), ω_B (body)].
  // The tree's: v_base = [ω_B, v_B = R_WBᵀ ṗ_WB] (tree.hpp). With ν_tree = T ν_mj, T constant at
  // the state and Ṫ ν_mj = [0; -ω_B × v_B; 0], MuJoCo's terms are M_mj = Tᵀ M T and
  // bias_mj = Tᵀ (h + M Ṫ ν_mj).
  const BlueExport e = blue_export();
  const Model& model = e.robot.model;
  const int n = model.nq();
  for (int root : {3, 0}) {
    MjcfOptions opt;
    opt.floating_base = true;
    opt.root_body = root;
    Loaded mj;
    load(mj, model, e.extras, "tree" + std::to_string(root), opt);
    ChainTreeOptions topt;
    topt.root = RootJoint::free;
    topt.root_body = root;
    topt.base_inertial = e.extras.base_inertial;
    const TreeModel t = tree_from_chain(model, topt);
    REQUIRE(mj.m->nv == t.nv());
    CHECK_THAT(mj_getTotalmass(mj.m), Catch::Matchers::WithinRel(total_mass(t), 1e-14));
    // MuJoCo's velocity index of tree coordinate k (0..5 base, then the joints by name).
    std::vector<int> mj_dof(static_cast<std::size_t>(t.nv()));
    for (int k = 0; k < 6; ++k) mj_dof[k] = k;
    for (int i = 0; i < n; ++i)
      mj_dof[6 + i] = mj.m->jnt_dofadr[mj_name2id(mj.m, mjOBJ_JOINT, model.joint_names[i].c_str())];
    TreeData td(t);
    std::mt19937 rng(314u + root);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<double> Mmj(static_cast<std::size_t>(t.nv() * t.nv()));
    double worst_M = 0, worst_h = 0;
    for (int s = 0; s < 8; ++s) {
      Eigen::VectorXd q(n), qd(n);
      for (int i = 0; i < n; ++i) {
        q[i] = std::uniform_real_distribution<double>(model.limit[i].lower, model.limit[i].upper)(rng);
        qd[i] = 3 * u(rng);
      }
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() = Eigen::Vector3d(u(rng), u(rng), 0.5 + u(rng));
      const Eigen::Quaterniond quat = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
      X.linear() = quat.toRotationMatrix();
      const Eigen::Vector3d w_B(3 * u(rng), 3 * u(rng), 3 * u(rng)), pdot_W(u(rng), u(rng), u(rng));
      // MuJoCo's state.
      mj_resetData(mj.m, mj.d);
      set_joints(model, mj, q, qd);
      for (int k = 0; k < 3; ++k) mj.d->qpos[k] = X.translation()[k], mj.d->qvel[k] = pdot_W[k], mj.d->qvel[3 + k] = w_B[k];
      mj.d->qpos[3] = quat.w(), mj.d->qpos[4] = quat.x(), mj.d->qpos[5] = quat.y(), mj.d->qpos[6] = quat.z();
      mj_forward(mj.m, mj.d);
      mj_fullM(mj.m, Mmj.data(), mj.d->qM);
      // The tree's state and terms.
      const Eigen::VectorXd tq = tree_configuration(t, X, q);
      Eigen::VectorXd tv(t.nv());
      tv << w_B, X.linear().transpose() * pdot_W, qd;
      tree_crba(t, td, tq);
      const Eigen::MatrixXd M = td.M;
      Eigen::VectorXd extra = Eigen::VectorXd::Zero(t.nv());
      extra.segment<3>(3) = -w_B.cross(tv.segment<3>(3));
      const Eigen::VectorXd h = tree_bias(t, td, tq, tv) + M * extra;
      // T: tree coordinate k from MuJoCo's coordinates.
      Eigen::MatrixXd T = Eigen::MatrixXd::Zero(t.nv(), t.nv());
      T.block<3, 3>(0, 3).setIdentity();
      T.block<3, 3>(3, 0) = X.linear().transpose();
      for (int i = 0; i < n; ++i) T(6 + i, mj_dof[6 + i]) = 1;
      const Eigen::MatrixXd M_mj_pred = T.transpose() * M * T;
      const Eigen::VectorXd h_mj_pred = T.transpose() * h;
      INFO("root body " << root << ", state " << s);
      for (int i = 0; i < t.nv(); ++i) {
        for (int j = 0; j < t.nv(); ++j) {
          const double dm = std::abs(Mmj[static_cast<std::size_t>(i * t.nv() + j)] - M_mj_pred(i, j));
          CHECK(dm <= 1e-9);
          worst_M = std::max(worst_M, dm);
        }
        CHECK(std::abs(mj.d->qfrc_bias[i] - h_mj_pred[i]) <= 1e-9);
        worst_h = std::max(worst_h, std::abs(mj.d->qfrc_bias[i] - h_mj_pred[i]));
      }
    }
    std::cout << "free-base tree rooted at body " << root << " vs MuJoCo " << mj_versionString()
              << ": max |M| difference " << worst_M << " kg*m^2, max |bias| difference " << worst_h << " N, N*m\n";
  }
#endif
}

TEST_CASE("motion: a squat recorded from MuJoCo (the exported free-base MJCF on its own soft point-foot contacts, PD "
          "joint control) gives back MuJoCo's joint torques and foot forces through solve_motion's CSV path",
          "[analysis][dynamics][motion][csv][mujoco][tool]") {
#ifndef BLUE_HAVE_MUJOCO
  std::cout << "BLUE_TEST_SKIPPED: MuJoCo (libmujoco-dev) was not found when the build was configured\n";
  return;
#else
  // The robot: BLUE's design, the floating-base tree of `blue dynamics motion` and the MJCF
  // of `blue export --floating-base` (free joint at the pelvis C, a contact sphere at each point
  // foot, centred on the foot point, and a ground plane).
  const design::Design des = design::load_embedded_design();
  const BlueExport e = blue_export();
  const Model& model = e.robot.model;
  const StandingRobot robot = build_standing_robot(*des.dynamics, model, e.extras.base_inertial);
  const TreeModel& t = robot.tree;
  const int nj = t.nj();
  MjcfOptions opt;
  opt.floating_base = true;
  opt.foot_radius = 1e-4;   // [m] small: the sphere's contact point is r below blue's foot point (see the tolerance)
  opt.timestep = 2e-4;      // [s]
  // Stiff contacts: time constant 2 ms, critically damped (solref), impedance close to 1 from the
  // first 0.1 mm of penetration (solimp); the time constant is 10 timesteps (MuJoCo's rule: >= 2).
  opt.contact_time_constant = 0.002;
  opt.contact_damping_ratio = 1.0;
  opt.contact_solimp = {0.99, 0.999, 1e-4, 0.5, 2};
  Loaded mj;
  load(mj, model, e.extras, "recorded", opt);
  mj.m->opt.disableflags &= ~mjDSBL_CONSTRAINT;  // contacts on (load() switches them off)
  int geom_foot[2] = {mj_name2id(mj.m, mjOBJ_GEOM, (model.base_name + "_contact").c_str()),
                      mj_name2id(mj.m, mjOBJ_GEOM, (model.tool_name + "_contact").c_str())};
  REQUIRE(geom_foot[0] >= 0);
  REQUIRE(geom_foot[1] >= 0);
  // The exported softness reached MuJoCo on the feet and the ground.
  for (int g = 0; g < mj.m->ngeom; ++g) {
    CHECK(mj.m->geom_solref[mjNREF * g] == 0.002);
    CHECK(mj.m->geom_solimp[mjNIMP * g + 2] == 1e-4);
  }
  // Feet of the tree in the MJCF: r_foot on the stance shin (geom 0), l_foot the tool point (geom 1).
  REQUIRE(robot.contacts.feet.size() == 2);
  REQUIRE(t.bodies[robot.contacts.feet[0].body].name == model.base_name);
  // MuJoCo's dof / qpos address of each tree joint.
  std::vector<int> dof(nj), qadr(nj);
  for (int j = 0; j < nj; ++j) {
    const int id = mj_name2id(mj.m, mjOBJ_JOINT, t.joint_names[j].c_str());
    REQUIRE(id >= 0);
    dof[j] = mj.m->jnt_dofadr[id], qadr[j] = mj.m->jnt_qposadr[id];
  }
  // Start: blue's quasi-static stand on both feet (the CoM over the line between them), at rest.
  MotionSpec stand;
  for (const auto& m : des.dynamics->motions)
    if (m.name == "stand") stand = m;
  REQUIRE(stand.name == "stand");
  const MotionResult st = solve_motion(t, robot.contacts, stand);
  const Eigen::Isometry3d X0 = st.samples.front().X_W_root;
  const Eigen::VectorXd q_stand = des.dynamics->robot.standing;
  mj_resetData(mj.m, mj.d);
  {
    const Eigen::Quaterniond quat(X0.linear());
    for (int k = 0; k < 3; ++k) mj.d->qpos[k] = X0.translation()[k] + (k == 2 ? opt.foot_radius : 0.0);
    mj.d->qpos[3] = quat.w(), mj.d->qpos[4] = quat.x(), mj.d->qpos[5] = quat.y(), mj.d->qpos[6] = quat.z();
    for (int j = 0; j < nj; ++j) mj.d->qpos[qadr[j]] = q_stand[j];
  }
  mj_forward(mj.m, mj.d);
  // Same robot, same frames: the sphere centres are blue's foot points lifted by r.
  {
    TreeData d(t);
    tree_forward_kinematics(t, d, tree_configuration(t, X0, q_stand));
    for (int f = 0; f < 2; ++f) {
      const FootContact& fc = robot.contacts.feet[f];
      const Eigen::Vector3d p = d.X_WB[fc.body] * fc.X_BF.translation() + Eigen::Vector3d(0, 0, opt.foot_radius);
      CHECK((Eigen::Map<const Eigen::Vector3d>(mj.d->geom_xpos + 3 * geom_foot[f]) - p).norm() < 1e-12);
    }
  }
  // The controller: joint PD to a slow squat, q_ref = standing + A (1 - cos(2π t / T)) / 2 on both
  // knees and hip flexions (the signs of blue.yaml's squat), T = 1.5 s, A = 12 deg.
  const double T = 1.0, A = 10 * M_PI / 180, kp = 30.0, kd = 1.0;  // [s], [rad], [N*m/rad], [N*m*s/rad]
  const double sign[6] = {1, -1, 0, 0, 1, -1};  // r_knee, r_hip_flexion, r_hip_abd, l_hip_abd, l_hip_flexion, l_knee
  REQUIRE(t.joint_names[0] == "r_knee");
  REQUIRE(t.joint_names[5] == "l_knee");
  const double duration = 1.0, h = mj.m->opt.timestep;
  const int steps = static_cast<int>(std::lround(duration / h));
  // Recorded per step: the CSV row (state before the step) and MuJoCo's forces of that state.
  namespace fs = std::filesystem;
  const fs::path csv = fs::temp_directory_path() / ("blue-mujoco-squat-" + std::to_string(::getpid()) + ".csv");
  std::ofstream out(csv);
  out << "t_s,base_x_m,base_y_m,base_z_m,base_roll_rad,base_pitch_rad,base_yaw_rad";
  for (const auto& j : t.joint_names) out << ',' << j << "_rad";
  for (const auto& f : robot.contacts.feet) out << ',' << f.name << "_contact";
  out << '\n';
  out.precision(17);
  std::vector<Eigen::VectorXd> mj_tau;
  std::vector<std::array<Eigen::Vector3d, 2>> mj_force;
  for (int k = 0; k < steps; ++k) {
    const double time = k * h;
    for (int j = 0; j < nj; ++j) {
      const double ref = q_stand[j] + sign[j] * A * 0.5 * (1 - std::cos(2 * M_PI * time / T));
      const double tau = kp * (ref - mj.d->qpos[qadr[j]]) - kd * mj.d->qvel[dof[j]];
      mj.d->ctrl[j] = tau / mj.m->actuator_gear[6 * j];
      REQUIRE(mj.m->actuator_trnid[2 * j] == mj_name2id(mj.m, mjOBJ_JOINT, t.joint_names[j].c_str()));
    }
    // Row k: the state of step k (base frame, rpy as URDF: R = Rz Ry Rx; the ground at z = r).
    const Eigen::Matrix3d R =
        Eigen::Quaterniond(mj.d->qpos[3], mj.d->qpos[4], mj.d->qpos[5], mj.d->qpos[6]).normalized().toRotationMatrix();
    out << time << ',' << mj.d->qpos[0] << ',' << mj.d->qpos[1] << ',' << mj.d->qpos[2] - opt.foot_radius << ','
        << std::atan2(R(2, 1), R(2, 2)) << ',' << std::asin(-R(2, 0)) << ',' << std::atan2(R(1, 0), R(0, 0));
    for (int j = 0; j < nj; ++j) out << ',' << mj.d->qpos[qadr[j]];
    mj_step(mj.m, mj.d);  // forward at step k's state, then the semi-implicit Euler update
    // Forces of step k's state: actuator + passive (damping) at each joint, contacts per foot in W.
    Eigen::VectorXd tau(nj);
    for (int j = 0; j < nj; ++j) tau[j] = mj.d->qfrc_actuator[dof[j]] + mj.d->qfrc_passive[dof[j]];
    std::array<Eigen::Vector3d, 2> f{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
    for (int c = 0; c < mj.d->ncon; ++c) {
      const mjContact& con = mj.d->contact[c];
      mjtNum f6[6];
      mj_contactForce(mj.m, mj.d, c, f6);
      const Eigen::Matrix3d frame = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(con.frame);
      const Eigen::Vector3d f_W = frame.transpose() * Eigen::Vector3d(f6[0], f6[1], f6[2]);  // on geom2, along the normal 1 -> 2
      for (int i = 0; i < 2; ++i) {
        if (con.geom2 == geom_foot[i]) f[i] += f_W;
        if (con.geom1 == geom_foot[i]) f[i] -= f_W;
      }
    }
    for (int i = 0; i < 2; ++i) out << ',' << (f[i].z() > 0 ? 1 : 0);
    out << '\n';
    mj_tau.push_back(tau);
    mj_force.push_back(f);
  }
  out.close();
  // blue's contact inverse dynamics of the record.
  MotionSpec rec;
  rec.name = "mujoco_squat";
  rec.source = MotionSource::csv;
  rec.csv_path = csv.string();
  rec.filter_half_window = 2;
  const MotionResult r = solve_motion(t, robot.contacts, rec);
  fs::remove(csv);
  REQUIRE(static_cast<int>(r.samples.size()) == steps);
  for (const auto& why : r.reasons) std::cout << "  " << why << '\n';
  // Compare after the first 0.1 s (the feet settling into the soft ground) and away from the end.
  TreeData d(t);
  Eigen::Matrix<double, 6, Eigen::Dynamic> J0(6, t.nv()), J1(6, t.nv());
  double max_tau = 0, sum_tau = 0, max_f = 0, sum_f = 0, max_internal = 0, max_pitch = 0, max_fz = 0;
  long n_tau = 0, n_f = 0;
  for (int k = static_cast<int>(0.1 / h); k + 3 < steps; ++k) {
    const MotionSample& s = r.samples[k];
    REQUIRE(s.active[0]);
    REQUIRE(s.active[1]);
    // The internal force along the line between the two point feet is not fixed by the motion:
    // blue takes the minimum norm, MuJoCo's soft contacts what their compliance gives. blue's
    // forces and torques are moved to MuJoCo's internal force before comparing.
    tree_forward_kinematics(t, d, s.q);
    const FootContact &a = robot.contacts.feet[0], &b = robot.contacts.feet[1];
    const Eigen::Vector3d pa = d.X_WB[a.body] * a.X_BF.translation(), pb = d.X_WB[b.body] * b.X_BF.translation();
    const Eigen::Vector3d u = (pb - pa).normalized();
    const double internal = (mj_force[k][0] - s.contact.feet[0].force_W).dot(u);
    const Eigen::Vector3d fa = s.contact.feet[0].force_W + internal * u, fb = s.contact.feet[1].force_W - internal * u;
    point_jacobian(t, d, a.body, a.X_BF.translation(), J0);
    point_jacobian(t, d, b.body, b.X_BF.translation(), J1);
    const Eigen::VectorXd tau = s.contact.tau - (J0.topRows<3>().rightCols(nj).transpose() * (internal * u) -
                                                 J1.topRows<3>().rightCols(nj).transpose() * (internal * u));
    for (int j = 0; j < nj; ++j) {
      const double err = std::abs(tau[j] - mj_tau[k][j]);
      max_tau = std::max(max_tau, err), sum_tau += err * err, ++n_tau;
    }
    for (int i = 0; i < 2; ++i) {
      const double err = ((i == 0 ? fa : fb) - mj_force[k][i]).norm();
      max_f = std::max(max_f, err), sum_f += err * err, ++n_f;
      max_fz = std::max(max_fz, mj_force[k][i].z());
    }
    max_internal = std::max(max_internal, std::abs(internal));
    const Eigen::Matrix3d Rrel = s.X_W_root.linear() * X0.linear().transpose();
    max_pitch = std::max(max_pitch, std::acos(std::clamp(Rrel(2, 2), -1.0, 1.0)));
  }
  double max_tau_mj = 0;
  for (const auto& x : mj_tau) max_tau_mj = std::max(max_tau_mj, x.cwiseAbs().maxCoeff());
  std::cout << "MuJoCo " << mj_versionString() << " squat recorded at " << h << " s: joint torque error max "
            << max_tau << " RMS " << std::sqrt(sum_tau / n_tau) << " N*m (largest |tau| " << max_tau_mj
            << "), foot force error max " << max_f << " RMS " << std::sqrt(sum_f / n_f) << " N (largest f_z " << max_fz
            << "), internal force " << max_internal << " N, root tilt " << max_pitch * 180 / M_PI << " deg\n";
  // The tolerance. Measured with MuJoCo 2.2.2 (r = 0.1 mm): torque error max 1.7e-4 N*m, RMS 4.0e-5
  // N*m (of a 0.66 N*m peak); force error max 6.0e-5 N, RMS 2.7e-5 N (of 13.2 N). Where it comes from:
  // - the sphere: MuJoCo's contact acts r below blue's point foot (the sphere centre), so its
  //   tangential force f_t (up to 0.8 N here, growing as the robot tips) has a moment r f_t about
  //   blue's foot: the largest term, proportional to r (measured: r = 1 mm gives 1.3e-3 N*m and
  //   5.5e-4 N, r = 0.01 mm 5e-5 N*m and 2e-5 N);
  // - what is left at r -> 0: MuJoCo's soft contacts (a regularized, slightly compliant
  //   constraint: the feet sink and creep a little, so blue's "foot at rest" is not exactly
  //   MuJoCo's), the Savitzky-Golay quadratic over 5 samples (1 ms) that smooths q̈ where the
  //   contact force changes fastest, and the timestep: the record's central differences stand
  //   h/2 off MuJoCo's semi-implicit Euler velocity (a q̇ error of h q̈ / 2 in the Coriolis terms).
  // The bounds below are about 5x the measured maxima: 0.15 % of the peak torque, 4e-5 of the weight.
  CHECK(max_tau <= 1e-3);
  CHECK(std::sqrt(sum_tau / n_tau) <= 2e-4);
  CHECK(max_f <= 5e-4);
  CHECK(std::sqrt(sum_f / n_f) <= 2e-4);
  // The motion means something: the robot squats 10 deg at knees and hips and tips, on both feet, but stays up.
  CHECK(max_tau_mj > 0.3);
  CHECK(max_pitch < 10 * M_PI / 180);
  CHECK(max_fz > 10);
#endif
}
