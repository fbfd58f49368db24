#include "topopt/fe/assembly.hpp"

#include "topopt/fe/hex8_stiffness.hpp"
#include "topopt/fe/q4_stiffness.hpp"

namespace blue::topopt {

ElementDofs element_dofs(const Grid& g) {
  const int d = g.dim();
  const int npe = g.is3d() ? 8 : 4;
  ElementDofs edof(g.element_count(), npe * d);
  const int kmax = g.is3d() ? g.nelz : 1;
#pragma omp parallel for collapse(2) schedule(static) if (g.element_count() > 200000)
  for (int k = 0; k < kmax; ++k)
    for (int i = 0; i < g.nelx; ++i)
      for (int j = 0; j < g.nely; ++j) {
        const std::int64_t e = g.element(i, j, k);
        // Counter-clockwise from lower-left in the x-y plane, then the next z layer.
        std::int64_t n[8] = {g.node(i, j, k), g.node(i + 1, j, k), g.node(i + 1, j + 1, k), g.node(i, j + 1, k),
                             0, 0, 0, 0};
        if (g.is3d()) {
          n[4] = g.node(i, j, k + 1);
          n[5] = g.node(i + 1, j, k + 1);
          n[6] = g.node(i + 1, j + 1, k + 1);
          n[7] = g.node(i, j + 1, k + 1);
        }
        for (int a = 0; a < npe; ++a)
          for (int c = 0; c < d; ++c) edof(e, d * a + c) = static_cast<std::int32_t>(d * n[a] + c);
      }
  return edof;
}

Eigen::MatrixXd unit_element_stiffness(const Grid& g, double nu, double thickness) {
  if (g.is3d()) return hex8_stiffness(1.0, nu, g.h);
  return q4_stiffness(1.0, nu, thickness);
}

void element_energies(const ElementDofs& edof, const Eigen::MatrixXd& KE, const Eigen::VectorXd& u,
                      Eigen::VectorXd& ce) {
  const Eigen::Index nel = edof.rows();
  const int n = static_cast<int>(edof.cols());
  if (n == 8) {
    const Eigen::Matrix<double, 8, 8> K = KE;
#pragma omp parallel for schedule(static) if (nel > 20000)
    for (Eigen::Index e = 0; e < nel; ++e) {
      Eigen::Matrix<double, 8, 1> ue;
      for (int a = 0; a < 8; ++a) ue[a] = u[edof(e, a)];
      ce[e] = ue.dot(K * ue);
    }
  } else {
    const Eigen::Matrix<double, 24, 24> K = KE;
#pragma omp parallel for schedule(static) if (nel > 4000)
    for (Eigen::Index e = 0; e < nel; ++e) {
      Eigen::Matrix<double, 24, 1> ue;
      for (int a = 0; a < 24; ++a) ue[a] = u[edof(e, a)];
      ce[e] = ue.dot(K * ue);
    }
  }
}

}  // namespace blue::topopt
