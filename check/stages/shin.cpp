// Stage "shin": the shin's strength and stiffness (topopt/fe/stress, analysis/shin/shin_checks):
// the optimized design and the solid domain under every load case, the design's own and the
// `from: dynamics` ones (analysis/shin/dynamics_cases) on the run's dynamics Model.
//   reads  shin, materials, bodies (where the shin sits in the stance leg); the topopt
//          stage's densities and the dynamics stage's robot and runs
//   writes Run::shin_stress
#include <cmath>

#include "analysis/shin/dynamics_cases.hpp"
#include "analysis/shin/shin_checks.hpp"
#include "analysis/shin/shin_problem.hpp"
#include "check/stages/stage.hpp"
#include "core/format.hpp"
#include "core/input_error.hpp"

namespace blue::check {
namespace {

void stage_shin(Context& ctx, StageRecord& rec) {
  if (!ctx.design.shin) return skip(rec, "the design has no shin: section");
  if (!ctx.results().topopt) return skip(rec, "no topology-optimization result");
  const topopt::SimpResult& t = *ctx.results().topopt;
  analysis::ShinSpec spec = *ctx.design.shin;
  std::vector<std::string> sources(spec.load_cases.size(), "design");
  {
    // Both stances: the mirrored runs load the fixed shin as the other leg's shin is loaded in
    // the original runs (its mirror image, for a mirror-symmetric robot).
    std::vector<dynamics::TrajectoryRun> runs;
    if (ctx.run.motors) {
      runs = ctx.run.motors->runs;
      runs.insert(runs.end(), ctx.run.motors->mirrored_runs.begin(), ctx.run.motors->mirrored_runs.end());
    }
    std::vector<std::string> notes;
    analysis::fill_dynamics_cases(spec, ctx.run.robot ? &ctx.run.robot->model : nullptr, runs,
                                  ctx.design.bodies ? &*ctx.design.bodies : nullptr, sources, notes);
    for (const std::string& n : notes) ctx.note(rec.key, n);
  }
  const bool three_d = t.grid.is3d();
  const topopt::Problem problem = analysis::shin_problem(spec, three_d);
  if (problem.grid.element_count() != t.grid.element_count())
    throw ComputationError("shin stress: the check grid differs from the optimized one");
  // The design's cases, analysed beside the mass and dynamics stages (or here, if not started).
  ShinDesignStress ds = ctx.shin_design.valid() ? ctx.shin_design.get()
                                                : analyse_shin_design_cases(*ctx.design.shin, t.options, t.xPhys, three_d);
  for (std::size_t l = 0; l < ds.cases; ++l)
    if (l >= problem.load_cases.size() || problem.load_cases[l].name != ds.names[l])
      throw ComputationError("shin stress: the design's load cases are not the first cases of the check");
  ShinStressResult sr;
  sr.optimized = std::move(ds.optimized);
  sr.solid = std::move(ds.solid);
  // Then the `from: dynamics` cases, appended in problem order (as one analysis of all cases).
  if (problem.load_cases.size() > ds.cases) {
    topopt::Problem later = problem;
    later.load_cases.erase(later.load_cases.begin(), later.load_cases.begin() + static_cast<std::ptrdiff_t>(ds.cases));
    topopt::StressOptions so;
    so.penal = t.options.penal;
    topopt::append_load_cases(sr.optimized, topopt::analyse_stress(later, t.xPhys, so));
    topopt::append_load_cases(sr.solid, topopt::analyse_stress(later, ds.solid_xPhys, so));
  }
  sr.cases = spec.load_cases;
  sr.sources = sources;
  const double Ve = three_d ? std::pow(problem.grid.h, 3) : problem.grid.h * problem.grid.h * spec.thickness;
  sr.optimized_volume = t.xPhys.sum() * Ve;
  sr.solid_volume = ds.solid_xPhys.sum() * Ve;
  sr.optimized_mass = sr.optimized_volume * spec.material.density * spec.infill;
  sr.solid_mass = sr.solid_volume * spec.material.density * spec.infill;
  sr.model = std::string(three_d ? "3D hexahedral " : "2D plane stress ") + std::to_string(problem.grid.nelx) + " x " +
             std::to_string(problem.grid.nely) + (three_d ? " x " + std::to_string(problem.grid.nelz) : std::string()) +
             " elements (" + format_quantity(problem.grid.h * 1e3, "mm") + "), " + sr.optimized.interpolation;
  auto structure = [&](const topopt::StressAnalysis& st, double volume) {
    analysis::ShinStructure s;
    for (const topopt::LoadCaseStress& c : st.cases)
      s.cases.push_back({c.name, c.max_von_mises, c.max_von_mises_at.x(), c.max_von_mises_at.y(),
                         three_d ? c.max_von_mises_at.z() : NAN, c.load_displacement, c.max_displacement});
    s.volume = volume;
    s.model = sr.model;
    return s;
  };
  add_checks(ctx.results(), rec,
             analysis::check_shin_structure(spec, structure(sr.optimized, sr.optimized_volume),
                                            structure(sr.solid, sr.solid_volume)));
  rec.detail = std::to_string(sr.optimized.cases.size()) + " load cases, max von Mises " +
               format_quantity(sr.optimized.max_von_mises / 1e6, "MPa", 4) + " (" + sr.optimized.governing_case +
               "), solid " + format_quantity(sr.solid.max_von_mises / 1e6, "MPa", 4) + ", mass " +
               format_quantity(sr.optimized_mass * 1e3, "g", 4) + " vs " + format_quantity(sr.solid_mass * 1e3, "g", 4);
  ctx.results().shin_stress = std::move(sr);
}

}  // namespace

const Stage kShinStage{"shin", "Shin strength and stiffness (optimized and solid, every load case)",
                       /*reads=*/{"shin", "materials", "bodies"}, /*after=*/{"topopt", "dynamics"}, stage_shin,
                       /*writes=*/[](const Run& from, Run& to) { to.shin_stress = from.shin_stress; }};

}  // namespace blue::check
