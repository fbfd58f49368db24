// Tests of the readers that keep malformed files away from assimp (meshes/io/format_precheck,
// meshes/io/ascii_stl): each case is a file that once crashed, hung or leaked in assimp 5.2
// (tools/fuzz/crashes/mesh/), or the grammar rule that now refuses it, or a valid file that
// must still read.
#include <catch2/catch.hpp>
#include <minizip/zip.h>

#include <fstream>

#include "core/input_error.hpp"
#include "meshes/cgal/mesh_checks.hpp"
#include "meshes/io/format_precheck.hpp"
#include "meshes/io/read_mesh.hpp"
#include "meshes/primitives/primitives.hpp"
#include "tests/meshes/test_util.hpp"
#include "tests/meshes/zip_util.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;
using namespace blue::meshes;
namespace fs = std::filesystem;

namespace {
const std::string kCrashes = std::string(BLUE_SOURCE_DIR) + "/tools/fuzz/crashes/mesh/";

std::string write(const std::string& name, const std::string& bytes) {
  const fs::path p = test::scratch_dir() / name;
  test::write_bytes(p, bytes);
  return p.string();
}

// A zip package with the given parts (stored uncompressed), written with minizip.
std::string write_zip(const std::string& name, const std::vector<std::pair<std::string, std::string>>& parts) {
  const fs::path p = test::scratch_dir() / name;
  zipFile z = zipOpen64(p.string().c_str(), APPEND_STATUS_CREATE);
  REQUIRE(z != nullptr);
  for (const auto& [n, data] : parts) {
    REQUIRE(zipOpenNewFileInZip64(z, n.c_str(), nullptr, nullptr, 0, nullptr, 0, nullptr, Z_DEFLATED, 6, 0) == ZIP_OK);
    REQUIRE(zipWriteInFileInZip(z, data.data(), static_cast<unsigned>(data.size())) == ZIP_OK);
    REQUIRE(zipCloseFileInZip(z) == ZIP_OK);
  }
  REQUIRE(zipClose(z, nullptr) == ZIP_OK);
  return p.string();
}

const std::string kRels =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">"
    "<Relationship Target=\"/3D/3dmodel.model\" Id=\"rel0\" "
    "Type=\"http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel\"/></Relationships>";
const std::string kContentTypes =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<Types xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\">"
    "<Default Extension=\"rels\" ContentType=\"application/vnd.openxmlformats-package.relationships+xml\"/>"
    "<Default Extension=\"model\" ContentType=\"application/vnd.ms-package.3dmanufacturing-3dmodel+xml\"/></Types>";
// A unit tetrahedron (1 mm edges on the axes) as a 3MF model part.
const std::string kModel =
    "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<model unit=\"millimeter\" xml:lang=\"en-US\" "
    "xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\"><resources><object id=\"1\" type=\"model\"><mesh>"
    "<vertices><vertex x=\"0\" y=\"0\" z=\"0\"/><vertex x=\"1\" y=\"0\" z=\"0\"/><vertex x=\"0\" y=\"1\" z=\"0\"/>"
    "<vertex x=\"0\" y=\"0\" z=\"1\"/></vertices><triangles><triangle v1=\"0\" v2=\"2\" v3=\"1\"/>"
    "<triangle v1=\"0\" v2=\"1\" v3=\"3\"/><triangle v1=\"0\" v2=\"3\" v3=\"2\"/><triangle v1=\"1\" v2=\"2\" v3=\"3\"/>"
    "</triangles></mesh></object></resources><build><item objectid=\"1\"/></build></model>";

const std::string kPlyTetra =
    "ply\nformat ascii 1.0\ncomment unit tetrahedron\nelement vertex 4\nproperty float x\nproperty float y\n"
    "property float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
}  // namespace

TEST_CASE("PLY precheck: a valid ASCII PLY tetrahedron passes and still reads through assimp", "[meshes][io][fuzz]") {
  const detail::PlyHeader h = detail::check_ply_header(kPlyTetra, "t.ply");
  CHECK(h.format == "ascii");
  CHECK(h.vertices == 4);
  CHECK(h.faces == 4);
  const MeshFile m = read_mesh(write("tetra.ply", kPlyTetra));
  CHECK(m.mesh.triangle_count() == 4);
  CHECK_THAT(check_mesh(m.mesh).volume, WithinRel(1e-9 / 6.0, 1e-9));  // (1 mm)^3 / 6
}

