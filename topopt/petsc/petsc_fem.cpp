// The distributed grid and the CG + PCMG elasticity solver of the PETSc backend
// (topopt/petsc/simp_petsc.hpp, which documents the method).
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/input_error.hpp"
#include "topopt/petsc/petsc_internal.hpp"

namespace blue::topopt::petsc {

void check(PetscErrorCode code, const char* what) {
  if (code == 0) return;
  const char* text = nullptr;
  PetscErrorMessage(code, &text, nullptr);
  throw ComputationError(std::string("PETSc: ") + what + " failed: " + (text ? text : "error " + std::to_string(code)));
}

const Events& events() {
  static const Events e = [] {
    Events v;
    PetscClassId id = 0;
    PetscClassIdRegister("blue topopt", &id);
    PetscLogEventRegister("BlueAssembleK", id, &v.assemble);
    PetscLogEventRegister("BlueEnergies", id, &v.energies);
    PetscLogEventRegister("BlueFilter", id, &v.filter);
    PetscLogEventRegister("BlueOC", id, &v.oc);
    return v;
  }();
  return e;
}

DistributedGrid::DistributedGrid(const Grid& g, int reach) : grid(g), filter_reach(std::max(1, reach)) {
  const MPI_Comm comm = PETSC_COMM_WORLD;
  BLUE_PETSC(DMDACreate3d(comm, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DMDA_STENCIL_BOX, g.nelx,
                          g.nely, g.nelz, PETSC_DECIDE, PETSC_DECIDE, PETSC_DECIDE, 1, filter_reach, nullptr, nullptr,
                          nullptr, &elements));
  BLUE_PETSC(DMSetUp(elements));
  PetscInt m = 0, n = 0, p = 0;
  BLUE_PETSC(DMDAGetInfo(elements, nullptr, nullptr, nullptr, nullptr, &m, &n, &p, nullptr, nullptr, nullptr, nullptr,
                         nullptr, nullptr));
  const PetscInt *lx = nullptr, *ly = nullptr, *lz = nullptr;
  BLUE_PETSC(DMDAGetOwnershipRanges(elements, &lx, &ly, &lz));
  // Nodes: the element partition, the last rank of each axis also owning the last node layer.
  std::vector<PetscInt> nx(lx, lx + m), ny(ly, ly + n), nz(lz, lz + p);
  ++nx.back();
  ++ny.back();
  ++nz.back();
  BLUE_PETSC(DMDACreate3d(comm, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DMDA_STENCIL_BOX, g.nelx + 1,
                          g.nely + 1, g.nelz + 1, m, n, p, 3, 1, nx.data(), ny.data(), nz.data(), &nodes));
  BLUE_PETSC(DMSetUp(nodes));
  BLUE_PETSC(DMDAGetCorners(elements, &e0[0], &e0[1], &e0[2], &em[0], &em[1], &em[2]));
  BLUE_PETSC(DMDAGetGhostCorners(elements, &eg0[0], &eg0[1], &eg0[2], &egm[0], &egm[1], &egm[2]));
  BLUE_PETSC(DMDAGetCorners(nodes, &n0[0], &n0[1], &n0[2], &nm[0], &nm[1], &nm[2]));
  BLUE_PETSC(DMDAGetGhostCorners(nodes, &g0[0], &g0[1], &g0[2], &gm[0], &gm[1], &gm[2]));
}

DistributedGrid::~DistributedGrid() {
  DMDestroy(&nodes);
  DMDestroy(&elements);
}

std::array<PetscInt, 24> element_local_dofs(const DistributedGrid& d, PetscInt i, PetscInt j, PetscInt k) {
  // KE's node order: (i, j), (i+1, j), (i+1, j+1), (i, j+1) on layer k, then on layer k + 1.
  static constexpr int di[8] = {0, 1, 1, 0, 0, 1, 1, 0};
  static constexpr int dj[8] = {0, 0, 1, 1, 0, 0, 1, 1};
  static constexpr int dk[8] = {0, 0, 0, 0, 1, 1, 1, 1};
  std::array<PetscInt, 24> q{};
  for (int l = 0; l < 8; ++l) {
    const std::int64_t node = d.ghosted_node(i + di[l], j + dj[l], k + dk[l]);
    for (int c = 0; c < 3; ++c) q[static_cast<std::size_t>(3 * l + c)] = static_cast<PetscInt>(3 * node + c);
  }
  return q;
}

namespace {

// Coarse node counts per rank along one axis when the fine axis (node counts `fine` per rank)
// is halved: coarse node I sits on fine node 2 I and belongs to that node's rank. Empty if a
// rank would own no coarse node.
std::vector<PetscInt> coarsen_ownership(const std::vector<PetscInt>& fine, bool halve) {
  if (!halve) return fine;
  std::vector<PetscInt> out;
  PetscInt start = 0;
  for (PetscInt f : fine) {
    const PetscInt c = (start + f + 1) / 2 - (start + 1) / 2;  // even indices in [start, start + f)
    if (c < 1) return {};
    out.push_back(c);
    start += f;
  }
  return out;
}

constexpr PetscInt kCoarsestDofs = 3000;  // stop coarsening at or below this many dofs

}  // namespace

ElasticitySolver::ElasticitySolver(const DistributedGrid& d, const Eigen::Matrix<double, 24, 24>& KE, const std::vector<char>& fixed,
                                   double diagonal, const LinearSolverOptions& options)
    : d_(d), KE_(KE), diagonal_(diagonal), opt_(options) {
  const Grid& g = d.grid;
  // Support flags of the ghosted node box, and the owned supported dofs.
  fixed_ghosted_.assign(static_cast<std::size_t>(3 * d.gm[0] * d.gm[1] * d.gm[2]), 0);
  for (PetscInt k = d.g0[2]; k < d.g0[2] + d.gm[2]; ++k)
    for (PetscInt j = d.g0[1]; j < d.g0[1] + d.gm[1]; ++j)
      for (PetscInt i = d.g0[0]; i < d.g0[0] + d.gm[0]; ++i) {
        const std::int64_t n = g.node(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k));
        const std::int64_t q = d.ghosted_node(i, j, k);
        const bool owned = i >= d.n0[0] && i < d.n0[0] + d.nm[0] && j >= d.n0[1] && j < d.n0[1] + d.nm[1] &&
                           k >= d.n0[2] && k < d.n0[2] + d.nm[2];
        for (int c = 0; c < 3; ++c) {
          const char f = fixed[static_cast<std::size_t>(3 * n + c)];
          fixed_ghosted_[static_cast<std::size_t>(3 * q + c)] = f;
          if (f && owned) owned_fixed_local_.push_back(static_cast<PetscInt>(3 * q + c));
        }
      }
  BLUE_PETSC(DMCreateMatrix(d.nodes, &K_));
  BLUE_PETSC(MatSetOption(K_, MAT_SYMMETRIC, PETSC_TRUE));
  BLUE_PETSC(MatSetOption(K_, MAT_NO_OFF_PROC_ENTRIES, PETSC_TRUE));  // rows are set by their owners
  BLUE_PETSC(DMCreateLocalVector(d.elements, &E_local_));

