#include "analysis/dynamics/rnea.hpp"

#include <sstream>

#include "analysis/dynamics/crba.hpp"
#include "analysis/dynamics/recursive_kernel.hpp"
#include "core/input_error.hpp"

namespace blue::dynamics {

namespace {

using detail::require_size;

// Craig (6.45)-(6.53) in the shared link-frame kernel (recursive_kernel.hpp); a null `a`
// means q̈ = 0 (bias forces).
void newton_euler(const Model& model, Data& d, const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                  const Eigen::VectorXd* a, Eigen::VectorXd& out) {
  const int n = model.nq();
  const double* ap = a ? a->data() : nullptr;
  if (n == 6)
    detail::link_recursions<6, detail::kBias>(model, d, q.data(), v.data(), ap, out.data(), n);
  else
    detail::link_recursions<Eigen::Dynamic, detail::kBias>(model, d, q.data(), v.data(), ap, out.data(), n);
}

}  // namespace

const Eigen::VectorXd& rnea(const Model& model, Data& data, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& v, const Eigen::VectorXd& a) {
  require_size(model, q, "q");
  require_size(model, v, "q̇");
  require_size(model, a, "q̈");
  newton_euler(model, data, q, v, &a, data.tau);
  return data.tau;
}

const Eigen::VectorXd& bias_forces(const Model& model, Data& data, const Eigen::VectorXd& q,
                                   const Eigen::VectorXd& v) {
  require_size(model, q, "q");
  require_size(model, v, "q̇");
  newton_euler(model, data, q, v, nullptr, data.bias);
  return data.bias;
}

const Eigen::VectorXd& forward_dynamics(const Model& model, Data& data, const Eigen::VectorXd& q,
                                        const Eigen::VectorXd& v, const Eigen::VectorXd& tau) {
  require_size(model, tau, "τ");
  require_size(model, v, "q̇");
  crba_bias(model, data, q, v);  // D (CRBA), C q̇ + G (RNEA), G: one pass
  data.rhs = tau - data.bias - model.damping.cwiseProduct(v);
  if (model.friction.size() != 0)
    for (int i = 0; i < model.nq(); ++i) data.rhs[i] -= joint_friction(model, i, v[i]);
  if (model.nq() == 6) {
    // Fixed-size Cholesky on the stack for the 6-joint chain (no allocation; data.llt untouched).
    const Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt6(data.D);
    if (llt6.info() != Eigen::Success)
      throw ComputationError("forward dynamics: mass matrix D(q) is not positive definite");
    Eigen::Matrix<double, 6, 1> x = data.rhs;
    llt6.solveInPlace(x);
    data.qdd = x;
    return data.qdd;
  }
  data.llt.compute(data.D);
  if (data.llt.info() != Eigen::Success)
    throw ComputationError("forward dynamics: mass matrix D(q) is not positive definite");
  data.qdd = data.rhs;
  data.llt.solveInPlace(data.qdd);
  return data.qdd;
}

}  // namespace blue::dynamics
