#pragma once
/// `blue check --assumptions`: the assumption register of a design (check/assumption_register.hpp),
/// by running the check pipeline once per assumed number with that number moved by a step.
/// The shin optimization is reused from the base run unless the moved value is a shin,
/// material or dimension input (then the whole pipeline runs again).
#include "analysis/design/design.hpp"
#include "check/assumption_register.hpp"
#include "check/pipeline.hpp"
#include "check/run.hpp"

namespace blue::check {

struct RegisterOptions {
  double step = 0.1;  ///< relative step of each assumed value (> 0)
  bool quiet = false; ///< no progress events
  /// Receives one `message` event per perturbed value ("      assumptions 3/244: motor.x = 2").
  Progress progress;
  /// Move only the values whose path starts with one of these (empty: every assumed value).
  std::vector<std::string> only_under;
};

/// Builds the register for `design`, whose unperturbed run is `base` (run with `pipeline`).
/// A value that cannot be moved (the design refuses +step and -step, e.g. a fraction at its
/// bound) is listed with the reason; a perturbed run that fails computing is recorded the same
/// way. Never throws for one value.
AssumptionRegister build_assumption_register(const design::Design& design, const Run& base, const Options& pipeline,
                                             const RegisterOptions& options);

/// The register without measurement: every value of the design with its source, and a note
/// that `blue check --assumptions` measures the dependence (what `blue check` reports).
AssumptionRegister sources_register(const design::Design& design);

}  // namespace blue::check
