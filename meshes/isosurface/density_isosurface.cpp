#include "meshes/isosurface/density_isosurface.hpp"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <numeric>
#include <sstream>
#include <utility>

#include "core/format.hpp"
#include "core/input_error.hpp"
#include "meshes/cgal/mesh_checks.hpp"


namespace blue::meshes {

namespace {

// Edge parameters are clamped to [kTau, 1 - kTau] (see the header: no vertex on a sample,
// no zero-area triangle).
constexpr double kTau = 1e-3;

// Corner offsets of the unit cell as bit codes: bit 0 = +x, bit 1 = +y, bit 2 = +z.
constexpr int kBit[3] = {1, 2, 4};

// The 6 tetrahedra of the Kuhn (Freudenthal) triangulation of the cell: for each permutation
// (i, j, k) of the axes, the corners 000, e_i, e_i + e_j, 111. Any two corners of one of them
// are ordered componentwise, so every tetrahedron edge goes "up" along a {0,1}^3 direction.
constexpr std::array<std::array<int, 4>, 6> make_kuhn() {
  std::array<std::array<int, 4>, 6> t{};
  const int perm[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int p = 0; p < 6; ++p) {
    t[p][0] = 0;
    t[p][1] = kBit[perm[p][0]];
    t[p][2] = kBit[perm[p][0]] | kBit[perm[p][1]];
    t[p][3] = 7;
  }
  return t;
}
constexpr std::array<std::array<int, 4>, 6> kKuhn = make_kuhn();

// Which face of tet corners lies on which side: orientation of a triangle against a reference
// point. Returns true when the normal (p1-p0)x(p2-p0) points towards `q`.
bool faces_towards(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& p2,
                   const Eigen::Vector3d& q) {
  return (p1 - p0).cross(p2 - p0).dot(q - p0) > 0.0;
}

void validate(const DensityGrid& g, const IsosurfaceOptions& o) {
  require(g.nelx >= 1, "isosurface grid nelx", g.nelx, "", "must be >= 1");
  require(g.nely >= 1, "isosurface grid nely", g.nely, "", "must be >= 1");
  require(g.nelz >= 1, "isosurface grid nelz", g.nelz, "", "must be >= 1");
  require(std::isfinite(g.hx) && g.hx > 0, "isosurface grid hx", g.hx, "m", "must be finite and > 0");
  require(std::isfinite(g.hy) && g.hy > 0, "isosurface grid hy", g.hy, "m", "must be finite and > 0");
  require(std::isfinite(g.hz) && g.hz > 0, "isosurface grid hz", g.hz, "m", "must be finite and > 0");
  for (int a = 0; a < 3; ++a) require_finite(g.origin[a], "isosurface grid origin", "m");
  // The padded sample grid must be indexable with 32-bit vertex ids downstream.
  const double cells = (g.nelx + 2.0) * (g.nely + 2.0) * (g.nelz + 2.0);
  require(cells < 2.0e9, "isosurface grid (nelx+2)(nely+2)(nelz+2)", cells, "",
          "must be < 2e9 samples");
  if (g.density.size() != g.element_count()) {
    std::ostringstream m;
    m << "isosurface grid density: expected nelx*nely*nelz = " << g.nelx << "*" << g.nely << "*"
      << g.nelz << " = " << g.element_count() << " values, got " << g.density.size();
    throw InputError(m.str());
  }
  for (std::size_t e = 0; e < g.density.size(); ++e) {
    const double r = g.density[e];
    if (!(std::isfinite(r) && r >= -1e-6 && r <= 1.0 + 1e-6)) {
      std::ostringstream m;
      m << "isosurface grid density[" << e << "] = " << r << ": must be a finite number in [0, 1]";
      throw InputError(m.str());
    }
  }
  require(std::isfinite(o.threshold) && o.threshold > 0.0 && o.threshold < 1.0,
          "isosurface threshold", o.threshold, "", "must be in (0, 1)");
  require(o.smoothing_iterations >= 0 && o.smoothing_iterations <= 10000,
          "isosurface smoothing_iterations", o.smoothing_iterations, "", "must be in [0, 10000]");
}

// Marching tetrahedra over the padded centre lattice, two sample layers at a time.
TriangleMesh march(const DensityGrid& g, double iso) {
  const int NX = g.nelx + 2, NY = g.nely + 2, NZ = g.nelz + 2;
  const std::size_t layer = static_cast<std::size_t>(NX) * static_cast<std::size_t>(NY);
  auto sample = [&](int I, int J, int K) -> double {
    if (I <= 0 || J <= 0 || K <= 0 || I >= NX - 1 || J >= NY - 1 || K >= NZ - 1) return 0.0;
    return std::clamp(g.density[g.index(I - 1, J - 1, K - 1)], 0.0, 1.0);
  };
  auto world = [&](double I, double J, double K) {
    return Eigen::Vector3d(g.origin.x() + (I - 0.5) * g.hx, g.origin.y() + (J - 0.5) * g.hy,
                           g.origin.z() + (K - 0.5) * g.hz);
  };

  std::vector<Eigen::Vector3d> verts;
  std::vector<std::array<int, 3>> faces;
  // Vertex id of each edge (origin sample, direction code 1..7) for the two live sample layers.
  std::array<std::vector<int>, 2> edge_vertex;
  edge_vertex[0].assign(layer * 7, -1);
  edge_vertex[1].assign(layer * 7, -1);

  auto vertex_on_edge = [&](int I, int J, int K, int code, double fa, double fb) -> int {
    int& id = edge_vertex[static_cast<std::size_t>(K & 1)]
                         [(static_cast<std::size_t>(I) + static_cast<std::size_t>(NX) * J) * 7 + (code - 1)];
    if (id >= 0) return id;
    const double t = std::clamp((iso - fa) / (fb - fa), kTau, 1.0 - kTau);
    id = static_cast<int>(verts.size());
    verts.push_back(world(I + t * (code & 1), J + t * ((code >> 1) & 1), K + t * ((code >> 2) & 1)));
    return id;
  };

  std::array<double, 8> f{};
  std::array<Eigen::Vector3d, 8> cp;
  for (int K = 0; K + 1 < NZ; ++K) {
    for (int J = 0; J + 1 < NY; ++J) {
      for (int I = 0; I + 1 < NX; ++I) {
        // Corner values of the cell; skip cells entirely on one side.
        int inside_count = 0;
        for (int c = 0; c < 8; ++c) {
          f[c] = sample(I + (c & 1), J + ((c >> 1) & 1), K + ((c >> 2) & 1));
          inside_count += f[c] >= iso;
        }
        if (inside_count == 0 || inside_count == 8) continue;
        for (int c = 0; c < 8; ++c) cp[c] = world(I + (c & 1), J + ((c >> 1) & 1), K + ((c >> 2) & 1));

        auto edge = [&](int ca, int cb) -> int {  // surface vertex on tet edge ca-cb
          if ((ca & cb) != ca) std::swap(ca, cb);  // make ca the lower corner (always comparable)
          return vertex_on_edge(I + (ca & 1), J + ((ca >> 1) & 1), K + ((ca >> 2) & 1), cb ^ ca,
                                f[ca], f[cb]);
        };
        for (const auto& tet : kKuhn) {
          int in[4], out[4], ni = 0, no = 0;
          for (int v = 0; v < 4; ++v) (f[tet[v]] >= iso ? in[ni++] : out[no++]) = tet[v];
          if (ni == 0 || ni == 4) continue;
          if (ni == 1 || ni == 3) {
            // One corner `a` apart: a triangle on the three edges from a.
            const int a = ni == 1 ? in[0] : out[0];
            const int* o = ni == 1 ? out : in;
            int t0 = edge(a, o[0]), t1 = edge(a, o[1]), t2 = edge(a, o[2]);
            // Normal must point away from an inside corner / towards an outside corner.
            const bool towards_a = faces_towards(verts[t0], verts[t1], verts[t2], cp[a]);
            if ((ni == 1) == towards_a) std::swap(t1, t2);
            faces.push_back({t0, t1, t2});
          } else {
            // Two and two: inside a, b; outside c, d. Planar quad ac, ad, bd, bc.
            const int a = in[0], b = in[1], c = out[0], d = out[1];
            int q[4] = {edge(a, c), edge(a, d), edge(b, d), edge(b, c)};
            if (faces_towards(verts[q[0]], verts[q[1]], verts[q[2]], cp[a])) std::swap(q[1], q[3]);
            faces.push_back({q[0], q[1], q[2]});
            faces.push_back({q[0], q[2], q[3]});
          }
        }
      }
    }
    // Sample layer K is no longer needed: its slot becomes layer K + 2.
    std::fill(edge_vertex[static_cast<std::size_t>(K & 1)].begin(),
              edge_vertex[static_cast<std::size_t>(K & 1)].end(), -1);
  }

  TriangleMesh mesh;
  mesh.V.resize(static_cast<Eigen::Index>(verts.size()), 3);
  for (std::size_t i = 0; i < verts.size(); ++i) mesh.V.row(static_cast<Eigen::Index>(i)) = verts[i].transpose();
  mesh.F.resize(static_cast<Eigen::Index>(faces.size()), 3);
  for (std::size_t i = 0; i < faces.size(); ++i)
    mesh.F.row(static_cast<Eigen::Index>(i)) << faces[i][0], faces[i][1], faces[i][2];
  return mesh;
}

// Union-find over faces.
struct DisjointSets {
  std::vector<int> parent;
  explicit DisjointSets(std::size_t n) : parent(n) { std::iota(parent.begin(), parent.end(), 0); }
  int find(int x) {
    while (parent[static_cast<std::size_t>(x)] != x) {
      parent[static_cast<std::size_t>(x)] = parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(x)])];
      x = parent[static_cast<std::size_t>(x)];
    }
    return x;
  }
  void unite(int a, int b) {
    a = find(a);
    b = find(b);
    if (a != b) parent[static_cast<std::size_t>(std::max(a, b))] = std::min(a, b);
  }
};

