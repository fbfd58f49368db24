// Constrained Delaunay triangulation of a polygon with holes, domains marked by nesting level
// (the method of CGAL's 2D Triangulation manual, "Triangulating a Polygonal Domain").
#include "meshes/cgal/polygon_triangulation.hpp"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cmath>
#include <list>
#include <map>
#include <string>

#include "core/input_error.hpp"

namespace blue::meshes {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
struct FaceInfo {
  int nesting_level = -1;
  bool in_domain() const { return nesting_level % 2 == 1; }
};
using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K>;
using Fb = CGAL::Constrained_triangulation_face_base_2<K, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, CGAL::No_constraint_intersection_tag>;

// Flood-fills nesting levels across constrained edges, starting from the infinite face.
void mark_domains(CDT& ct, CDT::Face_handle start, int index, std::list<CDT::Edge>& border) {
  if (start->info().nesting_level != -1) return;
  std::list<CDT::Face_handle> queue{start};
  while (!queue.empty()) {
    CDT::Face_handle fh = queue.front();
    queue.pop_front();
    if (fh->info().nesting_level != -1) continue;
    fh->info().nesting_level = index;
    for (int i = 0; i < 3; i++) {
      CDT::Edge e(fh, i);
      CDT::Face_handle n = fh->neighbor(i);
      if (n->info().nesting_level == -1) {
        if (ct.is_constrained(e)) border.push_back(e);
        else queue.push_back(n);
      }
    }
  }
}

}  // namespace

std::vector<std::array<int, 3>> triangulate_polygon_with_holes(
    const std::vector<std::vector<Eigen::Vector2d>>& loops) {
  if (loops.empty()) throw InputError("polygon: no outline given");
  CDT cdt;
  int next = 0;
  std::size_t expected_vertices = 0;
  try {
    for (std::size_t l = 0; l < loops.size(); ++l) {
      const auto& loop = loops[l];
      if (loop.size() < 3)
        throw InputError("polygon loop " + std::to_string(l) + ": " + std::to_string(loop.size()) + " points, needs >= 3");
      std::vector<CDT::Vertex_handle> vh;
      for (const auto& p : loop) {
        if (!p.allFinite()) throw InputError("polygon loop " + std::to_string(l) + ": non-finite point");
        auto v = cdt.insert(K::Point_2(p.x(), p.y()));
        ++expected_vertices;
        if (cdt.number_of_vertices() != expected_vertices)
          throw InputError("polygon loop " + std::to_string(l) + ": repeated point (" + std::to_string(p.x()) + ", " +
                           std::to_string(p.y()) + ")");
        v->info() = next++;
        vh.push_back(v);
      }
      for (std::size_t i = 0; i < vh.size(); ++i) cdt.insert_constraint(vh[i], vh[(i + 1) % vh.size()]);
    }
  } catch (const InputError&) {
    throw;
  } catch (const std::exception&) {  // CGAL's Intersection_of_constraints_exception
    throw InputError("polygon: outline and holes cross or touch each other (or themselves)");
  }
  if (cdt.number_of_vertices() != expected_vertices)
    throw InputError("polygon: a constraint passes through another loop's point (loops touch)");

  // Nesting levels: 0 outside, 1 inside the outline, 2 inside a hole, ...
  for (CDT::Face_handle f : cdt.all_face_handles()) f->info().nesting_level = -1;
  std::list<CDT::Edge> border;
  mark_domains(cdt, cdt.infinite_face(), 0, border);
  while (!border.empty()) {
    CDT::Edge e = border.front();
    border.pop_front();
    CDT::Face_handle n = e.first->neighbor(e.second);
    if (n->info().nesting_level == -1) mark_domains(cdt, n, e.first->info().nesting_level + 1, border);
  }
  std::vector<std::array<int, 3>> tris;
  for (CDT::Face_handle f : cdt.finite_face_handles())
    if (f->info().in_domain())  // CGAL faces are counter-clockwise
      tris.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  return tris;
}

}  // namespace blue::meshes
