// blue shaft section|marin|check: one shaft section from flags, the Marin factors, and the
// design's shafts under the belt loads.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "analysis/belt/belt_checks.hpp"
#include "core/check_json.hpp"
#include "core/input_error.hpp"
#include "analysis/shaft/fatigue.hpp"
#include "analysis/shaft/marin.hpp"
#include "tools/cli/cli.hpp"
#include "tools/cli/quantity_option.hpp"
#include "check/design_inputs.hpp"

namespace blue::cli {
namespace {

nlohmann::json finite_or_text(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json("unloaded"); }
// A safety factor for the terminal: "unloaded" for a section with no stress (n = +inf).
std::string factor_text(double v) { return std::isfinite(v) ? fmt::format("{:.2f}", v) : "unloaded"; }

// Help text of --table, with the default.
std::string table_help() {
  return std::string("Edition of Shigley's Table 6-2 for the surface factor ka: 9th|10th|11th (default ") +
         shaft::to_string(shaft::kDefaultMarinTable) + "; 9th and 10th are the same table)";
}

// The Marin factors as JSON: the factors, the table edition and its surface constants.
nlohmann::json marin_json(const shaft::MarinFactors& f) {
  return {{"ka", f.ka}, {"kb", f.kb}, {"kc", f.kc}, {"kd", f.kd}, {"ke", f.ke}, {"se_prime_Pa", f.se_prime},
          {"se_Pa", f.se}, {"marin_table", shaft::to_string(f.table)}, {"surface_a", f.surface.a},
          {"surface_b", f.surface.b}};
}

// "ka = 4.51 (Sut/MPa)^-0.265, Shigley 10th ed. Table 6-2" for the terminal.
std::string surface_text(const shaft::MarinFactors& f) {
  return fmt::format("ka = {:.4g} (Sut/MPa)^{:.4g}, Shigley {} ed. Table 6-2 (--table 9th|10th|11th)", f.surface.a,
                     f.surface.b, shaft::to_string(f.table));
}

shaft::MarinFactors marin_from_flags(const std::string& sut_text, const std::string& finish, const std::string& d_text,
                                     const std::string& reliability, const std::string& temperature,
                                     const std::string& load, const std::string& table) {
  shaft::MarinInput in;
  in.table = shaft::parse_marin_table(table, "--table");
  in.ultimate_strength = parse_flag("--sut", sut_text, units::dim::pressure);
  in.finish = shaft::parse_finish(finish, "--finish");
  if (!d_text.empty()) {
    in.diameter = parse_flag("--d", d_text, units::dim::length);
    require(*in.diameter > 0, "--d", *in.diameter, "m", "must be > 0");
  }
  if (!reliability.empty()) in.reliability = parse_flag("--reliability", reliability, units::dim::none);
  if (!temperature.empty()) in.temperature = parse_flag("--temperature", temperature, units::dim::temperature);
  if (load == "axial") in.load = shaft::LoadType::axial;
  else if (load == "torsion") in.load = shaft::LoadType::torsion;
  else if (load != "bending") throw InputError("--load = " + load + ": must be one of bending, axial, torsion");
  return shaft::marin(in);
}

void register_section(CLI::App& parent, Cli& cli) {
  struct Args {
    std::string ma = "0 N*m", ta = "0 N*m", mm = "0 N*m", tm = "0 N*m", kf = "1", kfs = "1";
    std::string se, sy, sut, finish, reliability, temperature, n, d, bore;
    std::string table = shaft::to_string(shaft::kDefaultMarinTable);
    bool json = false;
  };
  auto a = std::make_shared<Args>();
  auto* sub = parent.add_subcommand("section", "Fatigue (4 criteria) and yield of one round shaft section");
  add_quantity(sub, "--ma", a->ma, "Alternating bending moment Ma (e.g. 70 N*m)");
  add_quantity(sub, "--ta", a->ta, "Alternating torque Ta");
  add_quantity(sub, "--mm", a->mm, "Mean bending moment Mm");
  add_quantity(sub, "--tm", a->tm, "Mean torque Tm");
  add_quantity(sub, "--kf", a->kf, "Fatigue stress-concentration factor, bending (>= 1)");
  add_quantity(sub, "--kfs", a->kfs, "Fatigue stress-concentration factor, torsion (>= 1)");
  add_quantity(sub, "--se", a->se, "Fully corrected endurance limit Se (e.g. 210 MPa)");
  add_quantity(sub, "--sy", a->sy, "Yield strength Sy")->required();
  add_quantity(sub, "--sut", a->sut, "Ultimate strength Sut (Goodman, Gerber; Se from Marin without --se)");
  sub->add_option("--finish", a->finish, "Surface finish for the Marin Se: ground|machined|cold-drawn|hot-rolled|as-forged");
  add_quantity(sub, "--reliability", a->reliability, "Reliability for the Marin Se (e.g. 99 %)");
  add_quantity(sub, "--temperature", a->temperature, "Temperature for the Marin Se (e.g. 20 degC)");
  sub->add_option("--table", a->table, table_help());
  add_quantity(sub, "--n", a->n, "Design factor: print the minimum diameter d_m for each criterion");
  add_quantity(sub, "--d", a->d, "Diameter: print the safety factor n for each criterion and n_yield");
  add_quantity(sub, "--bore", a->bore, "Bore of a hollow section (with --d, or with --n for the outer diameter)");
  sub->add_flag("--json", a->json, "Print one JSON document");
  sub->footer(
      "Criteria keys: asme_elliptic, goodman, gerber, soderberg (Shigley's Mechanical Engineering\n"
      "Design 9th/10th ed., eqs. 7-7 to 7-16). Rotating shaft: bending is fully reversed (--ma),\n"
      "steady torque is --tm. Without --se, give --sut, --finish and --d for the Marin Se\n"
      "(surface factor from Shigley's Table 6-2 of the --table edition, default 10th).\n"
      "Examples:\n"
      "  blue shaft section --ma 70 N*m --tm 45 N*m --kf 1.81 --kfs 1.49 --se 375 MPa --sy 1130 MPa --n 2.5\n"
      "  blue shaft section --ma 142 N*m --tm 124 N*m --kf 1.58 --kfs 1.37 --sut 724 MPa --sy 565 MPa\n"
      "                     --finish machined --reliability 99% --d 28 mm --json");
  sub->callback([a, &cli] {
    if (a->n.empty() == a->d.empty()) throw InputError("blue shaft section: give exactly one of --n or --d");
    shaft::SectionLoads l;
    l.moment_alternating = parse_flag("--ma", a->ma, units::dim::torque);
    l.torque_alternating = parse_flag("--ta", a->ta, units::dim::torque);
    l.moment_mean = parse_flag("--mm", a->mm, units::dim::torque);
    l.torque_mean = parse_flag("--tm", a->tm, units::dim::torque);
    l.kf = parse_flag("--kf", a->kf, units::dim::none);
    l.kfs = parse_flag("--kfs", a->kfs, units::dim::none);
    require(l.kf >= 1, "--kf", l.kf, "", "must be >= 1");
    require(l.kfs >= 1, "--kfs", l.kfs, "", "must be >= 1");
    shaft::Strengths st;
    st.sy = parse_flag("--sy", a->sy, units::dim::pressure);
    require(st.sy > 0, "--sy", st.sy, "Pa", "must be > 0");
    if (!a->sut.empty()) {
      st.sut = parse_flag("--sut", a->sut, units::dim::pressure);
      require(st.sut > 0, "--sut", st.sut, "Pa", "must be > 0");
    }
    double bore = 0;
    if (!a->bore.empty()) {
      bore = parse_flag("--bore", a->bore, units::dim::length);
      require(bore >= 0, "--bore", bore, "m", "must be >= 0");
    }
    nlohmann::json j;
    std::optional<shaft::MarinFactors> mf;
    if (!a->se.empty()) {
      st.se = parse_flag("--se", a->se, units::dim::pressure);
      require(st.se > 0, "--se", st.se, "Pa", "must be > 0");
    } else {
      if (a->sut.empty() || a->finish.empty() || a->d.empty())
        throw InputError("blue shaft section: without --se, give --sut, --finish and --d for the Marin endurance limit");
      mf = marin_from_flags(a->sut, a->finish, a->d, a->reliability, a->temperature, "bending", a->table);
      st.se = mf->se;
      j["marin"] = marin_json(*mf);
    }
    j["se_Pa"] = st.se;
    if (!a->d.empty()) {
      const double d = parse_flag("--d", a->d, units::dim::length);
      require(d > 0, "--d", d, "m", "must be > 0");
      const shaft::VonMises vm = shaft::von_mises(d, bore, l);
      nlohmann::json n;
      for (auto c : shaft::all_criteria()) {
        if ((c == shaft::Criterion::goodman || c == shaft::Criterion::gerber) && std::isnan(st.sut)) continue;
        n[shaft::to_string(c)] = finite_or_text(shaft::safety_factor(c, vm, st));
      }
      j["n"] = n;
      j["n_yield"] = finite_or_text(shaft::yield_factor(vm, st));
      j["sigma_a_Pa"] = vm.alternating;
      j["sigma_m_Pa"] = vm.mean;
      j["sigma_max_Pa"] = vm.maximum;
      j["d_mm"] = d * 1e3;
    } else {
      const double n = parse_flag("--n", a->n, units::dim::none);
      require(n > 0, "--n", n, "", "must be > 0");
      nlohmann::json dm, dmm;
      for (auto c : shaft::all_criteria()) {
        if ((c == shaft::Criterion::goodman || c == shaft::Criterion::gerber) && std::isnan(st.sut)) continue;
        const double d = bore > 0 ? shaft::minimum_outer_diameter(c, l, st, n, bore) : shaft::minimum_diameter(c, l, st, n);
        dm[shaft::to_string(c)] = d;
        dmm[shaft::to_string(c)] = d * 1e3;
      }
      j["d_m"] = dm;
      j["d_mm"] = dmm;
      j["n"] = n;
    }
    require_finite_json(j);  // the table must not print inf or NaN either (exit 3)
    if (a->json) {
      print_json(j);
    } else {
      std::cout << fmt::format("Se = {:.2f} MPa{}\n", st.se / 1e6, mf ? " (Marin)" : "");
      if (mf)
        std::cout << fmt::format("  ka {:.4f}  kb {:.4f}  kc {:.4f}  kd {:.4f}  ke {:.4f}\n  {}\n", mf->ka, mf->kb, mf->kc,
                                 mf->kd, mf->ke, surface_text(*mf));
      if (j.contains("d_m")) {
        std::cout << fmt::format("minimum diameter d_m for n = {:.3g}:\n", j["n"].get<double>());
        for (auto it = j["d_mm"].begin(); it != j["d_mm"].end(); ++it)
          std::cout << fmt::format("  {:<14} {:.4f} mm\n", it.key(), it.value().get<double>());
      } else {
        std::cout << fmt::format("d = {:.4g} mm: sigma'_a {:.3f} MPa, sigma'_m {:.3f} MPa\n", j["d_mm"].get<double>(),
                                 j["sigma_a_Pa"].get<double>() / 1e6, j["sigma_m_Pa"].get<double>() / 1e6);
        for (auto it = j["n"].begin(); it != j["n"].end(); ++it)
          std::cout << fmt::format("  n {:<14} {}\n", it.key(), it.value().is_number() ? fmt::format("{:.4g}", it.value().get<double>()) : "unloaded");
        std::cout << fmt::format("  n_yield          {}\n", j["n_yield"].is_number() ? fmt::format("{:.4g}", j["n_yield"].get<double>()) : "unloaded");
      }
    }
    cli.exit_code = 0;
  });
}

void register_marin(CLI::App& parent, Cli& cli) {
  struct Args {
    std::string sut, finish, d, reliability, temperature, load = "bending";
    std::string table = shaft::to_string(shaft::kDefaultMarinTable);
    bool json = false;
  };
  auto a = std::make_shared<Args>();
  auto* sub = parent.add_subcommand("marin", "Marin factors and the endurance limit Se of a steel part");
  add_quantity(sub, "--sut", a->sut, "Ultimate tensile strength (e.g. 520 MPa, 105 kpsi)")->required();
  sub->add_option("--finish", a->finish, "ground|machined|cold-drawn|hot-rolled|as-forged")->required();
  add_quantity(sub, "--d", a->d, "Diameter of a rotating round section (kb); none: kb = 1");
  add_quantity(sub, "--reliability", a->reliability, "Reliability (e.g. 99 %); default 50 % (ke = 1)");
  add_quantity(sub, "--temperature", a->temperature, "Operating temperature (e.g. 250 degC); none: kd = 1");
  sub->add_option("--load", a->load, "bending|axial|torsion (kc); default bending");
  sub->add_option("--table", a->table, table_help());
  sub->add_flag("--json", a->json, "Print one JSON document");
  sub->footer(
      "Prints ka, kb, kc, kd, ke, se_prime_Pa, se_Pa, marin_table, surface_a, surface_b (Shigley's Mechanical\n"
      "Engineering Design, eqs. 6-8 to 6-29 of the 9th/10th ed.). ka = a Sut^b takes a, b from Table 6-2 of\n"
      "the edition given by --table (default 10th; the 11th ed. refitted every row, e.g. as-forged 54.9/-0.758).\n"
      "Examples:\n"
      "  blue shaft marin --sut 520 MPa --finish machined\n"
      "  blue shaft marin --sut 520 MPa --finish as-forged --table 11th\n"
      "  blue shaft marin --sut 1226 MPa --finish machined --d 22 mm --json");
  sub->callback([a, &cli] {
    const shaft::MarinFactors f =
        marin_from_flags(a->sut, a->finish, a->d, a->reliability, a->temperature, a->load, a->table);
    if (a->json) print_json(marin_json(f));
    else
      std::cout << fmt::format("ka {:.4f}  ({})\nkb {:.4f}\nkc {:.4f}\nkd {:.4f}\nke {:.4f}\nSe' {:.2f} MPa\nSe {:.2f} MPa\n",
                               f.ka, surface_text(f), f.kb, f.kc, f.kd, f.ke, f.se_prime / 1e6, f.se / 1e6);
    cli.exit_code = 0;
  });
}

void register_shaft_check(CLI::App& parent, Cli& cli) {
  auto design_path = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto* sub = parent.add_subcommand("check", "The design's shafts under the belt loads (sections, deflection, critical speed)");
  sub->add_option("DESIGN", *design_path, "Design file (default: the embedded BLUE design)");
  sub->add_flag("--json", *json, "Print one JSON document");
  sub->footer(
      "A steel shaft without endurance_limit gets the Marin Se, its surface factor from Shigley's Table 6-2\n"
      "of the edition in the shaft's marin_table: 9th|10th|11th (default 10th), stated in the notes.\n"
      "Examples:\n  blue shaft check\n  blue shaft check my-robot.yaml --json");
  sub->callback([design_path, json, &cli] {
    const design::Design d = load_design_or_embedded(*design_path);
    const belt::TransmissionResult r = check::run_transmission_checks(d);
    std::vector<Check> checks;
    for (const auto* s : {&r.transmission_shaft, &r.internal_shaft})
      if (*s) checks.insert(checks.end(), (*s)->checks.begin(), (*s)->checks.end());
    if (*json) {
      nlohmann::json out = belt::to_json(r)["shafts"];
      nlohmann::json cj = nlohmann::json::array();
      for (const auto& c : checks) cj.push_back(blue::to_json(c));  // the one Check writer (core/check_json)
      print_json({{"shafts", out}, {"checks", cj}});
    } else {
      for (const auto* s : {&r.transmission_shaft, &r.internal_shaft}) {
        if (!*s) continue;
        const auto& sr = **s;
        std::cout << fmt::format("{}: reactions A {:.1f} N, B {:.1f} N; critical speed {:.0f} rpm\n", sr.name,
                                 sr.response.ra, sr.response.rb, sr.critical_speed * 60 / (2 * M_PI));
        std::cout << "  section                                  d mm   M N*m   T N*m   Kf    Kfs   Se MPa  n_ASME  n_y    Ta N*m\n";
        for (const auto& sc : sr.sections)
          std::cout << fmt::format("  {:<38} {:>5.2f} {:>7.3f} {:>7.3f} {:>5.2f} {:>5.2f} {:>7.1f} {:>7} {:>6} {:>7.2f}\n",
                                   sc.where, sc.diameter * 1e3, sc.moment, sc.torque, sc.kf, sc.kfs, sc.se / 1e6,
                                   factor_text(sc.n.at("asme_elliptic")), factor_text(sc.n_yield), sc.torque_capacity);
        for (const auto& n : sr.notes) std::cout << "  note: " << n << "\n";
      }
      for (const auto& c : checks)
        std::cout << fmt::format("  {:<36} {:>10.4g} {:<4} limit {:>9.4g}  {:<4}{}\n", c.id, c.value, c.unit, c.limit,
                                 to_string(c.verdict), c.paper_value ? fmt::format("  paper {:.4g}", *c.paper_value) : "");
    }
    cli.exit_code = is_failing(overall_verdict(checks)) ? 1 : 0;
  });
}

}  // namespace

void register_shaft(CLI::App& app, Cli& cli) {
  auto* sub = app.add_subcommand("shaft", "Shafts: one section from flags, Marin factors, the design's shafts");
  sub->require_subcommand(1);
  sub->footer(
      "Examples:\n"
      "  blue shaft section --ma 70 N*m --tm 45 N*m --kf 1.81 --kfs 1.49 --se 375 MPa --sy 1130 MPa --n 2.5\n"
      "  blue shaft marin --sut 520 MPa --finish machined\n"
      "  blue shaft check");
  register_section(*sub, cli);
  register_marin(*sub, cli);
  register_shaft_check(*sub, cli);
}

}  // namespace blue::cli
