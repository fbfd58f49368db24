#pragma once
/// A minimum-compliance topology-optimization problem on a structured grid: the grid, the
/// material, the supports, the load cases and the passive (non-design) regions. A `Problem` is
/// a plain value; the optimizer (topopt/simp.hpp) never hard-codes a load or a support
/// (TopOpt_in_PETSc's `SetUpLoadAndBC` does; this does not).
///
/// Grid and numbering (the same as top88.m in 2D and top3d.m in 3D, so results can be compared
/// number for number and the 3D multigrid solver sees the same problem):
///   - the domain is [0, nelx h] x [0, nely h] (x [0, nelz h]), y up, z out of the x-y plane;
///   - node (i, j, k), 0 <= i <= nelx along x, j along y counted from the bottom, k along z,
///     has the 0-based number  k (nelx+1)(nely+1) + i (nely+1) + (nely - j)
///     (columns of nodes, each numbered from the TOP, as top88's `nodenrs`);
///   - element (i, j, k) (lower-left-back corner at node (i, j, k)) has the number
///     k nelx nely + i nely + (nely - 1 - j);
///   - node n carries the dofs 2n, 2n+1 (x, y) in 2D and 3n, 3n+1, 3n+2 (x, y, z) in 3D.
/// A 2D grid has nelz = 0 and is a plate of `thickness` in plane stress.
///
/// Units: SI everywhere ([m], [N], [Pa]). The classic benchmark problems (mbb, cantilever) use
/// h = 1 m, thickness 1 m, E = 1 Pa and a 1 N load, so their compliance [J] has top88's numbers.
#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace blue::topopt {

/// A structured grid of square (2D) or cubic (3D) elements.
struct Grid {
  int nelx = 0;       ///< elements along x [-], >= 2
  int nely = 0;       ///< elements along y [-], >= 2
  int nelz = 0;       ///< elements along z [-], 0 for a 2D grid, else >= 1
  double h = NAN;     ///< element edge length [m], > 0 (required)
  /// Symmetry planes (topopt/symmetry.hpp): mirror[a] true means this grid is the lower half
  /// (along axis a: 0 x, 1 y, 2 z) of a structure that is mirror-symmetric about the plane at
  /// this grid's max side along a (the full structure's mid-plane). A Problem on such a grid
  /// keeps the FULL structure's supports, loads and passive shapes; fixed_dofs(), load_matrix()
  /// and the density filter then give the half's (a roller on the plane, halved loads on it,
  /// filter neighbours mirrored across it). Default: no plane.
  std::array<bool, 3> mirror{{false, false, false}};

  /// True for a hexahedral (3D) grid.
  bool is3d() const { return nelz > 0; }
  /// Spatial dimension, 2 or 3.
  int dim() const { return is3d() ? 3 : 2; }
  /// Number of elements.
  std::int64_t element_count() const {
    return static_cast<std::int64_t>(nelx) * nely * (is3d() ? nelz : 1);
  }
  /// Number of nodes.
  std::int64_t node_count() const {
    return (static_cast<std::int64_t>(nelx) + 1) * (static_cast<std::int64_t>(nely) + 1) *
           (is3d() ? static_cast<std::int64_t>(nelz) + 1 : 1);
  }
  /// Number of degrees of freedom (dim per node).
  std::int64_t dof_count() const { return node_count() * dim(); }
  /// Node number of node (i, j, k) (j from the bottom; k = 0 in 2D). See the file comment.
  std::int64_t node(int i, int j, int k = 0) const {
    return static_cast<std::int64_t>(k) * (nelx + 1) * (nely + 1) +
           static_cast<std::int64_t>(i) * (nely + 1) + (nely - j);
  }
  /// Element number of element (i, j, k) (j from the bottom; k = 0 in 2D).
  std::int64_t element(int i, int j, int k = 0) const {
    return static_cast<std::int64_t>(k) * nelx * nely + static_cast<std::int64_t>(i) * nely +
           (nely - 1 - j);
  }
  /// Position of node n [m] (z = 0 in 2D).
  Eigen::Vector3d node_position(std::int64_t n) const;
  /// Centre of element e [m] (z = 0 in 2D).
  Eigen::Vector3d element_centre(std::int64_t e) const;
  /// Size of the domain [m]: (nelx h, nely h, nelz h) (z = 0 in 2D).
  Eigen::Vector3d extent() const { return Eigen::Vector3d(nelx * h, nely * h, nelz * h); }
  /// True if any symmetry plane is set (see `mirror`).
  bool mirrored() const { return mirror[0] || mirror[1] || mirror[2]; }
  /// The full structure's grid: the element count doubled along every mirrored axis, no planes.
  Grid unfolded() const {
    Grid g = *this;
    if (mirror[0]) g.nelx *= 2;
    if (mirror[1]) g.nely *= 2;
    if (mirror[2]) g.nelz *= 2;
    g.mirror = {{false, false, false}};
    return g;
  }
};

