#pragma once
/// The design's requirements (`requirements:` section): what the actuators must deliver. A leaf
/// header: the physics that judges them (analysis/belt, analysis/dynamics) includes this, not
/// the whole Design (design.hpp), so the design aggregates the physics' specs and nothing in
/// the physics includes the design back.
#include <cmath>

namespace blue::design {

/// The paper's design requirements ("Design requirements" section).
struct Requirements {
  double max_operating_torque = NAN;  ///< [N·m], the paper: 2 N·m
  double min_output_speed = NAN;      ///< [rad/s] at the actuator output, the paper: 70 rpm
};

}  // namespace blue::design