// Solid angle of triangle (a, b, c) seen from p, divided by 4 pi (Van Oosterom & Strackee 1983).
double winding_contribution(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                            const Eigen::Vector3d& c) {
  const Eigen::Vector3d x = a - p, y = b - p, z = c - p;
  const double lx = x.norm(), ly = y.norm(), lz = z.norm();
  const double num = x.dot(y.cross(z));
  const double den = lx * ly * lz + x.dot(y) * lz + y.dot(z) * lx + z.dot(x) * ly;
  return std::atan2(num, den) / (2.0 * M_PI);
}

}  // namespace

std::string SolidCheck::failed() const {
  if (!closed) return "closed";
  if (!manifold) return "manifold";
  if (!oriented) return "consistently oriented";
  if (!outward) return "outward oriented";
  if (!no_degenerate_faces) return "free of degenerate faces";
  if (self_intersection_checked && !no_self_intersections) return "free of self-intersections";
  return "";
}

double enclosed_volume(const TriangleMesh& mesh) {
  double v = 0.0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)),
                          c = mesh.V.row(mesh.F(f, 2));
    v += a.dot(b.cross(c));
  }
  return v / 6.0;
}

namespace {

// What CGAL's check (meshes/cgal/mesh_checks.hpp) does not give: the Euler characteristic and
// an exact nesting test of shell orientation. check_mesh() accepts a negative shell as a cavity
// when a larger positive shell's bounding box contains it, and any positive shell; so a cavity
// wall flipped to face into the solid (a positive shell nested inside another) passes it. Here
// each shell's nesting depth is the generalized winding number of the other shells at one of its
// vertices: depth 0 (outside everything else, or inside an even number of walls) must enclose
// positive volume, depth 1 (a cavity wall) negative. Precondition: closed, manifold and
// consistently oriented (check_mesh() says so).
struct ShellNesting {
  bool outward = false;
  std::size_t shells = 0;
  long euler_characteristic = 0;
};

ShellNesting shell_nesting(const TriangleMesh& mesh) {
  ShellNesting r;
  const Eigen::Index nv = mesh.V.rows(), nf = mesh.F.rows();
  if (nf == 0) return r;
  // Precondition closed and manifold: every edge has two faces (E = 3F/2), and the faces
  // around a vertex form one fan, so shells by shared vertices are shells by shared edges.
  DisjointSets vsets(static_cast<std::size_t>(nv));
  std::vector<char> used(static_cast<std::size_t>(nv), 0);
  for (Eigen::Index f = 0; f < nf; ++f) {
    vsets.unite(mesh.F(f, 0), mesh.F(f, 1));
    vsets.unite(mesh.F(f, 0), mesh.F(f, 2));
    for (int k = 0; k < 3; ++k) used[static_cast<std::size_t>(mesh.F(f, k))] = 1;
  }
  r.euler_characteristic = static_cast<long>(std::count(used.begin(), used.end(), 1)) - 3 * static_cast<long>(nf) / 2 +
                           static_cast<long>(nf);
  std::vector<int> face_root(static_cast<std::size_t>(nf));
  for (Eigen::Index f = 0; f < nf; ++f) face_root[static_cast<std::size_t>(f)] = vsets.find(mesh.F(f, 0));

  // Shell ids, signed volumes, bounding boxes, one probe vertex each.
  std::vector<int> id_of_root(static_cast<std::size_t>(nv), -1), shell(static_cast<std::size_t>(nf));
  std::vector<double> vol;
  std::vector<Eigen::Vector3d> lo, hi;
  std::vector<int> probe;
  for (Eigen::Index f = 0; f < nf; ++f) {
    const std::size_t root = static_cast<std::size_t>(face_root[static_cast<std::size_t>(f)]);
    if (id_of_root[root] < 0) {
      id_of_root[root] = static_cast<int>(vol.size());
      vol.push_back(0.0);
      lo.push_back(Eigen::Vector3d::Constant(INFINITY));
      hi.push_back(Eigen::Vector3d::Constant(-INFINITY));
      probe.push_back(mesh.F(f, 0));
    }
    const std::size_t c = static_cast<std::size_t>(id_of_root[root]);
    shell[static_cast<std::size_t>(f)] = static_cast<int>(c);
    const Eigen::Vector3d p0 = mesh.V.row(mesh.F(f, 0)), p1 = mesh.V.row(mesh.F(f, 1)), p2 = mesh.V.row(mesh.F(f, 2));
    for (const Eigen::Vector3d* p : {&p0, &p1, &p2}) {
      lo[c] = lo[c].cwiseMin(*p);
      hi[c] = hi[c].cwiseMax(*p);
    }
    vol[c] += p0.dot(p1.cross(p2)) / 6.0;
  }
  r.shells = vol.size();

  // Nesting depth of each shell by the winding number of the shells whose box contains its probe.
  // Faces grouped by shell (CSR), so that each winding number visits only that shell's faces.
  std::vector<int> first(r.shells + 1, 0), by_shell(static_cast<std::size_t>(nf));
  for (int x : shell) ++first[static_cast<std::size_t>(x) + 1];
  std::partial_sum(first.begin(), first.end(), first.begin());
  {
    std::vector<int> fill(first.begin(), first.end() - 1);
    for (Eigen::Index f = 0; f < nf; ++f)
      by_shell[static_cast<std::size_t>(fill[static_cast<std::size_t>(shell[static_cast<std::size_t>(f)])]++)] = static_cast<int>(f);
  }
  r.outward = std::accumulate(vol.begin(), vol.end(), 0.0) > 0.0;
  for (std::size_t c = 0; c < r.shells && r.outward; ++c) {
    const Eigen::Vector3d p = mesh.V.row(probe[c]);
    double w = 0.0;
    for (std::size_t d = 0; d < r.shells; ++d) {
      if (d == c || (p.array() < lo[d].array()).any() || (p.array() > hi[d].array()).any()) continue;
      for (int k = first[d]; k < first[d + 1]; ++k) {
        const Eigen::Index f = by_shell[static_cast<std::size_t>(k)];
        w += winding_contribution(p, mesh.V.row(mesh.F(f, 0)), mesh.V.row(mesh.F(f, 1)), mesh.V.row(mesh.F(f, 2)));
      }
    }
    const long depth = std::lround(w);
    if (!((depth == 0 && vol[c] > 0.0) || (depth == 1 && vol[c] < 0.0))) r.outward = false;
  }
  return r;
}

}  // namespace

