// Stage "shin": the shin's strength and stiffness (topopt/fe/stress, analysis/shin/shin_checks):
// the optimized design and the solid domain under every load case, the design's own and the
// `from: dynamics` ones (analysis/shin/dynamics_cases) on the run's dynamics Model.
//   reads  shin, materials, bodies (where the shin sits in the stance leg); the topopt
//          stage's densities and the dynamics stage's robot and runs
//   writes Run::shin_stress
#include <algorithm>
#include <cmath>
#include <map>

#include <fmt/format.h>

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
  for (const std::string& w : analysis::shin_plausibility_warnings(spec)) ctx.note(rec.key, w);
  std::vector<std::string> sources(spec.load_cases.size(), "design");
  std::map<std::string, Check::GoverningLoad> governing;  // per `from: dynamics` case: its load
  {
    std::vector<std::string> notes;
    // The robot as it stands: the motions on its own feet, when the design has them.
    analysis::StanceMotions stance;
    if (ctx.run.motions && ctx.run.robot && ctx.design.dynamics && ctx.design.dynamics->contacts) {
      const dynamics::DynamicsSpec& ds = *ctx.design.dynamics;
      const dynamics::Model& chain = ctx.run.robot->model;
      for (std::size_t f = 0; f < ds.contacts->feet.size(); ++f)
        if (ds.contacts->feet[f].body == ds.robot.base_body) {
          stance.foot = static_cast<int>(f);
          stance.p_foot_0 = ds.contacts->feet[f].position;
        }
      for (std::size_t b = 0; b < chain.body_names.size(); ++b)
        if (chain.body_names[b] == ds.contacts->root_body) stance.root_frame = static_cast<int>(b) + 1;
      stance.motions = &*ctx.run.motions;
      stance.knee_capacity = dynamics::stall_joint_torque(ctx.run.robot->actuators.front());
    }
    // The runs give the cases only when the motions do not (fill_dynamics_cases' rule): copied
    // only then. Both stances: the mirrored runs load the fixed shin as the other leg's shin is
    // loaded in the original runs (its mirror image, for a mirror-symmetric robot).
    std::vector<dynamics::TrajectoryRun> runs;
    const bool on_motions = stance.motions && !stance.motions->empty() && stance.foot >= 0;
    if (ctx.run.motors && !on_motions) {
      runs = ctx.run.motors->runs;
      runs.insert(runs.end(), ctx.run.motors->mirrored_runs.begin(), ctx.run.motors->mirrored_runs.end());
    }
    analysis::fill_dynamics_cases(spec, ctx.run.robot ? &ctx.run.robot->model : nullptr, runs, stance,
                                  ctx.design.bodies ? &*ctx.design.bodies : nullptr, sources, notes, governing);
    for (const std::string& n : notes) ctx.note(rec.key, n);
  }
  const bool three_d = t.grid.is3d();
  const topopt::Problem problem = analysis::shin_problem(spec, three_d);
  if (problem.grid.element_count() != t.grid.element_count())
    throw ComputationError("shin stress: the check grid differs from the optimized one");
  // The design's cases, analysed beside the mass and dynamics stages (or here, if not started);
  // they depend on the topopt stage's inputs only, so the cache keeps them under its hash.
  const std::string memo_key = "shin design cases " + ctx.hash_of("topopt");
  std::shared_ptr<const ShinDesignStress> memo =
      ctx.options.cache ? std::static_pointer_cast<const ShinDesignStress>(ctx.options.cache->find_memo(memo_key)) : nullptr;
  if (ctx.shin_design.valid()) {
    ShinDesignStress fresh = ctx.shin_design.get();  // taken even when the memo answers: the task ends here
    if (!memo) memo = std::make_shared<const ShinDesignStress>(std::move(fresh));
  }
  if (!memo) memo = std::make_shared<const ShinDesignStress>(analyse_shin_design_cases(*ctx.design.shin, t.options, t.xPhys, three_d));
  if (ctx.options.cache) ctx.options.cache->store_memo(memo_key, memo);
  ShinDesignStress ds = *memo;
  for (std::size_t l = 0; l < ds.cases; ++l)
    if (l >= problem.load_cases.size() || problem.load_cases[l].name != ds.names[l])
      throw ComputationError("shin stress: the design's load cases are not the first cases of the check");
  ShinStressResult sr;
  sr.optimized = std::move(ds.optimized);
  sr.solid = std::move(ds.solid);
  // Then the `from: dynamics` cases, appended in problem order (as one analysis of all cases).
  // They depend on the topopt stage's inputs and on the cases' own numbers only: the cache
  // keeps them under both, so a run whose motions load the shin as before (a moved motor or
  // trajectory value) does not solve them again.
  if (problem.load_cases.size() > ds.cases) {
    std::string key = "shin dynamics cases " + ctx.hash_of("topopt");
    for (std::size_t l = ds.cases; l < spec.load_cases.size(); ++l) {
      const analysis::ShinLoadCase& c = spec.load_cases[l];
      key += fmt::format("\n{} {} {:a} {:a} {:a} {:a} {:a} {:a}", c.name, c.hole, c.force, c.direction_x, c.direction_y,
                         c.direction_z, c.moment, c.weight);
    }
    using Pair = std::pair<topopt::StressAnalysis, topopt::StressAnalysis>;  // optimized, solid
    std::shared_ptr<const Pair> later_stress =
        ctx.options.cache ? std::static_pointer_cast<const Pair>(ctx.options.cache->find_memo(key)) : nullptr;
    if (!later_stress) {
      topopt::Problem later = problem;
      later.load_cases.erase(later.load_cases.begin(), later.load_cases.begin() + static_cast<std::ptrdiff_t>(ds.cases));
      topopt::StressOptions so;
      so.penal = t.options.penal;
      later_stress = std::make_shared<const Pair>(topopt::analyse_stress(later, t.xPhys, so),
                                                  topopt::analyse_stress(later, ds.solid_xPhys, so));
      if (ctx.options.cache) ctx.options.cache->store_memo(key, later_stress);
    }
    Pair copy = *later_stress;
    topopt::append_load_cases(sr.optimized, std::move(copy.first));
    topopt::append_load_cases(sr.solid, std::move(copy.second));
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
                         three_d ? c.max_von_mises_at.z() : NAN, c.load_displacement, c.max_displacement,
                         c.max_load_point_displacement, c.compliance});
    s.volume = volume;
    s.model = sr.model;
    return s;
  };
  std::vector<Check> checks = analysis::check_shin_structure(spec, structure(sr.optimized, sr.optimized_volume),
                                                             structure(sr.solid, sr.solid_volume));
  // A check governed by a `from: dynamics` case carries that case's load (one rule).
  for (Check& c : checks)
    for (const auto& [name, g] : governing)
      if (std::find(c.notes.begin(), c.notes.end(), "governing load case '" + name + "'") != c.notes.end()) {
        c.governing_load = g;
        c.load_case = "motion " + g.motion + ", phase " + std::to_string(g.phase) + " (" + g.phase_contacts + "), t = " +
                      format_number(g.time, 4) + " s";
        if (g.capped) c.notes.push_back("the stance wrench is capped at what the knee actuator delivers");
      }
  add_checks(ctx.results(), rec, checks);
  rec.detail = std::to_string(sr.optimized.cases.size()) + " load cases, max von Mises " +
               format_quantity(sr.optimized.max_von_mises / 1e6, "MPa", 4) + " (" + sr.optimized.governing_case +
               "), solid " + format_quantity(sr.solid.max_von_mises / 1e6, "MPa", 4) + ", mass " +
               format_quantity(sr.optimized_mass * 1e3, "g", 4) + " vs " + format_quantity(sr.solid_mass * 1e3, "g", 4);
  ctx.results().shin_stress = std::move(sr);
}

}  // namespace

const Stage kShinStage{"shin", "Shin strength and stiffness (optimized and solid, every load case)",
                       /*reads=*/{"shin", "materials", "bodies"}, /*after=*/{"topopt", "dynamics"}, stage_shin,
                       /*writes=*/[](const Run& from, Run& to) { to.shin_stress = from.shin_stress; },
    /*applies=*/has_shin};

}  // namespace blue::check
