// blue check: the whole pipeline on one design, then the table, the JSON or the report folder.
#include <iostream>
#include <memory>
#include <optional>

#include "core/atomic_file.hpp"
#include "core/input_error.hpp"
#include "core/output_folder.hpp"
#include "reports/render.hpp"
#include "tools/cli/cli.hpp"
#include "tools/cli/design_option.hpp"
#include "check/assumptions.hpp"
#include "check/pipeline.hpp"
#include "check/stage_cache.hpp"
#include "reports/views.hpp"

namespace blue::cli {
namespace {

struct CheckArgs {
  std::string design;
  bool json = false;
  std::string out;
  bool quiet = false;
  std::string topopt = "2d";
  std::vector<std::string> set;
  bool assumptions = false;
  bool no_fragile = false;
  double assumption_step = 10;  // [%]
  std::vector<std::string> assumptions_under;
  std::string cache;  // --cache DIR
  bool allow_outside_logs = false;
};

}  // namespace

void register_check(CLI::App& app, Cli& cli) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* sub = app.add_subcommand(
      "check",
      "Run every check on a design: belt and pulley table, shaft and printed-part checks, shin "
      "topology optimization and STL, mass properties of every body, dynamics, simulations and "
      "the motor verdict. Prints a table (check, value, limit, margin, verdict, paper value).");
  sub->add_option("DESIGN", args->design, "Design file (YAML); default: the embedded BLUE design");
  sub->add_flag("--json", args->json,
                "Print one JSON document on stdout instead of the table (the same as results.json)");
  sub->add_option("--out", args->out,
                  "Write report.html, report.md, results.json, figures (*.svg), shin.stl and "
                  "robot.urdf into this folder (created if missing)");
  sub->add_flag("--quiet", args->quiet, "No progress lines on stderr");
  sub->add_option("--topopt", args->topopt, "Shin topology optimization: 2d (default, fast) or 3d")
      ->check(CLI::IsMember({"2d", "3d"}));
  sub->add_flag("--assumptions", args->assumptions,
                "Add the assumption register: every design value with its source (from the file's comments: "
                "paper, datasheet, standard, assumed), and for each assumed number the checks that depend on it, "
                "measured by moving it and checking again (about one second per value)");
  sub->add_option("--assumption-step", args->assumption_step,
                  "Relative step of each assumed value for --assumptions, in % (default 10)")
      ->check(CLI::Range(0.1, 50.0));
  sub->add_option("--assumptions-under", args->assumptions_under,
                  "With --assumptions, move only the assumed values under this design path (repeatable), "
                  "e.g. --assumptions-under transmission. --assumptions-under robot.dimensions");
  sub->add_option("--cache", args->cache,
                  "Keep stage results in this folder (created if missing), keyed by the hash of each stage's "
                  "inputs and the tool version, and reuse them in later runs: the shin optimization is not run "
                  "again while the shin: and materials: sections are unchanged");
  sub->add_flag("--no-fragile", args->no_fragile,
                "Skip the fragile-verdict study of a plain check (each assumed value that reaches a check near its "
                "limit moved by +-10 %, checks only); --assumptions measures every value instead");
  sub->add_flag("--allow-outside-logs", args->allow_outside_logs,
                "Read the design's tests: bench logs also when they lie outside the design file's folder "
                "(default: refused, exit 2; links are followed to decide)");
  add_set_option(sub, args->set);
  sub->footer(
      "Examples:\n"
      "  blue check                          # table for the embedded BLUE design\n"
      "  blue check --out review/            # the design-review report in review/report.html\n"
      "  blue check my-robot.yaml --json     # your design, as JSON\n"
      "  blue check --topopt 3d --out review # with the 3D shin optimization (slower)\n"
      "  blue check --set robot.dimensions.femur=250mm --out r/   # what if the femur were 250 mm?\n"
      "  blue check --assumptions --out review/   # which checks each assumed value decides\n"
      "Exit codes: 0 all checks pass (warnings allowed), 1 a check fails, 2 bad input or usage.");
  sub->callback([args, &cli]() {
    // 1) Load the design (InputError -> exit 2 in main).
    if (!args->assumptions_under.empty() && !args->assumptions)
      throw InputError("--assumptions-under needs --assumptions");
    const design::Design design = load_design_with_overrides(args->design, args->set);
    if (args->assumptions) {  // bad --assumption-step / --assumptions-under: exit 2 before any work
      check::RegisterOptions ro;
      ro.step = args->assumption_step / 100;
      ro.only_under = args->assumptions_under;
      check::check_register_options(design, ro);
    }
    check::Options options;
    options.quiet = args->quiet;
    options.topopt = args->topopt == "3d" ? check::TopoptMode::three_d : check::TopoptMode::two_d;
    options.allow_outside_logs = args->allow_outside_logs;
    check::check_input_files(design, options.allow_outside_logs);  // before --out is created: a bad design leaves nothing behind
    // The output folder is locked now (a second run on it is refused before any work) and
    // written as one set: a staging folder beside it, swapped in at the end.
    std::optional<OutputFolder> folder;
    if (!args->out.empty()) folder.emplace(args->out, "--out", "check");

    // The stage cache: in memory for the runs of --assumptions, and in the --cache folder.
    std::unique_ptr<check::StageCache> cache;
    // (the fragile-verdict study of a plain check re-runs from it too).
    if (args->assumptions || !args->no_fragile || !args->cache.empty()) {
      cache = std::make_unique<check::StageCache>(8, args->cache);
      options.cache = cache.get();
      options.store_full_outputs = false;  // the runs after this one are checks-only
    }

    // 2) Run every stage into one Run value.
    check::Run run = check::run_check(design, options, progress_printer(args->quiet));
    // The design's review fields (revision, author, checker, approver) go to the header.
    check::Provenance& p = run.provenance;
    p.revision = design.revision;
    p.author = design.author;
    p.checker = design.checker;
    p.approver = design.approver;
    p.author_date = design.author_date;
    p.checker_date = design.checker_date;
    p.approver_date = design.approver_date;
    // The assumption register (sources always; the measured dependence with --assumptions).
    {
      check::RegisterOptions ro;
      ro.step = args->assumption_step / 100;
      ro.quiet = args->quiet;
      ro.progress = progress_printer(args->quiet);
      ro.only_under = args->assumptions_under;
      if (args->assumptions) {
        progress(args->quiet, "assumptions: moving each assumed value by " + reports::format_number(args->assumption_step, 3) +
                                  " % and checking again ...");
        run.assumptions = check::build_assumption_register(design, run, options, ro);
        progress(args->quiet, "assumptions: " + std::to_string(run.assumptions->runs) + " runs, " +
                                  reports::format_number(run.assumptions->seconds, 3) + " s");
      } else {
        run.assumptions = check::sources_register(design);
        if (!args->no_fragile) {
          // The verdicts one assumption's +-10 % move flips, among the checks near their limit.
          check::FragileStudyOptions fo;
          fo.step = args->assumption_step / 100;
          run.fragile_study = check::fragile_study(design, run, options, fo);
        }
      }
    }

    // 3) Render and write: report files first (rendered in memory), then the artifacts, all
    //    into the staging folder, which then replaces the output folder in one step.
    if (folder) {
      const std::string staging = folder->staging().string();
      std::vector<std::string> written = reports::write_report_folder(run, staging);
      for (const std::string& f : check::write_artifacts(run, staging)) written.push_back(f);
      folder->commit();
      progress(args->quiet, "wrote " + std::to_string(written.size()) + " files into " + args->out +
                                " (open " + args->out + "/report.html)");
    }
    if (args->json)
      print_json(reports::to_json(run));
    else
      std::cout << reports::terminal_table(run);
    cli.exit_code = is_failing(run.verdict()) ? 1 : 0;
  });
}

}  // namespace blue::cli
