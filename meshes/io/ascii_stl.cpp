// ASCII STL reader of our own (the grammar of the STL format as 3D Systems defined it, 1989):
//   solid [name]
//     facet normal ni nj nk
//       outer loop
//         vertex x y z      (three times)
//       endloop
//     endfacet              (any number of facets)
//   endsolid [name]         (several solids may follow each other; they are concatenated)
// Keywords are case-insensitive, whitespace is free. Numbers are read with std::from_chars
// (locale-independent); NaN and infinities are refused, as is any token out of place, with the
// line number. Corners with bit-identical coordinates are welded as in the binary reader.
#include <array>
#include <cctype>
#include <charconv>
#include <cstring>
#include <cmath>
#include <string>
#include <string_view>

#include "core/input_error.hpp"
#include "meshes/io/read_mesh.hpp"
#include "meshes/io/reader_common.hpp"

namespace blue::meshes {
namespace {

// Splits the text into whitespace-separated tokens, counting lines.
class Tokens {
 public:
  Tokens(const std::string& text, const std::string& name) : s_(text), name_(name) {}
  // Next token, or an empty view at the end of the text.
  std::string_view next() {
    while (i_ < s_.size() && is_space(s_[i_])) {
      if (s_[i_] == '\n') ++line_;
      ++i_;
    }
    const std::size_t b = i_;
    while (i_ < s_.size() && !is_space(s_[i_])) ++i_;
    return std::string_view(s_).substr(b, i_ - b);
  }
  // The rest of the current line (a solid's name), trimmed.
  std::string_view rest_of_line() {
    const std::size_t b = i_;
    while (i_ < s_.size() && s_[i_] != '\n') ++i_;
    std::string_view r = std::string_view(s_).substr(b, i_ - b);
    while (!r.empty() && is_space(r.front())) r.remove_prefix(1);
    while (!r.empty() && is_space(r.back())) r.remove_suffix(1);
    return r;
  }
  std::size_t line() const { return line_; }
  // Throws InputError "<file>:<line>: ASCII STL: <what>"; when the text ends right there, says so.
  [[noreturn]] void fail(const std::string& what) const {
    std::size_t j = i_;
    while (j < s_.size() && is_space(s_[j])) ++j;
    const bool at_end = j >= s_.size();
    throw InputError(name_ + ":" + std::to_string(line_) + ": ASCII STL: " + what +
                     (at_end && what.find("endsolid") == std::string::npos
                          ? "; the file ends there, without a final 'endsolid' (truncated file?)"
                          : ""));
  }
  // Reads the keyword `want` (case-insensitive) or fails naming what was found instead.
  void expect(std::string_view want, const char* context) {
    const std::string_view t = next();
    if (!iequals(t, want))
      fail("expected '" + std::string(want) + "' " + context + ", found " + shown(t));
  }
  double number(const char* what) {
    std::string_view t = next();
    if (t.empty()) fail(std::string("expected a number for ") + what + ", found the end of the file (truncated?)");
    std::string_view u = t;
    if (u.front() == '+') u.remove_prefix(1);
    double v = 0.0;
    const auto r = std::from_chars(u.data(), u.data() + u.size(), v);
    if (r.ec == std::errc::result_out_of_range) fail(std::string(what) + " '" + std::string(t) + "' is out of the range of a double");
    if (r.ec != std::errc() || r.ptr != u.data() + u.size())
      fail(std::string("expected a number for ") + what + ", found " + shown(t));
    if (!std::isfinite(v)) fail(std::string(what) + " is a non-finite coordinate (" + std::string(t) + ")");
    return v;
  }
  static bool iequals(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (std::size_t k = 0; k < a.size(); ++k)
      if (std::tolower(static_cast<unsigned char>(a[k])) != std::tolower(static_cast<unsigned char>(b[k]))) return false;
    return true;
  }
  static std::string shown(std::string_view t) {
    if (t.empty()) return "the end of the file (truncated?)";
    std::string s = "'";
    for (std::size_t k = 0; k < t.size() && k < 40; ++k)
      s += std::isprint(static_cast<unsigned char>(t[k])) ? t[k] : '?';
    return s + (t.size() > 40 ? "...'" : "'");
  }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }
  const std::string& s_;
  const std::string& name_;
  std::size_t i_ = 0;
  std::size_t line_ = 1;
};

}  // namespace

