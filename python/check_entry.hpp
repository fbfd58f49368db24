#pragma once
/// The one place where `import blue` calls the check library (blue::check): blue.check runs
/// run_check_entry() and serialises its Run with run_document(). Everything else of the Python
/// Run reads the fields of check::Run (checks, mass, motors, topopt).
#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "analysis/design/design.hpp"
#include "check/pipeline.hpp"
#include "check/run.hpp"

namespace blue::python {

/// The value one run of every stage produces.
using RunValue = check::Run;

/// What blue.check(...) asks for.
struct CheckRequest {
  check::Options options;         ///< topopt 2d / 3d, quiet
  check::Progress progress;       ///< empty: none
  bool assumptions = false;       ///< measure the assumption register (`--assumptions`)
  double assumption_step = 0.1;   ///< relative step of each assumed value
  std::vector<std::string> assumptions_under;  ///< only values under these paths (empty: all)
};

/// Runs every stage on `design` (check::run_check) and adds what `blue check` adds before
/// serialising (tools/cli/cmd_check.cpp): the design's review fields in the provenance, and the
/// assumption register (sources only, or measured with request.assumptions). Throws what the
/// check library throws (InputError, ComputationError).
std::shared_ptr<const RunValue> run_check_entry(const design::Design& design, const CheckRequest& request);

/// The results.json document of a run (what `blue check --json` prints: reports::to_json).
nlohmann::json run_document(const RunValue& run);

}  // namespace blue::python
