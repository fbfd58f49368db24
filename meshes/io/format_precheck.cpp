// Pre-checks of PLY headers and 3MF packages before assimp sees them: see format_precheck.hpp.
#include "meshes/io/format_precheck.hpp"

#include <minizip/unzip.h>

#include <cctype>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "analysis/input_error.hpp"

namespace blue::meshes::detail {
namespace {

// Bytes of one PLY scalar type, 0 if the name is not a PLY type.
int ply_type_size(const std::string& t) {
  static const std::map<std::string, int> sizes = {
      {"char", 1},   {"uchar", 1},  {"int8", 1},    {"uint8", 1},   {"short", 2},   {"ushort", 2},
      {"int16", 2},  {"uint16", 2}, {"int", 4},     {"uint", 4},    {"int32", 4},   {"uint32", 4},
      {"float", 4},  {"float32", 4}, {"double", 8}, {"float64", 8}};
  const auto it = sizes.find(t);
  return it == sizes.end() ? 0 : it->second;
}

std::vector<std::string> words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> w;
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

}  // namespace

PlyHeader check_ply_header(const std::string& bytes, const std::string& path) {
  PlyHeader h;
  std::size_t pos = 0, line_no = 0;
  auto fail = [&](const std::string& what) -> void {
    throw InputError(path + ": PLY header line " + std::to_string(line_no) + ": " + what);
  };
  // Reads the next header line (without its LF / CR LF); false at the end of the bytes.
  auto next_line = [&](std::string& line, bool& had_break) {
    if (pos >= bytes.size()) return false;
    ++line_no;
    const std::size_t nl = bytes.find('\n', pos);
    const std::size_t end = nl == std::string::npos ? bytes.size() : nl;
    if (end - pos > 4096) fail("longer than 4096 characters (not a PLY header?)");
    line = bytes.substr(pos, end - pos);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find('\r') != std::string::npos || line.find('\0') != std::string::npos)
      fail("contains a carriage return or NUL inside the line");
    had_break = nl != std::string::npos;
    pos = nl == std::string::npos ? bytes.size() : nl + 1;
    return true;
  };
  struct Element {
    std::string name;
    std::uint64_t count = 0;
    std::uint64_t min_bytes = 0;  // per instance
    std::vector<std::string> scalars;
    bool has_list = false;
  };
  std::vector<Element> elements;
  auto kind_of = [](const std::string& t) {
    if (t == "float" || t == "float32" || t == "double" || t == "float64") return 'f';
    return t[0] == 'u' ? 'u' : 'i';
  };
  std::string line;
  bool br = false;
  if (!next_line(line, br) || line != "ply") fail("the file must start with a line 'ply'");
  if (!next_line(line, br)) fail("no 'format' line (truncated header)");
  {
    const auto w = words(line);
    if (w.size() != 3 || w[0] != "format" ||
        (w[1] != "ascii" && w[1] != "binary_little_endian" && w[1] != "binary_big_endian") || w[2] != "1.0")
      fail("expected 'format ascii|binary_little_endian|binary_big_endian 1.0', found '" + line + "'");
    h.format = w[1];
  }
  const bool ascii = h.format == "ascii";
  bool ended = false;
  while (next_line(line, br)) {
    const auto w = words(line);
    if (w.empty()) fail("empty line inside the header");
    if (w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      if (w.size() != 1 || line != "end_header") fail("'end_header' must stand alone on its line");
      if (!br) fail("'end_header' is not followed by a line break (truncated file?)");
      ended = true;
      break;
    }
    if (w[0] == "element") {
      if (w.size() != 3) fail("expected 'element <name> <count>', found '" + line + "'");
      Element e;
      e.name = w[1];
      if (w[2].empty() || w[2].size() > 12 || w[2].find_first_not_of("0123456789") != std::string::npos)
        fail("element '" + w[1] + "' count '" + w[2] + "' is not a whole number below 10^12");
      e.count = std::stoull(w[2]);
      elements.push_back(e);
      h.elements.push_back({e.name, e.count, {}});
      continue;
    }
    if (w[0] == "property") {
      if (elements.empty()) fail("'property' before any 'element'");
      Element& e = elements.back();
      if (w.size() == 5 && w[1] == "list") {
        const int cs = ply_type_size(w[2]);
        if (!cs || !ply_type_size(w[3])) fail("unknown type in '" + line + "'");
        if (w[2] == "float" || w[2] == "float32" || w[2] == "double" || w[2] == "float64")
          fail("a list count must have an integer type, found '" + w[2] + "'");
        e.min_bytes += ascii ? 2 : static_cast<std::uint64_t>(cs);
        e.has_list = true;
        PlyProperty p;
        p.name = w[4];
        p.list = true;
        p.count_kind = kind_of(w[2]);
        p.count_size = cs;
        p.kind = kind_of(w[3]);
        p.size = ply_type_size(w[3]);
        h.elements.back().properties.push_back(p);
        continue;
      }
      if (w.size() != 3) fail("expected 'property <type> <name>' or 'property list <type> <type> <name>', found '" + line + "'");
      const int s = ply_type_size(w[1]);
      if (!s) fail("unknown property type '" + w[1] + "'");
      e.min_bytes += ascii ? 2 : static_cast<std::uint64_t>(s);
      e.scalars.push_back(w[2]);
      PlyProperty p;
      p.name = w[2];
      p.kind = kind_of(w[1]);
      p.size = s;
      h.elements.back().properties.push_back(p);
      continue;
    }
    fail("unknown header keyword '" + w[0] + "' (expected comment, obj_info, element, property or end_header)");
  }
  if (!ended) fail("no 'end_header' line (truncated file?)");
  h.header_bytes = pos;
  bool have_vertex = false, have_face = false;
  long double need = 0;
  for (const Element& e : elements) {
    if (e.min_bytes == 0 && e.count > 0) {
      line_no = 0;
      throw InputError(path + ": PLY element '" + e.name + "' has " + std::to_string(e.count) + " instances but no properties");
    }
    need += static_cast<long double>(e.count) * static_cast<long double>(e.min_bytes);
    if (e.name == "vertex") {
      have_vertex = true;
      h.vertices = e.count;
      for (const char* c : {"x", "y", "z"}) {
        bool found = false;
        for (const auto& s : e.scalars) found = found || s == c;
        if (!found) throw InputError(path + ": PLY element 'vertex' has no property '" + std::string(c) + "'");
      }
    }
    if (e.name == "face") {
      have_face = true;
      h.faces = e.count;
      if (!e.has_list) throw InputError(path + ": PLY element 'face' has no list property (vertex_indices)");
    }
  }
  if (!have_vertex) throw InputError(path + ": PLY header has no 'element vertex'");
  if (!have_face) throw InputError(path + ": PLY header has no 'element face': no triangles (a point cloud?)");
  const long double body = static_cast<long double>(bytes.size() - pos) + (ascii ? 1 : 0);
  if (need > body) {
    std::ostringstream m;
    m << path << ": PLY header declares " << h.vertices << " vertices and " << h.faces
      << " faces, which need at least " << static_cast<unsigned long long>(need) << " bytes after the header, but the file has "
      << (bytes.size() - pos) << " (truncated file, or corrupt counts)";
    throw InputError(m.str());
  }
  return h;
}

