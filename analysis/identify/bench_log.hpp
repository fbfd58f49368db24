#pragma once
/// Reading an encoder bench log: the CSV an Arduino logger writes while one joint of the built
/// robot is moved on the bench (the BLUE paper's closing experiment: the hip encoder read while
/// the angle swings between +30 and -30 deg).
///
/// Format: a header row, then one row per sample, comma-separated; units are in the column
/// names, and every value is SI after reading:
///   t_s | t_ms | t_us          sample time (exactly one of them)                    (required)
///   <joint>_deg | <joint>_rad  measured angle of a design joint (several joints allowed)
///   <joint>_V                  voltage at the tested joint's motor terminals: open-loop log
///   <joint>_ref_deg | _ref_rad reference the design's controller tracked: closed-loop log
/// The tested joint needs an angle column and one of `_V` / `_ref_*` (with both, the log is
/// read as closed-loop and the voltage is ignored, with a note). Other columns (e.g. `pwm`) are
/// ignored and listed in `notes`. Irregular sample times, quantized angles and missing rows
/// are normal. Blank lines and lines starting with '#' are skipped.
///
/// Bad logs are InputErrors naming `file:line` and the column: a missing column, an angle
/// column of a joint the design does not have (with the nearest name), time that does not
/// increase, a cell that is empty, not a number, NaN or infinite, a row with the wrong number
/// of cells, fewer than 10 rows.
#include <cstdint>
#include <istream>
#include <string>
#include <vector>

namespace blue::identify {

/// Limits of a bench log, each refused with InputError naming it: the file's size (checked
/// before it is opened), its data rows, and the time it spans (every fit simulates the whole
/// log dozens of times; a bench test lasts seconds to minutes).
inline constexpr std::uint64_t kMaxBenchLogBytes = 1ull << 30;  // 1 GiB
inline constexpr std::size_t kMaxBenchLogRows = 10000000;
inline constexpr double kMaxBenchLogDuration = 3600.0;  // [s]

/// What drives the tested joint in the log.
enum class BenchInput { voltage, reference };

/// One logged angle column.
struct AngleColumn {
  std::string joint;          ///< design joint name
  std::string column;         ///< header text: "l_hip_flexion_deg"
  std::vector<double> q;      ///< (rows) [rad]
};

/// A bench log as read (SI).
struct BenchLog {
  std::string file;                 ///< path as given (used in every message)
  std::string joint;                ///< tested joint
  int joint_index = -1;             ///< its index in the design's q
  BenchInput input = BenchInput::voltage;
  std::vector<int> line;            ///< (rows) line number in the file of each row
  std::vector<double> t;            ///< (rows) [s], strictly increasing
  std::vector<double> measured;     ///< (rows) tested joint angle [rad]
  std::vector<double> voltage;      ///< (rows) [V] (open-loop log), else empty
  std::vector<double> reference;    ///< (rows) [rad] (closed-loop log), else empty
  std::vector<AngleColumn> other;   ///< angle columns of the other joints
  std::vector<std::string> notes;   ///< ignored columns and similar

  int rows() const { return static_cast<int>(t.size()); }
  double duration() const { return t.empty() ? 0.0 : t.back() - t.front(); }  ///< [s]
  /// (rows - 1) / duration [Hz].
  double mean_rate() const;
  /// Smallest and largest sample interval [s].
  double min_interval() const;
  double max_interval() const;
  /// Encoder resolution seen: the smallest non-zero step between distinct measured angles of
  /// the tested joint [rad] (NaN when the angle never changes).
  double resolution() const;
};

/// Reads a log from a stream. `joint` is the tested joint; `design_joints` the design's joint
/// names in q order. Throws InputError naming `file_name:line` (see the header comment).
BenchLog parse_bench_log(std::istream& in, const std::string& file_name, const std::string& joint,
                         const std::vector<std::string>& design_joints);

/// Opens and reads `path` (InputError "path: cannot open bench log" when it cannot).
BenchLog read_bench_log(const std::string& path, const std::string& joint,
                        const std::vector<std::string>& design_joints);

}  // namespace blue::identify
