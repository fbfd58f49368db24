#pragma once
/// The loads the stance leg's base body (the shin, fixed to the world at the point foot)
/// carries while the robot moves, from the dynamics stage's closed-loop runs.
///
/// The model is fixed-base: frame {0} is the stance shin, W the foot contact point. The moving
/// bodies 1..n need from the base, at each instant of a motion q(t), the wrench
///
///     F   = dP/dt - M g                    P   = sum m_b v_b           (linear momentum)
///     M_O = dH_O/dt - sum p_b x m_b g      H_O = sum p_b x m_b v_b + I_b w_b   (about O = W origin)
///
/// (Newton-Euler for the system of moving bodies; v_b, w_b from the recorded q, q̇ through the
/// COM Jacobians, the time derivatives by central differences over the recorded samples). The
/// base body is static, so the ground puts the same wrench into it at the foot (its own weight
/// neglected, and the rotors' spin momentum (armature / N) q̇, which is below 1 % of the links'
/// for a geared actuator). A point foot cannot carry the moment M_O: a real robot must keep it
/// near zero by balancing; the fixed-base model puts it into the shin, which is the conservative
/// reading for the part.
///
/// The wrench is transferred through the rigid foot piece to a hole of the shin and expressed
/// in the shin's design-domain frame (x across, y along the shin, z through its thickness;
/// analysis/shin/shin_spec.hpp), where the shin's FE model applies it.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

namespace blue::dynamics {
struct Model;
struct TrajectoryRun;
struct MotionResult;
}  // namespace blue::dynamics

namespace blue::loads {

/// The base wrench at one recorded instant, in W, about the W origin (the foot point).
struct BaseWrench {
  double time = 0.0;                                        ///< [s]
  Eigen::Vector3d force = Eigen::Vector3d::Zero();          ///< F [N]
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();         ///< M_O [N*m]
};

/// The base wrench at every sample of one run's closed-loop simulation (sim.t, sim.q, sim.qd).
/// Needs at least 3 samples; throws InputError otherwise or on sizes that do not match the model.
std::vector<BaseWrench> base_wrench_series(const dynamics::Model& model, const Eigen::VectorXd& t,
                                           const Eigen::MatrixXd& q, const Eigen::MatrixXd& qd);

/// One stance load on a hole of the shin, in the shin's domain frame.
struct HoleLoad {
  std::string name;          ///< "<prefix>_peak_moment", "<prefix>_peak_force", "<prefix>_peak_lateral"
  std::string trajectory;    ///< the run it was taken from
  double time = 0.0;         ///< [s] into that run
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< on the part, domain frame [N]
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  ///< about the hole centre, domain frame [N*m]
  std::string description;   ///< what was maximised, for notes and reports
  // From the motions (stance_hole_loads_from_motions) only:
  int phase = -1;            ///< the phase of `time` in the motion
  double knee_demand = NAN;  ///< |τ| of the joint next to the base at that instant [N·m]
  double knee_capacity = NAN;  ///< what that joint's actuator delivers [N·m]
  double scale = 1.0;        ///< min(1, capacity / demand): the wrench as applied (capped)
};

/// The governing stance loads over every run, along its reference motion (sim.q_ref,
/// sim.qd_ref: the motion as designed, whose inverse dynamics is the actuators' demand): the instants of the largest in-plane moment
/// |M_z|, of the largest in-plane force |(F_x, F_y)| and of the largest lateral force |F_z|
/// (the last omitted when it is below 1e-9 N). `X_0D` is the pose of the domain frame in the
/// base body's link frame {0} (its part's `optimized_pose`), `hole_D` the hole centre in the
/// domain frame [m]. Names are `prefix` + "_peak_moment" etc. Throws InputError without runs.
std::vector<HoleLoad> stance_hole_loads(const dynamics::Model& model, const std::vector<dynamics::TrajectoryRun>& runs,
                                        const Eigen::Isometry3d& X_0D, const Eigen::Vector3d& hole_D,
                                        const std::string& prefix);

/// The same three governing stance loads from the design's motions on the robot's own feet:
/// at every sample where the foot on the chain's base body (frame {0}) is in contact, the
/// ground's wrench on that foot (the contact solution: force, and moment for a flat or clamped
/// foot) at its contact point `p_foot_0` (in frame {0}), moved through the rigid base body to
/// the hole and expressed in the domain frame. The base body's own weight and inertia are
/// neglected (as in the fixed-base loads above). The frame {0}'s pose in W at each sample comes
/// from the motion's root pose and the chain's joint angles (the tree's root is the chain's
/// frame {root_frame}). One rule with every other structural check: the wrench is capped at
/// what the actuator delivers, scaled by min(1, capacity / demand) where the demand is |τ| of
/// the chain's first joint (the one that loads the base body) at that instant and
/// `joint_capacity` its actuator's torque at the driver's current limit. Names as above.
/// Returns nothing when no sample has that foot in contact.
std::vector<HoleLoad> stance_hole_loads_from_motions(const dynamics::Model& chain,
                                                     const std::vector<dynamics::MotionResult>& motions, int foot,
                                                     const Eigen::Vector3d& p_foot_0, int root_frame,
                                                     const Eigen::Isometry3d& X_0D, const Eigen::Vector3d& hole_D,
                                                     double joint_capacity, const std::string& prefix);

}  // namespace blue::loads
