#include "topopt/filter/projection.hpp"

#include <algorithm>
#include <cmath>

#include "core/input_error.hpp"

namespace blue::topopt {

double tanh_projection(double xt, double beta, double eta) {
  return (std::tanh(beta * eta) + std::tanh(beta * (xt - eta))) /
         (std::tanh(beta * eta) + std::tanh(beta * (1 - eta)));
}

double tanh_projection_dx(double xt, double beta, double eta) {
  const double t = std::tanh(beta * (xt - eta));
  return beta * (1 - t * t) / (std::tanh(beta * eta) + std::tanh(beta * (1 - eta)));
}

double tanh_projection_deta(double xt, double beta, double eta) {
  const double a = std::tanh(beta * eta), b = std::tanh(beta * (xt - eta)), c = std::tanh(beta * (1 - eta));
  const double num = a + b, den = a + c;
  const double dnum = beta * (1 - a * a) - beta * (1 - b * b);
  const double dden = beta * (1 - a * a) - beta * (1 - c * c);
  return (dnum * den - num * dden) / (den * den);
}

double project_volume_preserving(const Eigen::VectorXd& xt, const std::vector<char>& active, double beta,
                                 Eigen::VectorXd& xphys) {
  const Eigen::Index n = xt.size();
  double target = 0;
  for (Eigen::Index e = 0; e < n; ++e)
    if (active[static_cast<std::size_t>(e)]) target += xt[e];
  auto g = [&](double eta) {
    double s = 0;
    for (Eigen::Index e = 0; e < n; ++e)
      if (active[static_cast<std::size_t>(e)]) s += tanh_projection(xt[e], beta, eta);
    return s - target;
  };
  // g decreases in eta: g(0) >= 0 >= g(1). Bisection to machine precision (about 50 steps,
  // each O(elements)); Newton would save steps but needs the same safeguards.
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 200 && hi - lo > 1e-13; ++it) {
    const double mid = 0.5 * (lo + hi);
    (g(mid) > 0 ? lo : hi) = mid;
  }
  const double eta = 0.5 * (lo + hi);
  for (Eigen::Index e = 0; e < n; ++e)
    if (active[static_cast<std::size_t>(e)]) xphys[e] = tanh_projection(xt[e], beta, eta);
  return ensure_finite(eta, "heaviside projection", "threshold eta");
}

void projection_chain_rule(const Eigen::VectorXd& xt, const std::vector<char>& active, double beta, double eta,
                           const Eigen::VectorXd& g, Eigen::VectorXd& out) {
  const Eigen::Index n = xt.size();
  out.setZero(n);
  // eta(x~) from sum_i (P_i - x~_i) = 0: deta/dx~_j = -(P'_j - 1) / sum_i dP_i/deta.
  double sum_deta = 0, g_deta = 0;
  for (Eigen::Index e = 0; e < n; ++e)
    if (active[static_cast<std::size_t>(e)]) {
      const double pe = tanh_projection_deta(xt[e], beta, eta);
      sum_deta += pe;
      g_deta += g[e] * pe;
    }
  for (Eigen::Index e = 0; e < n; ++e)
    if (active[static_cast<std::size_t>(e)]) {
      const double px = tanh_projection_dx(xt[e], beta, eta);
      const double deta = sum_deta != 0 ? -(px - 1) / sum_deta : 0.0;
      out[e] = g[e] * px + g_deta * deta;
    }
}

}  // namespace blue::topopt

