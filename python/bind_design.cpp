// blue.load_design and blue.Design: the validated design of analysis/design/design.hpp, with
// `set=` as `blue check --set`.
#include <pybind11/stl.h>

#include "analysis/design/expression.hpp"
#include "analysis/design/overrides.hpp"
#include "core/input_error.hpp"
#include "python/bindings.hpp"

namespace blue::python {
namespace {

// One `set=` entry as the CLI's "KEY=VALUE" text: a str value as written, a number as Python
// prints it (so a dimensionless value needs no quotes), a bool as YAML's true/false.
std::string override_text(const py::handle& key, const py::handle& value) {
  if (!py::isinstance<py::str>(key))
    throw InputError("set: key " + py::repr(key).cast<std::string>() + ": must be a str (a dotted design path)");
  std::string v;
  if (py::isinstance<py::bool_>(value)) v = value.cast<bool>() ? "true" : "false";
  else if (py::isinstance<py::str>(value)) v = value.cast<std::string>();
  else if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) v = py::str(value).cast<std::string>();
  else
    throw InputError("set: " + key.cast<std::string>() + " = " + py::repr(value).cast<std::string>() +
                     ": a value must be a str (with units, \"250mm\"), a number or a bool");
  return key.cast<std::string>() + "=" + v;
}

// `set=`: a mapping {path: value} or an iterable of "KEY=VALUE" strings, in order.
std::vector<design::Override> overrides_argument(const py::handle& set) {
  std::vector<design::Override> out;
  if (set.is_none()) return out;
  if (py::isinstance<py::dict>(set)) {
    for (const auto& [k, v] : set.cast<py::dict>()) out.push_back(design::parse_override(override_text(k, v)));
    return out;
  }
  if (py::isinstance<py::str>(set))
    throw InputError("set = " + set.cast<std::string>() + ": give a dict {path: value} or a list of \"KEY=VALUE\"");
  for (const py::handle& e : set.cast<py::iterable>()) {
    if (!py::isinstance<py::str>(e))
      throw InputError("set: " + py::repr(e).cast<std::string>() + ": a list entry must be a \"KEY=VALUE\" str");
    out.push_back(design::parse_override(e.cast<std::string>()));
  }
  return out;
}

// os.fspath(path) as a str.
std::string path_text(const py::handle& path, const char* name) {
  const py::object p = py::module_::import("os").attr("fspath")(path);
  if (!py::isinstance<py::str>(p))
    throw InputError(std::string(name) + " = " + py::repr(path).cast<std::string>() + ": expected a str path");
  return p.cast<std::string>();
}

std::shared_ptr<design::Design> load(const py::handle& path, const py::handle& set) {
  const std::vector<design::Override> overrides = overrides_argument(set);
  if (path.is_none()) return std::make_shared<design::Design>(design::load_embedded_design(overrides));
  return std::make_shared<design::Design>(design::load_design_file(path_text(path, "path"), overrides));
}

// The scalar text at a dotted path of the design as loaded (overrides applied).
std::string value_at(const design::Design& d, const std::string& path) {
  if (!d.root) throw InputError(path + ": the design has no parsed file");
  const YAML::Node n = design::node_at_path(d.root->yaml(), path);
  if (!n) throw InputError(d.source_file + ": " + path + ": no such value in the design");
  if (!n.IsScalar()) throw InputError(d.source_file + ": " + path + ": is a map or a list, not a value");
  return n.Scalar();
}

}  // namespace

std::shared_ptr<const design::Design> design_argument(const py::handle& design) {
  if (design.is_none()) return std::make_shared<const design::Design>(design::load_embedded_design());
  if (py::isinstance<design::Design>(design)) return design.cast<std::shared_ptr<design::Design>>();
  if (py::isinstance<py::str>(design) || py::hasattr(design, "__fspath__")) return load(design, py::none());
  throw InputError("design = " + py::repr(design).cast<std::string>() +
                   ": expected None (the embedded BLUE design), a path or a blue.Design");
}

void bind_design(py::module_& m) {
  py::class_<design::Design, std::shared_ptr<design::Design>>(
      m, "Design",
      "A validated design (SI inside), from blue.load_design(). Every section parser has run, so a\n"
      "bad file was refused before any check starts.")
      .def_readonly("name", &design::Design::name, "design.name")
      .def_readonly("description", &design::Design::description, "design.description")
      .def_readonly("revision", &design::Design::revision, "design.revision ('' when not given)")
      .def_readonly("source_file", &design::Design::source_file,
                    "the path it was loaded from, or '<embedded BLUE design>'")
      .def_readonly("text", &design::Design::text, "the file's exact text (overrides are not written into it)")
      .def_readonly("sha256", &design::Design::sha256, "SHA-256 of `text`, hex")
      .def_readonly("gravity_m_s2", &design::Design::gravity, "|g| [m/s^2]")
      .def_property_readonly(
          "overrides",
          [](const design::Design& d) {
            std::vector<std::pair<std::string, std::string>> out;
            for (const auto& o : d.overrides) out.emplace_back(o.path, o.value);
            return out;
          },
          "the `set=` values applied, in order, as (path, value) pairs")
      .def_property_readonly(
          "dimensions",
          [](const design::Design& d) {
            py::dict out;
            for (const auto& [name, q] : d.dimensions) out[py::str(name)] = q.si;
            return out;
          },
          "robot.dimensions as {name: SI value} (lengths in m)")
      .def("value", &value_at, py::arg("path"),
           "The text of the value at a dotted path (as `set=` names it), overrides applied:\n"
           "d.value('robot.dimensions.femur') -> '0.20 m'. Raises InputError for a missing path or a\n"
           "map or list.")
      .def(
          "quantity",
          [](const design::Design& d, const std::string& path) {
            return design::evaluate_expression(value_at(d, path), d.dimensions).si;
          },
          py::arg("path"),
          "The value at a dotted path in SI (units and expressions of robot.dimensions evaluated):\n"
          "d.quantity('robot.dimensions.femur') -> 0.2")
      .def("__repr__", [](const design::Design& d) {
        return "<blue.Design '" + d.name + "' from " + d.source_file +
               (d.overrides.empty() ? std::string() : ", " + std::to_string(d.overrides.size()) + " overrides") + ">";
      });

  m.def(
      "load_design",
      [](const py::object& path, const py::object& set) { return load(path, set); },
      py::arg("path") = py::none(), py::arg("set") = py::none(),
      "load_design(path=None, set=None) -> Design\n\n"
      "Loads and validates a design file (YAML), or the embedded BLUE design when path is None.\n"
      "set: what-if overrides as `blue check --set`, a dict {dotted path: value} or a list of\n"
      "'KEY=VALUE' strings, applied in order before validation; values as the file writes them\n"
      "(str with units: '250mm'; a number or a bool as is):\n"
      "  blue.load_design(set={'robot.dimensions.femur': '250mm'})\n"
      "Raises blue.InputError (a ValueError) naming file:line, the field, the value and the rule.");
}

}  // namespace blue::python