SolidCheck check_solid(const TriangleMesh& mesh, bool self_intersections) {
  SolidCheck r;
  const MeshCheck c = check_mesh(mesh, self_intersections);
  r.checker = "meshes/cgal check_mesh (CGAL PMP) + winding-number shell nesting";
  r.closed = c.closed && c.triangles > 0;
  r.manifold = c.manifold;
  r.oriented = c.consistently_oriented;
  r.no_degenerate_faces = c.degenerate_faces == 0 && c.duplicate_faces == 0;
  r.self_intersection_checked = c.self_intersections_checked;
  r.no_self_intersections = c.self_intersections_checked && !c.self_intersecting;
  r.volume = c.volume;
  r.problems = c.problems;
  r.mesh_check = c;
  r.area = 0.0;
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
    const Eigen::Vector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)), d = mesh.V.row(mesh.F(f, 2));
    r.area += 0.5 * (b - a).cross(d - a).norm();
  }
  if (r.closed && r.manifold && r.oriented) {
    const ShellNesting n = shell_nesting(mesh);
    r.outward = c.outward && n.outward;
    r.components = n.shells;
    r.euler_characteristic = n.euler_characteristic;
  } else {
    r.components = c.shells;
  }
  return r;
}

SolidCheck require_valid_solid(const TriangleMesh& mesh, std::string_view stage, bool self_intersections) {
  SolidCheck r = check_solid(mesh, self_intersections);
  const std::string failed = r.failed();
  if (!failed.empty()) {
    std::ostringstream m;
    m << stage << ": surface is not " << failed << " (" << mesh.triangle_count() << " triangles, "
      << r.components << " components; checker: " << r.checker << ")";
    for (const std::string& p : r.problems) m << "; " << p;
    throw ComputationError(m.str());
  }
  return r;
}

