#include "analysis/dynamics/actuator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "core/input_error.hpp"

namespace blue::dynamics {

namespace {

constexpr double kRpm = 2.0 * M_PI / 60.0;    // rad/s per rpm
constexpr double kKgMm = 9.80665e-3;          // N·m per kg·mm

// Pololu "37D Metal Gearmotors" datasheet, rev 1.2, "Performance summary": per gear ratio the
// no-load speed [rpm] and the stall torque [kg·mm] (stall values are the datasheet's
// extrapolation). 12 V versions: no-load current 0.2 A and stall current 5.5 A for every
// ratio. 24 V versions: no-load current 0.1 A for every ratio; the datasheet's introduction
// says they offer "approximately the same speed and torque at 24 V as their 12 V counterparts
// do at 12 V, with approximately half the current draw".
struct Pololu37d {
  const char* key;
  double ratio;
  const char* ratio_text;
  double rpm;         // no-load speed at the rated voltage [rpm]
  double stall_kgmm;  // stall torque (extrapolated) [kg·mm]
  const char* items;  // Pololu item numbers (without / with encoder)
};

GearMotorRating pololu_37d(const Pololu37d& p, double volts) {
  const bool v24 = volts > 18.0;
  GearMotorRating r;
  r.name = p.key;
  r.description = std::string("Pololu 37D ") + p.ratio_text + " metal gearmotor, " + (v24 ? "24" : "12") +
                  " V, 64 CPR encoder (items " + p.items + ")";
  r.source = std::string("Pololu, \"37D Metal Gearmotors\" datasheet rev 1.2, performance summary at ") +
             (v24 ? "24 V (no-load speed and current; stall torque, extrapolated)"
                  : "12 V (no-load speed and current; stall torque and current, extrapolated)") +
             "; continuous current = 25 % of stall current, Pololu's general recommendation for brushed DC "
             "gearmotors";
  r.rated_voltage = volts;
  r.gear_ratio = p.ratio;
  r.no_load_speed = p.rpm * kRpm;
  r.no_load_current = v24 ? 0.1 : 0.2;
  r.stall_torque = p.stall_kgmm * kKgMm;
  r.stall_current = v24 ? 3.0 : 5.5;
  r.continuous_current = 0.25 * r.stall_current;
  r.rotor_inertia = 3.0e-6;
  r.inductance = v24 ? 2.0e-3 : 0.5e-3;
  r.assumptions = {
      "rotor inertia 3e-6 kg*m^2: not published by Pololu; between maxon RE 25 (1.1e-6) and "
      "RE 35 (6.5e-6) catalogue rotor inertias for motors of this size",
      std::string(v24 ? "inductance 2 mH: not published; electrical time constant L/R = 0.25 ms"
                      : "inductance 0.5 mH: not published; electrical time constant L/R = 0.23 ms") +
          ", far below the 1 ms control period",
      std::string(v24 ? "continuous current 0.75 A = 25 % of the 3 A stall current"
                      : "continuous current 1.375 A = 25 % of the 5.5 A stall current") +
          " (a rule of thumb, not a thermal rating)"};
  if (v24)
    r.assumptions.push_back(
        "stall current 3 A: the datasheet's summary table as quoted here does not give it; taken as about "
        "half the 12 V version's 5.5 A (the datasheet: ~half the current draw), which with the printed no-load "
        "speed and stall torque gives gearbox efficiencies within 2-6 % of the 12 V versions'");
  return r;
}

// 12 V: every ratio of the datasheet's summary table. 24 V: the ratios whose stall torque the
// summary table as quoted here prints (6.25:1 to 30:1).
constexpr Pololu37d k37d12[] = {
    {"pololu_37d_12v_6", 6.25, "6.3:1", 1600, 30, "#4747, #4757"},
    {"pololu_37d_12v_10", 10.0, "10:1", 1000, 49, "#4748, #4758"},
    {"pololu_37d_12v_19", 18.75, "19:1", 530, 85, "#4741, #4751"},
    {"pololu_37d_12v_30", 30.0, "30:1", 330, 140, "#4742, #4752"},
    {"pololu_37d_12v_50", 50.0, "50:1", 200, 210, "#4743, #4753"},
    {"pololu_37d_12v_70", 70.0, "70:1", 150, 270, "#4744, #4754"},
    {"pololu_37d_12v_100", 102.08, "100:1", 100, 340, "#4745, #4755"},
    {"pololu_37d_12v_131", 131.25, "131.25:1", 76, 450, "#4746, #4756"},
    {"pololu_37d_12v_150", 150.0, "150:1", 67, 490, "#2828, #2829"},
};
constexpr Pololu37d k37d24[] = {
    {"pololu_37d_24v_6", 6.25, "6.3:1", 1600, 35, "#4688, #4698"},
    {"pololu_37d_24v_10", 10.0, "10:1", 1000, 55, "#4689, #4699"},
    {"pololu_37d_24v_19", 18.75, "19:1", 530, 95, "#4681, #4691"},
    {"pololu_37d_24v_30", 30.0, "30:1", 330, 150, "#4682, #4692"},
};

}  // namespace

const std::vector<GearMotorRating>& motor_catalogue() {
  static const std::vector<GearMotorRating> cat = [] {
    std::vector<GearMotorRating> c;
    for (const Pololu37d& p : k37d12) c.push_back(pololu_37d(p, 12.0));
    for (const Pololu37d& p : k37d24) c.push_back(pololu_37d(p, 24.0));
    return c;
  }();
  return cat;
}

const GearMotorRating& find_motor(const std::string& name, const std::string& where) {
  const auto& cat = motor_catalogue();
  for (const auto& m : cat)
    if (m.name == name) return m;
  // Known names, nearest (longest common prefix) first.
  std::vector<std::pair<int, std::string>> known;
  for (const auto& m : cat) {
    int k = 0;
    while (k < static_cast<int>(std::min(name.size(), m.name.size())) && name[k] == m.name[k]) ++k;
    known.emplace_back(-k, m.name);
  }
  std::sort(known.begin(), known.end());
  std::ostringstream s;
  s << where << ": unknown motor '" << name << "'; known motors:";
  for (const auto& k : known) s << ' ' << k.second;
  s << " (or give the datasheet numbers with model: custom)";
  throw InputError(s.str());
}

DcMotor derive_motor(const GearMotorRating& r) {
  const std::string f = "motor '" + r.name + "'.";
  require(std::isfinite(r.rated_voltage) && r.rated_voltage > 0, f + "rated_voltage", r.rated_voltage, "V", "must be > 0");
  require(std::isfinite(r.gear_ratio) && r.gear_ratio >= 1, f + "gear_ratio", r.gear_ratio, "", "must be >= 1");
  require(std::isfinite(r.no_load_speed) && r.no_load_speed > 0, f + "no_load_speed", r.no_load_speed, "rad/s", "must be > 0");
  require(std::isfinite(r.stall_torque) && r.stall_torque > 0, f + "stall_torque", r.stall_torque, "N*m", "must be > 0");
  require(std::isfinite(r.stall_current) && r.stall_current > 0, f + "stall_current", r.stall_current, "A", "must be > 0");
  require(std::isfinite(r.no_load_current) && r.no_load_current >= 0 && r.no_load_current < r.stall_current,
          f + "no_load_current", r.no_load_current, "A", "must be >= 0 and below the stall current");
  require(std::isfinite(r.continuous_current) && r.continuous_current > 0, f + "continuous_current",
          r.continuous_current, "A", "must be > 0");
  require(std::isfinite(r.rotor_inertia) && r.rotor_inertia >= 0, f + "rotor_inertia", r.rotor_inertia, "kg*m^2", "must be >= 0");
  require(std::isfinite(r.inductance) && r.inductance >= 0, f + "inductance", r.inductance, "H", "must be >= 0");
  DcMotor m;
  m.name = r.name;
  m.resistance = r.rated_voltage / r.stall_current;                                           // R = V / I_stall
  m.torque_constant = (r.rated_voltage - m.resistance * r.no_load_current) / (r.gear_ratio * r.no_load_speed);
  m.gear_efficiency = r.stall_torque / (r.gear_ratio * m.torque_constant * (r.stall_current - r.no_load_current));
  require(m.gear_efficiency <= 1.0, f + "stall_torque", r.stall_torque, "N*m",
          "inconsistent with the no-load speed and currents: the derived gearbox efficiency "
          "tau_stall / (N kphi (I_stall - I_nl)) exceeds 1");
  m.inductance = r.inductance;
  m.rotor_inertia = r.rotor_inertia;
  m.gear_ratio = r.gear_ratio;
  m.no_load_current = r.no_load_current;
  m.continuous_current = r.continuous_current;
  m.stall_current = r.stall_current;
  m.rated_voltage = r.rated_voltage;
  return m;
}

Driver l298n_driver(double supply_voltage) {
  Driver d;
  d.name = "L298N";
  d.source =
      "STMicroelectronics L298 \"Dual full-bridge driver\" datasheet (Jan 2000): absolute maximum "
      "ratings (peak output current per channel 3 A non-repetitive 100 us, 2.5 A repetitive "
      "80 % on / 20 % off, 2 A DC) and typical VCEsat(H) + VCEsat(L) = 1.35 + 1.2 V at 1 A, "
      "2.0 + 1.7 V at 2 A";
  d.supply_voltage = supply_voltage;
  d.continuous_current = 2.0;
  d.peak_current = 2.5;
  d.drop_offset = 1.4;       // V: line through (1 A, 2.55 V) and (2 A, 3.7 V)
  d.drop_resistance = 1.15;  // Ω
  d.current_limit = 2.0;
  return d;
}

void validate(const Actuator& a, const std::string& joint) {
  const std::string f = "actuator " + joint + ".";
  require(std::isfinite(a.belt_reduction) && a.belt_reduction > 0, f + "belt_reduction", a.belt_reduction, "", "must be > 0");
  require(std::isfinite(a.belt_efficiency) && a.belt_efficiency > 0 && a.belt_efficiency <= 1,
          f + "belt_efficiency", a.belt_efficiency, "", "must be in (0, 1]");
  require(std::isfinite(a.series_stiffness) && a.series_stiffness >= 0, f + "series_stiffness",
          a.series_stiffness, "N*m/rad", "must be >= 0 (0 = rigid)");
  require(std::isfinite(a.series_damping) && a.series_damping >= 0, f + "series_damping", a.series_damping,
          "N*m*s/rad", "must be >= 0");
  const Driver& d = a.driver;
  require(std::isfinite(d.supply_voltage) && d.supply_voltage > d.drop_offset, f + "driver.supply_voltage",
          d.supply_voltage, "V", "must exceed the driver's zero-current drop");
  require(std::isfinite(d.continuous_current) && d.continuous_current > 0, f + "driver.continuous_current",
          d.continuous_current, "A", "must be > 0");
  require(std::isfinite(d.peak_current) && d.peak_current > 0, f + "driver.peak_current", d.peak_current, "A", "must be > 0");
  require(std::isfinite(d.current_limit) && d.current_limit > 0, f + "driver.current_limit", d.current_limit, "A", "must be > 0");
  require(std::isfinite(d.drop_offset) && d.drop_offset >= 0, f + "driver.drop_offset", d.drop_offset, "V", "must be >= 0");
  require(std::isfinite(d.drop_resistance) && d.drop_resistance >= 0, f + "driver.drop_resistance",
          d.drop_resistance, "ohm", "must be >= 0");
  require(std::isfinite(a.motor.torque_constant) && a.motor.torque_constant > 0, f + "motor.torque_constant",
          a.motor.torque_constant, "N*m/A", "must be > 0");
  require(std::isfinite(a.motor.resistance) && a.motor.resistance > 0, f + "motor.resistance",
          a.motor.resistance, "ohm", "must be > 0");
}

double current_for_torque(const Actuator& a, double joint_torque) { return joint_torque / a.torque_per_amp(); }

double full_on_current(const Actuator& a, double joint_speed, int sign) {
  const double emf = a.motor.torque_constant * a.reduction() * joint_speed;
  const double v = (sign >= 0 ? 1.0 : -1.0) * (a.driver.supply_voltage - a.driver.drop_offset);
  const double i = (v - emf) / (a.motor.resistance + a.driver.drop_resistance);
  return std::clamp(i, -a.driver.current_limit, a.driver.current_limit);
}

double envelope_torque(const Actuator& a, double joint_speed, int sign) {
  return a.torque_per_amp() * full_on_current(a, joint_speed, sign);
}

double no_load_joint_speed(const Actuator& a) {
  return (a.driver.supply_voltage - a.driver.drop_offset) / (a.motor.torque_constant * a.reduction());
}

double stall_joint_torque(const Actuator& a) { return envelope_torque(a, 0.0, +1); }

double envelope_ratio(const Actuator& a, double joint_speed, double joint_torque) {
  if (joint_torque == 0.0) return 0.0;
  const int sign = joint_torque > 0 ? 1 : -1;
  const double avail = envelope_torque(a, joint_speed, sign);
  if (avail * sign <= 0) return std::numeric_limits<double>::infinity();
  return joint_torque / avail;
}

}  // namespace blue::dynamics
