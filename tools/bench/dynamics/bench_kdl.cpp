// Peer benchmark: the BLUE robot's 6-DoF chain (embedded design, the design's own inertials)
// built in Orocos KDL from the same modified-DH rows, timed side by side with blue's fast path
// in one process. KDL: ChainDynParam::JntToMass + JntToCoriolis + JntToGravity. blue:
// crba + bias_forces + generalized_gravity (three calls, like KDL's), the fused crba_bias, and
// the Christoffel path compute_dcg. First checks that both give the same M, C q̇ and G.
// Not a test: it prints timings (process CPU time, best of --reps rounds).
//   bench_kdl [--quick] [--reps N]
// Built only when KDL is found (Debian: liborocos-kdl-dev).
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <random>
#include <string>
#include <vector>

#include "analysis/design/design.hpp"
#include "analysis/dynamics/crba.hpp"
#include "analysis/dynamics/dcg.hpp"
#include "analysis/dynamics/motors.hpp"
#include "analysis/dynamics/rnea.hpp"
#include "check/design_inputs.hpp"

using namespace blue::dynamics;

namespace {

double cpu_now() {
  timespec ts;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

// Best of `reps` rounds of `calls` calls [s per call].
template <class F>
double best_per_call(F&& f, long calls, int reps) {
  for (long i = 0; i < calls / 10; ++i) f(i);  // warm up
  double best = 1e30;
  for (int r = 0; r < reps; ++r) {
    const double t0 = cpu_now();
    for (long i = 0; i < calls; ++i) f(i);
    best = std::min(best, (cpu_now() - t0) / calls);
  }
  return best;
}

KDL::Frame to_kdl(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2)),
                    KDL::Vector(X.translation().x(), X.translation().y(), X.translation().z()));
}

// Row i's fixed part before its joint: RotX(α_{i-1}) TransX(a_{i-1}).
KDL::Frame pre_joint(const DhLink& l) { return KDL::Frame(KDL::Rotation::RotX(l.alpha), KDL::Vector(l.a, 0, 0)); }