namespace blue::topopt {

namespace {
constexpr double kP = 40.0, kXi0 = 0.5, kEps = 1e-4;  // Langelaar 2017, sec. 3.2
}  // namespace

void parse_build_direction(const std::string& t, const Grid& g, int& axis, bool& positive) {
  if (t.size() != 2 || (t[0] != '+' && t[0] != '-') || (t[1] != 'x' && t[1] != 'y' && t[1] != 'z'))
    throw InputError("--build-dir = " + t + ": must be one of +x, -x, +y, -y, +z, -z");
  axis = t[1] - 'x';
  positive = t[0] == '+';
  if (axis == 2 && !g.is3d())
    throw InputError("--build-dir = " + t + ": a 2D grid is built along x or y (its plane); use +x, -x, +y or -y");
}

AmFilter::AmFilter(const Grid& g, int axis, bool positive) : grid_(g), axis_(axis), positive_(positive) {
  if (axis < 0 || axis > 2 || (axis == 2 && !g.is3d()))
    throw InputError("AM filter: build axis " + std::to_string(axis) + " is not an axis of the grid");
  const int n[3] = {g.nelx, g.nely, g.is3d() ? g.nelz : 1};
  // The two in-layer axes (in 2D only one is real: the z extent is 1).
  const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  auto elem = [&](const int c[3]) { return g.element(c[0], c[1], c[2]); };
  for (int layer = 0; layer < n[axis]; ++layer) {
    const int li = positive ? layer : n[axis] - 1 - layer;
    const int below = positive ? li - 1 : li + 1;
    layer_start_.push_back(static_cast<int>(order_.size()));
    for (int u = 0; u < n[a1]; ++u)
      for (int v = 0; v < n[a2]; ++v) {
        int c[3];
        c[axis] = li;
        c[a1] = u;
        c[a2] = v;
        order_.push_back(elem(c));
        sup_start_.push_back(static_cast<int>(sup_.size()));
        if (layer == 0) continue;  // the base plate supports the first layer
        const int off[5][2] = {{0, 0}, {-1, 0}, {1, 0}, {0, -1}, {0, 1}};
        for (const auto& o : off) {
          const int uu = u + o[0], vv = v + o[1];
          if (uu < 0 || vv < 0 || uu >= n[a1] || vv >= n[a2]) continue;
          int s[3];
          s[axis] = below;
          s[a1] = uu;
          s[a2] = vv;
          sup_.push_back(elem(s));
        }
      }
  }
  layer_start_.push_back(static_cast<int>(order_.size()));
  sup_start_.push_back(static_cast<int>(sup_.size()));
}

void AmFilter::apply(const Eigen::VectorXd& x, Eigen::VectorXd& xi) {
  x_ = x;
  xi_ = x;
  Xi_ = Eigen::VectorXd::Ones(x.size());
  const double sq = std::sqrt(kEps);
  for (std::size_t q = 0; q < order_.size(); ++q) {
    const int s0 = sup_start_[q], s1 = sup_start_[q + 1];
    if (s0 == s1) continue;  // first layer: xi = x
    const std::int64_t e = order_[q];
    // Supports' smooth maximum (eq. 6), then the smooth minimum with the blueprint (eq. 8).
    const double Q = kP + std::log(static_cast<double>(s1 - s0)) / std::log(kXi0);
    double sum = 0;
    for (int k = s0; k < s1; ++k) sum += std::pow(std::max(0.0, xi_[sup_[static_cast<std::size_t>(k)]]), kP);
    const double Xi = sum > 0 ? std::pow(sum, 1.0 / Q) : 0.0;
    Xi_[e] = Xi;
    const double d = x_[e] - Xi;
    xi_[e] = 0.5 * (x_[e] + Xi - std::sqrt(d * d + kEps) + sq);
  }
  xi = xi_;
}

void AmFilter::chain(const Eigen::VectorXd& g, Eigen::VectorXd& out) const {
  // Backward sweep from the top layer (Langelaar 2017, sec. 3.3): lambda accumulates dc/dxi of
  // each element, including what the layers above it pass down through their supports.
  Eigen::VectorXd lambda = g;
  out.setZero(g.size());
  for (std::size_t q = order_.size(); q-- > 0;) {
    const std::int64_t e = order_[q];
    const int s0 = sup_start_[q], s1 = sup_start_[q + 1];
    if (s0 == s1) {
      out[e] = lambda[e];
      continue;
    }
    const double d = x_[e] - Xi_[e];
    const double r = std::sqrt(d * d + kEps);
    const double dxi_dx = 0.5 * (1 - d / r), dxi_dXi = 0.5 * (1 + d / r);
    out[e] = lambda[e] * dxi_dx;
    const double Q = kP + std::log(static_cast<double>(s1 - s0)) / std::log(kXi0);
    double sum = 0;
    for (int k = s0; k < s1; ++k) sum += std::pow(std::max(0.0, xi_[sup_[static_cast<std::size_t>(k)]]), kP);
    if (!(sum > 0)) continue;
    const double common = lambda[e] * dxi_dXi * (kP / Q) * std::pow(sum, 1.0 / Q - 1.0);
    for (int k = s0; k < s1; ++k) {
      const std::int64_t j = sup_[static_cast<std::size_t>(k)];
      lambda[j] += common * std::pow(std::max(0.0, xi_[j]), kP - 1.0);
    }
  }
}

}  // namespace blue::topopt
