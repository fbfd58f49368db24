#pragma once
/// `gaits:` of a design: the walks the robot must be able to make, each found by the gait
/// optimizer (analysis/gait/gait_problem.hpp). In the design file (units as everywhere):
///
///   gaits:
///     - name: walk                  # unique
///       description: ...            # optional
///       step_length: 0.06 m         # > 0: stance foot to the swing foot's touchdown, along the heading
///       step_time: 0.5 s            # > 0: single-support duration (or `speed: 0.12 m/s`, = step_length / step_time)
///       clearance: 0.02 m           # >= 0: swing-foot height above the floor at mid-step
///       friction: 0.6               # optional μ; default: the stance foot's contacts friction
///       cost: torque_squared        # the objective (only ∫ Σ τ² dt today)
///       knots: 21                   # optional collocation knots (>= 5), default 21
#include <cmath>
#include <string>
#include <vector>

#include "analysis/design/design_node.hpp"

namespace blue::gait {

/// One entry of `gaits:`, in SI.
struct GaitSpec {
  std::string name, description;
  double step_length = NAN;   ///< [m] > 0
  double step_time = NAN;     ///< [s] > 0 (single support; the impact is instantaneous)
  double clearance = NAN;     ///< [m] >= 0, swing foot height at the middle knot
  double friction = NAN;      ///< μ [-] > 0; NaN: the stance foot's
  std::string cost = "torque_squared";  ///< "torque_squared": ∫ Σ τ² dt [N²·m²·s]
  int knots = 21;             ///< collocation knots (>= 5)
  std::string where;          ///< file:line of the entry
  /// Average walking speed step_length / step_time [m/s].
  double speed() const { return step_length / step_time; }
};

/// Parses `gaits:` (a sequence). Throws InputError with file:line, the field and the rule
/// (unknown keys with the nearest known one, a name twice, both or neither of step_time and
/// speed, a quantity of the wrong unit).
std::vector<GaitSpec> parse_gaits(const design::DesignNode& gaits);

}  // namespace blue::gait