  // Coarse grids: halve every axis whose element count is even and >= 4 (nested DMDAs).
  PetscInt m = 0, n = 0, p = 0;
  BLUE_PETSC(DMDAGetInfo(d.nodes, nullptr, nullptr, nullptr, nullptr, &m, &n, &p, nullptr, nullptr, nullptr, nullptr,
                         nullptr, nullptr));
  const PetscInt *lx = nullptr, *ly = nullptr, *lz = nullptr;
  BLUE_PETSC(DMDAGetOwnershipRanges(d.nodes, &lx, &ly, &lz));
  std::array<std::vector<PetscInt>, 3> own{std::vector<PetscInt>(lx, lx + m), std::vector<PetscInt>(ly, ly + n),
                                           std::vector<PetscInt>(lz, lz + p)};
  std::array<PetscInt, 3> ne{g.nelx, g.nely, g.nelz};
  DM fine = d.nodes;
  std::vector<DM> fine_to_coarse;  // finest coarse grid first
  std::vector<Mat> interps;        // interps[q]: from fine_to_coarse[q] to the grid above it
  for (;;) {
    if (3 * (ne[0] + 1) * (ne[1] + 1) * (ne[2] + 1) <= kCoarsestDofs) break;
    std::array<bool, 3> halve{};
    bool any = false;
    for (int a = 0; a < 3; ++a) any |= (halve[static_cast<std::size_t>(a)] = ne[a] % 2 == 0 && ne[a] >= 4);
    if (!any) break;
    std::array<std::vector<PetscInt>, 3> cown;
    bool ok = true;
    for (int a = 0; a < 3; ++a) {
      cown[static_cast<std::size_t>(a)] = coarsen_ownership(own[static_cast<std::size_t>(a)], halve[static_cast<std::size_t>(a)]);
      ok = ok && !cown[static_cast<std::size_t>(a)].empty();
    }
    if (!ok) break;  // a rank would own no coarse node: stop here
    for (int a = 0; a < 3; ++a)
      if (halve[static_cast<std::size_t>(a)]) ne[a] /= 2;
    DM coarse = nullptr;
    BLUE_PETSC(DMDACreate3d(PETSC_COMM_WORLD, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DMDA_STENCIL_BOX,
                            ne[0] + 1, ne[1] + 1, ne[2] + 1, m, n, p, 3, 1, cown[0].data(), cown[1].data(),
                            cown[2].data(), &coarse));
    BLUE_PETSC(DMSetUp(coarse));
    Mat P = nullptr;
    BLUE_PETSC(DMCreateInterpolation(coarse, fine, &P, nullptr));
    fine_to_coarse.push_back(coarse);
    interps.push_back(P);
    own = cown;
    fine = coarse;
  }
  coarse_.assign(fine_to_coarse.rbegin(), fine_to_coarse.rend());
  interp_.assign(interps.rbegin(), interps.rend());  // interp_[l - 1]: level l - 1 -> level l
  levels_ = static_cast<int>(coarse_.size()) + 1;

