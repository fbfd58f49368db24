// Parametric solids as closed outward triangle meshes.
#include "meshes/primitives/primitives.hpp"

#include <array>
#include <cmath>
#include <map>
#include <string>

#include "core/input_error.hpp"
#include "meshes/cgal/polygon_triangulation.hpp"

namespace blue::meshes {
namespace {

void require_positive(double v, const char* what) {
  require(std::isfinite(v) && v > 0, what, v, "m", "must be a finite length > 0");
}
void require_resolution(int n, int min, const char* what) {
  require(n >= min, what, n, "", "must be >= " + std::to_string(min));
}

TriangleMesh from_lists(const std::vector<Eigen::Vector3d>& v, const std::vector<std::array<int, 3>>& f) {
  TriangleMesh m;
  m.V.resize(static_cast<Eigen::Index>(v.size()), 3);
  for (std::size_t i = 0; i < v.size(); ++i) m.V.row(static_cast<Eigen::Index>(i)) = v[i].transpose();
  m.F.resize(static_cast<Eigen::Index>(f.size()), 3);
  for (std::size_t i = 0; i < f.size(); ++i) m.F.row(static_cast<Eigen::Index>(i)) << f[i][0], f[i][1], f[i][2];
  return m;
}

}  // namespace

TriangleMesh make_box(const Eigen::Vector3d& size, int divisions) {
  require_positive(size.x(), "box size x");
  require_positive(size.y(), "box size y");
  require_positive(size.z(), "box size z");
  require_resolution(divisions, 1, "box divisions");
  const int n = divisions;
  std::map<std::array<int, 3>, int> id;  // lattice point -> vertex
  std::vector<Eigen::Vector3d> V;
  std::vector<std::array<int, 3>> F;
  auto vertex = [&](std::array<int, 3> ijk) {
    auto it = id.find(ijk);
    if (it != id.end()) return it->second;
    Eigen::Vector3d p;
    for (int c = 0; c < 3; ++c) p[c] = size[c] * (double(ijk[static_cast<std::size_t>(c)]) / n - 0.5);
    V.push_back(p);
    return id[ijk] = static_cast<int>(V.size()) - 1;
  };
  // Each face: normal axis a, side s; (u, v) = the next two axes, so u x v = +a.
  for (int a = 0; a < 3; ++a)
    for (int s = 0; s < 2; ++s) {
      const int u = (a + 1) % 3, w = (a + 2) % 3;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j) {
          std::array<int, 4> q;
          const int cu[4] = {i, i + 1, i + 1, i}, cv[4] = {j, j, j + 1, j + 1};
          for (int k = 0; k < 4; ++k) {
            std::array<int, 3> ijk;
            ijk[static_cast<std::size_t>(a)] = s ? n : 0;
            ijk[static_cast<std::size_t>(u)] = cu[k];
            ijk[static_cast<std::size_t>(w)] = cv[k];
            q[static_cast<std::size_t>(k)] = vertex(ijk);
          }
          if (s) {
            F.push_back({q[0], q[1], q[2]});
            F.push_back({q[0], q[2], q[3]});
          } else {
            F.push_back({q[0], q[2], q[1]});
            F.push_back({q[0], q[3], q[2]});
          }
        }
    }
  return from_lists(V, F);
}

