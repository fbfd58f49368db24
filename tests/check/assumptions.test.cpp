// The assumption register of `blue check --assumptions` (check/assumptions.hpp): every
// assumed number moved by a step and the checks run again; the elasticities it reports are
// checked against the closed forms of the femur equation (paper, "Femur": the allowable force
// F = (S/fs - N/A) Z / (Kf L), so its utilisation u = F_design / F is proportional to the lever
// L and, with Z = I / c, to the fibre distance c: elasticity exactly 1 for c, and for the
// design's L = femur - 10 mm, (Δfemur / L) / (Δfemur / femur) = 0.20 / 0.19 = 20/19). That is the
// stated case (femur.allowable_force_stated: the paper's 110 N); the motions' case
// (femur.allowable_force) uses F = M_b / L, so its utilisation M_b Kf / ((S/fs - |N|/A) Z) does
// not depend on L and is again proportional to c.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "analysis/design/design.hpp"
#include "reports/render.hpp"
#include "reports/views.hpp"
#include "check/assumptions.hpp"
#include "check/pipeline.hpp"
#include "check/stage_cache.hpp"
#include "reports/results.hpp"

using Catch::Matchers::Contains;
using namespace blue;

namespace {
const check::CheckResponse* response(const check::AssumptionRegister& r, const std::string& path,
                                       const std::string& check) {
  for (const auto& a : r.assumptions)
    if (a.source.path == path)
      for (const auto& c : a.affected)
        if (c.check == check) return &c;
  return nullptr;
}
}  // namespace

TEST_CASE("assumption register: the femur's fibre distance and length move its allowable force as the equation says",
          "[tools][assumptions]") {
  // PLA's Sut raised to 65 MPa so that the paper's femur strength of 60 MPa is a valid input
  // (a strength above Sut makes the check invalid: analysis/materials/strength_validity.hpp).
  const design::Design d = design::load_embedded_design({{"materials.pla_90.ultimate_strength", "65 MPa"}});
  check::Options po;
  po.quiet = true;
  const check::Run base = check::run_check(d, po);
  check::RegisterOptions ro;
  ro.quiet = true;
  ro.only_under = {"printed_parts.femur.fibre_distance", "robot.dimensions.femur"};
  const check::AssumptionRegister reg = check::build_assumption_register(d, base, po, ro);
  REQUIRE(reg.assumptions.size() == 2);
  CHECK(reg.runs == 2);

  const auto* c = response(reg, "printed_parts.femur.fibre_distance", "femur.allowable_force_stated");
  REQUIRE(c);
  CHECK(c->elasticity == Approx(1.0).epsilon(1e-9));
  const auto* cm = response(reg, "printed_parts.femur.fibre_distance", "femur.allowable_force");
  REQUIRE(cm);
  CHECK(cm->elasticity == Approx(1.0).epsilon(1e-9));
  // BLUE's femur (valid with that Sut) passes at utilisation 0.969; 10 % more fibre distance makes it fail.
  CHECK(c->verdict == Verdict::pass);
  CHECK(c->perturbed_verdict == Verdict::fail);
  const auto fibre = std::find_if(reg.assumptions.begin(), reg.assumptions.end(), [](const auto& a) {
    return a.source.path == "printed_parts.femur.fibre_distance";
  });
  CHECK(fibre->flips_verdict);
  CHECK(fibre->affected.size() == 2);  // the femur's two cases; nothing else reads it

  const auto* l = response(reg, "robot.dimensions.femur", "femur.allowable_force_stated");
  REQUIRE(l);
  CHECK(l->elasticity == Approx(20.0 / 19.0).epsilon(1e-9));

  // In the report: the register, and the dependence on each card it moves.
  check::Run with = base;
  with.assumptions = reg;
  const std::string html = reports::html_report(with, reports::figures(with), reports::tables(with));
  CHECK_THAT(html, Contains("Assumption register") && Contains("<code>printed_parts.femur.fibre_distance</code>"));
  CHECK_THAT(html, Contains("Depends on (assumed):</b> robot.dimensions.femur = 0.20 m (e = 1.1); "
                            "printed_parts.femur.fibre_distance = 10 mm (e = 1)"));
  // Both flip the femur's verdict; the femur length moves more checks, and more: it comes first.
  const nlohmann::json j = reports::to_json(with);
  CHECK(j["assumptions"]["assumptions"][0]["path"] == "robot.dimensions.femur");
  CHECK(j["assumptions"]["assumptions"][0]["flips_verdict"] == true);
  CHECK(j["assumptions"]["assumptions"][0]["influence"].get<double>() > 1.0);

  // Fragile verdicts: the femur's stated case passes at 0.969 and fails when either value moves
  // +10 % (u ∝ c, and u ∝ L with elasticity 20/19): both are listed, in results.json fragile[]
  // and on page 1 of the report (the Failures section).
  const std::vector<check::FragileVerdict> fragile = check::fragile_verdicts(reg);
  const auto flip = std::find_if(fragile.begin(), fragile.end(), [](const check::FragileVerdict& f) {
    return f.check == "femur.allowable_force_stated" && f.assumption == "printed_parts.femur.fibre_distance";
  });
  REQUIRE(flip != fragile.end());
  CHECK(flip->verdict_before == Verdict::pass);
  CHECK(flip->verdict_after == Verdict::fail);
  CHECK(flip->step == Approx(0.1));
  bool in_json = false;
  for (const auto& f : j["fragile"])
    in_json = in_json || (f["check"] == "femur.allowable_force_stated" && f["assumption"] == "printed_parts.femur.fibre_distance" &&
                          f["verdict_after"] == "fail" && f["step"].get<double>() == Approx(0.1));
  CHECK(in_json);
  const auto failures = html.find("<section id=\"failures\">"), summary = html.find("<section id=\"summary\">");
  const auto listed = html.find("femur.allowable_force_stated: pass -&gt; fail when printed_parts.femur.fibre_distance");
  REQUIRE(listed != std::string::npos);
  CHECK(failures < listed);
  CHECK(listed < summary);

  // A plain check measured nothing: no list pretending robustness, but "not computed".
  check::Run plain = base;
  plain.assumptions = check::sources_register(d);
  CHECK(reports::to_json(plain)["fragile"].is_null());
  CHECK_THAT(reports::html_report(plain, {}, {}), Contains("Fragile verdicts") && Contains("Not computed"));
}