MeshFile read_ascii_stl(const std::string& text, const std::string& name, LengthUnit unit, const std::string& object) {
  MeshFile out = detail::new_mesh_file(name, "ASCII STL", unit);
  MeshFileInfo& info = out.info;
  // A facet takes at least ~60 characters; reserve from that (no allocation from a count).
  const std::size_t guess = text.size() / 60 + 1;
  detail::VertexWelder<std::uint64_t> weld(guess / 2 + 16);
  std::vector<std::array<int, 3>> tris;
  tris.reserve(guess);
  Tokens tok(text, name);
  bool matched = false;
  std::string_view t = tok.next();
  if (!Tokens::iequals(t, "solid")) tok.fail("must start with 'solid', found " + Tokens::shown(t));
  while (true) {
    const std::string solid_name(tok.rest_of_line());
    const bool keep = object.empty() || object == solid_name;
    matched = matched || keep;
    std::size_t in_solid = 0;
    while (true) {
      t = tok.next();
      if (Tokens::iequals(t, "endsolid")) break;
      if (!Tokens::iequals(t, "facet")) {
        if (t.empty()) tok.fail("no 'endsolid' at the end of solid '" + solid_name + "' (truncated file?)");
        tok.fail("expected 'facet' or 'endsolid', found " + Tokens::shown(t));
      }
      tok.expect("normal", "after 'facet'");
      const std::size_t facet = tris.size();
      const std::string which = "facet " + std::to_string(facet);
      double n[3];
      for (double& c : n) c = tok.number((which + " normal").c_str());
      tok.expect("outer", ("in " + which).c_str());
      tok.expect("loop", ("after 'outer' in " + which).c_str());
      double p[3][3];
      for (int k = 0; k < 3; ++k) {
        const std::string_view v = tok.next();
        if (Tokens::iequals(v, "endloop"))
          tok.fail(which + " has " + std::to_string(k) + " vertices; an STL facet is a triangle (3)");
        if (!Tokens::iequals(v, "vertex")) tok.fail("expected 'vertex' in " + which + ", found " + Tokens::shown(v));
        for (int c = 0; c < 3; ++c) p[k][c] = tok.number((which + " vertex").c_str());
      }
      t = tok.next();
      if (Tokens::iequals(t, "vertex")) tok.fail(which + " has more than 3 vertices; an STL facet is a triangle");
      if (!Tokens::iequals(t, "endloop")) tok.fail("expected 'endloop' in " + which + ", found " + Tokens::shown(t));
      tok.expect("endfacet", ("closing " + which).c_str());
      ++in_solid;
      if (!keep) continue;
      std::array<int, 3> f{};
      for (int k = 0; k < 3; ++k)
        f[k] = weld.insert({detail::double_key(p[k][0]), detail::double_key(p[k][1]), detail::double_key(p[k][2])});
      tris.push_back(f);
      if (tris.size() >= kMaxMeshTriangles)
        tok.fail("more than the limit of " + std::to_string(kMaxMeshTriangles) + " facets for one mesh");
      // Stored normal vs the vertex order, as for binary STL.
      const double ux = p[1][0] - p[0][0], uy = p[1][1] - p[0][1], uz = p[1][2] - p[0][2];
      const double vx = p[2][0] - p[0][0], vy = p[2][1] - p[0][1], vz = p[2][2] - p[0][2];
      const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
      if (n[0] == 0.0 && n[1] == 0.0 && n[2] == 0.0) ++info.zero_stored_normals;
      else if (cx * n[0] + cy * n[1] + cz * n[2] < 0.0) ++info.normal_mismatches;
    }
    tok.rest_of_line();  // the optional name after endsolid
    info.objects.push_back((solid_name.empty() ? std::string("(unnamed)") : solid_name) + ": " +
                           std::to_string(in_solid) + " triangles");
    t = tok.next();
    if (t.empty()) break;
    if (!Tokens::iequals(t, "solid")) tok.fail("expected 'solid' or the end of the file after 'endsolid', found " + Tokens::shown(t));
  }
  if (!matched) {
    std::string list;
    for (const auto& o : info.objects) list += (list.empty() ? "" : "; ") + o;
    throw InputError(name + ": no solid named '" + object + "' (solids: " + list + ")");
  }
  if (tris.empty()) throw InputError(name + ": ASCII STL with no facets: nothing to read");

  const auto& keys = weld.keys();
  const double s = info.metres_per_unit;
  out.mesh.V.resize(static_cast<Eigen::Index>(keys.size()), 3);
  for (std::size_t i = 0; i < keys.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      double v;
      std::memcpy(&v, &keys[i][static_cast<std::size_t>(c)], 8);
      out.mesh.V(static_cast<Eigen::Index>(i), c) = v * s;
    }
  out.mesh.F.resize(static_cast<Eigen::Index>(tris.size()), 3);
  for (std::size_t i = 0; i < tris.size(); ++i)
    for (int c = 0; c < 3; ++c) out.mesh.F(static_cast<Eigen::Index>(i), c) = tris[i][static_cast<std::size_t>(c)];
  info.triangles = tris.size();
  info.file_vertices = 3 * tris.size();
  info.merged_vertices = 3 * tris.size() - keys.size();
  info.notes.push_back("merged " + std::to_string(info.merged_vertices) + " bit-identical corner copies into " +
                       std::to_string(keys.size()) + " vertices");
  if (info.objects.size() > 1)
    info.notes.push_back(std::to_string(info.objects.size()) + " solids in the file" +
                         (object.empty() ? ", all concatenated: select one with the object option" : ", kept '" + object + "'"));
  if (info.normal_mismatches)
    info.notes.push_back(std::to_string(info.normal_mismatches) + " stored normals point against the vertex order (vertex order used)");
  if (info.zero_stored_normals)
    info.notes.push_back(std::to_string(info.zero_stored_normals) + " stored normals are (0,0,0)");
  return out;
}

}  // namespace blue::meshes
