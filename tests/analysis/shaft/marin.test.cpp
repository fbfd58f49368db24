#include <catch2/catch.hpp>

#include <cmath>

#include "core/input_error.hpp"
#include "analysis/shaft/marin.hpp"

using namespace blue;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double kKpsi = 6.894757293168e6;
}

TEST_CASE("marin: Shigley's MED 9th ed. Example 6-3: ka = 0.860 for a machined 520 MPa steel",
          "[analysis][shaft][textbook]") {
  shaft::MarinInput in;
  in.ultimate_strength = 520e6;
  in.finish = shaft::Finish::machined;
  CHECK_THAT(shaft::marin(in).ka, WithinRel(0.860, 5e-4));
  // "if the steel was forged, the correction factor would be 0.540" (same example).
  in.finish = shaft::Finish::as_forged;
  CHECK_THAT(shaft::marin(in).ka, WithinRel(0.540, 1e-3));
}

TEST_CASE("marin: Shigley's MED 9th ed. Example 7-1: ka = 0.787 (105 kpsi, machined), kb = 0.870 (1.100 in), "
          "Kf = 1.58, Kfs = 1.37",
          "[analysis][shaft][textbook]") {
  shaft::MarinInput in;
  in.ultimate_strength = 105 * kKpsi;
  in.finish = shaft::Finish::machined;
  in.diameter = 1.100 * 0.0254;
  const auto f = shaft::marin(in);
  // The book uses the kpsi constants (2.70 x 105^-0.265 = 0.7866); Table 6-2's MPa constants,
  // rounded separately, give 0.7877: the two differ by 0.14 %.
  CHECK_THAT(f.ka, WithinRel(0.787, 2e-3));
  CHECK_THAT(f.kb, WithinRel(0.870, 6e-4));
  CHECK_THAT(f.se_prime, WithinRel(52.5 * kKpsi, 1e-12));  // eq. 6-8
  // Kf = 1 + q (Kt - 1) with the example's chart readings.
  CHECK_THAT(shaft::fatigue_factor(1.68, 0.85), WithinRel(1.58, 2e-3));
  CHECK_THAT(shaft::fatigue_factor(1.42, 0.88), WithinRel(1.37, 2e-3));
}

TEST_CASE("marin: Shigley's MED 8th ed. Problem 7-2: ka = 0.685, kb = 0.893 (22 mm), Se = 375 MPa for SAE 2340",
          "[analysis][shaft][textbook]") {
  shaft::MarinInput in;
  in.ultimate_strength = 1226e6;
  in.finish = shaft::Finish::machined;
  in.diameter = 22e-3;
  const auto f = shaft::marin(in);
  CHECK_THAT(f.ka, WithinRel(0.685, 1e-3));
  CHECK_THAT(f.kb, WithinRel(0.893, 6e-4));
  CHECK_THAT(f.se, WithinRel(375e6, 1.5e-3));
}

TEST_CASE("marin: reliability factor ke matches Shigley Table 6-5 (90 % 0.897, 99 % 0.814, 99.9 % 0.753)",
          "[analysis][shaft][textbook]") {
  shaft::MarinInput in;
  in.ultimate_strength = 600e6;
  in.reliability = 0.90;
  CHECK_THAT(shaft::marin(in).ke, WithinRel(0.897, 6e-4));
  in.reliability = 0.99;
  CHECK_THAT(shaft::marin(in).ke, WithinRel(0.814, 6e-4));
  in.reliability = 0.999;
  CHECK_THAT(shaft::marin(in).ke, WithinRel(0.753, 6e-4));
  in.reliability = 0.5;
  CHECK(shaft::marin(in).ke == 1.0);
  // Temperature factor: ~1 at room temperature; eq. 6-27 at 450 degF.
  in.temperature = 293.15;
  CHECK_THAT(shaft::marin(in).kd, WithinAbs(1.0, 1e-3));
  in.temperature = (450.0 - 32) * 5 / 9 + 273.15;
  const double t = 450;
  CHECK_THAT(shaft::marin(in).kd,
             WithinRel(0.975 + 0.432e-3 * t - 0.115e-5 * t * t + 0.104e-8 * t * t * t - 0.595e-12 * t * t * t * t, 1e-12));
}

TEST_CASE("marin: Neuber notch sensitivity, Shigley's MED 10th ed. Example 6-6: sqrt(a) = 0.0622 sqrt(in), "
          "q = 0.847 at r = 3 mm, Kf = 1.55 for Kt = 1.65 (690 MPa)",
          "[analysis][shaft][textbook]") {
  CHECK_THAT(shaft::neuber_constant(690e6, false) / std::sqrt(0.0254), WithinRel(0.0622, 1e-3));
  const double q = shaft::notch_sensitivity(690e6, 3e-3, false);
  CHECK_THAT(q, WithinRel(0.847, 1e-3));
  CHECK_THAT(shaft::fatigue_factor(1.65, q), WithinRel(1.55, 3e-3));
}

TEST_CASE("marin: Roark's shoulder-fillet fit gives Shigley Example 7-1's chart values (D/d 1.5, r/d 0.1)",
          "[analysis][shaft][textbook]") {
  // Shigley 9th ed. Example 7-1 reads Kt = 1.68 (Fig. A-15-9) and Kts = 1.42 (Fig. A-15-8).
  const auto k = shaft::shoulder_fillet_kt(1.65, 1.10, 0.11);
  CHECK_THAT(k.kt, WithinRel(1.68, 0.05));  // fit vs chart reading: within 5 %
  CHECK_THAT(k.kts, WithinRel(1.42, 0.01));
}

