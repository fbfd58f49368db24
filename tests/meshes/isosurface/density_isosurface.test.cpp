#include "meshes/isosurface/density_isosurface.hpp"

#include <catch2/catch.hpp>

#include <Eigen/Geometry>

#include <array>
#include <cmath>
#include <functional>
#include <random>

#include "core/input_error.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace blue::meshes;

namespace {

DensityGrid make_grid(int nx, int ny, int nz, double h,
                      const std::function<double(const Eigen::Vector3d&)>& rho,
                      Eigen::Vector3d origin = Eigen::Vector3d::Zero()) {
  DensityGrid g;
  g.nelx = nx;
  g.nely = ny;
  g.nelz = nz;
  g.hx = g.hy = g.hz = h;
  g.origin = origin;
  g.density.resize(g.element_count());
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) g.density[g.index(i, j, k)] = rho(g.centre(i, j, k));
  return g;
}

// Volume fraction of element (i,j,k) inside an implicit solid, by 6^3 sub-samples: what a
// voxelising optimizer would call the element's "true" density.
double coverage(const DensityGrid& g, int i, int j, int k,
                const std::function<bool(const Eigen::Vector3d&)>& inside) {
  const int n = 6;
  int hits = 0;
  for (int a = 0; a < n; ++a)
    for (int b = 0; b < n; ++b)
      for (int c = 0; c < n; ++c) {
        const Eigen::Vector3d p =
            g.origin + Eigen::Vector3d((i + (a + 0.5) / n) * g.hx, (j + (b + 0.5) / n) * g.hy,
                                       (k + (c + 0.5) / n) * g.hz);
        hits += inside(p);
      }
  return static_cast<double>(hits) / (n * n * n);
}

DensityGrid coverage_grid(int nx, int ny, int nz, double h, const std::function<bool(const Eigen::Vector3d&)>& inside) {
  DensityGrid g = make_grid(nx, ny, nz, h, [](const Eigen::Vector3d&) { return 0.0; });
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) g.density[g.index(i, j, k)] = coverage(g, i, j, k, inside);
  return g;
}

// Independent reference: the volume of {rho_PL >= iso}, integrated tetrahedron by tetrahedron
// over the same padded Kuhn triangulation (corner pieces t_b t_c t_d V, and the 2-2 prism as
// three tetrahedra), without building or orienting any surface.
double superlevel_volume_reference(const DensityGrid& g, double iso) {
  const int NX = g.nelx + 2, NY = g.nely + 2, NZ = g.nelz + 2;
  auto s = [&](int I, int J, int K) {
    if (I <= 0 || J <= 0 || K <= 0 || I >= NX - 1 || J >= NY - 1 || K >= NZ - 1) return 0.0;
    return g.density[g.index(I - 1, J - 1, K - 1)];
  };
  auto tet_volume = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                       const Eigen::Vector3d& d) { return std::abs((b - a).dot((c - a).cross(d - a))) / 6.0; };
  const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  double vol = 0.0;
  for (int K = 0; K + 1 < NZ; ++K)
    for (int J = 0; J + 1 < NY; ++J)
      for (int I = 0; I + 1 < NX; ++I)
        for (const auto& p : perm) {
          std::array<Eigen::Vector3d, 4> x;
          std::array<double, 4> f;
          Eigen::Vector3i c(0, 0, 0);
          for (int v = 0; v < 4; ++v) {
            if (v == 3) c = Eigen::Vector3i(1, 1, 1);
            else if (v > 0) c[p[v - 1]] = 1;
            x[v] = Eigen::Vector3d((I + c[0]) * g.hx, (J + c[1]) * g.hy, (K + c[2]) * g.hz);
            f[v] = s(I + c[0], J + c[1], K + c[2]);
          }
          std::vector<int> in, out;
          for (int v = 0; v < 4; ++v) (f[v] >= iso ? in : out).push_back(v);
          const double V = tet_volume(x[0], x[1], x[2], x[3]);
          auto cut = [&](int a, int b) { return x[a] + (iso - f[a]) / (f[b] - f[a]) * (x[b] - x[a]); };
          if (in.size() == 4) vol += V;
          if (in.size() == 1 || in.size() == 3) {
            const int a = in.size() == 1 ? in[0] : out[0];
            std::vector<int> o = in.size() == 1 ? out : in;
            const double corner = tet_volume(x[a], cut(a, o[0]), cut(a, o[1]), cut(a, o[2]));
            vol += in.size() == 1 ? corner : V - corner;
          }
          if (in.size() == 2) {
            // Prism with ends (a, p_ac, p_ad) and (b, p_bc, p_bd): three tetrahedra.
            const int a = in[0], b = in[1], cc = out[0], d = out[1];
            const Eigen::Vector3d A0 = x[a], A1 = cut(a, cc), A2 = cut(a, d);
            const Eigen::Vector3d B0 = x[b], B1 = cut(b, cc), B2 = cut(b, d);
            vol += tet_volume(A0, A1, A2, B2) + tet_volume(A0, A1, B1, B2) + tet_volume(A0, B0, B1, B2);
          }
        }
  return vol;
}

