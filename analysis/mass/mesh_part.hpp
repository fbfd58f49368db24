#pragma once
/// Mass properties of one part given as a triangle mesh: the mesh is checked (closed,
/// manifold, oriented, self-intersections), repaired only when asked, and weighed with a
/// material density and an FDM print model. Used by `blue mass` and by the bodies of a design.
///
/// FDM models (printed materials only; infill is ignored for solid materials):
///  - effective density (default): the part is a uniform solid of density ρ·infill. Assumes the
///    infill fraction is the part's overall solid fraction (true for parts much thicker than
///    their walls, or when "infill" is measured as the filled fraction of the part).
///  - shell plus infill: a solid skin, perimeters of horizontal thickness `wall_thickness`
///    and top/bottom layers of vertical thickness `top_bottom_thickness` along the build
///    direction, and the core at ρ·infill. The skin is modelled to first order as a layer on
///    the surface of normal thickness max(t_wall·sin θ, t_tb·|cos θ|), θ = angle between the face
///    normal and the build direction: m = ρ (f V + (1 − f) Σ t_k A_k), with the matching first
///    and second moments. Valid while the skin is thin compared with the part (skin volume
///    well below the part volume); when the estimated skin volume reaches the part volume
///    the part is taken as solid and a note says so. Slicer gaps, overlaps and the infill
///    pattern's anisotropy are ignored.
/// Slicer defaults assumed when not given: 2 perimeters x 0.4 mm = 0.8 mm walls, 4 layers x
/// 0.2 mm = 0.8 mm top/bottom, build direction +z of the mesh.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "analysis/mass/mass_properties.hpp"
#include "meshes/cgal/mesh_checks.hpp"
#include "meshes/io/read_mesh.hpp"
#include "meshes/mesh.hpp"
#include "meshes/weld.hpp"

namespace blue::mass {

/// How an FDM part is printed.
struct PrintSettings {
  double infill = 1.0;                  ///< infill fraction (0, 1]; 1 = solid
  bool shell_model = false;             ///< false: effective density; true: shell plus infill
  double wall_thickness = 0.8e-3;       ///< [m] perimeters x line width (assumed 2 x 0.4 mm)
  double top_bottom_thickness = 0.8e-3; ///< [m] layers x layer height (assumed 4 x 0.2 mm)
  Eigen::Vector3d build_direction = Eigen::Vector3d::UnitZ();  ///< in the mesh's frame
};

/// Options of mesh_part_mass().
struct MeshPartOptions {
  double density = NAN;      ///< ρ of the solid material [kg/m^3], > 0 (required)
  bool printed = false;      ///< apply `print` (FDM material)
  PrintSettings print;
  bool repair = false;       ///< repair an open/non-manifold/flipped mesh instead of refusing it
  /// Weld vertices closer than this [m] before checking (meshes/weld.hpp), > 0. Unset: no weld,
  /// except that a repair welds with meshes::default_weld_tolerance() first.
  std::optional<double> weld;
  bool check_self_intersections = true;
  /// check_mesh(mesh, check_self_intersections) of this very mesh (bit for bit), when the caller
  /// already has it (the isosurface's check of the optimized shin): taken instead of checking
  /// the mesh again; it gives the same result. Ignored with `weld` (the welded mesh is another
  /// mesh) or when it was made with the other self-intersection setting.
  const meshes::MeshCheck* known_check = nullptr;
};

/// Result: the mass properties in the mesh's frame and everything that was found or done.
struct MeshPartResult {
  MassProperties mp;                    ///< in the mesh's frame, SI
  double effective_density = NAN;       ///< mass / volume [kg/m^3]
  meshes::MeshCheck check;              ///< of the mesh as given (as welded, with `weld`)
  std::optional<meshes::MeshCheck> check_after_repair;
  meshes::RepairReport repair;          ///< what --repair (and the weld) did (empty if nothing)
  std::optional<meshes::WeldReport> weld;  ///< the weld, when one was done
  bool closed = false;                  ///< the mesh as used bounds a volume
  std::vector<std::string> warnings;    ///< flaws that do not stop the computation
  std::vector<std::string> notes;       ///< model assumptions used
};

/// Checks, optionally welds and repairs, and weighs `mesh` (`name` is used in messages). With
/// `weld` the mesh is welded first and checked as welded; a repair welds first too (at the
/// given tolerance or the default one) and its log starts with the weld's summary: how many
/// vertices merged and the largest distance merged.
/// Throws InputError naming `name` when the mesh does not bound a volume (open, non-manifold,
/// inconsistently oriented, self-intersecting, duplicate faces, overlapping shells) and repair
/// is off, or it still does not after repair (holes are never filled); the message lists the
/// problems and suggests --repair. A mesh that is only inside-out is flipped with a warning.
/// A self-intersection that remains after repair is a warning (the overlap counts twice).
MeshPartResult mesh_part_mass(meshes::TriangleMesh mesh, const std::string& name, const MeshPartOptions& options);

/// mesh_part_mass() with a process-wide memo of its results, keyed by everything it reads: the
/// mesh's vertices and faces bit for bit, `name` and every option (so a hit is the same
/// result). The bodies of a design weigh the same parts again in every run of `blue size`,
/// `blue check --assumptions` and `blue diff`; the mesh check (self-intersections) is most of
/// their cost. Thread-safe; the most recent results are kept up to a bounded size. A mesh that
/// is refused throws as mesh_part_mass() does, every time (a failure is not kept).
MeshPartResult mesh_part_mass_memo(const meshes::TriangleMesh& mesh, const std::string& name,
                                   const MeshPartOptions& options);

/// One mesh file read and weighed: what `blue mass FILE` computes for each file (and what
/// tools/bench/mass times). `info` is the reader's account of the file.
struct MeshFileMass {
  meshes::MeshFileInfo info;
  MeshPartResult part;
};

/// Reads `path` (meshes::read_mesh) and weighs its mesh (mesh_part_mass, named by `path`); the
/// mesh is moved, not copied. Throws what those throw.
MeshFileMass mesh_file_mass(const std::string& path, const meshes::ReadOptions& read, const MeshPartOptions& options);

/// FDM mass properties of a closed outward mesh (see the models above). Notes are appended.
MassProperties printed_mass_properties(const meshes::TriangleMesh& mesh, double density, const PrintSettings& print,
                                       std::vector<std::string>& notes);

}  // namespace blue::mass
