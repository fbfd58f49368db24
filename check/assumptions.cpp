// The assumption register by perturbation: see assumptions.hpp.
#include "check/assumptions.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <regex>

#include <fmt/format.h>

#include "core/input_error.hpp"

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

bool starts_with_any(const std::string& path, std::initializer_list<const char*> prefixes) {
  for (const char* p : prefixes)
    if (path.rfind(p, 0) == 0) return true;
  return false;
}
// Inputs of the shin optimization (and so of its mesh), and of the mass properties.
bool reruns_topopt(const std::string& path) { return starts_with_any(path, {"shin.", "materials.", "robot.dimensions."}); }
bool reruns_mass(const std::string& path) {
  return reruns_topopt(path) || starts_with_any(path, {"bodies.", "robot.joints", "robot.base_frame", "robot.tool"});
}

// Perturbable: an assumed literal number, not zero, not a published comparison value.
bool perturbable(const design::ValueSource& v) {
  if (v.kind != design::SourceKind::assumed) return false;
  if (v.path.find(".paper") != std::string::npos || v.path.rfind("design.", 0) == 0) return false;
  double x;
  std::string rest;
  bool integer;
  return literal(v.value, x, rest, integer) && x != 0;
}

}  // namespace

AssumptionRegister build_assumption_register(const design::Design& design, const Run& base,
                                                      const Options& pipeline, const RegisterOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  AssumptionRegister reg;
  reg.step = options.step;
  reg.values = design::design_sources(design.text, design.source_file);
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
  std::size_t done = 0;
  for (const design::ValueSource* v : todo) {
    ++done;
    AssumptionInfluence a;
    a.source = *v;
    double x = 0;
    std::string rest;
    bool integer = false;
    literal(v->value, x, rest, integer);
    if (!options.quiet && options.progress) {
      ProgressEvent e;
      e.stage = "assumptions";
      e.index = done;
      e.count = todo.size();
      e.text = fmt::format("      assumptions {}/{}: {} = {}", done, todo.size(), v->path, v->value);
      options.progress(e);
    }
    std::optional<Run> moved;
    std::string why;
    for (double sign : {1.0, -1.0}) {
      double y = x * (1 + sign * options.step);
      if (integer) {
        y = std::round(y);
        if (y == x) y = x + sign;
      }
      const std::string text = integer ? fmt::format("{:.0f}", y) : fmt::format("{:.6g}{}", y, rest);
      std::vector<design::Override> o = design.overrides;
      o.push_back({v->path, text});
      try {
        const design::Design d = design::load_design_text(design.text, design.source_file, o);
        Options po = quiet;
        if (!reruns_topopt(v->path)) po.reuse = &base;
        po.reuse_mass = !reruns_mass(v->path);
        moved = run_check(d, po);
        ++reg.runs;
        a.perturbed_value = text;
        a.relative_change = (y - x) / x;
        break;
      } catch (const std::exception& e) {
        if (why.empty()) why = "set to " + text + ": " + e.what();  // the first refusal says why
      }
    }
    if (!moved) {
      a.error = why;
      reg.assumptions.push_back(std::move(a));
      continue;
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
    reg.assumptions.push_back(std::move(a));
  }
  std::stable_sort(reg.assumptions.begin(), reg.assumptions.end(),
                   [](const AssumptionInfluence& p, const AssumptionInfluence& q) {
                     if (p.flips_verdict != q.flips_verdict) return p.flips_verdict;
                     return p.influence > q.influence;
                   });
  reg.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  reg.notes.push_back(fmt::format(
      "each assumed literal number moved by {:+.0f} % (-{:.0f} % where the design refuses the increase; integers by "
      "at least 1) and every check run again: {} runs in {:.1f} s; the shin optimization was reused except for shin, "
      "material and dimension values, the mass properties except for those and body and joint values",
      100 * options.step, 100 * options.step, reg.runs, reg.seconds));
  reg.notes.push_back("influence = largest |elasticity| of a check's utilisation, (du/u)/(dv/v); values written as "
                      "expressions of other values (e.g. `femur - 10 mm`) are not inputs of their own and are not moved");
  return reg;
}

AssumptionRegister sources_register(const design::Design& design) {
  AssumptionRegister reg;
  reg.values = design::design_sources(design.text, design.source_file);
  reg.notes.push_back("sources only: `blue check --assumptions` measures which checks depend on each assumed value");
  return reg;
}

}  // namespace blue::check
