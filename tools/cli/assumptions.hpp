#pragma once
/// `blue check --assumptions`: the assumption register of a design (reports/assumptions.hpp),
/// by running the check pipeline once per assumed number with that number moved by a step.
/// The shin optimization is reused from the base run unless the moved value is a shin,
/// material or dimension input (then the whole pipeline runs again).
#include "analysis/design/design.hpp"
#include "reports/assumptions.hpp"
#include "reports/results.hpp"
#include "tools/cli/pipeline.hpp"

namespace blue::cli {

struct RegisterOptions {
  double step = 0.1;  ///< relative step of each assumed value (> 0)
  bool quiet = false; ///< no progress on stderr
  /// Move only the values whose path starts with one of these (empty: every assumed value).
  std::vector<std::string> only_under;
};

/// Throws InputError (exit 2) for options that would make the register meaningless: a step that
/// is not a finite number in (0, 50 %], an `only_under` path under which the design has no value
/// (with the nearest section path as a hint) or no assumed value. Called before the pipeline
/// runs, and again by build_assumption_register.
void check_register_options(const design::Design& design, const RegisterOptions& options);

/// Builds the register for `design`, whose unperturbed run is `base` (run with `pipeline`).
/// A value that cannot be moved (the design refuses +step and -step, e.g. a fraction at its
/// bound) is listed with the reason; a perturbed run that fails computing is recorded the same
/// way. Never throws for one value.
reports::AssumptionRegister build_assumption_register(const design::Design& design, const reports::Results& base,
                                                      const PipelineOptions& pipeline, const RegisterOptions& options);

}  // namespace blue::cli
