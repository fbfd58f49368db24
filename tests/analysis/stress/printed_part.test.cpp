#include <catch2/catch.hpp>

#include <cmath>

#include "analysis/belt/belt_checks.hpp"
#include "analysis/design/design.hpp"
#include "core/input_error.hpp"
#include "analysis/stress/printed_part.hpp"
#include "analysis/stress/printed_parts.hpp"

using namespace blue;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("printed_part: the paper's base equation gives 8.050 N, not the printed 8.15 N (flagged, > 1 %)",
          "[analysis][stress][paper]") {
  // Paper eq. basefinal: (1/64.93 MPa)^2 (F 1.57 / 5.645e-7 x 1.45)^2 = 1/4
  //   => F = (64.93e6 / 2) x 5.645e-7 / (1.57 x 1.45) = 8.0503 N.
  stress::PartSection s;
  s.strength = 64.93e6;
  s.safety_factor = 2;
  s.bending_lever = 1.57;
  s.section_modulus = 5.645e-7;
  s.kf = 1.45;
  const double expected = 64.93e6 / 2 * 5.645e-7 / (1.57 * 1.45);
  CHECK_THAT(stress::allowable_force(s).force, WithinRel(expected, 1e-13));
  CHECK_THAT(expected, WithinRel(8.0503, 1e-4));
  const auto r = belt::run_transmission_checks(design::load_embedded_design());
  const Check* c = nullptr;
  for (const auto& k : r.checks)
    if (k.id == "base.allowable_force") c = &k;
  REQUIRE(c);
  CHECK_THAT(c->value, WithinRel(expected, 1e-12));
  REQUIRE(c->paper_value);
  CHECK(*c->paper_value == 8.15);
  CHECK(c->disagrees_with_paper());
}

TEST_CASE("printed_part: the paper's femur equation gives 113.50 N vs the printed 113.80 N (within 1 %); the "
          "text's 13 N is flagged",
          "[analysis][stress][paper]") {
  // Paper eq. femurbien: (1/60 MPa)^2 (57.5 N / 2.4e-4 m^2 + F 190e-5 / 7.246e-9)^2 = 1/4
  //   => F = (30e6 - 57.5/2.4e-4) x 7.246e-9 / 190e-5 = 113.497 N.
  const double expected = (30e6 - 57.5 / 2.4e-4) * 7.246e-9 / 190e-5;
  stress::PartSection s;
  s.strength = 60e6;
  s.safety_factor = 2;
  s.axial_force = 57.5;
  s.area = 2.4e-4;
  s.bending_lever = 0.19;
  s.section_modulus = 7.246e-9 / 0.01;
  CHECK_THAT(stress::allowable_force(s).force, WithinRel(expected, 1e-12));
  CHECK_THAT(expected, WithinRel(113.497, 1e-5));
  const auto r = belt::run_transmission_checks(design::load_embedded_design());
  const Check* c = nullptr;
  for (const auto& k : r.checks)
    if (k.id == "femur.allowable_force") c = &k;
  REQUIRE(c);
  CHECK_THAT(c->value, WithinRel(expected, 1e-12));
  CHECK_FALSE(c->disagrees_with_paper());
  CHECK_THAT(c->limit, WithinRel(110.0, 1e-12));  // the paper's selected 110 N
  CHECK(c->verdict == Verdict::pass);
  bool flagged = false;
  for (const auto& n : c->notes) flagged = flagged || n.find("13.0 N but its equation uses 57.5 N") != std::string::npos;
  CHECK(flagged);
}

TEST_CASE("printed_part: with shear the quadratic root satisfies (sigma^2 + 3 tau^2) = (S/fs)^2",
          "[analysis][stress][closed-form]") {
  stress::PartSection s;
  s.strength = 50e6;
  s.safety_factor = 2.5;
  s.axial_force = 20;
  s.area = 1e-4;
  s.bending_lever = 0.05;
  s.section_modulus = 2e-7;
  s.kf = 1.2;
  s.torsion_lever = 0.02;
  s.polar_section_modulus = 4e-7;
  const auto f = stress::allowable_force(s);
  CHECK_THAT(stress::equivalent_stress(s, f.force), WithinRel(20e6, 1e-12));
  // Pure shear: F = S / (fs sqrt(3) a_t / Z_t).
  stress::PartSection t;
  t.strength = 30e6;
  t.safety_factor = 2;
  t.bending_lever = 1e-12;
  t.section_modulus = 1.0;
  t.torsion_lever = 0.01;
  t.polar_section_modulus = 1e-6;
  CHECK_THAT(stress::allowable_force(t).force, WithinRel(15e6 / (std::sqrt(3.0) * 1e4), 1e-9));
}

TEST_CASE("printed_part: bad inputs are refused with the field and the rule", "[analysis][stress][input]") {
  stress::PartSection s;
  s.strength = 60e6;
  s.safety_factor = 2;
  s.bending_lever = 0.1;
  s.section_modulus = 1e-6;
  s.axial_force = 1e5;
  s.area = 1e-4;  // 1000 MPa axial alone
  CHECK_THROWS_WITH(stress::allowable_force(s), Catch::Contains("no transverse force is allowable"));
  s.axial_force = 0;
  s.strength = 0;
  CHECK_THROWS_WITH(stress::allowable_force(s), Catch::Contains("strength"));
  s.strength = 60e6;
  s.kf = 0.5;
  CHECK_THROWS_WITH(stress::allowable_force(s), Catch::Contains("kf"));
  s.kf = 1;
  s.axial_force = 10;
  s.area = NAN;
  CHECK_THROWS_WITH(stress::allowable_force(s), Catch::Contains("area"));
}
