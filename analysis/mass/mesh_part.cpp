// One mesh part: check gate, optional repair, FDM print model.
#include "analysis/mass/mesh_part.hpp"

#include <cstring>
#include <list>
#include <mutex>
#include <sstream>
#include <unordered_map>

#include "core/format.hpp"
#include "core/input_error.hpp"

namespace blue::mass {
namespace {

std::string join(const std::vector<std::string>& v, const char* sep = "; ") {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}


// Usable for volume as is (possibly after flipping every face).
bool usable(const meshes::MeshCheck& c) {
  return c.bounds_volume() && (c.inverted_shells == 0 || (c.inverted_shells == c.shells && c.volume < 0));
}

}  // namespace

MassProperties printed_mass_properties(const meshes::TriangleMesh& mesh, double density, const PrintSettings& print,
                                       std::vector<std::string>& notes) {
  require(std::isfinite(print.infill) && print.infill > 0 && print.infill <= 1, "infill", print.infill * 100, "%",
          "must be in (0, 1], i.e. (0, 100] %");
  const MassProperties solid = mesh_mass_properties(mesh, density);
  if (print.infill == 1.0) return solid;
  if (!print.shell_model) {
    notes.push_back("FDM effective density: rho x infill = " + format_g(density) + " x " + format_g(print.infill) + " = " +
                    format_g(density * print.infill) + " kg/m^3, uniform");
    MassProperties mp = solid;
    mp.mass *= print.infill;
    mp.inertia_com *= print.infill;
    return mp;
  }
  const MassProperties shell =
      shell_mass_properties(mesh, density, print.wall_thickness, print.top_bottom_thickness, print.build_direction);
  if (shell.mass >= solid.mass) {
    notes.push_back("FDM shell model: skin volume " + format_g(shell.volume) + " m^3 >= part volume " + format_g(solid.volume) +
                    " m^3: part taken as solid");
    return solid;
  }
  MassProperties mp = weighted_sum({solid, shell}, {print.infill, 1.0 - print.infill});
  mp.volume = solid.volume;
  mp.area = solid.area;
  notes.push_back("FDM shell model: walls " + format_g(print.wall_thickness * 1e3) + " mm, top/bottom " +
                  format_g(print.top_bottom_thickness * 1e3) + " mm solid (skin " + format_g(100 * shell.volume / solid.volume) +
                  " % of the volume), core at " + format_g(100 * print.infill) + " % infill");
  if (shell.volume > 0.5 * solid.volume)
    notes.push_back("FDM shell model: the skin is more than half the part; the first-order skin model is rough here");
  return mp;
}

MeshPartResult mesh_part_mass(meshes::TriangleMesh mesh, const std::string& name, const MeshPartOptions& options) {
  require(std::isfinite(options.density) && options.density > 0, name + ": density", options.density, "kg/m^3",
          "must be > 0");
  if (options.weld)
    require(std::isfinite(*options.weld) && *options.weld > 0, name + ": weld", *options.weld, "m", "must be > 0");
  MeshPartResult r;
  auto weld = [&](double tolerance) {
    r.weld = meshes::weld_vertices(mesh, tolerance);
  };
  if (options.weld) weld(*options.weld);
  const bool known = options.known_check && !options.weld &&
                     options.known_check->self_intersections_checked == options.check_self_intersections;
  r.check = known ? *options.known_check : meshes::check_mesh(mesh, options.check_self_intersections);
  meshes::MeshCheck used = r.check;
  if (!usable(r.check)) {
    if (!options.repair)
      throw InputError(name + ": not a closed solid, so it has no volume to weigh: " + join(r.check.problems) +
                       ". Use --repair (design: repair: true) to weld, stitch, orient and remove degenerate faces" +
                       (r.check.near_coincident_vertex_pairs ? " (or --weld TOL for the near-coincident vertices)" : "") +
                       ", or fix the mesh");
    if (!options.weld) {
      const double tol = meshes::default_weld_tolerance(mesh);
      if (tol > 0) weld(tol);
    }
    // A default weld that merged nothing changed nothing: it is in `weld`, not in the log.
    if (r.weld && (options.weld || r.weld->merged_vertices > 0)) r.repair.actions.push_back(r.weld->summary());
    const meshes::RepairReport more = meshes::repair_mesh(mesh);
    for (const auto& a : more.actions) r.repair.actions.push_back(a);
    used = meshes::check_mesh(mesh, options.check_self_intersections);
    r.check_after_repair = used;
    for (const auto& a : r.repair.actions) r.warnings.push_back(name + ": repaired: " + a);
    const bool ok_but_si = used.closed && used.manifold && used.consistently_oriented && used.duplicate_faces == 0 &&
                           used.nested_shells == 0 && used.inverted_shells == 0;
    if (!usable(used) && !ok_but_si)
      throw InputError(name + ": still not a closed solid after repair: " + join(used.problems) +
                       (r.weld ? " (after a weld within " + format_g(r.weld->tolerance) + " m that merged " +
                                     std::to_string(r.weld->merged_vertices) + " vertices: a larger --weld may close seams)"
                               : std::string()) +
                       " (holes are not filled automatically: fix the mesh in CAD)");
    if (used.self_intersecting)
      r.warnings.push_back(name + ": " + std::to_string(used.self_intersecting_pairs) +
                           " pairs of faces still intersect after repair: overlapping regions count twice in the volume");
  }
  if (r.weld && !r.check_after_repair) r.notes.push_back(name + ": " + r.weld->summary());
  if (used.volume < 0) {
    mesh.F.col(1).swap(mesh.F.col(2));
    r.warnings.push_back(name + ": the mesh was inside-out (all faces pointing inward): re-oriented");
  }
  if (used.degenerate_faces && !r.repair.changed())
    r.warnings.push_back(name + ": " + std::to_string(used.degenerate_faces) +
                         " degenerate (zero-area) faces (they add nothing to the volume)");
  if (used.shells > 1)
    r.notes.push_back(name + ": " + std::to_string(used.shells) + " shells, weighed together");
  r.closed = true;
  if (options.printed) r.mp = printed_mass_properties(mesh, options.density, options.print, r.notes);
  else r.mp = mesh_mass_properties(mesh, options.density);
  r.effective_density = r.mp.mass / r.mp.volume;
  Eigen::Vector3d lo, hi;
  meshes::bounding_box(mesh, lo, hi);
  for (auto& w : plausibility_warnings(name, (hi - lo).maxCoeff(), r.mp.mass)) r.warnings.push_back(w);
  if (const std::string p = inertia_problem(r.mp.inertia_com); !p.empty())
    throw ComputationError(name + ": " + p);
  return r;
}

namespace {

// The bytes of everything mesh_part_mass() reads: equal keys, equal results.
std::string memo_key(const meshes::TriangleMesh& mesh, const std::string& name, const MeshPartOptions& o) {
  std::string k = name;
  k.push_back('\0');
  auto put = [&k](const void* p, std::size_t n) { k.append(static_cast<const char*>(p), n); };
  auto num = [&put](double x) { put(&x, sizeof x); };
  num(o.density);
  num(o.printed ? 1 : 0);
  num(o.print.infill);
  num(o.print.shell_model ? 1 : 0);
  num(o.print.wall_thickness);
  num(o.print.top_bottom_thickness);
  for (int i = 0; i < 3; ++i) num(o.print.build_direction[i]);
  num(o.repair ? 1 : 0);
  num(o.weld ? 1 : 0);
  num(o.weld ? *o.weld : 0.0);
  num(o.check_self_intersections ? 1 : 0);
  const long long shape[4] = {static_cast<long long>(mesh.V.rows()), static_cast<long long>(mesh.V.cols()),
                              static_cast<long long>(mesh.F.rows()), static_cast<long long>(mesh.F.cols())};
  put(shape, sizeof shape);
  put(mesh.V.data(), sizeof(*mesh.V.data()) * static_cast<std::size_t>(mesh.V.size()));
  put(mesh.F.data(), sizeof(*mesh.F.data()) * static_cast<std::size_t>(mesh.F.size()));
  return k;
}

// Most recently used first; dropped from the back past kMemoBytes of keys.
struct Memo {
  std::mutex mutex;
  std::list<std::pair<std::string, MeshPartResult>> entries;
  std::unordered_map<std::string, std::list<std::pair<std::string, MeshPartResult>>::iterator> index;
  std::size_t bytes = 0;
};
constexpr std::size_t kMemoBytes = std::size_t(256) << 20;

}  // namespace

MeshPartResult mesh_part_mass_memo(const meshes::TriangleMesh& mesh, const std::string& name,
                                   const MeshPartOptions& options) {
  static Memo memo;
  std::string key = memo_key(mesh, name, options);
  {
    std::lock_guard<std::mutex> lock(memo.mutex);
    const auto it = memo.index.find(key);
    if (it != memo.index.end()) {
      memo.entries.splice(memo.entries.begin(), memo.entries, it->second);
      return it->second->second;
    }
  }
  MeshPartResult r = mesh_part_mass(mesh, name, options);  // outside the lock: parts weigh in parallel
  std::lock_guard<std::mutex> lock(memo.mutex);
  if (memo.index.count(key) || key.size() > kMemoBytes) return r;
  memo.bytes += key.size();
  memo.entries.emplace_front(key, r);
  memo.index.emplace(std::move(key), memo.entries.begin());
  while (memo.bytes > kMemoBytes) {
    memo.bytes -= memo.entries.back().first.size();
    memo.index.erase(memo.entries.back().first);
    memo.entries.pop_back();
  }
  return r;
}

MeshFileMass mesh_file_mass(const std::string& path, const meshes::ReadOptions& read, const MeshPartOptions& options) {
  meshes::MeshFile f = meshes::read_mesh(path, read);
  MeshFileMass out;
  out.part = mesh_part_mass(std::move(f.mesh), path, options);
  out.info = std::move(f.info);
  return out;
}

}  // namespace blue::mass
