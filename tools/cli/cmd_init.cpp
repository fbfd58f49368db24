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
  sub->add_flag("--force", *force, "Overwrite FILE if it exists");
  sub->footer("Example:\n  blue init my-robot.yaml && blue check my-robot.yaml");
  sub->callback([file, force, &cli] {
    const std::string& text = design::embedded_design_text();
    if (*file == "-") {
      std::cout << text;
      cli.exit_code = 0;
      return;
    }
    const std::filesystem::path p(*file);
    std::error_code ec;
    if (std::filesystem::exists(p, ec) && !*force)
      throw InputError(*file + ": file exists (use --force to overwrite)");
    if (std::filesystem::is_directory(p, ec)) throw InputError(*file + ": is a folder, expected a file name");
    write_text_atomically(p, text);
    std::cerr << "wrote " << *file << " (the BLUE design; edit it and run `blue check " << *file << "`)\n";
    cli.exit_code = 0;
  });
}

}  // namespace blue::cli
