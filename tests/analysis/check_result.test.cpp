#include "core/check_result.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/input_error.hpp"

using Catch::Matchers::WithinRel;

TEST_CASE("check_result: margin follows n / n_required - 1 for both senses", "[analysis][check]") {
  // STYLE.md §4: n = capacity / demand, margin = n / n_required - 1.
  const auto demand = blue::make_check("x.torque", "torque", 1.5, 2.0, "N*m", blue::Sense::at_most);
  CHECK_THAT(demand.margin, WithinRel(2.0 / 1.5 - 1.0, 1e-15));
  CHECK(demand.verdict == blue::Verdict::pass);
  const auto speed = blue::make_check("x.speed", "speed", 47.6, 70.0, "rpm", blue::Sense::at_least);
  CHECK_THAT(speed.margin, WithinRel(47.6 / 70.0 - 1.0, 1e-15));
  CHECK(speed.verdict == blue::Verdict::fail);
  const auto near = blue::make_check("x.n", "n", 2.1, 2.0, "", blue::Sense::at_least, 0.10);
  CHECK(near.verdict == blue::Verdict::warn);
  CHECK(blue::overall_verdict({demand, near}) == blue::Verdict::warn);
  CHECK(blue::overall_verdict({demand, near, speed}) == blue::Verdict::fail);
}

TEST_CASE("check_result: an unloaded demand has infinite margin, a NaN is refused", "[analysis][check]") {
  const auto c = blue::make_check("x", "x", 0.0, 2.0, "N", blue::Sense::at_most);
  CHECK(std::isinf(c.margin));
  CHECK_THROWS_AS(blue::make_check("x", "x", NAN, 2.0, "N", blue::Sense::at_most), blue::ComputationError);
}

TEST_CASE("check_result: a paper value more than 1 % away is flagged", "[analysis][check][paper]") {
  auto c = blue::make_check("base.allowable_force", "F", 8.05, 8.0, "N", blue::Sense::at_least);
  c.paper_value = 8.15;
  CHECK(c.disagrees_with_paper());
  c.paper_value = 8.06;
  CHECK_FALSE(c.disagrees_with_paper());
}

TEST_CASE("check_result: invalid is worse than fail, counts as failing and keeps value and margin",
          "[analysis][check][validity]") {
  auto c = blue::make_check("x.n", "n", 5.2, 2.0, "", blue::Sense::at_least);
  REQUIRE(c.verdict == blue::Verdict::pass);
  blue::mark_invalid(c, "Se above Sut");
  CHECK(c.verdict == blue::Verdict::invalid);
  CHECK(std::string(blue::to_string(c.verdict)) == "invalid");
  CHECK(c.notes.front() == "invalid: Se above Sut");
  CHECK_THAT(c.margin, WithinRel(5.2 / 2.0 - 1.0, 1e-15));
  const auto f = blue::make_check("x.s", "s", 47.6, 70.0, "rpm", blue::Sense::at_least);
  CHECK(blue::overall_verdict({f, c}) == blue::Verdict::invalid);
  CHECK(blue::is_failing(blue::Verdict::invalid));
  CHECK(blue::is_failing(blue::Verdict::fail));
  CHECK_FALSE(blue::is_failing(blue::Verdict::warn));
}

TEST_CASE("check_result: utilisation is value/limit at most and limit/value at least, 1/(1+margin)",
          "[analysis][check][closed-form]") {
  // 3.067 N*m peak torque against a 2.436 N*m stall limit: 3.067 / 2.436 = 1.2590.
  const auto t = blue::make_check("x.t", "t", 3.067, 2.436, "N*m", blue::Sense::at_most);
  CHECK_THAT(blue::utilisation(t), WithinRel(3.067 / 2.436, 1e-15));
  CHECK_THAT(blue::utilisation(t), WithinRel(1.0 / (1.0 + t.margin), 1e-12));
  // A fatigue factor 0.9291 against a required 2: 2 / 0.9291 = 2.1526.
  const auto n = blue::make_check("x.n", "n", 0.9291, 2.0, "", blue::Sense::at_least);
  CHECK_THAT(blue::utilisation(n), WithinRel(2.0 / 0.9291, 1e-15));
  CHECK_THAT(blue::utilisation(n), WithinRel(1.0 / (1.0 + n.margin), 1e-12));
  // Unloaded: 0; a zero capacity against a requirement: infinite.
  CHECK(blue::utilisation(blue::make_check("x.u", "u", 0.0, 2.0, "N", blue::Sense::at_most)) == 0.0);
  CHECK(std::isinf(blue::utilisation(blue::make_check("x.z", "z", 0.0, 3.5, "N*m", blue::Sense::at_least))));
}