TEST_CASE("assumption register: the tool's defaults (shin deflection limit, continuous current 25 % of stall) are "
          "movable inputs labelled tool default",
          "[tools][assumptions][tool-default]") {
  const design::Design d = design::load_embedded_design();
  const std::vector<design::ValueSource> defaults = check::tool_defaults(d);
  auto find = [&](const std::vector<design::ValueSource>& v, const std::string& path) {
    return std::find_if(v.begin(), v.end(), [&](const design::ValueSource& s) { return s.path == path; });
  };
  // BLUE states neither: 1 % of its 130 mm hole spacing, and 25 % of the Pololu 37D's 5.5 A stall current.
  const auto shin = find(defaults, "shin.max_deflection");
  REQUIRE(shin != defaults.end());
  CHECK(shin->value == "1.3 mm");
  CHECK(shin->kind == design::SourceKind::tool_default);
  CHECK(std::string(design::to_string(shin->kind)) == "tool default");
  const auto cur = find(defaults, "motor.continuous_current");
  REQUIRE(cur != defaults.end());
  CHECK(cur->value == "1.375 A");
  // The register without measurement lists them beside the design's values.
  const check::AssumptionRegister sources = check::sources_register(d);
  CHECK(find(sources.values, "shin.max_deflection") != sources.values.end());
  // A design that states the value has no default for it.
  const design::Design stated = design::load_embedded_design({{"shin.max_deflection", "2 mm"}});
  const std::vector<design::ValueSource> none = check::tool_defaults(stated);
  CHECK(find(none, "shin.max_deflection") == none.end());

  // Moved by +10 %: the RMS current check's limit is I_cont itself (u ∝ 1 / I_cont: elasticity
  // (1/1.1 - 1)/0.1 = -0.9091); the RMS torque's is η N kφ (I_cont - I_nl) with I_nl = 0.2 A
  // (Pololu 37D datasheet): u ∝ 1 / (I_cont - I_nl), elasticity (1.175/1.3125 - 1)/0.1 = -1.0476.
  check::Options po;
  po.quiet = true;
  const check::Run base = check::run_check(d, po);
  check::RegisterOptions ro;
  ro.quiet = true;
  ro.only_under = {"motor.continuous_current"};
  const check::AssumptionRegister reg = check::build_assumption_register(d, base, po, ro);
  REQUIRE(reg.assumptions.size() == 1);
  CHECK(reg.assumptions[0].source.kind == design::SourceKind::tool_default);
  const auto* i = response(reg, "motor.continuous_current", "motor.r_hip_abduction.rms_current");
  REQUIRE(i);
  CHECK(i->elasticity == Approx((1.0 / 1.1 - 1.0) / 0.1).epsilon(1e-6));
  const auto* t = response(reg, "motor.continuous_current", "motor.r_hip_abduction.rms_torque");
  REQUIRE(t);
  CHECK(t->elasticity == Approx((1.175 / 1.3125 - 1.0) / 0.1).epsilon(1e-6));
}

