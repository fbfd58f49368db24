#include "analysis/identify/bench_log.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "analysis/design/design_node.hpp"
#include "core/file_guard.hpp"
#include "core/input_error.hpp"
#include "core/utf8.hpp"

namespace blue::identify {

namespace {

constexpr double kDegToRad = M_PI / 180.0;

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const std::size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

// A cell as a spreadsheet quotes it ("t_s", "1.5") is read without its double quotes.
std::string unquote(const std::string& cell) {
  if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"') return trim(cell.substr(1, cell.size() - 2));
  return cell;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream s(line);
  while (std::getline(s, cell, ',')) out.push_back(unquote(trim(cell)));
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() > suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// What a header column is.
enum class Kind { time, angle, voltage, reference, ignored };
struct Column {
  Kind kind = Kind::ignored;
  std::string joint;  // for angle / voltage / reference
  double scale = 1.0; // to SI
};

Column classify(const std::string& name) {
  if (name == "t_s") return {Kind::time, "", 1.0};
  if (name == "t_ms") return {Kind::time, "", 1e-3};
  if (name == "t_us") return {Kind::time, "", 1e-6};
  const struct {
    const char* suffix;
    Kind kind;
    double scale;
  } rules[] = {{"_ref_deg", Kind::reference, kDegToRad}, {"_ref_rad", Kind::reference, 1.0},
               {"_deg", Kind::angle, kDegToRad},         {"_rad", Kind::angle, 1.0},
               {"_V", Kind::voltage, 1.0}};
  for (const auto& r : rules)
    if (ends_with(name, r.suffix)) return {r.kind, name.substr(0, name.size() - std::string(r.suffix).size()), r.scale};
  return {};
}

[[noreturn]] void fail(const std::string& file, int line, const std::string& what) {
  throw InputError(file + ":" + std::to_string(line) + ": " + what);
}

double parse_cell(const std::string& cell, const std::string& file, int line, const std::string& column) {
  if (cell.empty()) fail(file, line, column + " is empty (every row needs a value in every column)");
  char* end = nullptr;
  const double v = std::strtod(cell.c_str(), &end);
  if (end == cell.c_str() || *end != '\0') fail(file, line, column + " = '" + cell + "': not a number");
  if (!std::isfinite(v)) fail(file, line, column + " = " + cell + ": must be a finite number (NaN or inf logged)");
  return v;
}

std::string joint_list(const std::vector<std::string>& joints) {
  std::string s;
  for (const auto& j : joints) s += (s.empty() ? "" : ", ") + j;
  return s;
}

}  // namespace

double BenchLog::mean_rate() const {
  return rows() > 1 && duration() > 0 ? (rows() - 1) / duration() : 0.0;
}
double BenchLog::min_interval() const {
  double m = INFINITY;
  for (std::size_t k = 1; k < t.size(); ++k) m = std::min(m, t[k] - t[k - 1]);
  return m;
}
double BenchLog::max_interval() const {
  double m = 0;
  for (std::size_t k = 1; k < t.size(); ++k) m = std::max(m, t[k] - t[k - 1]);
  return m;
}
double BenchLog::resolution() const {
  std::vector<double> v = measured;
  std::sort(v.begin(), v.end());
  double r = INFINITY;
  for (std::size_t k = 1; k < v.size(); ++k) {
    const double d = v[k] - v[k - 1];
    // Differences below 1e-9 rad are the same count printed with different rounding.
    if (d > 1e-9) r = std::min(r, d);
  }
  return std::isfinite(r) ? r : NAN;
}

BenchLog parse_bench_log(std::istream& in, const std::string& file, const std::string& joint,
                         const std::vector<std::string>& design_joints) {
  BenchLog log;
  log.file = file;
  log.joint = joint;
  for (std::size_t i = 0; i < design_joints.size(); ++i)
    if (design_joints[i] == joint) log.joint_index = static_cast<int>(i);
  if (log.joint_index < 0) {
    const std::string hint = design::nearest(joint, design_joints);
    throw InputError("--joint " + joint + ": the design has no joint of that name" +
                     (hint.empty() ? "" : "; did you mean '" + hint + "'?") + " (joints: " + joint_list(design_joints) +
                     ")");
  }

  std::string text;
  int line_no = 0;
  std::vector<std::string> header;
  int header_line = 0;
  while (std::getline(in, text)) {
    ++line_no;
    // A byte-order mark (spreadsheets write one before UTF-8 text) is not part of the header.
    if (line_no == 1 && text.compare(0, 3, "\xEF\xBB\xBF") == 0) text.erase(0, 3);
    const std::string t = trim(text);
    if (t.empty() || t[0] == '#') continue;
    if (const std::size_t bad = first_invalid_utf8(t); bad != std::string::npos)
      fail(file, line_no, "the header is not UTF-8 at " + byte_place(t, bad) + ": save the log as UTF-8 (or ASCII)");
    header = split(t);
    header_line = line_no;
    break;
  }
  if (header.empty()) throw InputError(file + ": empty bench log (no header row)");

  std::vector<Column> cols;
  int time_col = -1, angle_col = -1, volt_col = -1, ref_col = -1;
  std::vector<int> other_cols;
  std::vector<std::string> ignored;
  for (std::size_t c = 0; c < header.size(); ++c) {
    const std::string& name = header[c];
    Column col = classify(name);
    for (std::size_t p = 0; p < c; ++p)
      if (header[p] == name) fail(file, header_line, "column '" + name + "' appears twice");
    if (col.kind == Kind::time) {
      if (time_col >= 0) fail(file, header_line, "two time columns ('" + header[time_col] + "' and '" + name + "')");
      time_col = static_cast<int>(c);
    } else if (col.kind != Kind::ignored) {
      if (std::find(design_joints.begin(), design_joints.end(), col.joint) == design_joints.end()) {
        const std::string hint = design::nearest(col.joint, design_joints);
        fail(file, header_line,
             "column '" + name + "': the design has no joint '" + col.joint + "'" +
                 (hint.empty() ? "" : "; did you mean '" + hint + "'?") + " (joints: " + joint_list(design_joints) + ")");
      }
      if (col.joint == joint) {
        if (col.kind == Kind::angle) {
          if (angle_col >= 0) fail(file, header_line, "two angle columns of " + joint);
          angle_col = static_cast<int>(c);
        }
        if (col.kind == Kind::voltage) volt_col = static_cast<int>(c);
        if (col.kind == Kind::reference) {
          if (ref_col >= 0) fail(file, header_line, "two reference columns of " + joint);
          ref_col = static_cast<int>(c);
        }
      } else if (col.kind == Kind::angle) {
        for (int o : other_cols)
          if (cols[o].joint == col.joint) fail(file, header_line, "two angle columns of " + col.joint);
        other_cols.push_back(static_cast<int>(c));
      } else {
        ignored.push_back(name + " (only the tested joint's " + (col.kind == Kind::voltage ? "voltage" : "reference") +
                          " is used)");
      }
    } else {
      ignored.push_back(name);
    }
    cols.push_back(col);
  }
  if (time_col < 0) fail(file, header_line, "missing column 't_s' (sample time; t_ms or t_us also accepted)");
  if (angle_col < 0)
    fail(file, header_line, "missing column '" + joint + "_deg' (or '" + joint + "_rad'): the tested joint's measured angle");
  if (volt_col < 0 && ref_col < 0)
    fail(file, header_line,
         "missing column '" + joint + "_V' (motor voltage: open-loop log) or '" + joint +
             "_ref_deg' (tracked reference: closed-loop log)");
  log.input = ref_col >= 0 ? BenchInput::reference : BenchInput::voltage;
  if (ref_col >= 0 && volt_col >= 0)
    log.notes.push_back("the log has both " + header[ref_col] + " and " + header[volt_col] +
                        ": read as a closed-loop log (the simulated controller sets the voltage; " + header[volt_col] +
                        " is not used)");
  for (const auto& s : ignored) log.notes.push_back("column " + s + " ignored");
  for (int o : other_cols) log.other.push_back(AngleColumn{cols[o].joint, header[o], {}});

  while (std::getline(in, text)) {
    ++line_no;
    const std::string t = trim(text);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<std::string> cells = split(t);
    if (cells.size() != header.size())
      fail(file, line_no,
           std::to_string(cells.size()) + " cells, the header (line " + std::to_string(header_line) + ") has " +
               std::to_string(header.size()));
    const double tk = parse_cell(cells[time_col], file, line_no, header[time_col]) * cols[time_col].scale;
    if (!log.t.empty() && !(tk > log.t.back())) {
      std::ostringstream m;
      m.precision(10);
      m << header[time_col] << " = " << cells[time_col] << ": time must increase (the previous row, line "
        << log.line.back() << ", is at " << log.t.back() / cols[time_col].scale << ")";
      fail(file, line_no, m.str());
    }
    if (log.t.size() >= kMaxBenchLogRows)
      fail(file, line_no, "more than the limit of " + std::to_string(kMaxBenchLogRows) + " data rows for a bench log");
    if (!log.t.empty() && tk - log.t.front() > kMaxBenchLogDuration) {
      std::ostringstream m;
      m << header[time_col] << " = " << cells[time_col] << ": the log would last " << tk - log.t.front()
        << " s, more than the limit of " << kMaxBenchLogDuration << " s for a bench log (each fit simulates it many times)";
      fail(file, line_no, m.str());
    }
    log.line.push_back(line_no);
    log.t.push_back(tk);
    log.measured.push_back(parse_cell(cells[angle_col], file, line_no, header[angle_col]) * cols[angle_col].scale);
    if (log.input == BenchInput::reference)
      log.reference.push_back(parse_cell(cells[ref_col], file, line_no, header[ref_col]) * cols[ref_col].scale);
    else
      log.voltage.push_back(parse_cell(cells[volt_col], file, line_no, header[volt_col]));
    for (std::size_t k = 0; k < other_cols.size(); ++k) {
      const int c = other_cols[k];
      log.other[k].q.push_back(parse_cell(cells[c], file, line_no, header[c]) * cols[c].scale);
    }
    // Cells of ignored columns are not read: a logger's extra columns may hold anything.
  }
  if (log.rows() < 10)
    throw InputError(file + ": " + std::to_string(log.rows()) +
                     " data rows; a bench log needs at least 10 to compare with a simulation");
  return log;
}

BenchLog read_bench_log(const std::string& path, const std::string& joint,
                        const std::vector<std::string>& design_joints) {
  // A folder, FIFO (no writer: a hang), device (/dev/zero: endless) or too large a file is
  // refused before it is opened.
  (void)require_input_file(path, "bench log", kMaxBenchLogBytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open bench log");
  return parse_bench_log(in, path, joint, design_joints);
}

}  // namespace blue::identify
