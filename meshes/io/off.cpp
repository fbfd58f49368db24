// OFF reader of our own (Geomview's Object File Format): assimp 5.2's OFF importer read out of
// bounds on malformed files (tools/fuzz/crashes/mesh/segv-assimp-off-*). Grammar accepted:
//   OFF                      (the keyword, alone on its line; optional in Geomview, required here)
//   nv nf ne                 (vertex, face and edge counts; ne is ignored)
//   x y z                    (nv lines; anything after the third number is ignored: colours)
//   k i0 i1 ... i(k-1)       (nf lines, 0-based vertex indices; anything after them is ignored)
// '#' starts a comment to the end of the line; blank lines are skipped. Faces with more than
// three corners are split as fans from their first corner (counted, and the non-planar ones
// counted separately); faces with fewer than three are dropped and counted.
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "core/input_error.hpp"
#include "meshes/io/reader_common.hpp"
#include "meshes/io/read_mesh.hpp"

namespace blue::meshes {
namespace {

class Lines {
 public:
  Lines(const std::string& text, const std::string& name) : s_(text), name_(name) {}
  // Next non-blank, non-comment line (comment stripped); false at the end.
  bool next(std::string_view& line) {
    while (pos_ < s_.size()) {
      ++line_;
      const std::size_t nl = s_.find('\n', pos_);
      const std::size_t end = nl == std::string::npos ? s_.size() : nl;
      std::string_view l = std::string_view(s_).substr(pos_, end - pos_);
      pos_ = nl == std::string::npos ? s_.size() : nl + 1;
      const std::size_t hash = l.find('#');
      if (hash != std::string_view::npos) l = l.substr(0, hash);
      while (!l.empty() && std::isspace(static_cast<unsigned char>(l.front()))) l.remove_prefix(1);
      while (!l.empty() && std::isspace(static_cast<unsigned char>(l.back()))) l.remove_suffix(1);
      if (!l.empty()) {
        line = l;
        return true;
      }
    }
    return false;
  }
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(name_ + ":" + std::to_string(line_) + ": OFF: " + what);
  }

 private:
  const std::string& s_;
  const std::string& name_;
  std::size_t pos_ = 0, line_ = 0;
};

// Splits off the next whitespace-separated word of `l`.
std::string_view word(std::string_view& l) {
  while (!l.empty() && std::isspace(static_cast<unsigned char>(l.front()))) l.remove_prefix(1);
  std::size_t n = 0;
  while (n < l.size() && !std::isspace(static_cast<unsigned char>(l[n]))) ++n;
  const std::string_view w = l.substr(0, n);
  l.remove_prefix(n);
  return w;
}

template <class T>
bool parse(std::string_view w, T& v) {
  if (!w.empty() && w.front() == '+') w.remove_prefix(1);
  const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
  return !w.empty() && r.ec == std::errc() && r.ptr == w.data() + w.size();
}

}  // namespace

MeshFile read_off(const std::string& text, const std::string& name, LengthUnit unit) {
  MeshFile out = detail::new_mesh_file(name, "OFF", unit);
  MeshFileInfo& info = out.info;
  Lines lines(text, name);
  std::string_view l;
  if (!lines.next(l) || l != "OFF")
    lines.fail("the first line must be 'OFF' (variants with colours, normals or texture coordinates are not read)");
  if (!lines.next(l)) lines.fail("no counts line 'nv nf ne' (truncated file?)");
  std::uint64_t nv = 0, nf = 0, ne = 0;
  {
    const auto a = word(l), b = word(l), c = word(l);
    if (!parse(a, nv) || !parse(b, nf) || (!c.empty() && !parse(c, ne)) || !word(l).empty())
      lines.fail("expected the counts 'nv nf ne' as whole numbers, found '" + std::string(a) + " " + std::string(b) + " " + std::string(c) + "'");
  }
  // A vertex line takes at least 6 characters ("0 0 0\n"), a face line 8: refuse counts the
  // text cannot hold before reserving anything.
  if (nv > text.size() / 6 || nf > text.size() / 8)
    lines.fail("the counts say " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
               " faces, more than the file's " + std::to_string(text.size()) + " bytes can hold (truncated, or corrupt counts)");
  if (nv == 0 || nf == 0) lines.fail("no vertices or no faces: nothing to read");
  const double s = info.metres_per_unit;
  out.mesh.V.resize(static_cast<Eigen::Index>(nv), 3);
  for (std::uint64_t v = 0; v < nv; ++v) {
    if (!lines.next(l)) lines.fail("the file ends after " + std::to_string(v) + " of " + std::to_string(nv) + " vertices (truncated?)");
    for (int c = 0; c < 3; ++c) {
      const std::string_view w = word(l);
      double x = 0;
      if (!parse(w, x)) lines.fail("vertex " + std::to_string(v) + ": expected 3 coordinates, found '" + std::string(w) + "'");
      if (!std::isfinite(x)) lines.fail("vertex " + std::to_string(v) + " has a non-finite coordinate (" + std::string(w) + ")");
      out.mesh.V(static_cast<Eigen::Index>(v), c) = x * s;
    }
  }
  std::vector<Eigen::Vector3i> tris;
  tris.reserve(static_cast<std::size_t>(nf));
  std::vector<int> poly;
  for (std::uint64_t f = 0; f < nf; ++f) {
    if (!lines.next(l)) lines.fail("the file ends after " + std::to_string(f) + " of " + std::to_string(nf) + " faces (truncated?)");
    std::uint64_t k = 0;
    const std::string_view kw = word(l);
    if (!parse(kw, k)) lines.fail("face " + std::to_string(f) + ": expected its corner count, found '" + std::string(kw) + "'");
    if (k > nv) lines.fail("face " + std::to_string(f) + " has " + std::to_string(k) + " corners, more than the " + std::to_string(nv) + " vertices");
    poly.clear();
    for (std::uint64_t c = 0; c < k; ++c) {
      const std::string_view w = word(l);
      std::uint64_t i = 0;
      if (!parse(w, i)) lines.fail("face " + std::to_string(f) + ": expected " + std::to_string(k) + " vertex indices, found '" + std::string(w) + "'");
      if (i >= nv) lines.fail("face " + std::to_string(f) + " uses vertex " + std::to_string(i) + " of " + std::to_string(nv) + " (indices start at 0)");
      poly.push_back(static_cast<int>(i));
    }
    detail::add_polygon_fan(out.mesh.V, poly, tris, info);
  }
  detail::finish_polygon_mesh(out, tris);
  return out;
}

}  // namespace blue::meshes
