// blue size [DESIGN] [--vary SPEC]... [--objective mass|margin] [--out DIR] [--json]: searches
// the design space (check/sizing) for the lightest design that passes every check of
// `blue check`, confirms the best with the full check and writes it as DIR/sized.yaml.
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include "core/atomic_file.hpp"
#include "core/input_error.hpp"
#include "tools/cli/cli.hpp"
#include "tools/cli/design_option.hpp"
#include "check/sizing/search.hpp"
#include "reports/size_report.hpp"

namespace blue::cli {
namespace {

struct SizeArgs {
  std::string design;
  std::vector<std::string> vary;
  std::vector<std::string> set;
  std::string objective = "mass";
  std::string out;
  bool json = false;
  bool quiet = false;
  bool no_defaults = false;
  int top = 10;
  int confirm = 3;
  int threads = 0;
  bool per_joint = false;
};

}  // namespace

void register_size(CLI::App& app, Cli& cli) {
  auto args = std::make_shared<SizeArgs>();
  CLI::App* sub = app.add_subcommand(
      "size",
      "Search the design variables (motor, driver current limit, tooth counts, belt widths, or any "
      "--vary path) for the lightest design that passes every check of `blue check`: a screening pass over "
      "every candidate (the same checks, the shin optimization held fixed), then the full check of the best.");
  sub->add_option("DESIGN", args->design, "Design file (YAML); default: the embedded BLUE design");
  sub->add_option("--vary", args->vary,
                  "A design variable (repeatable): PATH=V1,V2 | PATH=FROM:TO:STEP | PATH&PATH2=A/B,C/D | "
                  "motor=rated (every catalogue motor at its rated voltage) | motor=M1,M2; a --vary on a default "
                  "variable's path replaces it");
  sub->add_flag("--only-vary", args->no_defaults, "Search only the --vary variables (no default space)");
  sub->add_flag("--per-joint", args->per_joint,
                "Then choose each joint's motor (a left/right pair together) by coordinate descent from the best "
                "candidate over the motor variable's models (robot.joints.NAME.motor)");
  sub->add_option("--objective", args->objective, "mass (default: total robot mass) or margin (largest smallest margin)");
  sub->add_option("--out", args->out,
                  "Write sized.yaml (when a candidate passes), size.md, size.html, size.json and size_pareto.svg "
                  "into this folder (created if missing)");
  sub->add_flag("--json", args->json, "Print one JSON document on stdout instead of the summary");
  sub->add_flag("--quiet", args->quiet, "No progress lines on stderr");
  sub->add_option("--top", args->top, "Rows of the top-N table (default 10)")->check(CLI::Range(1, 1000));
  sub->add_option("--confirm", args->confirm, "Passing candidates to check in full (default 3)")->check(CLI::Range(1, 50));
  sub->add_option("--threads", args->threads, "Screening threads (default: 2, or 1 on a one-core machine)")
      ->check(CLI::Range(1, 64));
  add_set_option(sub, args->set);
  sub->footer(
      "Examples:\n"
      "  blue size                                   # the default space of the embedded BLUE design\n"
      "  blue size --vary motor=rated --out fixed/   # every catalogue motor at its rated voltage (12 V and 24 V)\n"
      "  blue size my-robot.yaml --vary transmission.stages.stage1.belt_width=6.35mm,9.525mm --json\n"
      "  blue size --vary 'driver.current_limit=1A:2.5A:0.5A' --objective margin\n"
      "  blue size my-robot.yaml --per-joint --out fixed/  # then a motor per joint pair\n"
      "Exit codes: 0 a candidate passes every check in the full check, 1 none does (the unsatisfied checks and "
      "the best miss are named), 2 bad input or usage.");
  sub->callback([args, &cli]() {
    // 1) Design, space, options.
    const design::Design design = load_design_with_overrides(args->design, args->set);
    sizing::SearchOptions so;
    so.objective = sizing::parse_objective(args->objective);
    so.top_n = args->top;
    so.confirm = args->confirm;
    so.per_joint = args->per_joint;
    so.threads = args->threads > 0 ? args->threads : std::max(1u, std::min(2u, std::thread::hardware_concurrency()));
    const bool quiet = args->quiet;
    so.progress = [quiet](const std::string& line) { progress(quiet, line); };
    if (!args->out.empty()) require_writable_dir(args->out, "--out", /*create=*/true);
    const sizing::Space space = sizing::build_space(design, args->vary, !args->no_defaults);

    // 2) Search and confirm.
    const sizing::SearchResult r = sizing::run_search(design, space, so);

    // 3) Write: the sized design (only a confirmed pass), the report, the JSON.
    std::string sized_path;
    if (!args->out.empty()) {
      const std::filesystem::path dir(args->out);
      if (r.best) {
        sized_path = (dir / "sized.yaml").string();
        const std::string text = sizing::sized_design_text(design, r, r.confirmations[*r.best].full);
        (void)design::load_design_text(text, sized_path);  // refuse to write a file that does not load
        write_text_atomically(sized_path, text);
      }
      write_text_atomically(dir / "size.md", sizing::report_markdown(r, sized_path));
      write_text_atomically(dir / "size.html", sizing::report_html(r, sized_path));
      write_text_atomically(dir / "size_pareto.svg", sizing::pareto_svg(r));
      write_text_atomically(dir / "size.json", sizing::to_json(r, sized_path).dump(2) + "\n");
      progress(quiet, "wrote " + std::string(r.best ? "sized.yaml, " : "") + "size.md, size.html, size.json and "
                      "size_pareto.svg into " + args->out);
    }
    if (args->json)
      print_json(sizing::to_json(r, sized_path));
    else
      std::cout << sizing::summary_text(r, sized_path);
    cli.exit_code = r.best ? 0 : 1;
  });
}

}  // namespace blue::cli
