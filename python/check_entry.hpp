#pragma once
/// The one place where `import blue` calls the check pipeline: blue.check runs
/// run_check_entry() and serialises its value with run_document(). Everything else of the
/// Python Run reads the fields of RunValue (checks, mass, motors, topopt).
#include <memory>

#include <nlohmann/json.hpp>

#include "analysis/design/design.hpp"
#include "reports/results.hpp"

namespace blue::python {

/// The value one run of every stage produces.
using RunValue = reports::Results;

/// Runs every stage on `design` (the shin optimization in 3D when `three_d`), with progress
/// lines on stderr when `progress`. Throws what the pipeline throws (InputError,
/// ComputationError). Needs no GIL.
std::shared_ptr<const RunValue> run_check_entry(const design::Design& design, bool three_d, bool progress);

/// The results.json document of a run (what `blue check --json` prints).
nlohmann::json run_document(const RunValue& run);

}  // namespace blue::python
