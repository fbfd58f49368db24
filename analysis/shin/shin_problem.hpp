#pragma once
/// The BLUE shin as a topology-optimization Problem, from the design's `shin:` section
/// (analysis/shin/shin_spec.hpp; the paper's boundary conditions, see there).
///
/// 2D: plane-stress plate width x length of the spec's thickness, element size
/// spec.element_size. 3D: a box width x length x thickness of cubes of spec.element_size_3d.
/// Both: each hole is a void circle (cylinder through the thickness in 3D) of the preserved
/// diameter inside a solid non-design ring of spec.ring_width; the fixed face is held in all
/// directions, and with fix_holes_on_fixed_face so is the boundary of the hole nearer to it;
/// each load case (spec.load_cases) puts its in-plane force on the bearing half of its hole's
/// boundary with a cosine distribution (a pin pulling on the hole), its out-of-plane force (3D
/// only; a 2D model notes and skips it) uniformly on the hole boundary, its moment as a couple
/// (Load::Distribution::couple). Cases are optimized by the weighted sum of their compliances
/// (top88's multiple-load formulation; worst-case was not chosen: the sum keeps OC's update and
/// the exact sensitivities, and the weights let the design state how often each case occurs).
/// Material: effective E =
/// infill * E, nu of the spec's material, Emin = 1e-9 E.
#include "analysis/shin/shin_spec.hpp"
#include "topopt/problem.hpp"
#include "topopt/filter/min_member.hpp"
#include "topopt/simp.hpp"

#include <string>
#include <vector>

namespace blue::analysis {

/// Builds the shin problem; `three_d` picks the hexahedral grid. `nelx` > 0 overrides the
/// element size (h = width / nelx; the length is rounded to whole elements and noted).
/// Throws InputError if the grid is too coarse to represent a hole (< 2 elements across).
topopt::Problem shin_problem(const ShinSpec& spec, bool three_d, int nelx = 0);

/// Filter radius of the spec in elements of the problem's grid (spec.filter_radius / h).
double shin_rmin_elements(const ShinSpec& spec, const topopt::Problem& problem);


/// The options `blue topopt --problem shin` and `blue check` use: volfrac, penal, rmin from the
/// spec, the density filter, and with `printable` the spec's min_member (apply_min_member) and
/// build_direction (SimpOptions::build_direction; topopt::apply_min_member). Notes of what was applied go to `notes`.
topopt::SimpOptions shin_simp_options(const ShinSpec& spec, const topopt::Problem& problem, bool printable,
                              std::vector<std::string>* notes = nullptr);

}  // namespace blue::analysis
