// Symmetry planes (topopt/symmetry.hpp): the half problem against the full one. The references
// are independent runs of the same optimizer on the FULL domain (no symmetry), and top88's half
// MBB beam (Andreassen et al. 2011, sec. 2), which is the symmetric half of a full MBB beam.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <random>
#include <vector>

#include <nlohmann/json.hpp>

#include "analysis/design/design.hpp"
#include "tests/topopt/shin_design_text.hpp"
#include "core/input_error.hpp"
#include "tools/cli/cli.hpp"
#include "topopt/filter/density_filter.hpp"
#include "topopt/problems/cantilever.hpp"
#include "topopt/problems/mbb.hpp"
#include "analysis/shin/shin_problem.hpp"
#include "topopt/simp.hpp"
#include "topopt/symmetry.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace blue::topopt;
namespace fs = std::filesystem;

namespace {

int run_cli(std::vector<std::string> args) {
  args.insert(args.begin(), "blue");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  return blue::cli::run(static_cast<int>(argv.size()), argv.data());
}

// The full MBB beam (simply supported, centre load) whose right half is top88's half MBB
// mirrored: nelx x nely unit elements, 2 N down at the top centre node, bottom corners held in
// y, the top centre node held in x (removes the rigid x translation; it lies on the plane).
Problem full_mbb(int nelx, int nely) {
  Problem p = mbb_problem(nelx, nely);
  p.name = "full mbb";
  Support left, right, centre;
  left.nodes = NodeSelection::nearest(Eigen::Vector3d(0, 0, 0), "bottom-left roller");
  left.fix_x = left.fix_z = false;
  right.nodes = NodeSelection::nearest(Eigen::Vector3d(nelx, 0, 0), "bottom-right roller");
  right.fix_x = right.fix_z = false;
  centre.nodes = NodeSelection::nearest(Eigen::Vector3d(nelx / 2.0, nely, 0), "top centre");
  centre.fix_y = centre.fix_z = false;
  p.supports = {left, right, centre};
  Load f;
  f.nodes = NodeSelection::nearest(Eigen::Vector3d(nelx / 2.0, nely, 0), "centre load");
  f.force = Eigen::Vector3d(0, -2, 0);
  p.load_cases = {LoadCase{"centre load", 1.0, {f}}};
  return p;
}

SimpOptions top3d_options(int iterations) {
  SimpOptions o = top3d_simp_options(iterations);
  o.solver.kind = SolverKind::direct;
  return o;
}

nlohmann::json read_json(const fs::path& f) {
  std::ifstream in(f);
  nlohmann::json j;
  in >> j;
  return j;
}

}  // namespace

TEST_CASE("topopt symmetry: the half grid's loads and supports are the full ones with a roller and halved plane forces",
          "[topopt][symmetry]") {
  const Problem full = cantilever_problem(24, 8, 4);
  const Problem half = halve_by_symmetry(full, {2});
  CHECK(half.grid.nelz == 2);
  CHECK(half.grid.mirror[2]);
  CHECK(half.grid.unfolded().nelz == 4);
  const Eigen::MatrixXd Ff = load_matrix(full), Fh = load_matrix(half);
  CHECK_THAT(Fh.sum(), WithinRel(Ff.sum() / 2, 1e-12));  // top3d: -1 N on 5 nodes; the half: 2 + 0.5
  const Grid& g = half.grid;
  CHECK_THAT(Fh(3 * g.node(24, 0, 0) + 1, 0), WithinRel(-1.0, 1e-12));
  CHECK_THAT(Fh(3 * g.node(24, 0, 2) + 1, 0), WithinRel(-0.5, 1e-12));  // on the plane z = 2
  const std::vector<char> fx = fixed_dofs(half);
  CHECK(fx[static_cast<std::size_t>(3 * g.node(10, 4, 2) + 2)] == 1);   // roller: uz = 0 on the plane
  CHECK(fx[static_cast<std::size_t>(3 * g.node(10, 4, 2) + 0)] == 0);
  CHECK(fx[static_cast<std::size_t>(3 * g.node(10, 4, 1) + 2)] == 0);
  CHECK(fx[static_cast<std::size_t>(3 * g.node(0, 4, 1) + 0)] == 1);    // clamp kept
  CHECK(symmetry_factor(g) == 2.0);
}

