// The stance shin's loads from the dynamics: see stance_loads.hpp.
#include "analysis/loads/stance_loads.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "analysis/dynamics/model.hpp"
#include "analysis/dynamics/motion.hpp"
#include "analysis/dynamics/motors.hpp"
#include "core/input_error.hpp"

namespace blue::loads {
namespace {

// The three governing instants of a stance load: the largest in-plane moment |M_z| at the hole,
// the largest in-plane force |(F_x, F_y)| and the largest lateral force |F_z| (domain frame).
class GoverningInstants {
 public:
  // Offers one instant's load at the hole; `fill` completes a HoleLoad kept for a new maximum.
  template <class Fill>
  void offer(const Eigen::Vector3d& f, const Eigen::Vector3d& m, Fill fill) {
    const double value[3] = {std::abs(m.z()), std::hypot(f.x(), f.y()), std::abs(f.z())};
    for (int c = 0; c < 3; ++c) {
      if (!(value[c] > best_value_[c])) continue;
      best_value_[c] = value[c];
      best_[c].force = f;
      best_[c].moment = m;
      fill(best_[c]);
    }
  }
  bool empty() const { return best_value_[0] < 0; }
  // The loads named prefix + "_peak_moment", "_peak_force", "_peak_lateral" (the last omitted
  // when below 1e-9 N: a planar motion has no lateral case).
  std::vector<HoleLoad> loads(const std::string& prefix) const {
    static const char* kSuffix[3] = {"_peak_moment", "_peak_force", "_peak_lateral"};
    static const char* kWhat[3] = {"largest in-plane moment |M_z| at the hole", "largest in-plane force |(F_x, F_y)|",
                                   "largest lateral (through-thickness) force |F_z|"};
    std::vector<HoleLoad> out;
    for (int c = 0; c < 3; ++c) {
      if (c == 2 && !(best_value_[c] > 1e-9)) continue;
      HoleLoad h = best_[c];
      h.name = prefix + kSuffix[c];
      h.description = kWhat[c];
      out.push_back(h);
    }
    return out;
  }

