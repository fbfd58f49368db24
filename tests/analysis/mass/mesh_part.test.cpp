// Tests of analysis/mass/mesh_part's weld: a seamed mesh (copies of the seam points one float
// ulp apart, as in the Bolt lower-leg STL) is refused without --repair, welded and weighed with
// it (the log states how many vertices merged and the largest distance), welded by `weld` alone,
// and `weld:` on a design's mesh part; the shared Bolt STL weighs 4.6558e-5 m^3 with --repair.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>

#include "analysis/design/design.hpp"
#include "core/input_error.hpp"
#include "analysis/mass/bodies.hpp"
#include "analysis/mass/mesh_part.hpp"
#include "meshes/io/read_mesh.hpp"
#include "meshes/io/write_stl.hpp"
#include "meshes/primitives/primitives.hpp"
#include "tests/meshes/test_util.hpp"
#include "tests/meshes/zip_util.hpp"
#include "check/design_inputs.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;
using namespace blue;
using namespace blue::mass;
namespace fs = std::filesystem;

namespace {
// A 60 mm sphere centred at z = 20 mm, seamed along the ring at z = 20 mm: 24 seam points.
meshes::TriangleMesh sphere() {
  meshes::TriangleMesh m = meshes::make_sphere(0.03, 24);
  m.V.col(2).array() += 0.02;
  return m;
}
meshes::TriangleMesh seamed_sphere_read(const std::string& name) {
  const fs::path p = meshes::test::scratch_dir() / name;
  std::size_t k = 0;
  meshes::test::write_bytes(p, meshes::test::seamed_stl_bytes(sphere(), 2, 0.02, 1.0, &k));
  REQUIRE(k == 24);
  meshes::ReadOptions o;
  o.units = meshes::LengthUnit::metre;
  return meshes::read_mesh(p.string(), o).mesh;
}
MeshPartOptions pla() {
  MeshPartOptions o;
  o.density = 1240;
  return o;
}
}  // namespace

TEST_CASE("mesh_part: a seamed STL is refused naming --weld, and --repair welds it at the default tolerance", "[analysis][mass][weld]") {
  const meshes::TriangleMesh m = seamed_sphere_read("mp_seam.stl");
  CHECK_THROWS_WITH(mesh_part_mass(m, "seam.stl", pla()), Contains("seam.stl: not a closed solid") && Contains("--weld TOL"));
  MeshPartOptions o = pla();
  o.repair = true;
  const MeshPartResult r = mesh_part_mass(m, "seam.stl", o);
  REQUIRE(r.weld.has_value());
  CHECK(r.weld->merged_vertices == 24);
  CHECK_THAT(r.weld->tolerance, WithinRel(0.05 * std::ldexp(1.0, -22), 1e-6));  // largest |z| = 0.05 m
  CHECK(r.weld->max_distance <= std::ldexp(1.0, -29));  // a float ulp at z = 0.02 m is 2^-29 m
  REQUIRE_FALSE(r.repair.actions.empty());
  CHECK_THAT(r.repair.actions[0], Contains("welded 24 vertices") && Contains("largest distance merged"));
  REQUIRE(r.check_after_repair.has_value());
  CHECK(r.check_after_repair->ok());
  // The volume is the exact sphere polyhedron's (the STL's float rounding: 1e-6).
  const double v = meshes::check_mesh(sphere()).volume;
  CHECK_THAT(r.mp.volume, WithinRel(v, 1e-6));
  CHECK_THAT(r.mp.mass, WithinRel(1240 * v, 1e-6));
}

