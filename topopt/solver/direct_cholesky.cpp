#include "topopt/solver/direct_cholesky.hpp"

#include <algorithm>

#include "core/input_error.hpp"

namespace blue::topopt {

#ifdef BLUE_HAVE_CHOLMOD
// OpenBLAS's thread count, when the BLAS under CHOLMOD is OpenBLAS (weak: absent otherwise).
extern "C" void openblas_set_num_threads(int) __attribute__((weak));
// OpenBLAS's (pthreads build) shutdown of its worker threads (weak: absent otherwise).
extern "C" void blas_thread_shutdown_(void) __attribute__((weak));

namespace {
// OpenBLAS starts its worker threads when it is loaded, and each spins (sched_yield) for 2^28
// TSC cycles before it sleeps: measured (perf, issue 28) 0.12 s of a second core at the start
// of every process that links CHOLMOD, whether it solves anything or not (bench_topopt --top3d
// 30 10 2 ...: about 1 ms of CPU per design iteration). This process's static initialisers run
// after the libraries' own, so the threads exist here and are stopped at once; a later
// multithreaded BLAS call (a direct solve of >= kSerialBlasBelowDofs) starts them again
// (OpenBLAS 0.3.21: exec_blas_async re-runs blas_thread_init).
const bool kBlasThreadsStopped = [] {
  if (blas_thread_shutdown_) blas_thread_shutdown_();
  return true;
}();
}  // namespace
#endif

namespace {
// Below this many free dofs the supernodes are small and BLAS threads only wait on each other:
// measured on 2 cores with the other core busy (ctest -j2, a compile), a 40 x 160 plane-stress
// grid (13k dofs) factorises in 41 ms with one OpenBLAS thread and in 408 ms with two.
constexpr int kSerialBlasBelowDofs = 200000;
}  // namespace

DirectCholeskySolver::DirectCholeskySolver(const Grid& grid, const ElementDofs& edof, const Eigen::MatrixXd& KE,
                                           const std::vector<char>& fixed) {
  (void)grid;
  const int ndof = static_cast<int>(fixed.size());
  const int n = static_cast<int>(edof.cols());
  nel_ = edof.rows();
  // Free-dof numbering.
  dof_to_free_.assign(static_cast<std::size_t>(ndof), -1);
  for (int d = 0; d < ndof; ++d)
    if (!fixed[static_cast<std::size_t>(d)]) {
      dof_to_free_[static_cast<std::size_t>(d)] = static_cast<int>(free_to_dof_.size());
      free_to_dof_.push_back(d);
    }
#ifdef BLUE_HAVE_CHOLMOD
  if (openblas_set_num_threads && static_cast<int>(free_to_dof_.size()) < kSerialBlasBelowDofs)
    openblas_set_num_threads(1);
#endif
  if (free_to_dof_.empty()) throw InputError("supports: every degree of freedom is fixed; nothing to solve");
  const int nf = static_cast<int>(free_to_dof_.size());
  // Packed upper triangle (a <= b) of the element matrix.
  for (int a = 0; a < n; ++a)
    for (int b = a; b < n; ++b) {
      pair_a_.push_back(a);
      pair_b_.push_back(b);
      ke_packed_.push_back(KE(a, b));
    }
  const std::size_t np = ke_packed_.size();
  // Sparsity pattern of the lower triangle of the reduced matrix (built once).
  std::vector<Eigen::Triplet<double, int>> trip;
  trip.reserve(static_cast<std::size_t>(nel_) * np);
  for (Eigen::Index e = 0; e < nel_; ++e)
    for (std::size_t p = 0; p < np; ++p) {
      const int fa = dof_to_free_[static_cast<std::size_t>(edof(e, pair_a_[p]))];
      const int fb = dof_to_free_[static_cast<std::size_t>(edof(e, pair_b_[p]))];
      if (fa < 0 || fb < 0) continue;
      trip.emplace_back(std::max(fa, fb), std::min(fa, fb), 1.0);
    }
  K_.resize(nf, nf);
  K_.setFromTriplets(trip.begin(), trip.end());
  K_.makeCompressed();
  trip.clear();
  trip.shrink_to_fit();
  // Slot of every (element, pair) in K_'s value array.
  slot_.assign(static_cast<std::size_t>(nel_) * np, -1);
  const int* outer = K_.outerIndexPtr();
  const int* inner = K_.innerIndexPtr();
  for (Eigen::Index e = 0; e < nel_; ++e)
    for (std::size_t p = 0; p < np; ++p) {
      const int fa = dof_to_free_[static_cast<std::size_t>(edof(e, pair_a_[p]))];
      const int fb = dof_to_free_[static_cast<std::size_t>(edof(e, pair_b_[p]))];
      if (fa < 0 || fb < 0) continue;
      const int row = std::max(fa, fb), col = std::min(fa, fb);
      const int* it = std::lower_bound(inner + outer[col], inner + outer[col + 1], row);
      slot_[static_cast<std::size_t>(e) * np + p] = static_cast<int>(it - inner);
    }
  // Symbolic factorization, once (AMD ordering + elimination tree + column counts).
  llt_.analyzePattern(K_);
  rhs_.resize(nf);
  sol_.resize(nf);
}

Eigen::Index DirectCholeskySolver::factor_nonzeros() const {
#ifdef BLUE_HAVE_CHOLMOD
  return -1;
#else
  return llt_.info() == Eigen::Success ? llt_.matrixL().nestedExpression().nonZeros() : 0;
#endif
}

const char* DirectCholeskySolver::method() {
#ifdef BLUE_HAVE_CHOLMOD
  return "CHOLMOD supernodal LLT";
#else
  return "Eigen SimplicialLLT (AMD)";
#endif
}

LinearSolveStats DirectCholeskySolver::solve(const Eigen::VectorXd& E, const Eigen::MatrixXd& F, Eigen::MatrixXd& U) {
  // Refill the values: K = sum_e E_e KE (lower triangle, free dofs only).
  double* val = K_.valuePtr();
  std::fill(val, val + K_.nonZeros(), 0.0);
  const std::size_t np = ke_packed_.size();
  const double* kp = ke_packed_.data();
  for (Eigen::Index e = 0; e < nel_; ++e) {
    const double Ee = E[e];
    const int* s = slot_.data() + static_cast<std::size_t>(e) * np;
    for (std::size_t p = 0; p < np; ++p)
      if (s[p] >= 0) val[s[p]] += Ee * kp[p];
  }
  // Numeric factorization on the stored symbolic analysis.
  llt_.factorize(K_);
  if (llt_.info() != Eigen::Success)
    throw ComputationError("direct solver: Cholesky factorization failed (stiffness not positive definite; "
                           "is the structure supported against rigid-body motion?)");
  // Back-substitution for every load case; supported dofs stay 0.
  U.resize(F.rows(), F.cols());
  U.setZero();
  const Eigen::Index nf = free_dofs();
  for (Eigen::Index l = 0; l < F.cols(); ++l) {
    for (Eigen::Index i = 0; i < nf; ++i) rhs_[i] = F(free_to_dof_[static_cast<std::size_t>(i)], l);
    sol_ = llt_.solve(rhs_);
    for (Eigen::Index i = 0; i < nf; ++i) U(free_to_dof_[static_cast<std::size_t>(i)], l) = sol_[i];
  }
  return {};
}

}  // namespace blue::topopt
