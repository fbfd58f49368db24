// The assumption register: see assumptions.hpp.
#include "check/assumption_register.hpp"

#include <cmath>
#include <map>

namespace blue::check {

std::vector<const AssumptionInfluence*> assumptions_of(const AssumptionRegister& r, const std::string& check_id) {
  std::vector<std::pair<double, const AssumptionInfluence*>> found;
  for (const AssumptionInfluence& a : r.assumptions)
    for (const CheckResponse& c : a.affected)
      if (c.check == check_id) found.emplace_back(std::abs(c.elasticity), &a);
  std::stable_sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.first > y.first; });
  std::vector<const AssumptionInfluence*> out;
  for (const auto& f : found) out.push_back(f.second);
  return out;
}

nlohmann::json to_json(const AssumptionRegister& r) {
  using nlohmann::json;
  std::map<std::string, int> counts;
  json values = json::array();
  for (const design::ValueSource& v : r.values) {
    ++counts[design::to_string(v.kind)];
    values.push_back({{"path", v.path}, {"line", v.line}, {"value", v.value}, {"source", design::to_string(v.kind)},
                      {"comment", v.comment}, {"inherited", v.inherited}});
  }
  json as = json::array();
  for (const AssumptionInfluence& a : r.assumptions) {
    json affected = json::array();
    for (const CheckResponse& c : a.affected)
      affected.push_back({{"check", c.check},
                          {"utilisation", c.utilisation},
                          {"perturbed_utilisation", c.perturbed},
                          {"elasticity", c.elasticity},
                          {"verdict", to_string(c.verdict)},
                          {"perturbed_verdict", to_string(c.perturbed_verdict)}});
    json j = {{"path", a.source.path},        {"line", a.source.line},
              {"value", a.source.value},      {"reason", a.source.comment},
              {"influence", a.influence},     {"flips_verdict", a.flips_verdict},
              {"affected", affected}};
    if (a.error.empty()) {
      j["perturbed_value"] = a.perturbed_value;
      j["relative_change"] = a.relative_change;
    } else {
      j["error"] = a.error;
    }
    as.push_back(j);
  }
  return {{"step", r.step}, {"runs", r.runs}, {"seconds", r.seconds}, {"counts_by_source", counts},
          {"values", values}, {"assumptions", as}, {"notes", r.notes}};
}

}  // namespace blue::check
