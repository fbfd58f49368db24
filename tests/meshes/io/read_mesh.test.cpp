// Tests of meshes/io/read_mesh: binary vs ASCII by file size, units, and every malformed file
// refused with the file named; the shared real robot meshes read with their flaws reported.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>

#include "core/input_error.hpp"
#include "meshes/cgal/mesh_checks.hpp"
#include "meshes/io/read_mesh.hpp"
#include "meshes/primitives/primitives.hpp"
#include "tests/meshes/test_util.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;
using namespace blue::meshes;
namespace fs = std::filesystem;

namespace {
bool any_contains(const std::vector<std::string>& lines, const std::string& what) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.find(what) != std::string::npos; });
}
std::string joined(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}
std::string write(const std::string& name, const std::string& bytes) {
  const fs::path p = test::scratch_dir() / name;
  test::write_bytes(p, bytes);
  return p.string();
}
}  // namespace

TEST_CASE("read_mesh: binary STL in mm round-trips a box into metres, merging corner copies", "[meshes][io]") {
  const TriangleMesh box = make_box({0.03, 0.02, 0.01});
  const std::string p = write("box_mm.stl", test::binary_stl_bytes(box, 1e-3));
  const MeshFile f = read_mesh(p);
  CHECK(f.info.format == "binary STL");
  CHECK(f.info.unit == "mm");
  CHECK(f.mesh.triangle_count() == 12);
  CHECK(f.mesh.vertex_count() == 8);
  CHECK(f.info.merged_vertices == 36 - 8);
  Eigen::Vector3d lo, hi;
  bounding_box(f.mesh, lo, hi);
  CHECK_THAT(hi.x() - lo.x(), WithinRel(0.03, 1e-6));
  CHECK_THAT(check_mesh(f.mesh).volume, WithinRel(6e-6, 1e-6));
}

TEST_CASE("read_mesh: units m and in scale the coordinates (1 in = 25.4 mm exactly)", "[meshes][io]") {
  const TriangleMesh box = make_box({1, 1, 1});
  const std::string p = write("box_units.stl", test::binary_stl_bytes(box, 1.0));
  ReadOptions o;
  o.units = LengthUnit::metre;
  CHECK_THAT(check_mesh(read_mesh(p, o).mesh).volume, WithinRel(1.0, 1e-12));
  o.units = LengthUnit::inch;
  CHECK_THAT(check_mesh(read_mesh(p, o).mesh).volume, WithinRel(std::pow(0.0254, 3), 1e-12));
  CHECK_THAT(check_mesh(read_mesh(p).mesh).volume, WithinRel(1e-9, 1e-12));
  CHECK(parse_length_unit("Millimetre", "--units") == LengthUnit::millimetre);
  CHECK_THROWS_WITH(parse_length_unit("cm", "--units"), Contains("--units = cm: must be mm, m or in"));
}

TEST_CASE("read_mesh: a binary STL whose header starts with 'solid' is read as binary (size rule)", "[meshes][io]") {
  const std::string p = write("solid_header.stl", test::binary_stl_bytes(make_box({0.01, 0.01, 0.01}), 1e-3, "solid made by SolidWorks"));
  const MeshFile f = read_mesh(p);
  CHECK(f.info.format == "binary STL");
  CHECK(f.mesh.triangle_count() == 12);
  CHECK(any_contains(f.info.notes, "header starts with 'solid'"));
}

TEST_CASE("read_mesh: ASCII STL is read by its own parser into the same mesh", "[meshes][io]") {
  const TriangleMesh s = make_sphere(0.01, 12);
  const std::string p = write("sphere.stl", test::ascii_stl_text(s, 1e-3));
  const MeshFile f = read_mesh(p);
  CHECK(f.info.format == "ASCII STL");
  CHECK(f.mesh.triangle_count() == s.triangle_count());
  CHECK(f.mesh.vertex_count() == s.vertex_count());
  CHECK(check_mesh(f.mesh).ok());
  CHECK_THAT(check_mesh(f.mesh).volume, WithinRel(check_mesh(s).volume, 1e-6));
}

TEST_CASE("read_mesh: an empty file is refused naming the file", "[meshes][io][errors]") {
  const std::string p = write("empty.stl", "");
  CHECK_THROWS_WITH(read_mesh(p), Contains("empty.stl") && Contains("empty file"));
}

