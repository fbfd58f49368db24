#pragma once
/// Closed, outward-oriented triangle surface of an element-density field on a structured
/// 3D grid (the physical density xPhys of a topology optimization), at a threshold.
///
/// Method (marching tetrahedra on the Freudenthal/Kuhn triangulation):
///  1. Sample points are the element centres, padded all round by one layer of void
///     (density 0), so that the level set never reaches the edge of the sample grid and the
///     surface is always closed. An element of density 1 next to void gives a surface
///     exactly on the element face (threshold 0.5): a full design domain comes out as its box.
///  2. Each cell of 8 neighbouring centres is split into the 6 tetrahedra of the Kuhn
///     triangulation (vertices 000, e_i, e_i+e_j, 111 for each permutation i,j,k of the axes).
///     Every cell uses the same split, so neighbouring tetrahedra share whole faces: the
///     tetrahedra form one conforming simplicial mesh of the padded box.
///  3. The density is interpolated linearly in each tetrahedron (so piecewise linearly and
///     continuously over the box), and the surface is the level set `rho = threshold` of that
///     interpolant: in each tetrahedron a plane section, i.e. one triangle (1 corner on the
///     other side) or one planar convex quad split into two triangles (2 and 2).
///     A sample with rho >= threshold is inside.
///  4. A surface vertex is made once per crossed grid edge (edges are keyed by their origin
///     sample and one of 7 directions), so vertices are welded by construction and adjacent
///     tetrahedra share their surface edges exactly.
///  Why this is closed, manifold and free of self-intersections (no case table to get wrong):
///  the level set of a continuous piecewise-linear function over a conforming tetrahedral mesh,
///  with no sample exactly at the level, is a closed embedded 2-manifold; each of its pieces lies
///  in one tetrahedron and meets the neighbouring pieces only along shared face segments. To keep
///  "no sample exactly at the level" and to avoid zero-area triangles, the edge parameter
///  t = (threshold - rho_a)/(rho_b - rho_a) is clamped to [1e-3, 1 - 1e-3] (a vertex moves at most
///  0.1 % of an edge length): the three vertices of a triangle then lie strictly inside three
///  edges of a tetrahedron that are not in one plane, so no triangle has zero area.
///  Orientation: each triangle's normal points from the inside samples to the outside ones
///  (decided in exact lattice geometry per tetrahedron), so the surface is outward and cavity
///  walls face into the cavity. Cost: O(grid cells); memory O(surface + two sample layers).
///  Compared with marching cubes (Lorensen & Cline 1987) this gives about twice as many
///  triangles, but needs no ambiguity resolution (cf. Nielson & Hamann's asymptotic decider).
///
/// Smoothing (optional): Taubin's lambda|mu filter (G. Taubin, "A signal processing approach to
/// fair surface design", SIGGRAPH 1995), uniform umbrella weights, lambda = 0.5, mu = -0.53 by
/// default, then a volume restoration: the surface is offset along its area-weighted vertex
/// normals by dV / A until the enclosed volume equals the unsmoothed one (to 1e-9 relative),
/// so smoothing never shrinks the part.
///
/// Verification: `density_isosurface` runs `require_valid_solid` on its result (unless told not
/// to), which throws ComputationError naming the failed check (closed, manifold, oriented,
/// outward, degenerate faces, self-intersections), using meshes/cgal's check_mesh().
#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "meshes/cgal/mesh_checks.hpp"
#include "meshes/mesh.hpp"

namespace blue::meshes {

/// Element densities on a structured grid of nelx x nely x nelz hexahedral elements.
/// Element (i, j, k), 0 <= i < nelx along x, j along y, k along z, occupies
/// [origin + (i, j, k) .* h, origin + (i+1, j+1, k+1) .* h] and its density is
/// density[i + nelx * (j + nely * k)] (x fastest, then y, then z).
struct DensityGrid {
  int nelx = 0, nely = 0, nelz = 0;       ///< element counts [-], each >= 1
  double hx = NAN, hy = NAN, hz = NAN;    ///< element edge lengths [m], > 0 (required)
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();  ///< minimum corner of the grid [m]
  std::vector<double> density;            ///< (nelx*nely*nelz) densities [-] in [0, 1]

  /// Linear index of element (i, j, k).
  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(nelx) *
               (static_cast<std::size_t>(j) + static_cast<std::size_t>(nely) * static_cast<std::size_t>(k));
  }
  /// Centre of element (i, j, k) [m].
  Eigen::Vector3d centre(int i, int j, int k) const {
    return origin + Eigen::Vector3d((i + 0.5) * hx, (j + 0.5) * hy, (k + 0.5) * hz);
  }
  /// Number of elements nelx * nely * nelz.
  std::size_t element_count() const {
    return static_cast<std::size_t>(nelx) * static_cast<std::size_t>(nely) * static_cast<std::size_t>(nelz);
  }
};

