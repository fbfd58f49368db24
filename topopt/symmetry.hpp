#pragma once
/// Symmetry planes: solve a mirror-symmetric minimum-compliance problem on half of its domain
/// (a quarter with two planes, an eighth with three) and report the full structure.
///
/// Convention (unambiguous by construction): a symmetry plane along axis a (0 x, 1 y, 2 z) is
/// the MID-PLANE of the full domain, x = nelx h / 2 (y = nely h / 2, z = nelz h / 2). The half
/// kept is the LOWER one, 0 <= x <= nelx h / 2, so the plane is the max side of the half grid
/// (Grid::mirror). The user describes the full structure (grid, supports, loads, passive
/// shapes); the description is kept as is and the half grid carries the planes, so:
///   - the normal displacement of every node on a plane is held (a roller: u_a = 0 there);
///   - a node on a plane carries half of the full structure's force per plane, nodes in the
///     kept half their full force; supports and shapes of the removed half drop out (their
///     mirror images in the kept half remain);
///   - the density filter mirrors its neighbours across the plane (topopt/filter), so the
///     half's filtered field, sensitivities and OC updates equal the full run's on the kept
///     half (to round-off): symmetric designs stay symmetric in the full run, so nothing is lost;
///   - the compliance of the half is c_full / 2 per plane (each half carries half the load
///     through half the structure: c = F^T U sums over the halves); unfold_result() reports
///     the full structure (compliance x 2 per plane, solid volume x 2 per plane, density field
///     mirrored back to the full grid).
/// Exact for linear elasticity with a symmetric problem; a problem whose supports, loads or
/// passive regions are not mirror images of themselves is refused (check_mirror_symmetry).
/// Reference: the symmetry reduction of top88's half MBB beam (Andreassen et al. 2011, sec. 2:
/// "due to symmetry, only the right half is modelled"), generalised to any plane of the grid.
#include <Eigen/Core>

#include <string>
#include <vector>

#include "topopt/problem.hpp"
#include "topopt/simp.hpp"

namespace blue::topopt {

/// "x", "y" or "z" for axis 0, 1, 2.
const char* axis_name(int axis);

/// Parses --symmetry values: each "x", "y" or "z", or a comma list of them ("x,z"); repeated
/// values are merged. Returns the sorted unique axes (0 x, 1 y, 2 z). Throws InputError naming
/// --symmetry for an unknown letter, or z when `three_d` is false.
std::vector<int> parse_symmetry_axes(const std::vector<std::string>& values, bool three_d);

/// Throws InputError if `full` (a problem on a grid without planes) is not mirror-symmetric
/// about its mid-plane normal to `axis`, naming what breaks it: the support (the components it
/// holds at a node and its mirror node), the load case and load (the force at a node and at its
/// mirror node, in N) or the passive shape (an element and its mirror, solid/void/design).
/// Checks the discrete data (selected nodes, nodal forces, passive elements), so a hole or
/// point that is symmetric in millimetres but lands on an asymmetric set of nodes is caught.
/// Tolerance on forces: 1e-9 of the largest nodal force of the load case.
void check_mirror_symmetry(const Problem& full, int axis);

/// The problem on the half domain (see file comment) for each axis in `axes`: the grid's
/// element count along each axis halved and Grid::mirror set; supports, loads, passive
/// shapes unchanged (they keep describing the full structure). Throws InputError for an odd
/// element count (naming --symmetry, the axis and the count), z on a 2D grid, an axis already
/// halved, or an asymmetric problem (check_mirror_symmetry).
Problem halve_by_symmetry(const Problem& full, const std::vector<int>& axes);

/// Axes of the symmetry planes of `grid` (sorted).
std::vector<int> symmetry_axes(const Grid& grid);

/// 2^(number of planes of `grid`): full structure / solved part, for compliance and volume.
double symmetry_factor(const Grid& grid);

/// An element field on a grid with planes, mirrored back to the full grid (Grid::unfolded(),
/// its element numbering). Throws InputError if the size is not grid.element_count().
Eigen::VectorXd unfold_elements(const Grid& grid, const Eigen::VectorXd& values);
/// Same for per-element flags (passive states).
std::vector<signed char> unfold_elements(const Grid& grid, const std::vector<signed char>& values);

/// The full structure's result from a run on a grid with planes: grid unfolded, xPhys and the
/// passive states mirrored, compliance (final and every history line) and solid volume times
/// symmetry_factor(), volume fraction the mean of the full field (equal to the half's); times,
/// iterations and solver statistics unchanged (they are the run's). A result without planes
/// is returned unchanged.
SimpResult unfold_result(const SimpResult& half);

}  // namespace blue::topopt