double loop_area(const Loop& loop) {
  double a = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const auto& p = loop[i];
    const auto& q = loop[(i + 1) % loop.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return 0.5 * a;
}

Loop circle_loop(const Eigen::Vector2d& centre, double radius, int segments) {
  require_positive(radius, "circle radius");
  require_resolution(segments, 3, "circle segments");
  Loop l;
  for (int i = 0; i < segments; ++i) {
    const double t = 2 * M_PI * i / segments;
    l.emplace_back(centre.x() + radius * std::cos(t), centre.y() + radius * std::sin(t));
  }
  return l;
}

Loop rectangle_loop(const Eigen::Vector2d& centre, double lx, double ly) {
  require_positive(lx, "rectangle size x");
  require_positive(ly, "rectangle size y");
  return {centre + Eigen::Vector2d(-lx / 2, -ly / 2), centre + Eigen::Vector2d(lx / 2, -ly / 2),
          centre + Eigen::Vector2d(lx / 2, ly / 2), centre + Eigen::Vector2d(-lx / 2, ly / 2)};
}

TriangleMesh make_extrusion(const Loop& outline, const std::vector<Loop>& holes, double length) {
  require_positive(length, "extrusion length");
  // Orientation: outline counter-clockwise, holes clockwise (so every wall faces outward).
  std::vector<Loop> loops{outline};
  for (const auto& h : holes) loops.push_back(h);
  for (std::size_t l = 0; l < loops.size(); ++l) {
    if (loops[l].size() < 3) throw InputError("extrusion loop " + std::to_string(l) + ": needs >= 3 points");
    const double a = loop_area(loops[l]);
    if (!(std::abs(a) > 0)) throw InputError("extrusion loop " + std::to_string(l) + ": zero area");
    if ((l == 0) != (a > 0)) std::reverse(loops[l].begin(), loops[l].end());
  }
  const auto caps = triangulate_polygon_with_holes(loops);
  std::vector<Eigen::Vector2d> flat;
  std::vector<int> start;
  for (const auto& l : loops) {
    start.push_back(static_cast<int>(flat.size()));
    flat.insert(flat.end(), l.begin(), l.end());
  }
  const int np = static_cast<int>(flat.size());
  std::vector<Eigen::Vector3d> V;
  for (const auto& p : flat) V.emplace_back(p.x(), p.y(), -length / 2);  // bottom: 0..np-1
  for (const auto& p : flat) V.emplace_back(p.x(), p.y(), +length / 2);  // top: np..2np-1
  std::vector<std::array<int, 3>> F;
  for (const auto& t : caps) {
    F.push_back({t[0] + np, t[1] + np, t[2] + np});  // top, counter-clockwise seen from +z
    F.push_back({t[0], t[2], t[1]});                 // bottom, reversed
  }
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const int n = static_cast<int>(loops[l].size()), s = start[l];
    for (int i = 0; i < n; ++i) {
      const int b0 = s + i, b1 = s + (i + 1) % n;
      F.push_back({b0, b1, b1 + np});
      F.push_back({b0, b1 + np, b0 + np});
    }
  }
  return from_lists(V, F);
}

TriangleMesh make_cylinder(double radius, double length, int segments) {
  require_positive(radius, "cylinder radius");
  return make_extrusion(circle_loop({0, 0}, radius, segments), {}, length);
}

TriangleMesh make_tube(double outer_radius, double inner_radius, double length, int segments) {
  require_positive(outer_radius, "tube outer radius");
  require_positive(inner_radius, "tube inner radius");
  require(inner_radius < outer_radius, "tube inner radius", inner_radius, "m", "must be < the outer radius");
  return make_extrusion(circle_loop({0, 0}, outer_radius, segments), {circle_loop({0, 0}, inner_radius, segments)}, length);
}

TriangleMesh make_sphere(double radius, int segments) {
  require_positive(radius, "sphere radius");
  require_resolution(segments, 4, "sphere segments");
  require(segments % 2 == 0, "sphere segments", segments, "", "must be even");
  const int nlon = segments, nlat = segments / 2;
  std::vector<Eigen::Vector3d> V;
  V.emplace_back(0, 0, radius);  // north pole 0
  for (int i = 1; i < nlat; ++i) {
    const double th = M_PI * i / nlat;
    for (int j = 0; j < nlon; ++j) {
      const double ph = 2 * M_PI * j / nlon;
      V.emplace_back(radius * std::sin(th) * std::cos(ph), radius * std::sin(th) * std::sin(ph), radius * std::cos(th));
    }
  }
  V.emplace_back(0, 0, -radius);  // south pole
  const int south = static_cast<int>(V.size()) - 1;
  auto ring = [&](int i, int j) { return 1 + (i - 1) * nlon + (j % nlon); };
  std::vector<std::array<int, 3>> F;
  for (int j = 0; j < nlon; ++j) F.push_back({0, ring(1, j), ring(1, j + 1)});
  for (int i = 1; i + 1 < nlat; ++i)
    for (int j = 0; j < nlon; ++j) {
      F.push_back({ring(i, j), ring(i + 1, j), ring(i + 1, j + 1)});
      F.push_back({ring(i, j), ring(i + 1, j + 1), ring(i, j + 1)});
    }
  for (int j = 0; j < nlon; ++j) F.push_back({south, ring(nlat - 1, j + 1), ring(nlat - 1, j)});
  return from_lists(V, F);
}

}  // namespace blue::meshes