 private:
  HoleLoad best_[3];
  double best_value_[3] = {-1.0, -1.0, -1.0};
};

}  // namespace

std::vector<BaseWrench> base_wrench_series(const dynamics::Model& model, const Eigen::VectorXd& t,
                                           const Eigen::MatrixXd& q, const Eigen::MatrixXd& qd) {
  const int n = model.nq();
  const Eigen::Index s = t.size();
  if (s < 3) throw InputError("stance loads: a run needs at least 3 recorded samples, got " + std::to_string(s));
  if (q.rows() != s || qd.rows() != s || q.cols() != n || qd.cols() != n)
    throw InputError("stance loads: recorded q and q̇ must be " + std::to_string(s) + " x " + std::to_string(n));
  dynamics::Data d(model);
  // Momenta P and H_O and the gravity terms M g, sum p x m g at every sample.
  std::vector<Eigen::Vector3d> P(static_cast<std::size_t>(s)), H(P), Mg(P), pxMg(P);
  for (Eigen::Index k = 0; k < s; ++k) {
    const Eigen::VectorXd qk = q.row(k).transpose();
    dynamics::forward_kinematics(model, d, qk);
    Eigen::Vector3d p_sum = Eigen::Vector3d::Zero(), h_sum = Eigen::Vector3d::Zero();
    Eigen::Vector3d g_sum = Eigen::Vector3d::Zero(), gm_sum = Eigen::Vector3d::Zero();
    for (int b = 0; b < n; ++b) {
      Eigen::Vector3d v = Eigen::Vector3d::Zero(), w = Eigen::Vector3d::Zero();
      for (int j = 0; j <= b; ++j) {
        v += d.z_W[j].cross(d.p_WBcm[b] - d.o_W[j]) * qd(k, j);
        w += d.z_W[j] * qd(k, j);
      }
      const double m = model.body[b].mass;
      p_sum += m * v;
      h_sum += d.p_WBcm[b].cross(m * v) + d.I_W[b] * w;
      g_sum += m * model.gravity_W;
      gm_sum += d.p_WBcm[b].cross(m * model.gravity_W);
    }
    const auto i = static_cast<std::size_t>(k);
    P[i] = p_sum;
    H[i] = h_sum;
    Mg[i] = g_sum;
    pxMg[i] = gm_sum;
  }
  std::vector<BaseWrench> out(static_cast<std::size_t>(s));
  for (Eigen::Index k = 0; k < s; ++k) {
    const Eigen::Index a = k == 0 ? 0 : k - 1, b = k == s - 1 ? s - 1 : k + 1;
    const double dt = t[b] - t[a];
    if (!(dt > 0)) throw InputError("stance loads: recorded sample times must increase (t = " + std::to_string(t[a]) + " s)");
    const auto i = static_cast<std::size_t>(k);
    BaseWrench& wr = out[i];
    wr.time = t[k];
    wr.force = (P[static_cast<std::size_t>(b)] - P[static_cast<std::size_t>(a)]) / dt - Mg[i];
    wr.moment = (H[static_cast<std::size_t>(b)] - H[static_cast<std::size_t>(a)]) / dt - pxMg[i];
  }
  return out;
}

std::vector<HoleLoad> stance_hole_loads(const dynamics::Model& model, const std::vector<dynamics::TrajectoryRun>& runs,
                                        const Eigen::Isometry3d& X_0D, const Eigen::Vector3d& hole_D,
                                        const std::string& prefix) {
  if (runs.empty()) throw InputError("stance loads: the dynamics has no trajectory runs");
  // Domain frame in W: W <- {0} <- D. The hole centre in W, and the rotation W -> D.
  const Eigen::Isometry3d X_WD = model.X_W0 * X_0D;
  const Eigen::Vector3d p_hole_W = X_WD * hole_D;
  const Eigen::Matrix3d R_DW = X_WD.linear().transpose();
  GoverningInstants best;
  for (const dynamics::TrajectoryRun& run : runs) {
    // The reference motion: what the robot must carry to move as designed (as the actuators'
    // dynamics demand). A closed-loop run that loses track (a saturated knee folding onto its
    // end stop) is the motor verdict's failure, not a shin load.
    const std::vector<BaseWrench> series = base_wrench_series(model, run.sim.t, run.sim.q_ref, run.sim.qd_ref);
    for (const BaseWrench& w : series) {
      // The ground's wrench on the base at the foot (O), moved to the hole: M_h = M_O + (O - p_h) x F.
      const Eigen::Vector3d f = R_DW * w.force;
      const Eigen::Vector3d m = R_DW * (w.moment - p_hole_W.cross(w.force));
      best.offer(f, m, [&](HoleLoad& h) {
        h.trajectory = run.name;
        h.time = w.time;
      });
    }
  }
  return best.loads(prefix);
}

std::vector<HoleLoad> stance_hole_loads_from_motions(const dynamics::Model& chain,
                                                     const std::vector<dynamics::MotionResult>& motions, int foot,
                                                     const Eigen::Vector3d& p_foot_0, int root_frame,
                                                     const Eigen::Isometry3d& X_0D, const Eigen::Vector3d& hole_D,
                                                     double joint_capacity, const std::string& prefix) {
  const int n = chain.nq();
  if (root_frame < 0 || root_frame > n) throw ComputationError("stance loads: root frame out of range");
  const Eigen::Vector3d p_hole_0 = X_0D * hole_D;
  const Eigen::Matrix3d R_D0 = X_0D.linear().transpose();
  GoverningInstants best;
  for (const dynamics::MotionResult& r : motions) {
    // Chain joint i is the motion's coordinate col[i] (q index 7 + col[i]: free root).
    std::vector<int> col(static_cast<std::size_t>(n), -1);
    for (int i = 0; i < n; ++i)
      for (std::size_t c = 0; c < r.joint_names.size(); ++c)
        if (r.joint_names[c] == chain.joint_names[static_cast<std::size_t>(i)]) col[static_cast<std::size_t>(i)] = static_cast<int>(c);
    if (std::find(col.begin(), col.end(), -1) != col.end())
      throw ComputationError("stance loads: motion '" + r.name + "' lacks a joint of the chain");
    for (const dynamics::MotionSample& s : r.samples) {
      if (foot < 0 || static_cast<std::size_t>(foot) >= s.active.size() || !s.active[static_cast<std::size_t>(foot)]) continue;
      // X_W0 = X_W_root * X_0root(q)^-1: the chain's frame {0} where the motion puts it.
      Eigen::Isometry3d X_0root = Eigen::Isometry3d::Identity();
      for (int k = 1; k <= root_frame; ++k)
        X_0root = X_0root * dynamics::dh_transform(chain.link[static_cast<std::size_t>(k - 1)],
                                                    s.q[7 + col[static_cast<std::size_t>(k - 1)]]);
      const Eigen::Matrix3d R_0W = (s.X_W_root * X_0root.inverse()).linear().transpose();
      const dynamics::FootWrench& fw = s.contact.feet[static_cast<std::size_t>(foot)];
      const Eigen::Vector3d f0 = R_0W * fw.force_W;
      const Eigen::Vector3d m0 = R_0W * fw.moment_W + (p_foot_0 - p_hole_0).cross(f0);
      const double demand = std::abs(s.contact.tau[col[0]]);
      const double scale = demand > joint_capacity && demand > 0 ? joint_capacity / demand : 1.0;
      const Eigen::Vector3d f = scale * (R_D0 * f0), m = scale * (R_D0 * m0);
      best.offer(f, m, [&](HoleLoad& h) {
        h.trajectory = r.name;
        h.time = s.t;
        h.phase = s.phase;
        h.knee_demand = demand;
        h.knee_capacity = joint_capacity;
        h.scale = scale;
      });
    }
  }
  if (best.empty()) return {};
  return best.loads(prefix);
}

}  // namespace blue::loads