  BLUE_PETSC(KSPCreate(PETSC_COMM_WORLD, &ksp_));
  BLUE_PETSC(KSPSetType(ksp_, KSPCG));
  BLUE_PETSC(KSPSetNormType(ksp_, KSP_NORM_UNPRECONDITIONED));
  BLUE_PETSC(KSPSetTolerances(ksp_, opt_.rtol, 0.0, PETSC_DEFAULT, opt_.max_iterations));
  BLUE_PETSC(KSPSetInitialGuessNonzero(ksp_, PETSC_TRUE));
  BLUE_PETSC(KSPSetConvergenceTest(ksp_, &ElasticitySolver::converged_test, this, nullptr));
  PC pc = nullptr;
  BLUE_PETSC(KSPGetPC(ksp_, &pc));
  const int degree = opt_.mg_smoother_degree > 0 ? opt_.mg_smoother_degree : 2;
  if (levels_ > 1) {
    BLUE_PETSC(PCSetType(pc, PCMG));
    BLUE_PETSC(PCMGSetLevels(pc, levels_, nullptr));
    BLUE_PETSC(PCMGSetType(pc, PC_MG_MULTIPLICATIVE));
    BLUE_PETSC(PCMGSetCycleType(pc, PC_MG_CYCLE_V));
    BLUE_PETSC(PCMGSetGalerkin(pc, PC_MG_GALERKIN_BOTH));
    for (int l = 1; l < levels_; ++l) BLUE_PETSC(PCMGSetInterpolation(pc, l, interp_[static_cast<std::size_t>(l - 1)]));
    // Fine level: lambda_max(D^-1 K) <= mu = lambda_max(diag(KE)^-1 KE) for any moduli (K is a
    // sum of E_e KE over elements; a supported dof's row is d times the identity, eigenvalue 1),
    // so no estimate is needed there (mgcg_hex8's element bound, for point Jacobi).
    const Eigen::Matrix<double, 24, 1> dinv = KE_.diagonal().cwiseSqrt().cwiseInverse();
    const Eigen::Matrix<double, 24, 24> S = dinv.asDiagonal() * KE_ * dinv.asDiagonal();
    const double mu = std::max(1.0, Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 24, 24>>(S).eigenvalues().maxCoeff());
    for (int l = 1; l < levels_; ++l) {
      KSP s = nullptr;
      PC sp = nullptr;
      BLUE_PETSC(PCMGGetSmoother(pc, l, &s));
      BLUE_PETSC(KSPSetType(s, KSPCHEBYSHEV));
      if (l == levels_ - 1) {
        BLUE_PETSC(KSPChebyshevEstEigSet(s, 0.0, 0.0, 0.0, 0.0));  // no estimate
        BLUE_PETSC(KSPChebyshevSetEigenvalues(s, mu, 0.1 * mu));
        BLUE_PETSC(KSPSetTolerances(s, PETSC_DEFAULT, PETSC_DEFAULT, PETSC_DEFAULT, degree));
        BLUE_PETSC(KSPGetPC(s, &sp));
        BLUE_PETSC(PCSetType(sp, PCJACOBI));
        continue;
      }
      // Interval [0.1, 1.1] x lambda_max(D^-1 A), lambda_max from a 10-step CG (Lanczos) estimate
      // (mgcg_hex8's rule on coarse levels); GMRES estimates from a noisy vector came out low
      // enough to make the V-cycle indefinite on SIMP's contrasts.
      BLUE_PETSC(KSPChebyshevEstEigSet(s, 0.0, 0.1, 0.0, 1.1));
      BLUE_PETSC(KSPChebyshevEstEigSetUseNoisy(s, PETSC_TRUE));
      KSP est = nullptr;
      BLUE_PETSC(KSPChebyshevEstEigGetKSP(s, &est));
      if (est) {
        BLUE_PETSC(KSPSetType(est, KSPCG));
        BLUE_PETSC(KSPSetTolerances(est, 1e-12, PETSC_DEFAULT, PETSC_DEFAULT, 10));
      }
      BLUE_PETSC(KSPSetTolerances(s, PETSC_DEFAULT, PETSC_DEFAULT, PETSC_DEFAULT, degree));
      BLUE_PETSC(KSPGetPC(s, &sp));
      BLUE_PETSC(PCSetType(sp, PCJACOBI));
    }
    KSP c = nullptr;
    PC cp = nullptr;
    BLUE_PETSC(PCMGGetCoarseSolve(pc, &c));
    BLUE_PETSC(KSPSetType(c, KSPPREONLY));
    BLUE_PETSC(KSPGetPC(c, &cp));
    BLUE_PETSC(PCSetType(cp, PCREDUNDANT));
  } else {
    BLUE_PETSC(PCSetType(pc, PCREDUNDANT));  // a grid too small to coarsen: direct
  }
  BLUE_PETSC(KSPSetFromOptions(ksp_));
}

