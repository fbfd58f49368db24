// top88's neighbourhood filter on the element DMDA (topopt/petsc/petsc_internal.hpp); the same
// weights, stencil order and mirror rule as topopt/filter/density_filter.cpp.
#include <algorithm>
#include <cmath>

#include "core/input_error.hpp"
#include "topopt/petsc/petsc_internal.hpp"

namespace blue::topopt::petsc {

DistributedFilter::DistributedFilter(const DistributedGrid& d, double rmin) : d_(d) {
  require(std::isfinite(rmin) && rmin > 0, "rmin", rmin, "elements", "must be > 0");
  const int r = std::max(0, static_cast<int>(std::ceil(rmin)) - 1);
  if (r > d.filter_reach)
    throw ComputationError("PETSc filter: the element grid's ghost layer is narrower than the filter radius");
  // density_filter.cpp's order: z layer, x column, then row (rows count down from the top: dy = -drow).
  for (int dk = -r; dk <= r; ++dk)
    for (int di = -r; di <= r; ++di)
      for (int drow = -r; drow <= r; ++drow) {
        const double w = rmin - std::sqrt(double(di * di + drow * drow + dk * dk));
        if (w <= 0) continue;
        di_.push_back(di);
        dj_.push_back(-drow);
        dk_.push_back(dk);
        w_.push_back(w);
      }
  BLUE_PETSC(DMCreateGlobalVector(d.elements, &Hs_));
  BLUE_PETSC(DMCreateGlobalVector(d.elements, &work_));
  BLUE_PETSC(DMCreateLocalVector(d.elements, &local_));
  Vec ones = nullptr;
  BLUE_PETSC(VecDuplicate(Hs_, &ones));
  BLUE_PETSC(VecSet(ones, 1.0));
  multiply(ones, Hs_);
  BLUE_PETSC(VecDestroy(&ones));
}

DistributedFilter::~DistributedFilter() {
  VecDestroy(&Hs_);
  VecDestroy(&work_);
  VecDestroy(&local_);
}

void DistributedFilter::multiply(Vec x, Vec out) {
  PetscLogEventBegin(events().filter, 0, 0, 0, 0);
  BLUE_PETSC(DMGlobalToLocalBegin(d_.elements, x, INSERT_VALUES, local_));
  BLUE_PETSC(DMGlobalToLocalEnd(d_.elements, x, INSERT_VALUES, local_));
  const PetscScalar* xl = nullptr;
  PetscScalar* o = nullptr;
  BLUE_PETSC(VecGetArrayRead(local_, &xl));
  BLUE_PETSC(VecGetArray(out, &o));
  const Grid& g = d_.grid;
  const int nx = g.nelx, ny = g.nely, nz = g.nelz;
  const bool mx = g.mirror[0], my = g.mirror[1], mz = g.mirror[2];
  const std::size_t ns = w_.size();
  auto ghost = [&](int i, int j, int k) {
    return ((static_cast<std::int64_t>(k - d_.eg0[2]) * d_.egm[1]) + (j - d_.eg0[1])) * d_.egm[0] + (i - d_.eg0[0]);
  };
  std::int64_t e = 0;
  for (int k = static_cast<int>(d_.e0[2]); k < d_.e0[2] + d_.em[2]; ++k)
    for (int j = static_cast<int>(d_.e0[1]); j < d_.e0[1] + d_.em[1]; ++j)
      for (int i = static_cast<int>(d_.e0[0]); i < d_.e0[0] + d_.em[0]; ++i, ++e) {
        double s = 0.0;
        for (std::size_t q = 0; q < ns; ++q) {
          int k2 = k + dk_[q], i2 = i + di_[q], j2 = j + dj_[q];
          // Symmetry planes at the max sides: a neighbour beyond one is its mirror image.
          if (mz && k2 >= nz) k2 = 2 * nz - 1 - k2;
          if (mx && i2 >= nx) i2 = 2 * nx - 1 - i2;
          if (my && j2 >= ny) j2 = 2 * ny - 1 - j2;
          if (k2 < 0 || k2 >= nz || i2 < 0 || i2 >= nx || j2 < 0 || j2 >= ny) continue;
          s += w_[q] * xl[ghost(i2, j2, k2)];
        }
        o[e] = s;
      }
  BLUE_PETSC(VecRestoreArray(out, &o));
  BLUE_PETSC(VecRestoreArrayRead(local_, &xl));
  PetscLogEventEnd(events().filter, 0, 0, 0, 0);
}

void DistributedFilter::apply(Vec x, Vec out) {
  multiply(x, out);
  BLUE_PETSC(VecPointwiseDivide(out, out, Hs_));
}

void DistributedFilter::apply_transpose(Vec g, Vec out) {
  BLUE_PETSC(VecPointwiseDivide(work_, g, Hs_));
  multiply(work_, out);
}

void DistributedFilter::sensitivity_filter(Vec x, Vec dc, Vec out) {
  BLUE_PETSC(VecPointwiseMult(work_, x, dc));
  multiply(work_, out);
  PetscScalar* o = nullptr;
  const PetscScalar *xs = nullptr, *hs = nullptr;
  PetscInt n = 0;
  BLUE_PETSC(VecGetLocalSize(out, &n));
  BLUE_PETSC(VecGetArray(out, &o));
  BLUE_PETSC(VecGetArrayRead(x, &xs));
  BLUE_PETSC(VecGetArrayRead(Hs_, &hs));
  for (PetscInt e = 0; e < n; ++e) o[e] = o[e] / hs[e] / std::max(1e-3, xs[e]);
  BLUE_PETSC(VecRestoreArrayRead(Hs_, &hs));
  BLUE_PETSC(VecRestoreArrayRead(x, &xs));
  BLUE_PETSC(VecRestoreArray(out, &o));
}

}  // namespace blue::topopt::petsc
