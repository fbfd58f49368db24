// Hostile and careless design files: every one refused with InputError naming the file, the
// line, the field and the rule, never a crash (stack overflow), an abort or a silent acceptance.
// Each hostile input is made here, in memory or in a temporary folder.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "analysis/design/design.hpp"
#include "analysis/design/expression.hpp"
#include "core/input_error.hpp"
#include "core/units.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using blue::InputError;
using blue::design::embedded_design_text;
using blue::design::load_design_text;

namespace {

// The embedded design with the first `from` replaced by `to` (which must be there).
std::string embedded_with(const std::string& from, const std::string& to) {
  std::string t = embedded_design_text();
  const std::size_t at = t.find(from);
  REQUIRE(at != std::string::npos);
  return t.replace(at, from.size(), to);
}

// The message of the InputError that `f` throws ("" when it throws none).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("blue-design-hardening-" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

const blue::design::Symbols& symbols() {
  static const blue::design::Symbols s = {{"femur", blue::units::parse("0.2 m")}, {"shin", blue::units::parse("0.2 m")}};
  return s;
}

}  // namespace

TEST_CASE("expression: 20,000 nested parentheses are refused naming the depth limit, not a stack overflow",
          "[analysis][design][hardening]") {
  const std::string deep = std::string(20000, '(') + "femur" + std::string(20000, ')');
  const std::string m = error_of([&] { (void)blue::design::evaluate_expression(deep, symbols()); });
  CHECK_THAT(m, Contains("characters long, more than the limit of 4096"));
  // Within the length limit, the depth limit names itself.
  const std::string nested = std::string(1000, '(') + "femur" + std::string(1000, ')');
  CHECK_THAT(error_of([&] { (void)blue::design::evaluate_expression(nested, symbols()); }),
             Contains("nested more than 64 levels deep"));
  // The message does not echo 2,000 characters back.
  CHECK(error_of([&] { (void)blue::design::evaluate_expression(nested, symbols()); }).size() < 400);
  // 64 levels are fine.
  const std::string ok = std::string(63, '(') + "femur" + std::string(63, ')');
  CHECK(blue::design::evaluate_expression(ok, symbols()).si == Approx(0.2));
}

TEST_CASE("expression: 50,000 unary minus signs are refused naming a limit, in the file and through --set",
          "[analysis][design][hardening]") {
  const std::string minus = std::string(50000, '-') + "femur";
  CHECK_THAT(error_of([&] { (void)blue::design::evaluate_expression(minus, symbols()); }),
             Contains("more than the limit of 4096"));
  const std::string some = std::string(3000, '-') + "femur";
  CHECK_THAT(error_of([&] { (void)blue::design::evaluate_expression(some, symbols()); }),
             Contains("nested more than 64 levels deep"));
  // In a design file and through --set (the evaluator is the same; the message names the field).
  const std::string file = embedded_with("shin: 0.20 m", "shin: 0.20 m\n    deep: " + some);
  CHECK_THAT(error_of([&] { (void)load_design_text(file, "d.yaml"); }),
             Contains("d.yaml:") && Contains("robot.dimensions.deep") && Contains("nested more than 64"));
  const std::string m = error_of([&] {
    (void)blue::design::load_embedded_design({blue::design::parse_override("printed_parts.femur.bending_lever=" + some)});
  });
  CHECK_THAT(m, Contains("--set printed_parts.femur.bending_lever") && Contains("nested more than 64"));
}

TEST_CASE("design: a second YAML document after the first is refused at its line", "[analysis][design][hardening]") {
  const std::string two = embedded_design_text() + "---\ndesign:\n  name: other\n";
  const int line = static_cast<int>(std::count(embedded_design_text().begin(), embedded_design_text().end(), '\n')) + 1;  // the '---'
  CHECK_THAT(error_of([&] { (void)load_design_text(two, "two.yaml"); }),
             Contains("two.yaml:" + std::to_string(line)) && Contains("second YAML document"));
  // A lone document end marker opens nothing: accepted.
  CHECK_NOTHROW(load_design_text(embedded_design_text() + "...\n", "end.yaml"));
}

