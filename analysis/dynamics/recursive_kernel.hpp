#pragma once
/// Internal to analysis/dynamics (rnea.cpp, crba.cpp): the link-frame recursions behind
/// rnea.hpp and crba.hpp as one templated kernel. N is the number of joints when known at
/// compile time (6 for BLUE; the work then lives on the stack) or Eigen::Dynamic (the work
/// lives in Data::link_work); the flags choose which outputs are formed:
/// - kBias:    Newton-Euler torques D q̈ + C q̇ + G (q̈ = 0 when a is null), Craig (6.45)-(6.53);
/// - kMass:    D(q) by CRBA (crba.hpp has the equations);
/// - kGravity: G(q) from the composite first moments.
///
/// Every modified-DH transform is used in its factored form R = RotX(α) RotZ(θ),
/// p = RotX(α) (a, 0, d) (Craig (3.6)), so that a rotation costs two plane rotations and the
/// offset p is sparse in the frame between the two: with r = (a, 0, d),
///   R v = RotX(RotZ v),   Rᵀ v = RotZᵀ(RotXᵀ v),   R n + p × (R f) = RotX(RotZ n + r × RotZ f),
/// and a symmetric inertia turns as R I Rᵀ = RotX (RotZ I RotZᵀ) RotXᵀ, entry by entry. Plain
/// scalar code (no Eigen expressions): small mixed scalar / packet updates of Eigen 3x3
/// matrices stalled on store forwarding in the profile.
///
/// A joint given by a general placement P (model.hpp: T = P RotZ(θ)) takes the same factored
/// form with RotX(α) replaced by P's rotation R_P and the sparse offset (a, 0, d) by the full
/// r = R_Pᵀ p_P: p = R_P r. Those rows take their own branch (`P` non-null below), so a DH row's
/// arithmetic is exactly the one it had before placements existed.
#include <Eigen/Core>
#include <cmath>

#include "analysis/dynamics/model.hpp"

