#include "analysis/shaft/shaft_model.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/input_error.hpp"

namespace blue::shaft {
namespace {
constexpr double kPi = 3.14159265358979323846;

double second_moment(const ShaftSegment& s) {
  return kPi * (std::pow(s.diameter, 4) - std::pow(s.bore, 4)) / 64.0;
}

std::string idx(const char* what, std::size_t i) { return std::string(what) + "[" + std::to_string(i) + "]"; }

void validate(const ShaftModel& m) {
  if (m.segments.empty()) throw InputError("shaft: sections: at least one section is needed");
  for (std::size_t i = 0; i < m.segments.size(); ++i) {
    const auto& s = m.segments[i];
    require(s.diameter > 0, idx("sections", i) + ".diameter", s.diameter, "m", "must be > 0");
    require(s.bore >= 0 && s.bore < s.diameter, idx("sections", i) + ".bore", s.bore, "m",
            "must be >= 0 and smaller than the diameter");
    require(s.end > s.start, idx("sections", i) + ".length", s.end - s.start, "m", "must be > 0");
    if (i > 0)
      require(std::abs(s.start - m.segments[i - 1].end) < 1e-12, idx("sections", i) + ".start", s.start, "m",
              "sections must be contiguous");
  }
  const double x0 = m.segments.front().start, x1 = m.segments.back().end;
  require(m.bearing_a >= x0 && m.bearing_a <= x1, "bearings[0]", m.bearing_a, "m", "must lie on the shaft");
  require(m.bearing_b >= x0 && m.bearing_b <= x1, "bearings[1]", m.bearing_b, "m", "must lie on the shaft");
  require(m.bearing_b > m.bearing_a, "bearings[1]", m.bearing_b, "m", "must be to the right of bearings[0]");
  require(m.youngs_modulus > 0, "youngs_modulus", m.youngs_modulus, "Pa", "must be > 0");
  require(m.density >= 0, "density", m.density, "kg/m^3", "must be >= 0");
  for (std::size_t i = 0; i < m.loads.size(); ++i) {
    const auto& l = m.loads[i];
    require(l.position >= x0 && l.position <= x1, idx("loads", i) + ".position", l.position, "m",
            "must lie on the shaft");
    require(std::isfinite(l.fy) && std::isfinite(l.fz), idx("loads", i) + ".force", l.fy, "N", "must be finite");
    require(l.mass >= 0, idx("loads", i) + ".mass", l.mass, "kg", "must be >= 0");
  }
  double sum = 0, big = 0;
  for (std::size_t i = 0; i < m.torques.size(); ++i) {
    const auto& t = m.torques[i];
    require(t.position >= x0 && t.position <= x1, idx("torques", i) + ".position", t.position, "m",
            "must lie on the shaft");
    sum += t.torque;
    big = std::max(big, std::abs(t.torque));
  }
  require(std::abs(sum) <= 1e-9 * std::max(1.0, big), "torques", sum, "N*m",
          "the torques applied to the shaft must balance (sum to zero)");
}

// Transverse forces including reactions, as (position, fy, fz).
struct Force {
  double x, fy, fz;
};

std::vector<Force> all_forces(const ShaftModel& m, ShaftResponse& r) {
  double sy = 0, sz = 0, my = 0, mz = 0;
  for (const auto& l : m.loads) {
    sy += l.fy;
    sz += l.fz;
    my += l.fy * (l.position - m.bearing_a);
    mz += l.fz * (l.position - m.bearing_a);
  }
  const double span = m.bearing_b - m.bearing_a;
  r.rb_y = -my / span;
  r.rb_z = -mz / span;
  r.ra_y = -sy - r.rb_y;
  r.ra_z = -sz - r.rb_z;
  r.ra = std::hypot(r.ra_y, r.ra_z);
  r.rb = std::hypot(r.rb_y, r.rb_z);
  std::vector<Force> f;
  for (const auto& l : m.loads) f.push_back({l.position, l.fy, l.fz});
  f.push_back({m.bearing_a, r.ra_y, r.ra_z});
  f.push_back({m.bearing_b, r.rb_y, r.rb_z});
  return f;
}

// Moment of the forces left of x (strictly left; a force exactly at x contributes 0 anyway).
void moment_at(const std::vector<Force>& f, double x, double& my, double& mz) {
  my = mz = 0;
  for (const auto& q : f)
    if (q.x < x) {
      my += q.fy * (x - q.x);
      mz += q.fz * (x - q.x);
    }
}

}  // namespace

const ShaftSegment& segment_at(const ShaftModel& m, double x, bool right_side) {
  for (std::size_t i = 0; i < m.segments.size(); ++i) {
    const auto& s = m.segments[i];
    const bool last = i + 1 == m.segments.size();
    if (right_side ? (x >= s.start && (x < s.end || (last && x <= s.end)))
                   : ((x > s.start || (i == 0 && x >= s.start)) && x <= s.end))
      return s;
  }
  throw InputError("shaft: position " + std::to_string(x * 1e3) + " mm is off the shaft");
}

ShaftResponse analyze_shaft(const ShaftModel& m, double step) {
  validate(m);
  require(step > 0, "step", step, "m", "must be > 0");
  ShaftResponse r;
  const std::vector<Force> forces = all_forces(m, r);

  // Stations: every breakpoint, then subdivided to at most `step`.
  std::vector<double> bp = {m.segments.front().start, m.segments.back().end, m.bearing_a, m.bearing_b};
  for (const auto& s : m.segments) bp.push_back(s.start);
  for (const auto& l : m.loads) bp.push_back(l.position);
  for (const auto& t : m.torques) bp.push_back(t.position);
  std::sort(bp.begin(), bp.end());
  bp.erase(std::unique(bp.begin(), bp.end(), [](double a, double b) { return std::abs(a - b) < 1e-15; }), bp.end());
  std::vector<double>& x = r.x;
  for (std::size_t i = 0; i + 1 < bp.size(); ++i) {
    const int n = std::max(1, static_cast<int>(std::ceil((bp[i + 1] - bp[i]) / step)));
    for (int k = 0; k < n; ++k) x.push_back(bp[i] + (bp[i + 1] - bp[i]) * k / n);
  }
  x.push_back(bp.back());

  // Moments and torque at the stations.
  const std::size_t n = x.size();
  r.my.resize(n);
  r.mz.resize(n);
  r.moment.resize(n);
  r.torque.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    moment_at(forces, x[i], r.my[i], r.mz[i]);
    r.moment[i] = std::hypot(r.my[i], r.mz[i]);
    double t = 0;
    for (const auto& q : m.torques)
      if (q.position <= x[i] + 1e-15) t += q.torque;
    r.torque[i] = t;
  }

