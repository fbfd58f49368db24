// The assumption register by perturbation: see assumptions.hpp.
#include "check/assumptions.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <atomic>
#include <map>
#include <mutex>
#include <regex>
#include <set>
#include <thread>

#include <fmt/format.h>

#include "analysis/design/design_node.hpp"
#include "check/stage_cache.hpp"
#include "core/input_error.hpp"
#include "core/utf8.hpp"

namespace blue::check {
namespace {

// "0.05 N*m*s/rad" -> (0.05, " N*m*s/rad"); a literal number with at most a plain unit after
// it (no expression: "2 N*m / shin" is derived from other values, not an input of its own).
bool literal(const std::string& text, double& number, std::string& rest, bool& integer) {
  static const std::regex re(R"(^\s*([-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?)(\s*)([A-Za-z%][A-Za-z0-9*/^%]*)?\s*$)");
  std::smatch m;
  if (!std::regex_match(text, m, re)) return false;
  number = std::stod(m[1].str());
  rest = m[2].str() + m[3].str();
  integer = m[3].str().empty() && m[1].str().find_first_of(".eE") == std::string::npos;
  return true;
}

// Perturbable: an assumed (or tool-default) literal number, not zero, not a published comparison value.
bool perturbable(const design::ValueSource& v) {
  if (v.kind != design::SourceKind::assumed && v.kind != design::SourceKind::tool_default) return false;
  if (v.path.find(".paper") != std::string::npos || v.path.rfind("design.", 0) == 0) return false;
  double x;
  std::string rest;
  bool integer;
  return literal(v.value, x, rest, integer) && x != 0;
}

// "mass 120, dynamics 130" (the stages that ran since `before`, in stage-key order).
std::string ran_text(const std::map<std::string, std::size_t>& before, const std::map<std::string, std::size_t>& now) {
  std::string out;
  for (const auto& [stage, n] : now) {
    const auto b = before.find(stage);
    const std::size_t k = n - (b == before.end() ? 0 : b->second);
    if (k) out += (out.empty() ? "" : ", ") + stage + " " + std::to_string(k);
  }
  return out.empty() ? "none" : out;
}

// The design's stated values and then the tool's defaults it does not state.
std::vector<design::ValueSource> all_values(const design::Design& design) {
  std::vector<design::ValueSource> v = design::design_sources(design.text, design.source_file);
  for (design::ValueSource& d : tool_defaults(design)) v.push_back(std::move(d));
  return v;
}

// The literal `x` (unit text `rest`) moved by sign * step as the design text it is set to; an
// integer is rounded and moves by at least one.
struct MovedValue {
  double y = 0;
  std::string text;
};
MovedValue move_value(double x, const std::string& rest, bool integer, double sign, double step) {
  MovedValue m;
  m.y = x * (1 + sign * step);
  if (integer) {
    m.y = std::round(m.y);
    if (m.y == x) m.y = x + sign;
  }
  m.text = integer ? fmt::format("{:.0f}", m.y) : fmt::format("{:.6g}{}", m.y, rest);
  return m;
}

// The design with `path` set to `text` on top of its own overrides (--set), loaded again.
design::Design with_value(const design::Design& design, const std::string& path, const std::string& text) {
  std::vector<design::Override> o = design.overrides;
  o.push_back({path, text});
  return design::load_design_text(design.text, design.source_file, o);
}
}  // namespace

std::vector<design::ValueSource> tool_defaults(const design::Design& design) {
  const std::vector<design::ValueSource> stated = design::design_sources(design.text, design.source_file);
  // Stated in the file or by a `--set` override: not the tool's default then.
  auto states = [&](const std::string& path) {
    return std::any_of(stated.begin(), stated.end(), [&](const design::ValueSource& v) { return v.path == path; }) ||
           std::any_of(design.overrides.begin(), design.overrides.end(),
                       [&](const design::Override& o) { return o.path == path; });
  };
  std::vector<design::ValueSource> out;
  if (design.shin && !states("shin.max_deflection") && std::isfinite(design.shin->max_deflection)) {
    design::ValueSource v;
    v.path = "shin.max_deflection";
    v.value = fmt::format("{:.6g} mm", design.shin->max_deflection * 1e3);
    v.kind = design::SourceKind::tool_default;
    v.comment = "tool default: 1 % of the hole spacing (analysis/shin/shin_spec.cpp), an assumed foot-placement "
                "error budget";
    out.push_back(v);
  }
  // A shaft with catalogue bearings and no stated required life or static factor: the tool's.
  if (design.transmission)
    for (const auto* sh : {&design.transmission->transmission_shaft, &design.transmission->internal_shaft}) {
      if (!*sh || !(*sh)->has_bearing_models()) continue;
      const std::string base = (*sh)->name;
      if (!(*sh)->required_bearing_life && !states(base + ".required_bearing_life")) {
        design::ValueSource v;
        v.path = base + ".required_bearing_life";
        v.value = fmt::format("{:.6g} h", shaft::kDefaultRequiredBearingLife / 3600.0);
        v.kind = design::SourceKind::tool_default;
        v.comment = "tool default: L10h of every stated bearing, the low end of Shigley 10th ed. Table 11-4 "
                    "(machines for short or intermittent operation, 4-8 kh; analysis/shaft/shaft_spec.hpp)";
        out.push_back(v);
      }
      if (!(*sh)->bearing_static_safety_factor && !states(base + ".bearing_static_safety_factor")) {
        design::ValueSource v;
        v.path = base + ".bearing_static_safety_factor";
        v.value = fmt::format("{:.6g}", shaft::kDefaultBearingStaticFactor);
        v.kind = design::SourceKind::tool_default;
        v.comment = "tool default: s0 = C0/P0 of every stated bearing, a margin for touchdown shocks (not a "
                    "standard's value; analysis/shaft/shaft_spec.hpp)";
        out.push_back(v);
      }
    }
  if (design.dynamics) {
    const dynamics::GearMotorRating& r = design.dynamics->motor.rating;
    if (!r.thermal && r.continuous_current_basis.rfind("fallback", 0) == 0 && std::isfinite(r.continuous_current) &&
        !states("motor.continuous_current")) {
      design::ValueSource v;
      v.path = "motor.continuous_current";
      v.value = fmt::format("{:.6g} A", r.continuous_current);
      v.kind = design::SourceKind::tool_default;
      v.comment = "tool default: 25 % of the stall current of " + r.name +
                  " (a rule of thumb, no thermal data published; analysis/dynamics/actuator.cpp)";
      out.push_back(v);
    }
  }
  return out;
}

void check_register_options(const design::Design& design, const RegisterOptions& options) {
  // A step that is not a finite percentage in (0, 50 %] is bad input (a NaN step would
  // otherwise fail every perturbed run as a computation).
  if (!(std::isfinite(options.step) && options.step > 0 && options.step <= 0.5))
    throw InputError("--assumption-step = " + std::to_string(100 * options.step) +
                     " %: must be a finite number in (0, 50] %");
  const std::vector<design::ValueSource> values = all_values(design);
  // Every --assumptions-under path must name a part of the design that holds an assumed value:
  // a misspelled one would silently move nothing.
  for (const std::string& p : options.only_under) {
    const auto under = [&](const design::ValueSource& v) { return v.path.rfind(p, 0) == 0; };
    if (std::none_of(values.begin(), values.end(), under)) {
      std::vector<std::string> prefixes;  // every section path of the design's values
      for (const design::ValueSource& v : values)
        for (std::size_t k = 0; k <= v.path.size(); ++k)
          if (k == v.path.size() || v.path[k] == '.' || v.path[k] == '[') prefixes.push_back(v.path.substr(0, k));
      const std::string hint = design::nearest(p, prefixes);
      throw InputError("--assumptions-under " + printable_text(p) + ": no value of the design lies under this path" +
                       (hint.empty() ? std::string() : "; did you mean '" + hint + "'?") +
                       " (paths as in --set, e.g. transmission or robot.dimensions)");
    }
    if (std::none_of(values.begin(), values.end(),
                     [&](const design::ValueSource& v) { return under(v) && perturbable(v); }))
      throw InputError("--assumptions-under " + printable_text(p) +
                       ": no value under this path is marked `# assumed:` (its values come from the paper, a "
                       "datasheet or a standard), so there is nothing to move");
  }
}

AssumptionRegister build_assumption_register(const design::Design& design, const Run& base,
                                                      const Options& pipeline, const RegisterOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  AssumptionRegister reg;
  reg.step = options.step;
  reg.values = all_values(design);
  check_register_options(design, options);
  std::vector<const design::ValueSource*> todo;
  for (const design::ValueSource& v : reg.values) {
    if (!perturbable(v)) continue;
    if (!options.only_under.empty() &&
        std::none_of(options.only_under.begin(), options.only_under.end(),
                     [&](const std::string& p) { return v.path.rfind(p, 0) == 0; }))
      continue;
    todo.push_back(&v);
  }
  if (!options.only_under.empty()) {
    std::string list;
    for (const std::string& p : options.only_under) list += (list.empty() ? "" : ", ") + p;
    reg.notes.push_back("only the assumed values under " + list + " were moved");
  }
  Options quiet = pipeline;
  quiet.quiet = true;
  quiet.checks_only = true;  // the register compares checks: no figure or card source is needed
  // The perturbed runs share one stage cache (the caller's, or one for this study): a stage
  // whose declared inputs the moved value does not reach is not run again.
  StageCache own;
  if (!quiet.cache) quiet.cache = &own;
  const std::size_t hits0 = quiet.cache->hits(), misses0 = quiet.cache->misses();
  const std::map<std::string, std::size_t> ran0 = quiet.cache->misses_by_stage();
  // Each value is moved on its own (a run of its own on the shared cache), so the values are
  // measured on `threads` threads at once; each result goes to its value's slot, in order.
  std::vector<AssumptionInfluence> measured(todo.size());
  std::atomic<std::size_t> next{0}, started{0}, runs{0};
  std::mutex progress_mutex;
  // The gait solves the perturbed runs needed (a moved value the gait reads), by start.
  struct GaitSolves {
    std::size_t n = 0, iterations = 0;
    double seconds = 0;
  };
  std::map<std::string, GaitSolves> gait_solves;  // "warm start", "solved"
  std::mutex gait_mutex;
  auto measure = [&](std::size_t i) {
    const design::ValueSource* v = todo[i];
    AssumptionInfluence& a = measured[i];
    a.source = *v;
    double x = 0;
    std::string rest;
    bool integer = false;
    literal(v->value, x, rest, integer);
    if (!options.quiet && options.progress) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      ProgressEvent e;
      e.stage = "assumptions";
      e.index = ++started;
      e.count = todo.size();
      e.text = fmt::format("      assumptions {}/{}: {} = {}", e.index, todo.size(), v->path, v->value);
      options.progress(e);
    }
    std::optional<Run> moved;
    std::string why;
    for (double sign : {1.0, -1.0}) {
      const auto [y, text] = move_value(x, rest, integer, sign, options.step);
      try {
        const design::Design d = with_value(design, v->path, text);
        moved = run_check(d, quiet);
        ++runs;
        if (moved->gaits) {
          std::lock_guard<std::mutex> lock(gait_mutex);
          for (const GaitRun& g : *moved->gaits) {
            if (g.origin == "stored") continue;
            GaitSolves& s = gait_solves[g.origin];
            ++s.n;
            if (g.origin == "held") continue;
            s.iterations += g.record.at("solver").value("iterations", 0);
            s.seconds += g.seconds;
          }
        }
        a.perturbed_value = text;
        a.relative_change = (y - x) / x;
        break;
      } catch (const std::exception& e) {
        if (why.empty()) why = "set to " + text + ": " + e.what();  // the first refusal says why
      }
    }
    if (!moved) {
      a.error = why;
      return;
    }
    for (const Check& c : base.checks) {
      const auto it = std::find_if(moved->checks.begin(), moved->checks.end(), [&](const Check& k) { return k.id == c.id; });
      if (it == moved->checks.end()) continue;
      const double u0 = utilisation(c), u1 = utilisation(*it);
      if (!std::isfinite(u0) || !std::isfinite(u1)) continue;
      // A value at round-off of zero (a zero torque computed as 5e-8 N*m) has no elasticity.
      if (below_noise_floor(c) || below_noise_floor(*it)) continue;
      // Nor does a check far from its limit on both sides of the step (below 0.1 % utilisation).
      if (std::max(u0, u1) < 1e-3) continue;
      const bool flip = it->verdict != c.verdict;
      const double e = u0 > 0 ? ((u1 - u0) / u0) / a.relative_change : 0.0;
      if (std::abs(e) < 1e-3 && !flip) continue;
      a.affected.push_back({c.id, u0, u1, e, c.verdict, it->verdict});
      a.influence = std::max(a.influence, std::abs(e));
      a.flips_verdict = a.flips_verdict || flip;
    }
    std::stable_sort(a.affected.begin(), a.affected.end(), [](const CheckResponse& p, const CheckResponse& q) {
      return std::abs(p.elasticity) > std::abs(q.elasticity);
    });
  };
  auto worker = [&] {
    for (std::size_t i = next++; i < todo.size(); i = next++) measure(i);
  };
  const unsigned hw = options.threads > 0 ? static_cast<unsigned>(options.threads)
                                          : std::max(1u, std::thread::hardware_concurrency());
  const std::size_t nt = std::max<std::size_t>(1, std::min<std::size_t>(hw, todo.size()));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < nt; ++t) pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  reg.runs = runs;
  for (AssumptionInfluence& a : measured) reg.assumptions.push_back(std::move(a));
  std::stable_sort(reg.assumptions.begin(), reg.assumptions.end(),
                   [](const AssumptionInfluence& p, const AssumptionInfluence& q) {
                     if (p.flips_verdict != q.flips_verdict) return p.flips_verdict;
                     return p.influence > q.influence;
                   });
  reg.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  reg.notes.push_back(fmt::format(
      "each assumed literal number (and each tool default) moved by {:+.0f} % (-{:.0f} % where the design refuses the increase; integers by "
      "at least 1) and every check run again: {} runs in {:.1f} s; a stage whose inputs (its design sections and "
      "the stages it reads) the moved value does not reach was not run again but taken from the stage cache "
      "({} of {} stage runs; run again: {})",
      100 * options.step, 100 * options.step, reg.runs, reg.seconds, quiet.cache->hits() - hits0,
      quiet.cache->hits() - hits0 + quiet.cache->misses() - misses0, ran_text(ran0, quiet.cache->misses_by_stage())));
  if (!gait_solves.empty()) {
    // The gaits' solves: from the design's own solution where a full run left it (gait stage).
    std::string text;
    for (const auto& [origin, g] : gait_solves) {
      text += text.empty() ? "" : "; ";
      if (origin == "held")
        text += fmt::format("in {} runs the gait was held at the design's optimum (its joint trajectory re-evaluated "
                            "through the moved robot's contact inverse dynamics, as a recorded motion is; not solved "
                            "again, so the gait's own optimum does not move with the value)", g.n);
      else
        text += fmt::format("in {} runs it was solved again {} (mean {:.1f} IPOPT iterations, {:.2f} s)", g.n,
                            origin == "warm start" ? "from the design's own solution (IPOPT warm start, the same tolerances)"
                                                   : "from the standing posture",
                            static_cast<double>(g.iterations) / static_cast<double>(g.n),
                            g.seconds / static_cast<double>(g.n));
    }
    reg.notes.push_back("gaits: where a moved value reaches the numbers a gait's solve reads, " + text +
                        "; a moved gait number (step length, time, clearance) is always solved again; elsewhere the "
                        "design's solution is the same");
  }
  reg.notes.push_back("influence = largest |elasticity| of a check's utilisation, (du/u)/(dv/v); values written as "
                      "expressions of other values (e.g. `femur - 10 mm`) are not inputs of their own and are not moved");
  return reg;
}

