#pragma once
/// The one pipeline of `blue check`: runs every stage on a Design in order, each stage taking
/// what it needs from the Design and from the stages before it (belt loads into the shaft
/// model, the shin mesh into the mass properties, body inertias into the dynamics Model), and
/// fills one reports::Results value. Writes nothing: the caller hands the Results to the
/// writers (reports/render.hpp) and the artifacts to write_artifacts().
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "analysis/design/design.hpp"
#include "reports/results.hpp"

namespace blue::cli {

/// Which shin topology optimization to run.
enum class TopoptMode { two_d, three_d };

/// Options of one pipeline run.
struct PipelineOptions {
  TopoptMode topopt = TopoptMode::two_d;  ///< `--topopt 2d|3d`
  bool quiet = false;                     ///< no progress lines on stderr
  /// An earlier run whose shin design and shin mesh are used instead of optimizing again (when
  /// the design's shin inputs are unchanged: `blue check --assumptions` re-runs the checks many
  /// times), and whose mass properties are used when `reuse_mass` (the bodies are unchanged).
  const reports::Results* reuse = nullptr;
  bool reuse_mass = false;
  /// Read `tests:` bench logs that lie outside the design file's folder (`--allow-outside-logs`).
  /// Default false: such a log is refused (exit 2) naming where it resolves to.
  bool allow_outside_logs = false;
};

/// A file a stage produced for the output folder (shin.stl, robot.urdf), written only after
/// every stage and the report rendering succeeded.
struct Artifact {
  std::string file_name;                                ///< "shin.stl"
  std::function<void(const std::string& path)> write;   ///< writes atomically to `path`
};

/// The Results and the artifacts of a run.
struct PipelineOutput {
  reports::Results results;
  std::vector<Artifact> artifacts;
};

/// Runs every stage the toolkit has on `design`. Progress lines ("[3/9] stress: printed-part
/// checks ... 0.01 s") go to stderr unless options.quiet. A stage whose section the design
/// lacks is recorded as skipped with the reason; a module not built yet as "not available".
/// Throws InputError for bad input found by a stage (exit 2) and ComputationError when a
/// solver fails.
PipelineOutput run_pipeline(const design::Design& design, const PipelineOptions& options);

/// Refuses (InputError) a design whose stages would read a file that is not there or not a
/// regular file (a bench log of `tests:` that is missing, a folder, a FIFO, a device, too
/// large), or, unless `allow_outside_logs`, lies outside the design file's folder (links
/// followed; the embedded design's folder is the current one), before anything runs or is
/// written. run_pipeline() calls it first.
void check_input_files(const design::Design& design, bool allow_outside_logs = false);

/// Writes each artifact into `dir` (which must exist); returns the file names written.
std::vector<std::string> write_artifacts(const std::vector<Artifact>& artifacts, const std::string& dir);

}  // namespace blue::cli
