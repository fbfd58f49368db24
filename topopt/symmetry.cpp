#include "topopt/symmetry.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

#include "core/input_error.hpp"

namespace blue::topopt {

namespace {

const char* const kNelName[3] = {"nelx", "nely", "nelz"};

int count_along(const Grid& g, int axis) { return axis == 0 ? g.nelx : (axis == 1 ? g.nely : g.nelz); }

std::string mm_point(const Eigen::Vector3d& p, bool three) {
  char b[128];
  if (three)
    std::snprintf(b, sizeof b, "(%.6g, %.6g, %.6g) mm", p.x() * 1e3, p.y() * 1e3, p.z() * 1e3);
  else
    std::snprintf(b, sizeof b, "(%.6g, %.6g) mm", p.x() * 1e3, p.y() * 1e3);
  return b;
}

std::string newtons(const Eigen::Vector3d& f, bool three) {
  char b[128];
  if (three)
    std::snprintf(b, sizeof b, "(%.6g, %.6g, %.6g) N", f.x(), f.y(), f.z());
  else
    std::snprintf(b, sizeof b, "(%.6g, %.6g) N", f.x(), f.y());
  return b;
}

std::string plane_text(const Grid& g, int axis) {
  char b[128];
  std::snprintf(b, sizeof b, "the plane %s = %.6g mm (--symmetry %s)", axis_name(axis),
                g.extent()[axis] / 2 * 1e3, axis_name(axis));
  return b;
}

// Node / element index triples of the full grid.
struct Ijk {
  int i, j, k;
};

Ijk mirror_node(const Grid& g, int axis, Ijk n) {
  if (axis == 0) n.i = g.nelx - n.i;
  else if (axis == 1) n.j = g.nely - n.j;
  else n.k = g.nelz - n.k;
  return n;
}

Ijk mirror_element(const Grid& g, int axis, Ijk e) {
  if (axis == 0) e.i = g.nelx - 1 - e.i;
  else if (axis == 1) e.j = g.nely - 1 - e.j;
  else e.k = g.nelz - 1 - e.k;
  return e;
}

const char* components(bool x, bool y, bool z, bool three) {
  static thread_local std::string s;
  s.clear();
  if (x) s += "x";
  if (y) s += s.empty() ? "y" : ", y";
  if (three && z) s += s.empty() ? "z" : ", z";
  return s.c_str();
}

const char* state_name(signed char s) { return s > 0 ? "passive solid" : (s < 0 ? "passive void" : "design"); }

// Source index of full-grid element index `i` along an axis with `n` half elements.
int fold(int i, int n, bool mirrored) { return mirrored && i >= n ? 2 * n - 1 - i : i; }

template <class Get, class Put>
void unfold_loop(const Grid& g, const Get& get, const Put& put) {
  const Grid f = g.unfolded();
  const int nz = f.is3d() ? f.nelz : 1;
  for (int k = 0; k < nz; ++k)
    for (int i = 0; i < f.nelx; ++i)
      for (int j = 0; j < f.nely; ++j) {
        const std::int64_t src = g.element(fold(i, g.nelx, g.mirror[0]), fold(j, g.nely, g.mirror[1]),
                                           f.is3d() ? fold(k, g.nelz, g.mirror[2]) : 0);
        put(f.element(i, j, k), get(src));
      }
}

}  // namespace

const char* axis_name(int axis) {
  switch (axis) {
    case 0: return "x";
    case 1: return "y";
    case 2: return "z";
  }
  return "?";
}

std::vector<int> parse_symmetry_axes(const std::vector<std::string>& values, bool three_d) {
  std::vector<int> axes;
  for (const std::string& v : values) {
    std::size_t start = 0;
    for (;;) {
      const std::size_t comma = v.find(',', start);
      std::string t = v.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      t.erase(std::remove_if(t.begin(), t.end(), [](unsigned char c) { return std::isspace(c); }), t.end());
      std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      int a = -1;
      if (t == "x") a = 0;
      else if (t == "y") a = 1;
      else if (t == "z") a = 2;
      if (a < 0)
        throw InputError("--symmetry = " + v + ": '" + t + "' is not an axis; give x, y" +
                         (three_d ? ", z" : "") + " or a comma list (--symmetry x,z)");
      if (a == 2 && !three_d)
        throw InputError("--symmetry = " + v + ": a 2D problem has no z axis; give x or y");
      axes.push_back(a);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  std::sort(axes.begin(), axes.end());
  axes.erase(std::unique(axes.begin(), axes.end()), axes.end());
  return axes;
}

void check_mirror_symmetry(const Problem& full, int axis) {
  const Grid& g = full.grid;
  const bool three = g.is3d();
  if (g.mirrored()) throw InputError("check_mirror_symmetry: the problem's grid is already a symmetric half");
  if (axis < 0 || axis >= g.dim())
    throw InputError(std::string("--symmetry ") + axis_name(axis) + ": a " + (three ? "3D" : "2D") +
                     " grid has no such axis");
  const int d = g.dim();
  const int kmax = three ? g.nelz : 0;
  const std::string plane = plane_text(g, axis);

  // Supports: every component a support holds at a node must be held at the mirror node.
  const std::vector<char> fixed = fixed_dofs(full);
  for (const Support& s : full.supports) {
    const bool hold[3] = {s.fix_x, s.fix_y, three && s.fix_z};
    for (std::int64_t n : select_nodes(g, s.nodes)) {
      const Eigen::Vector3d p = g.node_position(n);
      const Ijk q{static_cast<int>(std::lround(p.x() / g.h)), static_cast<int>(std::lround(p.y() / g.h)),
                  static_cast<int>(std::lround(p.z() / g.h))};
      const Ijk m = mirror_node(g, axis, q);
      const std::int64_t nm = g.node(m.i, m.j, m.k);
      bool missing[3] = {false, false, false};
      bool any = false;
      for (int a = 0; a < d; ++a)
        if (hold[a] && !fixed[static_cast<std::size_t>(d * nm + a)]) missing[a] = any = true;
      if (any)
        throw InputError("support on " + describe(s.nodes) + " is not mirror-symmetric about " + plane +
                         ": it holds node " + mm_point(p, three) + " in " +
                         components(hold[0], hold[1], hold[2], three) + ", but no support holds the mirror node " +
                         mm_point(g.node_position(nm), three) + " in " +
                         components(missing[0], missing[1], missing[2], three) +
                         "; drop --symmetry or make the supports symmetric");
    }
  }

  // Loads: F(mirror node) = reflection of F(node), per load case.
  const Eigen::MatrixXd F = load_matrix(full);
  for (Eigen::Index l = 0; l < F.cols(); ++l) {
    const double tol = 1e-9 * std::max(F.col(l).cwiseAbs().maxCoeff(), 1e-300);
    for (int k = 0; k <= kmax; ++k)
      for (int i = 0; i <= g.nelx; ++i)
        for (int j = 0; j <= g.nely; ++j) {
          const Ijk m = mirror_node(g, axis, Ijk{i, j, k});
          const std::int64_t n = g.node(i, j, k), nm = g.node(m.i, m.j, m.k);
          Eigen::Vector3d f = Eigen::Vector3d::Zero(), fm = Eigen::Vector3d::Zero();
          for (int a = 0; a < d; ++a) {
            f[a] = F(d * n + a, l);
            fm[a] = F(d * nm + a, l);
          }
          Eigen::Vector3d expect = f;
          expect[axis] = -expect[axis];
          if ((fm - expect).cwiseAbs().maxCoeff() <= tol) continue;
          // Name a load of this case that acts on one of the two nodes.
          const LoadCase& lc = full.load_cases[static_cast<std::size_t>(l)];
          std::string which;
          for (const Load& ld : lc.loads) {
            const std::vector<std::int64_t> sel = select_nodes(g, ld.nodes);
            if (std::binary_search(sel.begin(), sel.end(), n) || std::binary_search(sel.begin(), sel.end(), nm)) {
              which = "load on " + describe(ld.nodes);
              break;
            }
          }
          throw InputError("load case " + std::to_string(l) + (lc.name.empty() ? "" : " '" + lc.name + "'") + ": " +
                           (which.empty() ? std::string("its loads are") : which + " is") +
                           " not mirror-symmetric about " + plane + ": the force at node " +
                           mm_point(g.node_position(n), three) + " is " + newtons(f, three) +
                           ", at the mirror node " + mm_point(g.node_position(nm), three) + " it is " +
                           newtons(fm, three) + " (symmetry needs " + newtons(expect, three) +
                           "); drop --symmetry or make the loads symmetric");
        }
  }

  // Passive regions: an element and its mirror have the same state.
  if (!full.passive.empty()) {
    const std::vector<signed char> st = passive_elements(full);
    const int nz = three ? g.nelz : 1;
    for (int k = 0; k < nz; ++k)
      for (int i = 0; i < g.nelx; ++i)
        for (int j = 0; j < g.nely; ++j) {
          const Ijk m = mirror_element(g, axis, Ijk{i, j, k});
          const std::int64_t e = g.element(i, j, k), em = g.element(m.i, m.j, three ? m.k : 0);
          if (st[static_cast<std::size_t>(e)] == st[static_cast<std::size_t>(em)]) continue;
          // Name the last shape that holds either element (the one that decides its state).
          std::string which;
          for (std::size_t s = full.passive.size(); s-- > 0;) {
            Problem one = full;
            one.passive = {full.passive[s]};
            const std::vector<signed char> so = passive_elements(one);
            if (so[static_cast<std::size_t>(e)] != 0 || so[static_cast<std::size_t>(em)] != 0) {
              which = "passive[" + std::to_string(s) + "]" +
                      (full.passive[s].name.empty() ? std::string() : " '" + full.passive[s].name + "'");
              break;
            }
          }
          throw InputError((which.empty() ? std::string("the passive regions") : which) +
                           " not mirror-symmetric about " + plane + ": the element at " +
                           mm_point(g.element_centre(e), three) + " is " + state_name(st[static_cast<std::size_t>(e)]) +
                           ", its mirror at " + mm_point(g.element_centre(em), three) + " is " +
                           state_name(st[static_cast<std::size_t>(em)]) +
                           "; drop --symmetry or make the passive shapes symmetric");
        }
  }
}

Problem halve_by_symmetry(const Problem& full, const std::vector<int>& axes) {
  const Grid& g0 = full.grid;
  if (g0.mirrored()) throw InputError("--symmetry: the problem '" + full.name + "' is already a symmetric half");
  Problem half = full;
  for (int a : axes) {
    if (a < 0 || a > 2) throw InputError("--symmetry: axis " + std::to_string(a) + " is not 0 (x), 1 (y) or 2 (z)");
    if (a == 2 && !g0.is3d()) throw InputError("--symmetry z: a 2D problem has no z axis; give x or y");
    const int n = count_along(g0, a);
    if (n % 2 != 0 || n < 2)
      throw InputError(std::string("--symmetry ") + axis_name(a) + ": " + kNelName[a] + " = " + std::to_string(n) +
                       " is odd; the mirror plane is the mid-plane " + axis_name(a) +
                       " = " + kNelName[a] + " h / 2, which needs an even element count along " + axis_name(a));
  }
  validate(full);
  for (int a : axes) check_mirror_symmetry(full, a);
  for (int a : axes) {
    half.grid.mirror[static_cast<std::size_t>(a)] = true;
    if (a == 0) half.grid.nelx /= 2;
    if (a == 1) half.grid.nely /= 2;
    if (a == 2) half.grid.nelz /= 2;
    char b[256];
    std::snprintf(b, sizeof b,
                  "symmetry %s: solved on 0 <= %s <= %.6g mm with a roller (u%s = 0) on the mid-plane and halved "
                  "forces on it; results mirrored to the full structure",
                  axis_name(a), axis_name(a), g0.extent()[a] / 2 * 1e3, axis_name(a));
    half.notes.push_back(b);
  }
  return half;
}

std::vector<int> symmetry_axes(const Grid& g) {
  std::vector<int> a;
  for (int q = 0; q < 3; ++q)
    if (g.mirror[static_cast<std::size_t>(q)] && (q < 2 || g.is3d())) a.push_back(q);
  return a;
}

double symmetry_factor(const Grid& g) { return std::ldexp(1.0, static_cast<int>(symmetry_axes(g).size())); }

Eigen::VectorXd unfold_elements(const Grid& g, const Eigen::VectorXd& v) {
  if (v.size() != g.element_count())
    throw InputError("unfold_elements: " + std::to_string(v.size()) + " values for " +
                     std::to_string(g.element_count()) + " elements");
  if (!g.mirrored()) return v;
  Eigen::VectorXd out(g.unfolded().element_count());
  unfold_loop(g, [&](std::int64_t s) { return v[s]; }, [&](std::int64_t d, double x) { out[d] = x; });
  return out;
}

std::vector<signed char> unfold_elements(const Grid& g, const std::vector<signed char>& v) {
  if (static_cast<std::int64_t>(v.size()) != g.element_count())
    throw InputError("unfold_elements: " + std::to_string(v.size()) + " values for " +
                     std::to_string(g.element_count()) + " elements");
  if (!g.mirrored()) return v;
  std::vector<signed char> out(static_cast<std::size_t>(g.unfolded().element_count()));
  unfold_loop(g, [&](std::int64_t s) { return v[static_cast<std::size_t>(s)]; },
              [&](std::int64_t d, signed char x) { out[static_cast<std::size_t>(d)] = x; });
  return out;
}

SimpResult unfold_result(const SimpResult& half) {
  if (!half.grid.mirrored()) return half;
  const double f = symmetry_factor(half.grid);
  SimpResult r = half;
  r.grid = half.grid.unfolded();
  r.xPhys = unfold_elements(half.grid, half.xPhys);
  if (!half.passive.empty()) r.passive = unfold_elements(half.grid, half.passive);
  r.compliance = half.compliance * f;
  for (IterationRecord& it : r.history) it.compliance *= f;
  r.solid_volume = half.solid_volume * f;
  r.volume_fraction = r.xPhys.size() ? r.xPhys.mean() : half.volume_fraction;
  std::string axes;
  for (int a : symmetry_axes(half.grid)) axes += std::string(axes.empty() ? "" : ", ") + axis_name(a);
  char b[256];
  std::snprintf(b, sizeof b,
                "symmetry planes %s: %lld of %lld elements solved; compliance and solid volume are the full "
                "structure's (x %g)",
                axes.c_str(), static_cast<long long>(half.grid.element_count()),
                static_cast<long long>(r.grid.element_count()), f);
  r.notes.push_back(b);
  return r;
}

}  // namespace blue::topopt
