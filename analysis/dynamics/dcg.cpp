#include "analysis/dynamics/dcg.hpp"

#include <sstream>

#include "core/input_error.hpp"

namespace blue::dynamics {

namespace {

using detail::require_size;

// COM Jacobians of every body (after forward_kinematics). Body b depends on joints 0..b.
void body_jacobians(const Model& model, Data& d) {
  const int n = model.nq();
  for (int b = 0; b < n; ++b) {
    for (int j = 0; j <= b; ++j) {
      d.Jv[b].col(j) = d.z_W[j].cross(d.p_WBcm[b] - d.o_W[j]);
      d.Jw[b].col(j) = d.z_W[j];
    }
  }
}

// D = Σ m Jvᵀ Jv + Jωᵀ I Jω over the nonzero (b+1) x (b+1) blocks, plus armature. Written
// as column loops over 3-vectors so that nothing is allocated.
void assemble_mass_matrix(const Model& model, Data& d) {
  const int n = model.nq();
  d.D.setZero();
  for (int b = 0; b < n; ++b) {
    const double m = model.body[b].mass;
    for (int j = 0; j <= b; ++j) d.IJw[j] = d.I_W[b] * d.Jw[b].col(j);
    for (int j = 0; j <= b; ++j)
      for (int i = 0; i <= j; ++i)
        d.D(i, j) += m * d.Jv[b].col(i).dot(d.Jv[b].col(j)) + d.Jw[b].col(i).dot(d.IJw[j]);
  }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < j; ++i) d.D(j, i) = d.D(i, j);
  d.D.diagonal() += model.armature;
}

void assemble_gravity(const Model& model, Data& d) {
  const int n = model.nq();
  d.G.setZero();
  // G_j = -Σ_b m_b g · (z_j × (p_b - o_j)) = -(z_j × (Σ_{b>=j} m_b (p_b - o_j))) · g
  Eigen::Vector3d mp = Eigen::Vector3d::Zero();  // Σ_{b>=j} m_b p_b
  double msum = 0;
  for (int j = n - 1; j >= 0; --j) {
    mp += model.body[j].mass * d.p_WBcm[j];
    msum += model.body[j].mass;
    d.G[j] = -d.z_W[j].cross(mp - msum * d.o_W[j]).dot(model.gravity_W);
  }
}

}  // namespace

void mass_matrix(const Model& model, Data& data, const Eigen::VectorXd& q) {
  forward_kinematics(model, data, q);
  body_jacobians(model, data);
  assemble_mass_matrix(model, data);
}

void gravity_torques(const Model& model, Data& data, const Eigen::VectorXd& q) {
  forward_kinematics(model, data, q);
  assemble_gravity(model, data);
}

