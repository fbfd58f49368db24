// blue diff A B: what changed between two designs (or two results.json) for a reviewer: the
// inputs that differ and the checks whose verdict or utilisation changed.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/input_error.hpp"
#include "reports/diff.hpp"
#include "reports/results.hpp"
#include "tools/cli/cli.hpp"
#include "tools/cli/design_option.hpp"
#include "check/pipeline.hpp"

namespace blue::cli {
namespace {

struct DiffArgs {
  std::string a, b;
  bool json = false;
  bool quiet = false;
  std::string out;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be read");
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// A results document from a results.json (a file whose text is a JSON object) or a design file
// (run through the whole pipeline, as `blue check --json` does).
nlohmann::json results_of(const std::string& path, bool quiet) {
  const std::string text = read_file(path);
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{') {
    try {
      return nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(path + ": not valid JSON: " + e.what());
    }
  }
  const design::Design design = load_design_with_overrides(path, {});
  progress(quiet, "diff: running blue check on " + path + " ...");
  check::Options options;
  options.quiet = true;
  return reports::to_json(check::run_check(design, options));
}

}  // namespace

void register_diff(CLI::App& app, Cli& cli) {
  auto args = std::make_shared<DiffArgs>();
  CLI::App* sub = app.add_subcommand(
      "diff",
      "Compare two designs (YAML, each run through blue check) or two results.json: the inputs "
      "that changed (by path) and the checks whose verdict or utilisation changed.");
  sub->add_option("A", args->a, "Design file or results.json before the change")->required();
  sub->add_option("B", args->b, "Design file or results.json after the change")->required();
  sub->add_flag("--json", args->json, "Print the differences as one JSON document");
  sub->add_flag("--quiet", args->quiet, "No progress lines on stderr");
  sub->add_option("--out", args->out,
                  "Also write diff.html (the review section: changed inputs and checks) and diff.json into this "
                  "folder (created if missing)");
  sub->footer(
      "Examples:\n"
      "  blue diff robot.yaml robot-b.yaml            # runs both designs\n"
      "  blue diff old/results.json new/results.json  # compares two runs, instantly\n"
      "  blue diff a.yaml b.yaml --out review/        # and review/diff.html for the report\n"
      "Exit codes: 0 no check changed, 1 some check changed verdict or utilisation,\n"
      "2 bad input or usage.");
  sub->callback([args, &cli]() {
    const nlohmann::json a = results_of(args->a, args->quiet);
    const nlohmann::json b = results_of(args->b, args->quiet);
    if (!args->out.empty()) require_writable_dir(args->out, "--out", /*create=*/true);
    const reports::ResultsDiff d = reports::diff_results(a, b, args->a, args->b);
    if (!args->out.empty()) {
      namespace fs = std::filesystem;
      write_text_atomically(fs::path(args->out) / "diff.html", reports::diff_html(d, args->a, args->b));
      write_text_atomically(fs::path(args->out) / "diff.json", reports::to_json(d, args->a, args->b).dump(2) + "\n");
      progress(args->quiet, "wrote diff.html and diff.json into " + args->out);
    }
    if (args->json)
      print_json(reports::to_json(d, args->a, args->b));
    else
      std::cout << reports::diff_text(d, args->a, args->b);
    cli.exit_code = d.checks.empty() ? 0 : 1;
  });
}

}  // namespace blue::cli
