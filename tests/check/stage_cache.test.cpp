// Stage results cached by their inputs (check/stage_cache.hpp): a stage whose declared inputs
// are unchanged is taken from the cache, with the same checks as running it; a change reaches
// exactly the stages that read it; a cache folder serves a later run.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include <unistd.h>

#include "analysis/design/design.hpp"
#include "check/pipeline.hpp"
#include "check/simp_store.hpp"
#include "check/stage_cache.hpp"
#include "reports/results.hpp"

using namespace blue;

namespace {

bool reused(const check::Run& r, const std::string& stage) {
  const check::StageRecord* s = r.stage(stage);
  REQUIRE(s != nullptr);
  return s->reused;
}

// What a run found: its checks, notes and stage records, as results.json writes them, without
// the stage timings (the typed sections carry wall times of their own).
nlohmann::json comparable(const check::Run& r) {
  const nlohmann::json j = reports::to_json(r);
  nlohmann::json stages = j["stages"];
  for (auto& s : stages) s.erase("seconds");
  return {{"checks", j["checks"]}, {"notes", j["notes"]}, {"stages", stages}, {"verdict", j["verdict"]}};
}

// A quiet run on `cache`.
check::Options cached(check::StageCache& cache) {
  check::Options o;
  o.quiet = true;
  o.cache = &cache;
  return o;
}

}  // namespace

TEST_CASE("stage cache: a second run of the same design takes every stage from the cache, with the same results",
          "[check][cache][regression]") {
  const design::Design d = design::load_embedded_design();
  check::StageCache cache;
  const check::Options o = cached(cache);
  const check::Run first = check::run_check(d, o);
  for (const check::StageRecord& s : first.stages) CHECK_FALSE(s.reused);
  const check::Run second = check::run_check(d, o);
  for (const check::StageRecord& s : second.stages) CHECK(s.reused);
  CHECK(comparable(second) == comparable(first));
  // And the same as a run without any cache.
  check::Options plain;
  plain.quiet = true;
  CHECK(comparable(check::run_check(d, plain)) == comparable(first));
}

TEST_CASE("stage cache: a full run with store_full_outputs = false leaves only the stages that do not depend on "
          "the run's kind (topopt, shin_mesh, mass, bench), and a second run takes those with the same results",
          "[check][cache][regression]") {
  // blue check's own setting (its later runs on the cache are checks-only): gait reads
  // options.checks_only, the dynamics reads it and the gait, the later stages read the dynamics.
  const design::Design d = design::load_embedded_design();
  check::StageCache cache;
  check::Options o = cached(cache);
  o.store_full_outputs = false;
  const check::Run first = check::run_check(d, o);
  const check::Run second = check::run_check(d, o);
  for (const char* s : {"topopt", "shin_mesh", "mass", "bench"}) {
    INFO(s);
    CHECK(reused(second, s));
  }
  for (const char* s : {"gait", "dynamics", "transmission", "shin", "urdf"}) {
    INFO(s);
    CHECK_FALSE(reused(second, s));
  }
  CHECK(comparable(second) == comparable(first));
  // A checks-only run after it takes the same early stages (what the fragile study reads).
  check::Options c = o;
  c.checks_only = true;
  const check::Run only = check::run_check(d, c);
  for (const char* s : {"topopt", "shin_mesh", "mass", "bench"}) {
    INFO(s);
    CHECK(reused(only, s));
  }
}

TEST_CASE("stage cache: an input-power change re-runs the transmission stage only, a shin change re-runs the shin "
          "optimization and everything after it",
          "[check][cache][regression]") {
  const design::Design d = design::load_embedded_design();
  check::StageCache cache;
  const check::Options o = cached(cache);
  (void)check::run_check(d, o);
  const design::Design wider = design::load_embedded_design({{"transmission.input_power", "9 W"}});
  const check::Run w = check::run_check(wider, o);
  for (const char* s : {"topopt", "shin_mesh", "mass", "bench", "dynamics", "shin", "urdf"}) CHECK(reused(w, s));
  CHECK_FALSE(reused(w, "transmission"));
  // The same checks as a run of that design without a cache.
  check::Options plain;
  plain.quiet = true;
  CHECK(comparable(w) == comparable(check::run_check(wider, plain)));

  const design::Design thinner = design::load_embedded_design({{"shin.volume_fraction", "0.35"}});
  const check::Run t = check::run_check(thinner, o);
  CHECK_FALSE(reused(t, "topopt"));
  CHECK_FALSE(reused(t, "mass"));  // the shin's mesh is an input of the mass properties
}

