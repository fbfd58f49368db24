#include "analysis/gait/gait_spec.hpp"

namespace blue::gait {

using design::Bound;
using design::DesignNode;

std::vector<GaitSpec> parse_gaits(const DesignNode& gaits) {
  std::vector<GaitSpec> out;
  for (const DesignNode& g : gaits.elements()) {
    g.expect_keys({"name", "description", "step_length", "step_time", "speed", "clearance", "friction", "cost", "knots"});
    GaitSpec s;
    s.where = g.where("name");
    s.name = g.string("name");
    for (const auto& prev : out)
      if (prev.name == s.name) g.fail("name", "gait '" + s.name + "' appears twice");
    s.description = g.string_or("description", "");
    s.step_length = g.quantity("step_length", units::dim::length);
    // Step time, or speed (one of them).
    if (g.has("step_time") && g.has("speed"))
      g.fail("speed", "give step_time or speed, not both (speed = step_length / step_time)");
    if (g.has("step_time")) {
      s.step_time = g.quantity("step_time", units::dim::time);
    } else if (g.has("speed")) {
      s.step_time = s.step_length / g.quantity("speed", units::dim::velocity);
    } else {
      g.fail("step_time", "missing: give step_time (single-support duration) or speed");
    }
    s.clearance = g.quantity("clearance", units::dim::length, Bound::non_negative);
    if (g.has("friction")) s.friction = g.number("friction", Bound::positive);
    s.cost = g.choice_or("cost", {"torque_squared"}, "torque_squared");
    s.knots = static_cast<int>(g.integer_or("knots", 21, 5));
    if (s.knots > 201) g.fail("knots", "at most 201 collocation knots");
    out.push_back(s);
  }
  return out;
}

}  // namespace blue::gait
