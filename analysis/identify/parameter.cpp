// Names of the identifiable parameters: see parameter.hpp.
#include "analysis/identify/parameter.hpp"

#include <algorithm>
#include <sstream>

#include "core/input_error.hpp"

namespace blue::identify {

const char* parameter_name(Parameter p) {
  switch (p) {
    case Parameter::damping: return "damping";
    case Parameter::friction: return "friction";
    case Parameter::rotor_inertia: return "rotor_inertia";
    case Parameter::torque_constant: return "torque_constant";
  }
  return "?";
}
const char* parameter_unit(Parameter p) {
  switch (p) {
    case Parameter::damping: return "N*m*s/rad";
    case Parameter::friction: return "N*m";
    case Parameter::rotor_inertia: return "kg*m^2";
    case Parameter::torque_constant: return "N*m/A";
  }
  return "?";
}

const char* design_path(Parameter p) {
  switch (p) {
    case Parameter::damping: return "robot.damping";
    case Parameter::friction: return "robot.friction";
    case Parameter::rotor_inertia: return "motor.rotor_inertia";
    case Parameter::torque_constant: return "motor.torque_constant";
  }
  return "?";
}

std::vector<Parameter> parse_parameter_list(const std::string& text, const std::string& flag) {
  const std::vector<Parameter> all{Parameter::damping, Parameter::friction, Parameter::rotor_inertia,
                                   Parameter::torque_constant};
  std::vector<Parameter> out;
  std::istringstream s(text);
  std::string word;
  while (std::getline(s, word, ',')) {
    word.erase(0, word.find_first_not_of(' '));
    word.erase(word.find_last_not_of(' ') + 1);
    bool found = false;
    for (Parameter p : all) {
      if (word != parameter_name(p)) continue;
      if (std::find(out.begin(), out.end(), p) != out.end())
        throw InputError(flag + " " + text + ": '" + word + "' is listed twice");
      out.push_back(p);
      found = true;
    }
    if (!found)
      throw InputError(flag + " " + text + ": unknown parameter '" + word +
                       "' (known: damping, friction, rotor_inertia, torque_constant)");
  }
  if (out.empty()) throw InputError(flag + " '" + text + "': name at least one parameter");
  return out;
}

}  // namespace blue::identify
