#include "analysis/dynamics/crba.hpp"

#include <sstream>

#include "analysis/dynamics/recursive_kernel.hpp"
#include "core/input_error.hpp"

namespace blue::dynamics {

namespace {

using detail::require_size;

// The recursions, with compile-time bounds for the 6-joint chain.
template <unsigned What>
void run(const Model& model, Data& d, const Eigen::VectorXd& q, const double* v, double* tau) {
  const int n = model.nq();
  if (n == 6)
    detail::link_recursions<6, What>(model, d, q.data(), v, nullptr, tau, n);
  else
    detail::link_recursions<Eigen::Dynamic, What>(model, d, q.data(), v, nullptr, tau, n);
}

}  // namespace

void crba(const Model& model, Data& data, const Eigen::VectorXd& q) {
  require_size(model, q, "q");
  run<detail::kMass>(model, data, q, nullptr, nullptr);
}

const Eigen::VectorXd& generalized_gravity(const Model& model, Data& data, const Eigen::VectorXd& q) {
  require_size(model, q, "q");
  run<detail::kGravity>(model, data, q, nullptr, nullptr);
  return data.G;
}

void crba_bias(const Model& model, Data& data, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  require_size(model, q, "q");
  require_size(model, v, "q̇");
  run<detail::kBias | detail::kMass | detail::kGravity>(model, data, q, v.data(), data.bias.data());
}

}  // namespace blue::dynamics
