#pragma once
/// The `printed_parts:` section (inputs of the paper's base and femur checks as printed) and
/// their checks `base.allowable_force`, `femur.allowable_force`, ... : the allowable force of
/// each part from analysis/stress/printed_part.hpp against its design force, with the paper's
/// printed value beside it (flagged above 1 %).
///
///   printed_parts:
///     base:
///       title: Actuator base, motor support
///       material: pla_90
///       strength: 64.93 MPa         # S (Se for a fatigue check)
///       safety_factor: 2
///       bending_lever: 1.57 m
///       section_modulus: 5.645e-7 m^3      # or second_moment + fibre_distance
///       kf: 1.45
///       axial_force: 0 N             # + area when not 0
///       torsion_lever: 0 m           # + polar_section_modulus when not 0
///       design_force: 110 N          # or load_from_belt: stage1 (hub load on the driver shaft)
///       paper: {allowable_force: 8.15 N, text_axial_force: 13 N}
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/check_result.hpp"
#include "analysis/design/design_node.hpp"
#include "analysis/materials/material.hpp"
#include "analysis/stress/printed_part.hpp"

namespace blue::stress {

/// One part as the design file gives it.
struct PartSpec {
  std::string key;       ///< "base" (the check id prefix)
  std::string title;
  std::string material_name;  ///< may be empty
  std::optional<Material> material;
  PartSection section;
  std::optional<double> design_force;     ///< [N]
  std::string load_from_belt;             ///< stage name whose driver hub load is the demand
  std::optional<double> paper_allowable_force;  ///< [N]
  std::optional<double> paper_text_axial_force; ///< [N]: the force the paper's text names
};

/// All parts, in file order.
struct PrintedPartsSpec {
  std::vector<PartSpec> parts;
};

/// Parses `printed_parts:`. Throws InputError with file:line: path for any problem.
PrintedPartsSpec parse_printed_parts(const design::DesignNode& node, const std::map<std::string, Material>& materials);

/// A part's result.
struct PartResult {
  std::string key, title;
  PartSection section;
  AllowableForce allowable;
  double design_force = NAN;        ///< [N] (NaN: no demand given)
  std::string design_force_source;  ///< "design file" or "belt stage1 hub load on the driver shaft"
  std::optional<double> paper_allowable_force;
  /// Allowable force recomputed with the axial force named in the paper's text (when given).
  std::optional<double> allowable_with_text_axial_force;
};

struct PrintedPartsResult {
  std::vector<PartResult> parts;
  std::vector<Check> checks;
};

/// Hub loads [N] on the driver shaft of each belt stage, by stage name (the demand of a part
/// with load_from_belt).
using BeltHubLoads = std::map<std::string, double>;

/// Runs every part's check. A part with load_from_belt needs that stage in `hub_loads`
/// (else InputError). A part with no demand gets a check against a limit of 0 N (pass) and
/// a note saying so.
PrintedPartsResult run_printed_part_checks(const PrintedPartsSpec& spec, const BeltHubLoads& hub_loads);

/// JSON of the result: {"parts": [{key, title, allowable_force_N, design_force_N, paper_allowable_force_N,
/// sigma_axial_Pa, k_sigma_Pa_per_N, k_tau_Pa_per_N, allowable_stress_Pa, ...}]}.
nlohmann::json to_json(const PrintedPartsResult& result);

}  // namespace blue::stress
