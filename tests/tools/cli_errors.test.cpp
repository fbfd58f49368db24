// The built `blue` program on input that users get wrong: misspelled subcommands, bad values
// with --json (an error object on stdout), exit codes 2-4 and their documentation, belt drives
// whose pulleys overlap, the Marin table choice, and putting the program on PATH.
// The program under test is the built `blue` (BLUE_EXE, set by CMake to $<TARGET_FILE:blue>).
#include <catch2/catch.hpp>

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/tools/run_blue.hpp"

#include "analysis/design/design.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

std::string read(const fs::path& p) { return blue::test::read_file(p); }
fs::path scratch(const std::string& name) { return blue::test::scratch_dir("blue-cli-errors", name); }
using Run = blue::test::BlueRun;
using blue::test::shell_quote;
std::string quote(const std::string& s) { return shell_quote(s); }
Run run_blue(const std::vector<std::string>& args) { return blue::test::run_blue_exe("blue-cli-errors", args); }

// The error object a --json run must print on stdout: {"error": {"kind", "message", "exit_code"}}.
nlohmann::json error_object(const Run& r) {
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  nlohmann::json j;
  REQUIRE_NOTHROW(j = nlohmann::json::parse(r.out));
  REQUIRE(j.contains("error"));
  const auto& e = j["error"];
  REQUIRE(e["kind"].is_string());
  REQUIRE(e["message"].is_string());
  REQUIRE(e["exit_code"].is_number_integer());
  CHECK(e["exit_code"].get<int>() == r.code);
  CHECK(!e["message"].get<std::string>().empty());
  return e;
}

}  // namespace