void compute_dcg(const Model& model, Data& d, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  require_size(model, v, "q̇ (--qd)");
  mass_matrix(model, d, q);
  assemble_gravity(model, d);
  const int n = model.nq();
  d.Ddot.setZero();
  d.E.setZero();
  // Per body b: Ḋ_b = m (J̇vᵀ Jv + Jvᵀ J̇v) + J̇ωᵀ I Jω + Jωᵀ I J̇ω + Jωᵀ (ω̂ I - I ω̂) Jω and
  // E(:,k) += (∂D_b/∂q_k) q̇, with, for j, k <= b:
  //   ∂Jv_j/∂q_k = z_k × Jv_j (k <= j),  z_j × Jv_k (k > j)
  //   ∂Jω_j/∂q_k = z_k × z_j  (k < j),   0 (k >= j)
  //   ∂I/∂q_k    = ẑ_k I - I ẑ_k
  for (int b = 0; b < n; ++b) {
    const int nb = b + 1;
    const double m = model.body[b].mass;
    const auto& Jv = d.Jv[b];
    const auto& Jw = d.Jw[b];
    const Eigen::Matrix3d& I = d.I_W[b];
    Eigen::Vector3d vb = Eigen::Vector3d::Zero(), wb = Eigen::Vector3d::Zero();
    for (int j = 0; j < nb; ++j) {
      vb += Jv.col(j) * v[j];  // COM velocity
      wb += Jw.col(j) * v[j];  // angular velocity
    }
    const Eigen::Vector3d Iw = I * wb;
    // Time derivatives of the Jacobian columns.
    auto& Jvd = d.Jvd;
    auto& Jwd = d.Jwd;
    Eigen::Vector3d w_link = Eigen::Vector3d::Zero();  // angular velocity of the link carrying z_j
    Eigen::Vector3d tail = vb;                          // Σ_{k>j} q̇_k Jv_k
    for (int j = 0; j < nb; ++j) {
      w_link += d.z_W[j] * v[j];
      tail -= Jv.col(j) * v[j];
      Jvd.col(j) = w_link.cross(Jv.col(j)) + d.z_W[j].cross(tail);
      Jwd.col(j) = w_link.cross(d.z_W[j]);
    }
    Eigen::Matrix3d W;
    W << 0, -wb.z(), wb.y(), wb.z(), 0, -wb.x(), -wb.y(), wb.x(), 0;
    const Eigen::Matrix3d Idot = W * I - I * W;
    for (int j = 0; j < nb; ++j) {
      d.IJw[j] = I * Jw.col(j);
      d.IJwd[j] = I * Jwd.col(j);
      d.IdJw[j] = Idot * Jw.col(j);
    }
    for (int j = 0; j < nb; ++j)
      for (int i = 0; i < nb; ++i)
        d.Ddot(i, j) += m * (Jvd.col(i).dot(Jv.col(j)) + Jv.col(i).dot(Jvd.col(j))) +
                        Jwd.col(i).dot(d.IJw[j]) + Jw.col(i).dot(d.IJwd[j]) + Jw.col(i).dot(d.IdJw[j]);
    // E(:,k) for k <= b.
    Eigen::Vector3d w_before = Eigen::Vector3d::Zero();  // Σ_{j<k} z_j q̇_j
    Eigen::Vector3d v_before = Eigen::Vector3d::Zero();  // Σ_{j<k} Jv_j q̇_j
    for (int k = 0; k < nb; ++k) {
      const Eigen::Vector3d& zk = d.z_W[k];
      const Eigen::Vector3d Jvk = Jv.col(k);
      // (∂Jv/∂q_k) q̇ = Σ_{j<k} q̇_j z_j × Jv_k + Σ_{j>=k} q̇_j z_k × Jv_j
      const Eigen::Vector3d dJv_qd = w_before.cross(Jvk) + zk.cross(vb - v_before);
      // (∂Jω/∂q_k) q̇ = Σ_{j>k} q̇_j z_k × z_j = z_k × (ω_b - Σ_{j<=k} z_j q̇_j)
      const Eigen::Vector3d dJw_qd = zk.cross(wb - w_before - zk * v[k]);
      const Eigen::Vector3d dI_w = zk.cross(Iw) - I * zk.cross(wb);
      const Eigen::Vector3d IdJw = I * dJw_qd;
      for (int j = 0; j < nb; ++j) {
        const Eigen::Vector3d dJv_j = (k <= j) ? Eigen::Vector3d(zk.cross(Jv.col(j)))
                                               : Eigen::Vector3d(d.z_W[j].cross(Jvk));
        double e = m * (dJv_j.dot(vb) + Jv.col(j).dot(dJv_qd));
        if (k < j) e += zk.cross(d.z_W[j]).dot(Iw);
        e += Jw.col(j).dot(dI_w) + Jw.col(j).dot(IdJw);
        d.E(j, k) += e;
      }
      w_before += zk * v[k];
      v_before += Jvk * v[k];
    }
  }
  // C = ½ (Ḋ + E - Eᵀ)   (Christoffel form)
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) d.C(i, j) = 0.5 * (d.Ddot(i, j) + d.E(i, j) - d.E(j, i));
  d.Cqd.noalias() = d.C * v;
}

}  // namespace blue::dynamics