ElasticitySolver::~ElasticitySolver() {
  KSPDestroy(&ksp_);
  MatDestroy(&K_);
  VecDestroy(&E_local_);
  for (Mat& P : interp_) MatDestroy(&P);
  for (DM& c : coarse_) DMDestroy(&c);
}

void ElasticitySolver::assemble(Vec E) {
  PetscLogEventBegin(events().assemble, 0, 0, 0, 0);
  BLUE_PETSC(DMGlobalToLocalBegin(d_.elements, E, INSERT_VALUES, E_local_));
  BLUE_PETSC(DMGlobalToLocalEnd(d_.elements, E, INSERT_VALUES, E_local_));
  const PetscScalar* Ev = nullptr;
  BLUE_PETSC(VecGetArrayRead(E_local_, &Ev));
  static constexpr int di[8] = {0, 1, 1, 0, 0, 1, 1, 0};
  static constexpr int dj[8] = {0, 0, 1, 1, 0, 0, 1, 1};
  static constexpr int dk[8] = {0, 0, 0, 0, 1, 1, 1, 1};
  const Grid& g = d_.grid;
  double vals[3 * 81];
  PetscInt rows[3], cols[81];
  // Row block of node (i, j, k): its 3 rows against the 27 nodes around it (slot s = 9 (dz+1) +
  // 3 (dy+1) + (dx+1)), summed over the up to 8 elements that share the node.
  for (PetscInt k = d_.n0[2]; k < d_.n0[2] + d_.nm[2]; ++k)
    for (PetscInt j = d_.n0[1]; j < d_.n0[1] + d_.nm[1]; ++j)
      for (PetscInt i = d_.n0[0]; i < d_.n0[0] + d_.nm[0]; ++i) {
        std::fill(vals, vals + 3 * 81, 0.0);
        for (int s = 0; s < 27; ++s) {
          const PetscInt ni = i + s % 3 - 1, nj = j + (s / 3) % 3 - 1, nk = k + s / 9 - 1;
          const bool inside = ni >= 0 && ni <= g.nelx && nj >= 0 && nj <= g.nely && nk >= 0 && nk <= g.nelz;
          const std::int64_t q = inside ? d_.ghosted_node(ni, nj, nk) : -1;
          for (int c = 0; c < 3; ++c)
            cols[3 * s + c] = inside && !fixed_ghosted_[static_cast<std::size_t>(3 * q + c)] ? static_cast<PetscInt>(3 * q + c) : -1;
        }
        const std::int64_t me = d_.ghosted_node(i, j, k);
        bool row_free[3];
        for (int r = 0; r < 3; ++r) {
          row_free[r] = !fixed_ghosted_[static_cast<std::size_t>(3 * me + r)];
          rows[r] = static_cast<PetscInt>(3 * me + r);
        }
        for (int l = 0; l < 8; ++l) {  // the node is local node l of element (i, j, k) - offset(l)
          const PetscInt ei = i - di[l], ej = j - dj[l], ek = k - dk[l];
          if (ei < 0 || ej < 0 || ek < 0 || ei >= g.nelx || ej >= g.nely || ek >= g.nelz) continue;
          const double Ee = Ev[((static_cast<std::int64_t>(ek - d_.eg0[2]) * d_.egm[1]) + (ej - d_.eg0[1])) * d_.egm[0] +
                               (ei - d_.eg0[0])];
          for (int m = 0; m < 8; ++m) {
            const int s = 9 * (dk[m] - dk[l] + 1) + 3 * (dj[m] - dj[l] + 1) + (di[m] - di[l] + 1);
            for (int r = 0; r < 3; ++r)
              for (int c = 0; c < 3; ++c) vals[r * 81 + 3 * s + c] += Ee * KE_(3 * l + r, 3 * m + c);
          }
        }
        // Supported dofs: the row is d on the diagonal (its column entries are dropped via cols).
        for (int r = 0; r < 3; ++r) {
          if (row_free[r]) continue;
          std::fill(vals + r * 81, vals + (r + 1) * 81, 0.0);
          PetscInt one_col = rows[r];
          BLUE_PETSC(MatSetValuesLocal(K_, 1, &rows[r], 1, &one_col, &diagonal_, INSERT_VALUES));
        }
        for (int r = 0; r < 3; ++r)
          if (row_free[r]) BLUE_PETSC(MatSetValuesLocal(K_, 1, &rows[r], 81, cols, vals + r * 81, INSERT_VALUES));
      }
  BLUE_PETSC(VecRestoreArrayRead(E_local_, &Ev));
  BLUE_PETSC(MatAssemblyBegin(K_, MAT_FINAL_ASSEMBLY));
  BLUE_PETSC(MatAssemblyEnd(K_, MAT_FINAL_ASSEMBLY));
  PetscLogEventEnd(events().assemble, 0, 0, 0, 0);
  BLUE_PETSC(KSPSetOperators(ksp_, K_, K_));
}