TEST_CASE("read_mesh: a truncated binary STL is refused before reading", "[meshes][io][errors]") {
  std::string b = test::binary_stl_bytes(make_box({0.01, 0.01, 0.01}));
  b.resize(b.size() - 30);
  const std::string p = write("truncated.stl", b);
  CHECK_THROWS_WITH(read_mesh(p), Contains("truncated.stl") && Contains("header says 12 triangles") && Contains("truncated"));
}

TEST_CASE("read_mesh: a header count disagreeing with the size, or claiming billions, is refused", "[meshes][io][errors]") {
  const TriangleMesh box = make_box({0.01, 0.01, 0.01});
  const std::string p = write("count13.stl", test::binary_stl_bytes(box, 1e-3, "x", 13));
  CHECK_THROWS_WITH(read_mesh(p), Contains("header says 13 triangles") && Contains("has 684 bytes"));
  const std::string q = write("count4e9.stl", test::binary_stl_bytes(box, 1e-3, "x", 4000000000L));
  CHECK_THROWS_WITH(read_mesh(q), Contains("header says 4000000000 triangles"));
  const std::string r = write("tooshort.stl", std::string(50, 'x'));
  CHECK_THROWS_WITH(read_mesh(r), Contains("shorter than its 84-byte header"));
  CHECK(is_binary_stl_size(84 + 50 * 7, 7));
  CHECK_FALSE(is_binary_stl_size(84 + 50 * 7, 8));
  CHECK_FALSE(is_binary_stl_size(83, 0));
}

TEST_CASE("read_mesh: NaN coordinates are refused naming the triangle", "[meshes][io][errors]") {
  std::string b = test::binary_stl_bytes(make_box({0.01, 0.01, 0.01}));
  const float nan = NAN;
  std::memcpy(b.data() + 84 + 50 * 4 + 12 + 4, &nan, 4);  // triangle 4, vertex 1 y
  const std::string p = write("nan.stl", b);
  CHECK_THROWS_WITH(read_mesh(p), Contains("nan.stl") && Contains("triangle 4 has a non-finite coordinate"));
  std::string t = test::ascii_stl_text(make_box({0.01, 0.01, 0.01}));
  const auto at = t.find("vertex ") + 7;
  t.replace(at, t.find(' ', at) - at, "nan");
  CHECK_THROWS_WITH(read_mesh(write("nan_ascii.stl", t)), Contains("non-finite coordinate (nan)"));
}

TEST_CASE("read_mesh: a truncated ASCII STL and an unknown extension are refused", "[meshes][io][errors]") {
  std::string t = test::ascii_stl_text(make_box({0.01, 0.01, 0.01}));
  t.resize(t.size() / 2);
  CHECK_THROWS_WITH(read_mesh(write("cut_ascii.stl", t)), Contains("cut_ascii.stl") && Contains("endsolid"));
  CHECK_THROWS_WITH(read_mesh(write("part.step", "ISO-10303-21;")), Contains("unknown mesh format '.step'"));
  CHECK_THROWS_WITH(read_mesh((test::scratch_dir() / "missing.stl").string()), Contains("no such file"));
}

TEST_CASE("read_mesh: OBJ quads are triangulated and counted", "[meshes][io]") {
  const std::string obj =
      "o cube\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n"
      "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n";
  const MeshFile f = read_mesh(write("cube.obj", obj));
  CHECK(f.info.format == "OBJ");
  CHECK(f.info.polygons_triangulated == 6);
  CHECK(f.info.nonplanar_polygons == 0);
  CHECK(f.mesh.triangle_count() == 12);
  const MeshCheck c = check_mesh(f.mesh);
  CHECK(c.ok());
  CHECK_THAT(c.volume, WithinRel(1e-9, 1e-12));  // 1 mm^3 (default unit mm)
}

// ---- The shared real robot meshes (see BLUE_SHARED_DIR/testdata/meshes/SOURCES.md) ----
// Skipped (CTest SKIP_REGULAR_EXPRESSION) when the folder is absent. Each flaw they show is also
// made on purpose in a generated mesh: the "generated twin" tests in real_world_twins.test.cpp.

