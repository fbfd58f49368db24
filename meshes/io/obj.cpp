// Wavefront OBJ reader of our own (geometry statements of the OBJ format as Wavefront's
// "Object Files (.obj)" appendix defines them): assimp 5.2's OBJ importer leaked on malformed
// files (tools/fuzz/crashes/mesh/leak-assimp-obj-*). Read:
//   v x y z [...]        vertex (numbers after the third, colours or w, are ignored)
//   f a b c [...]        face; each corner `v`, `v/vt`, `v//vn` or `v/vt/vn`, 1-based, or
//                        negative = counted back from the latest vertex; polygons split as fans
//   o name / g name      the object (o, else the group) that the following faces belong to
//   l, p                 lines and points: no area, dropped and counted
// Everything else (vt, vn, vp, mtllib, usemtl, s, comments, free-form statements) is skipped;
// free-form geometry (curv, surf) is counted in a note, since it is not read.
#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "core/input_error.hpp"
#include "meshes/io/read_mesh.hpp"
#include "meshes/io/reader_common.hpp"

namespace blue::meshes {
namespace {

std::string_view next_word(std::string_view& l) {
  while (!l.empty() && (l.front() == ' ' || l.front() == '\t' || l.front() == '\r')) l.remove_prefix(1);
  std::size_t n = 0;
  while (n < l.size() && l[n] != ' ' && l[n] != '\t' && l[n] != '\r') ++n;
  const std::string_view w = l.substr(0, n);
  l.remove_prefix(n);
  return w;
}

bool to_double(std::string_view w, double& v) {
  if (!w.empty() && w.front() == '+') w.remove_prefix(1);
  const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
  return !w.empty() && r.ec == std::errc() && r.ptr == w.data() + w.size();
}

bool to_long(std::string_view w, long long& v) {
  if (!w.empty() && w.front() == '+') w.remove_prefix(1);
  const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
  return !w.empty() && r.ec == std::errc() && r.ptr == w.data() + w.size();
}

}  // namespace

MeshFile read_obj(const std::string& text, const std::string& name, LengthUnit unit, const std::string& object) {
  MeshFile out = detail::new_mesh_file(name, "OBJ", unit);
  MeshFileInfo& info = out.info;
  auto fail = [&](std::size_t line, const std::string& what) {
    throw InputError(name + ":" + std::to_string(line) + ": OBJ: " + what);
  };
  std::vector<Eigen::Vector3d> verts;
  verts.reserve(text.size() / 40 + 1);
  std::vector<Eigen::Vector3i> tris;         // indices into verts
  std::vector<std::string> names;            // objects, in order of appearance
  std::map<std::string, std::size_t> count;  // triangles per object
  std::string current = "(unnamed)", current_o, current_g;
  bool keep = object.empty();
  bool matched = object.empty();
  std::size_t freeform = 0;
  std::vector<int> poly;
  std::size_t pos = 0, line_no = 0;
  Vertices polyV;  // the corners of one polygon, for add_polygon_fan
  auto set_object = [&](const std::string& o, const std::string& g) {
    current = !o.empty() ? o : !g.empty() ? g : "(unnamed)";
    keep = object.empty() || object == o || object == g;
    matched = matched || keep;
  };
  while (pos < text.size()) {
    ++line_no;
    const std::size_t nl = text.find('\n', pos);
    std::string_view l(text.data() + pos, (nl == std::string::npos ? text.size() : nl) - pos);
    pos = nl == std::string::npos ? text.size() : nl + 1;
    const std::size_t hash = l.find('#');
    if (hash != std::string_view::npos) l = l.substr(0, hash);
    const std::string_view key = next_word(l);
    if (key.empty()) continue;
    if (!l.empty() && l.back() == '\\') fail(line_no, "line continuations ('\\' at the end of a line) are not read");
    if (key == "v") {
      Eigen::Vector3d p;
      for (int c = 0; c < 3; ++c) {
        const std::string_view w = next_word(l);
        double x = 0;
        if (!to_double(w, x)) fail(line_no, "vertex " + std::to_string(verts.size() + 1) + ": expected 3 coordinates, found '" + std::string(w.substr(0, 40)) + "'");
        if (!std::isfinite(x)) fail(line_no, "vertex " + std::to_string(verts.size() + 1) + " has a non-finite coordinate (" + std::string(w.substr(0, 40)) + ")");
        p[c] = x;
      }
      verts.push_back(p);
    } else if (key == "f" || key == "l" || key == "p") {
      poly.clear();
      for (std::string_view w = next_word(l); !w.empty(); w = next_word(l)) {
        const std::string_view vi = w.substr(0, w.find('/'));
        long long i = 0;
        if (!to_long(vi, i) || i == 0)
          fail(line_no, "'" + std::string(key) + "' corner '" + std::string(w.substr(0, 40)) + "' is not a vertex index (1-based, or negative)");
        const long long n = static_cast<long long>(verts.size());
        const long long k = i > 0 ? i - 1 : n + i;
        if (k < 0 || k >= n)
          fail(line_no, "'" + std::string(key) + "' uses vertex " + std::to_string(i) + " but " + std::to_string(n) + " vertices are defined so far");
        poly.push_back(static_cast<int>(k));
      }
      if (key != "f" || poly.size() < 3) {
        if (poly.empty()) fail(line_no, "'" + std::string(key) + "' without vertices");
        ++info.dropped_points_lines;
        continue;
      }
      if (std::find(names.begin(), names.end(), current) == names.end()) names.push_back(current);
      const std::size_t before = tris.size();
      if (keep) {
        polyV.resize(static_cast<Eigen::Index>(poly.size()), 3);
        std::vector<int> local(poly.size());
        for (std::size_t c = 0; c < poly.size(); ++c) {
          polyV.row(static_cast<Eigen::Index>(c)) = verts[static_cast<std::size_t>(poly[c])].transpose();
          local[c] = static_cast<int>(c);
        }
        std::vector<Eigen::Vector3i> t;
        detail::add_polygon_fan(polyV, local, t, info);
        for (const auto& tri : t) tris.emplace_back(poly[tri[0]], poly[tri[1]], poly[tri[2]]);
        count[current] += tris.size() - before;
      } else {
        count[current] += poly.size() - 2;
      }
      if (tris.size() > 500000000u) fail(line_no, "more than 500 million triangles");
    } else if (key == "o") {
      current_o = std::string(l.substr(l.find_first_not_of(" \t") == std::string_view::npos ? l.size() : l.find_first_not_of(" \t")));
      while (!current_o.empty() && (current_o.back() == ' ' || current_o.back() == '\r' || current_o.back() == '\t')) current_o.pop_back();
      current_g.clear();
      set_object(current_o, current_g);
    } else if (key == "g") {
      current_g = std::string(next_word(l));
      set_object(current_o, current_g);
    } else if (key == "curv" || key == "curv2" || key == "surf") {
      ++freeform;
    }
  }
  for (const auto& n : names) info.objects.push_back(n + ": " + std::to_string(count[n]) + " triangles");
  if (!matched) {
    std::string list;
    for (const auto& o : info.objects) list += (list.empty() ? "" : "; ") + o;
    throw InputError(name + ": no object named '" + object + "' (objects: " + list + ")");
  }
  // Keep only the vertices the kept faces use, in file order.
  std::vector<int> remap(verts.size(), -1);
  for (const auto& t : tris)
    for (int c = 0; c < 3; ++c) remap[static_cast<std::size_t>(t[c])] = 0;
  int used = 0;
  for (int& r : remap)
    if (r == 0) r = used++;
  const double s = info.metres_per_unit;
  out.mesh.V.resize(used, 3);
  for (std::size_t i = 0; i < verts.size(); ++i)
    if (remap[i] >= 0) out.mesh.V.row(remap[i]) = verts[i].transpose() * s;
  for (auto& t : tris)
    for (int c = 0; c < 3; ++c) t[c] = remap[static_cast<std::size_t>(t[c])];
  detail::finish_polygon_mesh(out, tris);
  if (names.size() > 1)
    info.notes.push_back(std::to_string(names.size()) + " objects in the file (" + [&] {
      std::string list;
      for (const auto& o : info.objects) list += (list.empty() ? "" : "; ") + o;
      return list;
    }() + ")" + (object.empty() ? ", all concatenated: select one with the object option" : ", kept '" + object + "'"));
  if (freeform) info.notes.push_back("skipped " + std::to_string(freeform) + " free-form curves/surfaces (not read)");
  return out;
}

}  // namespace blue::meshes
