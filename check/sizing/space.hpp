#pragma once
/// The design space of `blue size`: design variables, each a set of design paths (as
/// `blue check --set` names them, analysis/design/overrides.hpp) and the discrete values they may
/// take, written as the design file writes them (`9.525 mm`, `pololu_37d_12v_50`). A candidate
/// design is one value per variable, i.e. a list of overrides applied to the design.
///
/// `--vary SPEC` forms:
///   PATH=V1,V2,...                 e.g. transmission.stages.stage1.belt_width=6.35mm,9.525mm
///   PATH=FROM:TO:STEP              same unit on all three, e.g. driver.current_limit=1A:2.5A:0.5A
///   PATH&PATH2=V1,V2               one value written to several paths (bodies.defaults.infill&shin.infill=70%,90%)
///   PATH&PATH2=A1/B1,A2/B2         a value per path (stage1.driver_teeth&stage1.driven_teeth=15/20,12/16)
///   motor=rated                    every catalogue motor, each at its rated voltage (motor.model&driver.supply_voltage)
///   motor=M1,M2                    these catalogue motors for every joint (motor.model)
/// A --vary on the path of a default variable replaces it; others are added.
///
/// Default space (default_space), from the design's own sections:
///   motor         motor.model over the catalogue motors rated at the design's supply voltage
///   current_limit driver.current_limit over 1.5 A and 2 A (the L298N's DC rating is 2 A)
///                 and the design's value
///   <stage> teeth driver/driven tooth pairs from stock pulleys (belt_solve.hpp's stock list)
///                 that fit the stage's belt: the design's pair and the nearest ratios at least
///                 8 % below and above it
///   <stage> width the pitch's stock widths (XL 1/4, 5/16, 3/8 in; MXL, L, HTD 3M/5M, GT2, T5: three each)
/// Left out of the default space, each for a reason the report states: infill (the printed parts'
/// strengths are stated for the design's infill, so a lower infill would look free), printed-part
/// thicknesses (the design states the stress checks' section properties apart from the parts'
/// solids, so a thickness is not one value), per-joint motors (the catalogue to the power of
/// the joint count; `--vary robot.joints.NAME.motor=...` adds one), shaft diameters (a stock bar
/// size moves the shoulder's fillet ratio out of the stress-concentration fit's range).
#include <string>
#include <vector>

#include "analysis/design/design.hpp"

namespace blue::sizing {

/// Which pipeline stages a variable changes, for the screening pass.
enum class Reach {
  transmission,  ///< only the belt, shaft and printed-part checks (closed form): screened without a new dynamics run
  dynamics,      ///< masses, motors, reductions: needs the dynamics and everything after it
};

/// One design variable.
struct Variable {
  std::string name;                          ///< shown in tables: "motor", "stage1 width"
  std::vector<std::string> paths;            ///< override paths, each gets its part of a value
  std::vector<std::vector<std::string>> values;  ///< (values x paths) design-file text
  std::string why;                           ///< where the candidate values come from
  Reach reach = Reach::dynamics;
  /// The value text as one string ("15/20", "9.525 mm").
  std::string value_text(std::size_t k) const;
  /// The overrides of value k.
  std::vector<design::Override> overrides(std::size_t k) const;
};

/// The variables of one search.
struct Space {
  std::vector<Variable> variables;
  std::vector<std::string> notes;  ///< what the default space left out and why
  /// Number of candidates, the product of the value counts (saturates at 2^62).
  unsigned long long size() const;
};

/// Which stages a path reaches: transmission for `transmission.transmission_shaft.*`,
/// `transmission.internal_shaft.*`, `printed_parts.*`, and a stage's `belt_width`,
/// `installation_factor`, `belt`; dynamics for everything else.
Reach reach_of(const std::string& path);

/// Parses one `--vary` SPEC (forms above) against `design` (for `motor=rated`). Throws
/// InputError "--vary SPEC: ..." naming the rule.
Variable parse_vary(const std::string& spec, const design::Design& design);

/// The default space of `design` (see above); `varied` replaces or extends it.
Space default_space(const design::Design& design);

/// default_space with each `--vary` applied: a variable whose paths equal a default one's
/// replaces it, others are added. With `defaults` false only the `--vary` variables are used.
Space build_space(const design::Design& design, const std::vector<std::string>& vary, bool defaults = true);

/// The design's current text value at `path` (the scalar the file states), or "" when absent.
std::string current_value(const design::Design& design, const std::string& path);

}  // namespace blue::sizing
