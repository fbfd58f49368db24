#pragma once
/// Link (body) mass properties of a robot from its bill of parts: the `bodies:` section of a
/// design file, and what the dynamics model reads (mass, centre of mass and inertia of each
/// body in its link frame).
///
/// Link frames: body i of the chain is the body moved by joint i and its frame is the
/// modified-DH frame {i} of joint i (the `robot:` section; frame 0 is the fixed base, for BLUE
/// the stance shin). Each part is placed in its body's link frame by a pose X_LP
/// (xyz [m], rpy [rad] as URDF: R = Rz(yaw) Ry(pitch) Rx(roll)).
///
/// Parts:
///  - mesh: a file (read_mesh), with units (default mm, or a 3MF's own unit; a `units:` that
///    contradicts a 3MF's unit is an error), material, infill/print model, optional `repair:`
///    and `weld:` (a length: vertices closer than it are merged first, meshes/weld.hpp; a repair
///    without it welds at meshes::default_weld_tolerance);
///  - solid: a parametric solid meshed at `segments` (box, cylinder, tube, sphere, extrusion of
///    an outline with round holes), with material and infill;
///  - purchased: a given mass with a box, cylinder (optionally hollow) or point shape
///    (uniform density inside the shape);
///  any of them may carry `measured_mass`: the inertia is then scaled by measured/modelled and
///  both are reported. A part flagged `optimized_shin: true` is replaced by the topology
///  optimizer's shin mesh when the pipeline passes one (placed by the part's
///  `optimized_pose`, default its own pose).
/// The body's mass properties combine its parts with the parallel-axis theorem about the
/// body's combined centre of mass (mass::combine).
///
/// YAML (values with units; see analysis/design/blue.yaml for the BLUE robot):
///   bodies:
///     weight_limit: 150 N          # optional: robot weight must stay below (check mass.total_weight)
///     segments: 48                 # resolution of curved parametric solids
///     defaults: {material: pla_90, infill: 90 %}
///     links:
///       - name: A
///         frame: 1
///         description: right femur
///         parts:
///           - {name: plate, solid: {shape: box, size: [200 mm, 40 mm, 5 mm]}, pose: {xyz: [0.1 m, 0 m, 0 m]}}
///           - {name: motor, purchased: {mass: 0.2 kg, shape: cylinder, diameter: 37 mm, length: 60 mm}}
///           - {name: cover, mesh: parts/cover.stl, units: mm, material: petg, infill: 30 %, measured_mass: 41 g}
///           - {name: shin, mesh: parts/shin.stl, units: m, weld: 0.001 mm, material: pla}
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <nlohmann/json.hpp>

#include "core/check_result.hpp"
#include "analysis/mass/mass_properties.hpp"
#include "analysis/mass/mesh_part.hpp"
#include "analysis/materials/material.hpp"
#include "meshes/mesh.hpp"

namespace blue::design {
class DesignNode;
}  // namespace blue::design