TEST_CASE("stage cache: a moved femur length re-runs the bodies and the dynamics but not the shin optimization, "
          "whose sections never mention it, and a moved shin length re-runs it",
          "[check][cache][regression]") {
  const design::Design d = design::load_embedded_design();
  check::StageCache cache;
  const check::Options o = cached(cache);
  (void)check::run_check(d, o);
  const design::Design longer = design::load_embedded_design({{"robot.dimensions.femur", "0.22 m"}});
  const check::Run f = check::run_check(longer, o);
  CHECK(reused(f, "topopt"));
  CHECK(reused(f, "shin_mesh"));
  CHECK_FALSE(reused(f, "mass"));
  CHECK_FALSE(reused(f, "dynamics"));
  check::Options plain;
  plain.quiet = true;
  CHECK(comparable(f) == comparable(check::run_check(longer, plain)));
  // The shin's domain is written from robot.dimensions.shin: its optimization runs again.
  const design::Design shin = design::load_embedded_design({{"robot.dimensions.shin", "0.21 m"}});
  CHECK_FALSE(reused(check::run_check(shin, o), "topopt"));
}

TEST_CASE("checks-only run: on BLUE (point feet, every demand from the motions) the same checks as a full run, "
          "without the reference trajectories' simulations",
          "[check][cache][regression]") {
  const design::Design d = design::load_embedded_design();
  check::Options full;
  full.quiet = true;
  const check::Run a = check::run_check(d, full);
  check::Options only = full;
  only.checks_only = true;
  const check::Run b = check::run_check(d, only);
  REQUIRE(a.checks.size() == b.checks.size());
  for (std::size_t i = 0; i < a.checks.size(); ++i) {
    INFO(a.checks[i].id);
    CHECK(b.checks[i].id == a.checks[i].id);
    CHECK(b.checks[i].verdict == a.checks[i].verdict);
    CHECK((b.checks[i].value == a.checks[i].value || (std::isnan(a.checks[i].value) && std::isnan(b.checks[i].value))));
    CHECK((b.checks[i].limit == a.checks[i].limit || (std::isnan(a.checks[i].limit) && std::isnan(b.checks[i].limit))));
  }
  REQUIRE(a.motors);
  REQUIRE(b.motors);
  CHECK_FALSE(a.motors->runs.empty());
  CHECK(b.motors->runs.empty());
  CHECK(b.motors->mirrored_runs.empty());
  // A clamped stance foot keeps its tracking checks, which rest on the simulations: they run.
  std::string text = d.text;
  const std::string point = "contact: point, friction: 0.6";
  REQUIRE(text.find(point) != std::string::npos);
  text.replace(text.find(point), point.size(), "contact: clamped");  // the right (stance) foot
  const design::Design clamped = design::load_design_text(text, d.source_file);
  const check::Run c = check::run_check(clamped, only);
  REQUIRE(c.motors);
  CHECK_FALSE(c.motors->runs.empty());
}

TEST_CASE("stage cache: a cache folder gives a later run the shin optimization, the same result as computing it",
          "[check][cache][regression]") {
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("blue-stage-cache-" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  const design::Design d = design::load_embedded_design();
  check::Options o;
  o.quiet = true;
  nlohmann::json first;
  {
    check::StageCache cache(8, dir.string());
    o.cache = &cache;
    first = comparable(check::run_check(d, o));
  }
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.path().extension() == ".json";
  CHECK(files == 2);  // the shin optimization's document and the gait walk's solution (gait stage)
  check::StageCache later(8, dir.string());  // a new process: nothing in memory
  o.cache = &later;
  CHECK(comparable(check::run_check(d, o)) == first);
  std::filesystem::remove_all(dir);
}

TEST_CASE("simp_store: a shin optimization's document reads back to the same result", "[check][cache][closed-form]") {
  topopt::SimpResult r;
  r.problem = "shin";
  r.grid.nelx = 2;
  r.grid.nely = 3;
  r.grid.h = 1e-3;
  r.thickness = 5e-3;
  r.xPhys = Eigen::VectorXd::LinSpaced(6, 0.1, 0.9);
  r.passive = {0, 1, -1, 0, 0, 0};
  r.compliance = 1.0 / 3.0;
  r.iterations = 2;
  r.converged = true;
  r.volume_fraction = 0.5;
  r.history = {{1, 2.5, 0.5, 0.2, NAN, 0.01, 0}, {2, 1.0 / 3.0, 0.5, 0.005, NAN, 0.01, 0}};
  r.notes = {"a note"};
  topopt::SimpOptions o;
  o.volfrac = 0.5;
  const std::optional<topopt::SimpResult> back = check::simp_from_json(check::simp_to_json(r), o);
  REQUIRE(back);
  CHECK(back->xPhys == r.xPhys);
  CHECK(back->passive == r.passive);
  CHECK(back->compliance == r.compliance);  // round-trip precision: bit for bit
  CHECK(back->history.size() == 2);
  CHECK(std::isnan(back->history[0].beta));
  CHECK(back->history[1].compliance == r.history[1].compliance);
  CHECK(back->notes == r.notes);
  CHECK(back->options.volfrac == 0.5);
  // A document of another layout is a miss, not an error.
  nlohmann::json other = check::simp_to_json(r);
  other["layout"] = 99;
  CHECK_FALSE(check::simp_from_json(other, o));
  other.erase("layout");
  CHECK_FALSE(check::simp_from_json(other, o));
}
