#include "core/units.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "core/input_error.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;
namespace u = blue::units;
namespace d = blue::units::dim;

// Conversion factors: NIST SP 811 (2008), Appendix B.
TEST_CASE("units: engineering spellings parse to SI", "[analysis][units][closed-form]") {
  CHECK_THAT(u::parse_as("6 mm", d::length), WithinRel(0.006, 1e-15));
  CHECK_THAT(u::parse_as("64.93 MPa", d::pressure), WithinRel(64.93e6, 1e-15));
  CHECK_THAT(u::parse_as("29 rpm", d::angular_velocity), WithinRel(29 * 2 * M_PI / 60, 1e-15));
  CHECK_THAT(u::parse_as("2 N*m", d::torque), WithinRel(2.0, 1e-15));
  CHECK_THAT(u::parse_as("2 N m", d::torque), WithinRel(2.0, 1e-15));
  CHECK_THAT(u::parse_as("2 Nm", d::torque), WithinRel(2.0, 1e-15));
  CHECK_THAT(u::parse_as("2 N·m", d::torque), WithinRel(2.0, 1e-15));
  CHECK_THAT(u::parse_as("90 %", d::none), WithinRel(0.9, 1e-15));
  CHECK_THAT(u::parse_as("1.25 g/cm^3", d::density), WithinRel(1250.0, 1e-12));
  CHECK_THAT(u::parse_as("0.5 s", d::time), WithinRel(0.5, 1e-15));
  CHECK_THAT(u::parse_as("9.81 m/s^2", d::acceleration), WithinRel(9.81, 1e-15));
  CHECK_THAT(u::parse_as("1 in", d::length), WithinRel(0.0254, 1e-15));
  CHECK_THAT(u::parse_as("1 kg*m^2", d::inertia), WithinRel(1.0, 1e-15));
  CHECK_THAT(u::parse_as("12 kg·mm²", d::inertia), WithinRel(12e-6, 1e-12));
  CHECK_THAT(u::parse_as("0.02 N*m*s/rad", d::rotational_damping), WithinRel(0.02, 1e-15));
  CHECK_THAT(u::parse_as("0.01 V*s/rad", d::back_emf_constant), WithinRel(0.01, 1e-15));
  CHECK_THAT(u::parse_as("30 deg", d::angle), WithinRel(M_PI / 6, 1e-15));
  CHECK_THAT(u::parse_as("1 ksi", d::pressure), WithinRel(6.894757293168e6, 1e-12));
  CHECK_THAT(u::parse_as("20 degC", d::temperature), WithinRel(293.15, 1e-12));
  CHECK_THAT(u::parse_as("3 mH", d::inductance), WithinRel(3e-3, 1e-15));
  CHECK_THAT(u::parse_as("2.4 ohm", d::resistance), WithinRel(2.4, 1e-15));
  CHECK_THAT(u::parse_as("0.3", d::none), WithinRel(0.3, 1e-15));
}

TEST_CASE("units: from_si and format convert back to the display unit", "[analysis][units]") {
  CHECK_THAT(u::from_si(0.006, "mm"), WithinRel(6.0, 1e-12));
  CHECK_THAT(u::from_si(2 * M_PI, "rpm"), WithinRel(60.0, 1e-12));
  CHECK_THAT(u::to_si(70, "rpm"), WithinRel(7.330382858376184, 1e-12));
  CHECK(u::format(6.0, "mm") == "6 mm");
  CHECK_THROWS_AS(u::format(NAN, "mm"), blue::ComputationError);
}

TEST_CASE("units: bad values are refused with a message naming the text", "[analysis][units][errors]") {
  CHECK_THROWS_WITH(u::parse_as("6", d::length), Contains("no unit") && Contains("length"));
  CHECK_THROWS_WITH(u::parse_as("6 furlongs", d::length), Contains("unknown unit 'furlongs'"));
  CHECK_THROWS_WITH(u::parse_as("6 mmm", d::length), Contains("did you mean"));
  CHECK_THROWS_WITH(u::parse_as("3 kg", d::length), Contains("mass") && Contains("expected a length"));
  CHECK_THROWS_WITH(u::parse_as("nan mm", d::length), Contains("finite"));
  CHECK_THROWS_WITH(u::parse_as("inf MPa", d::pressure), Contains("finite"));
  CHECK_THROWS_WITH(u::parse_as("", d::length), Contains("empty"));
  CHECK_THROWS_WITH(u::parse_as("mm", d::length), Contains("not a number"));
  CHECK_THROWS_WITH(u::parse_as("2 N*", d::torque), Contains("malformed"));
  CHECK_THROWS_WITH(u::parse_as("2 m^x", d::length), Contains("exponent"));
  CHECK_THROWS_WITH(u::parse_as("2 degC*m", d::length), Contains("temperature"));
  CHECK_THROWS_AS(u::parse_as("1e400 m", d::length), blue::InputError);
}

TEST_CASE("units: an unknown unit's hint is the nearest unit of the expected dimension, the shorter on a tie",
          "[analysis][units][errors]") {
  // "mmm" is one edit from both 'mm' and 'Nmm': a length wants 'mm' (and 'mm' is the shorter).
  CHECK_THROWS_WITH(u::parse_as("15 mmm", d::length), Contains("did you mean 'mm'?"));
  CHECK_THROWS_WITH(u::parse("15 mmm"), Contains("did you mean 'mm'?"));
  // A torque wants 'Nmm' for the same typo with an N.
  CHECK_THROWS_WITH(u::parse_as("15 Nmmm", d::torque), Contains("did you mean 'Nmm'?"));
  // Case slips find the unit they are a case slip of ('Pa' is as many exact edits away).
  CHECK_THROWS_WITH(u::parse_as("15 mpa", d::pressure), Contains("did you mean 'MPa'?"));
  CHECK_THROWS_WITH(u::parse_as("15 kpa", d::pressure), Contains("did you mean 'kPa'?"));
  // The expected dimension wins over an equally close unit of another dimension.
  CHECK_THROWS_WITH(u::parse_as("6 mmm", d::torque), Contains("did you mean 'Nmm'?"));
  CHECK_THROWS_WITH(u::parse_as("5 mn", d::force), Contains("did you mean 'mN'?"));
  // Nothing close: no hint.
  CHECK_THROWS_WITH(u::parse_as("6 furlongs", d::length), !Contains("did you mean"));
}

TEST_CASE("units: torque and rotational stiffness are different dimensions", "[analysis][units]") {
  CHECK_THROWS_WITH(u::parse_as("2 N*m", d::rotational_stiffness), Contains("torque"));
  CHECK(u::parse("1 rad").dimension == d::angle);
  CHECK(d::torque.to_string() == "m^2*kg/s^2");
}
