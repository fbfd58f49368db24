#include "analysis/belt/belt_solve.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "core/input_error.hpp"

namespace blue::belt {

std::vector<int> default_stock_teeth() {
  std::vector<int> s;
  for (int n = 10; n <= 30; ++n) s.push_back(n);
  for (int n : {32, 36, 40, 42, 44, 48, 60, 72}) s.push_back(n);
  return s;
}

std::vector<int> parse_stock_list(const std::string& text, const std::string& field) {
  std::set<int> out;
  std::stringstream ss(text);
  std::string item;
  auto bad = [&](const std::string& what) {
    throw InputError(field + " = " + text + ": '" + what +
                     "' is not a tooth count or range; write e.g. 10-30,32,36,40 (whole numbers >= 1)");
  };
  auto to_int = [&](const std::string& s) {
    if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos) bad(s);
    const long v = std::stol(s);
    if (v < 1 || v > 100000) bad(s);
    return static_cast<int>(v);
  };
  while (std::getline(ss, item, ',')) {
    item.erase(std::remove(item.begin(), item.end(), ' '), item.end());
    if (item.empty()) continue;
    const auto dash = item.find('-');
    if (dash == std::string::npos) {
      out.insert(to_int(item));
    } else {
      const int a = to_int(item.substr(0, dash)), b = to_int(item.substr(dash + 1));
      if (b < a) bad(item);
      for (int n = a; n <= b; ++n) out.insert(n);
    }
  }
  if (out.empty()) throw InputError(field + " = " + text + ": the stock list is empty");
  return {out.begin(), out.end()};
}

double parse_ratio(const std::string& text, const std::string& field) {
  auto fail = [&]() -> double {
    throw InputError(field + " = " + text + ": expected a ratio > 0 written 4/3, 4:3 or 1.3333");
  };
  const auto sep = text.find_first_of("/:");
  try {
    std::size_t used = 0;
    if (sep == std::string::npos) {
      const double v = std::stod(text, &used);
      if (used != text.size() || !(v > 0) || !std::isfinite(v)) return fail();
      return v;
    }
    const std::string a = text.substr(0, sep), b = text.substr(sep + 1);
    std::size_t ua = 0, ub = 0;
    const double x = std::stod(a, &ua), y = std::stod(b, &ub);
    if (ua != a.size() || ub != b.size() || !(x > 0) || !(y > 0) || !std::isfinite(x / y)) return fail();
    return x / y;
  } catch (const std::logic_error&) {
    return fail();
  }
}

std::vector<SolveCandidate> solve_tooth_pairs(const SolveRequest& q) {
  if (!q.pitch) throw InputError("belt solve: no belt pitch given");
  require(q.belt_length > 0, "belt length", q.belt_length, "m", "must be > 0");
  require(q.target_ratio > 0 && std::isfinite(q.target_ratio), "--ratio", q.target_ratio, "", "must be > 0");
  require(q.tolerance >= 0 && q.tolerance < 1, "--tolerance", q.tolerance, "", "must be in [0, 1)");
  require(q.min_clearance >= 0, "--clearance", q.min_clearance, "m", "must be >= 0");
  if (q.stock.empty()) throw InputError("belt solve: the stock list is empty");
  std::vector<SolveCandidate> out;
  for (int n1 : q.stock) {
    for (int n2 : q.stock) {
      const double ratio = static_cast<double>(n2) / n1;
      const double err = (ratio - q.target_ratio) / q.target_ratio;
      if (std::abs(err) > q.tolerance + 1e-12) continue;
      const double d1 = pitch_diameter(n1, *q.pitch), d2 = pitch_diameter(n2, *q.pitch);
      // A belt too short for this pair cannot be fitted at any centre distance.
      const double big = std::max(d1, d2), small = std::min(d1, d2);
      const double l_min = M_PI * (big + small) / 2.0 + M_PI / 2.0 * (big - small);
      if (!(q.belt_length > l_min)) continue;
      SolveCandidate c;
      c.driver_teeth = n1;
      c.driven_teeth = n2;
      c.ratio = ratio;
      c.ratio_error = err;
      c.geometry = tooth_drive(*q.pitch, n1, n2, 0.0, q.belt_length);
      if (c.geometry.clearance < q.min_clearance) continue;
      c.teeth_in_mesh_warn = c.geometry.teeth_in_mesh < 6;
      out.push_back(c);
    }
  }
  std::sort(out.begin(), out.end(), [](const SolveCandidate& a, const SolveCandidate& b) {
    const double ea = std::abs(a.ratio_error), eb = std::abs(b.ratio_error);
    if (std::abs(ea - eb) > 1e-12) return ea < eb;
    if (a.geometry.teeth_in_mesh != b.geometry.teeth_in_mesh) return a.geometry.teeth_in_mesh > b.geometry.teeth_in_mesh;
    return a.driver_teeth < b.driver_teeth;
  });
  return out;
}

}  // namespace blue::belt
