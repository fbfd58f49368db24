#pragma once
/// The design with a bench fit's values written into it, as text, so that every comment and the
/// layout of the file stay as they were (the way `blue migrate` edits a design). Each fitted
/// value replaces the value of its key and gets a comment `fitted: old -> new unit from LOG
/// (joint, DATE)`, followed by the old comment (`was: ...`). Where the file:
///   damping          robot.damping          (one value for every joint)
///   friction         robot.friction         (one value for every joint; added when absent)
///   rotor_inertia    motor.rotor_inertia    (added when absent)
///   torque_constant  motor.torque_constant  (added when absent; replaces the datasheet-derived kφ)
/// Parameters the log did not identify are left as they are.
#include <string>

#include "analysis/identify/fit.hpp"

namespace blue::check {

/// Returns `design_text` with the identified estimates of `result` written in. `log_file` and
/// `date` (YYYY-MM-DD) go into the comments. The result is loaded again (load_design_text) to
/// check it; throws InputError when the file's robot: or motor: section is not in block style
/// (the key cannot be found to edit) or the edited text does not validate.
std::string fitted_design_text(const std::string& design_text, const std::string& file_name, const identify::FitResult& result,
                               const std::string& log_file, const std::string& date);

}  // namespace blue::check