TEST_CASE("PLY precheck: end_header not followed by a line break is refused (assimp 5.2 looped for ever)", "[meshes][io][fuzz][errors]") {
  const std::string p = kCrashes + "hang-assimp-ply-end_header.ply";
  REQUIRE(fs::exists(p));
  CHECK_THROWS_AS(read_mesh(p), blue::InputError);
  std::string t = kPlyTetra;
  t.resize(t.find("end_header") + 10);  // header ends without its line break
  CHECK_THROWS_WITH(detail::check_ply_header(t, "cut.ply"), Contains("cut.ply") && Contains("not followed by a line break"));
  std::string crlf = kPlyTetra;
  crlf.replace(crlf.find("end_header\n"), 11, "end_header\r\n");
  CHECK_NOTHROW(detail::check_ply_header(crlf, "crlf.ply"));
}

TEST_CASE("PLY precheck: counts the file cannot hold are refused before assimp allocates them", "[meshes][io][fuzz][errors]") {
  std::string t = kPlyTetra;
  t.replace(t.find("element vertex 4"), 16, "element vertex 4000000000");
  CHECK_THROWS_WITH(read_mesh(write("huge.ply", t)), Contains("huge.ply") && Contains("4000000000 vertices") && Contains("truncated"));
  std::string b = "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                  "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  // At least 3 vertices x 12 B + 1 face x 1 B (its uchar count; a list may be empty) = 37 B.
  b += std::string(36, '\0');
  CHECK_THROWS_WITH(detail::check_ply_header(b, "b.ply"), Contains("need at least 37 bytes") && Contains("has 36"));
  b += '\0';
  CHECK_NOTHROW(detail::check_ply_header(b, "b.ply"));
}

TEST_CASE("PLY precheck: grammar errors name the line", "[meshes][io][fuzz][errors]") {
  auto refuse = [](std::string text, const std::string& what) {
    CHECK_THROWS_WITH(detail::check_ply_header(text, "g.ply"), Contains("g.ply") && Contains(what));
  };
  refuse("plx\n", "must start with a line 'ply'");
  refuse("ply\nformat ascii 2.0\n", "line 2");
  std::string t = kPlyTetra;
  refuse(std::string(t).replace(t.find("property float y"), 16, "property quad y"), "unknown property type 'quad'");
  refuse(std::string(t).replace(t.find("property float z\n"), 17, ""), "no property 'z'");
  const std::string face = "element face 4\nproperty list uchar int vertex_indices\n";
  refuse(std::string(t).replace(t.find(face), face.size(), ""), "no 'element face'");
  refuse(std::string(t).replace(t.find("element vertex 4"), 16, "element vertex -4"), "not a whole number");
  refuse(std::string(t).replace(t.find("comment"), 7, "remark"), "unknown header keyword 'remark'");
}

TEST_CASE("3MF precheck: a written tetrahedron package passes and reads", "[meshes][io][fuzz]") {
  const std::string p = write_zip("tetra.3mf", {{"[Content_Types].xml", kContentTypes}, {"_rels/.rels", kRels}, {"3D/3dmodel.model", kModel}});
  CHECK_NOTHROW(detail::check_3mf_package(p));
  const MeshFile m = read_mesh(p);
  CHECK(m.info.unit == "millimeter");
  CHECK(m.mesh.triangle_count() == 4);
  CHECK_THAT(check_mesh(m.mesh).volume, WithinRel(1e-9 / 6.0, 1e-6));
}

