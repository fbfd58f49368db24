#pragma once
/// Private compute kernels of the multigrid-CG hex8 solver (topopt/solver/mgcg_hex8.hpp, mg/multigrid.hpp).
/// Not a public API: layouts and contracts are those of mg/multigrid.hpp and mgcg_hex8.cpp.
///
/// Layout shared by all kernels ("SoA grid vector"): a level's node (j, i, k) has index
/// n = margin + j + i*si + k*sk (j fastest), and a vector holds its three displacement
/// components as three arrays of N doubles: v[d*N + n], d = 0, 1, 2 (x, y, z). A column of
/// nodes (fixed i, k) is contiguous, so kernels work on batches of kBatch consecutive j.
/// Every slot that is not a real node (padding, margins) holds 0 in every vector.
#include <cstddef>

#include "topopt/solver/mg/common.hpp"  // kBatch

namespace blue::topopt::mg {

/// y += sum over the elements of one column of elements of E_e * KE * x_e, for `nbatch`
/// batches of kBatch elements along j. KE: 24x24 row-major in the internal local order
/// (local node q = dj + 2 di + 4 dk, dofs 3q + d). E: the column's element moduli (padded
/// with zeros up to nbatch*kBatch). off[q]: node-index offset of local node q from the
/// element's (0,0,0) node; base: node index of element j = 0's (0,0,0) node. N: component
/// stride. The caller guarantees that no other thread touches the nodes of this column.
void hex8_apply_column(const double* KE, const double* E, const double* x, double* y,
                       std::ptrdiff_t N, int nbatch, const std::ptrdiff_t* off,
                       std::ptrdiff_t base);

/// The same product by KE's reflection blocks (mg::reflection_blocks with kHex8FlipAxis; 8
/// blocks of 3x3 in B): per element a Walsh transform of the 24 dofs, 72 multiply-adds and the
/// inverse transform instead of 576 multiply-adds; equal to hex8_apply_column up to rounding.
/// tail: real elements of the last batch (the others have modulus 0); <= 4 runs it 4 lanes wide
/// (the same sums).
void hex8_apply_column_sym(const double* B, const double* E, const double* x, double* y,
                           std::ptrdiff_t N, int nbatch, const std::ptrdiff_t* off,
                           std::ptrdiff_t base, int tail = kBatch);
/// Axis whose mid-plane reflection flips displacement component d (x, y, z) in the internal
/// axes (0 = rows = y, 1 = x, 2 = z).
constexpr int kHex8FlipAxis[3] = {1, 0, 2};

/// B += sum over the column's elements of E_e * (nodal 3x3 diagonal blocks of KE): KE_block
/// holds 6 entries (00 11 22 01 12 02) per local node q; B holds 6 arrays of N doubles.
void hex8_block_diag_column(const double* KE_block, const double* E, double* B, std::ptrdiff_t N,
                            int nbatch, const std::ptrdiff_t* off, std::ptrdiff_t base);

/// y[n] = sum over the 27 neighbours s and components b of A[cbase + coff[s*9 + a*3 + b] + t] *
/// x[b*N + n + soff[s]] for the nodes n = base + t, t in [0, nbatch*kBatch), components a.
/// A: assembled 27-point block stencil (zero where the neighbour is outside the grid); cbase:
/// where the column's entries start (base with whole arrays, its block with column blocks);
/// coff: where entry (s, a, b) is from there ((s*9 + a*3 + b)*N when whole; a half stencil
/// points the mirrored slots at their transposed mirrors, see multigrid.hpp).
template <typename Coef>
void stencil_apply_column(const Coef* A, const double* x, double* y, std::ptrdiff_t N,
                          int nbatch, const std::ptrdiff_t* soff, const std::ptrdiff_t* coff,
                          std::ptrdiff_t base, std::ptrdiff_t cbase);

/// Kout += (W (x) I3)^T Kc (W (x) I3), all 24x24 row-major, W: 8x8 node weights
/// (W[qf*8 + qc] = weight of coarse local node qc at fine local node qf). scratch: 576 doubles.
void galerkin_accumulate(const double* Kc, const double* W, double* Kout, double* scratch);

/// Dot product sum_t a[t] b[t], t < n, with 8 partial sums (SIMD; not bit-identical to the
/// sequential sum).
double dot(const double* a, const double* b, int n);

/// Chebyshev smoother steps of the hex8 solver on nodes [begin, end), B = the nodal 3x3 inverse
/// blocks (6 arrays of N: 00 11 22 01 12 02), vectors of 3 components N apart:
/// first: (res = b if x_zero); d = B res / theta; x = d (x_zero) or x += d.
void hex8_cheb_first(const double* B, const double* b, double* res, double* d, double* x, std::ptrdiff_t N,
                     std::ptrdiff_t begin, std::ptrdiff_t end, double theta, bool x_zero);
/// step: res -= t; d = c1 d + c2 B res; x += d.
void hex8_cheb_step(const double* B, const double* t, double* res, double* d, double* x, std::ptrdiff_t N,
                    std::ptrdiff_t begin, std::ptrdiff_t end, double c1, double c2);

/// The same step with the new d written over t (t: A d in, the new d out; d only read): lets a
/// team's threads step their own columns while the others still read d (multigrid.hpp).
void hex8_cheb_step_to(const double* B, double* t, double* res, const double* d, double* x, std::ptrdiff_t N,
                       std::ptrdiff_t begin, std::ptrdiff_t end, double c1, double c2);

/// The same steps with fewer passes over memory (multigrid.hpp, smooth(): issue 28), each the
/// same arithmetic as the steps above:
/// first_d: the first step from x = 0 writing only d = B b / theta (x = d and res = b are implied).
void hex8_cheb_first_d(const double* B, const double* b, double* d, std::ptrdiff_t N, std::ptrdiff_t begin,
                       std::ptrdiff_t end, double theta);
/// first_corrected: res -= d (d: A t in), then the first step from a given x (d = B res / theta,
/// x += d): the prolongation's residual update and the post-smoother's first step in one pass.
void hex8_cheb_first_corrected(const double* B, double* res, double* d, double* x, std::ptrdiff_t N,
                               std::ptrdiff_t begin, std::ptrdiff_t end, double theta);
/// step_from_b: the step after first_d (res = b - t; d = c1 d + c2 B res; x = d_old + d).
void hex8_cheb_step_from_b(const double* B, const double* t, const double* b, double* res, double* d, double* x,
                           std::ptrdiff_t N, std::ptrdiff_t begin, std::ptrdiff_t end, double c1, double c2);
/// step_x: a last step whose residual and d are not needed: only x += c1 d + c2 B (res - t).
void hex8_cheb_step_x(const double* B, const double* t, const double* res, const double* d, double* x,
                      std::ptrdiff_t N, std::ptrdiff_t begin, std::ptrdiff_t end, double c1, double c2);

/// Kout += s * M (576 entries).
void axpy576(double s, const double* M, double* Kout);

}  // namespace blue::topopt::mg
