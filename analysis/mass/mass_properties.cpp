// Polyhedral mass properties (divergence theorem / signed tetrahedra) and rigid-body algebra.
#include "analysis/mass/mass_properties.hpp"

#include <Eigen/Eigenvalues>

#include <cmath>
#include <sstream>

#include "core/format.hpp"
#include "core/input_error.hpp"

namespace blue::mass {
namespace {

// Inertia tensor from the second-moment (covariance) matrix C = ∫ r rᵀ dm: I = tr(C) 1 − C.
Eigen::Matrix3d inertia_from_covariance(const Eigen::Matrix3d& C) {
  return C.trace() * Eigen::Matrix3d::Identity() - C;
}

// Parallel-axis term m (|d|² 1 − d dᵀ).
Eigen::Matrix3d steiner(double m, const Eigen::Vector3d& d) {
  return m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
}

Eigen::Matrix3d symmetrized(const Eigen::Matrix3d& I) { return 0.5 * (I + I.transpose()); }


void ensure_finite_mp(const MassProperties& mp, const char* stage) {
  ensure_finite(mp.mass, stage, "mass");
  for (int i = 0; i < 3; ++i) ensure_finite(mp.com[i], stage, "centre of mass");
  for (int i = 0; i < 9; ++i) ensure_finite(mp.inertia_com(i), stage, "inertia");
}

}  // namespace

MassProperties mesh_mass_properties(const meshes::TriangleMesh& mesh, double density) {
  require(std::isfinite(density) && density > 0, "density", density, "kg/m^3", "must be > 0");
  if (mesh.triangle_count() == 0) throw InputError("mass properties: the mesh has no triangles");
  Eigen::Vector3d lo, hi;
  meshes::bounding_box(mesh, lo, hi);
  const Eigen::Vector3d o = 0.5 * (lo + hi);  // local origin: no digits lost far from 0

  // Sum over signed tetrahedra (o, a, b, c); d = 6 V_t.
  double v6 = 0, area2 = 0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  double sxx = 0, syy = 0, szz = 0, sxy = 0, sxz = 0, syz = 0;
  const auto& V = mesh.V;
  const auto& F = mesh.F;
  for (Eigen::Index f = 0; f < F.rows(); ++f) {
    const Eigen::Vector3d a = V.row(F(f, 0)).transpose() - o;
    const Eigen::Vector3d b = V.row(F(f, 1)).transpose() - o;
    const Eigen::Vector3d c = V.row(F(f, 2)).transpose() - o;
    const double d = a.dot(b.cross(c));
    const Eigen::Vector3d s = a + b + c;
    area2 += (b - a).cross(c - a).norm();
    v6 += d;
    h += d * s;  // /24 below: ∫x dV = V_t s/4
    // ∫ x xᵀ dV = V_t/20 (a aᵀ + b bᵀ + c cᵀ + s sᵀ) = d/120 (...)
    sxx += d * (a.x() * a.x() + b.x() * b.x() + c.x() * c.x() + s.x() * s.x());
    syy += d * (a.y() * a.y() + b.y() * b.y() + c.y() * c.y() + s.y() * s.y());
    szz += d * (a.z() * a.z() + b.z() * b.z() + c.z() * c.z() + s.z() * s.z());
    sxy += d * (a.x() * a.y() + b.x() * b.y() + c.x() * c.y() + s.x() * s.y());
    sxz += d * (a.x() * a.z() + b.x() * b.z() + c.x() * c.z() + s.x() * s.z());
    syz += d * (a.y() * a.z() + b.y() * b.z() + c.y() * c.z() + s.y() * s.z());
  }
  const double vol = v6 / 6.0;
  if (!(vol > 0)) {
    std::ostringstream m;
    m << "mass properties: signed volume = " << vol << " m^3: must be > 0 (the mesh is "
      << (vol < 0 ? "inside-out: its faces point inward; repair or flip it" : "open or flat") << ")";
    throw InputError(m.str());
  }
  Eigen::Matrix3d S;
  S << sxx, sxy, sxz, sxy, syy, syz, sxz, syz, szz;
  S /= 120.0;
  const Eigen::Vector3d c_local = h / 24.0 / vol;
  const Eigen::Matrix3d C = S - vol * c_local * c_local.transpose();  // about the COM, ρ = 1

  MassProperties mp;
  mp.volume = vol;
  mp.area = 0.5 * area2;
  mp.mass = density * vol;
  mp.com = o + c_local;
  mp.inertia_com = symmetrized(density * inertia_from_covariance(C));
  ensure_finite_mp(mp, "mesh mass properties");
  return mp;
}

MassProperties shell_mass_properties(const meshes::TriangleMesh& mesh, double density, double wall_thickness,
                                     double top_bottom_thickness, const Eigen::Vector3d& build_direction) {
  require(std::isfinite(density) && density > 0, "density", density, "kg/m^3", "must be > 0");
  require(std::isfinite(wall_thickness) && wall_thickness >= 0, "wall thickness", wall_thickness, "m", "must be >= 0");
  require(std::isfinite(top_bottom_thickness) && top_bottom_thickness >= 0, "top/bottom thickness",
          top_bottom_thickness, "m", "must be >= 0");
  require(build_direction.allFinite() && build_direction.norm() > 0, "build direction", build_direction.norm(), "",
          "must be a non-zero vector");
  const Eigen::Vector3d bz = build_direction.normalized();
  Eigen::Vector3d lo, hi;
  meshes::bounding_box(mesh, lo, hi);
  const Eigen::Vector3d o = 0.5 * (lo + hi);
  double m = 0, area = 0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)).transpose() - o;
    const Eigen::Vector3d b = mesh.V.row(mesh.F(f, 1)).transpose() - o;
    const Eigen::Vector3d c = mesh.V.row(mesh.F(f, 2)).transpose() - o;
    const Eigen::Vector3d n2 = (b - a).cross(c - a);
    const double A = 0.5 * n2.norm();
    if (!(A > 0)) continue;
    const double nz = std::abs(n2.normalized().dot(bz));
    // Perimeters are measured horizontally, top/bottom layers vertically: their extent
    // along the surface normal is t_wall·sin(angle to the build axis) and t_tb·|cos|.
    const double t = std::max(wall_thickness * std::sqrt(std::max(0.0, 1 - nz * nz)), top_bottom_thickness * nz);
    const double w = density * t * A;
    const Eigen::Vector3d s = a + b + c;
    m += w;
    area += A;
    h += w * s / 3.0;  // ∫ x dA = A s/3
    S += w / 12.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
  }
  MassProperties mp;
  mp.area = area;
  if (!(m > 0)) return mp;
  const Eigen::Vector3d c_local = h / m;
  mp.mass = m;
  mp.volume = m / density;
  mp.com = o + c_local;
  mp.inertia_com = symmetrized(inertia_from_covariance(S - m * c_local * c_local.transpose()));
  ensure_finite_mp(mp, "shell mass properties");
  return mp;
}