TEST_CASE("marin: out-of-range inputs are refused", "[analysis][shaft][input]") {
  shaft::MarinInput in;
  in.ultimate_strength = 600e6;
  in.diameter = 1e-3;
  CHECK_THROWS_WITH(shaft::marin(in), Catch::Contains("2.79-254 mm"));
  in.diameter.reset();
  in.reliability = 1.0;
  CHECK_THROWS_AS(shaft::marin(in), InputError);
  in.reliability = 0.9;
  in.temperature = 273.15 - 40;
  CHECK_THROWS_AS(shaft::marin(in), InputError);
  CHECK_THROWS_AS(shaft::parse_finish("polished"), InputError);
  CHECK_THROWS_AS(shaft::neuber_constant(100e6, false), InputError);
  CHECK_THROWS_AS(shaft::shoulder_fillet_kt(0.01, 0.012, 0.001), InputError);
}

TEST_CASE("marin: Shigley 11th ed. Table 6-2: as-forged 1000 MPa steel has ka = 0.2921 (EES Surface_factor example)",
          "[analysis][shaft][textbook]") {
  // F-Chart's EES Mechanical Design library documents Surface_factor(1000 MPa, 'As_forged')
  // = 0.2921 from Budynas & Nisbett, Shigley's MED 11th ed. (2020), Table 6-2 (a = 54.9, b = -0.758).
  shaft::MarinInput in;
  in.ultimate_strength = 1000e6;
  in.finish = shaft::Finish::as_forged;
  in.table = shaft::MarinTable::shigley_11th;
  const auto f = shaft::marin(in);
  CHECK_THAT(f.ka, WithinRel(0.2921, 5e-4));
  CHECK(f.table == shaft::MarinTable::shigley_11th);
  CHECK(f.surface.a == 54.9);
  CHECK(f.surface.b == -0.758);
  // The 10th ed. table (272, -0.995) gives 0.2815 for the same steel: the editions differ.
  in.table = shaft::MarinTable::shigley_10th;
  CHECK_THAT(shaft::marin(in).ka, WithinRel(272.0 * std::pow(1000.0, -0.995), 1e-12));
  CHECK_THAT(shaft::marin(in).ka, WithinRel(0.2815, 5e-4));
}

TEST_CASE("marin: each edition's Table 6-2 MPa constants agree with its kpsi column to the printed digits",
          "[analysis][shaft][textbook]") {
  // Table 6-2 prints a for Sut in kpsi and in MPa with one exponent b; ka must not depend on the
  // unit. kpsi column: 9th/10th ed. ground 1.34, machined 2.70, hot-rolled 14.4, as-forged 39.9;
  // 11th ed. 1.21, 2.00, 11.0, 12.7. Three printed digits of a: agreement to 2.5e-3.
  struct Row {
    shaft::Finish finish;
    double a_kpsi_10th, a_kpsi_11th;
  };
  const Row rows[] = {{shaft::Finish::ground, 1.34, 1.21},
                      {shaft::Finish::machined, 2.70, 2.00},
                      {shaft::Finish::cold_drawn, 2.70, 2.00},
                      {shaft::Finish::hot_rolled, 14.4, 11.0},
                      {shaft::Finish::as_forged, 39.9, 12.7}};
  for (const Row& r : rows) {
    for (const double sut_mpa : {400.0, 700.0, 1200.0}) {
      shaft::MarinInput in;
      in.ultimate_strength = sut_mpa * 1e6;
      in.finish = r.finish;
      for (auto t : {shaft::MarinTable::shigley_9th, shaft::MarinTable::shigley_10th, shaft::MarinTable::shigley_11th}) {
        in.table = t;
        const auto f = shaft::marin(in);
        const double a_kpsi = t == shaft::MarinTable::shigley_11th ? r.a_kpsi_11th : r.a_kpsi_10th;
        INFO(shaft::to_string(r.finish) << " " << shaft::to_string(t) << " Sut " << sut_mpa << " MPa");
        CHECK_THAT(f.ka, WithinRel(a_kpsi * std::pow(in.ultimate_strength / kKpsi, f.surface.b), 2.5e-3));
      }
    }
  }
  // The 9th and 10th editions print the same table.
  for (const Row& r : rows) {
    const auto a = shaft::surface_constants(r.finish, shaft::MarinTable::shigley_9th);
    const auto b = shaft::surface_constants(r.finish, shaft::MarinTable::shigley_10th);
    CHECK(a.a == b.a);
    CHECK(a.b == b.b);
  }
}

TEST_CASE("marin: the table edition parses from 9th|10th|11th, defaults to the 10th, and refuses others",
          "[analysis][shaft][errors]") {
  CHECK(shaft::parse_marin_table("9th") == shaft::MarinTable::shigley_9th);
  CHECK(shaft::parse_marin_table("10th") == shaft::MarinTable::shigley_10th);
  CHECK(shaft::parse_marin_table("11") == shaft::MarinTable::shigley_11th);
  CHECK(shaft::MarinInput{}.table == shaft::MarinTable::shigley_10th);
  CHECK_THROWS_WITH(shaft::parse_marin_table("12th", "--table"),
                    Catch::Matchers::Contains("--table = 12th") && Catch::Matchers::Contains("9th, 10th, 11th"));
  // Shigley 9th ed. Example 6-3 (machined 520 MPa, ka = 0.860) with the 9th table named.
  shaft::MarinInput in;
  in.ultimate_strength = 520e6;
  in.table = shaft::MarinTable::shigley_9th;
  CHECK_THAT(shaft::marin(in).ka, WithinRel(0.860, 5e-4));
}
