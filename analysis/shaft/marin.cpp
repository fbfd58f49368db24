#include "analysis/shaft/marin.hpp"

#include <boost/math/distributions/normal.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>

#include "core/input_error.hpp"

namespace blue::shaft {
namespace {
constexpr double kMPa = 1e6;
constexpr double kKpsi = 6.894757293168e6;  // Pa per kpsi
constexpr double kInch = 0.0254;
}  // namespace

Finish parse_finish(const std::string& text, const std::string& field) {
  std::string t;
  for (char c : text) t.push_back(c == '_' ? '-' : static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
  if (t == "ground") return Finish::ground;
  if (t == "machined") return Finish::machined;
  if (t == "cold-drawn") return Finish::cold_drawn;
  if (t == "hot-rolled") return Finish::hot_rolled;
  if (t == "as-forged" || t == "forged") return Finish::as_forged;
  throw InputError(field + " = " + text + ": must be one of ground, machined, cold-drawn, hot-rolled, as-forged");
}

const char* to_string(Finish f) {
  switch (f) {
    case Finish::ground: return "ground";
    case Finish::machined: return "machined";
    case Finish::cold_drawn: return "cold-drawn";
    case Finish::hot_rolled: return "hot-rolled";
    case Finish::as_forged: return "as-forged";
  }
  return "?";
}

MarinTable parse_marin_table(const std::string& text, const std::string& field) {
  if (text == "9th" || text == "9") return MarinTable::shigley_9th;
  if (text == "10th" || text == "10") return MarinTable::shigley_10th;
  if (text == "11th" || text == "11") return MarinTable::shigley_11th;
  throw InputError(field + " = " + text + ": must be one of 9th, 10th, 11th (editions of Shigley's Table 6-2)");
}

const char* to_string(MarinTable t) {
  switch (t) {
    case MarinTable::shigley_9th: return "9th";
    case MarinTable::shigley_10th: return "10th";
    case MarinTable::shigley_11th: return "11th";
  }
  return "?";
}

SurfaceConstants surface_constants(Finish finish, MarinTable table) {
  if (table == MarinTable::shigley_11th) {
    // 11th ed. (2020) Table 6-2, MPa constants.
    switch (finish) {
      case Finish::ground: return {1.38, -0.067};
      case Finish::machined:
      case Finish::cold_drawn: return {3.04, -0.217};
      case Finish::hot_rolled: return {38.6, -0.650};
      case Finish::as_forged: return {54.9, -0.758};
    }
  }
  // 9th ed. (2011) and 10th ed. (2015) Table 6-2, MPa constants (the same table).
  switch (finish) {
    case Finish::ground: return {1.58, -0.085};
    case Finish::machined:
    case Finish::cold_drawn: return {4.51, -0.265};
    case Finish::hot_rolled: return {57.7, -0.718};
    case Finish::as_forged: return {272.0, -0.995};
  }
  return {};
}

MarinFactors marin(const MarinInput& in) {
  require(in.ultimate_strength > 0, "Sut", in.ultimate_strength, "Pa", "must be > 0");
  require(in.reliability >= 0.5 && in.reliability < 1.0, "reliability", in.reliability, "",
          "must be in [0.5, 1) (50 % gives ke = 1)");
  require(in.miscellaneous > 0, "kf (miscellaneous)", in.miscellaneous, "", "must be > 0");
  MarinFactors f;
  const double sut_mpa = in.ultimate_strength / kMPa;
  // Eq. 6-8.
  f.se_prime = sut_mpa <= 1400.0 ? 0.5 * in.ultimate_strength : 700.0 * kMPa;
  // Eq. 6-19, Table 6-2 of the chosen edition (MPa constants).
  f.table = in.table;
  f.surface = surface_constants(in.finish, in.table);
  f.ka = f.surface.a * std::pow(sut_mpa, f.surface.b);
  // Eq. 6-20 (axial loading has no size effect, eq. 6-21).
  if (in.diameter && in.load != LoadType::axial) {
    const double d_mm = *in.diameter * 1e3;
    require(d_mm >= 2.79 && d_mm <= 254.0, "diameter", d_mm, "mm",
            "size factor kb (Shigley eq. 6-20) is fitted for 2.79-254 mm");
    f.kb = d_mm <= 51.0 ? std::pow(d_mm / 7.62, -0.107) : 1.51 * std::pow(d_mm, -0.157);
  }
  // Eq. 6-26.
  f.kc = in.load == LoadType::bending ? 1.0 : (in.load == LoadType::axial ? 0.85 : 0.59);
  // Eq. 6-27 (degF). Room temperature (68-70 degF) is taken as 70 degF.
  if (in.temperature) {
    double tf = (*in.temperature - 273.15) * 9.0 / 5.0 + 32.0;
    require(tf >= 68.0 - 1e-9 && tf <= 1000.0 + 1e-9, "temperature", *in.temperature - 273.15, "degC",
            "Marin kd (Shigley eq. 6-27) is fitted for 20-538 degC (68-1000 degF)");
    tf = std::max(tf, 70.0);
    f.kd = 0.975 + 0.432e-3 * tf - 0.115e-5 * tf * tf + 0.104e-8 * std::pow(tf, 3) - 0.595e-12 * std::pow(tf, 4);
  }
  // Eq. 6-29.
  const double za = in.reliability == 0.5 ? 0.0
                                          : boost::math::quantile(boost::math::normal_distribution<double>(0.0, 1.0),
                                                                  in.reliability);
  f.ke = 1.0 - 0.08 * za;
  f.kf = in.miscellaneous;
  f.se = f.ka * f.kb * f.kc * f.kd * f.ke * f.kf * f.se_prime;  // eq. 6-18
  return f;
}

double neuber_constant(double sut, bool torsion) {
  require(sut > 0, "Sut", sut, "Pa", "must be > 0");
  const double s = sut / kKpsi;
  const double hi = torsion ? 220.0 : 250.0;
  require(s >= 50.0 - 1e-9 && s <= hi + 1e-9, "Sut", s, "kpsi",
          torsion ? "the torsion Neuber fit (Shigley eq. 6-35b) covers 50-220 kpsi (345-1517 MPa)"
                  : "the bending Neuber fit (Shigley eq. 6-35a) covers 50-250 kpsi (345-1724 MPa)");
  const double root_a_in = torsion ? 0.190 - 2.51e-3 * s + 1.35e-5 * s * s - 2.67e-8 * s * s * s
                                   : 0.246 - 3.08e-3 * s + 1.51e-5 * s * s - 2.67e-8 * s * s * s;
  return root_a_in * std::sqrt(kInch);  // sqrt(in) -> sqrt(m)
}

double notch_sensitivity(double sut, double radius, bool torsion) {
  require(radius > 0, "notch radius", radius, "m", "must be > 0");
  return 1.0 / (1.0 + neuber_constant(sut, torsion) / std::sqrt(radius));  // eq. 6-34
}

double fatigue_factor(double kt, double q) {
  require(kt >= 1.0, "Kt", kt, "", "must be >= 1");
  require(q >= 0.0 && q <= 1.0, "q", q, "", "must be in [0, 1]");
  return 1.0 + q * (kt - 1.0);  // eq. 6-32
}

ShoulderKt shoulder_fillet_kt(double big_d, double small_d, double r) {
  require(small_d > 0, "small diameter", small_d, "m", "must be > 0");
  require(big_d > small_d, "large diameter", big_d, "m", "must exceed the small diameter");
  require(r > 0, "fillet radius", r, "m", "must be > 0");
  const double h = (big_d - small_d) / 2.0, hr = h / r, s = std::sqrt(hr), x = 2.0 * h / big_d;
  require(hr >= 0.1 && hr <= 20.0, "h/r", hr, "", "Roark's shoulder-fillet fit (bending) covers 0.1 <= h/r <= 20");
  double c1, c2, c3, c4;
  // Bending, Roark Table 17.1 case 17b.
  if (hr <= 2.0) {
    c1 = 0.947 + 1.206 * s - 0.131 * hr;
    c2 = 0.022 - 3.405 * s + 0.915 * hr;
    c3 = 0.869 + 1.777 * s - 0.555 * hr;
    c4 = -0.810 + 0.422 * s - 0.260 * hr;
  } else {
    c1 = 1.232 + 0.832 * s - 0.008 * hr;
    c2 = -3.813 + 0.968 * s - 0.260 * hr;
    c3 = 7.423 - 4.868 * s + 0.869 * hr;
    c4 = -3.839 + 3.070 * s - 0.600 * hr;
  }
  ShoulderKt k;
  k.kt = c1 + c2 * x + c3 * x * x + c4 * x * x * x;
  // Torsion, Roark Table 17.1 case 17c, 0.25 <= h/r <= 4.
  const double hrt = std::clamp(hr, 0.25, 4.0);
  require(hr <= 4.0 + 1e-12, "h/r", hr, "", "Roark's shoulder-fillet fit (torsion) covers 0.25 <= h/r <= 4");
  const double st = std::sqrt(hrt);
  c1 = 0.905 + 0.783 * st - 0.075 * hrt;
  c2 = -0.437 - 1.969 * st + 0.553 * hrt;
  c3 = 1.557 + 1.073 * st - 0.578 * hrt;
  c4 = -1.061 + 0.171 * st + 0.086 * hrt;
  k.kts = c1 + c2 * x + c3 * x * x + c4 * x * x * x;
  k.kt = std::max(1.0, k.kt);
  k.kts = std::max(1.0, k.kts);
  return k;
}

}  // namespace blue::shaft