namespace blue::mass {

/// Most segments per circle of a parametric solid (`bodies.segments`): 1024 gives a sphere
/// of about a million triangles; more is refused at its design line (100000000 once asked
/// for 6.8 GB).
inline constexpr long kMaxBodySegments = 1024;

/// A parametric solid (printed part or purchased shape). Lengths [m].
struct SolidSpec {
  std::string shape;  ///< box | cylinder | tube | sphere | extrusion | point (purchased only)
  Eigen::Vector3d size = Eigen::Vector3d::Constant(NAN);  ///< box sides
  double diameter = NAN;        ///< cylinder, sphere; tube outer diameter
  double inner_diameter = NAN;  ///< tube
  double length = NAN;          ///< cylinder, tube, extrusion (along z of the part)
  std::vector<Eigen::Vector2d> outline;  ///< extrusion outline (xy of the part)
  struct Hole { Eigen::Vector2d center; double diameter = NAN; };
  std::vector<Hole> holes;      ///< extrusion: round through-holes along z
  /// Human description ("box 200 x 40 x 5 mm").
  std::string describe() const;
};

/// One part of a body.
struct PartSpec {
  std::string name;
  /// inertial: mass properties stated by the designer (e.g. from CAD), `inertial: {mass, com,
  /// inertia: {ixx, iyy, izz, ixy, ixz, iyz}}` in the part's frame (pose applies), inertia about
  /// the part's centre of mass in tensor form (ixy = -∫xy dm, as everywhere in this module).
  enum class Kind { mesh, solid, purchased, inertial } kind = Kind::solid;
  std::string where;                ///< "file:line: bodies.links[2].parts[0]" for messages
  std::string mesh_path;            ///< mesh: as written (relative to the design file's folder)
  std::string mesh_units;           ///< mesh: mm | m | in; empty: mm, or a 3MF's own unit
  std::string mesh_object;          ///< mesh: object to keep (multi-object files)
  bool repair = false;              ///< mesh: repair before weighing
  std::optional<double> weld;       ///< mesh: weld vertices closer than this [m] (meshes/weld.hpp)
  SolidSpec solid;                  ///< solid / purchased shape
  std::string material;             ///< solid and mesh parts
  double density = NAN;             ///< [kg/m^3], overrides the material's when given
  PrintSettings print;              ///< printed materials only
  double mass = NAN;                ///< purchased, inertial: [kg]
  Eigen::Vector3d com = Eigen::Vector3d::Zero();          ///< inertial: p_PoPcm_P [m]
  Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();  ///< inertial: I_Pcm_P [kg·m²]
  std::optional<double> measured_mass;  ///< [kg]
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< X_LP
  bool optimized_shin = false;      ///< replaced by the optimizer's shin mesh when given
  Eigen::Isometry3d optimized_pose = Eigen::Isometry3d::Identity();  ///< X_LP of that mesh
  std::string optimized_units = "m";  ///< unit of the optimizer's mesh coordinates (SI: m)
};

/// One body (link) of the robot.
struct BodySpec {
  std::string name;         ///< "A".."F", "r_shin"
  int frame = 0;            ///< DH frame index of its link frame; -1 when not given (a joint tree: the link map places it)
  std::string description;
  std::vector<PartSpec> parts;
};

/// The `bodies:` section.
struct BodiesSpec {
  std::vector<BodySpec> links;
  std::optional<double> weight_limit;  ///< [N]
  int segments = 48;                   ///< resolution of curved parametric solids
  std::map<std::string, Material> materials;  ///< the design's library (copied at parse time)
};

/// Parses `bodies:`. Throws InputError with file:line: path for unknown keys, missing
/// fields, unknown materials, bad shapes, an infill outside (0, 1], i.e. (0, 100] %, duplicate names.
BodiesSpec parse_bodies(const design::DesignNode& node, const std::map<std::string, Material>& materials);

/// Mass properties of one part, in its body's link frame.
struct PartResult {
  std::string name;
  std::string kind;                 ///< "mesh", "solid", "purchased", "optimized shin mesh"
  std::string source;               ///< file path or shape description
  std::string material;             ///< "" for purchased parts
  double infill = 1.0;              ///< [-] (1 for solid materials and purchased parts)
  double density = NAN;             ///< effective density [kg/m^3] (mass / volume; NaN for points)
  MassProperties mp;                ///< in the link frame (measured mass applied)
  double modelled_mass = NAN;       ///< [kg] before any measured mass
  std::optional<double> measured_mass;  ///< [kg]
  /// Axis-aligned bounds of the part in the link frame [m] (a point part: its position).
  Eigen::AlignedBox3d bounds_L;
  std::string where;                ///< the part's file:line and path, for messages
  std::vector<std::string> warnings;
  std::vector<std::string> notes;
};

/// Mass properties of one body, in its link frame.
struct BodyResult {
  std::string name;
  int frame = 0;
  std::string description;
  MassProperties mp;             ///< combined, about the combined COM, in the link frame
  PrincipalAxes principal;       ///< of mp.inertia_com
  std::vector<PartResult> parts;
};

/// The mass stage of the pipeline.
struct MassResult {
  std::vector<BodyResult> bodies;
  double total_mass = 0;           ///< [kg], all bodies
  bool optimized_shin_used = false;
  bool has_shin_part = false;  ///< some part has optimized_shin: true (the JSON names the shin only then)
  std::vector<Check> checks;       ///< mass.total_weight (when weight_limit is given)
  std::vector<std::string> warnings;
  std::vector<std::string> notes;
  /// The body named `name`, or nullptr.
  const BodyResult* find(const std::string& name) const;
};

/// Computes every body of `spec` (the design's `bodies:` section; check/design_inputs.hpp
/// takes it from a Design). `optimized_shin`, when given, is the topology optimizer's shin mesh
/// in metres (in the coordinates its parts' `optimized_pose` expects); it replaces each part
/// flagged `optimized_shin: true`. `base_dir` resolves mesh paths (the design file's folder; ""
/// for the current folder). `gravity` |g| [m/s^2] weighs the robot for `bodies.weight_limit`.
/// `optimized_shin_check`, when given, is meshes::check_mesh() of `optimized_shin` as passed
/// (the isosurface's own check): each shin part in metres takes it instead of checking the same
/// mesh again (MeshPartOptions::known_check; the same result).
/// Throws InputError for unreadable or unusable meshes.
MassResult compute_body_mass_properties(const BodiesSpec& spec, const std::string& base_dir,
                                        const meshes::TriangleMesh* optimized_shin = nullptr, double gravity = 9.81,
                                        const meshes::MeshCheck* optimized_shin_check = nullptr);

/// Mass properties of one part in its link frame (the building block of the above).
PartResult compute_part(const PartSpec& part, const BodiesSpec& spec, const std::string& base_dir,
                        const meshes::TriangleMesh* optimized_shin,
                        const meshes::MeshCheck* optimized_shin_check = nullptr);

/// The mesh of a parametric solid at `segments` (in the part's own frame) [m].
meshes::TriangleMesh solid_mesh(const SolidSpec& solid, int segments);

/// JSON of MassProperties: mass_kg, volume_m3, area_m2, com_m (3), inertia_com_kg_m2 (3x3),
/// principal_moments_kg_m2 (3), principal_axes (3x3, columns).
nlohmann::json to_json(const MassProperties& mp);
/// The `mass` section of `blue check --json`: total_mass_kg, bodies[] (name, frame, mass_kg,
/// com_m, inertia_com_kg_m2, principal_moments_kg_m2, parts[]), checks, warnings, notes.
nlohmann::json to_json(const MassResult& result);

}  // namespace blue::mass
