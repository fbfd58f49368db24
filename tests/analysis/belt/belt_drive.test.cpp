#include <catch2/catch.hpp>

#include <cmath>

#include "analysis/belt/belt_drive.hpp"
#include "core/input_error.hpp"

using namespace blue;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
constexpr double kRpm = 2 * M_PI / 60;

// Paper, table "Angular velocity and torque", as printed: w_int, w_out, w_axle [rpm],
// t_int, t_out, t_axle [N m].
struct PaperRow {
  double w_in, w_out, w_axle, t_in, t_out, t_axle;
};
const PaperRow kPaper[] = {
    {29, 11.48, 21.75, 2.63, 6.66, 3.51},  {37, 14.57, 27.75, 2.06, 5.24, 2.75},
    {45, 17.72, 33.75, 1.69, 4.31, 2.26},  {51, 20.08, 38.25, 1.49, 3.80, 1.99},
    {67, 26.38, 50.25, 1.14, 2.89, 1.52},  {74, 29.14, 55.5, 1.03, 2.62, 1.37},
    {81, 31.89, 60.75, 0.94, 2.40, 1.26},  {98, 38.58, 73.5, 0.78, 1.98, 1.04},
    {107, 42.13, 80.25, 0.71, 1.81, 0.95}, {121, 47.64, 90.75, 0.63, 1.60, 0.84}};

// Printed decimals of the axle column: 55.5 and 73.5 are printed with one, the others with two.
int decimals(double printed) { return std::abs(printed * 10 - std::round(printed * 10)) < 1e-9 ? 1 : 2; }

std::vector<belt::PrintedRow> printed_rows() {
  std::vector<belt::PrintedRow> out;
  for (const auto& r : kPaper) {
    belt::PrintedRow p;
    p.input_rpm = {r.w_in, 0};
    p.output_rpm = {r.w_out, 2};
    p.axle_rpm = {r.w_axle, decimals(r.w_axle)};
    p.input_torque = {r.t_in, 2};
    p.output_torque = {r.t_out, 2};
    p.axle_torque = {r.t_axle, 2};
    out.push_back(p);
  }
  return out;
}
}  // namespace

TEST_CASE("belt_drive: tensions follow Te = 2 tau/d, T1,2 = (k +- 1/2) Te and the hub load is their vector sum",
          "[analysis][belt][closed-form]") {
  belt::DriveGeometry g;
  g.pitch_diameter_1 = 0.02;
  g.wrap_1 = M_PI;
  g.wrap_2 = M_PI / 2;
  const auto t = belt::belt_tensions(1.0, 10.0, g, 0.6);
  CHECK_THAT(t.effective, WithinRel(100.0, 1e-14));
  CHECK_THAT(t.tight, WithinRel(110.0, 1e-14));
  CHECK_THAT(t.slack, WithinRel(10.0, 1e-13));
  CHECK_THAT(t.shaft_load_driver, WithinRel(120.0, 1e-14));             // spans parallel
  CHECK_THAT(t.shaft_load_driven, WithinRel(std::hypot(110.0, 10.0), 1e-14));  // spans at 90 deg
  CHECK_THAT(t.belt_speed, WithinRel(0.1, 1e-14));
  CHECK_THROWS_WITH(belt::belt_tensions(1.0, 10.0, g, 0.4), Catch::Contains("installation_factor"));
  CHECK_THROWS_AS(belt::belt_tensions(-1.0, 10.0, g, 0.6), InputError);
}

