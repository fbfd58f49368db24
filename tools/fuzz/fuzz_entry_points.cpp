#include "tools/fuzz/fuzz_entry_points.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "analysis/design/design.hpp"
#include "core/input_error.hpp"
#include "core/units.hpp"
#include "meshes/io/read_mesh.hpp"

namespace blue::fuzz {

namespace {

// Accepted meshes must be usable: indices in range, coordinates finite.
void check_mesh_promises(const meshes::MeshFile& m, const char* who) {
  const auto& mesh = m.mesh;
  for (Eigen::Index v = 0; v < mesh.V.rows(); ++v)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(mesh.V(v, k))) fuzz_violation(std::string(who) + ": accepted a non-finite coordinate");
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k)
      if (mesh.F(f, k) < 0 || mesh.F(f, k) >= mesh.V.rows())
        fuzz_violation(std::string(who) + ": accepted a face index out of range");
  if (m.info.triangles != mesh.triangle_count()) fuzz_violation(std::string(who) + ": info.triangles disagrees");
}

// A temporary file that holds the input, in RAM when /dev/shm exists; removed on scope exit.
class TempFile {
 public:
  TempFile(std::string_view bytes, const std::string& ext) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const fs::path dir = fs::is_directory("/dev/shm", ec) ? fs::path("/dev/shm") : fs::temp_directory_path();
    path_ = (dir / ("blue-fuzz-" + std::to_string(::getpid()) + ext)).string();
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw std::runtime_error("fuzz harness: cannot write " + path_);
  }
  ~TempFile() { std::remove(path_.c_str()); }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

void read_as(std::string_view bytes, const std::string& ext, const char* who) {
  TempFile file(bytes, ext);
  try {
    check_mesh_promises(meshes::read_mesh(file.path()), who);
  } catch (const InputError&) {
  }
}

}  // namespace

void fuzz_violation(const std::string& what) { throw std::logic_error("fuzz promise broken: " + what); }

void units_input(std::string_view bytes) {
  if (bytes.size() > 4096) return;  // a unit is a short text; keeps each run fast
  const std::string text(bytes);
  try {
    const units::Quantity q = units::parse(text);
    if (!std::isfinite(q.si)) fuzz_violation("units::parse accepted a non-finite value");
  } catch (const InputError&) {
  }
  for (const units::Dimension* d : {&units::dim::length, &units::dim::torque, &units::dim::angular_velocity,
                                    &units::dim::none}) {
    try {
      const double v = units::parse_as(text, *d);
      if (!std::isfinite(v)) fuzz_violation("units::parse_as accepted a non-finite value");
    } catch (const InputError&) {
    }
  }
  try {
    const double f = units::factor(text);
    if (!std::isfinite(f)) fuzz_violation("units::factor gave a non-finite factor");
    (void)units::to_si(2.5, text);
    (void)units::from_si(2.5, text);
  } catch (const InputError&) {
  }
}

void design_input(std::string_view bytes) {
  if (bytes.size() > 1 << 16) return;
  try {
    const design::Design d = design::load_design_text(std::string(bytes), "fuzz.yaml");
    if (!std::isfinite(d.gravity)) fuzz_violation("design loader accepted a non-finite gravity");
  } catch (const InputError&) {
  }
}

void binary_stl_input(std::string_view bytes) {
  try {
    check_mesh_promises(meshes::read_binary_stl(std::string(bytes), "fuzz.stl", meshes::LengthUnit::millimetre),
                        "read_binary_stl");
  } catch (const InputError&) {
  }
}

void ascii_stl_input(std::string_view bytes) { read_as(bytes, ".stl", "read_mesh(.stl)"); }

void mesh_input(std::string_view bytes) {
  auto starts = [&](std::string_view p) { return bytes.substr(0, p.size()) == p; };
  std::string ext = ".obj";
  if (starts("PK"))
    ext = ".3mf";
  else if (starts("ply"))
    ext = ".ply";
  else if (starts("OFF") || starts("COFF") || starts("NOFF"))
    ext = ".off";
  else if (starts("solid") ||
           (bytes.size() >= 84 && (bytes.size() - 84) % 50 == 0))
    ext = ".stl";
  read_as(bytes, ext, "read_mesh");
}

const std::vector<Target>& targets() {
  static const std::vector<Target> t = {{"units", units_input},
                                        {"design", design_input},
                                        {"stl_binary", binary_stl_input},
                                        {"stl_ascii", ascii_stl_input},
                                        {"mesh", mesh_input}};
  return t;
}

}  // namespace blue::fuzz
