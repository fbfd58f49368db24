#include "topopt/problem.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "core/input_error.hpp"
#include "topopt/symmetry.hpp"

namespace blue::topopt {

namespace {

std::string mm(double metres) {
  char b[64];
  std::snprintf(b, sizeof b, "%.6g mm", metres * 1e3);
  return b;
}

std::string mm3(const Eigen::Vector3d& p, bool three) {
  char b[128];
  if (three)
    std::snprintf(b, sizeof b, "(%.6g, %.6g, %.6g) mm", p.x() * 1e3, p.y() * 1e3, p.z() * 1e3);
  else
    std::snprintf(b, sizeof b, "(%.6g, %.6g) mm", p.x() * 1e3, p.y() * 1e3);
  return b;
}

const char* side_name(Side s) {
  switch (s) {
    case Side::xmin: return "xmin (left)";
    case Side::xmax: return "xmax (right)";
    case Side::ymin: return "ymin (bottom)";
    case Side::ymax: return "ymax (top)";
    case Side::zmin: return "zmin (back)";
    case Side::zmax: return "zmax (front)";
  }
  return "?";
}

// Distance of p from the axis line through c along `axis` (2D: plain distance in x-y).
double radial_distance(const Eigen::Vector3d& p, const Eigen::Vector3d& c, int axis, bool three) {
  Eigen::Vector3d d = p - c;
  if (!three) d.z() = 0.0;
  else d[axis] = 0.0;
  return d.norm();
}

// Is the disc/cylinder cross-section of radius r about c (axis `axis`) inside the domain?
bool circle_inside(const Grid& g, const Eigen::Vector3d& c, double r, int axis) {
  const Eigen::Vector3d ext = g.extent();
  const double tol = 1e-9 * g.h;
  for (int a = 0; a < g.dim(); ++a) {
    if (g.is3d() && a == axis) {
      if (!(c[a] >= -tol && c[a] <= ext[a] + tol)) return false;
      continue;
    }
    if (!(c[a] - r >= -tol && c[a] + r <= ext[a] + tol)) return false;
  }
  return true;
}

bool inside_shape(const PassiveShape& s, const Eigen::Vector3d& c, bool three) {
  using K = PassiveShape::Kind;
  switch (s.kind) {
    case K::circle:
    case K::cylinder: {
      if (three && (c[s.axis] < s.axis_min || c[s.axis] > s.axis_max)) return false;
      return radial_distance(c, s.centre, s.axis, three) < s.radius_outer;
    }
    case K::ring:
    case K::tube: {
      if (three && (c[s.axis] < s.axis_min || c[s.axis] > s.axis_max)) return false;
      const double d = radial_distance(c, s.centre, s.axis, three);
      return d >= s.radius_inner && d < s.radius_outer;
    }
    case K::rectangle:
    case K::box:
      for (int a = 0; a < (three ? 3 : 2); ++a)
        if (c[a] < s.box_min[a] || c[a] > s.box_max[a]) return false;
      return true;
  }
  return false;
}

const char* shape_kind(PassiveShape::Kind k) {
  using K = PassiveShape::Kind;
  switch (k) {
    case K::circle: return "circle";
    case K::ring: return "ring";
    case K::rectangle: return "rectangle";
    case K::cylinder: return "cylinder";
    case K::tube: return "tube";
    case K::box: return "box";
  }
  return "?";
}

void validate_shape(const Grid& g, const PassiveShape& s, std::size_t index) {
  using K = PassiveShape::Kind;
  const std::string field =
      "passive[" + std::to_string(index) + "]" + (s.name.empty() ? "" : " '" + s.name + "'");
  const bool three = g.is3d();
  if (!three && (s.kind == K::cylinder || s.kind == K::tube || s.kind == K::box))
    throw InputError(field + ": a " + shape_kind(s.kind) +
                     " is a 3D shape; on a 2D grid use circle, ring or rectangle");
  if (three && (s.kind == K::circle || s.kind == K::ring))
    throw InputError(field + ": a " + shape_kind(s.kind) +
                     " is a 2D shape; on a 3D grid use cylinder, tube or box");
  const Eigen::Vector3d ext = g.extent();
  const double tol = 1e-9 * g.h;
  if (s.kind == K::rectangle || s.kind == K::box) {
    for (int a = 0; a < g.dim(); ++a) {
      require(std::isfinite(s.box_min[a]) && std::isfinite(s.box_max[a]) && s.box_min[a] <= s.box_max[a],
              field + ".box_min/box_max", s.box_min[a], "m", "must be finite with box_min <= box_max");
      if (s.box_min[a] < -tol || s.box_max[a] > ext[a] + tol)
        throw InputError(field + ": box " + mm3(s.box_min, three) + " to " + mm3(s.box_max, three) +
                         " lies outside the domain " + mm3(Eigen::Vector3d::Zero(), three) + " to " +
                         mm3(ext, three));
    }
    return;
  }
  for (int a = 0; a < g.dim(); ++a)
    require(std::isfinite(s.centre[a]), field + ".centre", s.centre[a], "m", "must be finite");
  require(std::isfinite(s.radius_outer) && s.radius_outer > 0, field + ".radius_outer",
          s.radius_outer * 1e3, "mm", "must be > 0");
  require(std::isfinite(s.radius_inner) && s.radius_inner >= 0 && s.radius_inner < s.radius_outer,
          field + ".radius_inner", s.radius_inner * 1e3, "mm", "must be >= 0 and < radius_outer");
  if (three) require(s.axis >= 0 && s.axis <= 2, field + ".axis", s.axis, "", "must be 0 (x), 1 (y) or 2 (z)");
  if (!circle_inside(g, s.centre, s.radius_outer, s.axis))
    throw InputError(field + ": " + shape_kind(s.kind) + " of radius " + mm(s.radius_outer) + " at " +
                     mm3(s.centre, three) + " lies outside the domain " +
                     mm3(Eigen::Vector3d::Zero(), three) + " to " + mm3(ext, three));
}

}  // namespace

Eigen::Vector3d Grid::node_position(std::int64_t n) const {
  const std::int64_t per_layer = static_cast<std::int64_t>(nelx + 1) * (nely + 1);
  const std::int64_t k = n / per_layer;
  const std::int64_t r = n % per_layer;
  const std::int64_t i = r / (nely + 1);
  const std::int64_t j = nely - r % (nely + 1);
  return Eigen::Vector3d(i * h, j * h, k * h);
}

Eigen::Vector3d Grid::element_centre(std::int64_t e) const {
  const std::int64_t per_layer = static_cast<std::int64_t>(nelx) * nely;
  const std::int64_t k = e / per_layer;
  const std::int64_t r = e % per_layer;
  const std::int64_t i = r / nely;
  const std::int64_t j = nely - 1 - r % nely;
  return Eigen::Vector3d((i + 0.5) * h, (j + 0.5) * h, is3d() ? (k + 0.5) * h : 0.0);
}

NodeSelection NodeSelection::on_side(Side s, std::string name) {
  NodeSelection n;
  n.kind = Kind::side;
  n.side = s;
  n.name = std::move(name);
  return n;
}
NodeSelection NodeSelection::nearest(const Eigen::Vector3d& p, std::string name) {
  NodeSelection n;
  n.kind = Kind::point;
  n.point = p;
  n.name = std::move(name);
  return n;
}
NodeSelection NodeSelection::in_box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, std::string name) {
  NodeSelection n;
  n.kind = Kind::box;
  n.box_min = lo;
  n.box_max = hi;
  n.name = std::move(name);
  return n;
}
NodeSelection NodeSelection::hole_boundary(const Eigen::Vector3d& centre, double radius, int axis,
                                           const Eigen::Vector3d& half, std::string name) {
  NodeSelection n;
  n.kind = Kind::hole;
  n.point = centre;
  n.radius = radius;
  n.axis = axis;
  n.half = half;
  n.name = std::move(name);
  return n;
}

