#pragma once
/// What `blue size` prints and writes from a SearchResult: the terminal summary, the JSON
/// document (`--json`), the report (DIR/size.md and DIR/size.html with the Pareto figure
/// DIR/size_pareto.svg). Computes nothing new: every number comes from the SearchResult.
#include <nlohmann/json.hpp>

#include <string>

#include "check/sizing/search.hpp"

namespace blue::sizing {

/// Checks no screened candidate satisfies, in the baseline's order.
std::vector<const CheckBest*> unsatisfied_checks(const SearchResult& r);

/// JSON: {objective, space{candidates, variables[{name, paths, values, reach, why}]},
/// screened, passing, errors, outer_runs, seconds{baseline, screening, confirmation},
/// candidates_per_second, baseline{verdict, mass_kg, failing, min_margin}, top[], misses[],
/// pareto[{mass_kg, min_margin}], unsatisfied[{id, title, best_margin, best_value, limit, unit,
/// best_candidate}], confirmations[{candidate, passed, failing_checks, binding[{id, margin}],
/// seconds}], best (null when none passes), sized_design (path or null), error_samples, notes}.
/// Margins are fractions (0.1 = 10 %); a non-finite one is null.
nlohmann::json to_json(const SearchResult& r, const std::string& sized_path);

/// The terminal summary (top-N table, binding checks, or the unsatisfied checks and best miss).
std::string summary_text(const SearchResult& r, const std::string& sized_path);

/// The Pareto figure: every kept candidate (mass vs smallest margin), the front, y = 0.
std::string pareto_svg(const SearchResult& r);

/// The report as Markdown (figure referenced as size_pareto.svg) and as standalone HTML
/// (figure inline).
std::string report_markdown(const SearchResult& r, const std::string& sized_path);
std::string report_html(const SearchResult& r, const std::string& sized_path);

}  // namespace blue::sizing
