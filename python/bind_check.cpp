// blue.check and blue.Run: every check of `blue check` on a design, from the check library.
// The Python Run keeps the library's run value and the results.json document made from it;
// arrays (trajectories, the shin's density field) are copied out only when asked for, so that
// verdict, checks, stages and notes need no numpy.
#include <pybind11/stl.h>

#include <cmath>
#include <iostream>
#include <memory>

#include "core/check_result.hpp"
#include "core/input_error.hpp"
#include "core/text.hpp"
#include "python/bindings.hpp"
#include "python/check_entry.hpp"
#include "python/convert.hpp"

namespace blue::python {
namespace {

// A Run as Python sees it: the library's value and its results.json document.
struct PyRun {
  std::shared_ptr<const RunValue> run;
  nlohmann::json document;
};

py::dict sim_dict(const dynamics::SimResult& s) {
  py::dict d;
  d["t"] = to_numpy(s.t);
  d["q"] = to_numpy(s.q);
  d["qd"] = to_numpy(s.qd);
  d["q_ref"] = to_numpy(s.q_ref);
  d["qd_ref"] = to_numpy(s.qd_ref);
  d["tau_demand"] = to_numpy(s.tau_demand);
  d["tau_motor"] = to_numpy(s.tau_motor);
  d["current"] = to_numpy(s.current);
  d["voltage"] = to_numpy(s.voltage);
  d["energy"] = to_numpy(s.energy);
  return d;
}

// {trajectory name: {t, q, qd, q_ref, qd_ref, tau_ref, tau_demand, tau_motor, current, voltage,
// energy}}: the closed-loop run's series, with the inverse-dynamics torque and the speed along
// the reference (what results.json's motors.trajectories sample).
py::dict runs_dict(const std::vector<dynamics::TrajectoryRun>& runs) {
  py::dict out;
  for (const dynamics::TrajectoryRun& r : runs) {
    py::dict d = sim_dict(r.sim);
    d["t"] = to_numpy(r.t);
    d["qd_ref"] = to_numpy(r.qd_ref);
    d["tau_ref"] = to_numpy(r.tau_ref);
    out[py::str(r.name)] = d;
  }
  return out;
}

const dynamics::MotorVerdict& motors_of(const PyRun& r) {
  if (!r.run->motors) throw InputError("this run has no motor verdict: the dynamics stage did not run (see Run.stages)");
  return *r.run->motors;
}

py::object check_by_id(const PyRun& r, const std::string& id) {
  for (const nlohmann::json& c : r.document.at("checks"))
    if (c.at("id") == id) return to_python(c);
  std::vector<std::string> ids;
  for (const nlohmann::json& c : r.document.at("checks")) ids.push_back(c.at("id").get<std::string>());
  const std::string hint = nearest(id, ids);
  throw InputError("check id = " + id + ": not a check of this run" + (hint.empty() ? "" : "; did you mean " + hint + "?"));
}

const char* kind_name(check::ProgressEvent::Kind k) {
  switch (k) {
    case check::ProgressEvent::Kind::stage_started: return "stage_started";
    case check::ProgressEvent::Kind::stage_finished: return "stage_finished";
    case check::ProgressEvent::Kind::iteration: return "iteration";
    case check::ProgressEvent::Kind::message: return "message";
  }
  return "message";
}

// progress=: None/False (none), True (the lines `blue check` prints, on stderr) or a callable
// receiving each event as a dict (called with the GIL held).
check::Progress progress_argument(const py::object& progress) {
  if (progress.is_none() || (py::isinstance<py::bool_>(progress) && !progress.cast<bool>())) return {};
  if (py::isinstance<py::bool_>(progress))
    return [](const check::ProgressEvent& e) { std::cerr << e.text << std::endl; };
  if (!PyCallable_Check(progress.ptr()))
    throw InputError("progress = " + py::repr(progress).cast<std::string>() + ": expected True, False or a callable");
  // The callable is shared by the copies of the Progress the library makes, which may be
  // destroyed without the GIL: the last one takes it to release the callable.
  const std::shared_ptr<py::object> callable(new py::object(progress), [](py::object* o) {
    py::gil_scoped_acquire acquire;
    delete o;
  });
  return [callable](const check::ProgressEvent& e) {
    py::gil_scoped_acquire acquire;
    py::dict d;
    d["kind"] = kind_name(e.kind);
    d["stage"] = e.stage;
    d["index"] = e.index;
    d["count"] = e.count;
    d["seconds"] = e.seconds;
    d["text"] = e.text;
    (*callable)(d);
  };
}

}  // namespace

void bind_check(py::module_& m) {
  py::class_<PyRun>(m, "Run",
                    "Everything one blue.check found: the verdict, every check (as results.json's checks),\n"
                    "the stages, the notes, and the stages' data (time series, density field) as numpy arrays.")
      .def_property_readonly("verdict", [](const PyRun& r) { return r.document.at("verdict").get<std::string>(); },
                             "'pass', 'warn', 'fail' or 'invalid': the worst verdict of all checks")
      .def_property_readonly("passed", [](const PyRun& r) { return !is_failing(r.run->verdict()); },
                             "True when no check fails or is invalid (what makes `blue check` exit 0)")
      .def_property_readonly("counts", [](const PyRun& r) { return to_python(r.document.at("counts")); },
                             "{checks, pass, warn, fail, invalid}")
      .def_property_readonly("failures", [](const PyRun& r) { return to_python(r.document.at("failures")); },
                             "ids of the failing and invalid checks, worst first")
      .def_property_readonly("checks", [](const PyRun& r) { return to_python(r.document.at("checks")); },
                             "every check in stage order, as dicts with results.json's keys (id, title, basis,\n"
                             "equation, inputs, value, unit, limit, sense, margin, verdict, utilisation, ...)")
      .def("check", &check_by_id, py::arg("id"), "the check with this id, as a dict (InputError if none)")
      .def_property_readonly("stages", [](const PyRun& r) { return to_python(r.document.at("stages")); },
                             "the stages in run order: {key, title, status, seconds, detail, checks}")
      .def_property_readonly("notes", [](const PyRun& r) { return to_python(r.document.at("notes")); },
                             "the stages' assumptions and remarks: {stage, text}")
      .def_property_readonly(
          "motions",
          [](const PyRun& r) {
            return to_python(r.document.contains("motions") ? r.document.at("motions") : nlohmann::json::array());
          },
          "the design's motions solved on its own feet, as results.json's motions[]: {name, phases, feasible, "
          "max_residual, peak_tau_Nm, max_foot_moment_Nm, ...}; empty without contacts: and motions:")
      .def_property_readonly(
          "total_mass_kg",
          [](const PyRun& r) -> py::object {
            if (!r.run->mass) return py::none();
            return py::float_(r.run->mass->total_mass);
          },
          "total mass of the robot's bodies [kg] (the mass stage), None when it did not run")
      .def_property_readonly("joints", [](const PyRun& r) { return motors_of(r).joints; },
                             "joint names in q order (the columns of the trajectories' arrays)")
      .def_property_readonly("trajectories", [](const PyRun& r) { return runs_dict(motors_of(r).runs); },
                             "{trajectory: {t (s,), q, qd, q_ref, qd_ref, tau_ref (the inverse-dynamics torque\n"
                             "along the reference), tau_demand, tau_motor, current, voltage (s, n), energy (s,)}}:\n"
                             "SI numpy arrays, columns in the order of Run.joints")
      .def_property_readonly("mirrored_trajectories",
                             [](const PyRun& r) { return runs_dict(motors_of(r).mirrored_runs); },
                             "the same with the other leg in stance (empty for a robot without left/right pairs)")
      .def_property_readonly("zero_input", [](const PyRun& r) { return sim_dict(motors_of(r).zero_input.sim); },
                             "the zero-input (motors open) simulation's series, as in trajectories")
      .def_property_readonly(
          "shin_density",
          [](const PyRun& r) -> py::object {
            if (!r.run->topopt) return py::none();
            const topopt::SimpResult& t = *r.run->topopt;
            std::vector<py::ssize_t> shape;
            if (t.grid.is3d()) shape.push_back(t.grid.nelz);
            shape.push_back(t.grid.nely);
            shape.push_back(t.grid.nelx);
            return to_numpy(topopt::densities_xyz(t.grid, t.xPhys), shape);
          },
          "the optimized shin's density field [j, i] ([k, j, i] in 3D), j from the bottom; None when the\n"
          "topopt stage did not run")
      .def_property_readonly(
          "shin_topopt",
          [](const PyRun& r) -> py::object {
            if (!r.run->topopt) return py::none();
            return py::cast(std::make_shared<topopt::SimpResult>(*r.run->topopt));
          },
          "the shin optimization as a blue.TopoptResult (density, history), None when it did not run")
      .def("to_json", [](const PyRun& r) { return to_python(r.document); },
           "the results.json document (`blue check --json`) as a dict")
      .def("__repr__", [](const PyRun& r) {
        return "<blue.Run " + r.document.at("design").value("name", std::string()) + ": " +
               r.document.at("verdict").get<std::string>() + ", " +
               std::to_string(r.document.at("counts").at("checks").get<int>()) + " checks>";
      });

  m.def(
      "check",
      [](const py::object& design, const std::string& topopt, const py::object& progress, bool assumptions,
         double assumption_step, const std::vector<std::string>& assumptions_under) {
        const std::shared_ptr<const design::Design> d = design_argument(design);
        CheckRequest request;
        if (topopt == "3d") request.options.topopt = check::TopoptMode::three_d;
        else if (topopt != "2d") throw InputError("topopt = " + topopt + ": must be '2d' or '3d'");
        request.progress = progress_argument(progress);
        request.options.quiet = !request.progress;
        require(std::isfinite(assumption_step) && assumption_step > 0 && assumption_step < 1, "assumption_step",
                assumption_step, "", "must be in (0, 1) (a fraction: 0.1 moves each assumed value by 10 %)");
        if (!assumptions_under.empty() && !assumptions) throw InputError("assumptions_under needs assumptions=True");
        request.assumptions = assumptions;
        request.assumption_step = assumption_step;
        request.assumptions_under = assumptions_under;
        PyRun out;
        {
          py::gil_scoped_release release;
          out.run = run_check_entry(*d, request);
          out.document = run_document(*out.run);
        }
        return out;
      },
      py::arg("design") = py::none(), py::kw_only(), py::arg("topopt") = "2d", py::arg("progress") = py::none(),
      py::arg("assumptions") = false, py::arg("assumption_step") = 0.1,
      py::arg("assumptions_under") = std::vector<std::string>{},
      "check(design=None, *, topopt='2d', progress=None, assumptions=False, assumption_step=0.1,\n"
      "      assumptions_under=[]) -> Run\n\n"
      "Every check of `blue check` on a design (the check library, check::run_check): design is None\n"
      "(the embedded BLUE design), a path or a blue.Design (with its set= overrides). topopt: the\n"
      "shin optimization in '2d' or '3d'. progress: True prints the stages' progress lines on\n"
      "stderr as `blue check` does; a callable receives each event as a dict {kind, stage, index,\n"
      "count, seconds, text}. assumptions=True measures which checks each assumed value decides\n"
      "(`blue check --assumptions`, about 150 s on BLUE; assumption_step is the relative step,\n"
      "assumptions_under restricts it to design paths). A failing design is a Run whose verdict is\n"
      "'fail', not an exception; blue.InputError for bad input found by a stage,\n"
      "blue.ComputationError when a solver fails.");
}

}  // namespace blue::python