// The chain in KDL: a fixed root segment carries X_W0 and row 1's fixed part; segment i turns
// about z by q_i + θ_offset, then TransZ(d_i) to frame {i}, then row i+1's fixed part (so that
// the tip of segment i is the root of joint i+1). KDL wants each inertia in its segment's tip
// frame: body i's inertial (given in {i}) is re-expressed there. The armature goes in as the
// joint's rotor inertia.
KDL::Chain kdl_chain(const Model& m) {
  KDL::Chain chain;
  const int n = m.nq();
  chain.addSegment(KDL::Segment("base", KDL::Joint(KDL::Joint::Fixed), to_kdl(m.X_W0) * pre_joint(m.link[0])));
  for (int i = 0; i < n; ++i) {
    const DhLink& l = m.link[i];
    const KDL::Frame next = i + 1 < n ? pre_joint(m.link[i + 1]) : KDL::Frame::Identity();
    const KDL::Frame f_tip = KDL::Frame(KDL::Vector(0, 0, l.d)) * next;
    const Inertial& b = m.body[i];
    const Eigen::Matrix3d& I = b.I_LLcm_L;
    const KDL::RigidBodyInertia in_link(
        b.mass, KDL::Vector(b.p_LLcm_L.x(), b.p_LLcm_L.y(), b.p_LLcm_L.z()),
        KDL::RotationalInertia(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2)));
    const KDL::RigidBodyInertia in_tip = next.Inverse() * in_link;
    const KDL::Joint joint(m.joint_names[i], KDL::Joint::RotZ, 1.0, l.theta_offset, m.armature[i]);
    // KDL's Segment takes the tip frame at q = 0 and removes joint.pose(0) from it, so the
    // frame after the joint goes in with the offset rotation in front.
    chain.addSegment(KDL::Segment(m.body_names[i], joint, joint.pose(0.0) * f_tip, in_tip));
  }
  return chain;
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  int reps = 7;
  for (int k = 1; k < argc; ++k) {
    if (std::strcmp(argv[k], "--quick") == 0) quick = true;
    else if (std::strcmp(argv[k], "--reps") == 0 && k + 1 < argc) reps = std::max(1, std::atoi(argv[++k]));
  }
  const blue::design::Design d = blue::design::load_embedded_design();
  const BuiltRobot b = blue::check::build_robot(d);
  const Model& m = b.model;
  const int n = m.nq();
  const KDL::Chain chain = kdl_chain(m);
  KDL::ChainDynParam kdl(chain, KDL::Vector(m.gravity_W.x(), m.gravity_W.y(), m.gravity_W.z()));
  Data data(m), ref(m);
  const int S = 64;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<Eigen::VectorXd> qs(S, Eigen::VectorXd(n)), vs(S, Eigen::VectorXd(n));
  std::vector<KDL::JntArray> kq(S, KDL::JntArray(n)), kv(S, KDL::JntArray(n));
  for (int s = 0; s < S; ++s)
    for (int i = 0; i < n; ++i) {
      qs[s][i] = U(rng), vs[s][i] = 2 * U(rng);
      kq[s](i) = qs[s][i], kv[s](i) = vs[s][i];
    }
  KDL::JntSpaceInertiaMatrix H(n);
  KDL::JntArray cor(n), grav(n);

  // Same numbers first: KDL against the Christoffel path and against CRBA / RNEA.
  double dM = 0, dC = 0, dG = 0, dM_fast = 0, dB_fast = 0, sM = 0, sB = 0, sG = 0;
  for (int s = 0; s < S; ++s) {
    compute_dcg(m, ref, qs[s], vs[s]);
    crba_bias(m, data, qs[s], vs[s]);
    if (kdl.JntToMass(kq[s], H) < 0 || kdl.JntToCoriolis(kq[s], kv[s], cor) < 0 || kdl.JntToGravity(kq[s], grav) < 0) {
      std::fprintf(stderr, "bench_kdl: a KDL solver returned an error\n");
      return 2;
    }
    dM = std::max(dM, (H.data - ref.D).cwiseAbs().maxCoeff());
    dC = std::max(dC, (cor.data - ref.Cqd).cwiseAbs().maxCoeff());
    dG = std::max(dG, (grav.data - ref.G).cwiseAbs().maxCoeff());
    dM_fast = std::max(dM_fast, (data.D - ref.D).cwiseAbs().maxCoeff());
    dB_fast = std::max(dB_fast, (data.bias - ref.Cqd - ref.G).cwiseAbs().maxCoeff());
    sM = std::max(sM, ref.D.cwiseAbs().maxCoeff());
    sB = std::max(sB, (ref.Cqd + ref.G).cwiseAbs().maxCoeff());
    sG = std::max(sG, ref.G.cwiseAbs().maxCoeff());
  }
  std::printf("BLUE 6-DoF chain, %d seeded states; largest difference to compute_dcg (relative to the largest entry):\n", S);
  std::printf("  KDL  M %.1e  C q̇ %.1e  G %.1e\n", dM / sM, dC / sB, dG / sG);
  std::printf("  CRBA M %.1e  RNEA C q̇ + G %.1e\n", dM_fast / sM, dB_fast / sB);
  if (!(dM / sM < 1e-9 && dC / sB < 1e-9 && dG / sG < 1e-9)) {
    std::fprintf(stderr, "bench_kdl: KDL's chain does not reproduce the model; timings would compare different work\n");
    return 1;
  }

  const long calls = quick ? 20000 : 200000;
  double sink = 0;
  const double t_kdl_mass = best_per_call([&](long i) { kdl.JntToMass(kq[i % S], H); sink += H(0, 0); }, calls, reps);
  const double t_kdl_all = best_per_call(
      [&](long i) {
        kdl.JntToMass(kq[i % S], H);
        kdl.JntToCoriolis(kq[i % S], kv[i % S], cor);
        kdl.JntToGravity(kq[i % S], grav);
        sink += H(0, 0) + cor(0) + grav(0);
      },
      calls, reps);
  const double t_crba = best_per_call([&](long i) { crba(m, data, qs[i % S]); sink += data.D(0, 0); }, calls, reps);
  const double t_three = best_per_call(
      [&](long i) {
        crba(m, data, qs[i % S]);
        bias_forces(m, data, qs[i % S], vs[i % S]);
        generalized_gravity(m, data, qs[i % S]);
        sink += data.D(0, 0) + data.bias[0] + data.G[0];
      },
      calls, reps);
  const double t_fused = best_per_call(
      [&](long i) {
        crba_bias(m, data, qs[i % S], vs[i % S]);
        sink += data.D(0, 0) + data.bias[0] + data.G[0];
      },
      calls, reps);
  const double t_dcg = best_per_call([&](long i) { compute_dcg(m, ref, qs[i % S], vs[i % S]); sink += ref.Cqd[0]; },
                                     calls / 4, reps);
  std::printf("%ld calls per round, best of %d rounds, process CPU time per call:\n", calls, reps);
  std::printf("  KDL  JntToMass                                     %7.3f us\n", 1e6 * t_kdl_mass);
  std::printf("  KDL  JntToMass + JntToCoriolis + JntToGravity      %7.3f us\n", 1e6 * t_kdl_all);
  std::printf("  blue crba                                          %7.3f us\n", 1e6 * t_crba);
  std::printf("  blue crba + bias_forces + generalized_gravity      %7.3f us\n", 1e6 * t_three);
  std::printf("  blue crba_bias (D, C q̇ + G, G in one pass)         %7.3f us\n", 1e6 * t_fused);
  std::printf("  blue compute_dcg (Christoffel: D, C, C q̇, G)       %7.3f us\n", 1e6 * t_dcg);
  std::printf("  KDL / blue: %.1fx (three calls each), %.1fx (KDL's three vs the fused pass)\n", t_kdl_all / t_three,
              t_kdl_all / t_fused);
  return sink == 12345.678 ? 1 : 0;
}
