// Tests of analysis/identify/bench_log.hpp: what a bench log reader accepts and refuses.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include "analysis/identify/bench_log.hpp"
#include "core/input_error.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace blue::identify;

namespace {
const std::vector<std::string> kJoints{"r_knee", "r_hip_flexion", "r_hip_abduction",
                                       "l_hip_abduction", "l_hip_flexion", "l_knee"};

// A valid open-loop log of `rows` rows at 200 Hz, 2400-count angles (0.15 deg steps).
std::string good_log(int rows = 12) {
  std::ostringstream s;
  s << "t_s,l_hip_flexion_deg,l_hip_flexion_V\n";
  for (int k = 0; k < rows; ++k) s << k * 0.005 << ',' << 4.95 + 0.15 * (k / 2) << ",1.5\n";
  return s.str();
}

BenchLog parse(const std::string& text, const std::string& joint = "l_hip_flexion") {
  std::istringstream in(text);
  return parse_bench_log(in, "hip.csv", joint, kJoints);
}

// Replaces line `line` (1-based) of `text` by `with`.
std::string with_line(const std::string& text, int line, const std::string& with) {
  std::istringstream in(text);
  std::ostringstream out;
  std::string l;
  for (int k = 1; std::getline(in, l); ++k) out << (k == line ? with : l) << '\n';
  return out.str();
}
}  // namespace

TEST_CASE("bench_log: reads rows, rate, and the encoder resolution of a 2400-count log", "[analysis][identify][closed-form]") {
  const BenchLog log = parse(good_log(21));
  CHECK(log.rows() == 21);
  CHECK(log.input == BenchInput::voltage);
  CHECK(log.joint_index == 4);
  CHECK_THAT(log.duration(), WithinRel(0.1, 1e-12));
  CHECK_THAT(log.mean_rate(), WithinRel(200.0, 1e-9));
  // 360 deg / 2400 counts = 0.15 deg.
  CHECK_THAT(log.resolution(), WithinRel(0.15 * M_PI / 180, 1e-9));
  CHECK_THAT(log.voltage[3], WithinRel(1.5, 1e-15));
  CHECK(log.line[0] == 2);
}

TEST_CASE("bench_log: t_ms, _rad, a closed-loop reference, other joints and extra columns", "[analysis][identify]") {
  std::ostringstream s;
  s << "# logged by the bench sketch\nt_ms,l_hip_flexion_rad,l_hip_flexion_ref_deg,r_knee_deg,pwm\n";
  for (int k = 0; k < 10; ++k) s << k * 5 << ',' << 0.01 * k << ',' << 0.5 * k << ",5," << 100 + k << '\n';
  const BenchLog log = parse(s.str());
  CHECK(log.input == BenchInput::reference);
  CHECK_THAT(log.t[2], WithinRel(0.010, 1e-12));
  CHECK_THAT(log.measured[3], WithinRel(0.03, 1e-12));
  CHECK_THAT(log.reference[2], WithinRel(1.0 * M_PI / 180, 1e-12));
  REQUIRE(log.other.size() == 1);
  CHECK(log.other[0].joint == "r_knee");
  CHECK_THAT(log.other[0].q[0], WithinRel(5 * M_PI / 180, 1e-12));
  REQUIRE(log.notes.size() == 1);
  CHECK_THAT(log.notes[0], Contains("pwm"));
}

TEST_CASE("bench_log: irregular sample times and missing rows are accepted", "[analysis][identify]") {
  const std::string text = "t_s,l_hip_flexion_deg,l_hip_flexion_V\n0,0,1\n0.004,0,1\n0.011,0.15,1\n0.030,0.3,1\n"
                           "0.0351,0.3,1\n0.04,0.45,1\n0.052,0.45,1\n0.06,0.6,1\n0.066,0.6,1\n0.07,0.75,1\n";
  const BenchLog log = parse(text);
  CHECK(log.rows() == 10);
  CHECK_THAT(log.max_interval(), WithinRel(0.019, 1e-9));
  CHECK_THAT(log.min_interval(), WithinRel(0.004, 1e-9));
}

TEST_CASE("bench_log: a missing time, angle or input column names the file, line and column", "[analysis][identify][errors]") {
  CHECK_THROWS_WITH(parse(with_line(good_log(), 1, "time,l_hip_flexion_deg,l_hip_flexion_V")),
                    Contains("hip.csv:1:") && Contains("missing column 't_s'"));
  CHECK_THROWS_WITH(parse(with_line(good_log(), 1, "t_s,l_knee_deg,l_hip_flexion_V")),
                    Contains("hip.csv:1:") && Contains("missing column 'l_hip_flexion_deg'"));
  CHECK_THROWS_WITH(parse(with_line(good_log(), 1, "t_s,l_hip_flexion_deg,l_hip_flexion_A")),
                    Contains("hip.csv:1:") && Contains("missing column 'l_hip_flexion_V'") && Contains("_ref_deg"));
}

TEST_CASE("bench_log: time that does not increase is refused with its line", "[analysis][identify][errors]") {
  // Row 4 (line 5) repeats row 3's time; line 6 goes back.
  CHECK_THROWS_WITH(parse(with_line(good_log(), 5, "0.01,5.1,1.5")),
                    Contains("hip.csv:5:") && Contains("time must increase") && Contains("line 4"));
  CHECK_THROWS_WITH(parse(with_line(good_log(), 6, "0.001,5.1,1.5")), Contains("hip.csv:6:") && Contains("t_s = 0.001"));
}