TEST_CASE("fragile study of a plain check: only the values cited by the cards near their limit move, both ways, "
          "and a flip is measured (the bearing slope's limit -10 %)",
          "[tools][assumptions][fragile]") {
  // BLUE: transmission_shaft.bearing_slope passes at slope 0.97638 mrad against the stated
  // max_bearing_slope 0.001 rad (u = 0.976, results.json); the slope does not depend on its
  // limit, so -10 % of the limit gives u = 0.976 / 0.9 = 1.085 exactly: fail.
  const design::Design d = design::load_embedded_design();
  check::StageCache cache;
  check::Options po;
  po.quiet = true;
  po.cache = &cache;
  const check::Run base = check::run_check(d, po);
  const check::AssumptionRegister s = check::fragile_study(d, base, po);
  CHECK(s.targeted);
  REQUIRE(s.checks_studied > 0);
  REQUIRE(s.values_moved > 0);
  // Every moved value is an assumption or tool default that a studied card cites.
  std::set<std::string> cited;
  const double lo = std::pow(0.9, 3), hi = 1 / lo;
  int near = 0;
  for (const Check& c : base.checks) {
    const double u = utilisation(c);
    if (!(std::isfinite(u) && u >= lo && u <= hi) || below_noise_floor(c) || c.verdict == Verdict::invalid) continue;
    ++near;
    for (const SourceRef& x : c.input_sources) cited.insert(x.path);
    cited.insert(c.limit_source->path);
  }
  CHECK(near == s.checks_studied);
  for (const check::AssumptionInfluence& a : s.assumptions) {
    INFO(a.source.path);
    CHECK(cited.count(a.source.path) == 1);
    CHECK((a.source.kind == design::SourceKind::assumed || a.source.kind == design::SourceKind::tool_default));
  }
  CHECK(s.runs <= 2 * s.values_moved);
  CHECK(s.runs >= s.values_moved);
  const std::vector<check::FragileVerdict> f = check::fragile_verdicts(s);
  const auto slope = std::find_if(f.begin(), f.end(), [](const check::FragileVerdict& x) {
    return x.check == "transmission_shaft.bearing_slope" && x.assumption == "transmission.transmission_shaft.max_bearing_slope";
  });
  REQUIRE(slope != f.end());
  CHECK(slope->step == Approx(-0.1));
  CHECK(slope->verdict_before == Verdict::pass);
  CHECK(slope->verdict_after == Verdict::fail);
  CHECK(slope->utilisation_after == Approx(slope->utilisation_before / 0.9).epsilon(1e-9));
  // No warn <-> pass change is a flip: every listed one crosses the pass/fail line.
  for (const check::FragileVerdict& x : f) CHECK(is_failing(x.verdict_before) != is_failing(x.verdict_after));
  // results.json fragile[] and page 1 list it for a plain check.
  check::Run with = base;
  with.assumptions = check::sources_register(d);
  with.fragile_study = s;
  const nlohmann::json j = reports::to_json(with);
  REQUIRE(j["fragile"].is_array());
  CHECK(j["fragile"].size() == f.size());
  const std::string html = reports::html_report(with, {}, {});
  const auto failures = html.find("<section id=\"failures\">"), summary = html.find("<section id=\"summary\">");
  const auto listed = html.find("transmission_shaft.bearing_slope: pass -&gt; fail when transmission.transmission_shaft.max_bearing_slope");
  REQUIRE(listed != std::string::npos);
  CHECK(failures < listed);
  CHECK(listed < summary);
}

