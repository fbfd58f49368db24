// PLY reader of our own (Turk's polygon file format; ASCII and binary of either byte order).
// The header is parsed and checked against the file size by check_ply_header
// (format_precheck.cpp); this reads the body element by element, in header order.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include "core/input_error.hpp"
#include "meshes/io/format_precheck.hpp"
#include "meshes/io/reader_common.hpp"

namespace blue::meshes::detail {
namespace {

// A value read from the file, for an error message: whole numbers in full, others in %.6g (a
// float-typed index may hold anything finite, e.g. 1e300, which no integer type can take).
std::string number_text(double v) {
  char s[32];
  if (std::fabs(v) < 1e15 && v == std::floor(v))
    std::snprintf(s, sizeof s, "%.0f", v);
  else
    std::snprintf(s, sizeof s, "%.6g", v);
  return s;
}

// Reads the body's values one at a time, ASCII or binary.
class Body {
 public:
  Body(const std::string& bytes, std::size_t start, const std::string& format, const std::string& path)
      : b_(bytes), pos_(start), ascii_(format == "ascii"), swap_(format == "binary_big_endian"), path_(path) {}

  // Next value of the given type, as a double (integers up to 2^53 are exact).
  double value(char kind, int size, const std::string& where) {
    return ascii_ ? ascii_value(kind, where) : binary_value(kind, size, where);
  }
  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw InputError(path_ + ": PLY " + where + ": " + what);
  }

 private:
  double ascii_value(char kind, const std::string& where) {
    while (pos_ < b_.size() && std::isspace(static_cast<unsigned char>(b_[pos_]))) ++pos_;
    std::size_t e = pos_;
    while (e < b_.size() && !std::isspace(static_cast<unsigned char>(b_[e]))) ++e;
    std::string_view w(b_.data() + pos_, e - pos_);
    pos_ = e;
    if (w.empty()) fail(where, "the file ends before this value (truncated?)");
    if (w.front() == '+') w.remove_prefix(1);
    double v = 0;
    const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
    if (r.ec != std::errc() || r.ptr != w.data() + w.size() || w.empty())
      fail(where, "'" + std::string(w.substr(0, 40)) + "' is not a number");
    if (!std::isfinite(v)) fail(where, "non-finite value (" + std::string(w.substr(0, 40)) + ")");
    if (kind != 'f' && v != std::floor(v)) fail(where, "'" + std::string(w.substr(0, 40)) + "' is not a whole number");
    return v;
  }
  double binary_value(char kind, int size, const std::string& where) {
    if (pos_ + static_cast<std::size_t>(size) > b_.size()) fail(where, "the file ends before this value (truncated?)");
    unsigned char raw[8];
    std::memcpy(raw, b_.data() + pos_, static_cast<std::size_t>(size));
    pos_ += static_cast<std::size_t>(size);
    if (swap_)
      for (int i = 0; i < size / 2; ++i) std::swap(raw[i], raw[size - 1 - i]);
    double v = 0;
    if (kind == 'f') {
      if (size == 4) {
        float f;
        std::memcpy(&f, raw, 4);
        v = f;
      } else {
        std::memcpy(&v, raw, 8);
      }
      if (!std::isfinite(v)) fail(where, "non-finite value");
      return v;
    }
    std::uint64_t u = 0;
    for (int i = size - 1; i >= 0; --i) u = (u << 8) | raw[i];  // little-endian after the swap
    if (kind == 'i' && size < 8 && (u >> (8 * size - 1)) & 1u) return static_cast<double>(static_cast<std::int64_t>(u) - (std::int64_t(1) << (8 * size)));
    if (kind == 'i' && size == 8) return static_cast<double>(static_cast<std::int64_t>(u));
    return static_cast<double>(u);
  }

  const std::string& b_;
  std::size_t pos_;
  bool ascii_, swap_;
  const std::string& path_;
};

}  // namespace

MeshFile read_ply(const std::string& bytes, const std::string& path, double metres_per_unit) {
  const PlyHeader h = check_ply_header(bytes, path);
  MeshFile out;
  MeshFileInfo& info = out.info;
  info.path = path;
  info.format = "PLY";
  Body body(bytes, h.header_bytes, h.format, path);
  std::vector<Eigen::Vector3i> tris;
  std::vector<int> poly;
  bool have_vertices = false;
  for (const PlyElement& el : h.elements) {
    const bool is_vertex = el.name == "vertex", is_face = el.name == "face";
    int xyz[3] = {-1, -1, -1};
    int index_list = -1;
    for (std::size_t p = 0; p < el.properties.size(); ++p) {
      const PlyProperty& pr = el.properties[p];
      if (is_vertex && !pr.list)
        for (int c = 0; c < 3; ++c)
          if (pr.name == std::string(1, char('x' + c))) xyz[c] = static_cast<int>(p);
      if (is_face && pr.list && (pr.name == "vertex_indices" || pr.name == "vertex_index" || index_list < 0))
        index_list = static_cast<int>(p);
    }
    if (is_vertex) {
      out.mesh.V.resize(static_cast<Eigen::Index>(el.count), 3);
      have_vertices = true;
    }
    if (is_face && !have_vertices) body.fail("element 'face'", "comes before element 'vertex'");
    const std::uint64_t nv = static_cast<std::uint64_t>(out.mesh.V.rows());
    for (std::uint64_t i = 0; i < el.count; ++i) {
      poly.clear();
      for (std::size_t p = 0; p < el.properties.size(); ++p) {
        const PlyProperty& pr = el.properties[p];
        const std::string where = el.name + " " + std::to_string(i) + " property '" + pr.name + "'";
        if (!pr.list) {
          const double v = body.value(pr.kind, pr.size, where);
          if (is_vertex)
            for (int c = 0; c < 3; ++c)
              if (xyz[c] == static_cast<int>(p)) out.mesh.V(static_cast<Eigen::Index>(i), c) = v * metres_per_unit;
          continue;
        }
        const double n = body.value(pr.count_kind, pr.count_size, where + " (list count)");
        if (n < 0 || n > 1e6) body.fail(where, "list count " + number_text(n) + " is outside 0..1000000");
        if (n != std::floor(n)) body.fail(where, "list count " + number_text(n) + " is not a whole number");
        const bool indices = is_face && static_cast<int>(p) == index_list;
        for (int k = 0; k < static_cast<int>(n); ++k) {
          const double v = body.value(pr.kind, pr.size, where + " item " + std::to_string(k));
          if (!indices) continue;
          if (v < 0 || v >= static_cast<double>(nv))
            body.fail(where, "vertex index " + number_text(v) + " is outside 0.." + std::to_string(nv == 0 ? 0 : nv - 1));
          if (v != std::floor(v)) body.fail(where, "vertex index " + number_text(v) + " is not a whole number");
          poly.push_back(static_cast<int>(v));
        }
      }
      if (is_face) add_polygon_fan(out.mesh.V, poly, tris, info);
    }
  }
  info.notes.push_back("PLY " + h.format + ": " + std::to_string(h.vertices) + " vertices, " + std::to_string(h.faces) + " faces");
  finish_polygon_mesh(out, tris);
  return out;
}

}  // namespace blue::meshes::detail