TEST_CASE("read_mesh: Bolt STLs are binary with a 'solid' header, in metres (200 mm shin 0.227 long)", "[meshes][io][shared]") {
  BLUE_SHARED_MESHES_OR_SKIP(kShared);
  ReadOptions o;
  o.units = LengthUnit::metre;
  const MeshFile f = read_mesh(kShared + "bolt_lower_leg_200mm_left_side.stl", o);
  CHECK(f.info.format == "binary STL");
  CHECK(f.mesh.triangle_count() == 1352);  // (67684 - 84) / 50
  CHECK(any_contains(f.info.notes, "header starts with 'solid'"));
  Eigen::Vector3d lo, hi;
  bounding_box(f.mesh, lo, hi);
  // SOURCES.md: "the 200 mm shin is 0.227 units long".
  CHECK_THAT((hi - lo).maxCoeff(), WithinRel(0.227, 0.01));
  const MeshFile g = read_mesh(kShared + "bolt_lower_leg_left_side.stl", o);
  CHECK(g.info.format == "binary STL");
  CHECK(g.mesh.triangle_count() == 2234);
}

TEST_CASE("read_mesh: the Bolt OBJ has an extra object, listed and selectable", "[meshes][io][shared]") {
  BLUE_SHARED_MESHES_OR_SKIP(kShared);
  ReadOptions o;
  o.units = LengthUnit::metre;
  const MeshFile all = read_mesh(kShared + "bolt_lower_leg_left_side.obj", o);
  INFO(joined(all.info.notes));
  CHECK(all.info.objects.size() == 2);
  CHECK(any_contains(all.info.objects, "Cube"));
  CHECK(any_contains(all.info.notes, "2 objects"));
  o.object = "Bolt_Lower_Leg_Left_Side";
  const MeshFile leg = read_mesh(kShared + "bolt_lower_leg_left_side.obj", o);
  CHECK(leg.mesh.triangle_count() == 2234);  // same as the STL export of the same part
  o.object = "nope";
  CHECK_THROWS_WITH(read_mesh(kShared + "bolt_lower_leg_left_side.obj", o), Contains("no object named 'nope'"));
}

TEST_CASE("read_mesh: the Upkie 3MF declares millimetres and matches the Upkie STL", "[meshes][io][shared]") {
  BLUE_SHARED_MESHES_OR_SKIP(kShared);
  const MeshFile m = read_mesh(kShared + "upkie_tibia.3mf");
  CHECK(m.info.format == "3MF");
  CHECK(m.info.unit == "millimeter");
  CHECK(m.info.unit_source == "3MF unit attribute");
  const MeshFile s = read_mesh(kShared + "upkie_tibia.stl");
  CHECK(s.info.format == "binary STL");
  Eigen::Vector3d lo3, hi3, los, his;
  bounding_box(m.mesh, lo3, hi3);
  bounding_box(s.mesh, los, his);
  CHECK_THAT((hi3 - lo3).maxCoeff(), WithinRel((his - los).maxCoeff(), 1e-3));
  CHECK((his - los).maxCoeff() > 0.05);  // a tibia of some centimetres, in metres
  CHECK((his - los).maxCoeff() < 0.5);
}

// What the checker finds in each shared mesh. Cross-checks: the self-intersection count is
// CGAL PMP's where the mesh is a valid polygon mesh; the Bolt leg STL (float32) and its OBJ
// twin differ by their cracks; the Upkie tibia STL and 3MF hold the same three shells.
TEST_CASE("read_mesh+check: Bolt 200 mm shin is a sound closed solid", "[meshes][io][shared]") {
  BLUE_SHARED_MESHES_OR_SKIP(kShared);
  ReadOptions o;
  o.units = LengthUnit::metre;
  const MeshCheck c = check_mesh(read_mesh(kShared + "bolt_lower_leg_200mm_left_side.stl", o).mesh);
  INFO(joined(c.problems));
  CHECK(c.ok());
  CHECK(c.shells == 1);
}

