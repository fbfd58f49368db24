// blue.topopt: SIMP minimum-compliance topology optimization (topopt/simp.hpp) of the
// benchmarks (topopt/problems: top88's half MBB beam, the cantilevers) or of a design's shin
// (analysis/shin/shin_problem.hpp), with `blue topopt`'s defaults.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>

#include "analysis/shin/shin_problem.hpp"
#include "core/input_error.hpp"
#include "python/bindings.hpp"
#include "python/convert.hpp"
#include "topopt/filter/min_member.hpp"
#include "topopt/filter/projection.hpp"
#include "topopt/problems/cantilever.hpp"
#include "topopt/problems/mbb.hpp"
#include "topopt/simp.hpp"

namespace blue::python {
namespace {

using topopt::SimpResult;

// The density field as an array indexed [j, i] (2D) or [k, j, i] (3D): i along x, j along y
// from the bottom, k along z (plt.imshow(d, origin="lower") shows it as the part lies).
py::object density_array(const SimpResult& r, const Eigen::VectorXd& x) {
  std::vector<py::ssize_t> shape;
  if (r.grid.is3d()) shape.push_back(r.grid.nelz);
  shape.push_back(r.grid.nely);
  shape.push_back(r.grid.nelx);
  return to_numpy(topopt::densities_xyz(r.grid, x), shape);
}

py::dict history_dict(const SimpResult& r) {
  const auto n = static_cast<Eigen::Index>(r.history.size());
  Eigen::VectorXd it(n), c(n), v(n), ch(n), beta(n), s(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const topopt::IterationRecord& h = r.history[static_cast<std::size_t>(i)];
    it[i] = h.iteration;
    c[i] = h.compliance;
    v[i] = h.volume_fraction;
    ch[i] = h.change;
    beta[i] = h.beta;
    s[i] = h.seconds;
  }
  py::dict d;
  d["iteration"] = to_numpy(it);
  d["compliance"] = to_numpy(c);
  d["volume_fraction"] = to_numpy(v);
  d["change"] = to_numpy(ch);
  d["beta"] = to_numpy(beta);
  d["seconds"] = to_numpy(s);
  return d;
}

topopt::SolverKind parse_solver(const std::string& s) {
  if (s == "auto") return topopt::SolverKind::automatic;
  if (s == "direct") return topopt::SolverKind::direct;
  if (s == "mgcg") return topopt::SolverKind::mgcg;
  throw InputError("solver = " + s + ": must be one of auto, direct, mgcg");
}

// An int argument, or `fallback` for None.
int int_argument(const py::handle& v, const char* name, int fallback) {
  if (v.is_none()) return fallback;
  if (!py::isinstance<py::int_>(v) || py::isinstance<py::bool_>(v))
    throw InputError(std::string(name) + " = " + py::repr(v).cast<std::string>() + ": expected an int");
  return v.cast<int>();
}

// rmin: a number of elements (top88) or a str length ("3 mm").
std::optional<double> rmin_argument(const py::handle& v, double h) {
  if (v.is_none()) return std::nullopt;
  if (py::isinstance<py::str>(v)) return *quantity_argument(v, "rmin", units::dim::length) / h;
  return *quantity_argument(v, "rmin", units::dim::none);
}

SimpResult run_topopt(const py::object& problem_arg, const py::object& nelx_arg, const py::object& nely_arg,
                      const py::object& nelz_arg, int dim, const py::object& design_arg, const py::object& volfrac,
                      const py::object& penal, const py::object& rmin, const py::object& filter,
                      const std::string& optimizer, const py::object& max_iterations_arg, double tolx, double move, double beta_max,
                      const py::object& min_member, const py::object& build_direction, const std::string& solver,
                      const py::object& progress) {
  if (dim != 2 && dim != 3) throw InputError("dim = " + std::to_string(dim) + ": must be 2 or 3");
  const bool three_d = dim == 3;
  // `blue topopt 2d` follows top88.m (mbb, volfrac 0.5, sensitivity filter, 1000 iterations);
  // `blue topopt 3d` top3d.m (cantilever, volfrac 0.3, density filter, 200 iterations).
  const std::string problem = text_argument(problem_arg, "problem").value_or(three_d ? "cantilever" : "mbb");
  const int max_iterations = int_argument(max_iterations_arg, "max_iterations", three_d ? 200 : 1000);
  // 1) The problem.
  std::optional<analysis::ShinSpec> shin;
  topopt::Problem p;
  if (problem == "mbb") {
    if (three_d) throw InputError("problem = mbb: is 2D (top88's half beam); dim=3 has cantilever and shin");
    p = topopt::mbb_problem(int_argument(nelx_arg, "nelx", 60), int_argument(nely_arg, "nely", 20));
  } else if (problem == "cantilever") {
    const int nelz = three_d ? int_argument(nelz_arg, "nelz", 4) : 0;
    if (three_d) require(nelz >= 1, "nelz", nelz, "", "must be >= 1");
    else if (!nelz_arg.is_none()) throw InputError("nelz: only for dim=3");
    p = topopt::cantilever_problem(int_argument(nelx_arg, "nelx", 60), int_argument(nely_arg, "nely", 20), nelz);
  } else if (problem == "shin") {
    const std::shared_ptr<const design::Design> d = design_argument(design_arg);
    if (!d->shin) throw InputError(d->source_file + ": has no `shin:` section; problem='shin' needs one");
    shin = d->shin;
    if (!nely_arg.is_none() || !nelz_arg.is_none())
      throw InputError("problem = shin: the shin's length and thickness give nely and nelz; give nelx only");
    const int nelx = int_argument(nelx_arg, "nelx", 0);
    if (!nelx_arg.is_none()) require(nelx >= 2, "nelx", nelx, "", "must be >= 2");
    p = analysis::shin_problem(*shin, three_d, nelx);
  } else {
    throw InputError("problem = " + problem + ": must be one of mbb, cantilever, shin");
  }
  // 2) The options: top88's defaults, the shin's from its design section, the arguments given.
  topopt::SimpOptions o;
  o.volfrac = quantity_argument(volfrac, "volfrac", units::dim::none).value_or(shin ? shin->volume_fraction : (three_d ? 0.3 : 0.5));
  o.penal = quantity_argument(penal, "penal", units::dim::none).value_or(shin ? shin->penal : 3.0);
  o.rmin = rmin_argument(rmin, p.grid.h).value_or(shin ? analysis::shin_rmin_elements(*shin, p) : 1.5);
  const std::optional<std::string> ft = text_argument(filter, "filter");
  o.filter = ft ? topopt::parse_filter(*ft)
                : (shin || three_d ? topopt::FilterKind::density : topopt::FilterKind::sensitivity);
  o.optimizer = topopt::parse_optimizer(optimizer);
  o.max_iterations = max_iterations;
  o.tolx = tolx;
  o.move = move;
  o.beta_max = beta_max;
  o.solver.kind = parse_solver(solver);
  std::vector<std::string> notes;
  const double mm = quantity_argument(min_member, "min_member", units::dim::length).value_or(shin ? shin->min_member : 0.0);
  if (const std::string n = topopt::apply_min_member(o, p.grid, mm); !n.empty()) notes.push_back(n);
  std::string bd = text_argument(build_direction, "build_direction").value_or(shin ? shin->build_direction : "");
  if (bd == "none") bd.clear();
  if (!bd.empty()) {
    int axis = 0;
    bool positive = true;
    topopt::parse_build_direction(bd, p.grid, axis, positive);
    if (o.filter != topopt::FilterKind::density && o.filter != topopt::FilterKind::heaviside)
      o.filter = topopt::FilterKind::density;
    o.build_direction = bd;
  }
  // 3) The optimization, without the GIL (a progress callable takes it back per iteration).
  topopt::IterationCallback on_iteration;
  if (!progress.is_none())
    on_iteration = [&progress](const topopt::IterationRecord& it) {
      py::gil_scoped_acquire acquire;
      py::dict d;
      d["iteration"] = it.iteration;
      d["compliance"] = it.compliance;
      d["volume_fraction"] = it.volume_fraction;
      d["change"] = it.change;
      progress(d);
    };
  SimpResult r;
  {
    py::gil_scoped_release release;
    r = topopt::run_simp(p, o, on_iteration);
  }
  for (std::string& n : notes) r.notes.push_back(std::move(n));
  return r;
}

}  // namespace

void bind_topopt(py::module_& m) {
  py::class_<SimpResult, std::shared_ptr<SimpResult>>(m, "TopoptResult",
                                                      "The result of blue.topopt (topopt::SimpResult).")
      .def_readonly("problem", &SimpResult::problem)
      .def_readonly("compliance", &SimpResult::compliance, "compliance of the last analysed design [J] (top88's last Obj.)")
      .def_readonly("iterations", &SimpResult::iterations, "FE solves")
      .def_readonly("converged", &SimpResult::converged, "stopped by tolx (not by max_iterations)")
      .def_readonly("volume_fraction", &SimpResult::volume_fraction, "mean density [-]")
      .def_readonly("solid_volume_m3", &SimpResult::solid_volume, "sum of densities x element volume [m^3]")
      .def_readonly("stop_reason", &SimpResult::stop_reason)
      .def_readonly("solver", &SimpResult::solver, "'direct' or 'mgcg'")
      .def_readonly("seconds", &SimpResult::seconds, "wall time [s]")
      .def_readonly("notes", &SimpResult::notes)
      .def_property_readonly(
          "shape", [](const SimpResult& r) {
            return r.grid.is3d() ? py::make_tuple(r.grid.nelz, r.grid.nely, r.grid.nelx)
                                 : py::make_tuple(r.grid.nely, r.grid.nelx);
          },
          "shape of `density`: (nely, nelx) or (nelz, nely, nelx)")
      .def_property_readonly("element_size_m", [](const SimpResult& r) { return r.grid.h; }, "element edge h [m]")
      .def_property_readonly("density", [](const SimpResult& r) { return density_array(r, r.xPhys); },
                             "final physical densities, numpy array [j, i] (2D) or [k, j, i] (3D): i along x,\n"
                             "j along y from the bottom, k along z (plt.imshow(d, origin='lower'))")
      .def_property_readonly("history", &history_dict,
                             "per iteration, numpy arrays: iteration, compliance [J], volume_fraction, change, "
                             "beta (NaN without projection), seconds")
      .def("to_json", [](const SimpResult& r) { return to_python(topopt::to_json(r)); },
           "the result as `blue topopt --json` writes it (topopt::to_json), as a dict")
      .def("__repr__", [](const SimpResult& r) {
        return "<blue.TopoptResult " + r.problem + ": compliance " + std::to_string(r.compliance) + " J after " +
               std::to_string(r.iterations) + " iterations>";
      });

  m.def("topopt", &run_topopt, py::arg("problem") = py::none(), py::kw_only(), py::arg("nelx") = py::none(),
        py::arg("nely") = py::none(), py::arg("nelz") = py::none(), py::arg("dim") = 2, py::arg("design") = py::none(),
        py::arg("volfrac") = py::none(), py::arg("penal") = py::none(), py::arg("rmin") = py::none(),
        py::arg("filter") = py::none(), py::arg("optimizer") = "oc", py::arg("max_iterations") = py::none(),
        py::arg("tolx") = 0.01, py::arg("move") = 0.2, py::arg("beta_max") = 32.0, py::arg("min_member") = py::none(),
        py::arg("build_direction") = py::none(), py::arg("solver") = "auto", py::arg("progress") = py::none(),
        "topopt(problem=None, *, nelx=None, nely=None, nelz=None, dim=2, design=None, volfrac=None,\n"
        "       penal=None, rmin=None, filter=None, optimizer='oc', max_iterations=None, tolx=0.01,\n"
        "       move=0.2, beta_max=32.0, min_member=None, build_direction=None, solver='auto',\n"
        "       progress=None) -> TopoptResult\n\n"
        "SIMP minimum-compliance topology optimization, as `blue topopt 2d|3d`. problem: 'mbb' (top88's\n"
        "half MBB beam, 2D; the 2D default), 'cantilever' (top88's 2D, or top3d's with dim=3: the 3D\n"
        "default) or 'shin' (the design's `shin:` section; design=None is the embedded BLUE design).\n"
        "Defaults are top88's in 2D (nelx 60, nely 20, volfrac 0.5, penal 3, rmin 1.5 elements, the\n"
        "sensitivity filter, 1000 iterations) and top3d's in 3D (nelz 4, volfrac 0.3, the density\n"
        "filter, 200 iterations);\n"
        "the shin takes volfrac, penal, filter radius, min_member and build_direction from its design\n"
        "and the density filter. rmin: elements, or a str length ('3 mm'). filter: 'none',\n"
        "'sensitivity', 'density', 'heaviside'; optimizer: 'oc', 'mma', 'ccsaq'; solver: 'auto',\n"
        "'direct', 'mgcg'. progress: called with a dict per iteration. Raises blue.InputError for a\n"
        "bad argument, blue.ComputationError when the analysis breaks down.");
}

}  // namespace blue::python
