#pragma once
/// Mesh checks and repair for closed triangle meshes, backed by CGAL's Polygon Mesh Processing
/// (CGAL 5.5). This header includes no CGAL: CGAL lives only in meshes/cgal/*.cpp.
///
/// A mesh is "ok" for mass properties when it is closed (no boundary edges), edge-manifold,
/// consistently oriented with outward normals (positive signed volume), free of
/// self-intersections, degenerate (zero-area) and duplicate faces. Several shells are allowed
/// (an assembly of disjoint closed parts) and reported; a shell inside another (found by the
/// generalized winding number) must be an inward cavity, else the solids overlap.
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "meshes/mesh.hpp"

namespace blue::meshes {

/// Result of check_mesh(). All counts are of the mesh as given (no repair).
struct MeshCheck {
  bool closed = false;             ///< no boundary edges (every edge has exactly two faces)
  bool manifold = false;           ///< every edge has at most two faces and every vertex one fan
  bool outward = false;            ///< consistently oriented and the total signed volume > 0
  bool consistently_oriented = false;  ///< every interior edge is traversed once in each direction
  bool self_intersecting = false;  ///< two non-adjacent faces intersect (only if checked)
  bool self_intersections_checked = false;  ///< false when check_self_intersections was off
  std::size_t shells = 0;            ///< connected components (by shared edges)
  std::size_t degenerate_faces = 0;  ///< zero-area faces (collinear or repeated vertices)
  std::size_t boundary_edges = 0;    ///< edges with exactly one face
  std::size_t non_manifold_edges = 0;  ///< edges with three or more faces
  std::size_t non_manifold_vertices = 0;  ///< vertices whose faces form more than one fan
  std::size_t duplicate_faces = 0;   ///< faces using the same three vertices as an earlier one
  std::size_t inconsistent_edges = 0;  ///< interior edges traversed twice in the same direction
  std::size_t self_intersecting_pairs = 0;  ///< pairs of intersecting faces (if checked)
  std::size_t unreferenced_vertices = 0;  ///< vertices no face uses (harmless, reported)
  std::size_t coincident_vertices = 0;  ///< vertices at exactly the same position as another
  std::size_t near_coincident_vertex_pairs = 0;  ///< distinct vertices closer than the tolerance
  double near_coincident_tolerance = 0;  ///< [m], 1e-6 x bounding-box diagonal
  std::size_t inverted_shells = 0;   ///< closed shells with negative volume that are not cavities
  std::size_t cavities = 0;          ///< negative shells inside a larger positive one
  std::size_t nested_shells = 0;     ///< positive shells inside a positive one (overlap)
  std::vector<double> shell_volumes; ///< signed volume of each shell [m^3]
  std::vector<std::pair<std::size_t, std::size_t>> self_intersection_examples;  ///< first few face pairs
  std::size_t triangles = 0;         ///< faces checked
  double volume = 0;                 ///< signed volume [m^3] (divergence theorem, as given)
  std::vector<std::string> problems; ///< one line per problem found, human-readable
  std::vector<std::string> notes;    ///< harmless findings (several shells, unused vertices)
  /// True when closed, manifold, outward, not self-intersecting, and with no degenerate or
  /// duplicate faces: the mesh bounds a solid whose volume is its signed volume.
  bool ok() const;
  /// True when the signed volume is the volume of a solid up to orientation: closed, manifold,
  /// consistently oriented, no self-intersections, no duplicate faces (degenerate faces
  /// contribute nothing). An inside-out mesh passes (flip it); mass properties require this.
  bool bounds_volume() const;
};

/// Checks `mesh` (see MeshCheck). Self-intersection testing (every pair of faces whose bounding
/// boxes overlap, found on a uniform grid of face boxes or by CGAL's box intersection for very
/// uneven meshes, tested with exact predicates; from 20,000 faces on a second thread beside the
/// other checks, then on both; the slowest part) can be turned off. Never throws on a bad mesh; throws InputError only
/// if a face index is out of range.
MeshCheck check_mesh(const TriangleMesh& mesh, bool check_self_intersections = true);

/// Independent cross-check for tests: the number of self-intersecting face pairs found by
/// CGAL PMP::self_intersections() on a Surface_mesh built from `mesh`, or nullopt when the
/// mesh is not a valid polygon mesh (non-manifold or inconsistently oriented soups).
std::optional<std::size_t> pmp_self_intersection_count(const TriangleMesh& mesh);

/// What repair_mesh() did, one line per action with counts ("removed 3 degenerate faces").
struct RepairReport {
  std::vector<std::string> actions;
  bool changed() const { return !actions.empty(); }
};

/// Repairs in place, reporting every change: merges exactly coincident vertices, removes
/// degenerate (zero-area) and duplicate faces, stitches boundary edges whose endpoints
/// coincide, orients each closed shell consistently and outward (a shell nested inside
/// another as a cavity inward). Never fills holes or removes self-intersections (those change
/// the volume by an amount it cannot know); check_mesh() again afterwards.
RepairReport repair_mesh(TriangleMesh& mesh);

}  // namespace blue::meshes
