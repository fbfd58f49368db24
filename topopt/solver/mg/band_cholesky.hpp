#pragma once
/// Private: banded Cholesky factorisation A = L L^T of a symmetric positive definite matrix,
/// for the coarsest multigrid level (topopt/solver/mgcg_hex8.cpp). Storage and work are fixed
/// by (n, bandwidth) at construction; assemble / factorize / solve never allocate.
#include <cstddef>
#include <vector>

namespace blue::topopt::mg {

class BandCholesky {
 public:
  BandCholesky() = default;
  /// n unknowns, lower bandwidth bw (A(i, j) = 0 for i - j > bw). Allocates n*(bw+1) doubles.
  BandCholesky(int n, int bw);
  /// Bytes of storage for (n, bw): what the constructor allocates.
  static std::size_t storage_bytes(int n, int bw);

  int size() const { return n_; }
  int bandwidth() const { return bw_; }
  /// Sets every stored entry to 0 (start of an assembly).
  void zero();
  /// A(i, j) += v, for i >= j and i - j <= bw (the lower triangle only).
  void add_lower(int i, int j, double v) { a_[std::size_t(i) * w_ + (j - i + bw_)] += v; }
  /// Diagonal entry A(i, i) as assembled (before factorize).
  double diagonal(int i) const { return a_[std::size_t(i) * w_ + bw_]; }
  void set_diagonal(int i, double v) { a_[std::size_t(i) * w_ + bw_] = v; }

  /// In-place Cholesky. A pivot that loses all significance (<= 1e-13 times the assembled
  /// diagonal, from rounding on a numerically singular matrix) is replaced by the assembled
  /// diagonal; returns how many were replaced (0 for a well-posed problem). Throws
  /// blue::ComputationError if an assembled diagonal entry is not positive.
  int factorize();
  /// Takes the factor (and its pivot reciprocals) of `o`, of the same size and bandwidth, as
  /// factorize() left it there: solve() is then bit for bit o.solve(). Reads only what o.solve()
  /// reads.
  void copy_factor_from(const BandCholesky& o);
  /// Solves A x = b in place (x holds b on entry), after factorize().
  void solve(double* x) const;

 private:
  int n_ = 0, bw_ = 0;
  std::size_t w_ = 1;          // row width bw + 1: row i holds columns i-bw .. i
  std::vector<double> a_;      // n * w, row-major band
  std::vector<double> d0_;     // assembled diagonal (the pivot test), then 1 / L(i, i) (the solves)
  std::vector<double> tmp_;    // factorize's panel columns (8 x (bw + 8))
};

}  // namespace blue::topopt::mg
