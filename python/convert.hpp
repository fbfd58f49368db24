#pragma once
/// Conversions shared by the bindings of `import blue`: JSON documents to Python objects,
/// Eigen matrices to numpy arrays (numpy is imported by the first array made, never at
/// `import blue`), and Python arguments with or without units to SI.
#include <pybind11/pybind11.h>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "core/units.hpp"

namespace blue::python {

namespace py = pybind11;

/// A JSON value as the Python object `json.loads` would give: dict, list, str, int, float,
/// bool, None (object keys keep their order).
py::object to_python(const nlohmann::json& j);

/// A copy of `m` as a float64 numpy array of shape (rows, cols). Imports numpy.
py::object to_numpy(const Eigen::MatrixXd& m);
/// A copy of `v` as a float64 numpy array of shape (size,). Imports numpy.
py::object to_numpy(const Eigen::VectorXd& v);
/// A copy of `v` as a float64 numpy array of the given shape (C order; the product of the
/// shape must be v.size()). Imports numpy.
py::object to_numpy(const std::vector<double>& v, const std::vector<py::ssize_t>& shape);

/// A Python argument that is a quantity: a number is taken as SI; a str is parsed with its
/// unit as the design file writes it ("1.24 g/cm^3", "90 %") and must have the dimension
/// `expected`. None gives nullopt. Throws InputError "`name` = value: rule" otherwise.
std::optional<double> quantity_argument(const py::handle& value, const std::string& name,
                                        const units::Dimension& expected);

/// A str argument or nullopt for None; InputError naming `name` for another type.
std::optional<std::string> text_argument(const py::handle& value, const std::string& name);

}  // namespace blue::python
