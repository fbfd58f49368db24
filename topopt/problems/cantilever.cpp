#include "topopt/problems/cantilever.hpp"

namespace blue::topopt {

SimpOptions top3d_simp_options(int max_iterations) {
  SimpOptions o;
  o.volfrac = 0.3;
  o.penal = 3;
  o.rmin = 1.5;
  o.filter = FilterKind::density;
  o.max_iterations = max_iterations;
  return o;
}

Problem cantilever_problem(int nelx, int nely, int nelz) {
  check_grid_size(nelx, nely, nelz);
  Problem p;
  p.name = "cantilever";
  p.grid = Grid{nelx, nely, nelz, 1.0};
  p.material.youngs_modulus = 1.0;
  p.material.poisson_ratio = 0.3;
  p.material.emin_ratio = 1e-9;
  p.material.thickness = 1.0;
  Support clamp;
  clamp.nodes = NodeSelection::on_side(Side::xmin, "clamped end");
  p.supports = {clamp};
  Load f;
  if (nelz <= 0) {
    // top88 section 5.1: F = sparse(2*(nely+1)*(nelx+1), 1, -1, ...), fixeddofs = 1:2*(nely+1).
    f.nodes = NodeSelection::nearest(Eigen::Vector3d(nelx, 0, 0), "bottom-right node");
    f.force = Eigen::Vector3d(0, -1, 0);
    p.notes.push_back("2D cantilever as in top88's section 5.1: unit load at the bottom-right node");
  } else {
    // top3d.m: loadnid at (nelx, 0, 0:nelz), F = -1 on each node's y dof; fixed face x = 0.
    f.nodes = NodeSelection::in_box(Eigen::Vector3d(nelx, 0, 0), Eigen::Vector3d(nelx, 0, nelz), "loaded edge");
    f.force = Eigen::Vector3d(0, -(nelz + 1.0), 0);
    p.notes.push_back("3D cantilever as in top3d.m: -1 N on each node of the lower free edge");
  }
  p.load_cases = {LoadCase{"tip load", 1.0, {f}}};
  return p;
}

}  // namespace blue::topopt
