// Differences of two results documents: see diff.hpp.
#include "reports/diff.hpp"

#include <algorithm>
#include <limits>

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <map>
#include <sstream>

#include "core/input_error.hpp"
#include "reports/svg_plot.hpp"
#include "reports/views.hpp"

namespace blue::reports {
namespace {

void flatten(const YAML::Node& n, const std::string& path, std::vector<std::pair<std::string, std::string>>& out) {
  switch (n.Type()) {
    case YAML::NodeType::Map:
      for (const auto& kv : n) {
        const std::string key = kv.first.as<std::string>();
        flatten(kv.second, path.empty() ? key : path + "." + key, out);
      }
      break;
    case YAML::NodeType::Sequence:
      for (std::size_t i = 0; i < n.size(); ++i) flatten(n[i], path + "[" + std::to_string(i) + "]", out);
      break;
    case YAML::NodeType::Scalar: out.emplace_back(path, n.Scalar()); break;
    case YAML::NodeType::Null: out.emplace_back(path, "null"); break;
    case YAML::NodeType::Undefined: break;
  }
}

std::optional<double> utilisation_of(const nlohmann::json& c) {
  if (!c.contains("utilisation") || !c["utilisation"].is_number()) return std::nullopt;
  return c["utilisation"].get<double>();
}

// The design text and checks of one document, or InputError naming it.
const nlohmann::json& field(const nlohmann::json& doc, const char* key, const std::string& name) {
  if (!doc.is_object() || !doc.contains(key))
    throw InputError(name + ": not a results document (no '" + key + "'; write one with blue check --json)");
  return doc[key];
}

std::string text_of(const nlohmann::json& doc, const std::string& name) {
  const nlohmann::json& d = field(doc, "design", name);
  if (!d.is_object() || !d.contains("text") || !d["text"].is_string())
    throw InputError(name + ": design.text is missing (results.json of an older blue; re-run blue check)");
  return d["text"].get<std::string>();
}

std::string opt(const std::optional<std::string>& s) { return s ? *s : "(absent)"; }

std::string opt_u(const std::optional<double>& u, const std::optional<std::string>& verdict) {
  if (!verdict) return "(absent)";
  if (!u) return ">10x";
  return *u > 10 ? ">10x" : format_number(*u, 3) + "x";
}

}  // namespace

std::vector<std::pair<std::string, std::string>> flatten_yaml(const std::string& text, const std::string& what) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(what + ": not YAML: " + e.what());
  }
  std::vector<std::pair<std::string, std::string>> out;
  flatten(root, "", out);
  return out;
}

ResultsDiff diff_results(const nlohmann::json& a, const nlohmann::json& b, const std::string& name_a,
                         const std::string& name_b) {
  ResultsDiff d;
  d.verdict_a = field(a, "verdict", name_a).get<std::string>();
  d.verdict_b = field(b, "verdict", name_b).get<std::string>();
  // Inputs: every scalar by path.
  const auto fa = flatten_yaml(text_of(a, name_a), name_a + " design.text");
  const auto fb = flatten_yaml(text_of(b, name_b), name_b + " design.text");
  std::map<std::string, std::string> mb(fb.begin(), fb.end());
  std::map<std::string, std::string> ma(fa.begin(), fa.end());
  for (const auto& [p, v] : fa) {
    const auto it = mb.find(p);
    if (it == mb.end()) d.inputs.push_back({p, v, std::nullopt});
    else if (it->second != v) d.inputs.push_back({p, v, it->second});
  }
  for (const auto& [p, v] : fb)
    if (!ma.count(p)) d.inputs.push_back({p, std::nullopt, v});
  // Checks: verdict or utilisation changed, added, removed.
  const nlohmann::json& ca = field(a, "checks", name_a);
  const nlohmann::json& cb = field(b, "checks", name_b);
  std::map<std::string, const nlohmann::json*> ib;
  for (const auto& c : cb) ib[c.at("id").get<std::string>()] = &c;
  std::map<std::string, bool> in_a;
  for (const auto& c : ca) {
    const std::string id = c.at("id").get<std::string>();
    in_a[id] = true;
    CheckChange ch{id, c.at("verdict").get<std::string>(), std::nullopt, utilisation_of(c), std::nullopt};
    const auto it = ib.find(id);
    if (it != ib.end()) {
      ch.verdict_b = it->second->at("verdict").get<std::string>();
      ch.utilisation_b = utilisation_of(*it->second);
      const bool same_u = ch.utilisation_a.has_value() == ch.utilisation_b.has_value() &&
                          (!ch.utilisation_a || std::abs(*ch.utilisation_a - *ch.utilisation_b) <=
                                                    kUtilisationTolerance * std::max(1e-300, std::abs(*ch.utilisation_a)));
      if (*ch.verdict_a == *ch.verdict_b && same_u) continue;
    }
    d.checks.push_back(ch);
  }
  for (const auto& c : cb) {
    const std::string id = c.at("id").get<std::string>();
    if (!in_a.count(id)) d.checks.push_back({id, std::nullopt, c.at("verdict").get<std::string>(), std::nullopt, utilisation_of(c)});
  }
  return d;
}

