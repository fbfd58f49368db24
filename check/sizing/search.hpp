#pragma once
/// The search of `blue size`: which candidate of a design space (space.hpp) passes every check
/// of `blue check` at the least total mass (or the largest smallest margin).
///
/// Method. Every variable is discrete (catalogue motors, stock pulleys, stock belt widths,
/// stock bar sizes, listed currents), so the search is an exhaustive enumeration of the
/// product, in two nested levels, then a full check of the best few:
///   1) baseline: the whole pipeline (check/pipeline.hpp) on the design as given, the
///      shin topology optimization included (~9 s); its shin result is reused below.
///   2) screening, outer level: each combination of the variables that reach the dynamics
///      (Reach::dynamics: motor, current limit, tooth counts, ...) runs the same pipeline with
///      the baseline's shin optimization (check::Options::reuse, reuse_mass): mass properties,
///      dynamics and motor verdict, transmission, shin strength; the closed-form variables stay
///      at the design's own values there.
///   3) screening, inner level: each combination of the closed-form variables
///      (Reach::transmission: belt widths, shaft diameters, printed parts) re-runs only the
///      transmission stage's code (check::run_transmission_checks) on that outer run's loads.
///      A candidate's checks are the outer run's other checks plus these: the same code and the
///      same numbers as `blue check` on it, but for the shin optimization, held fixed.
///   3b) per-joint motors (SearchOptions::per_joint): a motor variable per joint group (a
///      left/right pair shares one) is added to the space, every earlier candidate keeps its
///      uniform motor there, and from the best candidate each group in turn tries every model
///      with the others fixed, keeping a change that is better (a pass over a miss, then the
///      objective; between misses fewer failing checks), until a sweep changes nothing. The
///      catalogue to the power of the group count is too many to enumerate (13^3 = 2197 full
///      runs for BLUE); descent needs a few dozen, and its result is confirmed like any other.
///   4) confirmation: the best candidates (objective order) are written as design files and
///      checked by the full pipeline, shin optimization included; only a candidate that passes
///      there is reported as passing.
/// Why not branch-and-bound or NLopt: the checks are not monotone in the variables (a larger
/// reduction raises the torque margins and lowers the speed margins; a larger pulley lowers the
/// belt tension and shortens the centre distance), so no bound prunes safely; the spaces are
/// small enough (hundreds of dynamics runs) to enumerate, and every variable is a stock size.
///
/// Memory stays flat: a candidate's Results are dropped after its summary is taken; the search
/// keeps bounded lists (top N, best misses, a per-check best, the Pareto front, a decimated
/// cloud of at most kCloudPoints points). A candidate that throws is recorded (its reason, the
/// first kErrorSamples of them kept) and skipped.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "analysis/design/design.hpp"
#include "check/run.hpp"
#include "check/sizing/space.hpp"

