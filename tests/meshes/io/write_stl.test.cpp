#include "meshes/io/write_stl.hpp"

#include <catch2/catch.hpp>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "core/input_error.hpp"
#include "meshes/io/read_mesh.hpp"
#include "meshes/isosurface/density_isosurface.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace blue::meshes;
namespace fs = std::filesystem;

namespace {

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("blue_write_stl_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Own minimal parse of the binary layout (independent of the project's reader).
std::uint32_t u32(const std::string& b, std::size_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(b[at + static_cast<std::size_t>(i)]);
  return v;
}
float f32(const std::string& b, std::size_t at) {
  const std::uint32_t u = u32(b, at);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

// A small closed outward test solid: the isosurface of a 2x3x2 block [m].
IsosurfaceResult block() {
  DensityGrid g;
  g.nelx = 2;
  g.nely = 3;
  g.nelz = 2;
  g.hx = g.hy = g.hz = 5e-3;
  g.origin = Eigen::Vector3d(0.1, 0.2, -0.05);
  g.density.assign(g.element_count(), 1.0);
  return density_isosurface(g);
}

}  // namespace

TEST_CASE("write_stl: binary layout is 84 + 50 n bytes, mm coordinates, unit outward normals",
          "[meshes][io][stl]") {
  const IsosurfaceResult r = block();
  const fs::path dir = temp_dir("layout");
  const fs::path file = dir / "block.stl";
  const std::uint64_t bytes = write_stl(file, r.mesh);
  const std::string b = slurp(file);
  REQUIRE(b.size() == 84 + 50 * r.triangles);
  CHECK(bytes == b.size());
  CHECK(b.compare(0, 5, "solid") != 0);  // would make sniffing readers take it for ASCII
  CHECK(u32(b, 80) == r.triangles);
  for (std::size_t f = 0; f < r.triangles; ++f) {
    const std::size_t at = 84 + 50 * f;
    Eigen::Vector3d n(f32(b, at), f32(b, at + 4), f32(b, at + 8));
    CHECK_THAT(n.norm(), WithinRel(1.0, 1e-6));
    for (int v = 0; v < 3; ++v)
      for (int k = 0; k < 3; ++k)
        CHECK_THAT(f32(b, at + 12 + 12 * static_cast<std::size_t>(v) + 4 * static_cast<std::size_t>(k)),
                   WithinRel(1000.0 * r.mesh.V(r.mesh.F(static_cast<Eigen::Index>(f), v), k), 1e-6));
    CHECK(b[at + 48] == 0);
    CHECK(b[at + 49] == 0);
  }
  // No temporary file is left behind by the atomic write.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++files;
  }
  CHECK(files == 1);
  fs::remove_all(dir);
}

TEST_CASE("write_stl: binary and ASCII round-trip through read_mesh with volume and topology",
          "[meshes][io][stl]") {
  const IsosurfaceResult r = block();
  const fs::path dir = temp_dir("roundtrip");
  for (StlFormat format : {StlFormat::binary, StlFormat::ascii}) {
    StlWriteOptions o;
    o.format = format;
    o.name = "block";
    const fs::path file = dir / (format == StlFormat::binary ? "b.stl" : "a.stl");
    write_stl(file, r.mesh, o);
    if (format == StlFormat::ascii) {
      const std::string text = slurp(file);
      CHECK(text.rfind("solid block\n", 0) == 0);
      CHECK(text.find("endsolid block\n") != std::string::npos);
    }
    const MeshFile back = read_mesh(file.string());  // STL default unit: mm
    INFO(back.info.format);
    CHECK(back.info.format == (format == StlFormat::binary ? "binary STL" : "ASCII STL"));
    CHECK(back.mesh.triangle_count() == r.triangles);
    CHECK(back.mesh.vertex_count() == r.mesh.vertex_count());  // welded again exactly
    CHECK_THAT(enclosed_volume(back.mesh), WithinRel(r.volume, 1e-6));
    const SolidCheck c = check_solid(back.mesh);
    CHECK(c.valid());
    CHECK(c.euler_characteristic == 2);
    Eigen::Vector3d lo, hi;
    bounding_box(back.mesh, lo, hi);
    CHECK_THAT(lo.x(), WithinAbs(0.1, 1e-7));
    CHECK_THAT(hi.y(), WithinAbs(0.2 + 15e-3, 1e-7));
  }
  fs::remove_all(dir);
}

TEST_CASE("write_stl: refuses non-finite coordinates and bad indices before writing anything",
          "[meshes][io][stl][errors]") {
  const fs::path dir = temp_dir("refuse");
  const fs::path file = dir / "x.stl";
  // A previous good file must survive a refused write.
  const IsosurfaceResult r = block();
  write_stl(file, r.mesh);
  const std::string before = slurp(file);

  TriangleMesh bad = r.mesh;
  bad.V(3, 1) = NAN;
  CHECK_THROWS_AS(write_stl(file, bad), blue::InputError);
  CHECK_THROWS_WITH(write_stl(file, bad), Contains("vertex 3 coordinate y = nan m"));
  bad.V(3, 1) = INFINITY;
  CHECK_THROWS_AS(write_stl(file, bad), blue::InputError);
  bad = r.mesh;
  bad.V(0, 0) = 1e36;  // 1e39 mm does not fit a float32
  CHECK_THROWS_WITH(write_stl(file, bad), Contains("fit a float32"));
  bad = r.mesh;
  bad.F(2, 2) = static_cast<int>(bad.V.rows());
  CHECK_THROWS_WITH(write_stl(file, bad), Contains("face 2 vertex index"));
  StlWriteOptions o;
  o.name = "two\nlines";
  CHECK_THROWS_AS(write_stl(file, r.mesh, o), blue::InputError);
  CHECK(slurp(file) == before);

  // Missing folder and a file in place of the folder: InputError naming it.
  CHECK_THROWS_WITH(write_stl(dir / "missing" / "x.stl", r.mesh), Contains("does not exist"));
  CHECK_THROWS_WITH(write_stl(file / "x.stl", r.mesh), Contains("is a file"));
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    (void)e;
    ++files;
  }
  CHECK(files == 1);
  fs::remove_all(dir);
}

TEST_CASE("write_stl: a header name starting with solid is not written as such", "[meshes][io][stl]") {
  const IsosurfaceResult r = block();
  StlWriteOptions o;
  o.name = "solid part";
  std::ostringstream s;
  write_stl(s, r.mesh, o);
  const std::string b = s.str();
  CHECK(b.compare(0, 5, "solid") != 0);
  CHECK(b.compare(0, 14, "STL solid part") == 0);
  // Zero triangles: a valid 84-byte file.
  std::ostringstream e;
  write_stl(e, TriangleMesh{});
  CHECK(e.str().size() == 84);
}