TEST_CASE("belt_drive: the paper's table is reproduced row by row from 15/20 and 21/40 teeth at 8 W",
          "[analysis][belt][paper]") {
  // Physics from tooth counts only; the paper's numbers are the fixture above.
  std::vector<double> speeds;
  for (const auto& r : kPaper) speeds.push_back(r.w_in * kRpm);
  const belt::StageRatio s1{15, 20, 1.0}, s2{21, 40, 1.0};
  const auto rows = belt::speed_torque_table(speeds, 8.0, s1, s2);
  REQUIRE(rows.size() == 10);
  // Overall ratio (20/15)(40/21) = 160/63.
  CHECK_THAT(rows[0].input_speed / rows[0].output_speed, WithinRel(160.0 / 63.0, 1e-14));
  const auto audit = belt::audit_table(rows, printed_rows(), s1, s2);
  for (const auto& row : audit.rows) {
    for (const auto& cell : row.cells) {
      INFO(row.input_rpm << " rpm " << cell.column << ": computed " << cell.computed << ", printed " << cell.printed);
      const bool known_bad = row.input_rpm == 29 && (cell.column == "output_rpm" || cell.column == "output_torque_Nm");
      if (known_bad)
        CHECK(cell.verdict == "mismatch");
      else
        CHECK(cell.last_digit_units <= 1.0 + 1e-9);  // within one unit of the last printed digit
    }
  }
  // The 29 rpm row: 29 x 63/160 = 11.41875 rpm, the paper prints 11.48 (+0.53 %); its
  // 6.66 N m follows the misprinted speed (8 W / 11.48 rpm = 6.655 N m).
  CHECK_THAT(rows[0].output_speed / kRpm, WithinRel(11.41875, 1e-12));
  CHECK_THAT(rows[0].output_torque, WithinRel(8.0 / (11.41875 * kRpm), 1e-12));
}

TEST_CASE("belt_drive: the audit lists the paper rows that are not self-consistent (29 and 98 rpm)",
          "[analysis][belt][paper]") {
  std::vector<double> speeds;
  for (const auto& r : kPaper) speeds.push_back(r.w_in * kRpm);
  const belt::StageRatio s1{15, 20, 1.0}, s2{21, 40, 1.0};
  const auto audit = belt::audit_table(belt::speed_torque_table(speeds, 8.0, s1, s2), printed_rows(), s1, s2);
  // 29 rpm: omega_out 11.48 vs 11.41875; 98 rpm: 38.58 vs 98 x 63/160 = 38.5875 (rounds to 38.59).
  REQUIRE(audit.inconsistent_rows.size() == 2);
  CHECK(audit.inconsistent_rows[0] == 29);
  CHECK(audit.inconsistent_rows[1] == 98);
  CHECK_THAT(audit.rows[0].inconsistencies.at(0), Catch::Contains("omega_out printed 11.48"));
  // tau_in x omega_in runs from 7.955 W (107 rpm) to 8.005 W (98 rpm), and no single constant
  // power fits every printed torque to its printed precision.
  CHECK_THAT(audit.row_power_min, WithinRel(0.71 * 107 * kRpm, 1e-12));
  CHECK_THAT(audit.row_power_max, WithinRel(0.78 * 98 * kRpm, 1e-12));
  CHECK_FALSE(audit.single_power_fits);
}

TEST_CASE("belt_drive: per-stage efficiency scales the torques, not the speeds", "[analysis][belt][closed-form]") {
  const auto rows = belt::speed_torque_table({10.0}, 5.0, {10, 20, 0.9}, {10, 30, 0.8});
  CHECK_THAT(rows[0].axle_speed, WithinRel(5.0, 1e-15));
  CHECK_THAT(rows[0].output_speed, WithinRel(5.0 / 3.0, 1e-15));
  CHECK_THAT(rows[0].axle_torque, WithinRel(0.9 * 5.0 / 5.0, 1e-15));
  CHECK_THAT(rows[0].output_torque, WithinRel(0.72 * 5.0 / (5.0 / 3.0), 1e-15));
  CHECK_THROWS_AS(belt::speed_torque_table({10.0}, 0.0, {10, 20, 1}, {10, 20, 1}), InputError);
  CHECK_THROWS_AS(belt::speed_torque_table({-1.0}, 5.0, {10, 20, 1}, {10, 20, 1}), InputError);
  CHECK_THROWS_AS(belt::speed_torque_table({1.0}, 5.0, {10, 20, 1.2}, {10, 20, 1}), InputError);
}