namespace blue::sizing {

/// What the search minimises.
enum class Objective {
  mass,    ///< total robot mass from the mass stage [kg] (ties: larger smallest margin)
  margin,  ///< the smallest margin, maximised
};

/// Parses "mass" | "margin"; "cost" is refused (the catalogue has no prices). Throws InputError.
Objective parse_objective(const std::string& text);

/// Search options.
struct SearchOptions {
  Objective objective = Objective::mass;
  int top_n = 10;            ///< rows of the top-N table, >= 1
  int confirm = 3;           ///< passing candidates to confirm with the full pipeline, >= 1
  int max_confirm_runs = 6;  ///< full runs at most (screened passes the full check rejects count)
  unsigned long long max_candidates = 500000;  ///< larger spaces are refused
  int threads = 1;           ///< screening threads (outer combinations in parallel), >= 1
  double binding_margin = 0.10;  ///< a passing check with margin below this is binding at the optimum
  /// After the enumeration, choose each joint's motor (left/right pairs `r_X`/`l_X` together) by
  /// coordinate descent from the best candidate over the motor variable's models
  /// (`robot.joints.NAME.motor`); see run_search.
  bool per_joint = false;
  int per_joint_passes = 3;  ///< coordinate-descent sweeps at most
  /// Progress lines (candidates screened / confirmed, best so far); may be empty.
  std::function<void(const std::string&)> progress;
  /// Called after each screened candidate with the count so far (benchmarks sample memory here).
  std::function<void(unsigned long long)> on_candidate;
};

/// One screened candidate, summarised.
struct Candidate {
  std::vector<std::size_t> choice;  ///< value index per variable (space order)
  double mass = NAN;                ///< total robot mass [kg]; NaN when the design has no bodies
  double min_margin = NAN;          ///< smallest finite margin over the checks that pass or fail (not warn < 0, not invalid) [-]
  std::string min_margin_check;     ///< its id
  int failing = 0;                  ///< checks with verdict fail or invalid
  double shortfall = 0;             ///< sum of -margin over failing checks (0 when passing) [-]
  bool passes() const { return failing == 0; }
  std::string error;                ///< non-empty: the candidate threw (the message)
};

/// The best any candidate did on one check.
struct CheckBest {
  std::string id;
  std::string title;
  bool ever_passed = false;
  double best_margin = -INFINITY;   ///< [-]
  double best_value = NAN, limit = NAN;  ///< of that candidate, in `unit`
  std::string unit;
  std::vector<std::size_t> best_choice;
  Verdict best_verdict = Verdict::fail;  ///< that candidate's verdict (invalid: outside the method's validity)
  std::string action;               ///< the check's own "what to change" at that candidate ("" when none)
  /// Range of the margin over every screened candidate ([-]; -inf for a NaN margin): equal ends
  /// mean no variable of the space moves the check.
  double margin_min = INFINITY, margin_max = -INFINITY;
  unsigned long long seen = 0;      ///< candidates that produced this check
  bool ever_valid = false;          ///< some candidate's verdict was not invalid
  /// The baseline check's inputs and limit that the design states (check/input_sources.hpp),
  /// as "P = 8 W (assumed, transmission.input_power (line 261))": what a check the space cannot
  /// move rests on.
  std::vector<std::string> stated_inputs;
  /// True when some candidate's margin differs from another's (1e-9 relative).
  bool moved() const;
};

/// A full check of one candidate.
struct Confirmation {
  Candidate screened;               ///< what the screening found
  Candidate full;                   ///< the full pipeline's summary of the same candidate
  std::vector<std::string> failing_checks;  ///< ids failing in the full run
  std::vector<std::pair<std::string, double>> binding;  ///< (id, margin) verdict pass, margin < binding_margin, smallest first
  double seconds = 0;
};

/// Everything the search found.
struct SearchResult {
  Space space;
  Objective objective = Objective::mass;
  check::Run baseline;          ///< the full check of the design as given
  Candidate baseline_summary;
  std::vector<Candidate> top;         ///< best screened passing candidates, objective order (<= top_n)
  std::vector<Candidate> misses;      ///< when fewer than top_n pass: least failing checks, then least shortfall
  std::vector<CheckBest> checks;      ///< every check id, in the baseline's order
  std::vector<std::pair<double, double>> cloud;  ///< (mass [kg], smallest margin [-]), decimated
  std::vector<Candidate> pareto;      ///< non-dominated (lighter, larger smallest margin), by mass
  std::vector<Confirmation> confirmations;  ///< in the order run
  std::optional<std::size_t> best;    ///< index into confirmations of the confirmed optimum
  unsigned long long screened = 0, errors = 0, outer_runs = 0, passing = 0;
  unsigned long long per_joint_runs = 0;  ///< pipeline runs of the per-joint refinement (in `screened` too)
  std::size_t enumerated_variables = 0;   ///< variables of the enumeration (the per-joint groups follow them)
  double per_joint_seconds = 0;
  std::vector<std::pair<std::string, std::string>> error_samples;  ///< (candidate, reason)
  double baseline_seconds = 0, screening_seconds = 0, confirm_seconds = 0;
  std::vector<std::string> notes;
  /// The candidate's value text per variable ("motor=pololu_37d_12v_50, stage1 teeth=15/20").
  std::string describe(const Candidate& c) const;
  /// The candidate's overrides (every variable's value).
  std::vector<design::Override> overrides(const Candidate& c) const;
};

/// Bounds of the kept lists.
constexpr std::size_t kCloudPoints = 2048;
constexpr std::size_t kErrorSamples = 20;

/// Summarises a Results value as a candidate (mass, smallest margin, failing count).
Candidate summarise(const std::vector<Check>& checks, const check::Run& results);

/// Runs the search (method above) on `design` (its `--set` overrides kept under every candidate).
/// Throws InputError for an empty or too large space, or when the design as given cannot be
/// checked (the baseline run throws).
SearchResult run_search(const design::Design& design, const Space& space, const SearchOptions& options);

/// The design text of a candidate: the design's text with each changed value replaced in place
/// and a comment `sized: old -> new (why)` on its line (sized_design.cpp).
std::string sized_design_text(const design::Design& design, const SearchResult& result, const Candidate& c);

}  // namespace blue::sizing
