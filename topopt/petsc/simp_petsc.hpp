#pragma once
/// The 3D SIMP optimization of topopt/simp.hpp distributed with PETSc and MPI (`blue topopt 3d
/// --solver petsc`, run under `mpirun -n K`). Same Problem (loads, supports, passive regions,
/// symmetry planes), same modified SIMP, filter, OC update and stopping rule as run_simp; only
/// the data layout and the linear solver differ:
///   - grid: a PETSc DMDA of nodes ((nelx+1) x (nely+1) x (nelz+1), 3 dofs, box stencil 1) and a
///     DMDA of elements with the same process grid; rank r owns the elements whose lowest-corner
///     node it owns (TopOpt_in_PETSc's layout, Aage, Andreassen & Lazarov, Struct Multidisc
///     Optim 51:565-572, 2015). Every element and node vector (x, xPhys, dc, U, F) is
///     distributed; rank 0 gathers xPhys at the end for the outputs.
///   - stiffness: K(E) = sum_e E_e KE assembled into an MPIAIJ matrix every design iteration,
///     row by row by the rank that owns the node (the moduli of adjacent elements owned by a
///     neighbour come from the element DMDA's ghost layer), so no entry crosses ranks;
///     supported dofs' rows and columns are zero but for a diagonal E0 KE_00 (load 0).
///   - linear solver: PETSc CG (unpreconditioned residual norm, stopped at
///     ||f - K u|| <= rtol ||f|| like the mgcg backend), preconditioned by one V-cycle of PCMG:
///     trilinear DMDA interpolation, Galerkin coarse operators (PCMGSetGalerkin), Chebyshev /
///     point-Jacobi smoothing (degree LinearSolverOptions::mg_smoother_degree, default 2; on the
///     fine level the interval [0.1, 1] x mu with mu = lambda_max(diag(KE)^-1 KE), a bound for
///     any moduli; on coarse levels [0.1, 1.1] x a 10-step CG estimate), and a redundant direct
///     (LU) solve of the coarsest level. Levels: an axis is halved while its element count is even and >= 4
///     (DMDA interpolation needs nested grids; odd axes are kept), until the coarsest level has
///     <= 3000 dofs or nothing can be halved. Warm start from the previous design's U.
///     PETSc options (PETSC_OPTIONS, e.g. -ksp_monitor) are applied after these settings.
///   - filter: top88's neighbourhood filter as a stencil on the element DMDA with a ghost layer
///     of ceil(rmin) - 1 elements (mirror images across symmetry planes included).
///   - OC: top88's bisection, the volume summed with MPI_Allreduce at every step.
/// Supported: 3D grids, filter none / sensitivity / density, optimizer oc. Refused (InputError,
/// naming the option): 2D, heaviside, an overhang build direction, mma / ccsaq.
///
/// Setup builds fixed_dofs(), load_matrix() and passive_elements() of the whole grid on every
/// rank (replicated, freed before the first iteration): O(dofs) bytes per rank at setup.
#include <cstdint>

#include "topopt/problem.hpp"
#include "topopt/simp.hpp"

namespace blue::topopt {

/// What run_simp_petsc returns on each rank.
struct PetscSimpRun {
  SimpResult result;  ///< complete on rank 0 (xPhys gathered); on other ranks everything but
                      ///< xPhys / passive (empty)
  int rank = 0;       ///< this process's rank in PETSC_COMM_WORLD
  int ranks = 1;      ///< size of PETSC_COMM_WORLD
  int levels = 0;     ///< multigrid levels used (fine included)
  std::uint64_t memory_estimate_per_rank_bytes = 0;  ///< estimate_petsc_memory_per_rank_bytes
};

/// Initializes PETSc (and MPI) once per process if not yet done (PetscInitializeNoArguments;
/// options from PETSC_OPTIONS); PetscFinalize runs at exit. Returns this process's rank.
int petsc_rank();
/// Number of ranks of PETSC_COMM_WORLD (initializes as petsc_rank()).
int petsc_ranks();

/// Runs the optimization on all ranks of PETSC_COMM_WORLD (every rank must call it with the
/// same problem and options). `on_iteration` is called on rank 0 only. Throws InputError for a
/// bad problem / options, an unsupported option (see the file comment) or a per-rank memory
/// estimate above the limit (options.memory_limit_bytes, or 80 % of this node's RAM shared by
/// the ranks on the node); ComputationError if PETSc fails or a compliance is not finite.
PetscSimpRun run_simp_petsc(const Problem& problem, const SimpOptions& options,
                            const IterationCallback& on_iteration = {});

}  // namespace blue::topopt
