// Stage "shin_mesh": the shin's closed surface (meshes/isosurface), written as shin.stl by
// write_artifacts().
//   reads  the topopt stage's density field
//   writes Run::shin_mesh
#include <algorithm>

#include "check/stages/stage.hpp"
#include "core/format.hpp"
#include "meshes/isosurface/density_isosurface.hpp"

namespace blue::check {
namespace {

void stage_shin_mesh(Context& ctx, StageRecord& rec) {
  if (!ctx.results().topopt) return skip(rec, "no topology-optimization result");
  const topopt::SimpResult& t = *ctx.results().topopt;
  meshes::DensityGrid grid;
  grid.nelx = t.grid.nelx;
  grid.nely = t.grid.nely;
  grid.hx = grid.hy = t.grid.h;
  if (t.grid.is3d()) {
    grid.nelz = t.grid.nelz;
    grid.hz = t.grid.h;
  } else {  // a 2D plate: one element layer through the plate thickness
    grid.nelz = 1;
    grid.hz = t.thickness;
  }
  grid.density = topopt::densities_xyz(t.grid, t.xPhys);
  for (double& v : grid.density) v = std::clamp(v, 0.0, 1.0);
  meshes::IsosurfaceResult iso = ctx.options.reuse && ctx.options.reuse->shin_mesh
                                     ? *ctx.options.reuse->shin_mesh
                                     : meshes::density_isosurface(grid, meshes::IsosurfaceOptions{});
  if (!t.grid.is3d())
    ctx.note(rec.key, "the 2D density field is extruded through the plate thickness (" +
                          format_quantity(t.thickness * 1e3, "mm") + ") before the isosurface");
  add_notes(ctx, rec.key, iso.notes);
  rec.detail = std::to_string(iso.triangles) + " triangles, " + (iso.closed ? "closed" : "NOT closed") +
               ", volume " + format_quantity(iso.volume * 1e9, "mm³", 4);
  ctx.results().shin_mesh = std::move(iso);
}

}  // namespace

const Stage kShinMeshStage{"shin_mesh", "Shin surface mesh (shin.stl)",
                           /*reads=*/{}, /*after=*/{"topopt"}, stage_shin_mesh,
                           /*writes=*/[](const Run& from, Run& to) { to.shin_mesh = from.shin_mesh; }};

}  // namespace blue::check