/// Options of `density_isosurface`.
struct IsosurfaceOptions {
  double threshold = 0.5;            ///< level [-], 0 < threshold < 1
  int smoothing_iterations = 0;      ///< Taubin lambda|mu passes [-], >= 0 (0: no smoothing)
  double taubin_lambda = 0.5;        ///< shrinking step [-], 0 < lambda < 1
  double taubin_mu = -0.53;          ///< inflating step [-], mu < -lambda
  bool verify = true;                ///< run require_valid_solid on the result
  bool check_self_intersections = true;  ///< part of verify (the costly check)
};

/// Result of the topological and geometric checks of a surface mesh. Every flag is meaningful
/// on its own; `failed()` names the first failed check or is empty.
struct SolidCheck {
  bool closed = false;          ///< every edge has exactly two incident faces
  bool manifold = false;        ///< edge- and vertex-manifold (one fan of faces per vertex)
  bool oriented = false;        ///< neighbouring faces traverse their shared edge oppositely
  bool outward = false;         ///< every shell at even nesting depth encloses positive volume,
                                ///< every cavity wall (depth 1) negative (see check_solid)
  bool no_degenerate_faces = false;   ///< no repeated index, no zero-area triangle
  bool self_intersection_checked = false;  ///< whether the next flag was computed
  bool no_self_intersections = false;      ///< no two faces intersect except in shared elements
  std::size_t components = 0;   ///< connected components (via shared edges) [-]
  long euler_characteristic = 0;  ///< V - E + F [-] (2 per sphere, 2 - 2g per genus-g shell)
  double volume = NAN;          ///< enclosed volume (divergence theorem) [m^3]
  double area = NAN;            ///< surface area [m^2]
  std::string checker;          ///< which implementations answered
  std::vector<std::string> problems;  ///< check_mesh()'s one line per problem found
  /// check_mesh()'s own answer that these flags come from (self-intersections as checked): a
  /// later weighing of this very mesh takes it instead of checking the mesh again.
  MeshCheck mesh_check;
  /// Name of the first failed check ("closed", "manifold", ...) or "" when all pass.
  std::string failed() const;
  /// closed && manifold && oriented && outward && no_degenerate_faces (&& no self-
  /// intersections when checked).
  bool valid() const { return failed().empty(); }
};

/// What `density_isosurface` returns. The figures `blue topopt 3d --stl` prints come from here:
/// stl_triangles = triangles, stl_volume_mm3 = volume * 1e9, stl_closed = closed.
struct IsosurfaceResult {
  TriangleMesh mesh;                ///< outward surface [m]
  std::size_t triangles = 0;        ///< mesh.triangle_count() [-]
  double volume = NAN;              ///< volume the surface encloses [m^3]
  double solid_volume = NAN;        ///< sum of density * element volume, the optimizer's [m^3]
  double threshold = NAN;           ///< level used [-]
  int smoothing_iterations = 0;     ///< Taubin passes applied [-]
  bool closed = false;              ///< verified closed, manifold, outward (and, when checked,
                                    ///< free of self-intersections and degenerate faces)
  SolidCheck check;                 ///< the full check (empty when options.verify is false)
  std::vector<std::string> notes;   ///< method and assumptions, for reports
};

/// Isosurface of `grid` at options.threshold (see the file comment for the method).
/// Throws InputError for a bad grid (counts < 1, h not finite and > 0, wrong density size,
/// a density not finite or outside [0, 1] by more than 1e-6, bad options) and
/// ComputationError if the surface fails a check (with options.verify). A field with no
/// element at or above the threshold gives an empty mesh, volume 0 and closed = false.
IsosurfaceResult density_isosurface(const DensityGrid& grid, const IsosurfaceOptions& options = {});

/// Taubin lambda|mu smoothing of `mesh` in place with volume restoration (see file comment).
/// Returns the volume before smoothing [m^3]. Throws InputError for bad lambda/mu/iterations.
double smooth_taubin_volume_preserving(TriangleMesh& mesh, int iterations, double lambda = 0.5,
                                       double mu = -0.53);

/// Volume enclosed by a closed, outward-oriented mesh, by the divergence theorem [m^3]
/// (negative for an inward one).
double enclosed_volume(const TriangleMesh& mesh);

/// Full check of a surface meant to bound a solid: closed, manifold, consistently oriented,
/// degenerate and duplicate faces and (with `self_intersections`) self-intersections from
/// meshes/cgal check_mesh() (CGAL polygon mesh processing); on top of it, what that check does not
/// give: the Euler characteristic and an exact shell-nesting orientation test (each shell's
/// nesting depth is the generalized winding number of the other shells at one of its vertices,
/// Jacobson et al. 2013; depth 0 must enclose positive volume, a cavity wall at depth 1 negative),
/// which also catches a cavity wall flipped to face into the solid. Never throws on a bad mesh.
SolidCheck check_solid(const TriangleMesh& mesh, bool self_intersections = true);

/// Fails loudly: throws ComputationError "<stage>: surface is not <check> (...)" unless
/// check_solid(mesh, self_intersections) is valid. Returns the check.
SolidCheck require_valid_solid(const TriangleMesh& mesh, std::string_view stage,
                               bool self_intersections = true);

}  // namespace blue::meshes