TEST_CASE("fragile study: the stages after the last one holding a studied check are not run, and the verdicts, "
          "responses and runs are those of a study that runs every stage",
          "[tools][assumptions][fragile]") {
  // BLUE's studied checks (utilisation within [0.729, 1.372]) are the motors' (dynamics stage)
  // and the belts', the requirement's and the bearing slope's (transmission stage): the shin and
  // urdf stages come after both and read only earlier stages, so their checks cannot matter.
  const design::Design d = design::load_embedded_design();
  check::StageCache cache;
  check::Options po;
  po.quiet = true;
  po.cache = &cache;
  const check::Run base = check::run_check(d, po);
  const std::size_t shin_runs = cache.misses_by_stage()["shin"], urdf_runs = cache.misses_by_stage()["urdf"];
  const check::AssumptionRegister s = check::fragile_study(d, base, po);
  REQUIRE(s.runs > 0);
  CHECK(cache.misses_by_stage()["shin"] == shin_runs);
  CHECK(cache.misses_by_stage()["urdf"] == urdf_runs);
  CHECK(cache.misses_by_stage()["transmission"] > 1);
  // Every stage (until the last one, urdf): on a cache of its own, from the same base run.
  check::StageCache all_cache;
  check::Options all = po;
  all.cache = &all_cache;
  all.until = "urdf";
  const check::Run base_all = check::run_check(d, all);
  const check::AssumptionRegister every = check::fragile_study(d, base_all, all);
  CHECK(all_cache.misses_by_stage()["shin"] > 1);
  CHECK(every.runs == s.runs);
  CHECK(every.checks_studied == s.checks_studied);
  CHECK(every.values_moved == s.values_moved);
  REQUIRE(every.assumptions.size() == s.assumptions.size());
  for (std::size_t i = 0; i < s.assumptions.size(); ++i) {
    const check::AssumptionInfluence &a = s.assumptions[i], &b = every.assumptions[i];
    INFO(a.source.path << " " << a.perturbed_value);
    CHECK(a.source.path == b.source.path);
    CHECK(a.perturbed_value == b.perturbed_value);
    CHECK(a.error == b.error);
    CHECK(a.flips_verdict == b.flips_verdict);
    REQUIRE(a.affected.size() == b.affected.size());
    for (std::size_t k = 0; k < a.affected.size(); ++k) {
      CHECK(a.affected[k].check == b.affected[k].check);
      CHECK(a.affected[k].perturbed == b.affected[k].perturbed);
      CHECK(a.affected[k].perturbed_verdict == b.affected[k].perturbed_verdict);
    }
  }
  const std::vector<check::FragileVerdict> f = check::fragile_verdicts(s), g = check::fragile_verdicts(every);
  REQUIRE(f.size() == g.size());
  REQUIRE_FALSE(f.empty());  // BLUE has fragile verdicts (the bearing slope's, the hip motors')
  for (std::size_t i = 0; i < f.size(); ++i) {
    CHECK(f[i].check == g[i].check);
    CHECK(f[i].assumption == g[i].assumption);
    CHECK(f[i].utilisation_after == g[i].utilisation_after);
  }
}