namespace blue::dynamics::detail {

enum : unsigned { kBias = 1u, kMass = 2u, kGravity = 4u };

// V3, Sym3 and LinkWork are declared with Data (model.hpp).
inline V3 operator+(const V3& a, const V3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3 operator*(double s, const V3& a) { return {s * a.x, s * a.y, s * a.z}; }
inline V3 cross(const V3& a, const V3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
// a × (a_x, 0, a_z)-type products with the sparse DH offset r = (ra, 0, rd).
inline V3 cross_r(const V3& a, double ra, double rd) { return {a.y * rd, a.z * ra - a.x * rd, -a.y * ra}; }
inline V3 cross_r_left(double ra, double rd, const V3& b) { return {-rd * b.y, rd * b.x - ra * b.z, ra * b.y}; }
inline V3 rot_z(double c, double s, const V3& v) { return {c * v.x - s * v.y, s * v.x + c * v.y, v.z}; }
inline V3 rot_z_t(double c, double s, const V3& v) { return {c * v.x + s * v.y, -s * v.x + c * v.y, v.z}; }
inline V3 rot_x(double c, double s, const V3& v) { return {v.x, c * v.y - s * v.z, s * v.y + c * v.z}; }
inline V3 rot_x_t(double c, double s, const V3& v) { return {v.x, c * v.y + s * v.z, -s * v.y + c * v.z}; }
inline V3 v3(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
// A placement's rotation R_P applied to v, and its transpose.
inline V3 rot_p(const Eigen::Isometry3d& P, const V3& v) {
  const Eigen::Matrix4d& M = P.matrix();
  return {M(0, 0) * v.x + M(0, 1) * v.y + M(0, 2) * v.z, M(1, 0) * v.x + M(1, 1) * v.y + M(1, 2) * v.z,
          M(2, 0) * v.x + M(2, 1) * v.y + M(2, 2) * v.z};
}
inline V3 rot_p_t(const Eigen::Isometry3d& P, const V3& v) {
  const Eigen::Matrix4d& M = P.matrix();
  return {M(0, 0) * v.x + M(1, 0) * v.y + M(2, 0) * v.z, M(0, 1) * v.x + M(1, 1) * v.y + M(2, 1) * v.z,
          M(0, 2) * v.x + M(1, 2) * v.y + M(2, 2) * v.z};
}
// The placement of joint row i (0-based), or nullptr for a DH row.
inline const Eigen::Isometry3d* placement_of(const Model& model, int i) {
  const auto& p = model.link[i].placement;
  return p ? &*p : nullptr;
}

// Symmetric 3x3 rotation about z: RotZ I RotZᵀ.
inline Sym3 rot_z(double c, double s, const Sym3& I) {
  const double cc = c * c, ss = s * s, cs = c * s;
  return {cc * I.xx - 2 * cs * I.xy + ss * I.yy, ss * I.xx + 2 * cs * I.xy + cc * I.yy, I.zz,
          cs * (I.xx - I.yy) + (cc - ss) * I.xy,  c * I.xz - s * I.yz,               s * I.xz + c * I.yz};
}
// Symmetric 3x3 rotation about x: RotX I RotXᵀ.
inline Sym3 rot_x(double c, double s, const Sym3& I) {
  const double cc = c * c, ss = s * s, cs = c * s;
  return {I.xx, cc * I.yy - 2 * cs * I.yz + ss * I.zz, ss * I.yy + 2 * cs * I.yz + cc * I.zz,
          c * I.xy - s * I.xz, s * I.xy + c * I.xz, cs * (I.yy - I.zz) + (cc - ss) * I.yz};
}
// Symmetric 3x3 turned by a placement's rotation: R_P I R_Pᵀ.
inline Sym3 rot_p(const Eigen::Isometry3d& P, const Sym3& I) {
  Eigen::Matrix3d S;
  S << I.xx, I.xy, I.xz, I.xy, I.yy, I.yz, I.xz, I.yz, I.zz;
  const Eigen::Matrix3d R = P.linear();
  const Eigen::Matrix3d T = R * S * R.transpose();
  return {T(0, 0), T(1, 1), T(2, 2), 0.5 * (T(0, 1) + T(1, 0)), 0.5 * (T(0, 2) + T(2, 0)), 0.5 * (T(1, 2) + T(2, 1))};
}
inline V3 mul(const Eigen::Matrix3d& I, const V3& v) {
  return {I(0, 0) * v.x + I(0, 1) * v.y + I(0, 2) * v.z, I(1, 0) * v.x + I(1, 1) * v.y + I(1, 2) * v.z,
          I(2, 0) * v.x + I(2, 1) * v.y + I(2, 2) * v.z};
}

/// Joint transforms of every row at q into L[1..n]: cos/sin of θ = q + θ offset, and of α
/// from data's cache (recomputed only when α changes).
template <int N>
inline void joint_transforms(const Model& model, Data& d, const double* q, LinkWork* L, int n_runtime) {
  const int n = N > 0 ? N : n_runtime;
  for (int i = 0; i < n; ++i) {
    const DhLink& l = model.link[i];
    if (l.placement) {
      // r = R_Pᵀ p_P, the offset in the frame between R_P and RotZ(θ).
      const Eigen::Vector3d r = l.placement->linear().transpose() * l.placement->translation();
      LinkWork& w = L[i + 1];
      const double th = q[i] + l.theta_offset;
      w.ct = std::cos(th);
      w.st = std::sin(th);
      w.ca = 1.0;
      w.sa = 0.0;
      w.a = r.x();
      w.ry = r.y();
      w.d = r.z();
      continue;
    }
    if (!(l.alpha == d.alpha_seen[i])) {
      d.cos_alpha[i] = std::cos(l.alpha);
      d.sin_alpha[i] = std::sin(l.alpha);
      d.alpha_seen[i] = l.alpha;
    }
    LinkWork& w = L[i + 1];
    const double th = q[i] + l.theta_offset;
    w.ct = std::cos(th);
    w.st = std::sin(th);
    w.ca = d.cos_alpha[i];
    w.sa = d.sin_alpha[i];
    w.a = l.a;
    w.d = l.d;
  }
}

/// Outputs: tau (n) for kBias, d.D for kMass, d.G for kGravity.
template <int N, unsigned What>
void link_recursions(const Model& model, Data& d, const double* q, const double* v, const double* a, double* tau,
                     int n_runtime) {
  constexpr bool bias = (What & kBias) != 0, mass = (What & kMass) != 0, grav = (What & kGravity) != 0;
  const int n = N > 0 ? N : n_runtime;
  LinkWork local[N > 0 ? N + 2 : 1];
  LinkWork* L = N > 0 ? local : d.link_work.data();
  joint_transforms<N>(model, d, q, L, n);
  const V3 a0 = v3(model.X_W0.linear().transpose() * (-model.gravity_W));  // base accelerates at -g
  // Outward recursion: velocities and accelerations of every link (6.45)-(6.47); -g in {i}.
  if (bias) L[0].w = L[0].wd = V3{0, 0, 0}, L[0].vd = a0;
  if (grav) L[0].ag = a0;
  for (int i = 1; i <= n; ++i) {
    LinkWork& c = L[i];
    const LinkWork& p = L[i - 1];
    const Eigen::Isometry3d* P = placement_of(model, i - 1);
    if (bias && P) {
      // The same steps for a placement row: R_Pᵀ for RotXᵀ, the full offset r.
      const double qd = v[i - 1], qdd = a ? a[i - 1] : 0.0;
      const V3 r{c.a, c.ry, c.d};
      const V3 w1 = rot_p_t(*P, p.w), wd1 = rot_p_t(*P, p.wd), vd1 = rot_p_t(*P, p.vd);
      const V3 wz = rot_z_t(c.ct, c.st, w1);
      c.w = {wz.x, wz.y, wz.z + qd};                                                         // (6.45)
      const V3 wdz = rot_z_t(c.ct, c.st, wd1);
      c.wd = {wdz.x + wz.y * qd, wdz.y - wz.x * qd, wdz.z + qdd};                            // (6.46)
      c.vd = rot_z_t(c.ct, c.st, cross(wd1, r) + cross(w1, cross(w1, r)) + vd1);            // (6.47)
    } else if (bias) {
      const double qd = v[i - 1], qdd = a ? a[i - 1] : 0.0;
      const V3 w1 = rot_x_t(c.ca, c.sa, p.w), wd1 = rot_x_t(c.ca, c.sa, p.wd), vd1 = rot_x_t(c.ca, c.sa, p.vd);
      const V3 wz = rot_z_t(c.ct, c.st, w1);                                                  // R^{i}_{i-1} ω
      c.w = {wz.x, wz.y, wz.z + qd};                                                         // (6.45)
      const V3 wdz = rot_z_t(c.ct, c.st, wd1);
      c.wd = {wdz.x + wz.y * qd, wdz.y - wz.x * qd, wdz.z + qdd};                            // (6.46)
      c.vd = rot_z_t(c.ct, c.st, cross_r(wd1, c.a, c.d) + cross(w1, cross_r(w1, c.a, c.d)) + vd1);  // (6.47)
    }
    if (grav) c.ag = P ? rot_z_t(c.ct, c.st, rot_p_t(*P, p.ag)) : rot_z_t(c.ct, c.st, rot_x_t(c.ca, c.sa, p.ag));
  }
  // Inward recursion: forces and moments (6.48)-(6.53); composite inertias; columns of D.
  double* D = mass ? d.D.data() : nullptr;
  for (int i = n; i >= 1; --i) {
    const Inertial& B = model.body[i - 1];
    const V3 cm = v3(B.p_LLcm_L);
    const double m = B.mass;
    LinkWork& c = L[i];
    const LinkWork* child = i < n ? &L[i + 1] : nullptr;
    if (bias) {
      const V3 vdc = cross(c.wd, cm) + cross(c.w, cross(c.w, cm)) + c.vd;  // (6.48)
      const V3 F = m * vdc;                                                 // (6.49)
      const V3 Nm = mul(B.I_LLcm_L, c.wd) + cross(c.w, mul(B.I_LLcm_L, c.w));  // (6.50)
      const Eigen::Isometry3d* Pk = child ? placement_of(model, i) : nullptr;
      if (child && Pk) {
        const LinkWork& k = *child;
        const V3 g = rot_z(k.ct, k.st, k.f);
        const V3 h = rot_z(k.ct, k.st, k.nt) + cross(V3{k.a, k.ry, k.d}, g);
        c.f = rot_p(*Pk, g) + F;                                // (6.51)
        c.nt = Nm + rot_p(*Pk, h) + cross(cm, F);               // (6.52)
      } else if (child) {
        const LinkWork& k = *child;
        const V3 g = rot_z(k.ct, k.st, k.f);
        const V3 h = rot_z(k.ct, k.st, k.nt) + cross_r_left(k.a, k.d, g);
        c.f = rot_x(k.ca, k.sa, g) + F;                         // (6.51)
        c.nt = Nm + rot_x(k.ca, k.sa, h) + cross(cm, F);        // (6.52)
      } else {
        c.f = F;
        c.nt = Nm + cross(cm, F);
      }
      tau[i - 1] = c.nt.z;  // (6.53)
      if (a) tau[i - 1] += model.armature[i - 1] * a[i - 1];
    }
    if (mass || grav) {
      // Body i about the origin of {i}, then bodies i+1..n carried over from {i+1}.
      V3 h = m * cm;
      double mi = m;
      Sym3 I{};
      if (mass) {
        const Eigen::Matrix3d& J = B.I_LLcm_L;
        I = {J(0, 0) + m * (cm.y * cm.y + cm.z * cm.z), J(1, 1) + m * (cm.x * cm.x + cm.z * cm.z),
             J(2, 2) + m * (cm.x * cm.x + cm.y * cm.y), 0.5 * (J(0, 1) + J(1, 0)) - m * cm.x * cm.y,
             0.5 * (J(0, 2) + J(2, 0)) - m * cm.x * cm.z, 0.5 * (J(1, 2) + J(2, 1)) - m * cm.y * cm.z};
      }
      const Eigen::Isometry3d* Pk = child ? placement_of(model, i) : nullptr;
      if (child && Pk) {
        // Bodies i+1..n from {i+1} through a placement row: the same parallel-axis step with the
        // full offset r, I' = I + m'(|r|² 1 - r rᵀ) + 2 (r·h1) 1 - r h1ᵀ - h1 rᵀ.
        const LinkWork& k = *child;
        const double mo = k.mc, rx = k.a, ry = k.ry, rz = k.d;
        const V3 h1 = rot_z(k.ct, k.st, k.hc);
        h = h + rot_p(*Pk, V3{h1.x + mo * rx, h1.y + mo * ry, h1.z + mo * rz});
        mi += mo;
        if (mass) {
          Sym3 I1 = rot_z(k.ct, k.st, k.Ic);
          const double r2 = rx * rx + ry * ry + rz * rz, s2 = 2 * (rx * h1.x + ry * h1.y + rz * h1.z);
          I1.xx += mo * (r2 - rx * rx) + s2 - 2 * rx * h1.x;
          I1.yy += mo * (r2 - ry * ry) + s2 - 2 * ry * h1.y;
          I1.zz += mo * (r2 - rz * rz) + s2 - 2 * rz * h1.z;
          I1.xy -= mo * rx * ry + rx * h1.y + ry * h1.x;
          I1.xz -= mo * rx * rz + rx * h1.z + rz * h1.x;
          I1.yz -= mo * ry * rz + ry * h1.z + rz * h1.y;
          const Sym3 I2 = rot_p(*Pk, I1);
          I.xx += I2.xx, I.yy += I2.yy, I.zz += I2.zz, I.xy += I2.xy, I.xz += I2.xz, I.yz += I2.yz;
        }
      } else if (child) {
        const LinkWork& k = *child;
        const double mo = k.mc, ra = k.a, rd = k.d;
        const V3 h1 = rot_z(k.ct, k.st, k.hc);
        h = h + rot_x(k.ca, k.sa, V3{h1.x + mo * ra, h1.y, h1.z + mo * rd});
        mi += mo;
        if (mass) {
          Sym3 I1 = rot_z(k.ct, k.st, k.Ic);
          // Parallel axes to the origin shifted by r: + (m' |r|² + 2 r·h1) 1 - m' r rᵀ - r h1ᵀ - h1 rᵀ.
          const double s2 = 2 * (ra * h1.x + rd * h1.z);
          I1.xx += mo * rd * rd + s2 - 2 * ra * h1.x;
          I1.yy += mo * (ra * ra + rd * rd) + s2;
          I1.zz += mo * ra * ra + s2 - 2 * rd * h1.z;
          I1.xy -= ra * h1.y;
          I1.xz -= mo * ra * rd + ra * h1.z + rd * h1.x;
          I1.yz -= rd * h1.y;
          const Sym3 I2 = rot_x(k.ca, k.sa, I1);
          I.xx += I2.xx, I.yy += I2.yy, I.zz += I2.zz, I.xy += I2.xy, I.xz += I2.xz, I.yz += I2.yz;
        }
      }
      c.hc = h;
      c.mc = mi;
      if (grav) d.G[i - 1] = h.x * c.ag.y - h.y * c.ag.x;  // z · (h × a_g)
      if (mass) {
        c.Ic = I;
        // Column i - 1 of D: momentum (n, f) = (I z, z × h) of a unit rate about z_i, carried
        // to the ancestors: f ← R f, n ← R n + p × R f.
        const int col = i - 1;
        D[col * n + col] = I.zz + model.armature[col];
        V3 f{-h.y, h.x, 0.0};
        V3 nm{I.xz, I.yz, I.zz};
        for (int k = i; k >= 2; --k) {
          const LinkWork& t = L[k];
          if (const Eigen::Isometry3d* Pt = placement_of(model, k - 1)) {
            const V3 g = rot_z(t.ct, t.st, f);
            const V3 hh = rot_z(t.ct, t.st, nm) + cross(V3{t.a, t.ry, t.d}, g);
            f = rot_p(*Pt, g);
            nm = rot_p(*Pt, hh);
            D[col * n + (k - 2)] = nm.z;
            D[(k - 2) * n + col] = nm.z;
            continue;
          }
          const V3 g = rot_z(t.ct, t.st, f);
          const V3 hh = rot_z(t.ct, t.st, nm) + cross_r_left(t.a, t.d, g);
          f = rot_x(t.ca, t.sa, g);
          nm = rot_x(t.ca, t.sa, hh);
          D[col * n + (k - 2)] = nm.z;
          D[(k - 2) * n + col] = nm.z;
        }
      }
    }
  }
}

}  // namespace blue::dynamics::detail
