#include "check/fitted_design.hpp"

#include <regex>
#include <sstream>
#include <vector>

#include "analysis/design/design.hpp"
#include "core/format.hpp"
#include "core/input_error.hpp"
#include "core/yaml_lines.hpp"

namespace blue::check {

using identify::Estimate;
using identify::FitResult;
using identify::Parameter;
using identify::parameter_unit;

namespace {



// Splits `value  # comment` (a '#' after a space starts the comment; values here hold none).
void split_comment(const std::string& rest, std::string& value, std::string& comment) {
  const std::size_t h = rest.find(" #");
  value = rest.substr(0, h);
  comment = h == std::string::npos ? "" : rest.substr(rest.find('#', h) + 1);
  comment.erase(0, comment.find_first_not_of(' '));
}

// Sets `section.key` to `value  # comment`; a new key goes after the line of `after` (with its
// deeper-indented continuation lines) when the section has it, else first in the section.
void set_key(std::vector<std::string>& lines, const std::string& file, const std::string& section,
             const std::string& key, const std::string& value, const std::string& comment, const std::string& after) {
  std::size_t top = lines.size();
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (lines[i].rfind(section + ":", 0) == 0) top = i;
  if (top == lines.size()) throw InputError(file + ": no top-level '" + section + ":' block to write " + section + "." + key + " into");
  {
    std::string v, c;
    split_comment(lines[top].substr(section.size() + 1), v, c);
    if (v.find_first_not_of(' ') != std::string::npos)
      throw InputError(file + ":" + std::to_string(top + 1) + ": '" + section +
                       ":' is written in flow style; blue fit edits block-style sections only");
  }
  std::size_t end = top + 1, child_indent = std::string::npos;
  while (end < lines.size() && (yaml_blank_or_comment(lines[end]) || yaml_indent_of(lines[end]) > 0)) {
    if (!yaml_blank_or_comment(lines[end]) && child_indent == std::string::npos) child_indent = yaml_indent_of(lines[end]);
    ++end;
  }
  if (child_indent == std::string::npos) child_indent = 2;
  const std::regex re("^" + std::string(child_indent, ' ') + key + ":(.*)$");
  for (std::size_t i = top + 1; i < end; ++i) {
    std::smatch m;
    if (!std::regex_match(lines[i], m, re)) continue;
    std::string old_value, old_comment;
    split_comment(m[1].str(), old_value, old_comment);
    lines[i] = std::string(child_indent, ' ') + key + ": " + value + "  # " + comment +
               (old_comment.empty() ? "" : "; was: " + old_comment);
    return;
  }
  std::size_t at = top + 1;
  const std::regex anchor("^" + std::string(child_indent, ' ') + after + ":(.*)$");
  for (std::size_t i = top + 1; i < end; ++i) {
    if (!std::regex_match(lines[i], anchor)) continue;
    at = i + 1;
    while (at < end && !yaml_blank_or_comment(lines[at]) && yaml_indent_of(lines[at]) > child_indent) ++at;
    break;
  }
  lines.insert(lines.begin() + at, std::string(child_indent, ' ') + key + ": " + value + "  # " + comment);
}

}  // namespace

std::string fitted_design_text(const std::string& text, const std::string& file_name, const FitResult& r,
                               const std::string& log_file, const std::string& date) {
  std::vector<std::string> lines;
  {
    std::istringstream in(text);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
  }
  for (const Estimate& e : r.estimates) {
    if (!e.excited) continue;
    const std::string unit = parameter_unit(e.parameter);
    std::string section, key, after;
    std::string scope;
    switch (e.parameter) {
      case Parameter::damping: section = "robot", key = "damping", after = "standing", scope = "; applies to every joint"; break;
      case Parameter::friction: section = "robot", key = "friction", after = "damping", scope = "; applies to every joint"; break;
      case Parameter::rotor_inertia:
        section = "motor", key = "rotor_inertia", after = "model", scope = "; every actuator's motor";
        break;
      case Parameter::torque_constant:
        section = "motor", key = "torque_constant", after = "model",
        scope = "; every actuator's motor, replaces the datasheet-derived value";
        break;
    }
    const std::string comment = "fitted: " + format_g(e.design, 5) + " -> " + format_g(e.value, 5) + " " + unit + " (std " +
                                format_g(e.std, 5) + ") from " + log_file + " (" + r.joint + ", " + date + ")" + scope;
    set_key(lines, file_name, section, key, format_g(e.value, 5) + " " + unit, comment, after);
  }
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  try {
    (void)design::load_design_text(out, file_name + " (fitted)");
  } catch (const InputError& e) {
    throw InputError(std::string("the fitted design does not validate: ") + e.what());
  }
  return out;
}

}  // namespace blue::check
