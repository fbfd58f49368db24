// blue.mass: the mass properties of mesh files (analysis/mass/mesh_part.hpp), or of a design's
// bodies (analysis/mass/bodies.hpp) — what `blue mass` computes, from the library.
#include <pybind11/stl.h>

#include <cmath>

#include "analysis/mass/bodies.hpp"
#include "analysis/mass/mesh_part.hpp"
#include "analysis/materials/material.hpp"
#include "core/input_error.hpp"
#include "meshes/io/read_mesh.hpp"
#include "python/bindings.hpp"
#include "python/convert.hpp"
#include "check/design_inputs.hpp"

namespace blue::python {
namespace {

py::dict mass_properties_dict(const mass::MassProperties& mp) {
  py::dict d;
  d["mass_kg"] = mp.mass;
  d["volume_m3"] = mp.volume;
  d["area_m2"] = mp.area;
  d["com_m"] = to_numpy(Eigen::VectorXd(mp.com));
  d["inertia_com_kg_m2"] = to_numpy(Eigen::MatrixXd(mp.inertia_com));
  const mass::PrincipalAxes p = mass::principal_axes(mp.inertia_com);
  d["principal_moments_kg_m2"] = to_numpy(Eigen::VectorXd(p.moments));
  d["principal_axes"] = to_numpy(Eigen::MatrixXd(p.axes));
  return d;
}

py::dict check_dict(const meshes::MeshCheck& c) {
  py::dict d;
  d["closed"] = c.closed;
  d["manifold"] = c.manifold;
  d["outward"] = c.outward;
  d["consistently_oriented"] = c.consistently_oriented;
  d["self_intersecting"] = c.self_intersecting;
  d["self_intersections_checked"] = c.self_intersections_checked;
  d["shells"] = c.shells;
  d["boundary_edges"] = c.boundary_edges;
  d["non_manifold_edges"] = c.non_manifold_edges;
  d["degenerate_faces"] = c.degenerate_faces;
  d["duplicate_faces"] = c.duplicate_faces;
  d["signed_volume_m3"] = c.volume;
  d["problems"] = c.problems;
  d["notes"] = c.notes;
  return d;
}

// The options of one call, as `blue mass` builds them from its flags.
struct MassCall {
  mass::MeshPartOptions part;
  meshes::ReadOptions read;
  std::vector<std::string> notes;
  std::optional<double> measured_mass;
};

MassCall mass_call(const design::Design& d, const py::object& material, const py::object& density,
                   const py::object& infill, bool shell, const py::object& walls, const py::object& top_bottom,
                   const py::object& units, const py::object& object, bool repair, const py::object& weld,
                   bool self_intersections, const py::object& measured_mass) {
  MassCall c;
  std::optional<std::string> mat = text_argument(material, "material");
  const std::optional<double> rho = quantity_argument(density, "density", units::dim::density);
  if (!mat && !rho) {
    mat = "pla";
    c.notes.push_back("no material or density: PLA assumed");
  }
  bool printed = false;
  if (mat) {
    const Material& m = find_material(d.materials, *mat, "material");
    c.part.density = m.density;
    printed = m.printed;
  }
  if (rho) {
    require(*rho > 0, "density", *rho, "kg/m^3", "must be > 0");
    c.part.density = *rho;
  }
  if (!std::isfinite(c.part.density)) throw InputError("material " + *mat + ": has no density; give density=");
  if (const auto f = quantity_argument(infill, "infill", units::dim::none)) {
    require(*f > 0 && *f <= 1, "infill", *f, "", "must be in (0, 1] (a fraction, 0.9, or a str '90 %')");
    c.part.print.infill = *f;
    printed = true;
  }
  if (shell) {
    c.part.print.shell_model = true;
    printed = true;
    if (const auto t = quantity_argument(walls, "walls", units::dim::length)) c.part.print.wall_thickness = *t;
    if (const auto t = quantity_argument(top_bottom, "top_bottom", units::dim::length))
      c.part.print.top_bottom_thickness = *t;
  }
  c.part.printed = printed;
  c.part.repair = repair;
  if (const auto w = quantity_argument(weld, "weld", units::dim::length)) {
    require(*w > 0, "weld", *w, "m", "must be > 0 (vertices closer than it are merged)");
    c.part.weld = *w;
  }
  c.part.check_self_intersections = self_intersections;
  if (const auto u = text_argument(units, "units")) c.read.units = meshes::parse_length_unit(*u, "units");
  c.read.units_field = "units";
  if (const auto o = text_argument(object, "object")) c.read.object = *o;
  if ((c.measured_mass = quantity_argument(measured_mass, "measured_mass", units::dim::mass)))
    require(*c.measured_mass > 0, "measured_mass", *c.measured_mass, "kg", "must be > 0");
  return c;
}

// One file: its dict, and its mass properties for a combination.
std::pair<py::dict, mass::MassProperties> file_mass(const std::string& path, const MassCall& c) {
  mass::MeshFileMass fm;
  {
    py::gil_scoped_release release;
    fm = mass::mesh_file_mass(path, c.read, c.part);
  }
  mass::MeshPartResult& r = fm.part;
  if (c.measured_mass) {
    r.notes.push_back("measured mass " + std::to_string(*c.measured_mass) + " kg vs modelled " +
                      std::to_string(r.mp.mass) + " kg: inertia scaled by " + std::to_string(*c.measured_mass / r.mp.mass));
    r.mp = mass::scaled_to_mass(r.mp, *c.measured_mass);
  }
  py::dict d = mass_properties_dict(r.mp);
  d["file"] = path;
  d["format"] = fm.info.format;
  d["unit"] = fm.info.unit;
  d["unit_source"] = fm.info.unit_source;
  d["triangles"] = fm.info.triangles;
  d["density_kg_m3"] = r.effective_density;
  d["closed"] = r.closed;
  d["check"] = check_dict(r.check);
  if (r.check_after_repair) d["check_after_repair"] = check_dict(*r.check_after_repair);
  d["repairs"] = r.repair.actions;
  d["read_notes"] = fm.info.notes;
  d["warnings"] = r.warnings;
  d["notes"] = r.notes;
  return {d, r.mp};
}

py::dict mass_of(const py::object& path, const py::object& material, const py::object& density, const py::object& infill,
                 bool shell, const py::object& walls, const py::object& top_bottom, const py::object& units,
                 const py::object& object, bool repair, const py::object& weld, bool self_intersections,
                 const py::object& measured_mass, const py::object& design) {
  const std::shared_ptr<const design::Design> d = design_argument(design);
  // No file: the design's bodies, the `mass` stage of `blue check`.
  if (path.is_none()) {
    mass::MassResult r;
    {
      py::gil_scoped_release release;
      r = check::compute_body_mass_properties(*d);
    }
    py::dict out = to_python(mass::to_json(r)).cast<py::dict>();
    py::list bodies;
    for (const mass::BodyResult& b : r.bodies) {
      py::dict e = mass_properties_dict(b.mp);
      e["name"] = b.name;
      e["frame"] = b.frame;
      bodies.append(e);
    }
    out["bodies"] = bodies;
    return out;
  }
  const MassCall c = mass_call(*d, material, density, infill, shell, walls, top_bottom, units, object, repair, weld,
                               self_intersections, measured_mass);
  const py::object os = py::module_::import("os");
  if (py::isinstance<py::str>(path) || py::hasattr(path, "__fspath__")) {
    py::dict r = file_mass(os.attr("fspath")(path).cast<std::string>(), c).first;
    r["notes"] = py::list(r["notes"]) + py::list(py::cast(c.notes));
    return r;
  }
  // Several files: each one, and all together by the parallel-axis theorem.
  if (c.measured_mass) throw InputError("measured_mass applies to one file; got a list of paths");
  py::list files;
  std::vector<mass::MassProperties> all;
  bool all_closed = true;
  for (const py::handle& p : path.cast<py::iterable>()) {
    auto [r, mp] = file_mass(os.attr("fspath")(p).cast<std::string>(), c);
    all.push_back(mp);
    all_closed = all_closed && r["closed"].cast<bool>();
    files.append(r);
  }
  if (all.empty()) throw InputError("path: an empty list of mesh files");
  py::dict out = mass_properties_dict(mass::combine(all));
  out["closed"] = all_closed;
  out["notes"] = c.notes;
  out["files"] = files;
  return out;
}

}  // namespace

void bind_mass(py::module_& m) {
  m.def("mass", &mass_of, py::arg("path") = py::none(), py::kw_only(), py::arg("material") = py::none(),
        py::arg("density") = py::none(), py::arg("infill") = py::none(), py::arg("shell") = false,
        py::arg("walls") = py::none(), py::arg("top_bottom") = py::none(), py::arg("units") = py::none(),
        py::arg("object") = py::none(), py::arg("repair") = false, py::arg("weld") = py::none(),
        py::arg("self_intersections") = true, py::arg("measured_mass") = py::none(), py::arg("design") = py::none(),
        "mass(path=None, *, material=None, density=None, infill=None, shell=False, walls=None,\n"
        "     top_bottom=None, units=None, object=None, repair=False, weld=None,\n"
        "     self_intersections=True, measured_mass=None, design=None) -> dict\n\n"
        "Mass properties of a mesh file (.stl, .obj, .ply, .off, .3mf), as `blue mass FILE`: the mesh\n"
        "is read, checked (closed, manifold, outward, self-intersections), optionally repaired, and\n"
        "weighed exactly (polyhedral divergence theorem). Quantities are SI numbers or str with units\n"
        "('1.24 g/cm^3', '90 %', '0.8 mm'); units is the file's coordinate unit ('mm' default, 'm',\n"
        "'in'). material: a name of the design's library (default 'pla' when density is not given).\n"
        "Returns mass_kg, volume_m3, area_m2, com_m (3,), inertia_com_kg_m2 (3, 3) about the COM in\n"
        "tensor form (Ixy = -sum x y dm), principal_moments_kg_m2, principal_axes (numpy arrays),\n"
        "density_kg_m3, closed, check, repairs, warnings, notes. A list of paths gives their\n"
        "combination and `files`. path=None gives the design's bodies (the `mass` stage of\n"
        "blue.check): total_mass_kg, bodies, checks, warnings, notes.\n"
        "Raises blue.InputError for an unreadable file or a mesh that does not bound a volume.");
}

}  // namespace blue::python