TEST_CASE("design: a byte that is not UTF-8 is refused with its line, column and value", "[analysis][design][hardening]") {
  // A Latin-1 e-acute (0xE9) in a comment of the design's name line (line 8).
  const std::string latin1 = embedded_with("  name: BLUE", "  name: BLUE   # caf\xE9");
  CHECK_THAT(error_of([&] { (void)load_design_text(latin1, "l1.yaml"); }),
             Contains("l1.yaml") && Contains("not UTF-8 at line 8, column 21 (byte 0xE9)"));
}

TEST_CASE("design: maps nested 100 or 20,000 levels deep are refused naming the depth limit, not 'bad file'",
          "[analysis][design][hardening]") {
  for (int depth : {100, 20000}) {
    const std::string text = embedded_design_text() + "extra: " + std::string(depth, '[') + std::string(depth, ']') + "\n";
    const std::string m = error_of([&] { (void)load_design_text(text, "deep.yaml"); });
    INFO("depth " << depth << ": " << m);
    CHECK_THAT(m, Contains("deep.yaml:") && Contains("nested more than 64 levels deep"));
    CHECK(m.find("bad file") == std::string::npos);
  }
}

TEST_CASE("design: a dimension that uses itself, one below it or an unknown name says so", "[analysis][design][hardening]") {
  CHECK_THAT(error_of([&] { (void)load_design_text(embedded_with("femur: 0.20 m", "femur: femur + 1 mm"), "c.yaml"); }),
             Contains("c.yaml:170: robot.dimensions.femur") && Contains("uses itself"));
  CHECK_THAT(
      error_of([&] { (void)load_design_text(embedded_with("femur: 0.20 m", "femur: shin + 1 mm"), "c.yaml"); }),
      Contains("robot.dimensions.femur") && Contains("uses 'shin', which is stated below it (line 171)"));
  // A cycle.
  std::string cyc = embedded_with("femur: 0.20 m", "femur: shin + 1 mm");
  cyc.replace(cyc.find("shin: 0.20 m"), 12, "shin: femur - 1 mm");
  CHECK_THAT(error_of([&] { (void)load_design_text(cyc, "c.yaml"); }), Contains("defined by each other, a cycle"));
  // An undefined name: the nearest dimension is offered.
  const std::string m =
      error_of([&] { (void)load_design_text(embedded_with("shin: 0.20 m", "shin: femr + 1 mm"), "c.yaml"); });
  CHECK_THAT(m, Contains("unknown name 'femr'") && Contains("did you mean 'femur'"));
  CHECK(m.find("is not a number with a unit") == std::string::npos);
}

TEST_CASE("units: a hexadecimal number is named as such, not as 'not finite'", "[analysis][design][hardening]") {
  CHECK_THAT(error_of([] { (void)blue::units::parse("0x10 mm"); }), Contains("hexadecimal") && Contains("decimal"));
  CHECK(error_of([] { (void)blue::units::parse("0x10 mm"); }).find("finite") == std::string::npos);
}

TEST_CASE("design: a --set error blames --set, not the design file, and never echoes a newline raw",
          "[analysis][design][hardening]") {
  const std::string m = error_of([] {
    (void)blue::design::load_embedded_design({blue::design::parse_override("environment.gravity=-9.81 m/s^2")});
  });
  CHECK_THAT(m, Contains("--set environment.gravity = -9.81 m/s^2: must be > 0"));
  CHECK(m.find("<embedded BLUE design>") == std::string::npos);
  const std::string nl = error_of([] {
    (void)blue::design::load_embedded_design({blue::design::parse_override("environment.gravity=9.81\nparsecs")});
  });
  CHECK(nl.find('\n') == std::string::npos);
  CHECK_THAT(nl, Contains("9.81\\nparsecs"));
  CHECK_THAT(error_of([] { (void)blue::design::parse_override("robot.dimensions.f\xFFmur=1 mm"); }),
             Contains("not UTF-8 at line 1, column 19 (byte 0xFF)"));
}

