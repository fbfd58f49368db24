#pragma once
/// Per-rank memory estimate of the PETSc backend (topopt/petsc/simp_petsc.hpp), without PETSc:
/// the guard of run_simp_petsc and the scaling table of topopt/README.md use it.
///
/// Per rank, for a share nel / ranks of the elements (n = nodes / ranks, 3 n dofs):
///   - fine stiffness (MPIAIJ, 81 nonzeros per row: 8-byte value + 4-byte column index, plus
///     row pointers): 3 n (81 x 12 + 8) bytes;
///   - Galerkin coarse levels (each ~1/8 of the one above, 81..375 nonzeros per row after PtAP
///     of trilinear interpolation; counted as 1/7 of the fine matrix x 2) and the interpolation
///     matrices (27 entries per fine row, 12 B): 3 n x 27 x 12 / 7;
///   - dof vectors: F and U per load case, CG's 4 work vectors, smoother and MG work vectors
///     (~6), ghosted copies (2): 3 n x 8 x (2 cases + 12);
///   - element vectors (x, xPhys, dc, dv, Hs, E, ce, filter ghost copies, OC work: ~16 doubles)
///     and flags: nel x (16 x 8 + 2);
///   - the replicated setup arrays (fixed flags 1 B and F 8 B x cases per dof of the WHOLE grid,
///     passive 1 B per element of the whole grid), freed before the first iteration but counted
///     (the set-up peak overlaps the matrices' allocation);
///   - with more than one rank, the parallel PtAP's MPIAIJ copy of the interpolation and its
///     symbolic work space at set-up: ~1000 B per local dof (PETSc -malloc_view);
///   - PETSc + Open MPI baseline: 100 MiB per rank.
/// Measured peak resident sizes (tools/bench/petsc/bench_petsc, VmHWM of the largest rank) against
/// this estimate: 80x40x40 1 rank 551 MiB (est. 671), 2 ranks 500 MiB (582); 160x80x80 1 rank
/// 4026 MiB (4535), 2 ranks 3578 MiB (3842).
#include <cstdint>

#include "topopt/problem.hpp"

namespace blue::topopt {

/// Estimated peak bytes of one rank of `ranks` (>= 1) for `grid` with `load_cases` cases.
std::uint64_t estimate_petsc_memory_per_rank_bytes(const Grid& grid, int ranks, int load_cases);

}  // namespace blue::topopt