/// Isotropic linear-elastic material of the solid phase and the modified-SIMP void stiffness.
struct SimpMaterial {
  double youngs_modulus = NAN;  ///< E0 [Pa], > 0 (required)
  double poisson_ratio = NAN;   ///< nu [-], in (-1, 0.5) (required)
  double emin_ratio = 1e-9;     ///< Emin / E0 [-], in (0, 1): top88's Emin = 1e-9 with E0 = 1
  double thickness = NAN;       ///< plate thickness [m] (2D plane stress; ignored in 3D), > 0
  /// Strength of the solid phase for stress checks [Pa] (topopt/fe/stress.hpp), > 0; NaN when
  /// the problem has none (the benchmarks). Not used by the optimizer.
  double strength = NAN;
};

/// A side of the domain box.
enum class Side { xmin, xmax, ymin, ymax, zmin, zmax };

/// Which nodes a support or a load acts on.
struct NodeSelection {
  enum class Kind {
    side,   ///< every node on a side of the domain (an edge in 2D, a face in 3D)
    point,  ///< the node nearest to `point`
    box,    ///< every node inside the axis-aligned box [box_min, box_max] (closed, +1e-9 h)
    hole,   ///< the nodes on the boundary of a hole: shared by an element whose centre is inside
            ///< the circle (cylinder) of radius `radius` about `point` (axis `axis` in 3D) and an
            ///< element whose centre is outside; with a non-zero `half`, only the nodes with
            ///< (p - point) . half > 0 (the bearing half facing `half`)
  };
  Kind kind = Kind::point;
  Side side = Side::xmin;                                   ///< for Kind::side
  Eigen::Vector3d point = Eigen::Vector3d::Constant(NAN);   ///< [m] point, or hole centre
  Eigen::Vector3d box_min = Eigen::Vector3d::Constant(NAN); ///< [m] for Kind::box
  Eigen::Vector3d box_max = Eigen::Vector3d::Constant(NAN); ///< [m] for Kind::box
  double radius = NAN;                                      ///< hole radius [m], > 0
  int axis = 2;                                             ///< hole axis in 3D: 0 x, 1 y, 2 z
  Eigen::Vector3d half = Eigen::Vector3d::Zero();           ///< bearing-half direction [-]
  std::string name;                                         ///< for messages ("lower hole")

  static NodeSelection on_side(Side s, std::string name = "");
  static NodeSelection nearest(const Eigen::Vector3d& p, std::string name = "");
  static NodeSelection in_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, std::string name = "");
  static NodeSelection hole_boundary(const Eigen::Vector3d& centre, double radius, int axis = 2,
                                     const Eigen::Vector3d& half = Eigen::Vector3d::Zero(),
                                     std::string name = "");
};

/// Zero displacement of some components on a set of nodes.
struct Support {
  NodeSelection nodes;
  bool fix_x = true, fix_y = true, fix_z = true;  ///< which components are held
};

/// A force on a set of nodes, in one load case.
struct Load {
  NodeSelection nodes;
  Eigen::Vector3d force = Eigen::Vector3d::Zero();  ///< total force [N] (z ignored in 2D)
  enum class Distribution {
    uniform,  ///< the same share on every selected node
    bearing,  ///< for a hole: shares proportional to cos of the angle between the node's radial
              ///< direction and the force (a pin bearing on the hole; nodes with cos <= 0 get none)
    couple,   ///< for a hole: the moment `moment` about the hole's axis as tangential nodal forces
              ///< F_i = M (a x r_i) / sum_j |r_j|^2 (r_i the node's radial vector, a the axis):
              ///< the bolt-group torsion rule, force proportional to the distance; `force` unused
  };
  Distribution distribution = Distribution::uniform;
  double moment = 0.0;  ///< couple [N*m] about the hole axis (+z in 2D), for Distribution::couple
};

/// One load case: its loads and its weight in the objective sum_l w_l f_l^T u_l.
struct LoadCase {
  std::string name;
  double weight = 1.0;  ///< w [-], > 0
  std::vector<Load> loads;
};

