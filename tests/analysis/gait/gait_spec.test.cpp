// `gaits:` in a design: parsed in SI, errors with file:line and the nearest known key.
#include <catch2/catch.hpp>

#include "analysis/design/design.hpp"
#include "core/input_error.hpp"

using namespace blue;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {
// The embedded BLUE design with its gaits: section replaced by `gaits`.
design::Design with_gaits(const std::string& gaits) {
  std::string text = design::embedded_design_text();
  const auto at = text.find("\ngaits:");
  if (at != std::string::npos) text.erase(at);
  return design::load_design_text(text + "\ngaits:\n" + gaits, "blue.yaml");
}
}  // namespace

TEST_CASE("gait_spec: a gait with units becomes SI, speed gives the step time", "[analysis][gait][spec]") {
  const design::Design d = with_gaits(
      "  - {name: a, step_length: 60 mm, step_time: 0.5 s, clearance: 2 cm, friction: 0.5, knots: 11}\n"
      "  - {name: b, step_length: 0.1 m, speed: 0.2 m/s, clearance: 0 m}\n");
  const auto& g = d.dynamics->gaits;
  REQUIRE(g.size() == 2);
  CHECK_THAT(g[0].step_length, WithinRel(0.06, 1e-12));
  CHECK_THAT(g[0].step_time, WithinRel(0.5, 1e-12));
  CHECK_THAT(g[0].clearance, WithinRel(0.02, 1e-12));
  CHECK_THAT(g[0].friction, WithinRel(0.5, 1e-12));
  CHECK(g[0].knots == 11);
  CHECK(g[0].cost == "torque_squared");
  CHECK_THAT(g[1].step_time, WithinRel(0.5, 1e-12));  // 0.1 m / 0.2 m/s
  CHECK(std::isnan(g[1].friction));
  CHECK(g[1].knots == 21);
}

TEST_CASE("gait_spec: bad gaits are refused at their line with the rule", "[analysis][gait][spec]") {
  CHECK_THROWS_WITH(with_gaits("  - {name: a, step_lenght: 0.1 m, step_time: 0.5 s, clearance: 0.02 m}\n"),
                    Contains("blue.yaml:") && Contains("did you mean 'step_length'"));
  CHECK_THROWS_WITH(with_gaits("  - {name: a, step_length: 0.1 m, step_time: 0.5 s, speed: 0.2 m/s, clearance: 0.02 m}\n"),
                    Contains("not both"));
  CHECK_THROWS_WITH(with_gaits("  - {name: a, step_length: 0.1 m, clearance: 0.02 m}\n"), Contains("step_time"));
  CHECK_THROWS_WITH(with_gaits("  - {name: a, step_length: 0.1 s, step_time: 0.5 s, clearance: 0.02 m}\n"),
                    Contains("step_length"));
  CHECK_THROWS_WITH(with_gaits("  - {name: a, step_length: -0.1 m, step_time: 0.5 s, clearance: 0.02 m}\n"),
                    Contains("must be > 0"));
  CHECK_THROWS_WITH(with_gaits("  - {name: a, step_length: 0.1 m, step_time: 0.5 s, clearance: 0.02 m}\n"
                               "  - {name: a, step_length: 0.1 m, step_time: 0.5 s, clearance: 0.02 m}\n"),
                    Contains("appears twice"));
  CHECK_THROWS_WITH(with_gaits("  - {name: a, step_length: 0.1 m, step_time: 0.5 s, clearance: 0.02 m, cost: energy}\n"),
                    Contains("torque_squared"));
}
