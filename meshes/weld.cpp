// Tolerance weld of close vertices: see weld.hpp.
#include "meshes/weld.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <unordered_map>
#include <vector>

#include "core/input_error.hpp"

namespace blue::meshes {

std::string WeldReport::summary() const {
  char s[200];
  std::snprintf(s, sizeof s, "welded %zu vertices within %.3g m (largest distance merged %.3g m; %zu faces collapsed)",
                merged_vertices, tolerance, max_distance, collapsed_faces);
  return s;
}

double default_weld_tolerance(const TriangleMesh& mesh) {
  if (mesh.V.rows() == 0) return 0;
  return std::ldexp(mesh.V.cwiseAbs().maxCoeff(), -22);
}

WeldReport weld_vertices(TriangleMesh& mesh, double tolerance) {
  if (!(std::isfinite(tolerance) && tolerance > 0))
    throw InputError("weld tolerance = " + std::to_string(tolerance) + " m: must be > 0 and finite");
  WeldReport r;
  r.tolerance = tolerance;
  const Eigen::Index n = mesh.V.rows();
  if (n == 0) return r;
  Eigen::Vector3d lo, hi;
  bounding_box(mesh, lo, hi);
  // Grid of cells at least `tolerance` wide: every vertex within tolerance of a vertex lies in
  // one of the 27 cells around it. Cells are widened so that cell indices stay below 2^40.
  const double cell = std::max(tolerance, (hi - lo).maxCoeff() * std::ldexp(1.0, -40));
  auto cell_of = [&](Eigen::Index i, int c) { return static_cast<std::int64_t>(std::floor((mesh.V(i, c) - lo[c]) / cell)); };
  auto key = [](std::int64_t x, std::int64_t y, std::int64_t z) {
    std::uint64_t h = static_cast<std::uint64_t>(x) * 0x9E3779B97F4A7C15ull;
    h ^= (static_cast<std::uint64_t>(y) + (h >> 31)) * 0xC2B2AE3D27D4EB4Full;
    h ^= (static_cast<std::uint64_t>(z) + (h >> 29)) * 0x165667B19E3779F9ull;
    return h ^ (h >> 32);
  };
  // Vertices by cell key (hash collisions only add candidates: distances are checked exactly).
  std::unordered_map<std::uint64_t, std::vector<int>> grid;
  grid.reserve(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) grid[key(cell_of(i, 0), cell_of(i, 1), cell_of(i, 2))].push_back(static_cast<int>(i));
  std::vector<int> target(static_cast<std::size_t>(n), -1);
  const double tol2 = tolerance * tolerance;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (target[static_cast<std::size_t>(i)] >= 0) continue;
    target[static_cast<std::size_t>(i)] = static_cast<int>(i);
    const std::int64_t cx = cell_of(i, 0), cy = cell_of(i, 1), cz = cell_of(i, 2);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = grid.find(key(cx + dx, cy + dy, cz + dz));
          if (it == grid.end()) continue;
          for (int j : it->second) {
            if (j <= i || target[static_cast<std::size_t>(j)] >= 0) continue;
            const double d2 = (mesh.V.row(j) - mesh.V.row(i)).squaredNorm();
            if (d2 > tol2) continue;
            target[static_cast<std::size_t>(j)] = static_cast<int>(i);
            ++r.merged_vertices;
            r.max_distance = std::max(r.max_distance, std::sqrt(d2));
          }
        }
  }
  if (r.merged_vertices == 0) return r;
  // Faces on the merged vertices; collapsed ones dropped; unused vertices compacted.
  std::vector<Eigen::Vector3i> faces;
  faces.reserve(static_cast<std::size_t>(mesh.F.rows()));
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    Eigen::Vector3i t;
    for (int c = 0; c < 3; ++c) {
      const int v = mesh.F(f, c);
      if (v < 0 || v >= n) throw InputError("weld: face " + std::to_string(f) + " uses vertex " + std::to_string(v) + " of " + std::to_string(n));
      t[c] = target[static_cast<std::size_t>(v)];
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) {
      ++r.collapsed_faces;
      continue;
    }
    faces.push_back(t);
  }
  std::vector<int> new_index(static_cast<std::size_t>(n), -1);
  int kept = 0;
  std::vector<char> used(static_cast<std::size_t>(n), 0);
  for (const auto& t : faces)
    for (int c = 0; c < 3; ++c) used[static_cast<std::size_t>(t[c])] = 1;
  for (Eigen::Index i = 0; i < n; ++i)
    if (used[static_cast<std::size_t>(i)]) new_index[static_cast<std::size_t>(i)] = kept++;
  Vertices V(kept, 3);
  for (Eigen::Index i = 0; i < n; ++i)
    if (used[static_cast<std::size_t>(i)]) V.row(new_index[static_cast<std::size_t>(i)]) = mesh.V.row(i);
  Faces F(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t f = 0; f < faces.size(); ++f)
    for (int c = 0; c < 3; ++c) F(static_cast<Eigen::Index>(f), c) = new_index[static_cast<std::size_t>(faces[f][c])];
  mesh.V = std::move(V);
  mesh.F = std::move(F);
  return r;
}

}  // namespace blue::meshes
