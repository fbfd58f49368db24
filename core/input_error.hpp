#pragma once
/// Errors for bad input. Header-only so that every module (meshes included) can throw it
/// without a link dependency on blue::analysis.
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace blue {

/// Bad input from a file, the command line or an API argument. The message names the
/// field, the value with its unit and the rule that was broken; readers prepend
/// `file:line:` and the field path. The `blue` program exits with code 2 on it.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A design or computation that cannot go on for a reason that is not the user's input
/// (a solver that did not converge, a non-finite intermediate). Names the stage.
class ComputationError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Throws InputError("field = value unit: rule") unless `ok`.
inline void require(bool ok, std::string_view field, double value, std::string_view unit,
                    std::string_view rule) {
  if (ok) return;
  std::ostringstream m;
  m << field << " = " << value;
  if (!unit.empty()) m << ' ' << unit;
  m << ": " << rule;
  throw InputError(m.str());
}

/// Throws InputError unless `value` is finite.
inline void require_finite(double value, std::string_view field, std::string_view unit) {
  require(std::isfinite(value), field, value, unit, "must be a finite number");
}

/// Throws ComputationError naming `stage` and `what` unless `value` is finite: used on every
/// number before it reaches the user, so that no NaN or inf is ever printed as a result.
inline double ensure_finite(double value, std::string_view stage, std::string_view what) {
  if (std::isfinite(value)) return value;
  std::ostringstream m;
  m << stage << ": " << what << " is not finite (" << value << ")";
  throw ComputationError(m.str());
}

}  // namespace blue