TEST_CASE("topopt symmetry: the mirrored filter of the half equals the full grid's filter on a symmetric field",
          "[topopt][symmetry]") {
  Grid full{10, 6, 4, 1.0};
  Grid half = full;
  half.nelx = 5;
  half.nely = 3;
  half.mirror = {{true, true, false}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd xh(half.element_count());
  for (Eigen::Index e = 0; e < xh.size(); ++e) xh[e] = u(rng);
  const Eigen::VectorXd xf = unfold_elements(half, xh);
  for (double rmin : {1.5, 2.6}) {
    NeighbourhoodFilter ff(full, rmin), fh(half, rmin);
    Eigen::VectorXd yf, yh;
    ff.apply(xf, yf);
    fh.apply(xh, yh);
    CHECK((unfold_elements(half, yh) - yf).cwiseAbs().maxCoeff() < 1e-12);
    ff.apply_transpose(xf, yf);
    fh.apply_transpose(xh, yh);
    CHECK((unfold_elements(half, yh) - yf).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("topopt symmetry: the 3D cantilever 24x8x4 with a z plane gives the full compliance at a uniform density",
          "[topopt][symmetry][simp3d]") {
  const Problem full = cantilever_problem(24, 8, 4);
  const Problem half = halve_by_symmetry(full, {2});
  const SimpOptions o = top3d_options(1);
  const ComplianceEvaluation ef = evaluate_compliance(full, o, Eigen::VectorXd::Constant(full.grid.element_count(), 0.3));
  const ComplianceEvaluation eh = evaluate_compliance(half, o, Eigen::VectorXd::Constant(half.grid.element_count(), 0.3));
  CHECK_THAT(2 * eh.compliance, WithinRel(ef.compliance, 1e-6));
  // The half's sensitivities are the full ones on the kept half (c_half = c_full / 2 with each
  // half variable standing for an element and its mirror image).
  const Eigen::VectorXd df = unfold_elements(half.grid, eh.dc_dx);
  CHECK((df - ef.dc_dx).cwiseAbs().maxCoeff() <= 1e-6 * ef.dc_dx.cwiseAbs().maxCoeff());
}

TEST_CASE("topopt symmetry: the optimized 3D cantilever 24x8x4 with a z plane matches the full run",
          "[topopt][symmetry][simp3d]") {
  const Problem full = cantilever_problem(24, 8, 4);
  const SimpOptions o = top3d_options(30);
  const SimpResult rf = run_simp(full, o);
  const SimpResult rh = unfold_result(run_simp(halve_by_symmetry(full, {2}), o));
  REQUIRE(rh.grid.nelz == 4);
  REQUIRE(rh.xPhys.size() == rf.xPhys.size());
  CHECK(rh.iterations == rf.iterations);
  CHECK_THAT(rh.compliance, WithinRel(rf.compliance, 0.01));
  CHECK_THAT(rh.compliance, WithinRel(rf.compliance, 1e-6));  // exact in theory: round-off only
  CHECK_THAT(rh.solid_volume, WithinRel(rf.solid_volume, 1e-9));
  CHECK_THAT(rh.volume_fraction, WithinAbs(rf.volume_fraction, 1e-9));
  CHECK((rh.xPhys - rf.xPhys).cwiseAbs().maxCoeff() < 1e-4);
  CHECK_THAT(rh.history.front().compliance, WithinRel(rf.history.front().compliance, 1e-6));
}

TEST_CASE("topopt symmetry: a full MBB beam with an x plane is twice top88's half MBB and matches its own full run",
          "[topopt][symmetry][simp]") {
  // At a uniform density the filter plays no part: the x half of the full beam (2 N at the top
  // centre) is top88's half MBB (1 N) mirrored, so c_full = 2 c_half(top88).
  const Problem full = full_mbb(60, 20);
  const Problem half = halve_by_symmetry(full, {0});
  SimpOptions o;  // top88's defaults: volfrac 0.5, penal 3, rmin 1.5, sensitivity filter
  const ComplianceEvaluation e88 = evaluate_compliance(mbb_problem(30, 20), o, Eigen::VectorXd::Constant(600, 0.5));
  const ComplianceEvaluation ef = evaluate_compliance(full, o, Eigen::VectorXd::Constant(1200, 0.5));
  const ComplianceEvaluation eh = evaluate_compliance(half, o, Eigen::VectorXd::Constant(600, 0.5));
  CHECK_THAT(ef.compliance, WithinRel(2 * e88.compliance, 1e-9));
  CHECK_THAT(2 * eh.compliance, WithinRel(ef.compliance, 1e-9));
  // Optimized (top88's sensitivity filter, 40 iterations): full run vs symmetric half.
  o.max_iterations = 40;
  const SimpResult rf = run_simp(full, o);
  const SimpResult rh = unfold_result(run_simp(half, o));
  CHECK_THAT(rh.compliance, WithinRel(rf.compliance, 0.01));
  CHECK((rh.xPhys - rf.xPhys).cwiseAbs().maxCoeff() < 1e-4);
  CHECK(rh.grid.nelx == 60);
}

TEST_CASE("topopt symmetry: a problem that is not mirror-symmetric about the plane is refused naming what breaks it",
          "[topopt][symmetry][input]") {
  // top88's half MBB: the x-held symmetry line at x = 0 has no mirror at x = nelx.
  CHECK_THROWS_WITH(halve_by_symmetry(mbb_problem(30, 10), {0}),
                    Contains("'symmetry line'") && Contains("not mirror-symmetric") && Contains("--symmetry x"));
  // 2D cantilever about y: the tip load sits at the bottom-right node only.
  CHECK_THROWS_WITH(halve_by_symmetry(cantilever_problem(30, 10), {1}),
                    Contains("'bottom-right node'") && Contains("--symmetry y"));
  // 3D cantilever about x: clamped at x = 0 only.
  CHECK_THROWS_WITH(halve_by_symmetry(cantilever_problem(24, 8, 4), {0}), Contains("'clamped end'"));
  // A passive block in one z half.
  Problem p = cantilever_problem(24, 8, 4);
  PassiveShape b;
  b.kind = PassiveShape::Kind::box;
  b.solid = false;
  b.box_min = Eigen::Vector3d(4, 2, 0);
  b.box_max = Eigen::Vector3d(8, 6, 1.5);
  b.name = "pocket";
  p.passive = {b};
  CHECK_THROWS_WITH(halve_by_symmetry(p, {2}), Contains("'pocket'") && Contains("passive void"));
  // A load with a z component on the z plane is antisymmetric.
  Problem q = cantilever_problem(24, 8, 4);
  q.load_cases[0].loads[0].force = Eigen::Vector3d(0, -5, 1);
  CHECK_THROWS_WITH(halve_by_symmetry(q, {2}), Contains("'loaded edge'"));
  CHECK(run_cli({"topopt", "2d", "--problem", "mbb", "--symmetry", "x", "--quiet"}) == 2);
  CHECK(run_cli({"topopt", "3d", "--problem", "cantilever", "--nelx", "12", "--nely", "4", "--nelz", "2",
                 "--symmetry", "y", "--quiet"}) == 2);
}

TEST_CASE("topopt symmetry: an odd element count or an unknown axis is refused naming --symmetry and the value",
          "[topopt][symmetry][input]") {
  CHECK_THROWS_AS(halve_by_symmetry(cantilever_problem(24, 8, 5), {2}), blue::InputError);
  CHECK_THROWS_WITH(halve_by_symmetry(cantilever_problem(24, 8, 5), {2}),
                    Contains("--symmetry z") && Contains("nelz = 5") && Contains("odd"));
  CHECK_THROWS_WITH(parse_symmetry_axes({"w"}, true), Contains("--symmetry = w"));
  CHECK_THROWS_WITH(parse_symmetry_axes({"z"}, false), Contains("2D"));
  CHECK(parse_symmetry_axes({"z,x", "x"}, true) == std::vector<int>{0, 2});
  CHECK(run_cli({"topopt", "3d", "--problem", "cantilever", "--nelx", "12", "--nely", "4", "--nelz", "3",
                 "--symmetry", "z", "--quiet"}) == 2);
  CHECK(run_cli({"topopt", "2d", "--problem", "cantilever", "--symmetry", "z", "--quiet"}) == 2);
}

TEST_CASE("topopt symmetry: the shin with x and z planes (a quarter) gives the full compliance at the initial design",
          "[topopt][symmetry][shin]") {
  const blue::design::Design d = blue::test::paper_single_load_design();
  REQUIRE(d.shin.has_value());
  const Problem full = shin_problem(*d.shin, true, 16);  // 2.5 mm cubes: 16 x 64 x 4
  REQUIRE(full.grid.nelz == 4);
  const Problem quarter = halve_by_symmetry(full, {0, 2});
  CHECK(quarter.grid.element_count() * 4 == full.grid.element_count());
  SimpOptions o = top3d_options(1);
  o.rmin = shin_rmin_elements(*d.shin, full);
  const ComplianceEvaluation ef = evaluate_compliance(full, o, Eigen::VectorXd::Constant(full.grid.element_count(), 0.3));
  const ComplianceEvaluation eq =
      evaluate_compliance(quarter, o, Eigen::VectorXd::Constant(quarter.grid.element_count(), 0.3));
  CHECK_THAT(4 * eq.compliance, WithinRel(ef.compliance, 1e-6));
  CHECK((unfold_elements(quarter.grid, eq.xPhys) - ef.xPhys).cwiseAbs().maxCoeff() < 1e-12);
}

TEST_CASE("topopt symmetry: the 3D shin with --symmetry z writes a closed STL of the full part matching its solid volume",
          "[topopt][symmetry][shin][stl]") {
  const fs::path dir = fs::temp_directory_path() / "blue_topopt_symmetry_shin";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path design = dir / "single-load.yaml";  // the paper's axial case (symmetric about z)
  std::ofstream(design) << blue::test::paper_single_load_design_text();
  // The density filter alone (no minimum-member projection), as the STL volume tolerance assumes.
  REQUIRE(run_cli({"topopt", "3d", "--problem", "shin", design.string(), "--nelx", "16", "--symmetry", "z",
                   "--solver", "direct", "--max-iter", "12", "--min-member", "0", "--stl", (dir / "shin.stl").string(),
                   "--out", dir.string(), "--quiet"}) == 0);
  const nlohmann::json j = read_json(dir / "result.json");
  CHECK(j["symmetry"] == nlohmann::json::array({"z"}));
  CHECK(j["elements"] == 16 * 64 * 4);
  CHECK(j["solved_elements"] == 16 * 64 * 2);
  CHECK(j["nelz"] == 4);
  CHECK(j["stl_closed"] == true);
  const double v_stl = j["stl_volume_mm3"], v_solid = j["solid_volume_mm3"];
  CHECK_THAT(v_stl, WithinRel(v_solid, 0.05));  // issue 4: "within a few percent"
  CHECK_THAT(j["volume_fraction"].get<double>(), WithinAbs(0.3, 0.01));  // the design's shin volume_fraction
  CHECK(fs::file_size(dir / "shin.stl") > 84);
  // The density CSV is the full part's: one line per element of the full grid (+ header).
  std::ifstream csv(dir / "density.csv");
  int lines = 0;
  for (std::string s; std::getline(csv, s);) ++lines;
  CHECK(lines == 16 * 64 * 4 + 1);
  fs::remove_all(dir);
}
