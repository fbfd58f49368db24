// A shin optimization's result as a cache document: see simp_store.hpp.
#include "check/simp_store.hpp"

#include <cmath>
#include <limits>

namespace blue::check {
namespace {

nlohmann::json num(double v) { return std::isnan(v) ? nlohmann::json(nullptr) : nlohmann::json(v); }
double num(const nlohmann::json& j) { return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>(); }

}  // namespace

nlohmann::json simp_to_json(const topopt::SimpResult& r) {
  nlohmann::json j;
  j["layout"] = 1;
  j["problem"] = r.problem;
  j["grid"] = {{"nelx", r.grid.nelx}, {"nely", r.grid.nely}, {"nelz", r.grid.nelz}, {"h", num(r.grid.h)},
               {"mirror", {r.grid.mirror[0], r.grid.mirror[1], r.grid.mirror[2]}}};
  j["thickness"] = num(r.thickness);
  std::vector<double> x(r.xPhys.data(), r.xPhys.data() + r.xPhys.size());
  j["xPhys"] = x;
  std::vector<int> passive(r.passive.begin(), r.passive.end());
  j["passive"] = passive;
  j["compliance"] = num(r.compliance);
  j["iterations"] = r.iterations;
  j["converged"] = r.converged;
  j["volume_fraction"] = num(r.volume_fraction);
  j["solid_volume"] = num(r.solid_volume);
  j["seconds"] = num(r.seconds);
  j["seconds_per_iteration"] = num(r.seconds_per_iteration);
  j["setup_seconds"] = num(r.setup_seconds);
  j["solver"] = r.solver;
  j["linear_iterations"] = num(r.linear_iterations);
  j["memory_estimate_bytes"] = r.memory_estimate_bytes;
  j["stop_reason"] = r.stop_reason;
  nlohmann::json h = nlohmann::json::array();
  for (const topopt::IterationRecord& it : r.history)
    h.push_back({it.iteration, num(it.compliance), num(it.volume_fraction), num(it.change), num(it.beta),
                 num(it.seconds), it.linear_iterations});
  j["history"] = h;
  j["notes"] = r.notes;
  return j;
}

std::optional<topopt::SimpResult> simp_from_json(const nlohmann::json& j, const topopt::SimpOptions& options) {
  try {
    if (j.at("layout").get<int>() != 1) return std::nullopt;
    topopt::SimpResult r;
    r.problem = j.at("problem").get<std::string>();
    const nlohmann::json& g = j.at("grid");
    r.grid.nelx = g.at("nelx").get<int>();
    r.grid.nely = g.at("nely").get<int>();
    r.grid.nelz = g.at("nelz").get<int>();
    r.grid.h = num(g.at("h"));
    for (int a = 0; a < 3; ++a) r.grid.mirror[static_cast<std::size_t>(a)] = g.at("mirror").at(static_cast<std::size_t>(a)).get<bool>();
    r.thickness = num(j.at("thickness"));
    r.options = options;
    const auto x = j.at("xPhys").get<std::vector<double>>();
    if (static_cast<std::int64_t>(x.size()) != r.grid.element_count()) return std::nullopt;
    r.xPhys = Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
    for (int p : j.at("passive").get<std::vector<int>>()) r.passive.push_back(static_cast<signed char>(p));
    r.compliance = num(j.at("compliance"));
    r.iterations = j.at("iterations").get<int>();
    r.converged = j.at("converged").get<bool>();
    r.volume_fraction = num(j.at("volume_fraction"));
    r.solid_volume = num(j.at("solid_volume"));
    r.seconds = num(j.at("seconds"));
    r.seconds_per_iteration = num(j.at("seconds_per_iteration"));
    r.setup_seconds = num(j.at("setup_seconds"));
    r.solver = j.at("solver").get<std::string>();
    r.linear_iterations = num(j.at("linear_iterations"));
    r.memory_estimate_bytes = j.at("memory_estimate_bytes").get<std::uint64_t>();
    r.stop_reason = j.at("stop_reason").get<std::string>();
    for (const nlohmann::json& it : j.at("history")) {
      topopt::IterationRecord rec;
      rec.iteration = it.at(0).get<int>();
      rec.compliance = num(it.at(1));
      rec.volume_fraction = num(it.at(2));
      rec.change = num(it.at(3));
      rec.beta = num(it.at(4));
      rec.seconds = num(it.at(5));
      rec.linear_iterations = it.at(6).get<int>();
      r.history.push_back(rec);
    }
    r.notes = j.at("notes").get<std::vector<std::string>>();
    return r;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

}  // namespace blue::check
