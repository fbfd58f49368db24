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

TEST_CASE("simp 3D: top3d(30,10,2,0.5,3,1.2) matches top3d.m iteration by iteration (119 iterations, c = 964.0773)",
          "[topopt][simp3d][paper]") {
  // Reference: top3d.m (Liu & Tovar 2014, the listing as in simp3d's first test, headless) run
  // as top3d(30,10,2,0.5,3,1.2) in GNU Octave 7.3.0 on this machine with the listing's
  // per-iteration line fprintf(' It.:%5i Obj.:%11.4f ...'): 119 iterations, the last
  // "Obj.: 964.0773". Every iteration's compliance must round to the printed one within one
  // unit of its last digit (1e-4: the printing's 0.5e-4 plus the CG tolerance; iteration 59,
  // printed 975.2458, is 975.24575 to 7 digits). The multigrid solver is the automatic choice
  // with its defaults for a grid this small (recycled solutions, reused coarse operators:
  // issue 28).
  static const double kTop3dObj[119] = {
      4327.7169, 2516.8355, 1795.5848, 1497.0728, 1402.0860, 1335.3847, 1295.9900, 1262.8130,
      1243.1220, 1224.5467, 1208.6790, 1194.9483, 1180.9756, 1168.5255, 1155.1469, 1141.1421,
      1126.2909, 1113.8250, 1103.5231, 1092.8712, 1081.7225, 1069.5768, 1057.6082, 1047.4019,
      1038.3782, 1030.8033, 1024.1970, 1019.2350, 1016.0101, 1013.5383, 1011.8813, 1010.3744,
      1009.1845, 1007.9692, 1006.2578, 1003.7060, 1000.5383, 997.7090, 995.8258, 994.5639,
      993.5621, 992.7516, 991.7204, 990.6175, 989.1373, 987.4131, 985.9007, 985.0462,
      984.4523, 983.7691, 982.9489, 982.1196, 980.9349, 979.5038, 977.9175, 976.6513,
      975.8376, 975.5394, 975.2458, 974.8810, 974.5915, 974.2711, 973.9581, 973.6756,
      973.3698, 973.1866, 973.0586, 972.9521, 972.8460, 972.8043, 972.7030, 972.6196,
      972.5728, 972.4248, 972.2366, 971.9550, 971.7324, 971.4726, 971.2690, 971.0669,
      970.9535, 970.8833, 970.7535, 970.6763, 970.4873, 970.3560, 970.2052, 970.0094,
      969.8579, 969.6130, 969.3936, 969.0854, 968.8756, 968.6426, 968.4160, 968.2187,
      968.0489, 967.8085, 967.5216, 967.2733, 966.9997, 966.6637, 966.3553, 966.0361,
      965.7124, 965.4023, 965.1200, 964.8746, 964.6760, 964.5382, 964.3951, 964.2963,
      964.2602, 964.2096, 964.1780, 964.1037, 964.0921, 964.1115, 964.0773,
  };
  const Problem p = cantilever_problem(30, 10, 2);
  SimpOptions o = top3d_simp_options(200);
  o.volfrac = 0.5;
  o.penal = 3;
  o.rmin = 1.2;
  const SimpResult r = run_simp(p, o);
  INFO("solver " << r.solver);
  REQUIRE(r.iterations == 119);
  REQUIRE(r.history.size() == 119);
  for (int k = 0; k < 119; ++k) {
    CAPTURE(k + 1);
    CHECK_THAT(r.history[static_cast<std::size_t>(k)].compliance, WithinAbs(kTop3dObj[k], 1e-4));
  }
  CHECK_THAT(r.volume_fraction, WithinAbs(0.499989, 1e-6));
}
