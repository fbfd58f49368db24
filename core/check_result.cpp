#include "core/check_result.hpp"

#include <cmath>
#include <limits>

#include "core/input_error.hpp"

namespace blue {

const char* to_string(Verdict v) {
  switch (v) {
    case Verdict::pass: return "pass";
    case Verdict::warn: return "warn";
    case Verdict::fail: return "fail";
    case Verdict::invalid: return "invalid";
  }
  return "fail";
}

Verdict worst(Verdict a, Verdict b) { return static_cast<int>(a) > static_cast<int>(b) ? a : b; }

bool is_failing(Verdict v) { return v == Verdict::fail || v == Verdict::invalid; }

void mark_invalid(Check& check, const std::string& reason) {
  check.verdict = Verdict::invalid;
  check.notes.insert(check.notes.begin(), "invalid: " + reason);
}

double utilisation(const Check& c) {
  const double inf = std::numeric_limits<double>::infinity();
  if (c.sense == Sense::at_most) {
    if (c.value <= 0.0) return 0.0;
    return c.limit > 0.0 ? c.value / c.limit : inf;
  }
  if (c.limit <= 0.0) return 0.0;
  return c.value > 0.0 ? c.limit / c.value : inf;
}

std::optional<double> Check::paper_difference() const {
  if (!paper_value) return std::nullopt;
  if (*paper_value == 0.0) return value == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  return (value - *paper_value) / std::abs(*paper_value);
}

bool Check::disagrees_with_paper() const {
  const auto d = paper_difference();
  return d && std::abs(*d) > paper_tolerance;
}

Check make_check(std::string id, std::string title, double value, double limit, std::string unit,
                 Sense sense, double warn_band) {
  Check c;
  c.id = std::move(id);
  c.title = std::move(title);
  ensure_finite(value, c.id, "value");
  ensure_finite(limit, c.id, "limit");
  c.value = value;
  c.limit = limit;
  c.unit = std::move(unit);
  c.sense = sense;
  const double inf = std::numeric_limits<double>::infinity();
  if (sense == Sense::at_most) {
    c.margin = value == 0.0 ? inf : limit / value - 1.0;
    if (value < 0.0) c.margin = inf;  // a demand of opposite sign never exceeds the limit
  } else {
    c.margin = limit == 0.0 ? inf : value / limit - 1.0;
  }
  c.verdict = c.margin < 0.0 ? Verdict::fail : (c.margin < warn_band ? Verdict::warn : Verdict::pass);
  return c;
}

Verdict overall_verdict(const std::vector<Check>& checks) {
  Verdict v = Verdict::pass;
  for (const auto& c : checks) v = worst(v, c.verdict);
  return v;
}

bool below_noise_floor(const Check& c) {
  return c.value != 0.0 && std::abs(c.value) < kNoiseFloor * std::abs(c.limit);
}

std::string check_subsystem(const std::string& id) {
  const auto dot = id.find('.');
  return dot == std::string::npos ? id : id.substr(0, dot);
}

}  // namespace blue
