#include <catch2/catch.hpp>

#include <cmath>

#include "core/input_error.hpp"
#include "analysis/shaft/fatigue.hpp"

using namespace blue;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double kLbfIn = 0.1129848290276167;  // N m per lbf in
constexpr double kKpsi = 6.894757293168e6;     // Pa per kpsi
constexpr double kIn = 0.0254;
}  // namespace

TEST_CASE("fatigue: Shigley's MED 8th ed. Problem 7-1 (solutions manual): DE-elliptic 1.012 in, Gerber 1.016, "
          "Soderberg 1.090, Goodman 1.073",
          "[analysis][shaft][textbook]") {
  // Kf = 2.2, Kfs = 1.8, Ma = 600, Ta = 400, Mm = 500, Tm = 300 lbf in; Se = 30, Sy = 80,
  // Sut = 100 kpsi; n = 2. Answers as printed (4 significant figures).
  shaft::SectionLoads l;
  l.kf = 2.2;
  l.kfs = 1.8;
  l.moment_alternating = 600 * kLbfIn;
  l.torque_alternating = 400 * kLbfIn;
  l.moment_mean = 500 * kLbfIn;
  l.torque_mean = 300 * kLbfIn;
  const shaft::Strengths st{30 * kKpsi, 80 * kKpsi, 100 * kKpsi};
  using C = shaft::Criterion;
  CHECK_THAT(shaft::minimum_diameter(C::asme_elliptic, l, st, 2) / kIn, WithinRel(1.012, 5e-4));
  CHECK_THAT(shaft::minimum_diameter(C::gerber, l, st, 2) / kIn, WithinRel(1.016, 5e-4));
  CHECK_THAT(shaft::minimum_diameter(C::soderberg, l, st, 2) / kIn, WithinRel(1.090, 5e-4));
  CHECK_THAT(shaft::minimum_diameter(C::goodman, l, st, 2) / kIn, WithinRel(1.073, 5e-4));
}

TEST_CASE("fatigue: Shigley's MED 8th ed. Problem 7-2 (solutions manual): DE-ASME-elliptic root diameter 20.6 mm",
          "[analysis][shaft][textbook]") {
  // SAE 2340: Sy = 1130 MPa; Se = 375 MPa; Kf = 1.81, Kfs = 1.49; Ma = 70 N m, Tm = 45 N m; n = 2.5.
  shaft::SectionLoads l;
  l.kf = 1.81;
  l.kfs = 1.49;
  l.moment_alternating = 70;
  l.torque_mean = 45;
  const shaft::Strengths st{375e6, 1130e6, 1226e6};
  CHECK_THAT(shaft::minimum_diameter(shaft::Criterion::asme_elliptic, l, st, 2.5), WithinRel(20.6e-3, 2.5e-3));
}

TEST_CASE("fatigue: each criterion's safety factor at its own minimum diameter equals the design factor",
          "[analysis][shaft][closed-form]") {
  // Independent paths: closed-form diameters (eqs. 7-8..7-14) vs stresses + criteria (7-7..7-13).
  shaft::SectionLoads l;
  l.kf = 1.7;
  l.kfs = 1.5;
  l.moment_alternating = 120;
  l.torque_alternating = 30;
  l.moment_mean = 20;
  l.torque_mean = 90;
  const shaft::Strengths st{200e6, 450e6, 600e6};
  for (auto c : shaft::all_criteria()) {
    const double d = shaft::minimum_diameter(c, l, st, 1.8);
    CHECK_THAT(shaft::safety_factor(c, shaft::von_mises(d, 0, l), st), WithinRel(1.8, 1e-12));
    // Hollow: a bore of 40 % of d needs a larger outer diameter, found by bisection.
    const double D = shaft::minimum_outer_diameter(c, l, st, 1.8, 0.4 * d);
    CHECK(D > d);
    CHECK_THAT(shaft::safety_factor(c, shaft::von_mises(D, 0.4 * d, l), st), WithinRel(1.8, 1e-9));
  }
}

TEST_CASE("fatigue: von Mises amplitudes and the yield factor follow eqs. 7-5, 7-6, 7-15 (hollow closed form)",
          "[analysis][shaft][closed-form]") {
  shaft::SectionLoads l;
  l.moment_alternating = 10;
  l.torque_mean = 5;
  const double D = 0.02, d = 0.01;
  const double k = D / (M_PI * (std::pow(D, 4) - std::pow(d, 4)));
  const auto vm = shaft::von_mises(D, d, l);
  CHECK_THAT(vm.alternating, WithinRel(32 * 10 * k, 1e-14));
  CHECK_THAT(vm.mean, WithinRel(std::sqrt(3.0) * 16 * 5 * k, 1e-14));
  CHECK_THAT(vm.maximum, WithinRel(std::hypot(32 * 10 * k, std::sqrt(3.0) * 16 * 5 * k), 1e-14));
  CHECK_THAT(shaft::yield_factor(vm, {1e8, 3e8, NAN}), WithinRel(3e8 / vm.maximum, 1e-14));
}

TEST_CASE("fatigue: the fully reversed torque capacity is pi D^3 Se / (16 sqrt3 Kfs fs) without bending",
          "[analysis][shaft][closed-form]") {
  const double ta = shaft::alternating_torque_capacity(0.02, 0.0, 0.0, 1.0, 1.3, 60e6, 2.0);
  CHECK_THAT(ta, WithinRel(M_PI * 8e-6 * 60e6 / (16 * std::sqrt(3.0) * 1.3 * 2.0), 1e-13));
  // With bending: sigma'_a at that torque and moment equals Se / fs.
  shaft::SectionLoads l;
  l.kf = 1.4;
  l.kfs = 1.3;
  l.moment_alternating = 3.0;
  l.torque_alternating = shaft::alternating_torque_capacity(0.02, 0.008, 3.0, 1.4, 1.3, 60e6, 2.0);
  CHECK_THAT(shaft::von_mises(0.02, 0.008, l).alternating, WithinRel(30e6, 1e-12));
  CHECK(shaft::alternating_torque_capacity(0.005, 0, 1e3, 1, 1, 60e6, 2) == 0.0);
}

TEST_CASE("fatigue: bad inputs are refused with the field and the rule", "[analysis][shaft][input]") {
  shaft::SectionLoads l;
  l.moment_alternating = 1;
  CHECK_THROWS_WITH(shaft::von_mises(0.0, 0.0, l), Catch::Contains("diameter"));
  CHECK_THROWS_WITH(shaft::von_mises(0.01, 0.01, l), Catch::Contains("bore"));
  l.kf = 0.9;
  CHECK_THROWS_WITH(shaft::von_mises(0.01, 0, l), Catch::Contains("Kf"));
  l.kf = 1;
  l.moment_alternating = -1;
  CHECK_THROWS_AS(shaft::von_mises(0.01, 0, l), InputError);
  l.moment_alternating = 1;
  CHECK_THROWS_WITH(shaft::minimum_diameter(shaft::Criterion::goodman, l, {1e8, 2e8, NAN}, 2), Catch::Contains("Sut"));
  CHECK_THROWS_AS(shaft::minimum_diameter(shaft::Criterion::asme_elliptic, l, {1e8, 2e8, NAN}, 0), InputError);
  CHECK_THROWS_AS(shaft::minimum_diameter(shaft::Criterion::asme_elliptic, {}, {1e8, 2e8, NAN}, 2), InputError);
}
