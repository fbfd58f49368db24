// The validity rule of a strength input: see strength_validity.hpp.
#include "analysis/materials/strength_validity.hpp"

#include <cmath>
#include <cstdio>

namespace blue {
namespace {
std::string mpa(double pa, int decimals) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f MPa", decimals, pa / 1e6);
  return b;
}
}  // namespace

const char* to_string(StrengthKind kind) {
  return kind == StrengthKind::endurance_limit ? "endurance limit" : "static strength";
}

std::string strength_validity(const Material& m, const std::string& material_name, double strength,
                              StrengthKind kind, const std::string& symbol) {
  const std::string of = "'" + (material_name.empty() ? m.name : material_name) + "'";
  if (std::isfinite(m.ultimate_strength) && m.ultimate_strength > 0 && strength > m.ultimate_strength)
    return symbol + " = " + mpa(strength, 2) + " exceeds Sut = " + mpa(m.ultimate_strength, 1) + " of " + of +
           (kind == StrengthKind::endurance_limit ? ": an " : ": a ") + to_string(kind) +
           " cannot exceed the ultimate strength";
  if (kind == StrengthKind::endurance_limit && m.printed && std::isfinite(m.yield_strength) &&
      m.yield_strength > 0 && strength > m.yield_strength)
    return symbol + " = " + mpa(strength, 2) + " exceeds Sy = " + mpa(m.yield_strength, 1) + " of the printed " +
           of + ": a printed part yields before its endurance limit";
  return "";
}

const char* strength_validity_rule() {
  return "a strength is valid when S <= Sut of its material, and an endurance limit of a printed material "
         "when Se <= Sy; outside that the check is invalid (no margin)";
}

}  // namespace blue