TEST_CASE("blue: a misspelled subcommand is refused with the nearest name as the hint, exit 2",
          "[tools][cli][errors]") {
  Run r = run_blue({"chek"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("unknown subcommand 'chek'") && Contains("did you mean 'check'?"));
  CHECK_THAT(r.err, !Contains("A subcommand is required"));
  CHECK(r.out.empty());
  // One level down, too.
  r = run_blue({"belt", "driev", "--pitch", "XL"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("unknown subcommand 'driev' of 'blue belt'") && Contains("did you mean 'drive'?"));
  r = run_blue({"shaft", "marn"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("did you mean 'marin'?"));
  // Nothing near: the list of subcommands, no hint.
  r = run_blue({"frobnicate"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("unknown subcommand 'frobnicate'") && !Contains("did you mean") && Contains("check, init"));
  // Valid names still work, and a subcommand's own positional argument is not a subcommand.
  CHECK(run_blue({"belt", "drive", "--pitch", "XL", "--teeth", "15", "20", "--belt", "70XL"}).code == 0);
  CHECK(run_blue({"init", "-"}).code == 0);
  // With --json the hint is also in the error object.
  r = run_blue({"chek", "--json"});
  CHECK(r.code == 2);
  const auto e = error_object(r);
  CHECK(e["kind"] == "usage");
  CHECK(e["did_you_mean"] == "check");
}

TEST_CASE("blue --json: bad input prints an error object on stdout and the message on stderr, "
          "for every subcommand that has --json",
          "[tools][cli][errors][json]") {
  const std::string missing = (fs::temp_directory_path() / "blue-no-such-file.yaml").string();
  const std::vector<std::vector<std::string>> cases = {
      {"check", missing, "--json"},
      {"belt", "drive", "--pitch", "XL", "--teeth", "15", "20", "--center", "5mm", "--json"},
      {"belt", "solve", "--belt", "70XL", "--ratio", "fast", "--json"},
      {"belt", "table", missing, "--json"},
      {"shaft", "section", "--ma", "3 kg", "--sy", "500 MPa", "--se", "200 MPa", "--n", "2", "--json"},
      {"shaft", "marin", "--sut", "520 MPa", "--finish", "polished", "--json"},
      {"shaft", "check", missing, "--json"},
      {"stress", "check", missing, "--json"},
      {"stress", "allowable", "--strength", "15 mmm", "--fs", "2", "--lever", "190 mm", "--z", "5e-7 m^3", "--json"},
      {"mass", (fs::temp_directory_path() / "blue-no-such-mesh.stl").string(), "--json"},
      {"topopt", "2d", "--volfrac", "2", "--json"},
      {"dynamics", "--q", "0,0,0,0,0,3 kg", "--json"},
      {"motors", missing, "--json"},
  };
  for (const auto& args : cases) {
    std::string line;
    for (const auto& a : args) line += a + " ";
    INFO("blue " << line);
    const Run r = run_blue(args);
    CHECK(r.code == 2);
    const auto e = error_object(r);
    CHECK(e["kind"] == "input");
    // The human message stays on stderr, with the same text.
    CHECK_THAT(r.err, Contains("blue: error: ") && Contains(e["message"].get<std::string>()));
  }
  // A usage error (an unknown flag) is kind "usage", exit 2.
  const Run r = run_blue({"belt", "drive", "--pitchh", "XL", "--json"});
  CHECK(r.code == 2);
  CHECK(error_object(r)["kind"] == "usage");
  CHECK_THAT(r.err, Contains("--pitchh"));
  // Without --json, stdout stays empty on an error.
  CHECK(run_blue({"belt", "drive", "--pitch", "XL", "--teeth", "15", "20", "--center", "5mm"}).out.empty());
}

TEST_CASE("blue: a result that is not finite is exit code 3 (computation failed), with the error object",
          "[tools][cli][errors][json]") {
  // Ma = 1e300 N*m on a 3 mm section: sigma_a = 32 Ma / (pi d^3) overflows to inf.
  const std::vector<std::string> args = {"shaft", "section", "--ma", "1e300 N*m", "--sy", "500 MPa",
                                         "--se", "200 MPa", "--d", "3 mm"};
  Run r = run_blue(args);
  CHECK(r.code == 3);
  CHECK_THAT(r.err, Contains("blue: computation failed: ") && Contains("not finite"));
  CHECK_THAT(r.out, !Contains("inf"));
  auto with_json = args;
  with_json.push_back("--json");
  r = run_blue(with_json);
  CHECK(r.code == 3);
  CHECK(error_object(r)["kind"] == "computation");
}

TEST_CASE("blue: every exit code (0-4) is stated in --help and in the README", "[tools][cli][docs]") {
  const Run r = run_blue({"--help"});
  CHECK(r.code == 0);
  for (const char* s : {"0 every check passes", "1 a check fails", "2 bad input", "3 a computation", "4 an internal error",
                        "\"error\""})
    CHECK_THAT(r.out, Contains(s));
  const std::string readme = read(fs::path(BLUE_SOURCE_DIR) / "README.md");
  for (const char* s : {"`0`", "`1`", "`2`", "`3`", "`4`"}) CHECK_THAT(readme, Contains(s));
  // tools/README.md documents the --json error object's keys.
  const std::string tools_readme = read(fs::path(BLUE_SOURCE_DIR) / "tools" / "README.md");
  for (const char* s : {"\"kind\"", "\"message\"", "\"exit_code\"", "\"did_you_mean\""})
    CHECK_THAT(tools_readme, Contains(s));
}

TEST_CASE("blue belt drive: a diameter of more than 100000 teeth is refused like a tooth count (a 1e10 m pulley "
          "printed -2147483648 teeth in mesh)",
          "[tools][cli][belt][errors]") {
  // XL pitch 5.08 mm: 100000 teeth = 161.7 m pitch diameter.
  Run r = run_blue({"belt", "drive", "--pitch", "XL", "--diameters", "1e10 m", "2e10 m", "--center", "1e11 m"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("--diameters D1") && Contains("more than 100000 teeth"));
  r = run_blue({"belt", "drive", "--pitch", "XL", "--diameters", "30 mm", "170 m", "--center", "400 m"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("--diameters D2"));
  r = run_blue({"belt", "drive", "--pitch", "XL", "--teeth", "15", "200000", "--center", "100 m"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("a tooth count must be a whole number"));
}

TEST_CASE("blue belt drive: a centre distance or belt at which the pulleys overlap is an input error naming "
          "the least centre distance",
          "[tools][cli][belt][closed-form]") {
  // XL (pitch 5.08 mm, pitch-line offset 0.254 mm), 15T and 20T: pitch diameters 24.2552 mm and
  // 32.3403 mm, outside diameters 23.7472 mm and 31.8323 mm; they touch at C = 27.7897 mm.
  Run r = run_blue({"belt", "drive", "--pitch", "XL", "--teeth", "15", "20", "--center", "5mm"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("--center = 5mm") && Contains("overlap") && Contains(">= 27.790 mm") &&
                        Contains("23.747 mm") && Contains("31.832 mm"));
  // Just above the limit it is a drive (clearance >= 0), exit 0.
  r = run_blue({"belt", "drive", "--pitch", "XL", "--teeth", "15", "20", "--center", "27.8 mm", "--json"});
  CHECK(r.code == 0);
  CHECK(nlohmann::json::parse(r.out)["clearance_mm"].get<double>() >= 0);
  // The same pulleys by diameter.
  r = run_blue({"belt", "drive", "--pitch", "XL", "--diameters", "24.255 mm", "32.34 mm", "--center", "20 mm"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("--center = 20 mm") && Contains(">= 27.78"));
  // A 50XL belt (127 mm) is shorter than the drive at C = 27.7897 mm:
  // L = 2C + pi (D1 + D2)/2 + (D2 - D1)^2/(4C) = 55.579 + 88.900 + 0.588 = 145.07 mm.
  r = run_blue({"belt", "drive", "--pitch", "XL", "--teeth", "15", "20", "--belt", "50XL"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("--belt = 50XL") && Contains("too short") && Contains(">= 145.0"));
}

TEST_CASE("blue shaft marin --table: the 11th edition's as-forged constants, the default stated in help and output",
          "[tools][cli][shaft][textbook]") {
  // Shigley 11th ed. Table 6-2 (as EES's Surface_factor documents): as-forged 1000 MPa, ka = 0.2921.
  Run r = run_blue({"shaft", "marin", "--sut", "1000 MPa", "--finish", "as-forged", "--table", "11th", "--json"});
  REQUIRE(r.code == 0);
  auto j = nlohmann::json::parse(r.out);
  CHECK(j["marin_table"] == "11th");
  CHECK(j["surface_a"] == 54.9);
  CHECK(j["surface_b"] == -0.758);
  CHECK(std::abs(j["ka"].get<double>() / 0.2921 - 1) < 5e-4);
  // Default: the 10th ed. (Shigley 9th ed. Example 6-3: machined 520 MPa, ka = 0.860; 4.51 x
  // 520^-0.265 = 0.8599 to four digits), stated.
  r = run_blue({"shaft", "marin", "--sut", "520 MPa", "--finish", "machined"});
  REQUIRE(r.code == 0);
  CHECK_THAT(r.out, Contains("ka 0.8599") && Contains("Shigley 10th ed. Table 6-2"));
  CHECK_THAT(run_blue({"shaft", "marin", "--help"}).out, Contains("default 10th"));
  CHECK_THAT(run_blue({"shaft", "section", "--help"}).out, Contains("--table") && Contains("default 10th"));
  r = run_blue({"shaft", "marin", "--sut", "520 MPa", "--finish", "machined", "--table", "12th"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("--table = 12th"));
}

TEST_CASE("blue shaft check: a shaft's marin_table chooses the Table 6-2 edition and the notes state it",
          "[tools][cli][shaft]") {
  const fs::path d = scratch("marin-table");
  const std::string text = blue::design::embedded_design_text();
  const std::string key = "    finish: ground";
  const auto at = text.find(key);
  REQUIRE(at != std::string::npos);
  auto with_table = [&](const std::string& table) {
    std::string t = text;
    t.insert(at + key.size(), std::string("\n    marin_table: ") + table);
    const fs::path p = d / ("design-" + table + ".yaml");
    std::ofstream(p) << t;
    return p.string();
  };
  auto notes_of = [](const Run& r) {
    std::string all;
    const auto j = nlohmann::json::parse(r.out);
    for (const auto& c : j["checks"])
      for (const auto& n : c["notes"]) all += n.get<std::string>() + "\n";
    return all + j["shafts"].dump();
  };
  const Run r10 = run_blue({"shaft", "check", "--json"});
  REQUIRE(r10.code <= 1);
  CHECK_THAT(notes_of(r10), Contains("Shigley 10th ed. Table 6-2"));
  const Run r11 = run_blue({"shaft", "check", with_table("11th"), "--json"});
  REQUIRE(r11.code <= 1);
  CHECK_THAT(notes_of(r11), Contains("Shigley 11th ed. Table 6-2") && Contains("1.380 (Sut/MPa)^-0.067"));
  const Run bad = run_blue({"shaft", "check", with_table("12th")});
  CHECK(bad.code == 2);
  CHECK_THAT(bad.err, Contains("marin_table") && Contains("12th"));
}

TEST_CASE("blue: an infill out of range is worded the same in the design file and on the command line",
          "[tools][cli][errors]") {
  const char* rule = "must be in (0, 1], i.e. (0, 100] %";
  // The design file (shin.infill, a fraction with Bound::fraction).
  const fs::path d = scratch("infill");
  std::string text = blue::design::embedded_design_text();
  const auto at = text.find("infill: 90 %");
  REQUIRE(at != std::string::npos);
  text.replace(at, std::string("infill: 90 %").size(), "infill: 150 %");
  std::ofstream(d / "design.yaml") << text;
  Run r = run_blue({"stress", "check", (d / "design.yaml").string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("150 %") && Contains(rule));
  // blue mass --infill.
  std::ofstream(d / "cube.stl") << "solid c\nendsolid c\n";
  r = run_blue({"mass", (d / "cube.stl").string(), "--material", "pla", "--infill", "150%"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains(rule));
}

TEST_CASE("tools/install-blue.sh: puts blue in PREFIX/bin, and again without harm", "[tools][setup]") {
  const fs::path prefix = scratch("prefix");
  const fs::path build = fs::path(BLUE_EXE).parent_path().parent_path();  // <build>/tools/blue
  const std::string cmd = quote((fs::path(BLUE_SOURCE_DIR) / "tools" / "install-blue.sh").string()) + " " +
                          quote(build.string()) + " " + quote(prefix.string()) + " >" +
                          quote((prefix / "log").string()) + " 2>&1";
  for (int i = 0; i < 2; ++i) {
    const int rc = std::system(cmd.c_str());
    INFO(read(prefix / "log"));
    REQUIRE(WIFEXITED(rc));
    REQUIRE(WEXITSTATUS(rc) == 0);
    CHECK_THAT(read(prefix / "log"), Contains("blue installed as " + (prefix / "bin" / "blue").string()));
  }
  const fs::path installed = prefix / "bin" / "blue";
  REQUIRE(fs::exists(installed));
  const fs::path out = prefix / "version";
  const int rc = std::system((quote(installed.string()) + " --version >" + quote(out.string())).c_str());
  CHECK(WEXITSTATUS(rc) == 0);
  CHECK_THAT(read(out), Contains("blue "));
}

TEST_CASE("blue check: bad --assumptions and --set inputs exit 2 before any stage runs, writing nothing",
          "[tools][cli][errors]") {
  const fs::path out = scratch("assumptions-out") / "review";
  Run r = run_blue({"check", "--assumptions-under", "transmission", "--out", out.string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("--assumptions-under needs --assumptions"));
  CHECK_THAT(r.err, !Contains("[1/"));  // no stage started
  CHECK_FALSE(fs::exists(out));
  r = run_blue({"check", "--assumptions", "--assumption-step", "80"});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("--assumption-step"));
  // A bench log the design names but the disk does not have: named with its design entry.
  const fs::path dir = scratch("missing-log");
  REQUIRE(run_blue({"init", (dir / "robot.yaml").string()}).code == 0);
  std::ofstream(dir / "robot.yaml", std::ios::app) << "\ntests:\n  - {log: nowhere.csv, joint: l_hip_flexion}\n";
  r = run_blue({"check", (dir / "robot.yaml").string(), "--out", out.string()});
  CHECK(r.code == 2);
  CHECK_THAT(r.err, Contains("tests[0].log") && Contains("nowhere.csv") && Contains("cannot open bench log"));
  CHECK_THAT(r.err, !Contains("[1/"));
  CHECK_FALSE(fs::exists(out));
}