double ball_volume(double r) { return 4.0 / 3.0 * M_PI * r * r * r; }

}  // namespace

TEST_CASE("density_isosurface: one solid element gives the 24-triangle Kuhn star of volume h^3/2",
          "[meshes][isosurface][closed-form]") {
  // Closed form: the centre sample (1) is surrounded by void samples (0); the level set 0.5 of
  // the piecewise-linear interpolant is its star scaled by 1/2 about the centre. The star of a
  // vertex in the Kuhn triangulation is 24 tetrahedra (6 in each of the 2 cells where it is the
  // 000 or 111 corner, 2 in each of the other 6) of volume h^3/6 each: 4 h^3. Scaled by 1/2:
  // h^3/2, 14 vertices (one per incident edge), 24 triangles, Euler characteristic 2.
  const double h = 2e-3;
  DensityGrid g = make_grid(1, 1, 1, h, [](const Eigen::Vector3d&) { return 1.0; });
  const IsosurfaceResult r = density_isosurface(g);
  CHECK(r.triangles == 24);
  CHECK(r.mesh.vertex_count() == 14);
  CHECK_THAT(r.volume, WithinRel(0.5 * h * h * h, 1e-12));
  CHECK_THAT(r.solid_volume, WithinRel(h * h * h, 1e-12));
  CHECK(r.closed);
  CHECK(r.check.euler_characteristic == 2);
  CHECK(r.check.components == 1);
}

TEST_CASE("density_isosurface: a full block's surface lies on the design-domain faces",
          "[meshes][isosurface][closed-form]") {
  // Elements of density 1 next to the void padding: on each face the crossing is at t = 1/2
  // between centres, i.e. exactly on the element face. So the bounding box is the domain.
  const Eigen::Vector3d origin(0.01, -0.02, 0.005);
  DensityGrid g = make_grid(7, 4, 3, 1e-3, [](const Eigen::Vector3d&) { return 1.0; }, origin);
  g.hy = 2e-3;  // anisotropic elements
  const IsosurfaceResult r = density_isosurface(g);
  Eigen::Vector3d lo, hi;
  bounding_box(r.mesh, lo, hi);
  CHECK_THAT(lo.x(), WithinAbs(origin.x(), 1e-15));
  CHECK_THAT(lo.y(), WithinAbs(origin.y(), 1e-15));
  CHECK_THAT(lo.z(), WithinAbs(origin.z(), 1e-15));
  CHECK_THAT(hi.x(), WithinAbs(origin.x() + 7e-3, 1e-15));
  CHECK_THAT(hi.y(), WithinAbs(origin.y() + 8e-3, 1e-15));
  CHECK_THAT(hi.z(), WithinAbs(origin.z() + 3e-3, 1e-15));
  CHECK(r.closed);
  CHECK(r.check.euler_characteristic == 2);
  // Only the edges and corners are chamfered: the volume is below the block's and close to it.
  CHECK(r.volume < r.solid_volume);
  CHECK(r.volume > 0.8 * r.solid_volume);
}

