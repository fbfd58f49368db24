#include "analysis/shin/shin_problem.hpp"

#include <cmath>
#include <cstdio>

#include "core/input_error.hpp"

namespace blue::analysis {

using namespace topopt;

namespace {

Side parse_side(const std::string& s) {
  if (s == "xmin") return Side::xmin;
  if (s == "xmax") return Side::xmax;
  if (s == "ymin") return Side::ymin;
  if (s == "ymax") return Side::ymax;
  if (s == "zmin") return Side::zmin;
  if (s == "zmax") return Side::zmax;
  throw InputError("shin.fixed_face = " + s + ": must be one of xmin, xmax, ymin, ymax, zmin, zmax");
}

double distance_to_side(Side s, const Eigen::Vector3d& p, const Eigen::Vector3d& ext) {
  switch (s) {
    case Side::xmin: return p.x();
    case Side::xmax: return ext.x() - p.x();
    case Side::ymin: return p.y();
    case Side::ymax: return ext.y() - p.y();
    case Side::zmin: return p.z();
    case Side::zmax: return ext.z() - p.z();
  }
  return 0;
}

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char s[256];
  std::snprintf(s, sizeof s, f, a, b, c);
  return s;
}

}  // namespace

Problem shin_problem(const ShinSpec& s, bool three_d, int nelx) {
  check_grid_size(nelx, 0, 0);
  Problem p;
  p.name = "shin";
  double h = three_d ? s.element_size_3d : s.element_size;
  if (nelx > 0) h = s.width / nelx;
  require(std::isfinite(h) && h > 0, "shin element size", h * 1e3, "mm", "must be > 0");
  // Elements along one side, checked before the cast (an element size of 1e-300 mm would
  // otherwise wrap): more than 100000 along a side is far beyond any grid this machine can solve.
  auto count = [&](double side, const char* what) {
    const double n = std::round(side / h);
    if (!(n <= 1e5))
      throw InputError(fmt("shin grid: element size %.4g mm gives %.4g elements along the ", h * 1e3, side / h) + what +
                       fmt(" (%.4g mm); at most 100000", side * 1e3));
    return static_cast<int>(n);
  };
  const int nx = nelx > 0 ? nelx : count(s.width, "width");
  const int ny = count(s.length, "length");
  const int nz = three_d ? std::max(1, count(s.thickness, "thickness")) : 0;
  p.grid = Grid{nx, ny, nz, h};
  const Eigen::Vector3d ext = p.grid.extent();
  if (std::abs(ext.x() - s.width) > 1e-6 * s.width || std::abs(ext.y() - s.length) > 1e-6 * s.length ||
      (three_d && std::abs(ext.z() - s.thickness) > 1e-6 * s.thickness))
    p.notes.push_back(fmt("shin domain rounded to whole elements: %.4g x %.4g", ext.x() * 1e3, ext.y() * 1e3) +
                      (three_d ? fmt(" x %.4g mm", ext.z() * 1e3) : std::string(" mm")));
  for (const analysis::ShinHole* hole : {&s.upper_hole, &s.lower_hole})
    if (hole->diameter < 2 * h)
      throw InputError(fmt("shin grid: element size %.4g mm is too coarse for the %.4g mm hole", h * 1e3,
                           hole->diameter * 1e3) +
                       " '" + hole->name + "' (needs at least 2 elements across); use a larger --nelx");

  p.material.youngs_modulus = s.youngs_modulus;
  p.material.poisson_ratio = s.material.poisson_ratio;
  p.material.emin_ratio = 1e-9;
  p.material.thickness = s.thickness;
  p.material.strength = s.strength;

  // Holes: void inside, solid non-design ring around (preserved geometry).
  const double zc = three_d ? ext.z() / 2 : 0.0;
  for (const analysis::ShinHole* hole : {&s.upper_hole, &s.lower_hole}) {
    const Eigen::Vector3d c(hole->x, hole->y, zc);
    PassiveShape ring;
    ring.kind = three_d ? PassiveShape::Kind::tube : PassiveShape::Kind::ring;
    ring.solid = true;
    ring.centre = c;
    ring.radius_inner = hole->diameter / 2;
    ring.radius_outer = hole->diameter / 2 + s.ring_width;
    ring.axis = 2;
    ring.name = hole->name + " hole ring";
    PassiveShape bore = ring;
    bore.kind = three_d ? PassiveShape::Kind::cylinder : PassiveShape::Kind::circle;
    bore.solid = false;
    bore.radius_inner = 0.0;
    bore.radius_outer = hole->diameter / 2;
    bore.name = hole->name + " hole";
    p.passive.push_back(ring);
    p.passive.push_back(bore);
  }

  // Supports: the fixed face, and the boundary of the hole nearer to it.
  const Side face = parse_side(s.fixed_face);
  if (!three_d && (face == Side::zmin || face == Side::zmax))
    throw InputError("shin.fixed_face = " + s.fixed_face + ": a 2D shin has no z faces; use xmin, xmax, ymin or ymax");
  Support fixed;
  fixed.nodes = NodeSelection::on_side(face, "fixed face");
  p.supports.push_back(fixed);
  const Eigen::Vector3d cu(s.upper_hole.x, s.upper_hole.y, zc), cl(s.lower_hole.x, s.lower_hole.y, zc);
  const bool upper_nearer = distance_to_side(face, cu, ext) <= distance_to_side(face, cl, ext);
  if (!upper_nearer && s.fix_holes_on_fixed_face)
    throw InputError("shin: the lower hole (the loaded one) is nearer to the fixed face " + s.fixed_face +
                     " than the upper hole; fix another face or set fix_holes_on_fixed_face: false");
  if (s.fix_holes_on_fixed_face) {
    Support hole_fix;
    hole_fix.nodes = NodeSelection::hole_boundary(cu, s.upper_hole.diameter / 2, 2, Eigen::Vector3d::Zero(),
                                                  "upper hole");
    p.supports.push_back(hole_fix);
  }

  // Load cases: each force on the bearing half of its hole's boundary (in-plane part; the
  // out-of-plane part spread over the whole hole boundary in 3D), each moment as a couple.
  std::vector<std::string> case_notes;
  for (const analysis::ShinLoadCase& c : s.load_cases) {
    const bool upper = c.hole == "upper";
    if (upper && s.fix_holes_on_fixed_face)
      throw InputError("shin.load_cases '" + c.name +
                       "': loads the upper hole, which is held by the support (fix_holes_on_fixed_face); "
                       "load the lower hole or set fix_holes_on_fixed_face: false");
    const analysis::ShinHole& hole = upper ? s.upper_hole : s.lower_hole;
    const Eigen::Vector3d centre = upper ? cu : cl;
    const double r = hole.diameter / 2;
    const std::string where = hole.name + " hole";
    const Eigen::Vector3d dir(c.direction_x, c.direction_y, c.direction_z);
    const Eigen::Vector3d in_plane(dir.x(), dir.y(), 0.0);
    LoadCase lc{c.name, c.weight, {}};
    std::string text = c.name + ":";
    if (c.force > 0 && in_plane.norm() > 1e-12) {
      Load pull;
      pull.nodes = NodeSelection::hole_boundary(centre, r, 2, in_plane.normalized(), where);
      pull.force = c.force * in_plane;
      pull.distribution = Load::Distribution::bearing;
      lc.loads.push_back(pull);
      text += fmt(" %.4g N in-plane (%.3g, %.3g) on the bearing half (cosine distribution);", c.force * in_plane.norm(),
                  in_plane.normalized().x(), in_plane.normalized().y());
    }
    if (c.force > 0 && std::abs(dir.z()) > 1e-12) {
      if (three_d) {
        Load lateral;
        lateral.nodes = NodeSelection::hole_boundary(centre, r, 2, Eigen::Vector3d::Zero(), where);
        lateral.force = Eigen::Vector3d(0, 0, c.force * dir.z());
        lateral.distribution = Load::Distribution::uniform;
        lc.loads.push_back(lateral);
        text += fmt(" %.4g N along z spread over the hole;", c.force * dir.z());
      } else {
        p.notes.push_back("shin load case '" + c.name + "': its out-of-plane (z) part " +
                          fmt("%.4g N", c.force * dir.z()) + " is not carried by the 2D plane-stress model (3D only)");
      }
    }
    if (c.moment != 0.0) {
      Load couple;
      couple.nodes = NodeSelection::hole_boundary(centre, r, 2, Eigen::Vector3d::Zero(), where);
      couple.moment = c.moment;
      couple.distribution = Load::Distribution::couple;
      lc.loads.push_back(couple);
      text += fmt(" couple %.4g N*m about z (tangential forces proportional to the radius);", c.moment);
    }
    if (lc.loads.empty()) {
      p.notes.push_back("shin load case '" + c.name + "' has no load in the 2D model and is left out");
      continue;
    }
    text += fmt(" weight %.3g", c.weight);
    case_notes.push_back("shin load case " + text + " at the " + where);
    p.load_cases.push_back(std::move(lc));
  }
  if (p.load_cases.empty())
    throw InputError("shin.load_cases: none has a load the " + std::string(three_d ? "3D" : "2D") + " model carries");
  if (p.load_cases.size() > 1)
    case_notes.push_back("shin: " + std::to_string(p.load_cases.size()) +
                      " load cases optimized together by their weighted summed compliance sum_l w_l f_l^T u_l");

  p.notes.push_back(fmt("shin: E = %.4g GPa (infill %.0f %% of the solid material's)", s.youngs_modulus / 1e9,
                        s.infill * 100) +
                    ", nu = " + fmt("%.3g", s.material.poisson_ratio) + ", Emin = 1e-9 E");
  // The paper's single case keeps its one-line description; several cases get one note each.
  const bool single = p.load_cases.size() == 1 && p.load_cases[0].loads.size() == 1 &&
                      p.load_cases[0].loads[0].distribution == Load::Distribution::bearing &&
                      s.load_cases.size() == 1 && s.load_cases[0].hole == "lower";
  p.notes.push_back("shin: fixed face " + s.fixed_face + (s.fix_holes_on_fixed_face ? " and the upper hole" : "") +
                    (single ? fmt("; %.4g N on the lower hole's bearing half (cosine distribution)", s.load_cases[0].force)
                            : std::string()));
  if (!single)
    for (std::string& n : case_notes) p.notes.push_back(std::move(n));
  return p;
}

double shin_rmin_elements(const ShinSpec& spec, const Problem& problem) {
  return spec.filter_radius / problem.grid.h;
}

SimpOptions shin_simp_options(const ShinSpec& spec, const Problem& problem, bool printable,
                              std::vector<std::string>* notes) {
  SimpOptions o;
  o.volfrac = spec.volume_fraction;
  o.penal = spec.penal;
  o.rmin = shin_rmin_elements(spec, problem);
  o.filter = FilterKind::density;
  if (!printable) return o;
  const std::string n = apply_min_member(o, problem.grid, spec.min_member);
  if (notes && !n.empty()) notes->push_back(n);
  if (!spec.build_direction.empty()) {
    o.build_direction = spec.build_direction;
    if (notes) notes->push_back("overhang control for build direction " + spec.build_direction);
  }
  return o;
}

}  // namespace blue::analysis
