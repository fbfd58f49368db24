// The `blue check` pipeline: see pipeline.hpp. Each stage is one function below, in run
// order; run_pipeline() times it, prints its progress line and records it in the Results.
#include "tools/cli/pipeline.hpp"

#include "reports/input_sources.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <future>
#include <optional>

#include "core/atomic_file.hpp"
#include "analysis/belt/belt_checks.hpp"
#include "analysis/dynamics/mjcf.hpp"
#include "analysis/dynamics/motors.hpp"
#include "analysis/dynamics/urdf.hpp"
#include "analysis/identify/fit.hpp"
#include "core/input_error.hpp"
#include "analysis/loads/actuator_loads.hpp"
#include "analysis/loads/stance_loads.hpp"
#include "analysis/shin/shin_checks.hpp"
#include "analysis/mass/bodies.hpp"
#include "analysis/mass/link_fit.hpp"
#include "meshes/io/read_mesh.hpp"
#include "meshes/io/write_stl.hpp"
#include "meshes/isosurface/density_isosurface.hpp"
#include "reports/views.hpp"
#include "tools/cli/cli.hpp"
#include "topopt/fe/stress.hpp"
#include "analysis/shin/shin_problem.hpp"
#include "topopt/simp.hpp"

namespace blue::cli {
namespace {

// Iteration caps of the shin optimization in `blue check` (fast by default; `blue topopt`
// runs to convergence).
constexpr int kMaxIterations2d = 200;
constexpr int kMaxIterations3d = 60;

// The shin's stresses under the design's own load cases, for the optimized and the solid
// shin: they need only the optimization's densities, so they run beside the mass and dynamics
// stages; the shin stage adds the `from: dynamics` cases once the dynamics has found them.
struct ShinDesignStress {
  std::size_t cases = 0;              // load cases of the design's shin problem (as optimized)
  std::vector<std::string> names;     // their names, in problem order
  Eigen::VectorXd solid_xPhys;        // the solid domain, holes void
  topopt::StressAnalysis optimized, solid;
};

// Everything a stage may read or add to: the design, the options, the Results being filled,
// the artifacts, and the typed outputs of earlier stages (held in the Results). `shin_design`
// is the one piece of work that runs beside the stages (started by the topopt stage, taken by
// the shin stage); nothing it computes is printed or recorded until the shin stage takes it.
struct Context {
  const design::Design& design;
  const PipelineOptions& options;
  PipelineOutput& out;
  std::future<ShinDesignStress> shin_design{};
  reports::Results& results() { return out.results; }
  void note(const std::string& stage, const std::string& text) { out.results.notes.push_back({stage, text}); }
};

// A stage: its key (JSON section), its title, and the function that runs it. The function
// returns the one-line detail shown in the stage table, or throws. It sets the record's
// status to skipped (with the reason in detail) when it cannot run on this design.
struct Stage {
  const char* key;
  const char* title;
  void (*run)(Context&, reports::StageRecord&);
  /// Whether the stage exists for this design at all (nullptr: always); a stage that does not
  /// apply (the shin's, for a design without a shin) is neither run nor listed.
  bool (*applies)(const design::Design&) = nullptr;
};

bool has_shin(const design::Design& d) { return d.shin.has_value(); }

// ---------------------------------------------------------------------------------------
// Stages, in run order. Each takes what it needs from the Design and from the typed results
// of the stages before it (held in the Results), and adds its checks, notes and result.

void skip(reports::StageRecord& rec, const std::string& why) {
  rec.status = reports::StageStatus::skipped;
  rec.detail = why;
}

// Adds each note once per stage (a module's notes may repeat its inputs' notes).
void add_notes(Context& ctx, const std::string& stage, const std::vector<std::string>& notes) {
  for (const std::string& n : notes) {
    const auto& all = ctx.results().notes;
    if (std::none_of(all.begin(), all.end(), [&](const reports::Note& o) { return o.stage == stage && o.text == n; }))
      ctx.note(stage, n);
  }
}

// 5) Belt stages, table, requirements, shafts and printed parts (analysis/belt), on the loads
//    from the dynamics (analysis/loads).
void stage_transmission(Context& ctx, reports::StageRecord& rec) {
  if (!ctx.design.transmission) return skip(rec, "the design has no transmission: section");
  // The loads flow from the dynamics: its peak demand and the actuator's own limit.
  std::optional<loads::ActuatorLoads> loads;
  if (ctx.results().motors && !ctx.results().motors->actuators.empty())
    loads = loads::actuator_loads_from(*ctx.results().motors);
  else
    ctx.note(rec.key, "no dynamics result: belts, shafts and printed parts are checked on the design's operating point");
  belt::TransmissionResult t = belt::run_transmission_checks(ctx.design, loads ? &*loads : nullptr);
  if (!ctx.design.transmission->has_operating_table()) rec.title = "Belt stages, requirements, shafts and printed parts";
  reports::add_checks(ctx.results(), rec, t.checks);
  add_notes(ctx, rec.key, t.notes);
  if (t.transmission_shaft) add_notes(ctx, rec.key, t.transmission_shaft->notes);
  if (t.internal_shaft) add_notes(ctx, rec.key, t.internal_shaft->notes);
  rec.detail = std::to_string(t.stages.size()) + " belt stages, governing load: " +
               t.load_cases[t.governing_case].name + ", overall ratio " +
               reports::format_number(t.overall_ratio, 4) + ", " +
               (t.rows.empty() ? std::string() : std::to_string(t.rows.size()) + " table rows, ") +
               std::to_string(t.checks.size()) + " checks";
  ctx.results().transmission = std::move(t);
}

// The solid shin's densities: the uniform design at volume fraction 1 (holes void, rings
// solid) through the optimization's filters, without the overhang control.
Eigen::VectorXd solid_densities(const topopt::Problem& problem, const topopt::SimpOptions& optimized_with) {
  topopt::SimpOptions o = optimized_with;
  o.volfrac = 1.0;
  o.max_iterations = 0;  // the uniform design itself
  o.build_direction.clear();
  return topopt::run_simp(problem, o).xPhys;
}

// Stresses of the optimized (xPhys) and the solid shin under the design's own load cases.
ShinDesignStress analyse_shin_design_cases(const analysis::ShinSpec& spec, const topopt::SimpOptions& options,
                                           const Eigen::VectorXd& xPhys, bool three_d) {
  const topopt::Problem problem = analysis::shin_problem(spec, three_d);
  ShinDesignStress d;
  d.cases = problem.load_cases.size();
  for (const topopt::LoadCase& c : problem.load_cases) d.names.push_back(c.name);
  d.solid_xPhys = solid_densities(problem, options);
  topopt::StressOptions so;
  so.penal = options.penal;
  d.optimized = topopt::analyse_stress(problem, xPhys, so);
  d.solid = topopt::analyse_stress(problem, d.solid_xPhys, so);
  return d;
}

// 1) The shin topology optimization (topopt, shin problem from the design).
void stage_topopt(Context& ctx, reports::StageRecord& rec) {
  if (!ctx.design.shin) return skip(rec, "the design has no shin: section");
  const analysis::ShinSpec& spec = *ctx.design.shin;
  const bool three_d = ctx.options.topopt == TopoptMode::three_d;
  const topopt::Problem problem = analysis::shin_problem(spec, three_d);
  // As `blue topopt --problem shin`, with the design's printability controls (minimum member,
  // build direction).
  std::vector<std::string> print_notes;
  topopt::SimpOptions o = analysis::shin_simp_options(spec, problem, /*printable=*/true, &print_notes);
  o.max_iterations = three_d ? kMaxIterations3d : kMaxIterations2d;
  const bool quiet = ctx.options.quiet;
  int last_reported = 0;
  const bool reuse = ctx.options.reuse && ctx.options.reuse->topopt;
  topopt::SimpResult r = reuse ? *ctx.options.reuse->topopt
                             : topopt::run_simp(problem, o, [&](const topopt::IterationRecord& it) {
                                 if (quiet || it.iteration - last_reported < 25) return;
                                 last_reported = it.iteration;
                                 progress(false, "      topopt iteration " + std::to_string(it.iteration) +
                                                     ": compliance " + reports::format_number(it.compliance, 5) +
                                                     " J, volume " + reports::format_number(it.volume_fraction, 3) +
                                                     ", change " + reports::format_number(it.change, 3));
                               });
  add_notes(ctx, rec.key, problem.notes);
  add_notes(ctx, rec.key, print_notes);
  add_notes(ctx, rec.key, r.notes);
  {
    // An optimization stopped by its iteration cap is a result to look at, not a converged one.
    const double last_change = r.history.empty() ? 1.0 : r.history.back().change;
    Check cv = make_check("topopt.converged", "Shin topology optimization converged", last_change, o.tolx, "",
                          Sense::at_most);
    cv.basis = "SIMP stops when the largest design change max|x_new - x| <= tolx";
    cv.equation = "max|x_new - x| <= tolx at the last iteration";
    cv.inputs = {{"iterations", static_cast<double>(r.iterations), ""},
                 {"max_iterations", static_cast<double>(o.max_iterations), ""}, {"tolx", o.tolx, ""}};
    if (!r.converged) {
      cv.verdict = Verdict::warn;
      cv.notes.push_back("stopped by " + r.stop_reason + " after " + std::to_string(r.iterations) +
                         " iterations: the density field is not a converged optimum");
    }
    reports::add_checks(ctx.results(), rec, {cv});
  }
  if (!r.converged)
    ctx.note(rec.key, "stopped after " + std::to_string(r.iterations) + " iterations (" + r.stop_reason +
                          "; `blue check` caps the shin optimization at " + std::to_string(o.max_iterations) +
                          " iterations to stay fast; `blue topopt` runs it to convergence)");
  rec.detail = std::string(three_d ? "3D " : "2D ") + std::to_string(problem.grid.nelx) + " x " +
               std::to_string(problem.grid.nely) +
               (three_d ? " x " + std::to_string(problem.grid.nelz) : std::string()) + " elements, " +
               std::to_string(r.iterations) + " iterations, compliance " + reports::format_quantity(r.compliance, "J", 4) +
               ", volume fraction " + reports::format_number(r.volume_fraction, 3);
  // The design cases' stresses need nothing else: start them now, beside the next stages.
  ctx.shin_design = std::async(std::launch::async, analyse_shin_design_cases, spec, o, r.xPhys, three_d);
  ctx.results().topopt = std::move(r);
}

// 2) The shin's closed surface (meshes/isosurface) and shin.stl (meshes/io/write_stl).
void stage_shin_mesh(Context& ctx, reports::StageRecord& rec) {
  if (!ctx.results().topopt) return skip(rec, "no topology-optimization result");
  const topopt::SimpResult& t = *ctx.results().topopt;
  meshes::DensityGrid grid;
  grid.nelx = t.grid.nelx;
  grid.nely = t.grid.nely;
  grid.hx = grid.hy = t.grid.h;
  if (t.grid.is3d()) {
    grid.nelz = t.grid.nelz;
    grid.hz = t.grid.h;
  } else {  // a 2D plate: one element layer through the plate thickness
    grid.nelz = 1;
    grid.hz = t.thickness;
  }
  grid.density = topopt::densities_xyz(t.grid, t.xPhys);
  for (double& v : grid.density) v = std::clamp(v, 0.0, 1.0);
  meshes::IsosurfaceResult iso = ctx.options.reuse && ctx.options.reuse->shin_mesh
                                     ? *ctx.options.reuse->shin_mesh
                                     : meshes::density_isosurface(grid, meshes::IsosurfaceOptions{});
  if (!t.grid.is3d())
    ctx.note(rec.key, "the 2D density field is extruded through the plate thickness (" +
                          reports::format_quantity(t.thickness * 1e3, "mm") + ") before the isosurface");
  add_notes(ctx, rec.key, iso.notes);
  rec.detail = std::to_string(iso.triangles) + " triangles, " + (iso.closed ? "closed" : "NOT closed") +
               ", volume " + reports::format_quantity(iso.volume * 1e9, "mm³", 4);
  const meshes::TriangleMesh mesh = iso.mesh;
  const std::string name = "blue shin (" + ctx.design.name + ")";
  ctx.out.artifacts.push_back({"shin.stl", [mesh, name](const std::string& path) {
                                 meshes::StlWriteOptions so;
                                 so.name = name.size() > 70 ? name.substr(0, 70) : name;
                                 for (char& c : so.name)
                                   if (c == '\n' || c == '\r') c = ' ';
                                 meshes::write_stl(path, mesh, so);
                               }});
  ctx.results().shin_mesh = std::move(iso);
}

// 3) Mass properties of every body, with the optimized shin mesh (analysis/mass).
void stage_mass(Context& ctx, reports::StageRecord& rec) {
  if (!ctx.design.bodies) return skip(rec, "the design has no bodies: section");
  const meshes::TriangleMesh* shin = ctx.results().shin_mesh ? &ctx.results().shin_mesh->mesh : nullptr;
  mass::MassResult m = ctx.options.reuse_mass && ctx.options.reuse && ctx.options.reuse->mass
                           ? *ctx.options.reuse->mass
                           : mass::compute_body_mass_properties(ctx.design, shin);
  // The parts must span the links the robot section states (refused otherwise: exit 2).
  if (ctx.design.dynamics)
    for (const std::string& w : mass::check_bodies_fit_links(m, *ctx.design.dynamics)) m.warnings.push_back(w);
  reports::add_checks(ctx.results(), rec, m.checks);
  add_notes(ctx, rec.key, m.notes);
  add_notes(ctx, rec.key, m.warnings);
  if (!shin && ctx.design.shin) ctx.note(rec.key, "no optimized shin mesh: the shin's stand-in parts were weighed");
  rec.detail = std::to_string(m.bodies.size()) + " bodies, total " + reports::format_quantity(m.total_mass, "kg", 4) +
               (m.optimized_shin_used ? ", optimized shin mesh used" : "");
  ctx.results().mass = std::move(m);
}

// The mass stage's inertias in q order, for the dynamics Model (nullopt: the design's fallback).
std::optional<std::vector<dynamics::NamedInertial>> inertials(Context& ctx) {
  if (!ctx.results().mass || !ctx.design.dynamics) return std::nullopt;
  return dynamics::inertials_from(*ctx.results().mass, *ctx.design.dynamics);
}

// Bench tests: every log of the design's `tests:` overlaid on the simulated bench test (the
// mass stage's inertias) and fitted; the values of `apply: true` entries go to the verdict.
void stage_bench(Context& ctx, reports::StageRecord& rec) {
  const design::Design& d = ctx.design;
  if (d.tests.empty()) return skip(rec, "the design has no tests: section (bench logs of the built robot)");
  const auto in = inertials(ctx);
  reports::BenchTestsResult b;
  for (const identify::BenchTestSpec& spec : d.tests) {
    reports::BenchTestResult t{spec, identify::resolve_log_path(spec, d.source_file), {}};
    try {
      t.fit = identify::fit_bench_log(d, {t.log_path, spec.joint, spec.parameters}, {}, in ? &*in : nullptr);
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
    ctx.note(rec.key, "bench test " + from + ": " + reports::bench_summary(r));
    b.tests.push_back(std::move(t));
  }
  rec.detail = std::to_string(b.tests.size()) + (b.tests.size() == 1 ? " log" : " logs") +
               (b.applied.empty() ? ", the motor verdict uses the design's values"
                                  : ", " + std::to_string(b.applied.size()) + " fitted values for the motor verdict");
  ctx.results().bench = std::move(b);
}

// The design with the bench stage's applied values (nullopt when there are none).
std::optional<design::Design> fitted_design(Context& ctx) {
  if (!ctx.results().bench || ctx.results().bench->applied.empty()) return std::nullopt;
  std::vector<design::Override> o = ctx.design.overrides;
  for (const auto& [path, value] : reports::applied_overrides(*ctx.results().bench)) o.push_back({path, value});
  return design::load_design_text(ctx.design.text, ctx.design.source_file, o);
}

// 4) Dynamics, simulations and the motor verdict, with the mass stage's body inertias (and,
// after a bench fit with `apply: true`, with the fitted actuator values; the design's values
// are run too, for the comparison in the bench section).
void stage_dynamics(Context& ctx, reports::StageRecord& rec) {
  if (!ctx.design.dynamics) return skip(rec, "the design has no robot/motor/control sections");
  const auto in = inertials(ctx);
  if (!in) ctx.note(rec.key, "no mass-properties result: the dynamics used the design's fallback inertias");
  const std::optional<design::Design> fitted = fitted_design(ctx);
  dynamics::MotorVerdict v = dynamics::run_motor_verdict(fitted ? *fitted : ctx.design, in ? &*in : nullptr);
  if (fitted) {
    reports::BenchTestsResult& b = *ctx.results().bench;
    std::string used;
    for (const reports::AppliedValue& a : b.applied)
      used += (used.empty() ? "" : "; ") + a.path + " = " + reports::format_quantity(a.fitted, identify::parameter_unit(a.parameter)) +
              " (design " + reports::format_quantity(a.design, identify::parameter_unit(a.parameter)) + ", from " + a.from + ")";
    ctx.note(rec.key, "motor verdict on the bench-fitted values: " + used);
    const dynamics::MotorVerdict by_design = dynamics::run_motor_verdict(ctx.design, in ? &*in : nullptr);
    for (const Check& c : v.checks) {
      const auto same = std::find_if(by_design.checks.begin(), by_design.checks.end(),
                                     [&](const Check& o) { return o.id == c.id; });
      if (same == by_design.checks.end()) continue;
      b.verdict_comparison.push_back({c.id, c.unit, same->value, c.value, same->verdict, c.verdict});
    }
    for (Check& c : v.checks) c.notes.push_back("model values from the bench fit: " + used);
  }
  reports::add_checks(ctx.results(), rec, v.checks);
  add_notes(ctx, rec.key, v.notes);
  add_notes(ctx, rec.key, v.zero_input.notes);
  rec.detail = std::to_string(v.joints.size()) + " joints, " + std::to_string(v.runs.size()) +
               " reference trajectories, inertias from " + v.inertia_source +
               (fitted ? ", bench-fitted actuator values" : "");
  ctx.results().motors = std::move(v);
}

// The stance shin's domain frame in its link frame {0}: the pose of the part the optimizer's
// mesh replaces in the body on frame 0 (the fixed base), scaled to the mesh's unit. nullopt
// when the design has no such part.
struct DomainPose {
  Eigen::Isometry3d X_0D;
  double scale = 1.0;  // metres per unit of the part's optimized_units (the mass stage's scaling)
  std::string where;
};
std::optional<DomainPose> stance_shin_pose(const design::Design& d) {
  if (!d.bodies) return std::nullopt;
  for (const mass::BodySpec& b : d.bodies->links) {
    if (b.frame != 0) continue;
    for (const mass::PartSpec& p : b.parts) {
      if (!p.optimized_shin) continue;
      // As the mass stage places the mesh: its coordinates times the unit's metres, then the pose.
      const double scale = meshes::metres_per_unit(meshes::parse_length_unit(p.optimized_units, p.where));
      return DomainPose{p.optimized_pose, scale, p.where};
    }
  }
  return std::nullopt;
}

// The `from: dynamics` shin cases as forces and moments at their holes: the stance leg's
// peak wrenches over the dynamics stage's closed-loop runs (analysis/loads/stance_loads).
void fill_dynamics_cases(Context& ctx, const std::string& stage, analysis::ShinSpec& spec,
                         std::vector<std::string>& sources) {
  if (spec.dynamics_cases.empty()) return;
  const auto names = [&] {
    std::string t;
    for (const analysis::ShinLoadCase& c : spec.dynamics_cases) t += (t.empty() ? "'" : ", '") + c.name + "'";
    return t;
  };
  if (!ctx.results().motors || ctx.results().motors->runs.empty())
    return ctx.note(stage, "shin load cases " + names() + " (from: dynamics) not checked: no dynamics result");
  const std::optional<DomainPose> pose = stance_shin_pose(ctx.design);
  if (!pose)
    return ctx.note(stage, "shin load cases " + names() +
                               " (from: dynamics) not checked: no part of the base body (frame 0) has "
                               "`optimized_shin: true`, so the shin's place in the stance leg is unknown");
  const auto in = inertials(ctx);
  const dynamics::BuiltRobot robot = dynamics::build_robot(ctx.design, in ? &*in : nullptr);
  // Both stances: the mirrored runs load the fixed shin as the other leg's shin is loaded in
  // the original runs (its mirror image, for a mirror-symmetric robot).
  std::vector<dynamics::TrajectoryRun> runs = ctx.results().motors->runs;
  runs.insert(runs.end(), ctx.results().motors->mirrored_runs.begin(), ctx.results().motors->mirrored_runs.end());
  for (const analysis::ShinLoadCase& dc : spec.dynamics_cases) {
    const analysis::ShinHole& hole = dc.hole == "upper" ? spec.upper_hole : spec.lower_hole;
    const Eigen::Vector3d hole_D = Eigen::Vector3d(hole.x, hole.y, spec.thickness / 2) * pose->scale;
    const std::vector<loads::HoleLoad> hl =
        loads::stance_hole_loads(robot.model, runs, pose->X_0D, hole_D, dc.name);
    for (const loads::HoleLoad& h : hl) {
      analysis::ShinLoadCase c = dc;
      c.name = h.name;
      const double f = h.force.norm();
      c.force = f;
      if (f > 0) {
        c.direction_x = h.force.x() / f;
        c.direction_y = h.force.y() / f;
        c.direction_z = h.force.z() / f;
      }
      c.moment = h.moment.z();
      spec.load_cases.push_back(c);
      char buf[200];
      std::snprintf(buf, sizeof buf, "dynamics: %s, trajectory %s at t = %.3f s", h.description.c_str(),
                    h.trajectory.c_str(), h.time);
      sources.push_back(buf);
      std::snprintf(buf, sizeof buf, "; out-of-plane moments M_x = %.3g, M_y = %.3g N*m are not applied", h.moment.x(),
                    h.moment.y());
      ctx.note(stage, "shin load case '" + c.name + "' (" + sources.back() + "): force " +
                          reports::format_quantity(f, "N", 4) + " (" + reports::format_number(c.direction_x, 3) + ", " +
                          reports::format_number(c.direction_y, 3) + ", " + reports::format_number(c.direction_z, 3) +
                          ") and moment " + reports::format_quantity(c.moment, "N*m", 4) + " about z at the " +
                          dc.hole + " hole" + buf);
    }
  }
  ctx.note(stage, "the `from: dynamics` shin cases are the ground's wrench on the fixed stance foot along each "
                  "trajectory's reference motion (Newton-Euler of the moving bodies), moved to the hole through the "
                  "rigid foot piece; they are checked, not optimized for (the optimization runs before the "
                  "dynamics, which needs the shin's mass)");
}

// 5b) The shin's strength and stiffness (topopt/fe/stress, analysis/shin/shin_checks): the
//     optimized design and the solid domain under every load case.
void stage_shin(Context& ctx, reports::StageRecord& rec) {
  if (!ctx.design.shin) return skip(rec, "the design has no shin: section");
  if (!ctx.results().topopt) return skip(rec, "no topology-optimization result");
  const topopt::SimpResult& t = *ctx.results().topopt;
  analysis::ShinSpec spec = *ctx.design.shin;
  std::vector<std::string> sources(spec.load_cases.size(), "design");
  fill_dynamics_cases(ctx, rec.key, spec, sources);
  const bool three_d = t.grid.is3d();
  const topopt::Problem problem = analysis::shin_problem(spec, three_d);
  if (problem.grid.element_count() != t.grid.element_count())
    throw ComputationError("shin stress: the check grid differs from the optimized one");
  // The design's cases, analysed beside the mass and dynamics stages (or here, if not started).
  ShinDesignStress ds = ctx.shin_design.valid()
                            ? ctx.shin_design.get()
                            : analyse_shin_design_cases(*ctx.design.shin, t.options, t.xPhys, three_d);
  for (std::size_t l = 0; l < ds.cases; ++l)
    if (l >= problem.load_cases.size() || problem.load_cases[l].name != ds.names[l])
      throw ComputationError("shin stress: the design's load cases are not the first cases of the check");
  reports::ShinStressResult sr;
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
             " elements (" + reports::format_quantity(problem.grid.h * 1e3, "mm") + "), " + sr.optimized.interpolation;
  auto structure = [&](const topopt::StressAnalysis& st, double volume) {
    analysis::ShinStructure s;
    for (const topopt::LoadCaseStress& c : st.cases)
      s.cases.push_back({c.name, c.max_von_mises, c.max_von_mises_at.x(), c.max_von_mises_at.y(),
                         three_d ? c.max_von_mises_at.z() : NAN, c.load_displacement, c.max_displacement});
    s.volume = volume;
    s.model = sr.model;
    return s;
  };
  reports::add_checks(ctx.results(), rec,
                      analysis::check_shin_structure(spec, structure(sr.optimized, sr.optimized_volume),
                                                     structure(sr.solid, sr.solid_volume)));
  rec.detail = std::to_string(sr.optimized.cases.size()) + " load cases, max von Mises " +
               reports::format_quantity(sr.optimized.max_von_mises / 1e6, "MPa", 4) + " (" +
               sr.optimized.governing_case + "), solid " +
               reports::format_quantity(sr.solid.max_von_mises / 1e6, "MPa", 4) + ", mass " +
               reports::format_quantity(sr.optimized_mass * 1e3, "g", 4) + " vs " +
               reports::format_quantity(sr.solid_mass * 1e3, "g", 4);
  ctx.results().shin_stress = std::move(sr);
}

// 6) robot.urdf and robot.xml (MJCF) from the same Model (analysis/dynamics/urdf, mjcf), as
// `blue export urdf` and `blue export mjcf`: the mass stage's base body included.
void stage_urdf(Context& ctx, reports::StageRecord& rec) {
  if (!ctx.design.dynamics) return skip(rec, "the design has no robot section");
  const auto in = inertials(ctx);
  const dynamics::BuiltRobot b = dynamics::build_robot(ctx.design, in ? &*in : nullptr);
  const dynamics::RobotExtras extras =
      dynamics::robot_extras(b, *ctx.design.dynamics, ctx.results().mass ? &*ctx.results().mass : nullptr);
  const std::string name = ctx.design.name.empty() ? "robot" : ctx.design.name;
  std::string text = dynamics::to_urdf(b.model, name, extras);
  dynamics::MjcfOptions mjcf_options;
  mjcf_options.timestep = ctx.design.dynamics->control.period;
  std::string mjcf = dynamics::to_mjcf(b.model, name, extras, mjcf_options);
  // (No byte count: the last digits of round-off terms vary between machines.)
  rec.detail = std::to_string(b.model.link.size()) + " joints, robot.urdf and robot.xml";
  ctx.out.artifacts.push_back({"robot.urdf", [text](const std::string& path) { write_text_atomically(path, text); }});
  ctx.out.artifacts.push_back({"robot.xml", [mjcf](const std::string& path) { write_text_atomically(path, mjcf); }});
  ctx.results().urdf = std::move(text);
}

// In data-flow order: the dynamics needs the masses (and the shin mesh); the belts, shafts
// and printed parts are checked on the loads the dynamics found.
const Stage kStages[] = {
    {"topopt", "Shin topology optimization", stage_topopt, has_shin},
    {"shin_mesh", "Shin surface mesh (shin.stl)", stage_shin_mesh, has_shin},
    {"mass", "Mass properties of every body", stage_mass},
    {"bench", "Bench tests: logs overlaid on the simulated bench test, parameters fitted", stage_bench},
    {"dynamics", "Dynamics, simulations and motor verdict", stage_dynamics},
    {"transmission", "Belt stages, speed/torque table, requirements, shafts and printed parts", stage_transmission},
    {"shin", "Shin strength and stiffness (optimized and solid, every load case)", stage_shin, has_shin},
    {"urdf", "Robot description (robot.urdf, robot.xml)", stage_urdf},
};

std::string seconds_text(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f s", s);
  return buf;
}

}  // namespace

// Files the stages will read, looked for before the first stage runs (a missing bench log
// found after the shin optimization would cost the user its run time).
void check_input_files(const design::Design& design) {
  for (const identify::BenchTestSpec& t : design.tests) {
    const std::string path = identify::resolve_log_path(t, design.source_file);
    if (!std::filesystem::is_regular_file(path))
      throw InputError(t.where + ".log: " + path + ": cannot open bench log (no such file)");
  }
}

PipelineOutput run_pipeline(const design::Design& design, const PipelineOptions& options) {
  PipelineOutput out;
  reports::Results& r = out.results;
  r.provenance = reports::current_provenance();
  r.provenance.design_name = design.name;
  r.provenance.design_file = design.source_file;
  r.provenance.design_sha256 = design.sha256;
  r.provenance.options = {{"topopt", options.topopt == TopoptMode::three_d ? "3d" : "2d"}};
  for (const design::Override& o : design.overrides) r.provenance.overrides.emplace_back(o.path, o.value);
  r.design_text = design.text;

  check_input_files(design);

  Context ctx{design, options, out};
  const std::size_t n = sizeof kStages / sizeof kStages[0];
  for (std::size_t i = 0; i < n; ++i) {
    const Stage& st = kStages[i];
    if (st.applies && !st.applies(design)) continue;
    reports::StageRecord rec;
    rec.key = st.key;
    rec.title = st.title;
    rec.status = reports::StageStatus::ran;
    const std::string tag = "[" + std::to_string(i + 1) + "/" + std::to_string(n) + "] " + st.key;
    progress(options.quiet, tag + ": " + st.title + " ...");
    const auto t0 = std::chrono::steady_clock::now();
    st.run(ctx, rec);
    rec.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    progress(options.quiet, tag + ": " + reports::to_string(rec.status) +
                                (rec.detail.empty() ? "" : " (" + rec.detail + ")") + ", " +
                                seconds_text(rec.seconds));
    r.stages.push_back(std::move(rec));
  }
  reports::trace_sources(r);  // every card's inputs and limit, traced to the design line that states it
  return out;
}

std::vector<std::string> write_artifacts(const std::vector<Artifact>& artifacts, const std::string& dir) {
  std::vector<std::string> names;
  for (const Artifact& a : artifacts) {
    a.write((std::filesystem::path(dir) / a.file_name).string());
    names.push_back(a.file_name);
  }
  return names;
}

}  // namespace blue::cli
