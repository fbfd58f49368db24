#include "core/units.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <algorithm>
#include <map>
#include <optional>
#include <tuple>
#include <sstream>
#include <vector>

#include "core/input_error.hpp"
#include "core/text.hpp"

namespace blue::units {

namespace {
constexpr double pi = 3.14159265358979323846;

Dimension make(int L, int M, int T, int I = 0, int K = 0, int A = 0) {
  Dimension d;
  d.e = {L, M, T, I, K, A};
  return d;
}

struct UnitDef {
  double factor;
  Dimension dim;
};

// The units the design file understands. Prefixed forms are listed explicitly so that the
// table is the whole truth (no surprising "Mm" megametres). Temperatures are handled apart.
const std::map<std::string, UnitDef>& table() {
  static const std::map<std::string, UnitDef> t = [] {
    std::map<std::string, UnitDef> u;
    const Dimension L = make(1, 0, 0), M = make(0, 1, 0), T = make(0, 0, 1), I = make(0, 0, 0, 1),
                    A = make(0, 0, 0, 0, 0, 1), N = make(1, 1, -2), Pa = make(-1, 1, -2),
                    J = make(2, 1, -2), W = make(2, 1, -3), V = make(2, 1, -3, -1),
                    Ohm = make(2, 1, -3, -2), H = make(2, 1, -2, -2), none = make(0, 0, 0);
    // length
    u["m"] = {1, L}; u["mm"] = {1e-3, L}; u["cm"] = {1e-2, L}; u["um"] = {1e-6, L};
    u["µm"] = {1e-6, L}; u["km"] = {1e3, L}; u["in"] = {0.0254, L}; u["ft"] = {0.3048, L};
    u["nm"] = {1e-9, L};
    // mass
    u["kg"] = {1, M}; u["g"] = {1e-3, M}; u["mg"] = {1e-6, M}; u["lb"] = {0.45359237, M};
    u["oz"] = {0.028349523125, M}; u["t"] = {1e3, M};
    // time
    u["s"] = {1, T}; u["ms"] = {1e-3, T}; u["us"] = {1e-6, T}; u["µs"] = {1e-6, T};
    u["min"] = {60, T}; u["h"] = {3600, T};
    // current
    u["A"] = {1, I}; u["mA"] = {1e-3, I};
    // angle (its own dimension)
    u["rad"] = {1, A}; u["deg"] = {pi / 180, A}; u["°"] = {pi / 180, A}; u["rev"] = {2 * pi, A};
    u["mrad"] = {1e-3, A};
    u["rpm"] = {2 * pi / 60, A / T};
    u["Hz"] = {1, make(0, 0, -1)}; u["kHz"] = {1e3, make(0, 0, -1)};
    // force, torque, pressure, energy, power
    u["N"] = {1, N}; u["kN"] = {1e3, N}; u["mN"] = {1e-3, N}; u["lbf"] = {4.4482216152605, N};
    u["kgf"] = {9.80665, N};
    u["Nm"] = {1, N * L}; u["Nmm"] = {1e-3, N * L};
    u["Pa"] = {1, Pa}; u["kPa"] = {1e3, Pa}; u["MPa"] = {1e6, Pa}; u["GPa"] = {1e9, Pa};
    u["psi"] = {6894.757293168, Pa}; u["ksi"] = {6894757.293168, Pa}; u["bar"] = {1e5, Pa};
    u["J"] = {1, J}; u["mJ"] = {1e-3, J}; u["W"] = {1, W}; u["mW"] = {1e-3, W}; u["kW"] = {1e3, W};
    // electrical
    u["V"] = {1, V}; u["mV"] = {1e-3, V}; u["ohm"] = {1, Ohm}; u["Ohm"] = {1, Ohm};
    u["Ω"] = {1, Ohm}; u["mohm"] = {1e-3, Ohm}; u["kohm"] = {1e3, Ohm}; u["H"] = {1, H};
    u["mH"] = {1e-3, H}; u["uH"] = {1e-6, H}; u["µH"] = {1e-6, H};
    // dimensionless
    u["%"] = {0.01, none};
    return u;
  }();
  return t;
}

struct Affine {
  double scale, offset;  // K = scale * value + offset
};
const std::map<std::string, Affine>& temperatures() {
  static const std::map<std::string, Affine> t = {
      {"K", {1.0, 0.0}},           {"degC", {1.0, 273.15}}, {"°C", {1.0, 273.15}},
      {"C", {1.0, 273.15}},        {"degF", {5.0 / 9.0, 273.15 - 32.0 * 5.0 / 9.0}},
      {"°F", {5.0 / 9.0, 273.15 - 32.0 * 5.0 / 9.0}}};
  return t;
}

std::string lower(const std::string& s) {
  std::string l = s;
  for (char& c : l) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return l;
}

// The known unit nearest to `sym` as a "did you mean" hint, or "" when none is plausibly a
// typo (at most a third of the letters wrong, minimum 2 edits, as nearest in core/text.hpp). Ranked by:
// 1) the expected dimension, when the symbol is the whole unit ("15 mmm" for a length: 'mm',
//    not 'Nmm'); 2) the edit distance ignoring case ("mpa": 'MPa'); 3) the exact edit distance;
// 4) the shorter unit (the base or the more common one: 'mm' before 'Nmm'); 5) the name.
std::string suggest_unit(const std::string& sym, const Dimension* expected) {
  struct Candidate {
    std::string name;
    Dimension dim;
  };
  std::vector<Candidate> all;
  for (const auto& [k, v] : table()) all.push_back({k, v.dim});
  for (const auto& [k, v] : temperatures()) all.push_back({k, dim::temperature});
  const std::size_t allowed = std::max<std::size_t>(2, sym.size() / 3);
  const std::string sym_lower = lower(sym);
  using Key = std::tuple<int, std::size_t, std::size_t, std::size_t, std::string>;
  std::optional<Key> best;
  for (const auto& c : all) {
    const std::size_t folded = edit_distance(sym_lower, lower(c.name));
    if (folded > allowed) continue;
    const Key key{expected && c.dim == *expected ? 0 : 1, folded, edit_distance(sym, c.name), c.name.size(),
                  c.name};
    if (!best || key < *best) best = key;
  }
  return best ? std::get<4>(*best) : std::string();
}

[[noreturn]] void unknown_unit(const std::string& sym, std::string_view text, const Dimension* expected) {
  std::string msg = "unknown unit '" + sym + "' in '" + std::string(text) + "'";
  const std::string hint = suggest_unit(sym, expected);
  if (!hint.empty()) msg += "; did you mean '" + hint + "'?";
  throw InputError(msg);
}

// Replace multi-byte operator and exponent spellings with ASCII ones.
std::string normalise(std::string s) {
  const std::pair<const char*, const char*> repl[] = {
      {"\xC2\xB7", "*"},  // middle dot ·
      {"\xE2\x8B\x85", "*"},  // dot operator ⋅
      {"\xC3\x97", "*"},  // ×
      {"\xC2\xB2", "^2"}, {"\xC2\xB3", "^3"}, {"\xE2\x81\xBB\xC2\xB9", "^-1"}};
  for (const auto& [from, to] : repl) {
    size_t pos = 0;
    const std::string f = from;
    while ((pos = s.find(f, pos)) != std::string::npos) {
      s.replace(pos, f.size(), to);
      pos += std::string(to).size();
    }
  }
  return s;
}

// Parses the unit expression (already trimmed, non-empty) into factor and dimension.
// `expected`, when known, ranks the hint for an unknown unit that is the whole expression.
UnitDef parse_unit(const std::string& unit_in, std::string_view text, const Dimension* expected = nullptr) {
  const std::string unit = normalise(unit_in);
  if (!unit.empty() && (unit.back() == '*' || unit.back() == '/' || unit.front() == '*'))
    throw InputError("malformed unit '" + unit_in + "' in '" + std::string(text) + "'");
  UnitDef result{1.0, Dimension{}};
  size_t i = 0;
  bool divide = false;
  bool expect_factor = true;
  while (i < unit.size()) {
    const char c = unit[i];
    if (c == ' ' || c == '*') {
      ++i;
      continue;
    }
    if (c == '/') {
      if (divide || expect_factor)
        throw InputError("malformed unit '" + unit_in + "' in '" + std::string(text) + "'");
      divide = true;
      expect_factor = true;
      ++i;
      continue;
    }
    // symbol: letters, %, °, µ, Ω (any non-operator, non-digit, non-^ byte)
    size_t j = i;
    while (j < unit.size() && unit[j] != ' ' && unit[j] != '*' && unit[j] != '/' && unit[j] != '^' &&
           !(std::isdigit(static_cast<unsigned char>(unit[j])) || unit[j] == '-'))
      ++j;
    const std::string sym = unit.substr(i, j - i);
    if (sym.empty()) throw InputError("malformed unit '" + unit_in + "' in '" + std::string(text) + "'");
    int power = 1;
    if (j < unit.size() && unit[j] == '^') {
      size_t k = j + 1;
      if (k < unit.size() && unit[k] == '-') ++k;
      size_t digits_start = k;
      while (k < unit.size() && std::isdigit(static_cast<unsigned char>(unit[k]))) ++k;
      if (k == digits_start)
        throw InputError("malformed exponent in unit '" + unit_in + "' in '" + std::string(text) + "'");
      power = std::atoi(unit.substr(j + 1, k - j - 1).c_str());
      if (power == 0 || std::abs(power) > 4)
        throw InputError("exponent out of range in unit '" + unit_in + "' in '" + std::string(text) + "'");
      j = k;
    } else if (j < unit.size() && std::isdigit(static_cast<unsigned char>(unit[j]))) {
      // "m2", "mm3" style exponents
      size_t k = j;
      while (k < unit.size() && std::isdigit(static_cast<unsigned char>(unit[k]))) ++k;
      power = std::atoi(unit.substr(j, k - j).c_str());
      if (power < 1 || power > 4)
        throw InputError("exponent out of range in unit '" + unit_in + "' in '" + std::string(text) + "'");
      j = k;
    } else if (j < unit.size() && unit[j] == '-') {
      throw InputError("malformed unit '" + unit_in + "' in '" + std::string(text) + "'");
    }
    // Inside a compound unit, K is a temperature difference (thermal resistance "K/W"); the
    // affine scales (degC, degF) stand alone only.
    if (temperatures().count(sym) && sym != "C" && sym != "K")
      throw InputError("temperature unit '" + sym + "' must stand alone, in '" + std::string(text) + "'");
    static const UnitDef kelvin_difference{1.0, dim::temperature};
    auto it = table().find(sym);
    if (sym != "K" && it == table().end()) unknown_unit(sym, text, sym == unit && power == 1 ? expected : nullptr);
    const UnitDef& u = sym == "K" ? kelvin_difference : it->second;
    const int p = divide ? -power : power;
    result.factor *= std::pow(u.factor, p);
    for (int a = 0; a < 6; ++a) result.dim.e[a] += u.dim.e[a] * p;
    divide = false;
    expect_factor = false;
    i = j;
  }
  if (expect_factor) throw InputError("malformed unit '" + unit_in + "' in '" + std::string(text) + "'");
  return result;
}
}  // namespace

Dimension Dimension::operator*(const Dimension& o) const {
  Dimension d;
  for (int i = 0; i < 6; ++i) d.e[i] = e[i] + o.e[i];
  return d;
}
Dimension Dimension::operator/(const Dimension& o) const {
  Dimension d;
  for (int i = 0; i < 6; ++i) d.e[i] = e[i] - o.e[i];
  return d;
}
std::string Dimension::to_string() const {
  static const char* base[6] = {"m", "kg", "s", "A", "K", "rad"};
  std::string num, den;
  for (int i = 0; i < 6; ++i) {
    const int p = e[i];
    if (p == 0) continue;
    std::string& s = p > 0 ? num : den;
    if (!s.empty()) s += "*";
    s += base[i];
    if (std::abs(p) != 1) s += "^" + std::to_string(std::abs(p));
  }
  if (num.empty()) num = "1";
  return den.empty() ? num : num + "/" + den;
}

namespace dim {
const Dimension none = make(0, 0, 0), length = make(1, 0, 0), area = make(2, 0, 0),
                volume = make(3, 0, 0), mass = make(0, 1, 0), time = make(0, 0, 1),
                angle = make(0, 0, 0, 0, 0, 1), angular_velocity = make(0, 0, -1, 0, 0, 1),
                angular_acceleration = make(0, 0, -2, 0, 0, 1), velocity = make(1, 0, -1),
                acceleration = make(1, 0, -2), force = make(1, 1, -2), torque = make(2, 1, -2),
                pressure = make(-1, 1, -2), density = make(-3, 1, 0), power = make(2, 1, -3),
                energy = make(2, 1, -2), voltage = make(2, 1, -3, -1), current = make(0, 0, 0, 1),
                resistance = make(2, 1, -3, -2), inductance = make(2, 1, -2, -2),
                frequency = make(0, 0, -1), temperature = make(0, 0, 0, 0, 1),
                inertia = make(2, 1, 0), rotational_stiffness = make(2, 1, -2, 0, 0, -1),
                rotational_damping = make(2, 1, -1, 0, 0, -1),
                torque_constant = make(2, 1, -2, -1), back_emf_constant = make(2, 1, -2, -1, 0, -1),
                force_per_length = make(0, 1, -2);
}  // namespace dim

std::string describe(const Dimension& d) {
  static const Dimension speed_constant = dim::angular_velocity / dim::voltage;       // rpm/V
  static const Dimension thermal_resistance = dim::temperature / dim::power;         // K/W
  static const std::vector<std::pair<const Dimension*, const char*>> names = {
      {&dim::none, "dimensionless number"}, {&dim::length, "length"}, {&dim::area, "area"},
      {&dim::volume, "volume"}, {&dim::mass, "mass"}, {&dim::time, "time"}, {&dim::angle, "angle"},
      {&dim::angular_velocity, "angular velocity"}, {&dim::angular_acceleration, "angular acceleration"},
      {&dim::velocity, "velocity"}, {&dim::acceleration, "acceleration"}, {&dim::force, "force"},
      {&dim::torque, "torque"}, {&dim::pressure, "pressure or stress"}, {&dim::density, "density"},
      {&dim::power, "power"}, {&dim::voltage, "voltage"}, {&dim::current, "current"},
      {&dim::resistance, "resistance"}, {&dim::inductance, "inductance"}, {&dim::frequency, "frequency"},
      {&dim::temperature, "temperature"}, {&dim::inertia, "moment of inertia"},
      {&dim::rotational_stiffness, "rotational stiffness"}, {&dim::rotational_damping, "rotational damping"},
      {&dim::torque_constant, "torque constant"}, {&dim::back_emf_constant, "back-EMF constant"},
      {&dim::force_per_length, "force per length"}, {&speed_constant, "speed constant (KV)"},
      {&thermal_resistance, "thermal resistance"}};
  for (const auto& [dd, n] : names)
    if (*dd == d) return std::string(n) + " (" + d.to_string() + ")";
  return "quantity in " + d.to_string();
}

namespace {
Quantity parse_impl(std::string_view text_in, const Dimension* expected) {
  const std::string text = trim(text_in);
  if (text.empty()) throw InputError("empty value: expected a number with a unit");
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (end == begin) throw InputError("'" + text + "' is not a number with a unit");
  const std::string num_part(begin, static_cast<const char*>(end));
  if (num_part.find_first_of("xX") != std::string::npos)
    throw InputError("'" + text + "' is a hexadecimal number; write the value in decimal (0x10 is 16)");
  for (char c : num_part)
    if (std::isalpha(static_cast<unsigned char>(c)) && c != 'e' && c != 'E')
      throw InputError("'" + text + "' is not a finite number (nan and inf are not allowed)");
  if (!std::isfinite(v)) throw InputError("'" + text + "' is not a finite number");
  const std::string unit = trim(std::string_view(end));
  Quantity q;
  if (unit.empty()) {
    q.si = v;
    return q;
  }
  if (auto t = temperatures().find(unit); t != temperatures().end()) {
    q.si = t->second.scale * v + t->second.offset;
    q.dimension = dim::temperature;
    return q;
  }
  const UnitDef u = parse_unit(unit, text, expected);
  q.si = v * u.factor;
  q.dimension = u.dim;
  if (!std::isfinite(q.si)) throw InputError("'" + text + "' overflows in SI units");
  return q;
}
}  // namespace

Quantity parse(std::string_view text) { return parse_impl(text, nullptr); }

double parse_as(std::string_view text, const Dimension& expected) {
  const Quantity q = parse_impl(text, &expected);
  const std::string t = trim(text);
  if (q.dimension != expected) {
    const bool bare = t.find_first_not_of("0123456789.+-eE ") == std::string::npos;
    if (bare)
      throw InputError("'" + t + "' has no unit: expected a " + describe(expected) +
                       ", e.g. '" + t + " " + expected.to_string() + "'");
    throw InputError("'" + t + "' is a " + describe(q.dimension) + ", expected a " + describe(expected));
  }
  return q.si;
}

double factor(std::string_view unit) {
  const std::string u = trim(unit);
  if (u.empty()) return 1.0;
  if (temperatures().count(u) && u != "K")
    throw InputError("temperature unit '" + u + "' is affine: it has no conversion factor");
  if (u == "K") return 1.0;
  return parse_unit(u, u).factor;
}

double from_si(double si, std::string_view unit) { return si / factor(unit); }
double to_si(double value, std::string_view unit) { return value * factor(unit); }

std::string format(double value, std::string_view unit, int significant) {
  ensure_finite(value, "format", std::string("value in ") + std::string(unit));
  std::ostringstream o;
  o.precision(significant);
  o << value;
  if (!unit.empty()) o << ' ' << unit;
  return o.str();
}

}  // namespace blue::units
