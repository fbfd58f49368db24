// Pre-checks of PLY headers and 3MF packages before assimp sees them: see format_precheck.hpp.
#include "meshes/io/format_precheck.hpp"

#include <zip.h>
#include <zlib.h>

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "core/input_error.hpp"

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

const PackagePart* Package3mf::find(const std::string& name) const {
  for (const auto& p : parts)
    if (p.name == name) return &p;
  return nullptr;
}

void check_3mf_package(const std::string& path, std::uint64_t max_expanded_bytes) {
  (void)read_3mf_package(path, max_expanded_bytes);
}

Package3mf read_3mf_package(const std::string& path, std::uint64_t max_expanded_bytes) {
  auto fail = [&](const std::string& what) { throw InputError(path + ": 3MF package: " + what); };
  int zerr = 0;
  // ZIP_CHECKCONS: libzip also compares each local header with its central directory entry.
  zip_t* z = zip_open(path.c_str(), ZIP_RDONLY | ZIP_CHECKCONS, &zerr);
  if (!z) {
    zip_error_t e;
    zip_error_init_with_code(&e, zerr);
    const std::string why = zip_error_strerror(&e);
    zip_error_fini(&e);
    if (zerr == ZIP_ER_NOZIP) fail("not a zip archive (a 3MF file is a zip package)");
    fail("unreadable zip archive (" + why + ")");
  }
  struct Closer {
    zip_t* z;
    ~Closer() { zip_discard(z); }
  } closer{z};
  Package3mf pkg;
  std::set<std::string> parts;  // names of the non-empty parts
  const PackagePart* rels_part = nullptr;
  std::uint64_t expanded = 0;
  std::vector<char> buf(1 << 16);
  const zip_int64_t count = zip_get_num_entries(z, 0);
  if (count <= 0) fail("empty or unreadable zip directory");
  std::set<std::string> seen;
  for (zip_int64_t i = 0; i < count; ++i) {
    const auto index = static_cast<zip_uint64_t>(i);
    zip_stat_t st;
    zip_stat_init(&st);
    if (zip_stat_index(z, index, ZIP_FL_ENC_RAW, &st) != 0 || !(st.valid & ZIP_STAT_NAME) || !st.name)
      fail("unreadable zip directory entry " + std::to_string(i));
    const std::string n(st.name);
    if (n.size() >= 256) fail("a part name has " + std::to_string(n.size()) + " characters (at most 255)");
    if (n.empty() || n.find('\\') != std::string::npos || n.rfind("./", 0) == 0 || n.rfind("/", 0) == 0 ||
        n.rfind(".", 0) == 0 || n.find("/../") != std::string::npos)
      fail("part name '" + n + "' is not a plain path (no \\, leading . or /, or /../)");
    if (!seen.insert(n).second) fail("part name '" + n + "' appears twice in the zip directory");
    if (!(st.valid & ZIP_STAT_SIZE)) fail("part '" + n + "' has no size in its directory entry");
    if (st.size > max_expanded_bytes || expanded + st.size > max_expanded_bytes)
      fail("expands to more than " + std::to_string(max_expanded_bytes >> 20) + " MiB (refused: a zip bomb?)");
    zip_file_t* f = zip_fopen_index(z, index, 0);
    if (!f) fail("part '" + n + "' cannot be opened (" + zip_strerror(z) + ")");
    PackagePart part;
    part.name = n;
    // The directory's size is a claim: reserve at most 64 MiB on its word, grow past that as read.
    part.bytes.reserve(static_cast<std::size_t>(std::min<std::uint64_t>(st.size, 64u << 20)));
    std::uint64_t got = 0;
    uLong crc = crc32(0L, Z_NULL, 0);  // our own CRC-32 of the first st.size bytes
    while (true) {
      const zip_int64_t k = zip_fread(f, buf.data(), buf.size());
      if (k < 0) {
        const zip_error_t* e = zip_file_get_error(f);
        const bool bad_crc = e && zip_error_code_zip(e) == ZIP_ER_CRC;
        const std::string why = zip_file_strerror(f);
        zip_fclose(f);
        if (bad_crc) fail("part '" + n + "' fails its CRC-32 check (corrupt package)");
        fail("part '" + n + "' cannot be decompressed (corrupt data: " + why + ")");
      }
      if (k == 0) break;
      if (got < st.size)
        crc = crc32_z(crc, reinterpret_cast<const Bytef*>(buf.data()),
                      static_cast<z_size_t>(std::min<std::uint64_t>(static_cast<std::uint64_t>(k), st.size - got)));
      got += static_cast<std::uint64_t>(k);
      expanded += static_cast<std::uint64_t>(k);
      // The directory's size is what reading stops at; more is corrupt, and the cap holds anyway.
      if (got > st.size || expanded > max_expanded_bytes) {
        zip_fclose(f);
        if (expanded > max_expanded_bytes)
          fail("expands to more than " + std::to_string(max_expanded_bytes >> 20) + " MiB (refused: a zip bomb?)");
        if ((st.valid & ZIP_STAT_CRC) && crc != st.crc) fail("part '" + n + "' fails its CRC-32 check (corrupt package)");
        fail("part '" + n + "' holds more bytes than its directory entry says (" + std::to_string(st.size) + ")");
      }
      part.bytes.append(buf.data(), static_cast<std::size_t>(k));
    }
    const int rc = zip_fclose(f);
    if (rc == ZIP_ER_CRC || ((st.valid & ZIP_STAT_CRC) && got == st.size && crc != st.crc))
      fail("part '" + n + "' fails its CRC-32 check (corrupt package)");
    if (rc != 0) fail("part '" + n + "' cannot be read to its end (zip error " + std::to_string(rc) + ")");
    if (got != st.size)
      fail("part '" + n + "' holds " + std::to_string(got) + " bytes but its directory entry says " + std::to_string(st.size));
    if (n == "_rels/.rels" && got > (1u << 20)) fail("_rels/.rels is larger than 1 MiB");
    if (got > 0) parts.insert(n);
    pkg.parts.push_back(std::move(part));
  }
  for (const auto& p : pkg.parts)
    if (p.name == "_rels/.rels") rels_part = &p;
  if (!rels_part) fail("no _rels/.rels part (the package's root relationships)");
  const std::string& rels = rels_part->bytes;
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
    if (pkg.root_model.empty()) pkg.root_model = p;
  }
  if (roots == 0) fail("_rels/.rels has no 3D model relationship (Type " + type + ")");
  return pkg;
}

