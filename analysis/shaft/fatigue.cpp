#include "analysis/shaft/fatigue.hpp"

#include <algorithm>
#include <limits>

#include "core/input_error.hpp"

namespace blue::shaft {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

void check_loads(const SectionLoads& l) {
  require(l.moment_alternating >= 0, "Ma", l.moment_alternating, "N*m", "must be >= 0 (a magnitude)");
  require(l.moment_mean >= 0, "Mm", l.moment_mean, "N*m", "must be >= 0 (a magnitude)");
  require(l.torque_alternating >= 0, "Ta", l.torque_alternating, "N*m", "must be >= 0 (a magnitude)");
  require(l.torque_mean >= 0, "Tm", l.torque_mean, "N*m", "must be >= 0 (a magnitude)");
  require(l.kf >= 1.0, "Kf", l.kf, "", "must be >= 1");
  require(l.kfs >= 1.0, "Kfs", l.kfs, "", "must be >= 1");
}

// A and B of Shigley eqs. 7-7..7-14: A = sqrt(4 (Kf Ma)^2 + 3 (Kfs Ta)^2), B likewise with means.
double term_a(const SectionLoads& l) {
  return std::sqrt(4.0 * std::pow(l.kf * l.moment_alternating, 2) + 3.0 * std::pow(l.kfs * l.torque_alternating, 2));
}
double term_b(const SectionLoads& l) {
  return std::sqrt(4.0 * std::pow(l.kf * l.moment_mean, 2) + 3.0 * std::pow(l.kfs * l.torque_mean, 2));
}
}  // namespace

const char* to_string(Criterion c) {
  switch (c) {
    case Criterion::asme_elliptic: return "asme_elliptic";
    case Criterion::goodman: return "goodman";
    case Criterion::gerber: return "gerber";
    case Criterion::soderberg: return "soderberg";
  }
  return "?";
}

const std::vector<Criterion>& all_criteria() {
  static const std::vector<Criterion> c = {Criterion::asme_elliptic, Criterion::goodman, Criterion::gerber,
                                           Criterion::soderberg};
  return c;
}

VonMises von_mises(double d, double bore, const SectionLoads& l) {
  require(d > 0, "diameter", d, "m", "must be > 0");
  require(bore >= 0 && bore < d, "bore", bore, "m", "must be >= 0 and smaller than the outer diameter");
  check_loads(l);
  const double k = d / (kPi * (std::pow(d, 4) - std::pow(bore, 4)));  // D / (pi (D^4 - d^4))
  auto vm = [&](double m, double t) {                                   // eqs. 7-5, 7-6
    const double sigma = 32.0 * m * k, tau = 16.0 * t * k;
    return std::sqrt(sigma * sigma + 3.0 * tau * tau);
  };
  VonMises s;
  s.alternating = vm(l.kf * l.moment_alternating, l.kfs * l.torque_alternating);
  s.mean = vm(l.kf * l.moment_mean, l.kfs * l.torque_mean);
  s.maximum = vm(l.kf * (l.moment_mean + l.moment_alternating), l.kfs * (l.torque_mean + l.torque_alternating));  // 7-15
  return s;
}

double safety_factor(Criterion c, const VonMises& s, const Strengths& st) {
  require(st.se > 0, "Se", st.se, "Pa", "must be > 0");
  const double a = s.alternating, m = s.mean;
  if (a == 0 && m == 0) return kInf;
  switch (c) {
    case Criterion::goodman:
      require(st.sut > 0, "Sut", st.sut, "Pa", "DE-Goodman needs the ultimate strength (> 0)");
      return 1.0 / (a / st.se + m / st.sut);                                           // 7-7
    case Criterion::gerber: {
      require(st.sut > 0, "Sut", st.sut, "Pa", "DE-Gerber needs the ultimate strength (> 0)");
      if (m == 0) return st.se / a;
      if (a == 0) return st.sut / m;
      const double r = 2.0 * m * st.se / (st.sut * a);
      return 0.5 * std::pow(st.sut / m, 2) * (a / st.se) * (-1.0 + std::sqrt(1.0 + r * r));  // 7-9
    }
    case Criterion::asme_elliptic:
      require(st.sy > 0, "Sy", st.sy, "Pa", "must be > 0");
      return 1.0 / std::sqrt(std::pow(a / st.se, 2) + std::pow(m / st.sy, 2));           // 7-11
    case Criterion::soderberg:
      require(st.sy > 0, "Sy", st.sy, "Pa", "must be > 0");
      return 1.0 / (a / st.se + m / st.sy);                                              // 7-13
  }
  return NAN;
}

