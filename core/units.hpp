#pragma once
/// Quantities with units as engineers write them ("6 mm", "64.93 MPa", "29 rpm", "2 N*m",
/// "2 N m", "2 Nm", "90 %", "1.25 g/cm^3", "0.5 s", "9.81 m/s^2", "0.02 N*m*s/rad") parsed
/// into SI, and SI values formatted back into a display unit. Nothing past this parser sees
/// mm or rpm: every double in a public signature of the toolkit is SI.
///
/// Grammar: `<number> [<unit>]`, unit = factor { ('*' | '·' | ' ' | '/') factor },
/// factor = symbol [ '^' [-]int | '²' | '³' ]. '/' applies to the one factor after it
/// ("N*m*s/rad", "kg/m^3"). Angles are tracked as their own dimension (rad), so that a
/// torque [N·m] is never confused with a rotational stiffness [N·m/rad]; "rpm" is rev/min.
/// Temperatures ("20 degC", "293.15 K", "68 degF") are affine and allowed only alone.
#include <array>
#include <string>
#include <string_view>

namespace blue::units {

/// Exponents of the base dimensions: length, mass, time, current, temperature, angle.
struct Dimension {
  std::array<int, 6> e{0, 0, 0, 0, 0, 0};
  bool operator==(const Dimension& o) const { return e == o.e; }
  bool operator!=(const Dimension& o) const { return e != o.e; }
  Dimension operator*(const Dimension& o) const;
  Dimension operator/(const Dimension& o) const;
  /// SI spelling of the dimension, e.g. "m", "kg*m^2", "rad/s", "1" for dimensionless.
  std::string to_string() const;
};

/// Named dimensions used across the design file.
namespace dim {
extern const Dimension none, length, area, volume, mass, time, angle, angular_velocity,
    angular_acceleration, velocity, acceleration, force, torque, pressure, density, power,
    energy, voltage, current, resistance, inductance, frequency, temperature, inertia,
    rotational_stiffness, rotational_damping, torque_constant, back_emf_constant, force_per_length;
}  // namespace dim

/// A parsed value: SI magnitude and its dimension.
struct Quantity {
  double si = 0.0;
  Dimension dimension;
};

/// Parses "<number> <unit>" into SI. Throws InputError naming the text for: no number,
/// an unknown unit (with the nearest known unit as a hint), NaN or inf, a malformed
/// exponent, a temperature inside a compound unit.
Quantity parse(std::string_view text);

/// Parses and checks the dimension. `what` names the quantity in the message
/// ("expected a length (m), got a mass"). A bare number is accepted only for
/// dimensionless quantities; for anything else it is an error that asks for a unit.
/// An unknown unit's hint prefers units of `expected` ("15 mmm" for a length: 'mm'), then the
/// smallest edit distance (case-insensitive first), then the shorter unit.
double parse_as(std::string_view text, const Dimension& expected);

/// The SI value of one unit of `unit` (e.g. "mm" -> 1e-3, "rpm" -> 2*pi/60). Throws
/// InputError for unknown units or temperatures (affine).
double factor(std::string_view unit);

/// SI value -> value in `unit`: from_si(0.006, "mm") == 6.
double from_si(double si, std::string_view unit);
/// Value in `unit` -> SI: to_si(29, "rpm") == 3.0369...
double to_si(double value, std::string_view unit);

/// Formats a value given in `unit` with `significant` significant digits and the unit:
/// format(6.0, "mm") == "6 mm". Throws ComputationError for a non-finite value.
std::string format(double value, std::string_view unit, int significant = 4);

/// Human name of a dimension for messages: "length (m)", "torque (N*m)".
std::string describe(const Dimension& d);

}  // namespace blue::units