TEST_CASE("read_mesh+check: Bolt lower-leg STL is open and self-intersecting, its OBJ twin is closed", "[meshes][io][shared]") {
  BLUE_SHARED_MESHES_OR_SKIP(kShared);
  ReadOptions o;
  o.units = LengthUnit::metre;
  const MeshCheck stl = check_mesh(read_mesh(kShared + "bolt_lower_leg_left_side.stl", o).mesh);
  CHECK_FALSE(stl.closed);
  CHECK(stl.boundary_edges > 0);
  CHECK(stl.self_intersecting);
  CHECK(stl.near_coincident_vertex_pairs > 0);
  o.object = "Bolt_Lower_Leg_Left_Side";
  const TriangleMesh leg = read_mesh(kShared + "bolt_lower_leg_left_side.obj", o).mesh;
  const MeshCheck obj = check_mesh(leg);
  INFO(joined(obj.problems));
  CHECK(obj.closed);
  CHECK(obj.bounds_volume());
  // Same part: volumes agree to the size of the cracks.
  CHECK_THAT(obj.volume, WithinRel(stl.volume, 1e-3));
  const auto pmp = pmp_self_intersection_count(leg);
  REQUIRE(pmp.has_value());
  CHECK(obj.self_intersecting_pairs == *pmp);
}

TEST_CASE("read_mesh+check: the whole Bolt OBJ is the leg inside Blender's 2 m default cube", "[meshes][io][shared]") {
  BLUE_SHARED_MESHES_OR_SKIP(kShared);
  ReadOptions o;
  o.units = LengthUnit::metre;
  const MeshCheck c = check_mesh(read_mesh(kShared + "bolt_lower_leg_left_side.obj", o).mesh);
  CHECK(c.shells == 2);
  CHECK(c.nested_shells == 1);  // the leg is inside the cube: overlap
  CHECK_FALSE(c.bounds_volume());
  CHECK_THAT(c.volume, WithinRel(8.0, 1e-4));  // 2 m cube dominates
}

TEST_CASE("read_mesh+check: Upkie tibia STL has an inside-out shell that its 3MF has outward", "[meshes][io][shared]") {
  BLUE_SHARED_MESHES_OR_SKIP(kShared);
  const MeshFile stl = read_mesh(kShared + "upkie_tibia.stl");
  const MeshCheck s = check_mesh(stl.mesh);
  const MeshCheck m = check_mesh(read_mesh(kShared + "upkie_tibia.3mf").mesh);
  CHECK(s.shells == 3);
  CHECK(m.shells == 3);
  CHECK(s.inverted_shells == 1);
  CHECK(m.inverted_shells == 0);
  CHECK(s.degenerate_faces >= 1);
  CHECK(stl.info.zero_stored_normals > 0);
  // |volume| of each shell agrees between the two files (same part, two exports).
  std::vector<double> a, b;
  for (double v : s.shell_volumes) a.push_back(std::abs(v));
  for (double v : m.shell_volumes) b.push_back(std::abs(v));
  std::sort(a.begin(), a.end());
  std::sort(b.begin(), b.end());
  for (int i = 0; i < 3; ++i) CHECK_THAT(a[static_cast<std::size_t>(i)], WithinRel(b[static_cast<std::size_t>(i)], 1e-5));
}

TEST_CASE("read_mesh+check: Upkie knee has zero-area faces and stored normals against the winding", "[meshes][io][shared]") {
  BLUE_SHARED_MESHES_OR_SKIP(kShared);
  const MeshFile f = read_mesh(kShared + "upkie_knee.stl");
  CHECK(f.info.normal_mismatches > 0);
  const MeshCheck c = check_mesh(f.mesh);
  CHECK(c.closed);
  CHECK(c.degenerate_faces > 0);
  CHECK(any_contains(c.problems, "degenerate"));
}

TEST_CASE("read_mesh: the fast binary-STL path agrees with assimp's STL reader on every shared STL", "[meshes][io][shared][independent]") {
  BLUE_SHARED_MESHES_OR_SKIP(kShared);
  for (const char* name : {"bolt_lower_leg_200mm_left_side.stl", "bolt_lower_leg_left_side.stl", "upkie_knee.stl", "upkie_tibia.stl"}) {
    INFO(name);
    ReadOptions fast, slow;
    slow.assimp_for_binary_stl = true;
    const MeshFile a = read_mesh(kShared + name, fast), b = read_mesh(kShared + name, slow);
    CHECK(b.info.format == "binary STL (assimp)");
    CHECK(a.mesh.triangle_count() == b.mesh.triangle_count());
    CHECK(a.mesh.vertex_count() == b.mesh.vertex_count());
    const MeshCheck ca = check_mesh(a.mesh, false), cb = check_mesh(b.mesh, false);
    CHECK_THAT(ca.volume, WithinRel(cb.volume, 1e-12));
    CHECK(ca.boundary_edges == cb.boundary_edges);
  }
}
