// The entry of blue.check into the check pipeline (python/check_entry.hpp).
//
// INTERIM: the pipeline still lives in tools/cli/pipeline.cpp (blue_cli) until the check library
// (blue::check, check/pipeline.hpp: check::run_check) lands; this file is the only one of
// python/ that names it. Repointing: RunValue = check::Run in check_entry.hpp, the body of
// run_check_entry() becomes check::run_check(design, options, progress), and blue_cli leaves
// python/CMakeLists.txt.
#include "python/check_entry.hpp"

#include <iostream>

#include "analysis/design/sources.hpp"
#include "tools/cli/pipeline.hpp"

namespace blue::python {

std::shared_ptr<const RunValue> run_check_entry(const design::Design& design, bool three_d, bool progress) {
  cli::PipelineOptions o;
  o.quiet = !progress;
  o.topopt = three_d ? cli::TopoptMode::three_d : cli::TopoptMode::two_d;
  cli::PipelineOutput out = cli::run_pipeline(design, o);
  // What `blue check` adds to the pipeline's value before serialising it (tools/cli/cmd_check.cpp):
  // the design's review fields and the sources of its values.
  reports::Provenance& p = out.results.provenance;
  p.revision = design.revision;
  p.author = design.author;
  p.checker = design.checker;
  p.approver = design.approver;
  reports::AssumptionRegister reg;
  reg.values = design::design_sources(design.text, design.source_file);
  reg.notes.push_back("sources only: `blue check --assumptions` measures which checks depend on each assumed value");
  out.results.assumptions = std::move(reg);
  return std::make_shared<const RunValue>(std::move(out.results));
}

nlohmann::json run_document(const RunValue& run) { return reports::to_json(run); }

}  // namespace blue::python