  // Integrate y'' = M/(EI) exactly on each interval (M linear, EI constant inside it), from
  // theta = y = 0 at the left end; then add c0 + c1 x so that y = 0 at both bearings.
  auto integrate = [&](const std::vector<double>& mom, std::vector<double>& th, std::vector<double>& y) {
    th.assign(n, 0.0);
    y.assign(n, 0.0);
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const double h = x[i + 1] - x[i];
      const ShaftSegment& s = segment_at(m, 0.5 * (x[i] + x[i + 1]), true);
      const double ei = m.youngs_modulus * second_moment(s);
      const double ka = mom[i] / ei, kb = mom[i + 1] / ei;
      th[i + 1] = th[i] + 0.5 * (ka + kb) * h;
      y[i + 1] = y[i] + th[i] * h + (2.0 * ka + kb) * h * h / 6.0;
    }
    auto at = [&](double xx) {
      const auto it = std::lower_bound(x.begin(), x.end(), xx - 1e-15);
      return static_cast<std::size_t>(it - x.begin());
    };
    const std::size_t ia = at(m.bearing_a), ib = at(m.bearing_b);
    const double c1 = -(y[ib] - y[ia]) / (x[ib] - x[ia]);
    const double c0 = -y[ia] - c1 * x[ia];
    for (std::size_t i = 0; i < n; ++i) {
      y[i] += c0 + c1 * x[i];
      th[i] += c1;
    }
    return std::make_pair(ia, ib);
  };
  std::vector<double> ty, yy, tz, yz;
  const auto [ia, ib] = integrate(r.my, ty, yy);
  integrate(r.mz, tz, yz);
  r.deflection.resize(n);
  r.slope.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    r.deflection[i] = std::hypot(yy[i], yz[i]);
    r.slope[i] = std::hypot(ty[i], tz[i]);
    r.max_deflection = std::max(r.max_deflection, r.deflection[i]);
  }
  r.slope_a = r.slope[ia];
  r.slope_b = r.slope[ib];
  return r;
}

SectionForces forces_at(const ShaftModel& m, const ShaftResponse& r, double x, bool right_side) {
  std::vector<Force> f;
  for (const auto& l : m.loads) f.push_back({l.position, l.fy, l.fz});
  f.push_back({m.bearing_a, r.ra_y, r.ra_z});
  f.push_back({m.bearing_b, r.rb_y, r.rb_z});
  SectionForces s;
  moment_at(f, x, s.my, s.mz);
  s.moment = std::hypot(s.my, s.mz);
  for (const auto& q : m.torques)
    if (right_side ? q.position <= x + 1e-15 : q.position < x - 1e-15) s.torque += q.torque;
  return s;
}

double first_critical_speed(const ShaftModel& model, double g, int elements) {
  require(g > 0, "gravity", g, "m/s^2", "must be > 0");
  require(elements >= 10, "elements", elements, "", "must be >= 10");
  validate(model);
  // Gravity model: the shaft's own weight lumped at element centres plus the attached masses.
  ShaftModel w = model;
  w.loads.clear();
  w.torques.clear();
  const double x0 = model.segments.front().start, x1 = model.segments.back().end;
  std::vector<std::pair<double, double>> masses;  // (x, m)
  for (int e = 0; e < elements; ++e) {
    const double a = x0 + (x1 - x0) * e / elements, b = x0 + (x1 - x0) * (e + 1) / elements;
    const double xc = 0.5 * (a + b);
    const ShaftSegment& s = segment_at(model, xc, true);
    const double area = kPi * (s.diameter * s.diameter - s.bore * s.bore) / 4.0;
    masses.push_back({xc, model.density * area * (b - a)});
  }
  for (const auto& l : model.loads)
    if (l.mass > 0) masses.push_back({l.position, l.mass});
  for (const auto& [xm, mm] : masses) w.loads.push_back({"weight", xm, 0.0, -mm * g, 0.0});
  const ShaftResponse r = analyze_shaft(w, (x1 - x0) / elements);
  double num = 0, den = 0;
  for (const auto& [xm, mm] : masses) {
    const auto it = std::lower_bound(r.x.begin(), r.x.end(), xm - 1e-15);
    const std::size_t i = static_cast<std::size_t>(it - r.x.begin());
    // Deflection magnitudes: on an overhang the gravity deflection points up, and Shigley
    // (section 7-6) takes the weights there in the direction of the deflection (mode shape).
    const double y = r.deflection[i];
    num += mm * g * y;
    den += mm * g * y * y;
  }
  require(den > 0, "shaft", 0.0, "", "has no mass or no deflection; the critical speed is undefined");
  return std::sqrt(g * num / den);  // Shigley eq. 7-23
}

}  // namespace blue::shaft