TEST_CASE("mesh_part: weld alone (--weld 0.001 mm) closes the seam before the check, no repair needed", "[analysis][mass][weld]") {
  const meshes::TriangleMesh m = seamed_sphere_read("mp_seam2.stl");
  MeshPartOptions o = pla();
  o.weld = 1e-6;  // 0.001 mm
  const MeshPartResult r = mesh_part_mass(m, "seam.stl", o);
  REQUIRE(r.weld.has_value());
  CHECK(r.weld->merged_vertices == 24);
  CHECK(r.check.closed);
  CHECK(r.check.ok());
  CHECK_FALSE(r.check_after_repair.has_value());
  CHECK(r.repair.actions.empty());
  bool noted = false;
  for (const auto& n : r.notes) noted = noted || n.find("seam.stl: welded 24 vertices within 1e-06 m") != std::string::npos;
  CHECK(noted);
  CHECK_THAT(r.mp.volume, WithinRel(meshes::check_mesh(sphere()).volume, 1e-6));
  o.weld = -1e-6;
  CHECK_THROWS_WITH(mesh_part_mass(m, "seam.stl", o), Contains("seam.stl: weld") && Contains("must be > 0"));
}

TEST_CASE("bodies: weld: on a mesh part welds it, and a 3MF's own unit is used when units: is not written", "[analysis][mass][weld]") {
  const fs::path dir = fs::temp_directory_path() / ("blue-mf-bodies-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::size_t k = 0;
  meshes::test::write_bytes(dir / "seam.stl", meshes::test::seamed_stl_bytes(sphere(), 2, 0.02, 1e-3, &k));
  // A 1 cm cube stated in centimetres.
  meshes::test::write_bytes(dir / "cube_cm.3mf", meshes::test::package_3mf(meshes::test::model_3mf(
                                                      meshes::make_box({0.01, 0.01, 0.01}), "centimeter", 1e-2)));
  const std::string head = "design: {name: test}\nrequirements: {max_operating_torque: 2 N*m, min_output_speed: 70 rpm}\n"
                           "bodies:\n  links:\n    - name: A\n      frame: 1\n      parts:\n";
  const auto d = design::load_design_text(
      head + "        - {name: ball, mesh: seam.stl, units: mm, weld: 0.001 mm, material: aluminium_6061_t6}\n"
             "        - {name: cube, mesh: cube_cm.3mf, material: aluminium_6061_t6}\n",
      (dir / "robot.yaml").string());
  const MassResult r = blue::check::compute_body_mass_properties(d);
  const double rho = d.materials.at("aluminium_6061_t6").density;
  // The STL was written in mm from metres: the sphere read back is the same size.
  CHECK_THAT(r.bodies[0].mp.mass, WithinRel(rho * (meshes::check_mesh(sphere()).volume + 1e-6), 1e-6));
  // units: mm given for the centimetre 3MF contradicts it: refused naming the field and the unit.
  const auto bad = design::load_design_text(head + "        - {name: cube, mesh: cube_cm.3mf, units: mm, material: aluminium_6061_t6}\n",
                                            (dir / "robot.yaml").string());
  CHECK_THROWS_WITH(blue::check::compute_body_mass_properties(bad), Contains("units = mm contradicts the file's own unit=\"centimeter\""));
  CHECK_THROWS_WITH(design::load_design_text(head + "        - {name: ball, mesh: seam.stl, weld: 0 mm, material: pla}\n",
                                             (dir / "robot.yaml").string()),
                    Contains("robot.yaml:8: bodies.links[0].parts[0].weld = 0 mm: must be > 0"));
  fs::remove_all(dir);
}

TEST_CASE("mesh_part: the Bolt lower-leg STL, open along 32 seam edges, weighs 4.6558e-5 m^3 with --repair", "[analysis][mass][weld][shared]") {
  BLUE_SHARED_MESHES_OR_SKIP(dir);
  meshes::ReadOptions ro;
  ro.units = meshes::LengthUnit::metre;
  const meshes::MeshFile f = meshes::read_mesh(dir + "bolt_lower_leg_left_side.stl", ro);
  const meshes::MeshCheck before = meshes::check_mesh(f.mesh);
  CHECK(before.boundary_edges == 32);
  MeshPartOptions o = pla();
  o.repair = true;
  const MeshPartResult r = mesh_part_mass(f.mesh, "bolt_lower_leg_left_side.stl", o);
  REQUIRE(r.weld.has_value());
  CHECK(r.weld->merged_vertices == 8);  // 16 seam vertices on the symmetry plane, in pairs
  CHECK(r.weld->max_distance < 1e-15);  // they differ by 3e-19 .. 2.4e-16 m
  REQUIRE(r.check_after_repair.has_value());
  CHECK(r.check_after_repair->closed);
  // Issue 16's figure, and the volume of the closed OBJ export of the same part (to its cracks).
  CHECK_THAT(r.mp.volume, WithinRel(4.6558e-5, 1e-4));
  meshes::ReadOptions oo;
  oo.units = meshes::LengthUnit::metre;
  oo.object = "Bolt_Lower_Leg_Left_Side";
  CHECK_THAT(r.mp.volume, WithinRel(meshes::check_mesh(meshes::read_mesh(dir + "bolt_lower_leg_left_side.obj", oo).mesh).volume, 1e-3));
}

TEST_CASE("mesh_file_mass: reading and weighing a binary STL in one call gives what read_mesh + mesh_part_mass give", "[analysis][mass]") {
  // mesh_file_mass is the function `blue mass FILE` and bench_mass call; it must be that pair.
  // The sphere has more than 65,536 triangles, so the STL is read in more than one block.
  const fs::path p = meshes::test::scratch_dir() / "mesh_file_mass_sphere.stl";
  const meshes::TriangleMesh s = meshes::make_sphere(0.02, 270);
  REQUIRE(s.triangle_count() > 65536);
  meshes::write_stl(p, s);
  MeshPartOptions o;
  o.density = 1240;
  const MeshFileMass both = mesh_file_mass(p.string(), {}, o);
  meshes::MeshFile f = meshes::read_mesh(p.string());
  const MeshPartResult apart = mesh_part_mass(std::move(f.mesh), p.string(), o);
  CHECK(both.info.triangles == s.triangle_count());
  CHECK(both.info.notes == f.info.notes);
  CHECK(both.part.mp.mass == apart.mp.mass);
  CHECK(both.part.mp.com == apart.mp.com);
  CHECK(both.part.mp.inertia_com == apart.mp.inertia_com);
  CHECK(both.part.check.self_intersections_checked);
  CHECK_FALSE(both.part.check.self_intersecting);
  // The 40 mm sphere's polyhedral volume is just under 4/3 pi r^3 (chords inside the sphere).
  CHECK_THAT(both.part.mp.volume, WithinRel(4.0 / 3.0 * M_PI * 0.02 * 0.02 * 0.02, 1e-3));
}

TEST_CASE("mesh_part: a known check of the very mesh (known_check, the isosurface's) is taken instead of checking "
          "again, with the same result, but not after a weld or with the other self-intersection setting",
          "[analysis][mass]") {
  // The check's shin parts weigh the optimized shin the isosurface has just checked (the costly
  // self-intersection search): they take that check. Same mesh, same check, same mass.
  const meshes::TriangleMesh m = sphere();
  const meshes::MeshCheck c = meshes::check_mesh(m, true);
  REQUIRE(c.bounds_volume());
  MeshPartOptions o = pla();
  const MeshPartResult plain = mesh_part_mass(m, "sphere", o);
  o.known_check = &c;
  const MeshPartResult taken = mesh_part_mass(m, "sphere", o);
  CHECK(taken.mp.mass == plain.mp.mass);
  CHECK(taken.mp.com == plain.mp.com);
  CHECK(taken.mp.inertia_com == plain.mp.inertia_com);
  CHECK(taken.check.problems == plain.check.problems);
  CHECK(taken.check.self_intersections_checked);
  // Taken, not computed again: a known check that calls the mesh open refuses it.
  meshes::MeshCheck open = c;
  open.closed = false;
  open.boundary_edges = 1;
  open.problems = {"1 boundary edge (stated by the test)"};
  o.known_check = &open;
  CHECK_THROWS_AS(mesh_part_mass(m, "sphere", o), InputError);
  // A weld makes another mesh, and a check without self-intersections is another check: the
  // mesh is checked itself, and weighs as before.
  MeshPartOptions welded = o;
  welded.weld = 1e-9;
  CHECK(mesh_part_mass(m, "sphere", welded).mp.mass == plain.mp.mass);
  MeshPartOptions fast = o;
  fast.check_self_intersections = false;
  CHECK(mesh_part_mass(m, "sphere", fast).mp.mass == plain.mp.mass);
}
