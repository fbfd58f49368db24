#include <catch2/catch.hpp>

#include <random>

#include "core/input_error.hpp"
#include "topopt/fe/assembly.hpp"
#include "topopt/problems/cantilever.hpp"
#include "topopt/simp.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace blue::topopt;

TEST_CASE("simp 3D: cantilever 60x20x4 matches top3d.m (200 iterations, c = 2416.66)",
          "[topopt][simp3d][paper]") {
  // Reference: top3d.m (Liu & Tovar 2014), typed from the paper's listing and run as
  // top3d(60,20,4,0.3,3,1.5) in GNU Octave 7.3.0 on this machine: it stops at maxloop = 200
  // (change still 0.013 > tolx) with "It.: 200 Obj.: 2416.661681", mean(xPhys) = 0.299999.
  // The late iterations oscillate with change ~0.01-0.05, so rounding decides when change first
  // drops below tolx: this code (multigrid CG, rtol 1e-8) may stop before 200; the compliance
  // must still agree within 1 %.
  const Problem p = cantilever_problem(60, 20, 4);
  SimpOptions o = top3d_simp_options(200);  // top3d's maxloop
  o.solver.kind = SolverKind::automatic;
  const SimpResult r = run_simp(p, o);
  INFO("solver " << r.solver);
  CHECK(r.iterations >= 120);
  CHECK(r.iterations <= 200);
  CHECK_THAT(r.compliance, WithinRel(2416.661681, 0.01));
  CHECK_THAT(r.volume_fraction, WithinAbs(0.3, 1e-3));
}

TEST_CASE("simp 3D: compliance gradients match central finite differences (density and heaviside)",
          "[topopt][simp3d][closed-form]") {
  Problem p = cantilever_problem(5, 3, 2);
  PassiveShape tube;
  tube.kind = PassiveShape::Kind::box;
  tube.box_min = Eigen::Vector3d(2, 1, 0);
  tube.box_max = Eigen::Vector3d(3, 2, 1);
  p.passive = {tube};
  const Eigen::Index n = p.grid.element_count();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.2, 0.9);
  Eigen::VectorXd x(n);
  for (Eigen::Index e = 0; e < n; ++e) x[e] = u(rng);
  for (FilterKind f : {FilterKind::none, FilterKind::density, FilterKind::heaviside}) {
    SimpOptions o;
    o.filter = f;
    o.rmin = 1.8;
    o.solver.kind = SolverKind::direct;
    const ComplianceEvaluation ev = evaluate_compliance(p, o, x, 3.0);
    const double scale = ev.dc_dx.cwiseAbs().maxCoeff();
    for (Eigen::Index e = 0; e < n; ++e) {
      Eigen::VectorXd xp = x, xm = x;
      xp[e] += 1e-6;
      xm[e] -= 1e-6;
      const double fd = (evaluate_compliance(p, o, xp, 3.0).compliance - evaluate_compliance(p, o, xm, 3.0).compliance) / 2e-6;
      INFO("element " << e << " filter " << to_string(f));
      CHECK_THAT(ev.dc_dx[e], WithinAbs(fd, 2e-6 * scale));
    }
  }
}

TEST_CASE("simp 3D: the direct and multigrid-CG backends give the same displacements",
          "[topopt][simp3d][solver]") {
  const Problem p = cantilever_problem(16, 8, 8);
  const ElementDofs edof = element_dofs(p.grid);
  const Eigen::MatrixXd KE = unit_element_stiffness(p.grid, 0.3, 1.0);
  const std::vector<char> fixed = fixed_dofs(p);
  const Eigen::MatrixXd F = load_matrix(p);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd E(p.grid.element_count());
  for (Eigen::Index e = 0; e < E.size(); ++e) E[e] = 1e-9 + std::pow(u(rng), 3.0);
  LinearSolverOptions direct;
  direct.kind = SolverKind::direct;
  Eigen::MatrixXd Ud, Um;
  make_linear_solver(p.grid, edof, KE, fixed, direct)->solve(E, F, Ud);
  LinearSolverOptions mg;
  mg.kind = SolverKind::mgcg;
  mg.rtol = 1e-10;
  std::unique_ptr<LinearSolver> s;
  try {
    s = make_linear_solver(p.grid, edof, KE, fixed, mg);
  } catch (const blue::InputError& e) {
    WARN("mgcg backend not built: " << e.what());
    return;
  }
  CHECK(std::string(s->name()) == "mgcg");
  Um = Eigen::MatrixXd::Zero(F.rows(), F.cols());
  const LinearSolveStats st = s->solve(E, F, Um);
  CHECK(st.converged);
  CHECK(st.iterations > 0);
  CHECK((Um - Ud).norm() <= 1e-7 * Ud.norm());
}