TEST_CASE("density_isosurface: enclosed volume equals the tetrahedron-wise integral of the interpolant",
          "[meshes][isosurface][independent]") {
  // Independent second algorithm: superlevel_volume_reference integrates {rho >= iso} per
  // tetrahedron without a surface. Random densities (seeded), kept 0.02 away from the threshold
  // so that no edge parameter is clamped; the two must agree to rounding.
  std::mt19937 rng(20240611u);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double iso : {0.3, 0.5, 0.7}) {
    DensityGrid g = make_grid(6, 5, 4, 1.5e-3, [&](const Eigen::Vector3d&) {
      double x = u(rng);
      if (std::abs(x - iso) < 0.02) x = iso + (x < iso ? -0.02 : 0.02);
      return x;
    });
    g.hz = 0.7e-3;
    IsosurfaceOptions o;
    o.threshold = iso;
    const IsosurfaceResult r = density_isosurface(g, o);
    const double ref = superlevel_volume_reference(g, iso);
    INFO("threshold " << iso << ", triangles " << r.triangles << ", components " << r.check.components);
    CHECK_THAT(r.volume, WithinRel(ref, 1e-10));
    CHECK(r.closed);
    CHECK(r.check.manifold);
    CHECK(r.check.outward);
  }
}

TEST_CASE("density_isosurface: ball volume within 1 % of 4/3 pi R^3 and second-order convergent",
          "[meshes][isosurface][closed-form]") {
  // Field: rho = clamp(1/2 + (R - |x - c|) / w, 0, 1), w = 4 h: a smooth ramp whose exact level
  // set 1/2 is the sphere |x - c| = R. The surface is the level set of the piecewise-linear
  // interpolant of a concave function, so it lies inside the sphere by O(h^2 / R): the volume
  // error is O((h/R)^2), negative. Measured: -0.78 % at R/h = 8, -0.195 % at R/h = 16 (ratio 4.0),
  // i.e. about -0.5 (h/R)^2.
  const double R = 8e-3;
  auto ball_field = [&](double h) {
    const int n = static_cast<int>(std::ceil(2 * R / h)) + 6;
    const Eigen::Vector3d c = Eigen::Vector3d::Constant(0.5 * n * h) + Eigen::Vector3d(0.13, 0.29, 0.07) * h;
    return make_grid(n, n, n, h, [&, c](const Eigen::Vector3d& x) {
      return std::clamp(0.5 + (R - (x - c).norm()) / (4 * h), 0.0, 1.0);
    });
  };
  const double exact = ball_volume(R);
  const IsosurfaceResult coarse = density_isosurface(ball_field(R / 8));
  const IsosurfaceResult fine = density_isosurface(ball_field(R / 16));
  const double e1 = coarse.volume / exact - 1, e2 = fine.volume / exact - 1;
  INFO("relative volume error R/h=8: " << e1 << ", R/h=16: " << e2);
  CHECK(std::abs(e1) < 0.01);
  CHECK(std::abs(e2) < 0.0025);
  CHECK(e1 < 0);
  CHECK(e2 < 0);
  CHECK(e1 / e2 > 3.0);  // second order: the ratio is 4 in the limit
  CHECK(e1 / e2 < 5.5);
  CHECK(coarse.closed);
  CHECK(fine.closed);
  CHECK(fine.check.components == 1);
  CHECK(fine.check.euler_characteristic == 2);
}