MassProperties weighted_sum(const std::vector<MassProperties>& parts, const std::vector<double>& weights) {
  if (parts.size() != weights.size())
    throw ComputationError("weighted_sum: " + std::to_string(parts.size()) + " parts but " +
                           std::to_string(weights.size()) + " weights");
  MassProperties out;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < parts.size(); ++i) {
    out.mass += weights[i] * parts[i].mass;
    first += weights[i] * parts[i].mass * parts[i].com;
    out.volume += weights[i] * parts[i].volume;
    out.area += weights[i] * parts[i].area;
  }
  if (!(out.mass > 0)) throw ComputationError("mass combination: total mass " + format_g(out.mass) + " kg is not > 0");
  out.com = first / out.mass;
  // Parallel-axis theorem: each inertia moved from its own COM to the combined COM.
  for (std::size_t i = 0; i < parts.size(); ++i)
    out.inertia_com += weights[i] * (parts[i].inertia_com + steiner(parts[i].mass, parts[i].com - out.com));
  out.inertia_com = symmetrized(out.inertia_com);
  ensure_finite_mp(out, "mass combination");
  return out;
}

MassProperties combine(const std::vector<MassProperties>& parts) {
  double m = 0;
  for (const auto& p : parts) m += p.mass;
  if (parts.empty() || !(m > 0)) {
    MassProperties z;
    for (const auto& p : parts) {
      z.volume += p.volume;
      z.area += p.area;
    }
    return z;
  }
  return weighted_sum(parts, std::vector<double>(parts.size(), 1.0));
}

MassProperties transformed(const MassProperties& mp, const Eigen::Isometry3d& X_AF) {
  MassProperties out = mp;
  const Eigen::Matrix3d R = X_AF.linear();
  out.com = X_AF * mp.com;
  out.inertia_com = symmetrized(R * mp.inertia_com * R.transpose());
  return out;
}

Eigen::Matrix3d inertia_about(const MassProperties& mp, const Eigen::Vector3d& p) {
  return mp.inertia_com + steiner(mp.mass, mp.com - p);
}

MassProperties scaled_to_mass(const MassProperties& mp, double measured_mass) {
  require(std::isfinite(measured_mass) && measured_mass > 0, "measured mass", measured_mass, "kg", "must be > 0");
  if (!(mp.mass > 0)) throw InputError("measured mass given for a part whose modelled mass is 0");
  MassProperties out = mp;
  const double k = measured_mass / mp.mass;
  out.mass = measured_mass;
  out.inertia_com = mp.inertia_com * k;
  return out;
}

PrincipalAxes principal_axes(const Eigen::Matrix3d& inertia) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(symmetrized(inertia));
  PrincipalAxes p;
  p.moments = es.eigenvalues();
  p.axes = es.eigenvectors();
  if (p.axes.determinant() < 0) p.axes.col(2) *= -1;
  return p;
}

