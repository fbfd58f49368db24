#pragma once
/// The one validity rule for a strength that a check divides a stress by (shafts, printed
/// parts): every method that takes a strength S from the design asks this function, so one bad
/// input gives the same `invalid` verdict in every check that uses it.
///
/// Rules (a strength outside them says nothing about the part, so the check is invalid):
///   1. any strength S <= Sut of the material (no stress a test bar survives exceeds its
///      ultimate strength);
///   2. an endurance limit Se of a printed (FDM) material <= Sy (the part yields before it
///      could reach its endurance limit; Shigley's Se estimates are for metals).
/// A material whose Sut or Sy is not known (NaN) is not judged on that rule.
#include <string>

#include "analysis/materials/material.hpp"

namespace blue {

/// What a strength input stands for.
enum class StrengthKind {
  static_strength,  ///< a static allowable (yield or ultimate based)
  endurance_limit,  ///< a fatigue endurance limit Se
};

/// "static strength" / "endurance limit".
const char* to_string(StrengthKind kind);

/// The reason `strength` [Pa] is outside the rules above for `material` (named `material_name`
/// in the text), or "" when it is valid. `symbol` is the input's name in the check ("S", "Se").
std::string strength_validity(const Material& material, const std::string& material_name, double strength,
                              StrengthKind kind, const std::string& symbol);

/// The rules above as one line, for the report's list of validity conditions.
const char* strength_validity_rule();

}  // namespace blue