void check_3mf_package(const std::string& path, std::uint64_t max_expanded_bytes) {
  auto fail = [&](const std::string& what) { throw InputError(path + ": 3MF package: " + what); };
  unzFile z = unzOpen64(path.c_str());
  if (!z) fail("not a zip archive (a 3MF file is a zip package)");
  struct Closer {
    unzFile z;
    ~Closer() { unzClose(z); }
  } closer{z};
  std::set<std::string> parts;  // names of the non-empty parts
  std::string rels;
  bool have_rels = false;
  std::uint64_t expanded = 0;
  std::vector<char> buf(1 << 16);
  int rc = unzGoToFirstFile(z);
  if (rc != UNZ_OK) fail("empty or unreadable zip directory");
  for (; rc == UNZ_OK; rc = unzGoToNextFile(z)) {
    char name[512];
    unz_file_info64 fi;
    if (unzGetCurrentFileInfo64(z, &fi, name, sizeof name, nullptr, 0, nullptr, 0) != UNZ_OK)
      fail("unreadable zip directory entry");
    if (fi.size_filename >= 256) fail("a part name has " + std::to_string(fi.size_filename) + " characters (at most 255)");
    const std::string n(name, fi.size_filename);
    if (n.find('\0') != std::string::npos || n.find('\\') != std::string::npos || n.rfind("./", 0) == 0 ||
        n.rfind("/", 0) == 0 || n.rfind(".", 0) == 0 || n.find("/../") != std::string::npos)
      fail("part name '" + n + "' is not a plain path (no \\, leading . or /, or /../)");
    if (unzOpenCurrentFile(z) != UNZ_OK) fail("part '" + n + "' cannot be opened (unsupported compression?)");
    std::uint64_t got = 0;
    while (true) {
      const int k = unzReadCurrentFile(z, buf.data(), static_cast<unsigned>(buf.size()));
      if (k < 0) {
        unzCloseCurrentFile(z);
        fail("part '" + n + "' cannot be decompressed (corrupt data, zip error " + std::to_string(k) + ")");
      }
      if (k == 0) break;
      got += static_cast<std::uint64_t>(k);
      expanded += static_cast<std::uint64_t>(k);
      if (expanded > max_expanded_bytes) {
        unzCloseCurrentFile(z);
        fail("expands to more than " + std::to_string(max_expanded_bytes >> 20) + " MiB (refused: a zip bomb?)");
      }
      if (n == "_rels/.rels") {
        if (rels.size() + static_cast<std::size_t>(k) > (1u << 20)) fail("_rels/.rels is larger than 1 MiB");
        rels.append(buf.data(), static_cast<std::size_t>(k));
      }
    }
    const int crc = unzCloseCurrentFile(z);
    if (crc == UNZ_CRCERROR) fail("part '" + n + "' fails its CRC-32 check (corrupt package)");
    if (crc != UNZ_OK) fail("part '" + n + "' cannot be read to its end (zip error " + std::to_string(crc) + ")");
    if (got != fi.uncompressed_size)
      fail("part '" + n + "' holds " + std::to_string(got) + " bytes but its directory entry says " +
           std::to_string(fi.uncompressed_size));
    if (n == "_rels/.rels") have_rels = true;
    if (got > 0) parts.insert(n);
  }
  if (rc != UNZ_END_OF_LIST_OF_FILE) fail("zip directory ends early (corrupt package)");
  if (!have_rels) fail("no _rels/.rels part (the package's root relationships)");
  // Every start-part relationship (outside XML comments) must target a non-empty part.
  std::string text;
  for (std::size_t i = 0; i < rels.size();) {
    const std::size_t c = rels.find("<!--", i);
    if (c == std::string::npos) {
      text += rels.substr(i);
      break;
    }
    text += rels.substr(i, c - i);
    const std::size_t e = rels.find("-->", c + 4);
    if (e == std::string::npos) fail("_rels/.rels has an unclosed XML comment");
    i = e + 3;
  }
  const std::string type = "http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel";
  auto attribute = [&](const std::string& tag, const std::string& key) -> std::string {
    for (std::size_t at = tag.find(key); at != std::string::npos; at = tag.find(key, at + 1)) {
      if (at > 0 && !std::isspace(static_cast<unsigned char>(tag[at - 1]))) continue;
      std::size_t p = at + key.size();
      while (p < tag.size() && std::isspace(static_cast<unsigned char>(tag[p]))) ++p;
      if (p >= tag.size() || tag[p] != '=') continue;
      ++p;
      while (p < tag.size() && std::isspace(static_cast<unsigned char>(tag[p]))) ++p;
      if (p >= tag.size() || (tag[p] != '"' && tag[p] != '\'')) continue;
      const char q = tag[p];
      const std::size_t e = tag.find(q, p + 1);
      if (e == std::string::npos) fail("_rels/.rels: unterminated attribute " + key);
      return tag.substr(p + 1, e - p - 1);
    }
    return {};
  };
  int roots = 0;
  for (std::size_t at = text.find("<Relationship"); at != std::string::npos; at = text.find("<Relationship", at + 1)) {
    const std::size_t end = text.find('>', at);
    if (end == std::string::npos) fail("_rels/.rels: unterminated <Relationship> element");
    const std::string tag = text.substr(at, end - at);
    if (tag.compare(0, 14, "<Relationships") == 0) continue;
    const std::string t = attribute(tag, "Type"), target = attribute(tag, "Target");
    if (t.find('&') != std::string::npos || target.find('&') != std::string::npos)
      fail("_rels/.rels: XML entities in a relationship's Type or Target are not accepted");
    if (t != type) continue;
    ++roots;
    std::string p = target;
    while (!p.empty() && p.front() == '/') p.erase(0, 1);
    if (p.empty()) fail("_rels/.rels: the 3D model relationship has no Target");
    if (p.find('\\') != std::string::npos || p.rfind(".", 0) == 0 || p.find("/../") != std::string::npos)
      fail("_rels/.rels: the 3D model target '" + target + "' is not a plain path");
    if (!parts.count(p)) fail("_rels/.rels names the model part '" + target + "', which the package does not contain (or is empty)");
  }
  if (roots == 0) fail("_rels/.rels has no 3D model relationship (Type " + type + ")");
}

}  // namespace blue::meshes::detail