MassProperties solid_box(double mass, const Eigen::Vector3d& size) {
  require(std::isfinite(mass) && mass > 0, "box mass", mass, "kg", "must be > 0");
  for (int i = 0; i < 3; ++i) require(std::isfinite(size[i]) && size[i] > 0, "box size", size[i], "m", "must be > 0");
  MassProperties mp;
  mp.mass = mass;
  mp.volume = size.prod();
  mp.area = 2 * (size.x() * size.y() + size.y() * size.z() + size.x() * size.z());
  const Eigen::Vector3d s2 = size.cwiseProduct(size);
  mp.inertia_com.diagonal() << mass * (s2.y() + s2.z()) / 12, mass * (s2.x() + s2.z()) / 12, mass * (s2.x() + s2.y()) / 12;
  return mp;
}

MassProperties solid_cylinder(double mass, double radius_outer, double length, double radius_inner) {
  require(std::isfinite(mass) && mass > 0, "cylinder mass", mass, "kg", "must be > 0");
  require(std::isfinite(radius_outer) && radius_outer > 0, "cylinder radius", radius_outer, "m", "must be > 0");
  require(std::isfinite(length) && length > 0, "cylinder length", length, "m", "must be > 0");
  require(std::isfinite(radius_inner) && radius_inner >= 0 && radius_inner < radius_outer, "cylinder inner radius",
          radius_inner, "m", "must be >= 0 and < the outer radius");
  MassProperties mp;
  mp.mass = mass;
  const double r2 = radius_outer * radius_outer + radius_inner * radius_inner;
  mp.volume = M_PI * (radius_outer * radius_outer - radius_inner * radius_inner) * length;
  mp.area = 2 * M_PI * (radius_outer + radius_inner) * length +
            2 * M_PI * (radius_outer * radius_outer - radius_inner * radius_inner);
  const double ixx = mass * (3 * r2 + length * length) / 12;
  mp.inertia_com.diagonal() << ixx, ixx, mass * r2 / 2;
  return mp;
}

MassProperties solid_sphere(double mass, double radius) {
  require(std::isfinite(mass) && mass > 0, "sphere mass", mass, "kg", "must be > 0");
  require(std::isfinite(radius) && radius > 0, "sphere radius", radius, "m", "must be > 0");
  MassProperties mp;
  mp.mass = mass;
  mp.volume = 4.0 / 3.0 * M_PI * radius * radius * radius;
  mp.area = 4 * M_PI * radius * radius;
  mp.inertia_com = Eigen::Matrix3d::Identity() * (0.4 * mass * radius * radius);
  return mp;
}

MassProperties point_mass(double mass) {
  require(std::isfinite(mass) && mass > 0, "point mass", mass, "kg", "must be > 0");
  MassProperties mp;
  mp.mass = mass;
  return mp;
}

std::vector<std::string> plausibility_warnings(const std::string& what, double max_extent, double mass) {
  std::vector<std::string> w;
  if (max_extent > 2.0)
    w.push_back(what + ": largest extent " + format_g(max_extent) +
                " m is implausible for a robot part (a mesh in millimetres read as metres? use units mm)");
  else if (max_extent > 0 && max_extent < 2e-3)
    w.push_back(what + ": largest extent " + format_g(max_extent * 1e3) +
                " mm is implausible for a robot part (a mesh in metres read as millimetres? use units m)");
  if (mass > 20.0)
    w.push_back(what + ": mass " + format_g(mass) + " kg is implausible for a robot part (unit slip in the mesh or the density?)");
  else if (mass > 0 && mass < 1e-4)
    w.push_back(what + ": mass " + format_g(mass * 1e3) + " g is implausible for a robot part (unit slip in the mesh or the density?)");
  return w;
}

std::string inertia_problem(const Eigen::Matrix3d& inertia) {
  if (!inertia.allFinite()) return "inertia tensor has non-finite entries";
  const Eigen::Matrix3d S = symmetrized(inertia);
  const double scale = std::max(S.cwiseAbs().maxCoeff(), 1e-300);
  if ((inertia - inertia.transpose()).cwiseAbs().maxCoeff() > 1e-9 * scale) return "inertia tensor is not symmetric";
  const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(S, Eigen::EigenvaluesOnly).eigenvalues();
  const double tol = 1e-9 * scale;
  if (e.minCoeff() < -tol) return "principal moment " + format_g(e.minCoeff()) + " kg*m^2 < 0";
  if (e[2] > e[0] + e[1] + tol)
    return "principal moments " + format_g(e[0]) + ", " + format_g(e[1]) + ", " + format_g(e[2]) +
           " kg*m^2 violate the triangle inequality (largest > sum of the other two)";
  return "";
}

}  // namespace blue::mass