/// A passive (non-design) region: its elements are held solid (density 1) or void (0).
/// An element belongs to the shape when its centre does. Shapes are applied in order; a later
/// shape overrides an earlier one on shared elements.
struct PassiveShape {
  enum class Kind {
    circle,     ///< 2D: |c - centre| < radius_outer
    ring,       ///< 2D: radius_inner <= |c - centre| < radius_outer
    rectangle,  ///< 2D/3D box: box_min <= c <= box_max component-wise
    cylinder,   ///< 3D: distance to the axis line < radius_outer, axis coordinate in [axis_min, axis_max]
    tube,       ///< 3D: radius_inner <= distance to the axis < radius_outer, same axis range
    box,        ///< 3D synonym of rectangle
  };
  Kind kind = Kind::circle;
  bool solid = true;                                         ///< true: density 1, false: 0
  Eigen::Vector3d centre = Eigen::Vector3d::Constant(NAN);   ///< [m] (a point on the axis in 3D)
  double radius_inner = 0.0;                                 ///< [m], >= 0, < radius_outer
  double radius_outer = NAN;                                 ///< [m], > 0
  int axis = 2;                                              ///< cylinder axis: 0 x, 1 y, 2 z
  double axis_min = -INFINITY, axis_max = INFINITY;          ///< [m] axis coordinate range
  Eigen::Vector3d box_min = Eigen::Vector3d::Constant(NAN);  ///< [m]
  Eigen::Vector3d box_max = Eigen::Vector3d::Constant(NAN);  ///< [m]
  std::string name;                                          ///< for messages ("upper hole")
};

/// The whole problem. `validate` checks it; the optimizer calls it first.
struct Problem {
  std::string name;                  ///< "mbb", "cantilever", "shin", ...
  Grid grid;
  SimpMaterial material;
  std::vector<Support> supports;     ///< at least one
  std::vector<LoadCase> load_cases;  ///< at least one, each with a non-zero load
  std::vector<PassiveShape> passive;
  std::vector<std::string> notes;    ///< assumptions made when building it (for reports)
};

/// On a mirrored grid (Grid::mirror) the supports, loads and passive shapes describe the full
/// structure: validate() checks them on Grid::unfolded() and checks that they are mirror-
/// symmetric about every plane (check_mirror_symmetry in topopt/symmetry.hpp); fixed_dofs()
/// and load_matrix() are the full structure's restricted to the half, plus the normal
/// component held on each plane, with the forces on a plane node halved per plane.
///
/// Throws InputError naming the field, value and rule for: nelx or nely < 2, nelz < 0, h not
/// finite and > 0, E <= 0, nu outside (-1, 0.5), Emin ratio outside (0, 1), thickness <= 0 (2D),
/// no support, no load case, a weight <= 0, a non-finite force, a passive shape or a node
/// selection that lies (partly) outside the domain or selects nothing, a 3D-only shape on a 2D
/// grid. Also refuses grids with more than 2^31 - 1 dofs.
void validate(const Problem& problem);

/// Most elements along one side of a grid: far beyond any grid one machine solves (16M
/// elements are 256^3), and small enough that every count, product and index below stays in
/// 64-bit integers without overflow.
inline constexpr int kMaxElementsPerSide = 100000;

/// Throws InputError naming the side and kMaxElementsPerSide when nelx, nely or nelz is above
/// it, and naming 2^31 when the grid's degrees of freedom (computed in 64-bit integers, after
/// the sides are checked) would overflow the solvers' 32-bit indices. Called by every problem
/// builder and by validate() before any other product of the counts (`--nelx 2147483647`
/// once wrapped to a negative node count and skipped the memory guard).
void check_grid_size(int nelx, int nely, int nelz);

/// Node numbers selected by `selection` (sorted, unique). Throws InputError if none.
std::vector<std::int64_t> select_nodes(const Grid& grid, const NodeSelection& selection);

/// Per-dof flag: 1 if the dof is held by a support. Size grid.dof_count().
std::vector<char> fixed_dofs(const Problem& problem);

/// The load matrix F (dof_count x load_cases) [N]: column l holds load case l.
Eigen::MatrixXd load_matrix(const Problem& problem);

/// Per-element passive state: 0 design, 1 forced solid, -1 forced void (size element_count).
std::vector<signed char> passive_elements(const Problem& problem);

/// Human description of a selection ("side ymax", "hole 'lower hole' r = 4 mm at (...)").
std::string describe(const NodeSelection& selection);

}  // namespace blue::topopt
