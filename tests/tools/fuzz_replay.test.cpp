// Replays every checked-in fuzz input — the seed corpora (tools/fuzz/corpus/TARGET), every crash
// or leak ever found (tools/fuzz/crashes/TARGET, kept as regression inputs) and the shared test
// meshes — through the same entry points the libFuzzer targets use (tools/fuzz/
// fuzz_entry_points.hpp). Each input must be accepted or refused with blue::InputError: any
// other exception fails the test (a crash fails the whole executable, which CTest reports).
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tools/fuzz/fuzz_entry_points.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<fs::path> files_in(const fs::path& dir) {
  std::vector<fs::path> out;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().filename().string()[0] != '.' && e.path().filename() != "README.md")
      out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

const blue::fuzz::Target& target(const std::string& name) {
  for (const auto& t : blue::fuzz::targets())
    if (name == t.name) return t;
  FAIL("no fuzz target " << name);
  throw;  // unreachable
}

// Replays corpus + crashes (+ extra) of one target; returns how many inputs ran.
std::size_t replay(const std::string& name, const std::vector<fs::path>& extra = {}) {
  const fs::path fuzz = fs::path(BLUE_SOURCE_DIR) / "tools" / "fuzz";
  std::vector<fs::path> inputs = files_in(fuzz / "corpus" / name);
  const std::size_t seeds = inputs.size();
  for (const auto& p : files_in(fuzz / "crashes" / name)) inputs.push_back(p);
  for (const auto& p : extra) inputs.push_back(p);
  CHECK(seeds >= 5);  // the seed corpus is checked in
  const auto& t = target(name);
  for (const auto& p : inputs) {
    INFO("fuzz target " << name << ", input " << p.string());
    const std::string bytes = slurp(p);
    CHECK_NOTHROW(t.run(bytes));
  }
  return inputs.size();
}

std::vector<fs::path> shared_meshes() { return files_in(fs::path(BLUE_SHARED_DIR) / "testdata" / "meshes"); }

}  // namespace

TEST_CASE("fuzz replay: unit parser accepts or refuses every corpus and crash input with InputError",
          "[tools][fuzz][regression]") {
  CHECK(replay("units") > 0);
}

TEST_CASE("fuzz replay: design loader accepts or refuses every corpus and crash input with InputError",
          "[tools][fuzz][regression]") {
  CHECK(replay("design", {fs::path(BLUE_SOURCE_DIR) / "analysis" / "design" / "blue.yaml"}) > 0);
}

TEST_CASE("fuzz replay: binary STL reader accepts or refuses every corpus and crash input with InputError",
          "[tools][fuzz][regression]") {
  CHECK(replay("stl_binary", shared_meshes()) > 0);
}

TEST_CASE("fuzz replay: STL file reader accepts or refuses every corpus and crash input with InputError",
          "[tools][fuzz][regression]") {
  CHECK(replay("stl_ascii", shared_meshes()) > 0);
}

TEST_CASE("fuzz replay: mesh reader (all formats) accepts or refuses every corpus and crash input with InputError",
          "[tools][fuzz][regression]") {
  CHECK(replay("mesh", shared_meshes()) > 0);
}

TEST_CASE("fuzz replay: expression parser accepts or refuses every corpus and crash input with InputError",
          "[tools][fuzz][regression]") {
  CHECK(replay("expression") > 0);
}

TEST_CASE("fuzz replay: bench-log reader accepts or refuses every corpus and crash input with InputError",
          "[tools][fuzz][regression]") {
  CHECK(replay("bench_log") > 0);
}

TEST_CASE("fuzz replay: the harness reports a non-InputError failure", "[tools][fuzz]") {
  // The entry points must let anything but InputError escape, or the fuzzers could not find it.
  CHECK_THROWS_AS(blue::fuzz::fuzz_violation("test"), std::logic_error);
}
