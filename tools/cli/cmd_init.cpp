// blue init [FILE]: writes the embedded BLUE design as a starting point for a user's design.
#include <filesystem>
#include <iostream>

#include "core/atomic_file.hpp"
#include "core/input_error.hpp"
#include "tools/cli/cli.hpp"

namespace blue::cli {

void register_init(CLI::App& app, Cli& cli) {
  auto* sub = app.add_subcommand("init", "Write the BLUE design file as a starting point for your own design");
  auto file = std::make_shared<std::string>("blue.yaml");
  auto force = std::make_shared<bool>(false);
  sub->add_option("FILE", *file, "Design file to write (default blue.yaml; '-' for stdout)");
  sub->add_flag("--force", *force, "Replace FILE if it exists (a regular file only: never a device, FIFO or folder)");
  sub->footer("Example:\n  blue init my-robot.yaml && blue check my-robot.yaml");
  sub->callback([file, force, &cli] {
    const std::string& text = design::embedded_design_text();
    if (*file == "-") {
      std::cout << text;
      cli.exit_code = 0;
      return;
    }
    // An existing FILE needs --force; a device, FIFO or folder is refused even with it; a
    // symbolic link to a regular file is written through (tools/cli/cli.hpp user_output_file).
    const std::string p = user_output_file(*file, "blue init", /*require_new=*/true, *force);
    write_text_atomically(p, text);
    std::cerr << "wrote " << *file << " (the BLUE design; edit it and run `blue check " << *file << "`)\n";
    cli.exit_code = 0;
  });
}

}  // namespace blue::cli
