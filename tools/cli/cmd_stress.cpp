// blue stress [check|allowable]: the printed-part checks of the design, or one part's
// allowable force from flags.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "analysis/belt/belt_checks.hpp"
#include "core/check_json.hpp"
#include "core/input_error.hpp"
#include "analysis/stress/printed_part.hpp"
#include "analysis/stress/printed_parts.hpp"
#include "tools/cli/cli.hpp"
#include "tools/cli/quantity_option.hpp"
#include "check/design_inputs.hpp"

namespace blue::cli {
namespace {

void run_design(const std::string& path, bool json, Cli& cli) {
  const design::Design d = load_design_or_embedded(path);
  if (!d.printed_parts) throw InputError(d.source_file + ": the design has no 'printed_parts' section");
  // The motor-support demand comes from the belt stage, so run the belt stage when present.
  stress::PrintedPartsResult r;
  if (d.transmission) {
    r = *check::run_transmission_checks(d).printed_parts;
  } else {
    r = stress::run_printed_part_checks(*d.printed_parts, {});
  }
  if (json) {
    nlohmann::json cj = nlohmann::json::array();
    for (const auto& c : r.checks) {
      nlohmann::json j = blue::to_json(c);  // the one Check writer (core/check_json)
      j["paper_differs"] = c.disagrees_with_paper();
      cj.push_back(std::move(j));
    }
    print_json({{"printed_parts", stress::to_json(r)}, {"checks", cj}});
  } else {
    for (std::size_t i = 0; i < r.parts.size(); ++i) {
      const auto& p = r.parts[i];
      const auto& c = r.checks[i];
      std::cout << fmt::format("{} ({})\n", p.title, c.id);
      std::cout << fmt::format("  allowable force  {:.2f} N   (S/fs = {:.2f} MPa, N/A = {:.4f} MPa, Kf L/Z = {:.4g} Pa/N)\n",
                               p.allowable.force, p.allowable.allowable_stress / 1e6, p.allowable.sigma_axial / 1e6,
                               p.allowable.k_sigma);
      if (p.paper_allowable_force)
        std::cout << fmt::format("  paper            {:.2f} N   ({:+.2f} %{})\n", *p.paper_allowable_force,
                                 100 * *c.paper_difference(), c.disagrees_with_paper() ? ", differs by more than 1 %" : "");
      if (!std::isnan(p.design_force))
        std::cout << fmt::format("  design force     {:.2f} N   ({})\n", p.design_force, p.design_force_source);
      std::cout << fmt::format("  verdict          {}\n", to_string(c.verdict));
      for (const auto& n : c.notes) std::cout << "  note: " << n << "\n";
    }
  }
  cli.exit_code = is_failing(overall_verdict(r.checks)) ? 1 : 0;
}

}  // namespace

void register_stress(CLI::App& app, Cli& cli) {
  auto* sub = app.add_subcommand("stress", "Printed-part stress checks: the design's base and femur, or one part");
  sub->require_subcommand(0, 1);
  sub->footer(
      "Criterion (BLUE paper): (sigma^2 + 3 tau^2)/S^2 = 1/fs^2, sigma = N/A + Kf F L/Z, tau = F a_t/Z_t,\n"
      "solved for the allowable force F.\n"
      "Examples:\n"
      "  blue stress                       # the embedded design's printed parts\n"
      "  blue stress check my-robot.yaml --json\n"
      "  blue stress allowable --strength 60 MPa --fs 2 --lever 190 mm --inertia 7.246e-9 m^4 --c 10 mm\n"
      "                        --axial-force 57.5 N --area 2.4e-4 m^2");
  auto json_top = std::make_shared<bool>(false);
  sub->add_flag("--json", *json_top, "Print one JSON document (design mode)");

  auto design_path = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  auto* check = sub->add_subcommand("check", "The design's printed-part checks (base, femur)");
  check->add_option("DESIGN", *design_path, "Design file (default: the embedded BLUE design)");
  check->add_flag("--json", *json, "Print one JSON document");
  check->footer("Examples:\n  blue stress check\n  blue stress check my-robot.yaml --json");
  check->callback([design_path, json, &cli] { run_design(*design_path, *json, cli); });

  struct Args {
    std::string strength, fs, lever, z, inertia, c, kf = "1", axial = "0 N", area, tlever, zt;
    bool json = false;
  };
  auto a = std::make_shared<Args>();
  auto* one = sub->add_subcommand("allowable", "Allowable force of one section from flags");
  add_quantity(one, "--strength", a->strength, "Strength S (Se for a fatigue check), e.g. 64.93 MPa")->required();
  add_quantity(one, "--fs", a->fs, "Safety factor fs")->required();
  add_quantity(one, "--lever", a->lever, "Bending lever L of the force, e.g. 190 mm")->required();
  add_quantity(one, "--z", a->z, "Section modulus Z = I/c, e.g. 5.645e-7 m^3");
  add_quantity(one, "--inertia", a->inertia, "Second moment I (with --c), e.g. 7.246e-9 m^4");
  add_quantity(one, "--c", a->c, "Fibre distance c (with --inertia)");
  add_quantity(one, "--kf", a->kf, "Stress-concentration factor on bending (default 1)");
  add_quantity(one, "--axial-force", a->axial, "Constant axial force N (default 0 N)");
  add_quantity(one, "--area", a->area, "Area A for the axial force");
  add_quantity(one, "--torsion-lever", a->tlever, "Torque per unit force a_t");
  add_quantity(one, "--zt", a->zt, "Polar section modulus Z_t (with --torsion-lever)");
  one->add_flag("--json", a->json, "Print one JSON document");
  one->footer(
      "Example (the paper's actuator base):\n"
      "  blue stress allowable --strength 64.93 MPa --fs 2 --lever 1.57 m --z 5.645e-7 m^3 --kf 1.45");
  one->callback([a, &cli] {
    stress::PartSection s;
    s.strength = parse_flag("--strength", a->strength, units::dim::pressure);
    s.safety_factor = parse_flag("--fs", a->fs, units::dim::none);
    s.bending_lever = parse_flag("--lever", a->lever, units::dim::length);
    if (a->z.empty() == (a->inertia.empty() && a->c.empty()))
      throw InputError("blue stress allowable: give --z, or --inertia and --c");
    if (!a->z.empty()) {
      s.section_modulus = parse_flag("--z", a->z, units::dim::volume);
    } else {
      if (a->inertia.empty() || a->c.empty()) throw InputError("blue stress allowable: --inertia needs --c (and back)");
      const double i = parse_flag("--inertia", a->inertia, units::dim::area * units::dim::area);
      const double c = parse_flag("--c", a->c, units::dim::length);
      require(c > 0, "--c", c, "m", "must be > 0");
      require(i > 0, "--inertia", i, "m^4", "must be > 0");
      s.section_modulus = i / c;
    }
    s.kf = parse_flag("--kf", a->kf, units::dim::none);
    s.axial_force = parse_flag("--axial-force", a->axial, units::dim::force);
    if (!a->area.empty()) s.area = parse_flag("--area", a->area, units::dim::area);
    if (!a->tlever.empty()) s.torsion_lever = parse_flag("--torsion-lever", a->tlever, units::dim::length);
    if (!a->zt.empty()) s.polar_section_modulus = parse_flag("--zt", a->zt, units::dim::volume);
    const stress::AllowableForce f = stress::allowable_force(s);
    if (a->json)
      print_json({{"allowable_force_N", f.force},
                  {"allowable_stress_Pa", f.allowable_stress},
                  {"sigma_axial_Pa", f.sigma_axial},
                  {"k_sigma_Pa_per_N", f.k_sigma},
                  {"k_tau_Pa_per_N", f.k_tau}});
    else
      std::cout << fmt::format("allowable force {:.3f} N (S/fs = {:.3f} MPa, N/A = {:.4f} MPa)\n", f.force,
                               f.allowable_stress / 1e6, f.sigma_axial / 1e6);
    cli.exit_code = 0;
  });

  sub->callback([sub, json_top, &cli] {
    if (sub->get_subcommands().empty()) run_design("", *json_top, cli);
  });
}

}  // namespace blue::cli