TEST_CASE("density_isosurface: voxel-coverage ball agrees with the analytic and the solid volume",
          "[meshes][isosurface][closed-form]") {
  // A density that is each element's volume fraction inside the ball (what an optimizer's
  // grey boundary looks like). R = 10 h: the 0.5-isosurface volume is within 1 % of 4/3 pi R^3
  // and of the sum of densities (the optimizer's solid volume); measured -0.67 % for both.
  const double h = 1e-3, R = 10e-3;
  const Eigen::Vector3d c(12.3e-3, 12.1e-3, 11.9e-3);
  DensityGrid g = coverage_grid(24, 24, 24, h, [&](const Eigen::Vector3d& x) { return (x - c).norm() < R; });
  const IsosurfaceResult r = density_isosurface(g);
  INFO("iso volume " << r.volume << " solid " << r.solid_volume << " exact " << ball_volume(R));
  CHECK_THAT(r.volume, WithinRel(ball_volume(R), 0.01));
  CHECK_THAT(r.volume, WithinRel(r.solid_volume, 0.01));
  CHECK_THAT(r.solid_volume, WithinRel(ball_volume(R), 0.005));
  CHECK(r.closed);
}

TEST_CASE("density_isosurface: shin-like block with two holes is one closed genus-2 solid",
          "[meshes][isosurface][closed-form]") {
  // A 40 x 12 x 10 mm box with two through holes of diameter 8 mm along z (the shin's two
  // mounting holes), binary densities by element centre and by volume fraction. Topology: one
  // shell of genus 2, so V - E + F = 2 - 2g = -2. Volume: the box minus the holes (closed form);
  // measured -1.4 % (binary: edges chamfered, holes staircased) and -0.5 % (coverage).
  const double h = 1e-3;
  const Eigen::Vector3d c1(8e-3, 6e-3, 0), c2(32e-3, 6e-3, 0);
  auto inside = [&](const Eigen::Vector3d& x) {
    const double d1 = std::hypot(x.x() - c1.x(), x.y() - c1.y());
    const double d2 = std::hypot(x.x() - c2.x(), x.y() - c2.y());
    return d1 > 4e-3 && d2 > 4e-3;
  };
  for (bool binary : {true, false}) {
    DensityGrid g = binary ? make_grid(40, 12, 10, h, [&](const Eigen::Vector3d& x) { return inside(x) ? 1.0 : 0.0; })
                           : coverage_grid(40, 12, 10, h, inside);
    const IsosurfaceResult r = density_isosurface(g);
    const double exact = 40e-3 * 12e-3 * 10e-3 - 2 * M_PI * 16e-6 * 10e-3;
    INFO((binary ? "binary" : "coverage") << ": volume " << r.volume << " exact " << exact);
    CHECK(r.closed);
    CHECK(r.check.components == 1);
    CHECK(r.check.euler_characteristic == -2);
    CHECK_THAT(r.volume, WithinRel(exact, 0.03));
    CHECK_THAT(r.volume, WithinRel(r.solid_volume, 0.03));
  }
}

TEST_CASE("density_isosurface: a ball with a spherical cavity has an inward cavity wall",
          "[meshes][isosurface]") {
  // Two shells: the outer one encloses positive volume, the cavity wall negative; total =
  // outer - cavity. Flipping the whole mesh, or only the cavity, must fail the outward check.
  const double h = 1e-3;
  const Eigen::Vector3d c(10e-3, 10e-3, 10e-3);
  DensityGrid g = make_grid(20, 20, 20, h, [&](const Eigen::Vector3d& x) {
    const double r = (x - c).norm();
    return std::clamp(0.5 + std::min(8e-3 - r, r - 4e-3) / (3 * h), 0.0, 1.0);
  });
  const IsosurfaceResult r = density_isosurface(g);
  CHECK(r.closed);
  CHECK(r.check.components == 2);
  CHECK(r.check.euler_characteristic == 4);
  CHECK_THAT(r.volume, WithinRel(ball_volume(8e-3) - ball_volume(4e-3), 0.02));

  TriangleMesh flipped = r.mesh;
  flipped.F.col(1).swap(flipped.F.col(2));
  CHECK(check_solid(flipped).failed() == "outward oriented");

  // Flip only the faces of the shell nearest the centre (the cavity wall).
  TriangleMesh cavity_flipped = r.mesh;
  for (Eigen::Index f = 0; f < cavity_flipped.F.rows(); ++f) {
    const Eigen::Vector3d p = cavity_flipped.V.row(cavity_flipped.F(f, 0));
    if ((p - c).norm() < 6e-3) std::swap(cavity_flipped.F(f, 1), cavity_flipped.F(f, 2));
  }
  // This is the case meshes/cgal check_mesh() alone accepts (every shell positive), which the
  // winding-number nesting test of check_solid() refuses.
  const SolidCheck bad = check_solid(cavity_flipped);
  CHECK(bad.closed);
  CHECK(bad.oriented);
  CHECK(bad.no_self_intersections);
  CHECK(bad.failed() == "outward oriented");
}

