#pragma once
/// The shin's `from: dynamics` load cases: the stance leg's peak wrenches over the dynamics'
/// closed-loop runs (analysis/loads/stance_loads), as forces and moments at the shin's holes,
/// in the shin's domain frame. The optimization runs before the dynamics (which needs the
/// shin's mass), so these cases are checked, not optimized for.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "analysis/dynamics/model.hpp"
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

}  // namespace blue::analysis
