// `import blue`: the design checks of the BLUE biped toolkit from Python (pybind11).
//   blue.load_design(path=None, set=None) -> Design
//   blue.check(design=None, ...) -> Run          every check of `blue check`
//   blue.topopt(problem='mbb', ...) -> TopoptResult
//   blue.mass(path=None, ...) -> dict
// Errors: blue.InputError (a ValueError) for bad input, with the message `blue` prints;
// blue.ComputationError (a RuntimeError) when a solver fails. numpy is imported by the first
// call that returns an array, not by `import blue`.
#include <pybind11/pybind11.h>

#include "core/input_error.hpp"
#include "python/bindings.hpp"

PYBIND11_MODULE(blue, m) {
  namespace py = pybind11;
  m.doc() =
      "Mechanical design checks of a small dynamic biped (the BLUE robot): load a design, run every\n"
      "check (blue.check), optimize a topology (blue.topopt), weigh a mesh (blue.mass). SI units\n"
      "inside; arguments with units may be given as str ('250mm', '1.24 g/cm^3').";
  m.attr("__version__") = BLUE_VERSION;
  py::register_exception<blue::InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<blue::ComputationError>(m, "ComputationError", PyExc_RuntimeError);
  blue::python::bind_design(m);
  blue::python::bind_mass(m);
  blue::python::bind_topopt(m);
  blue::python::bind_check(m);
}
