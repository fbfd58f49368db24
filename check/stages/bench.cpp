// Stage "bench": every log of the design's `tests:` overlaid on the simulated bench test (the
// mass stage's inertias) and fitted (analysis/identify); the values of `apply: true` entries
// go to the motor verdict (stage "dynamics").
//   reads  tests, robot, motor, driver, control, environment, the stages' tooth counts and
//          efficiencies (the belt reduction and η), the design file's folder (log paths); the mass stage's bodies
//   writes Run::bench
#include <filesystem>

#include "analysis/identify/bench_tests.hpp"
#include "analysis/identify/fit.hpp"
#include "check/design_inputs.hpp"
#include "check/stages/stage.hpp"
#include "core/input_error.hpp"

namespace blue::check {
namespace {

void stage_bench(Context& ctx, StageRecord& rec) {
  const design::Design& d = ctx.design;
  if (d.tests.empty()) return skip(rec, "the design has no tests: section (bench logs of the built robot)");
  const auto in = inertials(ctx);
  identify::BenchTestsResult b;
  for (const identify::BenchTestSpec& spec : d.tests) {
    identify::BenchTestResult t{spec, identify::resolve_log_path(spec, d.source_file), {}};
    try {
      t.fit = fit_bench_log(d, {t.log_path, spec.joint, spec.parameters}, {}, in ? &*in : nullptr);
    } catch (const InputError& e) {
      throw InputError(spec.where + ".log: " + e.what());
    }
    const identify::FitResult& r = t.fit.result;
    const std::string from = std::filesystem::path(spec.log).filename().string() + " (" + spec.joint + ")";
    for (const identify::Estimate& e : r.estimates) {
      if (!spec.apply) continue;
      const std::string path = identify::design_path(e.parameter);
      if (!e.excited) {
        ctx.note(rec.key, "bench test " + from + ": " + identify::parameter_name(e.parameter) +
                              " not identified by the log; the motor verdict keeps the design's " + path);
        continue;
      }
      b.applied.push_back({path, e.parameter, e.design, e.value, e.std, from});
    }
    ctx.note(rec.key, "bench test " + from + ": " + identify::bench_summary(r));
    b.tests.push_back(std::move(t));
  }
  rec.detail = std::to_string(b.tests.size()) + (b.tests.size() == 1 ? " log" : " logs") +
               (b.applied.empty() ? ", the motor verdict uses the design's values"
                                  : ", " + std::to_string(b.applied.size()) + " fitted values for the motor verdict");
  ctx.results().bench = std::move(b);
}

}  // namespace

const Stage kBenchStage{"bench", "Bench tests: logs overlaid on the simulated bench test, parameters fitted",
                        /*reads=*/{"tests", "robot", "motor", "driver", "control", "environment",
                                   "transmission.stages.*.driver_teeth", "transmission.stages.*.driven_teeth",
                                   "transmission.stages.*.efficiency", "file"},
                        /*after=*/{"mass"}, stage_bench,
                        /*writes=*/[](const Run& from, Run& to) { to.bench = from.bench; }};

}  // namespace blue::check