std::string plain_zip(const std::vector<PackagePart>& parts, const std::string& path) {
  std::string out, dir;
  auto put16 = [](std::string& s, unsigned v) {
    s += static_cast<char>(v & 0xff);
    s += static_cast<char>((v >> 8) & 0xff);
  };
  auto put32 = [](std::string& s, std::uint64_t v) {
    for (int k = 0; k < 4; ++k) s += static_cast<char>((v >> (8 * k)) & 0xff);
  };
  std::uint64_t total = 22;
  for (const auto& p : parts) total += 30 + 46 + 2 * p.name.size() + p.bytes.size();
  if (total > 0xFFFFFFFFull || parts.size() > 0xFFFF)
    throw InputError(path + ": 3MF package: its parts hold more than 4 GiB (or 65535 parts): too large for the 3MF importer");
  out.reserve(static_cast<std::size_t>(total));
  for (const auto& p : parts) {
    const auto crc = crc32_z(0L, reinterpret_cast<const Bytef*>(p.bytes.data()), p.bytes.size());
    const std::uint64_t offset = out.size();
    // Local header: version 2.0, no flags, stored, 1980-01-01 00:00.
    put32(out, 0x04034b50);
    put16(out, 20), put16(out, 0), put16(out, 0), put16(out, 0), put16(out, 0x21);
    put32(out, crc), put32(out, p.bytes.size()), put32(out, p.bytes.size());
    put16(out, static_cast<unsigned>(p.name.size())), put16(out, 0);
    out += p.name;
    out += p.bytes;
    put32(dir, 0x02014b50);
    put16(dir, 20), put16(dir, 20), put16(dir, 0), put16(dir, 0), put16(dir, 0), put16(dir, 0x21);
    put32(dir, crc), put32(dir, p.bytes.size()), put32(dir, p.bytes.size());
    put16(dir, static_cast<unsigned>(p.name.size())), put16(dir, 0), put16(dir, 0), put16(dir, 0), put16(dir, 0);
    put32(dir, 0), put32(dir, offset);
    dir += p.name;
  }
  const std::uint64_t dir_offset = out.size();
  out += dir;
  put32(out, 0x06054b50);
  put16(out, 0), put16(out, 0);
  put16(out, static_cast<unsigned>(parts.size())), put16(out, static_cast<unsigned>(parts.size()));
  put32(out, dir.size()), put32(out, dir_offset);
  put16(out, 0);
  return out;
}

}  // namespace blue::meshes::detail
