#pragma once
/// The parts of `import blue`, each adding its classes and functions to the module
/// (python/module.cpp calls them in this order).
#include <pybind11/pybind11.h>

#include <memory>

#include "analysis/design/design.hpp"

namespace blue::python {

namespace py = pybind11;

/// blue.Design, blue.load_design (python/bind_design.cpp).
void bind_design(py::module_& m);
/// blue.mass (python/bind_mass.cpp).
void bind_mass(py::module_& m);
/// blue.TopoptResult, blue.topopt (python/bind_topopt.cpp).
void bind_topopt(py::module_& m);
/// blue.Run, blue.check (python/bind_check.cpp).
void bind_check(py::module_& m);

/// The Design a `design=` argument names: None (the embedded BLUE design), a path (str or
/// os.PathLike, loaded with no overrides) or a blue.Design. Throws InputError otherwise.
std::shared_ptr<const design::Design> design_argument(const py::handle& design);

}  // namespace blue::python
