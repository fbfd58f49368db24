#include "topopt/update/oc_update.hpp"

#include <algorithm>
#include <cmath>

namespace blue::topopt {

double oc_update(const Eigen::VectorXd& x, const Eigen::VectorXd& dc, const Eigen::VectorXd& dv,
                 const std::vector<char>& active, double volume_offset, double volume_target,
                 const OcSettings& s, Eigen::VectorXd& xnew) {
  const Eigen::Index n = x.size();
  xnew = x;
  // sqrt(B_e), B_e = -dc_e / dv_e, does not depend on lmid: computed once, so that each bisection
  // step is a multiply and clamps per element (x sqrt(B / lmid) = x sqrt(B) / sqrt(lmid), equal
  // up to rounding in the last bits; the loop vectorises).
  Eigen::VectorXd sB(n);
  for (Eigen::Index e = 0; e < n; ++e) sB[e] = std::sqrt(std::max(0.0, -dc[e]) / dv[e]);
  const double* xp = x.data();
  const double* sp = sB.data();
  const double* dvp = dv.data();
  const char* act = active.data();
  double* xn = xnew.data();
  double l1 = s.l1, l2 = s.l2, lmid = 0.5 * (l1 + l2);
  while ((l2 - l1) / (l1 + l2) > s.bisection_tol) {
    lmid = 0.5 * (l2 + l1);
    const double inv = 1.0 / std::sqrt(lmid);
    double vol = volume_offset;
    for (Eigen::Index e = 0; e < n; ++e) {
      const double xe = xp[e];
      const double c = std::max(0.0, std::max(xe - s.move, std::min(1.0, std::min(xe + s.move, xe * (sp[e] * inv)))));
      const double v = act[e] ? c : xn[e];
      xn[e] = v;
      vol += dvp[e] * v;
    }
    if (vol > volume_target) l1 = lmid;
    else l2 = lmid;
  }
  return lmid;
}

}  // namespace blue::topopt