TEST_CASE("bench_log: NaN, inf, text and empty cells are refused with line and column", "[analysis][identify][errors]") {
  CHECK_THROWS_WITH(parse(with_line(good_log(), 4, "0.01,nan,1.5")),
                    Contains("hip.csv:4:") && Contains("l_hip_flexion_deg = nan") && Contains("finite"));
  CHECK_THROWS_WITH(parse(with_line(good_log(), 4, "0.01,5.1,inf")), Contains("hip.csv:4:") && Contains("l_hip_flexion_V"));
  CHECK_THROWS_WITH(parse(with_line(good_log(), 3, "0.005,5.1,high")),
                    Contains("hip.csv:3:") && Contains("'high': not a number"));
  CHECK_THROWS_WITH(parse(with_line(good_log(), 3, "0.005,,1.5")), Contains("hip.csv:3:") && Contains("is empty"));
  CHECK_THROWS_WITH(parse(with_line(good_log(), 7, "0.03,5.1")), Contains("hip.csv:7:") && Contains("2 cells"));
}

TEST_CASE("bench_log: unknown joints in a column or in --joint get the nearest name", "[analysis][identify][errors]") {
  CHECK_THROWS_WITH(parse(with_line(good_log(), 1, "t_s,l_hip_flexion_deg,l_hip_flexion_V,l_kne_deg")),
                    Contains("hip.csv:1:") && Contains("no joint 'l_kne'") && Contains("did you mean 'l_knee'"));
  CHECK_THROWS_WITH(parse(good_log(), "l_hip_flex"), Contains("--joint l_hip_flex") && Contains("l_hip_flexion"));
}

TEST_CASE("bench_log: too few rows, an empty file and a missing file are refused", "[analysis][identify][errors]") {
  CHECK_THROWS_WITH(parse(good_log(5)), Contains("hip.csv: 5 data rows"));
  CHECK_THROWS_WITH(parse(""), Contains("hip.csv: empty bench log"));
  CHECK_THROWS_WITH(read_bench_log("/nonexistent/hip.csv", "l_hip_flexion", kJoints),
                    Contains("/nonexistent/hip.csv: cannot open"));
  CHECK_THROWS_WITH(parse(with_line(good_log(), 1, "t_s,l_hip_flexion_deg,l_hip_flexion_V,t_ms")),
                    Contains("two time columns"));
}

TEST_CASE("bench_log: a header with a byte-order mark or quoted names is read, not 'missing column t_s'",
          "[analysis][identify][hardening]") {
  const BenchLog bom = parse("\xEF\xBB\xBF" + good_log());
  CHECK(bom.rows() == 12);
  const BenchLog quoted = parse(with_line(good_log(), 1, "\"t_s\",\"l_hip_flexion_deg\",\"l_hip_flexion_V\""));
  CHECK(quoted.rows() == 12);
  CHECK_THAT(quoted.t[11], WithinRel(0.055, 1e-12));
}

TEST_CASE("bench_log: a header byte that is not UTF-8 is refused with its place", "[analysis][identify][hardening]") {
  CHECK_THROWS_WITH(parse(with_line(good_log(), 1, "t_s,l_hip_flexion_deg,l_hip_flexion_V,temp_\xB0" "C")),
                    Contains("hip.csv:1: the header is not UTF-8 at line 1, column 44 (byte 0xB0)"));
}

TEST_CASE("bench_log: a log lasting more than an hour is refused naming the limit (a fit would not end)",
          "[analysis][identify][hardening]") {
  std::ostringstream s;
  s << "t_s,l_hip_flexion_deg,l_hip_flexion_V\n";
  for (int k = 0; k < 11; ++k) s << k * 1.6e5 << ',' << k << ",1\n";  // 1.6e6 s
  CHECK_THROWS_WITH(parse(s.str()), Contains("hip.csv:3:") && Contains("more than the limit of 3600 s"));
}

TEST_CASE("bench_log: a folder, a FIFO with no writer, /dev/zero and a link loop are refused before opening",
          "[analysis][identify][hardening]") {
  namespace fs = std::filesystem;
  const fs::path d = fs::temp_directory_path() / ("blue-bench-log-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  REQUIRE(::mkfifo((d / "pipe.csv").c_str(), 0600) == 0);  // reading it would wait for a writer forever
  fs::create_symlink(d / "b.csv", d / "a.csv");
  fs::create_symlink(d / "a.csv", d / "b.csv");
  CHECK_THROWS_WITH(read_bench_log((d / "pipe.csv").string(), "l_hip_flexion", kJoints),
                    Contains("cannot open bench log: is a FIFO (named pipe)"));
  CHECK_THROWS_WITH(read_bench_log(d.string(), "l_hip_flexion", kJoints),
                    Contains("cannot open bench log: is a directory"));
  CHECK_THROWS_WITH(read_bench_log("/dev/zero", "l_hip_flexion", kJoints),
                    Contains("/dev/zero: cannot open bench log: is a character device"));
  CHECK_THROWS_WITH(read_bench_log((d / "a.csv").string(), "l_hip_flexion", kJoints),
                    Contains("cannot open bench log: symbolic link loop"));
  fs::remove_all(d);
}
