// The design's `tests:` section: see bench_tests_spec.hpp.
#include "analysis/identify/bench_tests_spec.hpp"

#include <algorithm>
#include <filesystem>

#include "core/input_error.hpp"

namespace blue::identify {

namespace {

// `fit:` as a YAML list ([damping, friction]) or as the CLI's comma-separated text.
std::vector<Parameter> parse_fit(const design::DesignNode& entry) {
  const design::DesignNode f = entry.child("fit");
  std::string text;
  if (f.is_sequence()) {
    for (const design::DesignNode& e : f.elements()) text += (text.empty() ? "" : ",") + e.as_string();
  } else {
    text = f.as_string();
  }
  try {
    return parse_parameter_list(text, "fit");
  } catch (const InputError& e) {
    throw InputError(entry.where("fit") + ": " + e.what());
  }
}

}  // namespace

std::vector<BenchTestSpec> parse_bench_tests(const design::DesignNode& tests, const std::vector<std::string>& joints) {
  if (!tests.is_sequence())
    tests.fail("", "must be a list of bench tests: - {log: FILE.csv, joint: NAME, fit: [damping, friction]}");
  std::vector<BenchTestSpec> out;
  for (const design::DesignNode& entry : tests.elements()) {
    if (!entry.is_map()) entry.fail("", "must be a map {log: FILE.csv, joint: NAME, fit: [...], apply: true|false}");
    entry.expect_keys({"log", "joint", "fit", "apply"});
    if (joints.empty())
      throw InputError(entry.where() + ": a bench test needs the design's robot: section (its joints and motors)");
    BenchTestSpec s;
    s.where = entry.where();
    s.log = entry.string("log");
    if (s.log.empty()) entry.fail("log", "must name the bench log's CSV file");
    s.joint = entry.string("joint");
    if (std::find(joints.begin(), joints.end(), s.joint) == joints.end()) {
      std::string rule = "is not a joint of robot.joints";
      const std::string hint = design::nearest(s.joint, joints);
      if (!hint.empty()) rule += "; did you mean '" + hint + "'?";
      entry.fail("joint", rule);
    }
    if (entry.has("fit")) s.parameters = parse_fit(entry);
    s.apply = entry.boolean_or("apply", false);
    if (s.apply && s.parameters.empty())
      entry.fail("apply", "apply: true needs `fit:` (the parameters whose identified values the motor verdict uses)");
    out.push_back(std::move(s));
  }
  // One design-wide value per parameter: two applied fits of it would contradict each other.
  for (std::size_t a = 0; a < out.size(); ++a)
    for (std::size_t b = a + 1; b < out.size(); ++b) {
      if (!out[a].apply || !out[b].apply) continue;
      for (Parameter p : out[b].parameters)
        if (std::find(out[a].parameters.begin(), out[a].parameters.end(), p) != out[a].parameters.end())
          throw InputError(out[b].where + ": applies a fitted " + parameter_name(p) + " that " + out[a].where +
                           " applies too (the model has one " + parameter_name(p) +
                           " for every joint: apply it from one log)");
    }
  return out;
}

std::string resolve_log_path(const BenchTestSpec& spec, const std::string& design_file) {
  namespace fs = std::filesystem;
  fs::path p(spec.log);
  if (p.is_relative() && !design_file.empty() && design_file.front() != '<')
    p = fs::path(design_file).parent_path() / p;
  return p.string();
}

}  // namespace blue::identify
