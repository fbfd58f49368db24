// Bodies of a robot from their parts: parsing of `bodies:`, part and body mass properties.
#include "analysis/mass/bodies.hpp"

#include <Eigen/Eigenvalues>

#include <filesystem>
#include <set>
#include <sstream>

#include "analysis/design/design_node.hpp"
#include "core/check_json.hpp"
#include "core/format.hpp"
#include "core/input_error.hpp"
#include "meshes/io/read_mesh.hpp"
#include "meshes/primitives/primitives.hpp"

namespace blue::mass {
namespace {

namespace d = units::dim;
using design::Bound;
using design::DesignNode;


Eigen::Vector3d vec3(const DesignNode& n, const std::string& key, const units::Dimension& dim) {
  const auto v = n.quantity_list(key, dim, Bound::any);
  if (v.size() != 3) n.fail(key, "must have 3 values [x, y, z], got " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

Eigen::Vector2d vec2(const DesignNode& n, const std::string& what) {
  const auto e = n.elements();
  if (e.size() != 2) n.fail("", what + " must be a point [x, y] with units, got " + std::to_string(e.size()) + " values");
  return {e[0].as_quantity(d::length, Bound::any), e[1].as_quantity(d::length, Bound::any)};
}

Eigen::Isometry3d parse_pose(const DesignNode& p) {
  p.expect_keys({"xyz", "rpy"});
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  if (p.has("xyz")) X.translation() = vec3(p, "xyz", d::length);
  if (p.has("rpy")) {
    const Eigen::Vector3d r = vec3(p, "rpy", d::angle);
    X.linear() = (Eigen::AngleAxisd(r.z(), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(r.y(), Eigen::Vector3d::UnitY()) *
                  Eigen::AngleAxisd(r.x(), Eigen::Vector3d::UnitX()))
                     .toRotationMatrix();
  }
  return X;
}

SolidSpec parse_solid(const DesignNode& s, bool purchased) {
  SolidSpec out;
  out.shape = purchased ? s.choice("shape", {"box", "cylinder", "tube", "sphere", "point"})
                        : s.choice("shape", {"box", "cylinder", "tube", "sphere", "extrusion"});
  std::vector<std::string> keys{"shape"};
  if (purchased) keys.push_back("mass");
  auto allow = [&](std::initializer_list<const char*> k) { keys.insert(keys.end(), k.begin(), k.end()); };
  if (out.shape == "box") {
    allow({"size"});
    out.size = vec3(s, "size", d::length);
    for (int i = 0; i < 3; ++i)
      if (!(out.size[i] > 0)) s.fail("size", "every side must be > 0");
  } else if (out.shape == "cylinder" || out.shape == "sphere") {
    allow({"diameter", "length"});
    out.diameter = s.quantity("diameter", d::length);
    if (out.shape == "cylinder") out.length = s.quantity("length", d::length);
  } else if (out.shape == "tube") {
    allow({"diameter", "inner_diameter", "length"});
    out.diameter = s.quantity("diameter", d::length);
    out.inner_diameter = s.quantity("inner_diameter", d::length);
    out.length = s.quantity("length", d::length);
    if (!(out.inner_diameter < out.diameter)) s.fail("inner_diameter", "must be smaller than diameter");
  } else if (out.shape == "extrusion") {
    allow({"outline", "rectangle", "holes", "length"});
    out.length = s.quantity("length", d::length);
    if (s.has("rectangle") == s.has("outline")) s.fail("outline", "give exactly one of outline: [[x, y], ...] or rectangle: [lx, ly]");
    if (s.has("rectangle")) {
      const auto r = s.quantity_list("rectangle", d::length);
      if (r.size() != 2) s.fail("rectangle", "must be [lx, ly]");
      out.outline = meshes::rectangle_loop({0, 0}, r[0], r[1]);
    } else {
      for (const auto& p : s.child("outline").elements()) out.outline.push_back(vec2(p, "outline point"));
      if (out.outline.size() < 3) s.fail("outline", "needs at least 3 points");
    }
    if (s.has("holes"))
      for (const auto& h : s.child("holes").elements()) {
        h.expect_keys({"center", "diameter"});
        SolidSpec::Hole hole;
        hole.center = vec2(h.child("center"), "center");
        hole.diameter = h.quantity("diameter", d::length);
        out.holes.push_back(hole);
      }
  }
  s.expect_keys(keys);
  return out;
}

PrintSettings parse_print(const DesignNode& part, const PrintSettings& defaults) {
  PrintSettings p = defaults;
  p.infill = part.quantity_or("infill", d::none, defaults.infill, Bound::fraction);
  if (const auto sh = part.optional_child("shell")) {
    sh->expect_keys({"walls", "top_bottom", "build_direction"});
    p.shell_model = true;
    p.wall_thickness = sh->quantity_or("walls", d::length, p.wall_thickness, Bound::non_negative);
    p.top_bottom_thickness = sh->quantity_or("top_bottom", d::length, p.top_bottom_thickness, Bound::non_negative);
    if (sh->has("build_direction")) {
      const auto v = sh->child("build_direction").elements();
      if (v.size() != 3) sh->fail("build_direction", "must be [x, y, z]");
      p.build_direction = {v[0].as_number(), v[1].as_number(), v[2].as_number()};
      if (!(p.build_direction.norm() > 0)) sh->fail("build_direction", "must not be zero");
    }
  }
  return p;
}

}  // namespace

std::string SolidSpec::describe() const {
  if (shape == "box") return "box " + format_g(size.x() * 1e3) + " x " + format_g(size.y() * 1e3) + " x " + format_g(size.z() * 1e3) + " mm";
  if (shape == "cylinder") return "cylinder d " + format_g(diameter * 1e3) + " x " + format_g(length * 1e3) + " mm";
  if (shape == "tube") return "tube d " + format_g(diameter * 1e3) + "/" + format_g(inner_diameter * 1e3) + " x " + format_g(length * 1e3) + " mm";
  if (shape == "sphere") return "sphere d " + format_g(diameter * 1e3) + " mm";
  if (shape == "extrusion") {
    Eigen::Vector2d lo = outline.front(), hi = outline.front();
    for (const auto& p : outline) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    return "extrusion " + format_g((hi.x() - lo.x()) * 1e3) + " x " + format_g((hi.y() - lo.y()) * 1e3) + " x " + format_g(length * 1e3) + " mm, " +
           std::to_string(holes.size()) + " holes";
  }
  return "point mass";
}

BodiesSpec parse_bodies(const DesignNode& node, const std::map<std::string, Material>& materials) {
  node.expect_keys({"weight_limit", "segments", "defaults", "links"});
  BodiesSpec spec;
  spec.materials = materials;
  spec.weight_limit = node.optional_quantity("weight_limit", d::force);
  const long segments = node.integer_or("segments", 48, 8);
  if (segments > kMaxBodySegments)  // checked before the cast to int
    node.fail("segments", "more than the limit of " + std::to_string(kMaxBodySegments) +
                              " segments per circle (a sphere of n segments has n^2 triangles)");
  spec.segments = static_cast<int>(segments);
  std::string default_material;
  PrintSettings default_print;
  if (const auto def = node.optional_child("defaults")) {
    def->expect_keys({"material", "infill"});
    default_material = def->string_or("material", "");
    if (!default_material.empty()) find_material(materials, default_material, def->where("material"));
    default_print.infill = def->quantity_or("infill", d::none, 1.0, Bound::fraction);
  }
  std::set<std::string> body_names;
  for (const auto& b : node.child("links").elements()) {
    b.expect_keys({"name", "frame", "description", "parts"});
    BodySpec body;
    body.name = b.string("name");
    if (!body_names.insert(body.name).second) b.fail("name", "duplicate body name '" + body.name + "'");
    // frame: the DH frame index of a DH design; a joint tree's bodies are URDF links, placed by
    // the robot's link map instead (-1 when not given).
    body.frame = b.has("frame") ? static_cast<int>(b.integer("frame", 0)) : -1;
    body.description = b.string_or("description", "");
    std::set<std::string> part_names;
    for (const auto& p : b.child("parts").elements()) {
      p.expect_keys({"name", "mesh", "units", "object", "repair", "weld", "solid", "purchased", "inertial", "material", "density", "infill",
                     "shell", "measured_mass", "pose", "optimized_shin", "optimized_pose", "optimized_units"});
      PartSpec part;
      part.name = p.string("name");
      part.where = p.where();
      if (!part_names.insert(part.name).second) p.fail("name", "duplicate part name '" + part.name + "' in body " + body.name);
      const int kinds = p.has("mesh") + p.has("solid") + p.has("purchased") + p.has("inertial");
      if (kinds != 1) p.fail("name", "a part needs exactly one of mesh:, solid:, purchased: or inertial:");
      if (p.has("pose")) part.pose = parse_pose(p.child("pose"));
      if (p.has("measured_mass")) part.measured_mass = p.quantity("measured_mass", d::mass);
      if (p.has("inertial")) {
        // Stated mass properties (e.g. from CAD): mass, centre of mass, inertia about it.
        part.kind = PartSpec::Kind::inertial;
        const DesignNode in = p.child("inertial");
        in.expect_keys({"mass", "com", "inertia"});
        part.mass = in.quantity("mass", d::mass);
        const std::vector<double> c = in.quantity_list("com", d::length, Bound::any);
        if (c.size() != 3) in.fail("com", "must be a list of 3 lengths [x, y, z]");
        part.com = Eigen::Vector3d(c[0], c[1], c[2]);
        const DesignNode I = in.child("inertia");
        I.expect_keys({"ixx", "iyy", "izz", "ixy", "ixz", "iyz"});
        const double ixx = I.quantity("ixx", d::inertia, Bound::non_negative);
        const double iyy = I.quantity("iyy", d::inertia, Bound::non_negative);
        const double izz = I.quantity("izz", d::inertia, Bound::non_negative);
        const double ixy = I.quantity_or("ixy", d::inertia, 0.0, Bound::any);
        const double ixz = I.quantity_or("ixz", d::inertia, 0.0, Bound::any);
        const double iyz = I.quantity_or("iyz", d::inertia, 0.0, Bound::any);
        part.inertia_com << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
        // A physical inertia: symmetric positive semi-definite with the triangle inequality
        // on the principal moments (I1 + I2 >= I3).
        const Eigen::Vector3d ev = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(part.inertia_com).eigenvalues();
        const double tol = 1e-9 * std::max(1e-30, ev.cwiseAbs().maxCoeff());
        if (ev[0] < -tol || ev[0] + ev[1] < ev[2] - tol)
          in.fail("inertia", "is not a physical inertia tensor (principal moments must be >= 0 and each at most the "
                             "sum of the other two)");
        for (const char* k : {"material", "density", "infill", "shell", "units", "object", "repair", "weld"})
          if (p.has(k)) p.fail(k, "does not apply to a part with stated mass properties (inertial:)");
      } else if (p.has("purchased")) {
        part.kind = PartSpec::Kind::purchased;
        const DesignNode s = p.child("purchased");
        part.solid = parse_solid(s, true);
        part.mass = s.quantity("mass", d::mass);
        for (const char* k : {"material", "density", "infill", "shell", "units", "object", "repair", "weld"})
          if (p.has(k)) p.fail(k, "does not apply to a purchased part (give its mass)");
      } else {
        part.material = p.string_or("material", default_material);
        if (part.material.empty()) p.fail("material", "missing (and no bodies.defaults.material)");
        const Material& mat = find_material(materials, part.material, p.where("material"));
        part.density = p.quantity_or("density", d::density, mat.density);
        if (!std::isfinite(part.density)) p.fail("material", "material '" + part.material + "' has no density; give density:");
        part.print = parse_print(p, mat.printed ? default_print : PrintSettings{});
        if (!mat.printed && (p.has("infill") || p.has("shell")))
          p.fail(p.has("infill") ? "infill" : "shell", "material '" + part.material + "' is not a printed material");
        if (p.has("mesh")) {
          part.kind = PartSpec::Kind::mesh;
          part.mesh_path = p.string("mesh");
          part.mesh_units = p.has("units") ? p.choice_or("units", {"mm", "m", "in"}, "mm") : "";
          part.mesh_object = p.string_or("object", "");
          part.repair = p.boolean_or("repair", false);
          if (p.has("weld")) {
            part.weld = p.quantity("weld", d::length);
            if (!(*part.weld > 0)) p.fail("weld", "must be > 0 (a length: the distance below which vertices merge)");
          }
        } else {
          part.kind = PartSpec::Kind::solid;
          part.solid = parse_solid(p.child("solid"), false);
        }
      }
      part.optimized_shin = p.boolean_or("optimized_shin", false);
      part.optimized_pose = p.has("optimized_pose") ? parse_pose(p.child("optimized_pose")) : part.pose;
      part.optimized_units = p.choice_or("optimized_units", {"mm", "m", "in"}, "m");
      if (part.optimized_shin && (part.kind == PartSpec::Kind::purchased || part.kind == PartSpec::Kind::inertial))
        p.fail("optimized_shin", "only a printed part (mesh or solid) can be replaced by the optimized shin");
      body.parts.push_back(std::move(part));
    }
    if (body.parts.empty()) b.fail("parts", "a body needs at least one part");
    spec.links.push_back(std::move(body));
  }
  return spec;
}

meshes::TriangleMesh solid_mesh(const SolidSpec& s, int segments) {
  if (s.shape == "box") return meshes::make_box(s.size);
  if (s.shape == "cylinder") return meshes::make_cylinder(s.diameter / 2, s.length, segments);
  if (s.shape == "tube") return meshes::make_tube(s.diameter / 2, s.inner_diameter / 2, s.length, segments);
  if (s.shape == "sphere") return meshes::make_sphere(s.diameter / 2, segments % 2 ? segments + 1 : segments);
  if (s.shape == "extrusion") {
    std::vector<meshes::Loop> holes;
    for (const auto& h : s.holes) holes.push_back(meshes::circle_loop(h.center, h.diameter / 2, std::max(12, segments / 2)));
    return meshes::make_extrusion(s.outline, holes, s.length);
  }
  throw InputError("solid shape '" + s.shape + "' has no mesh");
}

namespace {
// Bounds of a mesh's vertices placed by X_LP.
Eigen::AlignedBox3d placed_bounds(const meshes::TriangleMesh& mesh, const Eigen::Isometry3d& X_LP) {
  Eigen::AlignedBox3d b;
  for (Eigen::Index i = 0; i < mesh.V.rows(); ++i) b.extend(X_LP * Eigen::Vector3d(mesh.V.row(i).transpose()));
  return b;
}
}  // namespace

PartResult compute_part(const PartSpec& part, const BodiesSpec& spec, const std::string& base_dir,
                        const meshes::TriangleMesh* optimized_shin, const meshes::MeshCheck* optimized_shin_check) {
  PartResult r;
  r.name = part.name;
  r.where = part.where;
  const std::string label = part.where.empty() ? part.name : part.where + " (" + part.name + ")";
  MassProperties own;  // in the part's frame
  Eigen::Isometry3d X_LP = part.pose;
  if (part.kind == PartSpec::Kind::inertial) {
    r.kind = "inertial";
    r.source = "stated mass properties (" + part.where + ".inertial)";
    own.mass = part.mass;
    own.com = part.com;
    own.inertia_com = part.inertia_com;
    r.bounds_L.extend(X_LP * part.com);
    for (auto& w : plausibility_warnings(label, 0, part.mass)) r.warnings.push_back(w);
  } else if (part.kind == PartSpec::Kind::purchased) {
    r.kind = "purchased";
    r.source = part.solid.describe();
    const auto& s = part.solid;
    if (s.shape == "box") own = solid_box(part.mass, s.size);
    else if (s.shape == "cylinder") own = solid_cylinder(part.mass, s.diameter / 2, s.length);
    else if (s.shape == "tube") own = solid_cylinder(part.mass, s.diameter / 2, s.length, s.inner_diameter / 2);
    else if (s.shape == "sphere") own = solid_sphere(part.mass, s.diameter / 2);
    else own = point_mass(part.mass);
    if (s.shape == "box" || s.shape == "cylinder" || s.shape == "tube" || s.shape == "sphere")
      r.bounds_L = placed_bounds(solid_mesh(s, 16), X_LP);
    else
      r.bounds_L.extend(X_LP.translation());
    if (own.volume > 0) r.density = part.mass / own.volume;
    for (auto& w : plausibility_warnings(label, 0, part.mass)) r.warnings.push_back(w);
  } else {
    const Material& mat = find_material(spec.materials, part.material, part.where);
    r.material = part.material;
    MeshPartOptions o;
    o.density = part.density;
    o.printed = mat.printed;
    o.print = part.print;
    o.repair = part.repair;
    o.weld = part.weld;
    meshes::TriangleMesh mesh;
    if (part.optimized_shin && optimized_shin) {
      r.kind = "optimized shin mesh";
      r.source = "topology optimizer output (" + std::to_string(optimized_shin->triangle_count()) + " triangles)";
      mesh = *optimized_shin;
      const double k = meshes::metres_per_unit(meshes::parse_length_unit(part.optimized_units, part.where + ".optimized_units"));
      mesh.V *= k;
      X_LP = part.optimized_pose;
      o.repair = true;  // an isosurface may carry slivers; every repair is reported
      // In metres the mesh is the one checked, bit for bit: its check stands (another unit
      // rounds every vertex, so the mesh is checked as scaled).
      if (k == 1.0) o.known_check = optimized_shin_check;
    } else if (part.kind == PartSpec::Kind::mesh) {
      r.kind = "mesh";
      namespace fs = std::filesystem;
      fs::path path(part.mesh_path);
      if (path.is_relative() && !base_dir.empty()) path = fs::path(base_dir) / path;
      r.source = path.string();
      meshes::ReadOptions ro;
      if (!part.mesh_units.empty()) ro.units = meshes::parse_length_unit(part.mesh_units, part.where + ".units");
      ro.units_field = part.where + ".units";
      ro.object = part.mesh_object;
      meshes::MeshFile f;
      try {
        f = meshes::read_mesh(path.string(), ro);
      } catch (const InputError& e) {
        throw InputError(part.where + ".mesh: " + e.what());
      }
      mesh = std::move(f.mesh);
      for (const auto& n : f.info.notes) r.notes.push_back(n);
    } else {
      r.kind = "solid";
      r.source = part.solid.describe();
      try {
        mesh = solid_mesh(part.solid, spec.segments);
      } catch (const InputError& e) {
        throw InputError(part.where + ".solid (" + part.solid.describe() + "): " + e.what());
      }
      if (part.optimized_shin) r.notes.push_back("primitive stand-in until the topology optimizer's shin mesh is passed in");
    }
    r.bounds_L = placed_bounds(mesh, X_LP);
    const MeshPartResult m = mesh_part_mass_memo(mesh, label, o);
    own = m.mp;
    r.density = m.effective_density;
    r.infill = mat.printed ? part.print.infill : 1.0;
    r.warnings.insert(r.warnings.end(), m.warnings.begin(), m.warnings.end());
    r.notes.insert(r.notes.end(), m.notes.begin(), m.notes.end());
  }
  r.modelled_mass = own.mass;
  if (part.measured_mass) {
    own = scaled_to_mass(own, *part.measured_mass);
    r.measured_mass = part.measured_mass;
    const double ratio = *part.measured_mass / r.modelled_mass;
    r.notes.push_back("measured mass " + format_g(*part.measured_mass * 1e3) + " g vs modelled " + format_g(r.modelled_mass * 1e3) +
                      " g: inertia scaled by " + format_g(ratio));
    if (ratio > 1.5 || ratio < 0.67)
      r.warnings.push_back(label + ": measured mass is " + format_g(ratio) + " x the modelled mass (wrong material, infill or units?)");
  }
  r.mp = transformed(own, X_LP);
  return r;
}

const BodyResult* MassResult::find(const std::string& name) const {
  for (const auto& b : bodies)
    if (b.name == name) return &b;
  return nullptr;
}

MassResult compute_body_mass_properties(const BodiesSpec& spec, const std::string& base_dir,
                                        const meshes::TriangleMesh* optimized_shin, double gravity,
                                        const meshes::MeshCheck* optimized_shin_check) {
  MassResult res;
  bool any_shin_part = false;
  for (const auto& body : spec.links) {
    BodyResult b;
    b.name = body.name;
    b.frame = body.frame;
    b.description = body.description;
    std::vector<MassProperties> parts;
    for (const auto& p : body.parts) {
      any_shin_part |= p.optimized_shin;
      b.parts.push_back(compute_part(p, spec, base_dir, optimized_shin, optimized_shin_check));
      parts.push_back(b.parts.back().mp);
      for (const auto& w : b.parts.back().warnings) res.warnings.push_back(w);
    }
    b.mp = combine(parts);  // parallel-axis theorem about the body's combined COM
    b.principal = principal_axes(b.mp.inertia_com);
    if (const std::string pr = inertia_problem(b.mp.inertia_com); !pr.empty())
      throw ComputationError("body " + b.name + ": " + pr);
    res.total_mass += b.mp.mass;
    res.bodies.push_back(std::move(b));
  }
  res.optimized_shin_used = optimized_shin != nullptr && any_shin_part;
  res.has_shin_part = any_shin_part;
  if (optimized_shin && !any_shin_part)
    res.warnings.push_back("an optimized shin mesh was passed but no part has optimized_shin: true; it was not used");
  if (!optimized_shin && any_shin_part)
    res.notes.push_back("shin parts use their primitive stand-in (no optimized shin mesh passed)");
  res.notes.push_back("inertia tensors about each body's COM in its link frame, tensor form (Ixy = -integral of x y dm)");
  if (spec.weight_limit) {
    const double g = gravity;
    // "Shin" wording only for a design with a shin part (optimized_shin: true).
    Check c = make_check("mass.total_weight",
                         any_shin_part ? "Robot weight below the shin design load" : "Robot weight below the design's weight limit",
                         res.total_mass * g, *spec.weight_limit, "N", Sense::at_most);
    c.basis = any_shin_part ? "bodies.weight_limit: the robot's weight must stay below the load its shin is designed for"
                            : "bodies.weight_limit: the robot's weight must stay below the design's stated limit";
    c.equation = any_shin_part ? "W = g * sum(m_body) <= F_shin" : "W = g * sum(m_body) <= F_limit";
    c.inputs = {{"sum(m_body)", res.total_mass, "kg"}, {"g", g, "m/s^2"},
                {any_shin_part ? "F_shin" : "F_limit", *spec.weight_limit, "N"}};
    res.checks.push_back(c);
  }
  return res;
}

nlohmann::json to_json(const MassProperties& mp) {
  nlohmann::json j;
  j["mass_kg"] = mp.mass;
  j["volume_m3"] = mp.volume;
  j["area_m2"] = mp.area;
  j["com_m"] = {mp.com.x(), mp.com.y(), mp.com.z()};
  nlohmann::json I = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) I.push_back({mp.inertia_com(r, 0), mp.inertia_com(r, 1), mp.inertia_com(r, 2)});
  j["inertia_com_kg_m2"] = I;
  const PrincipalAxes p = principal_axes(mp.inertia_com);
  j["principal_moments_kg_m2"] = {p.moments[0], p.moments[1], p.moments[2]};
  nlohmann::json A = nlohmann::json::array();
  for (int r = 0; r < 3; ++r) A.push_back({p.axes(r, 0), p.axes(r, 1), p.axes(r, 2)});
  j["principal_axes"] = A;
  return j;
}

nlohmann::json to_json(const MassResult& res) {
  nlohmann::json j;
  j["total_mass_kg"] = res.total_mass;
  if (res.has_shin_part) j["optimized_shin_used"] = res.optimized_shin_used;
  j["bodies"] = nlohmann::json::array();
  for (const auto& b : res.bodies) {
    nlohmann::json jb = to_json(b.mp);
    jb["name"] = b.name;
    jb["frame"] = b.frame;
    jb["description"] = b.description;
    jb["parts"] = nlohmann::json::array();
    for (const auto& p : b.parts) {
      nlohmann::json jp = to_json(p.mp);
      jp["name"] = p.name;
      jp["kind"] = p.kind;
      jp["source"] = p.source;
      if (!p.material.empty()) jp["material"] = p.material;
      jp["infill"] = p.infill;
      if (std::isfinite(p.density)) jp["density_kg_m3"] = p.density;
      jp["modelled_mass_kg"] = p.modelled_mass;
      if (p.measured_mass) jp["measured_mass_kg"] = *p.measured_mass;
      jp["warnings"] = p.warnings;
      jp["notes"] = p.notes;
      jb["parts"].push_back(jp);
    }
    j["bodies"].push_back(jb);
  }
  j["checks"] = nlohmann::json::array();
  for (const auto& c : res.checks) j["checks"].push_back(blue::to_json(c));  // the one Check writer
  j["warnings"] = res.warnings;
  j["notes"] = res.notes;
  return j;
}

}  // namespace blue::mass
