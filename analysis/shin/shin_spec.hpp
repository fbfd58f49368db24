#pragma once
/// The `shin:` section of the design file: what the BLUE paper's topology optimization of the
/// shin needs (section "Shin Design"). The paper gives only three facts: "fix the front face of
/// the piece together with its holes with a preservation diameter of 8 mm", "the normal tension
/// force generated in the lower hole corresponding to 150 N", and PLA at 90 % infill for the
/// printed parts. Everything else (domain size, hole positions, ring width, grid, volume
/// fraction, which face is the "front face") is an assumption marked `# assumed:` in
/// analysis/design/blue.yaml. analysis/shin/shin_problem.hpp turns a ShinSpec into a 2D or 3D Problem.
///
/// Geometry: the shin is a plate in its sagittal plane: x across the shin (width), y along it
/// (length, y = 0 at the foot end), z through the thickness. Holes go through the thickness.
#include <string>
#include <vector>

#include "analysis/materials/material.hpp"

namespace blue::design { class DesignNode; }

namespace blue::analysis {

/// One hole of the shin (through the thickness).
struct ShinHole {
  std::string name;       ///< "upper" / "lower"
  double x = NAN;         ///< centre across the width, from the x = 0 side [m]
  double y = NAN;         ///< centre along the length, from the foot end y = 0 [m]
  double diameter = NAN;  ///< preserved hole diameter [m] (the paper: 8 mm)
};

/// One named load case of the shin (the `load_cases:` list, or the single `load:`). The force
/// acts on the bearing half of the hole's boundary (a pin pulling on the hole, cosine
/// distribution); the moment, about the hole's axis (z), is a couple spread over the whole hole
/// boundary as tangential forces (a bolted joint passing a torque). A static load transferred to
/// the loaded hole: with the knee end held, a knee torque tau reacted by the ground at the foot
/// is the tangential force tau / L at the lower hole (L the hole spacing), a ground reaction
/// at the foot is its force plus its moment about the hole, and hip abduction a lateral (z)
/// force (3D only; a 2D plane-stress model cannot carry it and skips it with a note).
struct ShinLoadCase {
  std::string name;               ///< "axial", "bending", ... unique
  double force = 0.0;             ///< magnitude [N] >= 0
  double direction_x = 0.0;       ///< unit direction of the force on the part [-]
  double direction_y = -1.0;      ///< [-]
  double direction_z = 0.0;       ///< [-] (out of plane: 3D only)
  double moment = 0.0;            ///< couple about +z at the hole [N*m]
  std::string hole = "lower";     ///< the loaded hole: lower|upper
  double weight = 1.0;            ///< weight in the summed compliance [-] > 0
};

/// The shin's topology-optimization inputs, SI.
struct ShinSpec {
  double width = NAN;            ///< domain size along x [m] > 0
  double length = NAN;           ///< domain size along y [m] > 0
  double thickness = NAN;        ///< plate thickness along z [m] > 0
  double element_size = NAN;     ///< 2D grid element edge [m] > 0
  double element_size_3d = NAN;  ///< 3D grid element edge [m] > 0
  std::string fixed_face;        ///< side held fixed: xmin|xmax|ymin|ymax (|zmin|zmax in 3D)
  bool fix_holes_on_fixed_face = true;  ///< also fix the boundary of the hole nearest that face
  ShinHole upper_hole, lower_hole;
  double ring_width = NAN;       ///< solid non-design ring around each hole [m] > 0
  double load = NAN;             ///< force of the first load case [N] (the paper: 150 N); see load_cases
  double load_direction_x = 0.0; ///< unit direction of the force on the part (x) [-]
  double load_direction_y = -1.0;///< (y) [-]; default: along the shin, away from the knee
  std::string material_name;     ///< key in the design's material library
  Material material;             ///< resolved material (solid PLA properties)
  double infill = NAN;           ///< infill fraction [-] in (0, 1] (the paper: 90 %)
  double youngs_modulus = NAN;   ///< effective E = infill * E_solid [Pa] (assumed linear rule)
  double volume_fraction = NAN;  ///< volfrac of the optimization [-] in (0, 1]
  double filter_radius = NAN;    ///< rmin [m] > 0
  double penal = 3.0;            ///< SIMP penalty [-] >= 1
  /// Load cases (at least one). `load:` alone gives one case "axial"; `load_cases:` a list.
  /// Optimized together by the weighted sum of compliances (topopt/simp.hpp), checked each.
  std::vector<ShinLoadCase> load_cases;
  /// `load_cases:` entries with `from: dynamics` (name, hole, weight only): `blue check` fills
  /// them after its dynamics stage with the stance leg's peak wrenches at that hole
  /// (analysis/loads/stance_loads.hpp) and checks the optimized shin under them too. They do
  /// not enter the optimization (it runs before the dynamics, which needs the shin's mass).
  std::vector<ShinLoadCase> dynamics_cases;
  /// Strength at the infill for the stress check [Pa]: `strength:` if given, else
  /// infill * (yield strength of the material, or its tensile strength when it has none),
  /// the same linear infill rule as the modulus (assumed).
  double strength = NAN;
  double safety_factor = 2.0;    ///< required n against `strength` [-] >= 1 (the paper's fs = 2)
  /// Largest deflection at the load [m] > 0 (shin.stiffness). Default: 1 % of the hole spacing
  /// (1.3 mm for BLUE: an assumed foot-placement error budget of the stance leg).
  double max_deflection = NAN;
  double nozzle_width = 0.4e-3;  ///< printer nozzle [m] > 0 (assumed: the common 0.4 mm nozzle)
  /// Minimum solid member width [m] >= 0 (`min_member:`; default 2 * nozzle_width). 0 turns the
  /// control off. Applied by the projection filter (analysis/shin/shin_problem.hpp).
  double min_member = NAN;
  /// Build direction for the overhang control: "" (none), or +x|-x|+y|-y (2D and 3D), +z|-z (3D).
  std::string build_direction;
};

/// Parses `shin:`; `materials` is the design's library (find_material). Throws InputError with
/// file:line: path for unknown keys, missing fields, bad units, non-positive sizes, a hole (with
/// its ring) outside the domain, overlapping holes, a zero load direction, an unknown face or
/// material, both or neither of `load:` / `load_cases:`, a duplicate or empty case name, a case
/// with neither force nor moment, a material without strength (and no `strength:`).
///
/// `load_cases:` entries: {name, force: 150 N, direction: [x, y] or [x, y, z], moment: 2 N*m,
/// hole: lower|upper, weight: 1}; force and moment default to 0, the direction to [0, -1].
/// Or {name, from: dynamics, hole, weight}: see `dynamics_cases`.
ShinSpec parse_shin(const design::DesignNode& node, const std::map<std::string, Material>& materials);

}  // namespace blue::analysis
