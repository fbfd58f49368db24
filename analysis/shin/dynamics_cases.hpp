#pragma once
/// The shin's `from: dynamics` load cases: the stance leg's peak wrenches over the dynamics'
/// closed-loop runs (analysis/loads/stance_loads), as forces and moments at the shin's holes,
/// in the shin's domain frame. The optimization runs before the dynamics (which needs the
/// shin's mass), so these cases are checked, not optimized for.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "analysis/dynamics/model.hpp"
#include "analysis/dynamics/motion.hpp"
#include "analysis/dynamics/motors.hpp"
#include "analysis/mass/bodies.hpp"
#include "analysis/shin/shin_spec.hpp"

namespace blue::analysis {

/// The stance shin's domain frame in its link frame {0}: the pose of the part the optimizer's
/// mesh replaces in the body on frame 0 (the fixed base), scaled to the mesh's unit.
struct DomainPose {
  Eigen::Isometry3d X_0D;
  double scale = 1.0;  ///< metres per unit of the part's optimized_units (the mass stage's scaling)
  std::string where;
};

/// nullopt when no part of the base body (frame 0) has `optimized_shin: true`.
std::optional<DomainPose> stance_shin_pose(const mass::BodiesSpec& bodies);

/// Appends to spec.load_cases one case per peak wrench of each of spec.dynamics_cases, over
/// `runs` (the original and the mirrored runs: both stances) of `model`, at the case's hole;
/// `sources` gets one line per added case ("dynamics: ..., trajectory stand at t = 0.500 s")
/// and `notes` the remarks of the stage. Nothing is added (a note says why) when there are no
/// runs or no domain pose.
void fill_dynamics_cases(ShinSpec& spec, const dynamics::Model* model,
                         const std::vector<dynamics::TrajectoryRun>& runs, const mass::BodiesSpec* bodies,
                         std::vector<std::string>& sources, std::vector<std::string>& notes);

/// The robot as it stands: where the foot on the stance shin's body touches, and the motions.
struct StanceMotions {
  const std::vector<dynamics::MotionResult>* motions = nullptr;  ///< solved on the design's feet
  int foot = -1;                      ///< the foot on the chain's base body (contacts.feet index)
  Eigen::Vector3d p_foot_0 = Eigen::Vector3d::Zero();  ///< its contact point in frame {0} [m]
  int root_frame = 0;                 ///< the tree root's chain frame
  double knee_capacity = NAN;         ///< the first joint's actuator torque at the current limit [N·m]
};

/// As above, from the motions on the robot's own feet (loads::stance_hole_loads_from_motions,
/// capped at the actuator) when `stance` has motions with that foot in contact; else from the
/// clamped runs. `governing` gets, per added case name, the load it rests on (demand, capacity,
/// which governs, where).
void fill_dynamics_cases(ShinSpec& spec, const dynamics::Model* model,
                         const std::vector<dynamics::TrajectoryRun>& runs, const StanceMotions& stance,
                         const mass::BodiesSpec* bodies, std::vector<std::string>& sources,
                         std::vector<std::string>& notes, std::map<std::string, Check::GoverningLoad>& governing);

}  // namespace blue::analysis
