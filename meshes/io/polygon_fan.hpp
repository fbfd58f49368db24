#pragma once
/// Internal to meshes/io: splitting a file's polygon into triangles for the readers of our own
/// (OFF, PLY). A polygon of k >= 3 corners becomes the fan (0, i, i+1), exact for convex planar
/// polygons, which is what CAD and scanner exports write; every split polygon is counted in
/// MeshFileInfo::polygons_triangulated, the non-planar ones (corner off the Newell plane by more
/// than 1e-9 of the polygon's size) in nonplanar_polygons, since their volume depends on the
/// split. Polygons of 1 or 2 corners are counted in dropped_points_lines and give no triangle.
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <vector>

#include "meshes/io/read_mesh.hpp"

namespace blue::meshes::detail {

inline void add_polygon_fan(const Vertices& V, const std::vector<int>& poly, std::vector<Eigen::Vector3i>& tris,
                            MeshFileInfo& info) {
  if (poly.size() < 3) {
    ++info.dropped_points_lines;
    return;
  }
  if (poly.size() > 3) {
    ++info.polygons_triangulated;
    Eigen::Vector3d n = Eigen::Vector3d::Zero(), c = Eigen::Vector3d::Zero();
    for (std::size_t a = 0; a < poly.size(); ++a) {
      const Eigen::Vector3d p = V.row(poly[a]).transpose(), q = V.row(poly[(a + 1) % poly.size()]).transpose();
      n += Eigen::Vector3d((p.y() - q.y()) * (p.z() + q.z()), (p.z() - q.z()) * (p.x() + q.x()),
                           (p.x() - q.x()) * (p.y() + q.y()));
      c += p;
    }
    c /= static_cast<double>(poly.size());
    double size = 0, off = 0;
    for (int i : poly) {
      const Eigen::Vector3d d = V.row(i).transpose() - c;
      size = std::max(size, d.norm());
      if (n.norm() > 0) off = std::max(off, std::abs(d.dot(n)) / n.norm());
    }
    if (off > 1e-9 * size) ++info.nonplanar_polygons;
  }
  for (std::size_t k = 1; k + 1 < poly.size(); ++k) tris.emplace_back(poly[0], poly[k], poly[k + 1]);
}

}  // namespace blue::meshes::detail