TEST_CASE("density_isosurface: Taubin smoothing keeps the volume and the checks, and rounds the ball",
          "[meshes][isosurface]") {
  // Binary voxel ball: the raw surface is terraced. After 20 lambda|mu passes and the volume
  // restoration, the enclosed volume is unchanged (1e-8), the mean vertex radius too (no
  // shrinking), and the radial scatter of the vertices is smaller (measured: 0.26 mm -> 0.15 mm).
  const double h = 1e-3, R = 7e-3;
  const Eigen::Vector3d c(9.5e-3, 9.5e-3, 9.5e-3);
  DensityGrid g = make_grid(19, 19, 19, h, [&](const Eigen::Vector3d& x) { return (x - c).norm() < R ? 1.0 : 0.0; });
  const IsosurfaceResult raw = density_isosurface(g);
  IsosurfaceOptions o;
  o.smoothing_iterations = 20;
  const IsosurfaceResult smooth = density_isosurface(g, o);
  CHECK_THAT(smooth.volume, WithinRel(raw.volume, 1e-8));
  CHECK(smooth.closed);
  auto mean_radius = [&](const TriangleMesh& m) {
    double mean = 0;
    for (Eigen::Index v = 0; v < m.V.rows(); ++v) mean += (m.V.row(v).transpose() - c).norm();
    return mean / static_cast<double>(m.V.rows());
  };
  auto radial_rms = [&](const TriangleMesh& m) {
    const double mean = mean_radius(m);
    double sq = 0;
    for (Eigen::Index v = 0; v < m.V.rows(); ++v) sq += std::pow((m.V.row(v).transpose() - c).norm() - mean, 2);
    return std::sqrt(sq / static_cast<double>(m.V.rows()));
  };
  const double before = radial_rms(raw.mesh), after = radial_rms(smooth.mesh);
  INFO("radial rms before " << before << " after " << after);
  CHECK(after < 0.6 * before);
  CHECK_THAT(mean_radius(smooth.mesh), WithinRel(mean_radius(raw.mesh), 1e-3));
  CHECK(smooth.triangles == raw.triangles);
}

TEST_CASE("density_isosurface: empty field gives an empty, not-closed result", "[meshes][isosurface]") {
  DensityGrid g = make_grid(3, 3, 3, 1e-3, [](const Eigen::Vector3d&) { return 0.2; });
  const IsosurfaceResult r = density_isosurface(g);
  CHECK(r.triangles == 0);
  CHECK(r.volume == 0.0);
  CHECK_FALSE(r.closed);
  CHECK_THAT(r.solid_volume, WithinRel(27 * 0.2e-9, 1e-12));
}

