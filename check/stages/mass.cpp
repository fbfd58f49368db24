// Stage "mass": mass properties of every body, with the optimized shin mesh (analysis/mass).
//   reads  bodies, materials (densities: their plausibility), environment (gravity), of robot only what the links the parts must span are
//          (robot.joints.*.name, robot.joints.*.a, robot.tool: mass::check_bodies_fit_links), the
//          design file's folder (mesh paths); the shin_mesh stage's mesh
//   writes Run::mass
#include "analysis/mass/bodies.hpp"
#include "analysis/mass/link_fit.hpp"
#include "analysis/materials/material.hpp"
#include "check/design_inputs.hpp"
#include "check/stages/stage.hpp"
#include "core/format.hpp"

namespace blue::check {
namespace {

void stage_mass(Context& ctx, StageRecord& rec) {
  if (!ctx.design.bodies) return skip(rec, "the design has no bodies: section");
  const meshes::TriangleMesh* shin = ctx.results().shin_mesh ? &ctx.results().shin_mesh->mesh : nullptr;
  // The isosurface checked this mesh already (closed: verified): the shin parts take that check.
  const meshes::MeshCheck* shin_check =
      shin && ctx.results().shin_mesh->closed ? &ctx.results().shin_mesh->check.mesh_check : nullptr;
  mass::MassResult m = ctx.options.reuse_mass && ctx.options.reuse && ctx.options.reuse->mass
                           ? *ctx.options.reuse->mass
                           : compute_body_mass_properties(ctx.design, shin, shin_check);
  // The parts must span the links the robot section states (refused otherwise: exit 2).
  if (ctx.design.dynamics)
    for (const std::string& w : mass::check_bodies_fit_links(m, *ctx.design.dynamics)) m.warnings.push_back(w);
  add_checks(ctx.results(), rec, m.checks);
  add_notes(ctx, rec.key, m.notes);
  // Implausible densities (a unit slip by 1000) are warnings here: the masses rest on them.
  for (const auto& [name, mat] : ctx.design.materials) {
    const std::string w = density_plausibility(name, mat.density);
    if (!w.empty()) m.warnings.push_back(w);
  }
  add_notes(ctx, rec.key, m.warnings);
  if (!shin && ctx.design.shin) ctx.note(rec.key, "no optimized shin mesh: the shin's stand-in parts were weighed");
  rec.detail = std::to_string(m.bodies.size()) + " bodies, total " + format_quantity(m.total_mass, "kg", 4) +
               (m.optimized_shin_used ? ", optimized shin mesh used" : "");
  ctx.results().mass = std::move(m);
}

}  // namespace

const Stage kMassStage{"mass", "Mass properties of every body",
                       /*reads=*/{"bodies", "environment", "robot.joints.*.name", "robot.joints.*.a", "robot.joints.*.body", "robot.joints.*.dh", "robot.joints.*.parent", "robot.joints.*.child", "robot.joints.*.origin", "robot.joints.*.axis", "robot.joints.*.type", "robot.base_body", "robot.tool", "materials", "file"}, /*after=*/{"shin_mesh"}, stage_mass,
                       /*writes=*/[](const Run& from, Run& to) { to.mass = from.mass; }};

}  // namespace blue::check