AssumptionRegister fragile_study(const design::Design& design, const Run& base, const Options& pipeline,
                                 const FragileStudyOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  AssumptionRegister reg;
  reg.step = options.step;
  reg.targeted = true;
  const double lo = std::pow(1 - options.step, options.max_elasticity), hi = 1 / lo;
  // The checks a one-value move could flip: a verdict to lose, near the limit.
  std::vector<const Check*> near;
  for (const Check& c : base.checks) {
    if (c.verdict != Verdict::pass && c.verdict != Verdict::warn && c.verdict != Verdict::fail) continue;
    const double u = utilisation(c);
    if (std::isfinite(u) && u >= lo && u <= hi && !below_noise_floor(c)) near.push_back(&c);
  }
  reg.checks_studied = static_cast<int>(near.size());
  // The values their cards cite (the sources as the numbers flowed: an input's or the limit's path).
  std::set<std::string> cited;
  for (const Check* c : near) {
    for (const SourceRef& x : c->input_sources) cited.insert(x.path);
    if (c->limit_source) cited.insert(c->limit_source->path);
  }
  std::vector<design::ValueSource> values = all_values(design);
  std::vector<const design::ValueSource*> todo;
  for (const design::ValueSource& v : values)
    if (perturbable(v) && cited.count(v.path)) todo.push_back(&v);
  reg.values_moved = static_cast<int>(todo.size());
  Options quiet = pipeline;
  quiet.quiet = true;
  quiet.checks_only = true;
  quiet.hold_gaits = true;
  // The study reads only the checks near their limits: the stages after the last one that holds
  // one are not run (a stage reads only the stages before it, so the others' checks are the same).
  std::set<std::string> near_ids;
  for (const Check* c : near) near_ids.insert(c->id);
  if (quiet.until.empty()) {
    std::string last;
    std::set<std::string> found;
    for (const StageRecord& st : base.stages)
      for (const std::string& id : st.check_ids)
        if (near_ids.count(id)) found.insert(id), last = st.key;
    if (found.size() == near_ids.size()) quiet.until = last;  // (else every stage runs)
  }
  StageCache own;
  if (!quiet.cache) quiet.cache = &own;
  // Each value both ways: slot 2 i (+step) and 2 i + 1 (-step). A flip is a verdict that crosses
  // the pass/fail line (a pass or warn that fails, a fail that passes), not warn <-> pass.
  std::vector<AssumptionInfluence> measured(2 * todo.size());
  std::vector<bool> wanted(2 * todo.size(), false);
  std::atomic<std::size_t> next{0}, runs{0};
  auto measure = [&](std::size_t k) {
    const design::ValueSource* v = todo[k / 2];
    const double sign = k % 2 == 0 ? 1.0 : -1.0;
    AssumptionInfluence& a = measured[k];
    a.source = *v;
    double x = 0;
    std::string rest;
    bool integer = false;
    literal(v->value, x, rest, integer);
    const auto [y, text] = move_value(x, rest, integer, sign, options.step);
    std::optional<Run> moved;
    try {
      const design::Design d = with_value(design, v->path, text);
      moved = run_check(d, quiet);
      ++runs;
    } catch (const std::exception& e) {
      a.error = "set to " + text + ": " + e.what();  // a side the design refuses (a fraction at its bound)
      return;
    }
    a.perturbed_value = text;
    a.relative_change = (y - x) / x;
    for (const Check* c : near) {
      const auto it = std::find_if(moved->checks.begin(), moved->checks.end(), [&](const Check& m) { return m.id == c->id; });
      if (it == moved->checks.end()) continue;
      const double u0 = utilisation(*c), u1 = utilisation(*it);
      if (!std::isfinite(u1)) continue;
      const double e = u0 > 0 ? ((u1 - u0) / u0) / a.relative_change : 0.0;
      const bool flip = is_failing(it->verdict) != is_failing(c->verdict);
      if (std::abs(e) < 1e-3 && !flip) continue;
      // Recorded as the verdict the flip study reads: unchanged unless it crossed the line.
      a.affected.push_back({c->id, u0, u1, e, c->verdict, flip ? it->verdict : c->verdict});
      a.influence = std::max(a.influence, std::abs(e));
      a.flips_verdict = a.flips_verdict || flip;
    }
  };
  auto run_wanted = [&] {
    next = 0;
    auto worker = [&] {
      for (std::size_t k = next++; k < measured.size(); k = next++)
        if (wanted[k]) measure(k);
    };
    const unsigned hw = options.threads > 0 ? static_cast<unsigned>(options.threads)
                                            : std::max(1u, std::thread::hardware_concurrency());
    const std::size_t n = static_cast<std::size_t>(std::count(wanted.begin(), wanted.end(), true));
    const std::size_t nt = std::max<std::size_t>(1, std::min<std::size_t>(hw, n));
    std::vector<std::thread> pool;
    for (std::size_t t = 1; t < nt; ++t) pool.emplace_back(worker);
    worker();
    for (std::thread& t : pool) t.join();
  };
  // 1) +step for every value.
  for (std::size_t i = 0; i < todo.size(); ++i) wanted[2 * i] = true;
  run_wanted();
  // 2) -step where +step was refused, or where the mirror of the +step response (linear: u0 - (u+ - u0))
  //    comes within 5 % of the limit or across it: the other side is measured, not predicted.
  std::size_t predicted_robust = 0;
  for (std::size_t i = 0; i < todo.size(); ++i) {
    const AssumptionInfluence& plus = measured[2 * i];
    bool need = !plus.error.empty();
    for (const CheckResponse& c : plus.affected) {
      const double mirror = c.utilisation - (c.perturbed - c.utilisation);
      need = need || (mirror >= 0.95 && c.utilisation < 0.95) || (mirror <= 1.05 && c.utilisation > 1.05) ||
             std::abs(c.utilisation - 1) <= 0.05;
    }
    wanted[2 * i] = false;
    wanted[2 * i + 1] = need;
    if (!need) ++predicted_robust;
  }
  run_wanted();
  reg.runs = static_cast<int>(runs);
  for (std::size_t k = 0; k < measured.size(); ++k)
    if (k % 2 == 0 || !measured[k].perturbed_value.empty() || !measured[k].error.empty())
      reg.assumptions.push_back(std::move(measured[k]));
  reg.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  reg.notes.push_back(fmt::format(
      "targeted study: the {} checks whose utilisation lies within [{:.3g}, {:.3g}] (a {:.0f} % move with an "
      "elasticity up to {:.3g} could carry them across their limit), and the {} assumed values and tool defaults "
      "their cards cite (an input's or the limit's source), each moved by +{:.0f} % and, where the mirror of that "
      "response comes within 5 % of a limit, by -{:.0f} % ({} values not moved back: their mirror stays clear), on its "
      "own, checks only (gaits held at the design's optimum): {} runs; not studied: checks farther from their limits "
      "(taken as robust) and values that reach a card only through an earlier stage (a mass, a length, the gait); "
      "`blue check --assumptions` moves every value",
      near.size(), lo, hi, 100 * options.step, options.max_elasticity, todo.size(), 100 * options.step,
      100 * options.step, predicted_robust, reg.runs));
  return reg;
}

AssumptionRegister sources_register(const design::Design& design) {
  AssumptionRegister reg;
  reg.values = all_values(design);
  reg.notes.push_back("sources only: `blue check --assumptions` measures which checks depend on each assumed value");
  return reg;
}

}  // namespace blue::check
