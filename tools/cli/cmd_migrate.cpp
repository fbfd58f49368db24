// blue migrate OLD.yaml NEW.yaml: rewrites a design written for the earlier schema, in which the
// belt stages were stated twice (motor.belt_stages, motor.belt_efficiency and
// transmission.stages), into the current one, where transmission.stages is the one source.
// The rewrite is textual, line by line, so every comment stays where it was.
#include <cmath>
#include <cstdio>
#include <optional>
#include <fstream>
#include <iostream>
#include <memory>
#include <regex>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/file_guard.hpp"
#include "core/input_error.hpp"
#include "core/yaml_lines.hpp"
#include "tools/cli/cli.hpp"

namespace blue::cli {
namespace {


// [begin, end) of the block under the top-level key `key:` (its own line included).
std::pair<std::size_t, std::size_t> top_block(const std::vector<std::string>& lines, const std::string& key) {
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].rfind(key + ":", 0) != 0) continue;
    std::size_t j = i + 1;
    while (j < lines.size() && (yaml_blank_or_comment(lines[j]) || yaml_indent_of(lines[j]) > 0)) ++j;
    return {i, j};
  }
  return {lines.size(), lines.size()};
}

// The line of `key:` directly inside [begin, end) at the block's first indentation, and the
// end of its value (the following lines indented deeper).
std::pair<std::size_t, std::size_t> child_line(const std::vector<std::string>& lines, std::size_t begin,
                                               std::size_t end, const std::string& key) {
  const std::regex re("^( +)" + key + ":(.*)$");
  for (std::size_t i = begin + 1; i < end; ++i) {
    std::smatch m;
    if (!std::regex_match(lines[i], m, re)) continue;
    const std::size_t ind = m[1].length();
    std::size_t j = i + 1;
    while (j < end && (yaml_blank_or_comment(lines[j]) || yaml_indent_of(lines[j]) > ind)) ++j;
    while (j > i + 1 && yaml_blank_or_comment(lines[j - 1])) --j;  // keep trailing comments with the next key
    return {i, j};
  }
  return {end, end};
}

}  // namespace

void register_migrate(CLI::App& app, Cli& cli) {
  auto from = std::make_shared<std::string>();
  auto to = std::make_shared<std::string>();
  auto force = std::make_shared<bool>(false);
  CLI::App* sub = app.add_subcommand(
      "migrate",
      "Rewrite a design written for the earlier schema into the current one, keeping every comment: the belt "
      "stages are stated once, in transmission.stages (motor.belt_stages and motor.belt_efficiency are removed; a "
      "belt efficiency stated only under motor: becomes each stage's efficiency). The result is validated before it "
      "is written.");
  sub->add_option("OLD", *from, "Design file to read")->required();
  sub->add_option("NEW", *to, "Design file to write (may not be OLD; an existing NEW needs --force)")->required();
  sub->add_flag("--force", *force, "Replace NEW if it exists (a regular file only: never a device, FIFO or folder)");
  sub->footer("Example:\n  blue migrate my-robot-2025.yaml my-robot.yaml && blue check my-robot.yaml\n"
              "Exit codes: 0 written, 2 bad input (unreadable file, a result that does not validate).");
  sub->callback([from, to, force, &cli] {
    // The same file by the file system (a.yaml and ./a.yaml, a link to it), not by spelling.
    if (*from == *to || same_file(*from, *to))
      throw InputError("blue migrate: NEW (" + *to + ") is the same file as OLD (" + *from + "); write a new file");
    (void)require_input_file(*from, "design file", design::kMaxDesignFileBytes);
    // NEW is checked before anything is read: exists without --force, a device, a FIFO, a folder.
    const std::string target = user_output_file(*to, "blue migrate NEW", /*require_new=*/true, *force);
    std::ifstream in(*from, std::ios::binary);
    if (!in) throw InputError(*from + ": cannot open design file");
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);

    std::vector<std::string> changes;
    const auto [mb, me] = top_block(lines, "motor");
    std::optional<double> eta;  // motor.belt_efficiency, if stated
    std::vector<std::pair<std::size_t, std::size_t>> remove;
    if (mb < lines.size()) {
      const auto be = child_line(lines, mb, me, "belt_efficiency");
      if (be.first < me) {
        std::smatch m;
        const std::string& l = lines[be.first];
        if (std::regex_search(l, m, std::regex(":\\s*([0-9.eE+-]+)\\s*(%?)"))) {
          eta = std::stod(m[1].str()) / (m[2].str() == "%" ? 100.0 : 1.0);
        }
        remove.push_back(be);
        changes.push_back("removed motor.belt_efficiency (line " + std::to_string(be.first + 1) + ")");
      }
      const auto bs = child_line(lines, mb, me, "belt_stages");
      if (bs.first < me) {
        remove.push_back(bs);
        changes.push_back("removed motor.belt_stages (lines " + std::to_string(bs.first + 1) + "-" +
                          std::to_string(bs.second) + "): transmission.stages states the tooth counts");
      }
    }
    // A belt efficiency stated under motor: becomes each stage's efficiency, eta^(1/n).
    if (eta) {
      const auto [tb, te] = top_block(lines, "transmission");
      const auto st = tb < lines.size() ? child_line(lines, tb, te, "stages") : std::make_pair(te, te);
      std::vector<std::size_t> eff_lines;
      std::size_t n_stages = 0;
      for (std::size_t i = st.first + 1; i < st.second; ++i) {
        if (std::regex_search(lines[i], std::regex("^ *- "))) ++n_stages;
        if (std::regex_search(lines[i], std::regex("^ +efficiency:"))) eff_lines.push_back(i);
      }
      if (n_stages == 0 || eff_lines.size() != n_stages)
        throw InputError(*from + ": motor.belt_efficiency = " + std::to_string(*eta) +
                         " but transmission.stages has no `efficiency:` line per stage to carry it; add "
                         "`efficiency: ...` to each stage by hand");
      const double per = std::pow(*eta, 1.0 / static_cast<double>(n_stages));
      char value[32];
      std::snprintf(value, sizeof value, "%.4g %%", per * 100.0);
      for (std::size_t i : eff_lines) {
        std::smatch m;
        std::regex_search(lines[i], m, std::regex("^( +efficiency:\\s*)([^#]*?)(\\s*)(#.*)?$"));
        const std::string comment = m[4].matched ? m[4].str() : "#";
        lines[i] = m[1].str() + value + "  " + comment + " (migrated: motor.belt_efficiency " +
                   std::to_string(*eta).substr(0, 6) + " over " + std::to_string(n_stages) + " stages; was " +
                   m[2].str() + ")";
        changes.push_back("transmission.stages efficiency (line " + std::to_string(i + 1) + ") = " + value);
      }
    }
    std::ostringstream out;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      bool skip = false;
      for (const auto& [a, b] : remove) skip = skip || (i >= a && i < b);
      if (!skip) out << lines[i] << '\n';
    }
    // The result must load: a migration that does not validate is refused (nothing written).
    try {
      design::load_design_text(out.str(), *to);
    } catch (const InputError& e) {
      throw InputError(std::string("blue migrate: the migrated design does not validate: ") + e.what());
    }
    write_text_atomically(target, out.str());
    if (changes.empty()) std::cerr << "blue migrate: " << *from << " is already in the current form; copied\n";
    for (const auto& c : changes) std::cerr << "blue migrate: " << c << '\n';
    std::cerr << "blue migrate: wrote " << *to << '\n';
    cli.exit_code = 0;
  });
}

}  // namespace blue::cli
