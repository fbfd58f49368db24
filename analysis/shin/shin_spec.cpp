#include "analysis/shin/shin_spec.hpp"

#include <cmath>
#include <cstdio>

#include "analysis/design/design_node.hpp"
#include "core/format.hpp"
#include "core/input_error.hpp"

namespace blue::analysis {

namespace {

ShinHole parse_hole(const design::DesignNode& holes, const std::string& name) {
  const design::DesignNode h = holes.child(name);
  h.expect_keys({"x", "y", "diameter"});
  ShinHole out;
  out.name = name;
  out.x = h.quantity("x", units::dim::length, design::Bound::non_negative);
  out.y = h.quantity("y", units::dim::length, design::Bound::non_negative);
  out.diameter = h.quantity("diameter", units::dim::length);
  return out;
}

// `direction: [x, y]` or `[x, y, z]`, normalised, into c (default [0, -1, 0]).
void parse_direction(const design::DesignNode& ld, ShinLoadCase& c) {
  if (!ld.has("direction")) return;
  const design::DesignNode dir = ld.child("direction");
  if (!dir.is_sequence() || (dir.size() != 2 && dir.size() != 3))
    ld.fail("direction", "must be a list of two or three numbers [x, y] or [x, y, z]");
  const double x = dir.at(0).as_number(), y = dir.at(1).as_number(), z = dir.size() == 3 ? dir.at(2).as_number() : 0.0;
  const double norm = std::sqrt(x * x + y * y + z * z);
  if (!(norm > 0)) ld.fail("direction", "must not be zero");
  c.direction_x = x / norm;
  c.direction_y = y / norm;
  c.direction_z = z / norm;
}


}  // namespace

ShinSpec parse_shin(const design::DesignNode& n, const std::map<std::string, Material>& materials) {
  using design::Bound;
  n.expect_keys({"domain", "element_size", "element_size_3d", "fixed_face", "fix_holes_on_fixed_face", "holes",
                 "ring_width", "load", "load_cases", "material", "infill", "volume_fraction", "filter_radius", "penal",
                 "strength", "safety_factor", "max_deflection", "nozzle_width", "min_member", "build_direction"});
  ShinSpec s;
  const design::DesignNode d = n.child("domain");
  d.expect_keys({"width", "length", "thickness"});
  s.width = d.quantity("width", units::dim::length);
  s.length = d.quantity("length", units::dim::length);
  s.thickness = d.quantity("thickness", units::dim::length);
  s.element_size = n.quantity("element_size", units::dim::length);
  s.element_size_3d = n.quantity_or("element_size_3d", units::dim::length, s.element_size);
  s.fixed_face = n.choice_or("fixed_face", {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"}, "ymax");
  s.fix_holes_on_fixed_face = n.boolean_or("fix_holes_on_fixed_face", true);
  const design::DesignNode holes = n.child("holes");
  holes.expect_keys({"upper", "lower"});
  s.upper_hole = parse_hole(holes, "upper");
  s.lower_hole = parse_hole(holes, "lower");
  s.ring_width = n.quantity("ring_width", units::dim::length);
  for (const ShinHole* h : {&s.upper_hole, &s.lower_hole}) {
    const double r = h->diameter / 2 + s.ring_width;
    if (h->x - r < 0 || h->x + r > s.width || h->y - r < 0 || h->y + r > s.length)
      throw InputError(holes.child(h->name).where() + ": hole of diameter " + (format_g(h->diameter * 1e3, 6) + " mm") + " with its " +
                       (format_g(s.ring_width * 1e3, 6) + " mm") + " ring at (" + (format_g(h->x * 1e3, 6) + " mm") + ", " + (format_g(h->y * 1e3, 6) + " mm") +
                       ") lies outside the domain " + (format_g(s.width * 1e3, 6) + " mm") + " x " + (format_g(s.length * 1e3, 6) + " mm"));
  }
  {
    const double dx = s.upper_hole.x - s.lower_hole.x, dy = s.upper_hole.y - s.lower_hole.y;
    const double need = s.upper_hole.diameter / 2 + s.lower_hole.diameter / 2 + 2 * s.ring_width;
    if (std::hypot(dx, dy) < need)
      throw InputError(holes.where() + ": the upper and lower holes (with their rings) overlap");
  }
  // Loads: the single `load:` (the paper's case) or a list of named `load_cases:`.
  if (n.has("load") == n.has("load_cases"))
    n.fail(n.has("load") ? "load_cases" : "load", "give either `load:` (one case) or `load_cases:` (a list), not both");
  if (n.has("load")) {
    const design::DesignNode ld = n.child("load");
    ld.expect_keys({"force", "direction"});
    ShinLoadCase c;
    c.name = "axial";
    c.force = ld.quantity("force", units::dim::force);
    parse_direction(ld, c);
    s.load_cases.push_back(c);
  } else {
    const design::DesignNode list = n.child("load_cases");
    for (const design::DesignNode& e : list.elements()) {
      e.expect_keys({"name", "force", "direction", "moment", "hole", "weight", "from"});
      ShinLoadCase c;
      c.name = e.string("name");
      if (c.name.empty()) e.fail("name", "must not be empty");
      for (const auto* list_ : {&s.load_cases, &s.dynamics_cases})
        for (const ShinLoadCase& o : *list_)
          if (o.name == c.name) e.fail("name", "duplicate load case name '" + c.name + "'");
      if (e.has("from")) {
        // Filled by `blue check` from the dynamics stage's stance phase (analysis/loads/stance_loads.hpp).
        e.choice_or("from", {"dynamics"}, "dynamics");
        for (const char* k : {"force", "direction", "moment"})
          if (e.has(k)) e.fail(k, "a `from: dynamics` case takes its force and moment from the dynamics; remove this field");
        c.force = 0.0;
        c.hole = e.choice_or("hole", {"lower", "upper"}, "lower");
        c.weight = e.number_or("weight", 1.0, Bound::positive);
        s.dynamics_cases.push_back(c);
        continue;
      }
      c.force = e.quantity_or("force", units::dim::force, 0.0, Bound::non_negative);
      c.moment = e.quantity_or("moment", units::dim::torque, 0.0, Bound::any);
      c.hole = e.choice_or("hole", {"lower", "upper"}, "lower");
      c.weight = e.number_or("weight", 1.0, Bound::positive);
      parse_direction(e, c);
      if (!(c.force > 0) && c.moment == 0.0) e.fail("force", "a load case needs a force > 0 or a non-zero moment");
      s.load_cases.push_back(c);
    }
    if (s.load_cases.empty())
      n.fail("load_cases", "must list at least one load case with a force or moment (the optimizer needs a load; "
                           "`from: dynamics` cases are only checked)");
  }
  s.load = s.load_cases.front().force;
  s.load_direction_x = s.load_cases.front().direction_x;
  s.load_direction_y = s.load_cases.front().direction_y;
  s.material_name = n.string("material");
  s.material = find_material(materials, s.material_name, n.where("material"));
  if (!(std::isfinite(s.material.youngs_modulus) && s.material.youngs_modulus > 0))
    n.fail("material", "material '" + s.material_name + "' has no Young's modulus");
  if (!(std::isfinite(s.material.poisson_ratio)))
    n.fail("material", "material '" + s.material_name + "' has no Poisson ratio");
  s.infill = n.quantity_or("infill", units::dim::none, 1.0, Bound::fraction);
  s.youngs_modulus = s.infill * s.material.youngs_modulus;
  s.volume_fraction = n.quantity("volume_fraction", units::dim::none, Bound::fraction);
  s.filter_radius = n.quantity("filter_radius", units::dim::length);
  s.penal = n.number_or("penal", 3.0, Bound::positive);
  if (s.penal < 1) n.fail("penal", "must be >= 1");
  // Strength check inputs (shin.strength, shin.stiffness).
  const double base_strength = std::isfinite(s.material.yield_strength) ? s.material.yield_strength
                                                                       : s.material.ultimate_strength;
  if (n.has("strength")) s.strength = n.quantity("strength", units::dim::pressure);
  else if (std::isfinite(base_strength) && base_strength > 0) s.strength = s.infill * base_strength;
  else n.fail("material", "material '" + s.material_name + "' has no yield or tensile strength; give shin.strength");
  s.safety_factor = n.number_or("safety_factor", 2.0, Bound::positive);
  if (s.safety_factor < 1) n.fail("safety_factor", "must be >= 1");
  const double spacing = std::hypot(s.upper_hole.x - s.lower_hole.x, s.upper_hole.y - s.lower_hole.y);
  s.max_deflection = n.quantity_or("max_deflection", units::dim::length, 0.01 * spacing);
  // Printability: nozzle, minimum member (default two nozzle widths), build direction.
  s.nozzle_width = n.quantity_or("nozzle_width", units::dim::length, 0.4e-3);
  s.min_member = n.quantity_or("min_member", units::dim::length, 2 * s.nozzle_width, Bound::non_negative);
  s.build_direction = n.choice_or("build_direction", {"none", "+x", "-x", "+y", "-y", "+z", "-z"}, "none");
  if (s.build_direction == "none") s.build_direction.clear();
  if (s.element_size > std::min(s.width, s.length) / 2)
    n.fail("element_size", "must give at least 2 elements across the domain");
  return s;
}

}  // namespace blue::analysis
