#pragma once
/// Cantilever benchmarks with top88's / top3d's scaling (unit elements, E0 = 1, nu = 0.3,
/// Emin = 1e-9; in SI h = 1 m, t = 1 m, E = 1 Pa, loads in N):
///  - 2D (top88 paper, section 5.1): left edge clamped, unit downward load at the bottom-right
///    node.
///  - 3D (top3d.m's default): the x = 0 face clamped, a downward unit load on every node of the
///    bottom edge of the free end (x = nelx, y = 0, all z), i.e. nelz + 1 N in total.
#include "topopt/problem.hpp"
#include "topopt/simp.hpp"

namespace blue::topopt {

/// 2D cantilever (nelz = 0) or 3D cantilever (nelz >= 1). Throws InputError for bad sizes.
Problem cantilever_problem(int nelx, int nely, int nelz = 0);

/// The optimizer settings of top3d.m's example call top3d(nelx, nely, nelz, 0.3, 3, 1.5): volfrac
/// 0.3, penal 3, rmin 1.5, density filter (top3d's only one), OC, at most `max_iterations`
/// design iterations (top3d's maxloop is 200); every other option at its default.
SimpOptions top3d_simp_options(int max_iterations = 200);

}  // namespace blue::topopt