TEST_CASE("density_isosurface: bad grids and options are InputErrors naming the field",
          "[meshes][isosurface][errors]") {
  DensityGrid g = make_grid(2, 2, 2, 1e-3, [](const Eigen::Vector3d&) { return 1.0; });
  {
    DensityGrid b = g;
    b.density.pop_back();
    CHECK_THROWS_WITH(density_isosurface(b), Contains("expected nelx*nely*nelz = 2*2*2 = 8 values, got 7"));
  }
  {
    DensityGrid b = g;
    b.density[3] = NAN;
    CHECK_THROWS_WITH(density_isosurface(b), Contains("density[3] = nan"));
  }
  {
    DensityGrid b = g;
    b.density[5] = 1.5;
    CHECK_THROWS_AS(density_isosurface(b), blue::InputError);
  }
  {
    DensityGrid b = g;
    b.hx = 0;
    CHECK_THROWS_WITH(density_isosurface(b), Contains("hx = 0 m"));
  }
  {
    DensityGrid b = g;
    b.nely = 0;
    CHECK_THROWS_AS(density_isosurface(b), blue::InputError);
  }
  for (double t : {0.0, 1.0, static_cast<double>(NAN)}) {
    IsosurfaceOptions o;
    o.threshold = t;
    CHECK_THROWS_WITH(density_isosurface(g, o), Contains("isosurface threshold"));
  }
  IsosurfaceOptions o;
  o.smoothing_iterations = -1;
  CHECK_THROWS_AS(density_isosurface(g, o), blue::InputError);
}

TEST_CASE("require_valid_solid: fails loudly naming the broken check", "[meshes][isosurface][errors]") {
  DensityGrid g = make_grid(3, 3, 3, 1e-3, [](const Eigen::Vector3d& x) { return x.x() < 2e-3 ? 1.0 : 0.0; });
  const IsosurfaceResult r = density_isosurface(g);
  REQUIRE(r.closed);
  // Open: drop one face.
  TriangleMesh open = r.mesh;
  open.F.conservativeResize(open.F.rows() - 1, 3);
  CHECK_THROWS_AS(require_valid_solid(open, "test"), blue::ComputationError);
  CHECK_THROWS_WITH(require_valid_solid(open, "test"), Contains("test: surface is not closed"));
  // Inconsistent: flip one face.
  TriangleMesh flip = r.mesh;
  std::swap(flip.F(0, 1), flip.F(0, 2));
  CHECK_THROWS_WITH(require_valid_solid(flip, "test"), Contains("consistently oriented"));
  // Degenerate: collapse one vertex onto another (the mesh stays closed and oriented).
  TriangleMesh degenerate = r.mesh;
  degenerate.V.row(degenerate.F(0, 1)) = degenerate.V.row(degenerate.F(0, 0));
  CHECK_THROWS_WITH(require_valid_solid(degenerate, "test", false), Contains("degenerate"));
  // Non-manifold: two tetrahedra sharing one vertex only.
  TriangleMesh bowtie;
  bowtie.V.resize(7, 3);
  bowtie.V << 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0, 0, 0, -1;
  bowtie.F.resize(8, 3);
  bowtie.F << 0, 2, 1, 0, 1, 3, 0, 3, 2, 1, 2, 3, 0, 4, 5, 0, 6, 4, 0, 5, 6, 4, 6, 5;
  const SolidCheck bc = check_solid(bowtie);
  CHECK(bc.closed);
  CHECK_FALSE(bc.manifold);
  CHECK_THROWS_WITH(require_valid_solid(bowtie, "test", false), Contains("manifold"));
}

TEST_CASE("enclosed_volume: unit cube of 12 outward triangles has volume 1", "[meshes][isosurface][closed-form]") {
  TriangleMesh m;
  m.V.resize(8, 3);
  for (int i = 0; i < 8; ++i) m.V.row(i) << (i & 1), (i >> 1) & 1, (i >> 2) & 1;
  m.F.resize(12, 3);
  m.F << 0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4, 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5;
  CHECK_THAT(enclosed_volume(m), WithinRel(1.0, 1e-15));
  const SolidCheck c = check_solid(m);
  CHECK(c.valid());
  CHECK(c.euler_characteristic == 2);
  CHECK_THAT(c.area, WithinRel(6.0, 1e-15));
}