TEST_CASE("design: a zero dimension is named with its own line where a value derived from it breaks a rule",
          "[analysis][design][hardening]") {
  const std::string m =
      error_of([&] { (void)load_design_text(embedded_with("femur: 0.20 m", "femur: 0 m"), "z.yaml"); });
  CHECK_THAT(m, Contains("robot.dimensions.femur = 0 m (z.yaml:170) is zero"));
}

TEST_CASE("design: a negative or impossible body inertia is refused at its line", "[analysis][design][hardening]") {
  const std::string neg = embedded_with("inertia: {ixx: 3.457e-4 kg*m^2", "inertia: {ixx: -3.457e-4 kg*m^2");
  CHECK_THAT(error_of([&] { (void)load_design_text(neg, "i.yaml"); }),
             Contains("i.yaml:204: robot.bodies.A.inertia.ixx = -3.457e-4 kg*m^2: must be >= 0"));
  // Principal moments 1e-4, 1e-4, 1e-3: I1 + I2 < I3, which no rigid body has.
  const std::string tri = embedded_with("inertia: {ixx: 3.457e-4 kg*m^2, iyy: 2.471e-3 kg*m^2, izz: 2.408e-3 kg*m^2",
                                        "inertia: {ixx: 1e-4 kg*m^2, iyy: 1e-4 kg*m^2, izz: 1e-3 kg*m^2");
  CHECK_THAT(error_of([&] { (void)load_design_text(tri, "i.yaml"); }),
             Contains("robot.bodies.A.inertia") && Contains("triangle inequality"));
}

TEST_CASE("design: a motion of 1e5 s and 100,000,000 body segments are refused before any allocation",
          "[analysis][design][hardening]") {
  CHECK_THAT(error_of([&] { (void)load_design_text(embedded_with("duration: 4 s", "duration: 1e5 s"), "t.yaml"); }),
             Contains("t.yaml:") && Contains(".duration = 1e5 s: more than the limit of 600 s"));
  CHECK_THAT(
      error_of([&] { (void)load_design_text(embedded_with("segments: 48", "segments: 100000000"), "s.yaml"); }),
      Contains("s.yaml:76: bodies.segments = 100000000: more than the limit of 1024"));
}

TEST_CASE("design: a design path that is a device, a FIFO, a folder or a link loop is refused before it is read",
          "[analysis][design][hardening]") {
  const fs::path d = scratch("paths");
  REQUIRE(::mkfifo((d / "fifo.yaml").c_str(), 0600) == 0);
  fs::create_symlink(d / "loop_b.yaml", d / "loop_a.yaml");
  fs::create_symlink(d / "loop_a.yaml", d / "loop_b.yaml");
  CHECK_THAT(error_of([] { (void)blue::design::load_design_file("/dev/zero"); }),
             Contains("/dev/zero: cannot open design file: is a character device"));
  CHECK_THAT(error_of([&] { (void)blue::design::load_design_file((d / "fifo.yaml").string()); }),
             Contains("is a FIFO (named pipe), not a regular file"));
  CHECK_THAT(error_of([&] { (void)blue::design::load_design_file(d.string()); }), Contains("is a directory"));
  CHECK_THAT(error_of([&] { (void)blue::design::load_design_file((d / "loop_a.yaml").string()); }),
             Contains("symbolic link loop"));
  // A file larger than the limit is refused from its size (a sparse file: no disk used).
  { std::ofstream((d / "big.yaml").string()); }
  fs::resize_file(d / "big.yaml", blue::design::kMaxDesignFileBytes + 1);
  CHECK_THAT(error_of([&] { (void)blue::design::load_design_file((d / "big.yaml").string()); }),
             Contains("more than the limit of 16 MiB"));
  fs::remove_all(d.parent_path());
}