std::string diff_text(const ResultsDiff& d, const std::string& name_a, const std::string& name_b) {
  std::ostringstream o;
  o << "blue diff: A = " << name_a << ", B = " << name_b << "\n\n";
  o << "inputs changed: " << d.inputs.size() << "\n";
  for (const InputChange& c : d.inputs) o << "  " << c.path << ": " << opt(c.a) << " -> " << opt(c.b) << "\n";
  o << "\nchecks changed (verdict or utilisation): " << d.checks.size() << "\n";
  for (const CheckChange& c : d.checks)
    o << "  " << c.id << ": " << opt(c.verdict_a) << " " << opt_u(c.utilisation_a, c.verdict_a) << " -> "
      << opt(c.verdict_b) << " " << opt_u(c.utilisation_b, c.verdict_b) << "\n";
  o << "\nverdict: " << d.verdict_a << " -> " << d.verdict_b << "\n";
  return o.str();
}

std::string diff_html(const ResultsDiff& d, const std::string& name_a, const std::string& name_b) {
  const auto e = [](const std::string& t) { return svg::escape_xml(t); };
  const auto oe = [&](const std::optional<std::string>& v) { return v ? e(*v) : std::string("<i>absent</i>"); };
  const auto ou = [](const std::optional<double>& u) {
    if (!u) return std::string("");
    return *u > 10 ? std::string("&gt;10x") : format_number(*u, 3) + "x";
  };
  // Verdict changes first, then by the relative change of utilisation.
  std::vector<const CheckChange*> order;
  for (const CheckChange& c : d.checks) order.push_back(&c);
  const auto rel = [](const CheckChange* c) {
    if (!c->utilisation_a || !c->utilisation_b) return std::numeric_limits<double>::infinity();
    return std::abs(*c->utilisation_b - *c->utilisation_a) / std::max(1e-300, std::abs(*c->utilisation_a));
  };
  std::stable_sort(order.begin(), order.end(), [&](const CheckChange* x, const CheckChange* y) {
    const bool fx = x->verdict_a != x->verdict_b, fy = y->verdict_a != y->verdict_b;
    if (fx != fy) return fx;
    return rel(x) > rel(y);
  });
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>blue diff: " << e(name_a)
    << " vs " << e(name_b) << "</title>\n<style>\nbody { font-family: sans-serif; max-width: 1100px; margin: 24px auto; "
       "padding: 0 16px; color: #1f2328; }\ntable { border-collapse: collapse; margin: 8px 0 20px; } th, td { border: 1px "
       "solid #d0d7de; padding: 4px 8px; text-align: left; } td.num { text-align: right; }\n.fail, .invalid { color: "
       "#cf222e; font-weight: bold; } .pass { color: #1a7f37; } .warn { color: #9a6700; }\n"
       "@media print { body { max-width: none; font-size: 9pt; } thead { display: table-header-group; } tr { "
       "break-inside: avoid; } }\n</style>\n</head>\n<body>\n<h1>Design changes: A &rarr; B</h1>\n<p>A = <code>"
    << e(name_a) << "</code>, B = <code>" << e(name_b) << "</code>. Verdict <span class=\"" << e(d.verdict_a) << "\">"
    << e(d.verdict_a) << "</span> &rarr; <span class=\"" << e(d.verdict_b) << "\">" << e(d.verdict_b) << "</span>; "
    << d.inputs.size() << " inputs and " << d.checks.size() << " checks changed.</p>\n";
  o << "<h2>Inputs that changed</h2>\n";
  if (d.inputs.empty()) o << "<p>None: the design files hold the same values.</p>\n";
  else {
    o << "<table><thead><tr><th>Design path</th><th>A</th><th>B</th></tr></thead>\n";
    for (const InputChange& c : d.inputs)
      o << "<tr><td><code>" << e(c.path) << "</code></td><td>" << oe(c.a) << "</td><td>" << oe(c.b) << "</td></tr>\n";
    o << "</table>\n";
  }
  o << "<h2>Checks whose verdict or utilisation changed</h2>\n";
  if (d.checks.empty()) o << "<p>None.</p>\n";
  else {
    o << "<p>Utilisation = value / limit (limit / value for at-least checks); above 1 fails. Verdict changes first.</p>\n"
         "<table><thead><tr><th>Check</th><th>Verdict A</th><th>Verdict B</th><th>Utilisation A</th><th>Utilisation "
         "B</th></tr></thead>\n";
    for (const CheckChange* c : order)
      o << "<tr><td><code>" << e(c->id) << "</code></td><td class=\"" << (c->verdict_a ? e(*c->verdict_a) : "") << "\">"
        << oe(c->verdict_a) << "</td><td class=\"" << (c->verdict_b ? e(*c->verdict_b) : "") << "\">" << oe(c->verdict_b)
        << "</td><td class=\"num\">" << ou(c->utilisation_a) << "</td><td class=\"num\">" << ou(c->utilisation_b)
        << "</td></tr>\n";
    o << "</table>\n";
  }
  o << "</body>\n</html>\n";
  return o.str();
}

nlohmann::json to_json(const ResultsDiff& d, const std::string& name_a, const std::string& name_b) {
  using nlohmann::json;
  auto s = [](const std::optional<std::string>& v) { return v ? json(*v) : json(nullptr); };
  auto u = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  json inputs = json::array();
  for (const InputChange& c : d.inputs) inputs.push_back({{"path", c.path}, {"a", s(c.a)}, {"b", s(c.b)}});
  json checks = json::array();
  for (const CheckChange& c : d.checks)
    checks.push_back({{"id", c.id},
                      {"verdict_a", s(c.verdict_a)},
                      {"verdict_b", s(c.verdict_b)},
                      {"utilisation_a", u(c.utilisation_a)},
                      {"utilisation_b", u(c.utilisation_b)}});
  return {{"a", name_a}, {"b", name_b}, {"verdict", {{"a", d.verdict_a}, {"b", d.verdict_b}}},
          {"inputs", inputs}, {"checks", checks}};
}

}  // namespace blue::reports