std::string describe(const NodeSelection& s) {
  std::string d;
  switch (s.kind) {
    case NodeSelection::Kind::side: d = std::string("side ") + side_name(s.side); break;
    case NodeSelection::Kind::point: d = "node nearest " + mm3(s.point, true); break;
    case NodeSelection::Kind::box: d = "nodes in box " + mm3(s.box_min, true) + " to " + mm3(s.box_max, true); break;
    case NodeSelection::Kind::hole:
      d = "boundary of hole r = " + mm(s.radius) + " at " + mm3(s.point, true);
      if (s.half.norm() > 0) d += " (bearing half)";
      break;
  }
  if (!s.name.empty()) d = "'" + s.name + "' (" + d + ")";
  return d;
}

std::vector<std::int64_t> select_nodes(const Grid& g, const NodeSelection& s) {
  std::vector<std::int64_t> out;
  const bool three = g.is3d();
  const int kmax = three ? g.nelz : 0;
  const Eigen::Vector3d ext = g.extent();
  const double tol = 1e-9 * g.h;
  switch (s.kind) {
    case NodeSelection::Kind::side: {
      if (!three && (s.side == Side::zmin || s.side == Side::zmax))
        throw InputError("support/load on " + describe(s) + ": a 2D grid has no z sides");
      // Index ranges of the side (only its nodes are visited).
      int i0 = 0, i1 = g.nelx, j0 = 0, j1 = g.nely, k0 = 0, k1 = kmax;
      switch (s.side) {
        case Side::xmin: i1 = 0; break;
        case Side::xmax: i0 = g.nelx; break;
        case Side::ymin: j1 = 0; break;
        case Side::ymax: j0 = g.nely; break;
        case Side::zmin: k1 = 0; break;
        case Side::zmax: k0 = kmax; break;
      }
      for (int k = k0; k <= k1; ++k)
        for (int i = i0; i <= i1; ++i)
          for (int j = j0; j <= j1; ++j) out.push_back(g.node(i, j, k));
      break;
    }
    case NodeSelection::Kind::point: {
      for (int a = 0; a < g.dim(); ++a)
        if (!(std::isfinite(s.point[a]) && s.point[a] >= -tol && s.point[a] <= ext[a] + tol))
          throw InputError(describe(s) + ": the point lies outside the domain " +
                           mm3(Eigen::Vector3d::Zero(), three) + " to " + mm3(ext, three));
      const int i = static_cast<int>(std::lround(s.point.x() / g.h));
      const int j = static_cast<int>(std::lround(s.point.y() / g.h));
      const int k = three ? static_cast<int>(std::lround(s.point.z() / g.h)) : 0;
      out.push_back(g.node(std::clamp(i, 0, g.nelx), std::clamp(j, 0, g.nely), std::clamp(k, 0, kmax)));
      break;
    }
    case NodeSelection::Kind::box: {
      for (int a = 0; a < g.dim(); ++a)
        if (!(std::isfinite(s.box_min[a]) && std::isfinite(s.box_max[a]) && s.box_min[a] <= s.box_max[a]))
          throw InputError(describe(s) + ": box corners must be finite with min <= max");
      const double bt = 1e-9 * g.h;
      auto lo = [&](int a, int n) { return std::clamp(static_cast<int>(std::ceil((s.box_min[a] - bt) / g.h)), 0, n); };
      auto hi = [&](int a, int n) { return std::clamp(static_cast<int>(std::floor((s.box_max[a] + bt) / g.h)), -1, n); };
      const int k0 = three ? lo(2, kmax) : 0, k1 = three ? hi(2, kmax) : 0;
      for (int k = k0; k <= k1; ++k)
        for (int i = lo(0, g.nelx); i <= hi(0, g.nelx); ++i)
          for (int j = lo(1, g.nely); j <= hi(1, g.nely); ++j) out.push_back(g.node(i, j, k));
      break;
    }
    case NodeSelection::Kind::hole: {
      require(std::isfinite(s.radius) && s.radius > 0, describe(s) + " radius", s.radius * 1e3, "mm", "must be > 0");
      if (!circle_inside(g, s.point, s.radius, s.axis))
        throw InputError(describe(s) + ": the hole lies outside the domain " +
                         mm3(Eigen::Vector3d::Zero(), three) + " to " + mm3(ext, three));
      // A node is on the boundary when its adjacent elements are partly inside, partly outside.
      auto elem_inside = [&](int ei, int ej, int ek) {
        const Eigen::Vector3d c((ei + 0.5) * g.h, (ej + 0.5) * g.h, three ? (ek + 0.5) * g.h : 0.0);
        return radial_distance(c, s.point, s.axis, three) < s.radius;
      };
      // Visit only the nodes near the hole (its axis spans the whole grid).
      const double reach = s.radius + 2 * g.h;
      int lo[3] = {0, 0, 0}, hi[3] = {g.nelx, g.nely, kmax};
      for (int a = 0; a < g.dim(); ++a) {
        if (three && a == s.axis) continue;
        lo[a] = std::clamp(static_cast<int>(std::floor((s.point[a] - reach) / g.h)), 0, hi[a]);
        hi[a] = std::clamp(static_cast<int>(std::ceil((s.point[a] + reach) / g.h)), 0, hi[a]);
      }
      for (int k = lo[2]; k <= hi[2]; ++k)
        for (int i = lo[0]; i <= hi[0]; ++i)
          for (int j = lo[1]; j <= hi[1]; ++j) {
            const Eigen::Vector3d p(i * g.h, j * g.h, k * g.h);
            if (radial_distance(p, s.point, s.axis, three) > reach) continue;
            bool any_in = false, any_out = false;
            for (int dk = three ? -1 : 0; dk <= 0; ++dk)
              for (int di = -1; di <= 0; ++di)
                for (int dj = -1; dj <= 0; ++dj) {
                  const int ei = i + di, ej = j + dj, ek = k + dk;
                  if (ei < 0 || ej < 0 || ek < 0 || ei >= g.nelx || ej >= g.nely || (three && ek >= g.nelz)) continue;
                  (elem_inside(ei, ej, ek) ? any_in : any_out) = true;
                }
            if (!(any_in && any_out)) continue;
            if (s.half.norm() > 0) {
              Eigen::Vector3d r = p - s.point;
              if (three) r[s.axis] = 0.0; else r.z() = 0.0;
              if (r.dot(s.half) <= 1e-12 * g.h) continue;
            }
            out.push_back(g.node(i, j, k));
          }
      break;
    }
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  if (out.empty())
    throw InputError(describe(s) + ": selects no node of the " + std::to_string(g.nelx) + " x " +
                     std::to_string(g.nely) + (three ? " x " + std::to_string(g.nelz) : std::string()) +
                     " grid (a hole must be at least one element across)");
  return out;
}

namespace {

// The full structure of a problem on a mirrored grid (same description, unfolded grid).
Problem unfolded_problem(const Problem& p) {
  Problem full = p;
  full.grid = p.grid.unfolded();
  return full;
}

// Number of symmetry planes half-grid node (i, j, k) lies on.
int planes_at(const Grid& g, int i, int j, int k) {
  return (g.mirror[0] && i == g.nelx) + (g.mirror[1] && j == g.nely) + (g.is3d() && g.mirror[2] && k == g.nelz);
}

}  // namespace

void check_grid_size(int nelx, int nely, int nelz) {
  const std::pair<const char*, int> sides[] = {{"nelx", nelx}, {"nely", nely}, {"nelz", nelz}};
  for (const auto& [name, n] : sides)
    require(n <= kMaxElementsPerSide, name, n, "",
            "more than the limit of " + std::to_string(kMaxElementsPerSide) + " elements along one side of a grid");
  const std::int64_t nodes = (std::int64_t{nelx} + 1) * (std::int64_t{nely} + 1) * (nelz > 0 ? std::int64_t{nelz} + 1 : 1);
  const std::int64_t dofs = nodes * (nelz > 0 ? 3 : 2);
  require(dofs < 2147483647, "grid dofs", static_cast<double>(dofs), "",
          "must be < 2^31 (the solvers use 32-bit indices): use a coarser grid");
}

void validate(const Problem& p) {
  const Grid& g = p.grid;
  check_grid_size(g.nelx, g.nely, g.nelz);
  if (g.mirrored()) {
    if (!g.is3d() && g.mirror[2]) throw InputError("symmetry plane z: a 2D grid has no z axis");
    require(g.nelx >= 1 && g.nely >= 1 && g.nelz >= 0, "symmetric half grid", g.nelx, "",
            "must have at least one element along each axis");
    const Problem full = unfolded_problem(p);
    validate(full);
    for (int a = 0; a < g.dim(); ++a)
      if (g.mirror[static_cast<std::size_t>(a)]) check_mirror_symmetry(full, a);
    return;
  }
  require(g.nelx >= 2, "nelx", g.nelx, "", "must be >= 2");
  require(g.nely >= 2, "nely", g.nely, "", "must be >= 2");
  require(g.nelz >= 0, "nelz", g.nelz, "", "must be >= 1 for a 3D grid (0 for 2D)");
  require(std::isfinite(g.h) && g.h > 0, "element size h", g.h, "m", "must be > 0");
  require(static_cast<double>(g.dof_count()) < 2147483647.0, "grid dofs", static_cast<double>(g.dof_count()),
          "", "must be < 2^31 (the solver uses 32-bit indices)");
  const SimpMaterial& m = p.material;
  require(std::isfinite(m.youngs_modulus) && m.youngs_modulus > 0, "material.youngs_modulus", m.youngs_modulus,
          "Pa", "must be > 0");
  require(std::isfinite(m.poisson_ratio) && m.poisson_ratio > -1 && m.poisson_ratio < 0.5,
          "material.poisson_ratio", m.poisson_ratio, "", "must be in (-1, 0.5)");
  require(std::isfinite(m.emin_ratio) && m.emin_ratio > 0 && m.emin_ratio < 1, "material.emin_ratio",
          m.emin_ratio, "", "must be in (0, 1)");
  if (!g.is3d())
    require(std::isfinite(m.thickness) && m.thickness > 0, "material.thickness", m.thickness, "m", "must be > 0");
  if (!std::isnan(m.strength))
    require(std::isfinite(m.strength) && m.strength > 0, "material.strength", m.strength, "Pa", "must be > 0 (or unset)");
  if (p.supports.empty()) throw InputError("problem '" + p.name + "': no support (the structure could move freely)");
  if (p.load_cases.empty()) throw InputError("problem '" + p.name + "': no load case");
  for (const Support& s : p.supports) {
    if (!(s.fix_x || s.fix_y || (g.is3d() && s.fix_z)))
      throw InputError("support on " + describe(s.nodes) + ": fixes no component");
    select_nodes(g, s.nodes);
  }
  for (std::size_t l = 0; l < p.load_cases.size(); ++l) {
    const LoadCase& lc = p.load_cases[l];
    const std::string f = "load_cases[" + std::to_string(l) + "]" + (lc.name.empty() ? "" : " '" + lc.name + "'");
    require(std::isfinite(lc.weight) && lc.weight > 0, f + ".weight", lc.weight, "", "must be > 0");
    if (lc.loads.empty()) throw InputError(f + ": has no load");
    double total = 0;
    for (const Load& ld : lc.loads) {
      for (int a = 0; a < 3; ++a) require_finite(ld.force[a], f + ".force", "N");
      select_nodes(g, ld.nodes);
      if (ld.distribution == Load::Distribution::bearing && ld.nodes.kind != NodeSelection::Kind::hole)
        throw InputError(f + ": a bearing load needs a hole selection, not " + describe(ld.nodes));
      if (ld.distribution == Load::Distribution::couple) {
        require_finite(ld.moment, f + ".moment", "N*m");
        if (ld.nodes.kind != NodeSelection::Kind::hole)
          throw InputError(f + ": a couple needs a hole selection, not " + describe(ld.nodes));
        total += std::abs(ld.moment) / g.h;  // a force scale, only to refuse an all-zero case
      } else {
        total += g.is3d() ? ld.force.norm() : ld.force.head<2>().norm();
      }
    }
    require(total > 0, f + " total force", total, "N", "must be non-zero");
  }
  for (std::size_t i = 0; i < p.passive.size(); ++i) validate_shape(g, p.passive[i], i);
}

std::vector<char> fixed_dofs(const Problem& p) {
  const Grid& g = p.grid;
  const int d = g.dim();
  if (g.mirrored()) {
    // The full structure's supports on the kept half, plus a roller on every plane.
    const Grid gf = g.unfolded();
    const std::vector<char> ff = fixed_dofs(unfolded_problem(p));
    std::vector<char> fixed(static_cast<std::size_t>(g.dof_count()), 0);
    for (int k = 0; k <= (g.is3d() ? g.nelz : 0); ++k)
      for (int i = 0; i <= g.nelx; ++i)
        for (int j = 0; j <= g.nely; ++j) {
          const std::int64_t n = g.node(i, j, k), nf = gf.node(i, j, k);
          for (int a = 0; a < d; ++a) fixed[static_cast<std::size_t>(d * n + a)] = ff[static_cast<std::size_t>(d * nf + a)];
          const int at[3] = {i == g.nelx, j == g.nely, k == g.nelz};
          for (int a = 0; a < d; ++a)
            if (g.mirror[static_cast<std::size_t>(a)] && at[a]) fixed[static_cast<std::size_t>(d * n + a)] = 1;
        }
    return fixed;
  }
  std::vector<char> fixed(static_cast<std::size_t>(g.dof_count()), 0);
  for (const Support& s : p.supports)
    for (std::int64_t n : select_nodes(g, s.nodes)) {
      if (s.fix_x) fixed[static_cast<std::size_t>(d * n)] = 1;
      if (s.fix_y) fixed[static_cast<std::size_t>(d * n + 1)] = 1;
      if (d == 3 && s.fix_z) fixed[static_cast<std::size_t>(d * n + 2)] = 1;
    }
  return fixed;
}

Eigen::MatrixXd load_matrix(const Problem& p) {
  const Grid& g = p.grid;
  const int d = g.dim();
  if (g.mirrored()) {
    // The full structure's nodal forces on the kept half; a node on a plane carries half of
    // its force per plane (the other half acts on the mirror image).
    const Grid gf = g.unfolded();
    const Eigen::MatrixXd Ff = load_matrix(unfolded_problem(p));
    Eigen::MatrixXd F = Eigen::MatrixXd::Zero(g.dof_count(), Ff.cols());
    for (int k = 0; k <= (g.is3d() ? g.nelz : 0); ++k)
      for (int i = 0; i <= g.nelx; ++i)
        for (int j = 0; j <= g.nely; ++j) {
          const std::int64_t n = g.node(i, j, k), nf = gf.node(i, j, k);
          const double share = std::ldexp(1.0, -planes_at(g, i, j, k));
          for (int a = 0; a < d; ++a) F.row(d * n + a) = share * Ff.row(d * nf + a);
        }
    return F;
  }
  Eigen::MatrixXd F = Eigen::MatrixXd::Zero(g.dof_count(), static_cast<Eigen::Index>(p.load_cases.size()));
  for (std::size_t l = 0; l < p.load_cases.size(); ++l)
    for (const Load& ld : p.load_cases[l].loads) {
      const std::vector<std::int64_t> nodes = select_nodes(g, ld.nodes);
      if (ld.distribution == Load::Distribution::couple) {
        // Bolt-group torsion: F_i = M (a x r_i) / sum |r_j|^2.
        Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
        if (d == 3) axis = Eigen::Vector3d::Unit(ld.nodes.axis);
        std::vector<Eigen::Vector3d> r(nodes.size());
        double sum_r2 = 0;
        for (std::size_t q = 0; q < nodes.size(); ++q) {
          r[q] = g.node_position(nodes[q]) - ld.nodes.point;
          r[q] -= r[q].dot(axis) * axis;
          if (d == 2) r[q].z() = 0.0;
          sum_r2 += r[q].squaredNorm();
        }
        if (!(sum_r2 > 0)) throw InputError("couple on " + describe(ld.nodes) + ": the hole has no radius");
        for (std::size_t q = 0; q < nodes.size(); ++q) {
          const Eigen::Vector3d fq = ld.moment * axis.cross(r[q]) / sum_r2;
          for (int a = 0; a < d; ++a) F(d * nodes[q] + a, static_cast<Eigen::Index>(l)) += fq[a];
        }
        continue;
      }
      std::vector<double> w(nodes.size(), 1.0);
      if (ld.distribution == Load::Distribution::bearing) {
        Eigen::Vector3d dir = ld.force;
        if (d == 2) dir.z() = 0.0;
        if (dir.norm() > 0) dir.normalize();
        for (std::size_t q = 0; q < nodes.size(); ++q) {
          Eigen::Vector3d r = g.node_position(nodes[q]) - ld.nodes.point;
          if (d == 3) r[ld.nodes.axis] = 0.0; else r.z() = 0.0;
          w[q] = r.norm() > 0 ? std::max(0.0, r.normalized().dot(dir)) : 0.0;
        }
      }
      double sum = 0;
      for (double x : w) sum += x;
      if (!(sum > 0))
        throw InputError("load on " + describe(ld.nodes) + ": no node of the hole faces the force direction");
      for (std::size_t q = 0; q < nodes.size(); ++q)
        for (int a = 0; a < d; ++a)
          F(d * nodes[q] + a, static_cast<Eigen::Index>(l)) += ld.force[a] * w[q] / sum;
    }
  return F;
}

std::vector<signed char> passive_elements(const Problem& p) {
  const Grid& g = p.grid;
  std::vector<signed char> state(static_cast<std::size_t>(g.element_count()), 0);
  if (p.passive.empty()) return state;
  for (std::int64_t e = 0; e < g.element_count(); ++e) {
    const Eigen::Vector3d c = g.element_centre(e);
    for (const PassiveShape& s : p.passive)
      if (inside_shape(s, c, g.is3d())) state[static_cast<std::size_t>(e)] = s.solid ? 1 : -1;
  }
  return state;
}

}  // namespace blue::topopt