double yield_factor(const VonMises& s, const Strengths& st) {
  require(st.sy > 0, "Sy", st.sy, "Pa", "must be > 0");
  return s.maximum == 0 ? kInf : st.sy / s.maximum;  // 7-16
}

double minimum_diameter(Criterion c, const SectionLoads& l, const Strengths& st, double n) {
  check_loads(l);
  require(n > 0, "n", n, "", "design factor must be > 0");
  require(st.se > 0, "Se", st.se, "Pa", "must be > 0");
  const double A = term_a(l), B = term_b(l);
  if (A == 0 && B == 0) throw InputError("minimum diameter: every load is zero; there is nothing to size");
  switch (c) {
    case Criterion::goodman:
      require(st.sut > 0, "Sut", st.sut, "Pa", "DE-Goodman needs the ultimate strength (> 0)");
      return std::cbrt(16.0 * n / kPi * (A / st.se + B / st.sut));                        // 7-8
    case Criterion::gerber: {
      require(st.sut > 0, "Sut", st.sut, "Pa", "DE-Gerber needs the ultimate strength (> 0)");
      if (A == 0) return std::cbrt(16.0 * n * B / (kPi * st.sut));
      const double r = 2.0 * B * st.se / (A * st.sut);
      return std::cbrt(8.0 * n * A / (kPi * st.se) * (1.0 + std::sqrt(1.0 + r * r)));   // 7-10
    }
    case Criterion::asme_elliptic:
      require(st.sy > 0, "Sy", st.sy, "Pa", "must be > 0");
      return std::cbrt(16.0 * n / kPi * std::sqrt(std::pow(A / st.se, 2) + std::pow(B / st.sy, 2)));  // 7-12
    case Criterion::soderberg:
      require(st.sy > 0, "Sy", st.sy, "Pa", "must be > 0");
      return std::cbrt(16.0 * n / kPi * (A / st.se + B / st.sy));                          // 7-14
  }
  return NAN;
}

double minimum_outer_diameter(Criterion c, const SectionLoads& l, const Strengths& st, double n, double bore) {
  require(bore > 0, "bore", bore, "m", "must be > 0 (use minimum_diameter for a solid section)");
  require(n > 0, "n", n, "", "design factor must be > 0");
  const double solid = minimum_diameter(c, l, st, n);  // also validates
  double lo = bore * (1.0 + 1e-12), hi = std::max(solid, bore) * 2.0 + bore;
  while (safety_factor(c, von_mises(hi, bore, l), st) < n) hi *= 2.0;
  for (int i = 0; i < 200 && (hi - lo) > 1e-15 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (safety_factor(c, von_mises(mid, bore, l), st) >= n ? hi : lo) = mid;
  }
  return hi;
}

double alternating_torque_capacity(double d, double bore, double ma, double kf, double kfs, double se, double fs) {
  require(d > 0, "D", d, "m", "must be > 0");
  require(bore >= 0 && bore < d, "d (bore)", bore, "m", "must be >= 0 and smaller than D");
  require(ma >= 0, "Ma", ma, "N*m", "must be >= 0");
  require(kf >= 1, "k_ff", kf, "", "must be >= 1");
  require(kfs >= 1, "k_ft", kfs, "", "must be >= 1");
  require(se > 0, "Se", se, "Pa", "must be > 0");
  require(fs > 0, "fs", fs, "", "must be > 0");
  const double i4 = std::pow(d, 4) - std::pow(bore, 4);
  const double cap = kPi * kPi * i4 * i4 * se * se / (fs * fs * d * d);
  const double bend = std::pow(32.0 * kf * ma, 2);
  if (bend >= cap) return 0.0;
  return std::sqrt((cap - bend) / (768.0 * kfs * kfs));
}

}  // namespace blue::shaft
