#pragma once
/// The bench tests of a `blue check` run (check stage "bench"): each log of the design's
/// `tests:` section overlaid on the simulated bench test and fitted (analysis/identify), the
/// identified values the motor verdict used (entries with `apply: true`), and the motor checks
/// with the design's values beside those with the fitted values. The JSON of one test is the
/// document `blue fit --json` prints, so scripts read both the same way.
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "core/check_result.hpp"
#include "analysis/identify/bench_tests_spec.hpp"
#include "analysis/identify/fit.hpp"

namespace blue::identify {

/// One log, as read and fitted.
struct BenchTestResult {
  identify::BenchTestSpec spec;
  std::string log_path;               ///< the file opened (spec.log resolved against the design's folder)
  identify::BenchFit fit;             ///< log, bench setup and fit result
};

/// An identified value that replaced the design's for the motor verdict.
struct AppliedValue {
  std::string path;                   ///< the design value it replaced: "robot.damping"
  identify::Parameter parameter = identify::Parameter::damping;
  double design = 0, fitted = 0, std = 0;  ///< [SI]
  std::string from;                   ///< "hip.csv (l_hip_flexion)"
};

/// A motor check evaluated with the design's values and with the fitted ones.
struct VerdictChange {
  std::string id;
  std::string unit;
  double design_value = 0, fitted_value = 0;  ///< in `unit`
  Verdict design_verdict = Verdict::pass, fitted_verdict = Verdict::pass;
};

/// Everything the bench stage and the fitted motor verdict found.
struct BenchTestsResult {
  std::vector<BenchTestResult> tests;       ///< in `tests:` order
  std::vector<AppliedValue> applied;        ///< empty: the motor verdict used the design's values
  std::vector<VerdictChange> verdict_comparison;  ///< every motor check, when values were applied
};

/// One line: "RMS angle error 1.584 deg -> 0.04302 deg; damping 0.05 -> 0.08013 +- 0.00021 N*m*s/rad, ...".
std::string bench_summary(const identify::FitResult& r);

/// The overrides that put the applied values into the design (`--set` form, SI values with units).
std::vector<std::pair<std::string, std::string>> applied_overrides(const BenchTestsResult& b);

/// The document of one fitted log: {joint, rows, log{...}, parameters{name: {value, unit, std,
/// design, identified, note}}, rms_error_deg{before, after}, max_error_deg, tracking_error_deg
/// (closed loop), algorithm, status, simulations, notes}. Non-identified parameters have
/// value and std null.
nlohmann::json bench_fit_json(const identify::BenchFit& fit);

/// {tests: [...each with "design_entry" and "applied"], applied: [...], verdict_comparison: [...]}.
nlohmann::json to_json(const BenchTestsResult& b);

}  // namespace blue::identify
