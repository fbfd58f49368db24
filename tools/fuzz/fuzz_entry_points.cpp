#include "tools/fuzz/fuzz_entry_points.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "analysis/design/design.hpp"
#include "analysis/design/expression.hpp"
#include "analysis/identify/bench_log.hpp"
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

void expression_input(std::string_view bytes) {
  if (bytes.size() > 2 * design::kMaxExpressionLength) return;  // the limit itself is exercised below this
  static const design::Symbols symbols = [] {
    design::Symbols s;
    s["femur"] = units::parse("0.20 m");
    s["shin"] = units::parse("0.20 m");
    s["foot_length"] = units::parse("70 mm");
    s["hip_mass"] = units::parse("0.3 kg");
    s["dt"] = units::parse("1 ms");
    return s;
  }();
  (void)design::mentions_symbol(bytes, symbols);
  try {
    const units::Quantity q = design::evaluate_expression(bytes, symbols);
    if (!std::isfinite(q.si)) fuzz_violation("evaluate_expression accepted a non-finite result");
  } catch (const InputError&) {
  }
}

void bench_log_input(std::string_view bytes) {
  if (bytes.size() > 1 << 20) return;
  static const std::vector<std::string> joints = {"r_hip_abduction", "r_hip_flexion", "r_knee",
                                                  "l_hip_abduction", "l_hip_flexion", "l_knee"};
  std::istringstream in{std::string(bytes)};
  try {
    const identify::BenchLog log = identify::parse_bench_log(in, "fuzz.csv", "l_hip_flexion", joints);
    const std::size_t n = log.t.size();
    if (n < 10) fuzz_violation("parse_bench_log accepted fewer than 10 rows");
    if (log.measured.size() != n || log.line.size() != n) fuzz_violation("parse_bench_log: column lengths differ");
    if (log.voltage.size() != n && log.reference.size() != n) fuzz_violation("parse_bench_log: no input column of n rows");
    for (std::size_t k = 0; k < n; ++k) {
      if (!std::isfinite(log.t[k]) || !std::isfinite(log.measured[k])) fuzz_violation("parse_bench_log accepted a non-finite value");
      if (k > 0 && !(log.t[k] > log.t[k - 1])) fuzz_violation("parse_bench_log accepted a time that does not increase");
    }
    if (log.duration() > identify::kMaxBenchLogDuration) fuzz_violation("parse_bench_log accepted a log beyond the duration limit");
    for (const identify::AngleColumn& c : log.other)
      if (c.q.size() != n) fuzz_violation("parse_bench_log: another joint's column has a different length");
  } catch (const InputError&) {
  }
}

const std::vector<Target>& targets() {
  static const std::vector<Target> t = {{"units", units_input},
                                        {"design", design_input},
                                        {"stl_binary", binary_stl_input},
                                        {"stl_ascii", ascii_stl_input},
                                        {"mesh", mesh_input},
                                        {"expression", expression_input},
                                        {"bench_log", bench_log_input}};
  return t;
}

}  // namespace blue::fuzz