double smooth_taubin_volume_preserving(TriangleMesh& mesh, int iterations, double lambda, double mu) {
  require(iterations >= 0, "smoothing iterations", iterations, "", "must be >= 0");
  require(std::isfinite(lambda) && lambda > 0.0 && lambda < 1.0, "Taubin lambda", lambda, "",
          "must be in (0, 1)");
  require(std::isfinite(mu) && mu < -lambda && mu > -1.0, "Taubin mu", mu, "",
          "must be in (-1, -lambda)");
  const double v0 = enclosed_volume(mesh);
  if (iterations == 0 || mesh.F.rows() == 0) return v0;
  const Eigen::Index nv = mesh.V.rows();

  // One-ring neighbours from the (undirected) edges, as CSR.
  std::vector<std::pair<int, int>> e;
  e.reserve(static_cast<std::size_t>(mesh.F.rows()) * 6);
  for (Eigen::Index f = 0; f < mesh.F.rows(); ++f)
    for (int k = 0; k < 3; ++k) {
      const int a = mesh.F(f, k), b = mesh.F(f, (k + 1) % 3);
      e.emplace_back(a, b);
      e.emplace_back(b, a);
    }
  std::sort(e.begin(), e.end());
  e.erase(std::unique(e.begin(), e.end()), e.end());
  std::vector<int> start(static_cast<std::size_t>(nv) + 1, 0);
  for (const auto& x : e) ++start[static_cast<std::size_t>(x.first) + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());

  Vertices delta(nv, 3);
  auto laplacian_step = [&](double factor) {
    for (Eigen::Index v = 0; v < nv; ++v) {
      const int s = start[static_cast<std::size_t>(v)], t = start[static_cast<std::size_t>(v) + 1];
      if (s == t) {
        delta.row(v).setZero();
        continue;
      }
      Eigen::RowVector3d mean = Eigen::RowVector3d::Zero();
      for (int k = s; k < t; ++k) mean += mesh.V.row(e[static_cast<std::size_t>(k)].second);
      delta.row(v) = mean / (t - s) - mesh.V.row(v);
    }
    mesh.V += factor * delta;
  };
  // Taubin: alternate a shrinking (lambda) and an inflating (mu) Laplacian step.
  for (int it = 0; it < iterations; ++it) {
    laplacian_step(lambda);
    laplacian_step(mu);
  }
  // Volume restoration: offset along area-weighted vertex normals by dV / A.
  for (int it = 0; it < 20; ++it) {
    Vertices n = Vertices::Zero(nv, 3);
    double area = 0.0;
    for (Eigen::Index f = 0; f < mesh.F.rows(); ++f) {
      const Eigen::RowVector3d a = mesh.V.row(mesh.F(f, 0)), b = mesh.V.row(mesh.F(f, 1)),
                               c = mesh.V.row(mesh.F(f, 2));
      const Eigen::RowVector3d fn = (b - a).cross(c - a);  // 2 * area * unit normal
      area += 0.5 * fn.norm();
      for (int k = 0; k < 3; ++k) n.row(mesh.F(f, k)) += fn;
    }
    const double v = enclosed_volume(mesh);
    if (std::abs(v - v0) <= 1e-9 * std::abs(v0) || !(area > 0.0)) break;
    const double offset = (v0 - v) / area;
    for (Eigen::Index i = 0; i < nv; ++i) {
      const double len = n.row(i).norm();
      if (len > 0.0) mesh.V.row(i) += offset * n.row(i) / len;
    }
  }
  return v0;
}

