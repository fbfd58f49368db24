#include "topopt/problems/mbb.hpp"

namespace blue::topopt {

Problem mbb_problem(int nelx, int nely) {
  check_grid_size(nelx, nely, 0);
  Problem p;
  p.name = "mbb";
  p.grid = Grid{nelx, nely, 0, 1.0};
  p.material.youngs_modulus = 1.0;
  p.material.poisson_ratio = 0.3;
  p.material.emin_ratio = 1e-9;
  p.material.thickness = 1.0;
  // top88: fixeddofs = union(1:2:2*(nely+1), 2*(nelx+1)*(nely+1)).
  Support sym;
  sym.nodes = NodeSelection::on_side(Side::xmin, "symmetry line");
  sym.fix_y = sym.fix_z = false;
  Support roller;
  roller.nodes = NodeSelection::nearest(Eigen::Vector3d(nelx, 0, 0), "bottom-right roller");
  roller.fix_x = roller.fix_z = false;
  p.supports = {sym, roller};
  // top88: F = sparse(2, 1, -1, ...): unit downward load at the top-left node.
  Load f;
  f.nodes = NodeSelection::nearest(Eigen::Vector3d(0, nely, 0), "top-left node");
  f.force = Eigen::Vector3d(0, -1, 0);
  p.load_cases = {LoadCase{"top88 load", 1.0, {f}}};
  p.notes.push_back("half MBB beam as in top88.m: unit load, E0 = 1, nu = 0.3, unit elements");
  return p;
}

}  // namespace blue::topopt
