#pragma once
/// Where every number on a check card comes from. After a run, each input row and each limit
/// is traced to what states it:
///   - a design line: a value of the design file equal to it (same dimension, equal in SI to
///     1e-9 relative), classified by its comment (analysis/design/sources.hpp: paper, datasheet,
///     standard, assumed, noted, not stated);
///   - a `--set` override of the run;
///   - a built-in library entry: a material property (analysis/materials) or the datasheet
///     numbers of a catalogue motor the design names (analysis/dynamics/actuator.hpp);
///   - else "computed": no stated value equals it, so it is a result of the card's equation or
///     of an earlier stage (Se from the Marin factors, a peak torque from the simulation).
/// When several stated values are equal, the one whose path shares the most words with the
/// check's id and the input's name is taken (ties: the first in the file), and `others` counts
/// the equally good ones, so an ambiguous trace says so instead of guessing silently. Zero is
/// never traced (too many values are zero): a zero input is "computed". A check that knows the
/// design path of an input may say so (Check::input_sources[i] = {"", path}); that path's line
/// is then taken as is (a bare tooth count cannot be traced by value alone).
#include <string>

#include "core/check_result.hpp"
#include "check/run.hpp"

namespace blue::check {

/// Sets Check::input_sources and Check::limit_source of every check in `results`
/// (its checks and the motor verdict's), from results.design_text and provenance.overrides.
/// A design text that cannot be read leaves the sources unset (the run itself has read it).
void trace_sources(Run& results);

/// Traces the inputs and limits of `checks` against the design text (what trace_sources does
/// for each list of checks).
void trace_sources(std::vector<Check>& checks, const std::string& design_text, const std::string& design_file,
                   const std::vector<std::pair<std::string, std::string>>& overrides);

/// Where it is stated, without the kind: "transmission.input_power (line 261)" ("" for computed).
std::string source_where(const SourceRef& s);

/// One line for a report: "assumed, transmission.internal_shaft.endurance_limit (line 319)",
/// "paper, requirements.max_operating_torque (line 30)", "computed", "library, silver_steel.yield_strength".
std::string source_text(const SourceRef& s);

}  // namespace blue::check
