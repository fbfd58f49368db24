#include <catch2/catch.hpp>

#include <cmath>

#include "core/input_error.hpp"
#include "analysis/shaft/shaft_model.hpp"

using namespace blue;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
shaft::ShaftModel uniform(double length, double d, double e, double rho) {
  shaft::ShaftModel m;
  m.segments = {{0.0, length, d, 0.0}};
  m.bearing_a = 0;
  m.bearing_b = length;
  m.youngs_modulus = e;
  m.density = rho;
  return m;
}
double second_moment(double d) { return M_PI * std::pow(d, 4) / 64; }
std::size_t index_of(const shaft::ShaftResponse& r, double x) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < r.x.size(); ++i)
    if (std::abs(r.x[i] - x) < std::abs(r.x[best] - x)) best = i;
  return best;
}
}  // namespace

TEST_CASE("shaft_model: simply supported centre load: R = P/2, M = PL/4, y = PL^3/(48EI), slope = PL^2/(16EI)",
          "[analysis][shaft][closed-form]") {
  const double L = 0.1, d = 0.01, E = 200e9, P = 500;
  auto m = uniform(L, d, E, 0);
  m.loads = {{"P", L / 2, -P, 0, 0}};
  const auto r = shaft::analyze_shaft(m);
  const double EI = E * second_moment(d);
  CHECK_THAT(r.ra, WithinRel(P / 2, 1e-12));
  CHECK_THAT(r.rb, WithinRel(P / 2, 1e-12));
  CHECK_THAT(r.moment[index_of(r, L / 2)], WithinRel(P * L / 4, 1e-12));
  CHECK_THAT(r.deflection[index_of(r, L / 2)], WithinRel(P * L * L * L / (48 * EI), 1e-10));
  CHECK_THAT(r.slope_a, WithinRel(P * L * L / (16 * EI), 1e-10));
  CHECK_THAT(r.slope_b, WithinRel(P * L * L / (16 * EI), 1e-10));
}

TEST_CASE("shaft_model: overhung load: tip deflection F a^2 (L + a) / (3 E I)", "[analysis][shaft][closed-form]") {
  const double L = 0.08, a = 0.03, d = 0.012, E = 70e9, F = 200;
  shaft::ShaftModel m = uniform(L + a, d, E, 0);
  m.bearing_b = L;
  m.loads = {{"F", L + a, 0, F, 0}};
  const auto r = shaft::analyze_shaft(m);
  const double EI = E * second_moment(d);
  CHECK_THAT(r.deflection.back(), WithinRel(F * a * a * (L + a) / (3 * EI), 1e-10));
  CHECK_THAT(r.rb, WithinRel(F * (L + a) / L, 1e-12));
  CHECK_THAT(r.ra, WithinRel(F * a / L, 1e-12));
}

TEST_CASE("shaft_model: stepped shaft deflection equals the unit-load (virtual work) integral", "[analysis][shaft][closed-form]") {
  // Independent algorithm: delta(x0) = integral of M(x) m(x) / (E I(x)) dx by the midpoint
  // rule on 1 um pieces (every breakpoint is a whole mm, so no piece straddles a step), with m
  // the moment of a unit load at x0.
  shaft::ShaftModel m;
  m.segments = {{0, 0.022, 0.006, 0}, {0.022, 0.030, 0.0076, 0}, {0.030, 0.052, 0.006, 0.002}};
  m.bearing_a = 0.003;
  m.bearing_b = 0.049;
  m.youngs_modulus = 210e9;
  m.loads = {{"p1", 0.013, 260, 0, 0}, {"p2", 0.039, 247, 0, 0}};
  const auto r = shaft::analyze_shaft(m);
  auto moment = [&](double x, const std::vector<std::pair<double, double>>& f) {  // f: (pos, force)
    const double a = m.bearing_a, b = m.bearing_b;
    double sum = 0, mom = 0;
    for (auto [p, q] : f) {
      sum += q;
      mom += q * (p - a);
    }
    const double rb = -mom / (b - a), ra = -sum - rb;
    double out = 0;
    auto add = [&](double p, double q) { if (p < x) out += q * (x - p); };
    for (auto [p, q] : f) add(p, q);
    add(a, ra);
    add(b, rb);
    return out;
  };
  for (double x0 : {0.013, 0.026, 0.039}) {
    const int n = 52000;
    double delta = 0;
    for (int i = 0; i < n; ++i) {
      const double x = 0.052 * (i + 0.5) / n;
      const auto& s = shaft::segment_at(m, x, true);
      const double ei = 210e9 * M_PI * (std::pow(s.diameter, 4) - std::pow(s.bore, 4)) / 64;
      delta += moment(x, {{0.013, 260}, {0.039, 247}}) * moment(x, {{x0, 1.0}}) / ei * (0.052 / n);
    }
    CHECK_THAT(r.deflection[index_of(r, x0)], WithinRel(std::abs(delta), 1e-6));
  }
}

TEST_CASE("shaft_model: Rayleigh critical speed: sqrt(48 E I/(m L^3)) for one mass, (pi/L)^2 sqrt(EI/(rho A)) "
          "for a uniform shaft",
          "[analysis][shaft][closed-form]") {
  const double L = 0.3, d = 0.02, E = 207e9;
  auto m = uniform(L, d, E, 0);
  m.loads = {{"disk", L / 2, 0, 0, 5.0}};
  CHECK_THAT(shaft::first_critical_speed(m), WithinRel(std::sqrt(48 * E * second_moment(d) / (5.0 * L * L * L)), 1e-9));
  // Uniform shaft, own weight only: Rayleigh with the static deflection shape is 0.07 % above
  // the exact first mode.
  auto u = uniform(L, d, E, 7850);
  const double exact = std::pow(M_PI / L, 2) * std::sqrt(E * second_moment(d) / (7850 * M_PI * d * d / 4));
  CHECK_THAT(shaft::first_critical_speed(u), WithinRel(exact, 2e-3));
  CHECK(shaft::first_critical_speed(u) >= exact * (1 - 1e-6));
}

TEST_CASE("shaft_model: bad models are refused", "[analysis][shaft][input]") {
  auto m = uniform(0.1, 0.01, 200e9, 0);
  m.torques = {{0.02, 1.0}, {0.08, -0.5}};
  CHECK_THROWS_WITH(shaft::analyze_shaft(m), Catch::Contains("balance"));
  m.torques.clear();
  m.bearing_b = 0.2;
  CHECK_THROWS_WITH(shaft::analyze_shaft(m), Catch::Contains("on the shaft"));
  m.bearing_b = 0.1;
  m.segments[0].diameter = 0;
  CHECK_THROWS_AS(shaft::analyze_shaft(m), InputError);
}