TEST_CASE("3MF precheck: a part with a bad CRC-32 is refused (assimp 5.2 aborted in ai_assert)", "[meshes][io][fuzz][errors]") {
  const std::string p = kCrashes + "abort-assimp-3mf-bad-crc.3mf";
  REQUIRE(fs::exists(p));
  CHECK_THROWS_WITH(read_mesh(p), Contains("CRC-32"));
  // The same fault made here: flip one byte of the stored (uncompressed) model data.
  const std::string good = write_zip("crc.3mf", {{"_rels/.rels", kRels}, {"3D/3dmodel.model", kModel}});
  std::string bytes;
  {
    std::ifstream in(good, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto at = bytes.find("resources");
  if (at != std::string::npos) {  // deflated data hides the text; then corrupt the middle
    bytes[at] = 'R';
  } else {
    bytes[bytes.size() / 2] ^= 0x55;
  }
  CHECK_THROWS_AS(detail::check_3mf_package(write("crc_bad.3mf", bytes)), blue::InputError);
}

TEST_CASE("3MF precheck: a root relationship naming a missing or empty part is refused", "[meshes][io][fuzz][errors]") {
  const std::string missing = write_zip("missing.3mf", {{"_rels/.rels", kRels}, {"3D/other.model", kModel}});
  CHECK_THROWS_WITH(read_mesh(missing), Contains("missing.3mf") && Contains("names the model part '/3D/3dmodel.model'"));
  const std::string empty = write_zip("empty.3mf", {{"_rels/.rels", kRels}, {"3D/3dmodel.model", ""}});
  CHECK_THROWS_WITH(detail::check_3mf_package(empty), Contains("does not contain (or is empty)"));
  const std::string norels = write_zip("norels.3mf", {{"3D/3dmodel.model", kModel}});
  CHECK_THROWS_WITH(detail::check_3mf_package(norels), Contains("no _rels/.rels"));
  const std::string longname = write_zip("long.3mf", {{"_rels/.rels", kRels}, {std::string(300, 'a'), "x"}, {"3D/3dmodel.model", kModel}});
  CHECK_THROWS_WITH(detail::check_3mf_package(longname), Contains("300 characters"));
  const std::string bomb = write_zip("bomb.3mf", {{"_rels/.rels", kRels}, {"3D/3dmodel.model", kModel}, {"pad.bin", std::string(1 << 20, 'z')}});
  CHECK_THROWS_WITH(detail::check_3mf_package(bomb, 1 << 19), Contains("zip bomb"));
  CHECK_THROWS_WITH(detail::check_3mf_package(write("notzip.3mf", "PK not a zip")), Contains("not a zip archive"));
}

TEST_CASE("ASCII STL: several solids are concatenated, or one is selected by name", "[meshes][io]") {
  const TriangleMesh a = make_box({0.01, 0.01, 0.01});
  std::string two = test::ascii_stl_text(a);
  std::string second = test::ascii_stl_text(a, 1e-3);
  second.replace(second.find("solid test"), 10, "solid second");
  two += second;
  const MeshFile both = read_mesh(write("two.stl", two));
  CHECK(both.mesh.triangle_count() == 24);
  CHECK(both.info.objects.size() == 2);
  ReadOptions o;
  o.object = "second";
  CHECK(read_mesh(write("two.stl", two), o).mesh.triangle_count() == 12);
  o.object = "third";
  CHECK_THROWS_WITH(read_mesh(write("two.stl", two), o), Contains("no solid named 'third'") && Contains("second: 12 triangles"));
}

TEST_CASE("ASCII STL: malformed facets are refused with the line number", "[meshes][io][errors]") {
  const std::string good = test::ascii_stl_text(make_box({0.01, 0.01, 0.01}));
  auto refuse = [](const std::string& text, const std::string& what) {
    CHECK_THROWS_WITH(read_ascii_stl(text, "bad.stl", LengthUnit::millimetre), Contains("bad.stl:") && Contains(what));
  };
  refuse("solid x\nfacet normal 0 0 1\n outer loop\n vertex 0 0 0\n vertex 1 0 0\n vertex 0 1 0\n vertex 1 1 0\n endloop\nendfacet\nendsolid x\n",
         "bad.stl:7: ASCII STL: facet 0 has more than 3 vertices");
  refuse("solid x\nfacet normal 0 0 1\n outer loop\n vertex 0 0 0\n vertex 1 0 0\n endloop\nendfacet\nendsolid\n", "facet 0 has 2 vertices");
  refuse("solid x\nfacet normal 0 0 1\n outer loop\n vertex 0 0 zero\n", "bad.stl:4: ASCII STL: expected a number for facet 0 vertex, found 'zero'");
  refuse("solid x\nfacet normal 0 0 1\n outer loop\n vertex 0 0 1e999\n", "out of the range of a double");
  refuse("solid x\nfacet normal 0 0 1\n outer loop\n vertex 0 0 inf\n", "non-finite coordinate (inf)");
  refuse("solid x\nfacet normal 0 0 1\n outer loop\n vertex 0 0 0\n", "truncated");
  refuse("solid x\nendsolid x\n", "no facets");
  refuse(good + "garbage\n", "expected 'solid' or the end of the file after 'endsolid', found 'garbage'");
  refuse("solidx\n", "must start with 'solid'");
  // Signs, exponents and CR LF line ends are accepted.
  const MeshFile m = read_ascii_stl(
      "SOLID s\r\nfacet normal +0 -0 +1E0\r\nouter loop\r\nvertex 0 0 0\r\nvertex +1.0e-0 0 0\r\nvertex 0 1 -0.0\r\nendloop\r\nendfacet\r\nENDSOLID s\r\n",
      "ok.stl", LengthUnit::millimetre);
  CHECK(m.mesh.triangle_count() == 1);
  CHECK(m.info.normal_mismatches == 0);
  CHECK(m.mesh.V(1, 0) == 1e-3);
}

TEST_CASE("OFF: a cube of quads reads by its own parser, split into 12 triangles of 1 mm^3", "[meshes][io]") {
  const std::string cube =
      "OFF\n# unit cube, outward quads\n8 6 12\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n"
      "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7 0.5 0.5 0.5\n";
  const MeshFile m = read_mesh(write("cube.off", cube));
  CHECK(m.info.format == "OFF");
  CHECK(m.mesh.triangle_count() == 12);
  CHECK(m.info.polygons_triangulated == 6);
  CHECK(m.info.nonplanar_polygons == 0);
  const MeshCheck c = check_mesh(m.mesh);
  CHECK(c.ok());
  CHECK_THAT(c.volume, WithinRel(1e-9, 1e-12));
}

TEST_CASE("OFF: bad indices, counts and numbers are refused with the line (assimp 5.2 read out of bounds)", "[meshes][io][fuzz][errors]") {
  const std::string p = kCrashes + "segv-assimp-off-face-index.off";
  REQUIRE(fs::exists(p));
  CHECK_THROWS_AS(read_mesh(p), blue::InputError);
  auto refuse = [](const std::string& text, const std::string& what) {
    CHECK_THROWS_WITH(read_off(text, "bad.off", LengthUnit::millimetre), Contains("bad.off:") && Contains(what));
  };
  const std::string head = "OFF\n4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  refuse(head + "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 4\n", "bad.off:10: OFF: face 3 uses vertex 4 of 4");
  refuse(head + "3 0 2 1\n3 0 1 3\n", "ends after 2 of 4 faces");
  refuse("OFF\n4000000000 1 0\n0 0 0\n", "more than the file's");
  const std::string faces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  refuse("OFF\n4 4 6\n0 0 0\n1 0 nan\n0 1 0\n0 0 1\n" + faces, "bad.off:4: OFF: vertex 1 has a non-finite coordinate (nan)");
  refuse("OFF\n4 4 6\n0 0 0\n1 0 x\n0 1 0\n0 0 1\n" + faces, "expected 3 coordinates, found 'x'");
  refuse("COFF\n", "first line must be 'OFF'");
  refuse(head + "3 0 2 1\n99 0 1 3\n3 0 3 2\n3 1 2 3\n", "face 1 has 99 corners");
}

namespace {
// Binary PLY of the unit tetrahedron (mm) in the given byte order.
std::string binary_tetra_ply(bool big_endian) {
  std::string s = std::string("ply\nformat ") + (big_endian ? "binary_big_endian" : "binary_little_endian") +
                  " 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\n"
                  "element face 4\nproperty list uchar int vertex_indices\nend_header\n";
  auto put = [&](const void* p, int n) {
    const char* c = static_cast<const char*>(p);
    for (int i = 0; i < n; ++i) s += c[big_endian ? n - 1 - i : i];
  };
  const float v[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (const auto& p : v) {
    for (float x : p) put(&x, 4);
    s += '\x7f';  // red
  }
  const int f[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  for (const auto& t : f) {
    s += '\x03';
    for (int i : t) put(&i, 4);
  }
  return s;
}
}  // namespace

TEST_CASE("PLY: binary little- and big-endian tetrahedra read by our own parser give 1/6 mm^3", "[meshes][io]") {
  for (bool big : {false, true}) {
    const MeshFile m = read_mesh(write(big ? "be.ply" : "le.ply", binary_tetra_ply(big)));
    CHECK(m.info.format == "PLY");
    CHECK(m.mesh.triangle_count() == 4);
    CHECK_THAT(check_mesh(m.mesh).volume, WithinRel(1e-9 / 6.0, 1e-9));
  }
}

TEST_CASE("PLY: ASCII quads with extra properties and elements are read and split", "[meshes][io]") {
  const std::string cube =
      "ply\nformat ascii 1.0\nelement vertex 8\nproperty double x\nproperty double y\nproperty double z\nproperty float nx\n"
      "element face 6\nproperty uchar flags\nproperty list uchar uint vertex_indices\nelement edge 1\nproperty int vertex1\n"
      "property int vertex2\nend_header\n"
      "0 0 0 9\n1 0 0 9\n1 1 0 9\n0 1 0 9\n0 0 1 9\n1 0 1 9\n1 1 1 9\n0 1 1 9\n"
      "0 4 0 3 2 1\n0 4 4 5 6 7\n0 4 0 1 5 4\n0 4 1 2 6 5\n0 4 2 3 7 6\n0 4 3 0 4 7\n0 1\n";
  const MeshFile m = read_mesh(write("cube.ply", cube));
  CHECK(m.mesh.triangle_count() == 12);
  CHECK(m.info.polygons_triangulated == 6);
  CHECK_THAT(check_mesh(m.mesh).volume, WithinRel(1e-9, 1e-12));
}

TEST_CASE("PLY: out-of-range indices and bad values are refused naming the face (assimp 5.2 accepted or aborted)", "[meshes][io][fuzz][errors]") {
  for (const char* f : {"promise-assimp-ply-binary-face-index-out-of-range.ply", "abort-assimp-ply-triangulate-primitive-types.ply"})
    CHECK_THROWS_AS(read_mesh(kCrashes + f), blue::InputError);
  std::string t = kPlyTetra;
  t.replace(t.find("3 1 2 3"), 7, "3 1 2 4");
  CHECK_THROWS_WITH(read_mesh(write("idx.ply", t)), Contains("idx.ply: PLY face 3 property 'vertex_indices'") && Contains("vertex index 4 is outside 0..3"));
  t = kPlyTetra;
  t.replace(t.find("1 0 0\n"), 6, "1 x 0\n");
  CHECK_THROWS_WITH(read_mesh(write("val.ply", t)), Contains("PLY vertex 1 property 'y'") && Contains("'x' is not a number"));
  t = kPlyTetra;
  t.replace(t.find("3 0 2 1"), 7, "2.5 0 2 1");
  CHECK_THROWS_WITH(read_mesh(write("cnt.ply", t)), Contains("not a whole number"));
}

TEST_CASE("PLY: a float-typed face index of 1e300 or 1.5 is refused by value (fuzz_mesh found a cast of 1e300 to an integer)", "[meshes][io][fuzz][errors]") {
  const std::string head =
      "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar double vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  CHECK_THROWS_WITH(read_mesh(write("big.ply", head + "3 0 1 1e300\n")), Contains("big.ply: PLY face 0") && Contains("vertex index 1e+300 is outside 0..3"));
  CHECK_THROWS_WITH(read_mesh(write("half.ply", head + "3 0 1 1.5\n")), Contains("vertex index 1.5 is not a whole number"));
  CHECK_THROWS_WITH(read_mesh(write("neg.ply", head + "3 0 1 -7\n")), Contains("vertex index -7 is outside 0..3"));
}

TEST_CASE("OBJ: corner forms v, v/vt, v//vn, v/vt/vn and negative indices read by our own parser", "[meshes][io]") {
  const std::string obj =
      "# tetrahedron\nmtllib x.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1 0.5 0.5 0.5\nvt 0 0\nvn 0 0 1\nusemtl a\ns off\n"
      "f 1 3 2\nf 1/1 2/1 4/1\nf 1//1 4//1 3//1\nf -3/1/1 -2/1/1 -1/1/1\nl 1 2\n";
  const MeshFile m = read_mesh(write("tetra_forms.obj", obj));
  CHECK(m.info.format == "OBJ");
  CHECK(m.mesh.triangle_count() == 4);
  CHECK(m.info.dropped_points_lines == 1);
  CHECK_THAT(check_mesh(m.mesh).volume, WithinRel(1e-9 / 6.0, 1e-9));
}

TEST_CASE("OBJ: bad indices and numbers are refused with the line (assimp 5.2 leaked on such files)", "[meshes][io][fuzz][errors]") {
  CHECK_NOTHROW([] {
    try {
      (void)read_mesh(kCrashes + "leak-assimp-obj.obj");
    } catch (const blue::InputError&) {
    }
  }());
  auto refuse = [](const std::string& text, const std::string& what) {
    CHECK_THROWS_WITH(read_obj(text, "bad.obj", LengthUnit::millimetre), Contains("bad.obj:") && Contains(what));
  };
  refuse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", "bad.obj:4: OBJ: 'f' uses vertex 4 but 3 vertices are defined so far");
  refuse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 -4\n", "uses vertex -4");
  refuse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", "'0' is not a vertex index");
  refuse("v 0 0 0\nv 1 nan 0\n", "bad.obj:2: OBJ: vertex 2 has a non-finite coordinate (nan)");
  refuse("v 0 0\n", "expected 3 coordinates");
  refuse("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 \\\n 3\n", "line continuations");
  refuse("v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\n", "no faces of three or more corners");
}

// ---- 3MF zip layouts: every writer's, generated byte by byte (tests/meshes/zip_util.hpp) ----
// lib3mf (OpenSCAD's export) writes Zip64 entries (version 45, sizes 0xFFFFFFFF in the local
// header with a Zip64 extra field, Zip64 end records); miniz-based slicers (PrusaSlicer, Bambu
// Studio) and streaming writers put sizes in data descriptors; Cura's Python zipfile writes plain
// deflated entries. Each package holds a 10 mm cube: 1000 mm^3 exactly (coordinates +-5 mm).
namespace {
std::vector<test::ZipStyle> all_zip_styles() {
  std::vector<test::ZipStyle> v;
  for (bool deflate : {false, true})
    for (bool zip64 : {false, true})
      for (bool descriptor : {false, true}) v.push_back({deflate, zip64, descriptor, true});
  v.push_back({true, false, true, false});  // data descriptor without its optional signature
  v.push_back({true, true, true, false});
  return v;
}
}  // namespace

TEST_CASE("3MF: packages of every zip layout (stored/deflate, Zip64, data descriptors) weigh a 10 mm cube as 1000 mm^3", "[meshes][io][3mf][closed-form]") {
  const std::string model = test::model_3mf(make_box({0.01, 0.01, 0.01}));
  int n = 0;
  for (const auto& style : all_zip_styles()) {
    INFO("zip layout: " << style.label());
    const std::string p = write("layout" + std::to_string(n++) + ".3mf", test::package_3mf(model, style));
    CHECK_NOTHROW(detail::check_3mf_package(p));
    const MeshFile m = read_mesh(p);
    CHECK(m.info.format == "3MF");
    CHECK(m.info.unit == "millimeter");
    CHECK(m.mesh.triangle_count() == 12);
    const MeshCheck c = check_mesh(m.mesh);
    CHECK(c.ok());
    CHECK_THAT(c.volume, WithinRel(1e-6, 1e-12));
  }
  CHECK(n == 10);
}

TEST_CASE("3MF: in every zip layout a corrupt byte fails the CRC-32 and a wrong size is refused", "[meshes][io][3mf][errors]") {
  const std::string model = test::model_3mf(make_box({0.01, 0.01, 0.01}));
  int n = 0;
  for (auto style : all_zip_styles()) {
    style.deflate = false;  // stored: the model text is in the file, so one byte of it can be changed
    INFO("zip layout: " << style.label());
    std::string bytes = test::package_3mf(model, style);
    const auto at = bytes.find("<triangles>");
    REQUIRE(at != std::string::npos);
    std::string bad = bytes;
    bad[at + 1] = 'T';
    CHECK_THROWS_WITH(detail::check_3mf_package(write("crc" + std::to_string(n) + ".3mf", bad)),
                      Contains("3MF package") && Contains("3D/3dmodel.model") && Contains("CRC-32"));
    // One byte fewer in the model part than its directory entry says: the first thing after the
    // data is then read as data (and the CRC or the sizes disagree), or the layout breaks.
    std::string cut = bytes;
    cut.erase(at, 1);
    CHECK_THROWS_AS(detail::check_3mf_package(write("cut" + std::to_string(n) + ".3mf", cut)), blue::InputError);
    ++n;
  }
}

TEST_CASE("3MF: the zip-bomb cap holds for deflated Zip64 parts", "[meshes][io][3mf][errors]") {
  const std::string model = test::model_3mf(make_box({0.01, 0.01, 0.01}));
  for (bool descriptor : {false, true}) {
    const test::ZipStyle style{true, true, descriptor, true};
    const std::string bytes = test::zip_bytes({{"3D/3dmodel.model", model}, {"_rels/.rels", test::rels_3mf()},
                                               {"pad.bin", std::string(1 << 20, '\0')}}, style);
    CHECK(bytes.size() < 20000);  // 1 MiB of zeros deflates to about 1 kB
    const std::string p = write(descriptor ? "bomb64dd.3mf" : "bomb64.3mf", bytes);
    CHECK_THROWS_WITH(detail::check_3mf_package(p, 1 << 19), Contains("zip bomb"));
    CHECK_NOTHROW(detail::check_3mf_package(p, 2 << 20));
  }
}

TEST_CASE("3MF units: the file's own unit is used, and a --units that contradicts it is an error naming both", "[meshes][io][3mf][errors]") {
  // A 1 cm cube written in centimetres: 1 unit = 10 mm, volume 1 cm^3 = 1e-6 m^3.
  const TriangleMesh cube = make_box({0.01, 0.01, 0.01});
  const std::string cm = write("cube_cm.3mf", test::package_3mf(test::model_3mf(cube, "centimeter", 1e-2)));
  const MeshFile f = read_mesh(cm);
  CHECK(f.info.unit == "centimeter");
  CHECK(f.info.unit_source == "3MF unit attribute");
  CHECK_THAT(check_mesh(f.mesh).volume, WithinRel(1e-6, 1e-12));
  ReadOptions o;
  o.units = LengthUnit::millimetre;
  o.units_field = "--units";
  CHECK_THROWS_WITH(read_mesh(cm, o), Contains("cube_cm.3mf") && Contains("--units = mm contradicts the file's own unit=\"centimeter\"") &&
                                          Contains("remove --units"));
  // The same unit given and stated: no conflict.
  const std::string m = write("cube_m.3mf", test::package_3mf(test::model_3mf(cube, "meter", 1.0)));
  o.units = LengthUnit::metre;
  const MeshFile g = read_mesh(m, o);
  CHECK(g.info.unit_source.find("the same as the file's unit=\"meter\"") != std::string::npos);
  CHECK_THAT(check_mesh(g.mesh).volume, WithinRel(1e-6, 1e-6));  // assimp reads float: 0.005 is not exact
  // No unit attribute: the given unit applies (3MF's default, millimetre, otherwise).
  std::string bare = test::model_3mf(cube, "meter", 1.0);
  bare.replace(bare.find("unit=\"meter\" "), 13, "");
  const std::string b = write("cube_bare.3mf", test::package_3mf(bare));
  CHECK_THAT(check_mesh(read_mesh(b, o).mesh).volume, WithinRel(1e-6, 1e-6));
  CHECK_THAT(check_mesh(read_mesh(b).mesh).volume, WithinRel(1e-15, 1e-6));  // 0.01 mm cube
  CHECK(read_mesh(b).info.unit_source == "3MF default (no unit attribute: millimeter)");
}

TEST_CASE("3MF: OpenSCAD's plate (lib3mf, Zip64 entries) weighs 6000 - 10 x 16 x 16 sin(pi/16) mm^3", "[meshes][io][3mf][shared]") {
  BLUE_SHARED_MESHES_OR_SKIP(kShared);
  // SOURCES.md: a 30 x 20 x 10 mm plate with a 32-gon hole on the 4 mm circle.
  const MeshFile f = read_mesh(kShared + "plate_openscad.3mf");
  CHECK(f.info.unit == "millimeter");
  const MeshCheck c = check_mesh(f.mesh);
  INFO(c.problems.size());
  CHECK(c.ok());
  const double pi = std::acos(-1.0);
  CHECK_THAT(c.volume * 1e9, WithinRel(6000.0 - 10 * 16 * 16 * std::sin(pi / 16), 1e-6));
}