PetscErrorCode ElasticitySolver::converged_test(KSP, PetscInt it, PetscReal rnorm, KSPConvergedReason* reason, void* ctx) {
  const ElasticitySolver* self = static_cast<const ElasticitySolver*>(ctx);
  // The mgcg backend's rule: ||f - K u||_2 <= rtol ||f||_2 (free dofs; f is 0 on supported ones).
  if (!std::isfinite(static_cast<double>(rnorm))) *reason = KSP_DIVERGED_NANORINF;
  else if (rnorm <= self->opt_.rtol * self->bnorm_) *reason = KSP_CONVERGED_RTOL;
  else if (it >= self->opt_.max_iterations) *reason = KSP_DIVERGED_ITS;
  else *reason = KSP_CONVERGED_ITERATING;
  return 0;
}

int ElasticitySolver::solve(Vec f, Vec u, double& residual, bool& converged) {
  PetscReal bn = 0;
  BLUE_PETSC(VecNorm(f, NORM_2, &bn));
  bnorm_ = bn;
  if (!(bn > 0)) {
    BLUE_PETSC(VecSet(u, 0.0));
    residual = 0;
    converged = true;
    return 0;
  }
  BLUE_PETSC(KSPSolve(ksp_, f, u));
  zero_fixed(u);  // the coarse correction touches supported dofs; their displacement is 0
  PetscInt its = 0;
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
  PetscReal rn = 0;
  BLUE_PETSC(KSPGetIterationNumber(ksp_, &its));
  BLUE_PETSC(KSPGetConvergedReason(ksp_, &reason));
  BLUE_PETSC(KSPGetResidualNorm(ksp_, &rn));
  if (reason == KSP_DIVERGED_NANORINF)
    throw ComputationError("PETSc CG: the residual became NaN or infinite (is K positive definite? check the supports)");
  residual = rn / bn;
  converged = reason > 0;
  return static_cast<int>(its);
}

void ElasticitySolver::zero_fixed(Vec v) const {
  PetscScalar* a = nullptr;
  BLUE_PETSC(VecGetArray(v, &a));
  for (PetscInt k = d_.n0[2]; k < d_.n0[2] + d_.nm[2]; ++k)
    for (PetscInt j = d_.n0[1]; j < d_.n0[1] + d_.nm[1]; ++j)
      for (PetscInt i = d_.n0[0]; i < d_.n0[0] + d_.nm[0]; ++i) {
        const std::int64_t q = d_.ghosted_node(i, j, k), o = d_.owned_node(i, j, k);
        for (int c = 0; c < 3; ++c)
          if (fixed_ghosted_[static_cast<std::size_t>(3 * q + c)]) a[3 * o + c] = 0.0;
      }
  BLUE_PETSC(VecRestoreArray(v, &a));
}

}  // namespace blue::topopt::petsc