IsosurfaceResult density_isosurface(const DensityGrid& grid, const IsosurfaceOptions& options) {
  validate(grid, options);
  IsosurfaceResult r;
  r.threshold = options.threshold;
  r.smoothing_iterations = options.smoothing_iterations;

  // Solid volume as the optimizer counts it: sum of densities times the element volume.
  double sum = 0.0;
  for (double x : grid.density) sum += std::clamp(x, 0.0, 1.0);
  r.solid_volume = sum * grid.hx * grid.hy * grid.hz;

  r.mesh = march(grid, options.threshold);
  r.notes.push_back(
      "isosurface: marching tetrahedra (Kuhn 6-tetrahedra split) of the piecewise-linear "
      "interpolant of element-centre densities, padded by one layer of void, at threshold " +
      format_number(options.threshold));
  if (options.smoothing_iterations > 0 && r.mesh.F.rows() > 0) {
    smooth_taubin_volume_preserving(r.mesh, options.smoothing_iterations, options.taubin_lambda,
                                    options.taubin_mu);
    r.notes.push_back("isosurface: " + std::to_string(options.smoothing_iterations) +
                      " Taubin lambda|mu passes, volume restored along vertex normals");
  }
  r.triangles = r.mesh.triangle_count();
  r.volume = enclosed_volume(r.mesh);
  if (options.verify && r.mesh.F.rows() > 0) {
    r.check = require_valid_solid(r.mesh, "isosurface", options.check_self_intersections);
    r.closed = true;
  }
  return r;
}

}  // namespace blue::meshes
