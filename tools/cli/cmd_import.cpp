// blue import urdf FILE --out DESIGN.yaml [--root LINK] [--package-path DIR]: a design file from
// a robot's URDF (analysis/design/urdf_import.hpp).
#include <iostream>

#include "analysis/design/urdf_import.hpp"
#include "core/atomic_file.hpp"
#include "tools/cli/cli.hpp"

namespace blue::cli {

void register_import(CLI::App& app, Cli& cli) {
  auto* imp = app.add_subcommand("import", "Write a design file from another robot format");
  imp->require_subcommand(1);
  auto* sub = imp->add_subcommand("urdf", "Write a design file from a URDF: joint tree, inertials, meshes, feet, "
                                          "mirror pairs to confirm, motor and driver sections to fill");
  auto file = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  auto root = std::make_shared<std::string>();
  auto package_path = std::make_shared<std::string>();
  auto force = std::make_shared<bool>(false);
  sub->add_option("FILE", *file, "The robot's URDF file")->required();
  sub->add_option("--out", *out, "Design file to write")->required();
  sub->add_option("--root", *root, "The stance foot's link (robot.base_body); default: proposed and said");
  sub->add_option("--package-path", *package_path, "Folder that package://PKG/... mesh paths resolve against");
  sub->add_flag("--force", *force, "Replace --out if it exists (a regular file only)");
  sub->footer("Example:\n  blue import urdf robot.urdf --out robot.yaml --package-path ~/ws/src && blue check robot.yaml");
  sub->callback([=, &cli] {
    design::UrdfImportOptions o;
    o.root = *root;
    o.package_path = *package_path;
    o.out_path = *out;
    const design::UrdfImport r = design::import_urdf(*file, o);
    // The design is complete in memory before anything is written; --force rule as blue init.
    const std::string p = user_output_file(*out, "--out", /*require_new=*/true, *force);
    write_text_atomically(p, r.text);
    for (const std::string& n : r.notes) std::cerr << "note: " << n << "\n";
    std::cerr << "wrote " << *out << " (stance foot " << r.base_body << ", other foot " << r.tool << ", "
              << r.total_mass << " kg in the URDF's inertials); fill the lines marked TO FILL and run `blue check "
              << *out << "`\n";
    cli.exit_code = 0;
  });
}

}  // namespace blue::cli
