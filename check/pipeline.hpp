#pragma once
/// The one design check: runs every stage of the table (check/stages/) on a Design in order,
/// each stage reading its declared sections of the Design and the outputs of the stages before
/// it (the shin mesh into the mass properties, body inertias into the dynamics Model, the
/// dynamics' loads into the belts), and fills one Run. Writes nothing and prints nothing: the
/// caller hands the Run to the writers (reports/render.hpp) and its files to write_artifacts().
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "analysis/design/design.hpp"
#include "check/run.hpp"

namespace blue::check {

class StageCache;

/// Which shin topology optimization to run.
enum class TopoptMode { two_d, three_d };

/// Options of one run.
struct Options {
  TopoptMode topopt = TopoptMode::two_d;  ///< `--topopt 2d|3d`
  bool quiet = false;                     ///< no progress events at all
  /// An earlier run whose shin design and shin mesh are used instead of optimizing again (when
  /// the design's shin inputs are unchanged), and whose mass properties are used when
  /// `reuse_mass` (the bodies are unchanged). The caller vouches that the inputs are the same;
  /// `cache` checks it instead.
  const Run* reuse = nullptr;
  bool reuse_mass = false;
  /// Stage results keyed by the hash of each stage's declared inputs (check/stage_cache.hpp):
  /// a stage whose inputs hash to a stored key is not run again. nullptr: every stage runs.
  /// Shared by the runs of one `blue size`, `--assumptions` or `blue diff`, and across runs
  /// when the cache has a folder (`blue check --cache DIR`). Thread-safe.
  StageCache* cache = nullptr;
  /// Read `tests:` bench logs that lie outside the design file's folder (`--allow-outside-logs`).
  /// Default false: such a log is refused (exit 2) naming where it resolves to.
  bool allow_outside_logs = false;
  /// A full run (not checks_only) stores in `cache` also the outputs of the stages that depend
  /// on the run's kind (those that read `options.checks_only`, and every stage after one: gait,
  /// dynamics and those that read it). Only a later full run on the same cache can take them
  /// (`blue diff`'s second design); `blue check`, whose later runs on its cache are checks-only
  /// (the fragile study, --assumptions), says false and saves copying every simulated series.
  /// The stages that do not depend on it (topopt, shin_mesh, mass, bench) are stored either way.
  bool store_full_outputs = true;
  /// The run is wanted for its checks only (the perturbed runs of the assumption register and
  /// the screening of `blue size`): work whose results reach no check is not done. The
  /// reference trajectories are not simulated when every check the dynamics gives rests on the
  /// design's motions on its own feet (their runs then give only figures), and the cards'
  /// sources are not traced. The checks are the same as a full run's; the figures and
  /// provenance are not, so such a Run is not for a report.
  bool checks_only = false;
  /// Stop after the stage with this key ("mass"): the later stages are neither run nor
  /// listed, and work started only for them is not started. "" runs every stage. For a caller
  /// that needs an early stage's result exactly as `blue check` computes it (`blue fit` takes the
  /// mass stage's bodies, with the optimized shin); such a Run is not a check. An unknown key is
  /// an InputError naming the stages.
  std::string until;
  /// In a checks-only run whose gait's solve inputs moved (a mass, a length, a motor value) while
  /// the gait's own stated numbers did not, and a full run left the design's solution in `cache`:
  /// true (the default) holds the gait at the design's optimum (its joint trajectory, re-evaluated
  /// through the moved robot's contact inverse dynamics, as a recorded motion is), false solves it
  /// again from that solution (IPOPT's warm start, the same tolerances). A moved gait number
  /// (step length, step time, clearance, knots, friction) is always solved again.
  bool hold_gaits = true;
};

/// One progress event. The pipeline sends stage_started and stage_finished for every stage,
/// and `iteration` lines from long stages (the shin optimization every 25 iterations); `text`
/// is the line `blue` prints on stderr ("[3/9] mass: Mass properties of every body ...").
struct ProgressEvent {
  enum class Kind { stage_started, stage_finished, iteration, message };
  Kind kind = Kind::message;
  std::string stage;       ///< stage key ("topopt"); "" for a message of the caller
  std::size_t index = 0;   ///< 1-based stage number
  std::size_t count = 0;   ///< stages in the table
  double seconds = 0;      ///< stage_finished: the stage's wall time [s]
  std::string text;        ///< the line to show
};

/// Receives progress events, on the calling thread, in order. An empty function: no progress.
using Progress = std::function<void(const ProgressEvent&)>;

/// Runs every stage on `design`. A stage whose section the design lacks is recorded as skipped
/// with the reason; a module not built yet as "not available". Throws InputError for bad input
/// found by a stage (exit 2 in `blue`) and ComputationError when a solver fails.
Run run_check(const design::Design& design, const Options& options = {}, const Progress& progress = {});

/// Refuses (InputError) a design whose stages would read a file that is not there (a bench
/// log of `tests:`), before anything runs or is written. run_check() calls it first.
void check_input_files(const design::Design& design, bool allow_outside_logs = false);

/// Writes the files of a run into `dir` (which must exist), each atomically: shin.stl (the
/// shin mesh), robot.urdf and robot.xml (MJCF). Returns the file names written.
std::vector<std::string> write_artifacts(const Run& run, const std::string& dir);

}  // namespace blue::check
