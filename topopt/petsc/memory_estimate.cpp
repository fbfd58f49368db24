#include "topopt/petsc/memory_estimate.hpp"

#include <algorithm>

namespace blue::topopt {

std::uint64_t estimate_petsc_memory_per_rank_bytes(const Grid& g, int ranks, int load_cases) {
  const double k = std::max(1, ranks);
  const double cases = std::max(1, load_cases);
  const double nel = static_cast<double>(g.element_count());
  const double nodes = static_cast<double>(g.node_count());
  const double dofs = 3.0 * nodes / k;  // this rank's share
  double bytes = 0;
  bytes += dofs * (81.0 * 12.0 + 8.0);       // fine MPIAIJ stiffness
  bytes += dofs * (81.0 * 12.0) * 2.0 / 7.0;  // Galerkin coarse operators
  bytes += dofs * 27.0 * 12.0 / 7.0;          // interpolation matrices
  bytes += dofs * 8.0 * (2.0 * cases + 12.0); // dof vectors
  bytes += nel / k * (16.0 * 8.0 + 2.0);      // element vectors and flags
  // Replicated setup arrays of the whole grid (peak at setup, freed before the loop).
  const double setup = 3.0 * nodes * (1.0 + 8.0 * cases) + nel;
  bytes += setup;
  // More than one rank: Galerkin's parallel PtAP converts the interpolation to MPIAIJ and holds
  // symbolic work space at set-up (measured with -malloc_view: ~1000 B per local fine dof).
  if (ranks > 1) bytes += dofs * 1000.0;
  bytes += 100.0 * 1024 * 1024;  // PETSc + Open MPI baseline
  return static_cast<std::uint64_t>(bytes);
}

}  // namespace blue::topopt
