#include "python/convert.hpp"

#include <pybind11/numpy.h>

#include <cstring>

#include "core/input_error.hpp"

namespace blue::python {

py::object to_python(const nlohmann::json& j) {
  switch (j.type()) {
    case nlohmann::json::value_t::null: return py::none();
    case nlohmann::json::value_t::boolean: return py::bool_(j.get<bool>());
    case nlohmann::json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case nlohmann::json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case nlohmann::json::value_t::number_float: return py::float_(j.get<double>());
    case nlohmann::json::value_t::string: return py::str(j.get_ref<const std::string&>());
    case nlohmann::json::value_t::array: {
      py::list out;
      for (const nlohmann::json& e : j) out.append(to_python(e));
      return std::move(out);
    }
    case nlohmann::json::value_t::object: {
      py::dict out;
      for (auto it = j.begin(); it != j.end(); ++it) out[py::str(it.key())] = to_python(it.value());
      return std::move(out);
    }
    case nlohmann::json::value_t::binary:
    case nlohmann::json::value_t::discarded: break;
  }
  throw ComputationError("python: a JSON value of an unexpected type (binary or discarded)");
}

py::object to_numpy(const Eigen::MatrixXd& m) {
  py::array_t<double> a({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto w = a.mutable_unchecked<2>();
  for (Eigen::Index r = 0; r < m.rows(); ++r)
    for (Eigen::Index c = 0; c < m.cols(); ++c) w(r, c) = m(r, c);
  return std::move(a);
}

py::object to_numpy(const Eigen::VectorXd& v) {
  py::array_t<double> a(static_cast<py::ssize_t>(v.size()));
  if (v.size() > 0) std::memcpy(a.mutable_data(), v.data(), sizeof(double) * static_cast<std::size_t>(v.size()));
  return std::move(a);
}

py::object to_numpy(const std::vector<double>& v, const std::vector<py::ssize_t>& shape) {
  py::ssize_t n = 1;
  for (py::ssize_t s : shape) n *= s;
  if (n != static_cast<py::ssize_t>(v.size()))
    throw ComputationError("python: array of " + std::to_string(v.size()) + " values does not fill shape of " +
                           std::to_string(n));
  py::array_t<double> a(shape);
  if (n > 0) std::memcpy(a.mutable_data(), v.data(), sizeof(double) * v.size());
  return std::move(a);
}

std::optional<double> quantity_argument(const py::handle& value, const std::string& name,
                                        const units::Dimension& expected) {
  if (value.is_none()) return std::nullopt;
  if (py::isinstance<py::bool_>(value))
    throw InputError(name + " = " + py::str(value).cast<std::string>() + ": expected a number (SI) or a str with units");
  if (py::isinstance<py::str>(value)) {
    const std::string text = value.cast<std::string>();
    try {
      return units::parse_as(text, expected);
    } catch (const InputError& e) {
      throw InputError(name + " = " + text + ": " + e.what());
    }
  }
  if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) {
    const double v = value.cast<double>();
    require_finite(v, name, expected.to_string());
    return v;
  }
  throw InputError(name + " = " + py::repr(value).cast<std::string>() +
                   ": expected a number in SI (" + expected.to_string() + ") or a str with units");
}

std::optional<std::string> text_argument(const py::handle& value, const std::string& name) {
  if (value.is_none()) return std::nullopt;
  if (!py::isinstance<py::str>(value))
    throw InputError(name + " = " + py::repr(value).cast<std::string>() + ": expected a str");
  return value.cast<std::string>();
}

}  // namespace blue::python
