#include "meshes/io/write_stl.hpp"

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/input_error.hpp"

namespace blue::meshes {

namespace {

constexpr double kMmPerM = 1000.0;

// Little-endian stores, independent of the host byte order.
void put_u32(char* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<char>((v >> (8 * i)) & 0xffu);
}
void put_f32(char* p, float f) {
  std::uint32_t u;
  static_assert(sizeof(u) == sizeof(f), "float32 expected");
  std::memcpy(&u, &f, sizeof(u));
  put_u32(p, u);
}

// The checks every output goes through before a byte is written.
void validate(const TriangleMesh& mesh, const StlWriteOptions& options) {
  const Eigen::Index nv = mesh.V.rows(), nf = mesh.F.rows();
  if (static_cast<std::uint64_t>(nf) > std::numeric_limits<std::uint32_t>::max()) {
    throw InputError("STL writer: " + std::to_string(nf) +
                     " triangles: binary STL holds at most 4294967295");
  }
  const double float_max_mm = static_cast<double>(std::numeric_limits<float>::max());
  for (Eigen::Index v = 0; v < nv; ++v) {
    for (int k = 0; k < 3; ++k) {
      const double x = mesh.V(v, k);
      if (!std::isfinite(x) || !(std::abs(x * kMmPerM) <= float_max_mm)) {
        std::ostringstream m;
        m << "STL writer: vertex " << v << " coordinate " << "xyz"[k] << " = " << x
          << " m: must be finite and fit a float32 in mm";
        throw InputError(m.str());
      }
    }
  }
  for (Eigen::Index f = 0; f < nf; ++f) {
    for (int k = 0; k < 3; ++k) {
      if (mesh.F(f, k) < 0 || mesh.F(f, k) >= nv) {
        std::ostringstream m;
        m << "STL writer: face " << f << " vertex index " << mesh.F(f, k) << ": must be in [0, "
          << nv << ")";
        throw InputError(m.str());
      }
    }
  }
  if (options.name.find_first_of("\r\n") != std::string::npos)
    throw InputError("STL writer: solid name must not contain a line break");
  if (options.format == StlFormat::binary && options.name.size() > 80)
    throw InputError("STL writer: name of " + std::to_string(options.name.size()) +
                     " bytes: the binary header holds at most 80");
}

// Unit normal of the vertex order (double precision), (0,0,0) for a zero-area triangle.
Eigen::Vector3d face_normal(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c) {
  const Eigen::Vector3d n = (b - a).cross(c - a);
  const double len = n.norm();
  return len > 0.0 && std::isfinite(len) ? Eigen::Vector3d(n / len) : Eigen::Vector3d::Zero();
}

void write_binary(std::ostream& out, const TriangleMesh& mesh, const StlWriteOptions& options) {
  // Header: never starting with "solid" (sniffing readers would take the file for ASCII).
  std::string header = options.name.empty() ? std::string("binary STL written by blue, mm") : options.name;
  if (header.compare(0, 5, "solid") == 0) header = "STL " + header;
  header.resize(80, ' ');
  out.write(header.data(), 80);
  char count[4];
  put_u32(count, static_cast<std::uint32_t>(mesh.F.rows()));
  out.write(count, 4);

  // Triangles, buffered in blocks of 4096 records of 50 bytes.
  constexpr std::size_t kBlock = 4096;
  std::vector<char> buf(kBlock * 50);
  std::size_t used = 0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)).transpose() * kMmPerM,
                          b = mesh.V.row(mesh.F(f, 1)).transpose() * kMmPerM,
                          c = mesh.V.row(mesh.F(f, 2)).transpose() * kMmPerM;
    const Eigen::Vector3d n = face_normal(a, b, c);
    char* p = buf.data() + used * 50;
    const std::array<const Eigen::Vector3d*, 4> rows = {&n, &a, &b, &c};
    for (int r = 0; r < 4; ++r)
      for (int k = 0; k < 3; ++k) put_f32(p + 12 * r + 4 * k, static_cast<float>((*rows[static_cast<std::size_t>(r)])[k]));
    p[48] = p[49] = 0;  // attribute byte count
    if (++used == kBlock) {
      out.write(buf.data(), static_cast<std::streamsize>(used * 50));
      used = 0;
    }
  }
  out.write(buf.data(), static_cast<std::streamsize>(used * 50));
}

void write_ascii(std::ostream& out, const TriangleMesh& mesh, const StlWriteOptions& options) {
  // 9 significant digits give back the float32 a binary file would hold (%.9g round-trips).
  auto num = [](double x) {
    char s[32];
    std::snprintf(s, sizeof s, "%.9g", static_cast<double>(static_cast<float>(x)));
    return std::string(s);
  };
  const std::string name = options.name;
  out << "solid " << name << "\n";
  std::string block;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)).transpose() * kMmPerM,
                          b = mesh.V.row(mesh.F(f, 1)).transpose() * kMmPerM,
                          c = mesh.V.row(mesh.F(f, 2)).transpose() * kMmPerM;
    const Eigen::Vector3d n = face_normal(a, b, c);
    block += "  facet normal " + num(n.x()) + " " + num(n.y()) + " " + num(n.z()) + "\n    outer loop\n";
    for (const Eigen::Vector3d* p : {&a, &b, &c})
      block += "      vertex " + num(p->x()) + " " + num(p->y()) + " " + num(p->z()) + "\n";
    block += "    endloop\n  endfacet\n";
    if (block.size() > (1u << 16)) {
      out << block;
      block.clear();
    }
  }
  out << block << "endsolid " << name << "\n";
}

}  // namespace

void write_stl(std::ostream& out, const TriangleMesh& mesh, const StlWriteOptions& options) {
  validate(mesh, options);
  if (options.format == StlFormat::binary)
    write_binary(out, mesh, options);
  else
    write_ascii(out, mesh, options);
}

std::uint64_t write_stl(const std::filesystem::path& path, const TriangleMesh& mesh,
                        const StlWriteOptions& options) {
  validate(mesh, options);  // refuse before any file is created
  std::uint64_t bytes = 0;
  write_file_atomically(path, [&](std::ostream& out) {
    const auto start = out.tellp();
    write_stl(out, mesh, options);
    bytes = static_cast<std::uint64_t>(out.tellp() - start);
  });
  return bytes;
}

}  // namespace blue::meshes
