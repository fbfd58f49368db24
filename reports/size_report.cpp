// `blue size` output: see size_report.hpp.
#include "reports/size_report.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "reports/render.hpp"
#include "reports/svg_plot.hpp"
#include "reports/views.hpp"

namespace blue::sizing {
namespace {

nlohmann::json num(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::string pct(double margin) {
  if (!std::isfinite(margin)) return margin > 0 ? "unloaded" : "n/a";
  return (margin >= 0 ? "+" : "") + reports::format_number(100 * margin, 3) + " %";
}

// How far a failing check's best candidate is from its limit: with margin = n / n_req - 1 in
// both senses, the capacity/demand ratio must grow by 1 / (1 + margin).
std::string short_by(double margin) {
  if (!std::isfinite(margin) || margin >= 0 || margin <= -1) return "";
  return ", short by a factor " + reports::format_number(1.0 / (1.0 + margin), 3);
}

// For a check no candidate moves: that the space cannot change it, and what it rests on.
std::string unmoved_text(const CheckBest& b) {
  std::string t = !b.ever_valid ? "invalid in all " + std::to_string(b.seen) +
                                      " candidates (an input outside the method's validity): no variable in this "
                                      "space makes it valid; that needs "
                                : "no variable in this space moves it (the same margin in all " +
                                      std::to_string(b.seen) + " candidates): it changes only with ";
  if (b.stated_inputs.empty()) return t + "a computed input outside the space (its card's equation and earlier stages)";
  for (std::size_t i = 0; i < b.stated_inputs.size(); ++i) t += (i ? ", " : "") + b.stated_inputs[i];
  return t + ", or a computed input outside the space";
}

std::string kg(double m) { return std::isfinite(m) ? reports::format_quantity(m, "kg", 4) : "n/a"; }

nlohmann::json values_json(const SearchResult& r, const Candidate& c) {
  nlohmann::json v = nlohmann::json::object();
  for (std::size_t i = 0; i < r.space.variables.size() && i < c.choice.size(); ++i)
    v[r.space.variables[i].name] = r.space.variables[i].value_text(c.choice[i]);
  return v;
}

nlohmann::json candidate_json(const SearchResult& r, const Candidate& c) {
  nlohmann::json j = {{"values", values_json(r, c)},
                      {"mass_kg", num(c.mass)},
                      {"min_margin", num(c.min_margin)},
                      {"min_margin_check", c.min_margin_check},
                      {"failing", c.failing},
                      {"passes", c.passes() && c.error.empty()}};
  if (!c.error.empty()) j["error"] = c.error;
  return j;
}

const Confirmation* best_of(const SearchResult& r) { return r.best ? &r.confirmations[*r.best] : nullptr; }

std::string objective_text(const SearchResult& r) {
  return r.objective == Objective::mass ? "total mass (ties: larger smallest margin)" : "smallest margin, maximised";
}

// Candidates of the enumeration: the product over its variables (the per-joint groups that
// --per-joint appends are searched by descent, not enumerated).
unsigned long long enumerated_size(const SearchResult& r) {
  const std::size_t k = r.enumerated_variables ? r.enumerated_variables : r.space.variables.size();
  unsigned long long n = 1;
  for (std::size_t i = 0; i < k && i < r.space.variables.size(); ++i)
    n *= r.space.variables[i].values.size();
  return n;
}

// The numbers of the run, one line each.
std::vector<std::string> run_lines(const SearchResult& r) {
  const unsigned long long enumerated = r.screened - r.per_joint_runs;
  const double rate = r.screening_seconds > 0 ? enumerated / r.screening_seconds : 0;
  std::vector<std::string> lines = {
          "objective: " + objective_text(r),
          "space: " + std::to_string(enumerated_size(r)) + " candidates over " + std::to_string(r.enumerated_variables) +
              " variables",
          "screened: " + std::to_string(enumerated) + " candidates (" + std::to_string(r.outer_runs) +
              " pipeline runs, " + std::to_string(r.passing) + " pass, " + std::to_string(r.errors) + " errors) in " +
              reports::format_number(r.screening_seconds, 3) + " s (" + reports::format_number(rate, 3) +
              " candidates/s)",
          "checked in full: " + std::to_string(r.confirmations.size()) + " candidates in " +
              reports::format_number(r.confirm_seconds, 3) + " s (baseline full check " +
              reports::format_number(r.baseline_seconds, 3) + " s)"};
  if (r.per_joint_runs > 0)
    lines.insert(lines.begin() + 3, "per-joint motors: " + std::to_string(r.space.variables.size() - r.enumerated_variables) +
                                        " joint groups by coordinate descent, " + std::to_string(r.per_joint_runs) +
                                        " pipeline runs in " + reports::format_number(r.per_joint_seconds, 3) + " s");
  return lines;
}

}  // namespace

std::vector<const CheckBest*> unsatisfied_checks(const SearchResult& r) {
  std::vector<const CheckBest*> out;
  if (r.screened == r.errors) return out;
  for (const CheckBest& b : r.checks)
    if (!b.ever_passed) out.push_back(&b);
  return out;
}

nlohmann::json to_json(const SearchResult& r, const std::string& sized_path) {
  nlohmann::json j;
  j["objective"] = r.objective == Objective::mass ? "mass" : "margin";
  nlohmann::json vars = nlohmann::json::array();
  for (const Variable& v : r.space.variables) {
    nlohmann::json vals = nlohmann::json::array();
    for (std::size_t k = 0; k < v.values.size(); ++k) vals.push_back(v.value_text(k));
    vars.push_back({{"name", v.name},
                    {"paths", v.paths},
                    {"values", vals},
                    {"reach", v.reach == Reach::dynamics ? "dynamics" : "transmission"},
                    {"why", v.why}});
  }
  j["space"] = {{"candidates", enumerated_size(r)}, {"variables", vars}};
  j["screened"] = r.screened;
  j["passing"] = r.passing;
  j["errors"] = r.errors;
  j["outer_runs"] = r.outer_runs;
  j["per_joint_runs"] = r.per_joint_runs;
  j["per_joint_seconds"] = r.per_joint_seconds;
  j["seconds"] = {{"baseline", r.baseline_seconds}, {"screening", r.screening_seconds}, {"confirmation", r.confirm_seconds}};
  j["candidates_per_second"] = r.screening_seconds > 0 ? r.screened / r.screening_seconds : 0.0;
  j["baseline"] = {{"verdict", to_string(r.baseline.verdict())},
                   {"mass_kg", num(r.baseline_summary.mass)},
                   {"failing", r.baseline_summary.failing},
                   {"min_margin", num(r.baseline_summary.min_margin)}};
  j["top"] = nlohmann::json::array();
  for (const Candidate& c : r.top) j["top"].push_back(candidate_json(r, c));
  j["misses"] = nlohmann::json::array();
  for (const Candidate& c : r.misses) j["misses"].push_back(candidate_json(r, c));
  j["pareto"] = nlohmann::json::array();
  for (const Candidate& c : r.pareto) j["pareto"].push_back(candidate_json(r, c));
  j["unsatisfied"] = nlohmann::json::array();
  for (const CheckBest* b : unsatisfied_checks(r)) {
    Candidate c;
    c.choice = b->best_choice;
    j["unsatisfied"].push_back({{"id", b->id},
                                {"title", b->title},
                                {"best_margin", num(b->best_margin)},
                                {"best_verdict", to_string(b->best_verdict)},
                                {"best_value", num(b->best_value)},
                                {"limit", num(b->limit)},
                                {"unit", b->unit},
                                {"best_candidate", c.choice.empty() ? nlohmann::json(nullptr) : values_json(r, c)},
                                {"action", b->action},
                                {"moved_by_space", b->moved()},
                                {"valid_in_space", b->ever_valid},
                                {"stated_inputs", b->stated_inputs}});
  }
  j["confirmations"] = nlohmann::json::array();
  for (const Confirmation& cf : r.confirmations) {
    nlohmann::json b = nlohmann::json::array();
    for (const auto& [id, m] : cf.binding) b.push_back({{"id", id}, {"margin", num(m)}});
    j["confirmations"].push_back({{"candidate", candidate_json(r, cf.full)},
                                  {"passed", cf.full.error.empty() && cf.full.passes()},
                                  {"failing_checks", cf.failing_checks},
                                  {"binding", b},
                                  {"seconds", cf.seconds}});
  }
  const Confirmation* best = best_of(r);
  j["best"] = best ? candidate_json(r, best->full) : nlohmann::json(nullptr);
  j["sized_design"] = sized_path.empty() ? nlohmann::json(nullptr) : nlohmann::json(sized_path);
  j["error_samples"] = nlohmann::json::array();
  for (const auto& [cand, why] : r.error_samples) j["error_samples"].push_back({{"candidate", cand}, {"error", why}});
  j["notes"] = r.notes;
  return j;
}

std::string summary_text(const SearchResult& r, const std::string& sized_path) {
  std::ostringstream o;
  o << "blue size: " << r.baseline.provenance.design_name << " (" << r.baseline.provenance.design_file << ")\n";
  for (const std::string& l : run_lines(r)) o << "  " << l << "\n";
  o << "  design as given: " << to_string(r.baseline.verdict()) << ", " << r.baseline_summary.failing
    << " failing checks, mass " << kg(r.baseline_summary.mass) << "\n\n";
  if (!r.top.empty()) {
    o << "best " << r.top.size() << " screened candidates that pass (objective order):\n";
    for (std::size_t k = 0; k < r.top.size(); ++k)
      o << "  " << k + 1 << ". mass " << kg(r.top[k].mass) << ", smallest margin " << pct(r.top[k].min_margin) << " ("
        << r.top[k].min_margin_check << "): " << r.describe(r.top[k]) << "\n";
  }
  if (const Confirmation* opt = best_of(r)) {
    o << "\noptimum (confirmed by the full check): " << r.describe(opt->full) << "\n  mass " << kg(opt->full.mass)
      << ", smallest margin " << pct(opt->full.min_margin) << "\n  binding checks (margin below "
      << "10 %):";
    if (opt->binding.empty()) o << " none";
    for (const auto& [id, m] : opt->binding) o << "\n    " << id << " " << pct(m);
    o << "\n";
    if (!sized_path.empty()) o << "wrote " << sized_path << " (blue check " << sized_path << " passes)\n";
  } else {
    o << "\nno candidate passes every check.\n";
    const auto un = unsatisfied_checks(r);
    if (!un.empty()) {
      o << "checks no candidate satisfies (best margin, value vs limit, by which candidate):\n";
      for (const CheckBest* b : un) {
        Candidate c;
        c.choice = b->best_choice;
        o << "  " << b->id << ": best "
          << (b->best_verdict == Verdict::invalid ? "invalid (an input outside the method's validity), margin "
                                                  : "")
          << pct(b->best_margin) << short_by(b->best_margin) << " (" << reports::format_number(b->best_value, 4)
          << " vs " << reports::format_number(b->limit, 4) << (b->unit.empty() ? "" : " " + b->unit) << ") at "
          << r.describe(c) << "\n";
        if (!b->action.empty()) o << "    what would make it possible: " << b->action << "\n";
        if (!b->moved() || !b->ever_valid) o << "    " << unmoved_text(*b) << "\n";
      }
    }
    const auto unmoved =
        std::count_if(un.begin(), un.end(), [](const CheckBest* b) { return !b->moved() || !b->ever_valid; });
    if (unmoved > 0)
      o << unmoved << " of these " << un.size()
        << " checks do not move in this space: a wider --vary of the same variables cannot pass them; they need "
           "a change to the stated inputs named above (or to what the dynamics demand)\n";
    if (std::any_of(un.begin(), un.end(), [](const CheckBest* b) { return b->id.rfind("motor.", 0) == 0; }) &&
        std::none_of(r.space.variables.begin(), r.space.variables.end(),
                     [](const Variable& v) { return v.paths.size() == 2 && v.paths[1] == "driver.supply_voltage"; }))
      o << "motor checks fail for every motor at this supply voltage: try --vary motor=rated (every catalogue motor "
           "at its rated voltage, 24 V included) or --vary driver.supply_voltage=...\n";
    if (!r.misses.empty())
      o << "best miss: " << r.misses.front().failing << " failing checks, mass " << kg(r.misses.front().mass) << ": "
        << r.describe(r.misses.front()) << "\n";
    for (const Confirmation& cf : r.confirmations)
      if (!cf.screened.passes() || !cf.full.passes()) {
        o << "full check of " << (cf.screened.passes() ? "a screened pass" : "the best miss") << ": "
          << cf.failing_checks.size() << " failing:";
        for (const std::string& id : cf.failing_checks) o << " " << id;
        o << "\n";
      }
  }
  if (r.errors)
    o << r.errors << " candidates threw and were skipped" << (r.error_samples.empty() ? "" : "; first: " + r.error_samples[0].second)
      << "\n";
  return o.str();
}

std::string pareto_svg(const SearchResult& r) {
  reports::svg::Plot p;
  p.title = "Candidates: total mass vs smallest margin";
  p.x = {"total mass", "kg", std::nullopt, std::nullopt, false};
  p.y = {"smallest margin", "%", std::nullopt, std::nullopt, true};
  reports::svg::Series all{"screened candidates", {}, {}, reports::svg::Style::scatter, "#999999", false};
  for (const auto& [m, s] : r.cloud) {
    all.x.push_back(m);
    all.y.push_back(100 * s);
  }
  reports::svg::Series front{"Pareto front", {}, {}, reports::svg::Style::line_markers, "", false};
  for (const Candidate& c : r.pareto) {
    front.x.push_back(c.mass);
    front.y.push_back(100 * c.min_margin);
  }
  if (!all.x.empty()) p.series.push_back(all);
  if (!front.x.empty()) p.series.push_back(front);
  if (const Confirmation* opt = best_of(r); opt && std::isfinite(opt->full.mass) && std::isfinite(opt->full.min_margin))
    p.series.push_back({"optimum (full check)", {opt->full.mass}, {100 * opt->full.min_margin}, reports::svg::Style::scatter,
                        "#d55e00", false});
  if (p.series.empty()) p.series.push_back({"", {0.0}, {0.0}, reports::svg::Style::scatter, "#ffffff", false});
  p.ref_lines.push_back({true, 0.0, "passes above", "#b2182b"});
  return reports::svg::render(p);
}

std::string report_markdown(const SearchResult& r, const std::string& sized_path) {
  using reports::escape_markdown;
  std::ostringstream o;
  o << "# blue size: " << escape_markdown(r.baseline.provenance.design_name) << "\n\n";
  o << "Design: " << escape_markdown(r.baseline.provenance.design_file) << " (SHA-256 "
    << r.baseline.provenance.design_sha256.substr(0, 16) << "…), blue " << escape_markdown(r.baseline.provenance.tool_version)
    << "\n\n";
  for (const std::string& l : run_lines(r)) o << "- " << escape_markdown(l) << "\n";
  o << "- design as given: " << to_string(r.baseline.verdict()) << ", " << r.baseline_summary.failing
    << " failing checks, mass " << kg(r.baseline_summary.mass) << "\n\n";
  o << "## Design variables\n\n| variable | paths | values | screened by | source |\n|---|---|---|---|---|\n";
  for (const Variable& v : r.space.variables) {
    std::string paths, vals;
    for (const auto& p : v.paths) paths += (paths.empty() ? "" : ", ") + p;
    for (std::size_t k = 0; k < v.values.size(); ++k) vals += (k ? ", " : "") + v.value_text(k);
    o << "| " << escape_markdown(v.name) << " | " << escape_markdown(paths) << " | " << escape_markdown(vals) << " | "
      << (v.reach == Reach::dynamics ? "pipeline run" : "transmission checks") << " | " << escape_markdown(v.why)
      << " |\n";
  }
  auto table = [&](const std::vector<Candidate>& list) {
    o << "| # | mass | smallest margin | governing check | failing | values |\n|---|---|---|---|---|---|\n";
    for (std::size_t k = 0; k < list.size(); ++k)
      o << "| " << k + 1 << " | " << kg(list[k].mass) << " | " << pct(list[k].min_margin) << " | "
        << escape_markdown(list[k].min_margin_check) << " | " << list[k].failing << " | "
        << escape_markdown(r.describe(list[k])) << " |\n";
    o << "\n";
  };
  if (!r.top.empty()) {
    o << "\n## Top " << r.top.size() << " passing candidates (screening)\n\n";
    table(r.top);
  }
  o << "\n## Result\n\n";
  if (const Confirmation* opt = best_of(r)) {
    o << "Optimum, confirmed by the full check (shin optimization rerun): " << escape_markdown(r.describe(opt->full))
      << "; mass " << kg(opt->full.mass) << ", smallest margin " << pct(opt->full.min_margin) << ".";
    if (!sized_path.empty()) o << " Written as `" << escape_markdown(sized_path) << "`.";
    o << "\n\nBinding checks at the optimum (passing, margin below 10 %):\n\n";
    if (opt->binding.empty()) o << "- none\n";
    for (const auto& [id, m] : opt->binding) o << "- " << escape_markdown(id) << ": " << pct(m) << "\n";
  } else {
    o << "**No candidate passes every check.**\n\n";
    const auto un = unsatisfied_checks(r);
    if (!un.empty()) {
      o << "Checks no candidate satisfies:\n\n| check | best margin | best value | limit | by | what would make it "
           "possible |\n|---|---|---|---|---|---|\n";
      for (const CheckBest* b : un) {
        Candidate c;
        c.choice = b->best_choice;
        o << "| " << escape_markdown(b->id) << " | "
          << (b->best_verdict == Verdict::invalid ? "invalid, " : "") << pct(b->best_margin) << " | "
          << reports::format_number(b->best_value, 4) << " " << escape_markdown(b->unit) << " | "
          << reports::format_number(b->limit, 4) << " " << escape_markdown(b->unit) << " | "
          << escape_markdown(r.describe(c)) << " | " << escape_markdown(b->action)
          << (b->moved() && b->ever_valid ? "" : (b->action.empty() ? "" : "; ") + escape_markdown(unmoved_text(*b)))
          << " |\n";
      }
    }
    if (!r.misses.empty()) {
      o << "\nBest misses (fewest failing checks, then least total shortfall):\n\n";
      table(r.misses);
    }
  }
  if (!r.confirmations.empty()) {
    o << "\n## Full checks\n\n| candidate | passes | failing checks | seconds |\n|---|---|---|---|\n";
    for (const Confirmation& cf : r.confirmations) {
      std::string f;
      for (const auto& id : cf.failing_checks) f += (f.empty() ? "" : ", ") + id;
      o << "| " << escape_markdown(r.describe(cf.full)) << " | " << (cf.full.passes() && cf.full.error.empty() ? "yes" : "no")
        << " | " << escape_markdown(cf.full.error.empty() ? f : cf.full.error) << " | "
        << reports::format_number(cf.seconds, 3) << " |\n";
    }
  }
  o << "\n## Pareto figure\n\n![mass vs smallest margin](size_pareto.svg)\n\nGrey: screened candidates (at most "
    << kCloudPoints << " kept, evenly decimated); line: the non-dominated candidates (lighter and larger smallest "
    << "margin); above 0 % every check passes.\n";
  if (!r.error_samples.empty()) {
    o << "\n## Candidates that threw (" << r.errors << ", skipped)\n\n";
    for (const auto& [c, why] : r.error_samples) o << "- " << escape_markdown(c) << ": " << escape_markdown(why) << "\n";
  }
  o << "\n## Notes\n\n";
  for (const std::string& n : r.notes) o << "- " << escape_markdown(n) << "\n";
  return o.str();
}

std::string report_html(const SearchResult& r, const std::string& sized_path) {
  using reports::escape_html;
  // The Markdown's content as HTML: headings, lists, tables, the figure inline.
  const std::string md = report_markdown(r, sized_path);
  std::ostringstream o;
  o << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>blue size: "
    << escape_html(r.baseline.provenance.design_name)
    << "</title><style>body{font-family:sans-serif;max-width:70em;margin:2em auto;padding:0 1em}"
       "table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:.2em .5em;font-size:90%}</style></head><body>\n";
  std::istringstream in(md);
  std::string line;
  bool in_list = false, in_table = false;
  auto close = [&] {
    if (in_list) o << "</ul>\n";
    if (in_table) o << "</table>\n";
    in_list = in_table = false;
  };
  // Markdown escapes are undone for HTML (the text is HTML-escaped instead).
  auto unmd = [](const std::string& s) {
    std::string t;
    for (std::size_t i = 0; i < s.size(); ++i) {
      if (s[i] == '\\' && i + 1 < s.size()) {
        t += s[++i];
        continue;
      }
      t += s[i];
    }
    std::string u;  // &lt; &gt; &amp; from escape_markdown back to characters
    for (std::size_t i = 0; i < t.size(); ++i) {
      if (t.compare(i, 4, "&lt;") == 0) u += '<', i += 3;
      else if (t.compare(i, 4, "&gt;") == 0) u += '>', i += 3;
      else if (t.compare(i, 5, "&amp;") == 0) u += '&', i += 4;
      else u += t[i];
    }
    return u;
  };
  while (std::getline(in, line)) {
    if (line.rfind("![", 0) == 0) {
      close();
      o << pareto_svg(r) << "\n";
    } else if (line.rfind("# ", 0) == 0) {
      close();
      o << "<h1>" << escape_html(unmd(line.substr(2))) << "</h1>\n";
    } else if (line.rfind("## ", 0) == 0) {
      close();
      o << "<h2>" << escape_html(unmd(line.substr(3))) << "</h2>\n";
    } else if (line.rfind("- ", 0) == 0) {
      if (!in_list) close(), o << "<ul>\n", in_list = true;
      o << "<li>" << escape_html(unmd(line.substr(2))) << "</li>\n";
    } else if (line.rfind("|", 0) == 0) {
      if (line.rfind("|---", 0) == 0) continue;
      const bool head = !in_table;
      if (!in_table) close(), o << "<table>\n", in_table = true;
      o << "<tr>";
      std::string cell;
      for (std::size_t i = 1; i < line.size(); ++i) {
        if (line[i] == '|' && line[i - 1] != '\\') {
          o << (head ? "<th>" : "<td>") << escape_html(unmd(cell)) << (head ? "</th>" : "</td>");
          cell.clear();
        } else {
          cell += line[i];
        }
      }
      o << "</tr>\n";
    } else if (line.empty()) {
      close();
    } else {
      close();
      o << "<p>" << escape_html(unmd(line)) << "</p>\n";
    }
  }
  close();
  o << "</body></html>\n";
  return o.str();
}

}  // namespace blue::sizing
