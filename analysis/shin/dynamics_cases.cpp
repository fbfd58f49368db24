// The shin's `from: dynamics` load cases: see dynamics_cases.hpp.
#include "analysis/shin/dynamics_cases.hpp"

#include <cstdio>

#include "analysis/loads/stance_loads.hpp"
#include "core/format.hpp"
#include "meshes/io/read_mesh.hpp"

namespace blue::analysis {

std::optional<DomainPose> stance_shin_pose(const mass::BodiesSpec& bodies) {
  for (const mass::BodySpec& b : bodies.links) {
    if (b.frame != 0) continue;
    for (const mass::PartSpec& p : b.parts) {
      if (!p.optimized_shin) continue;
      // As the mass stage places the mesh: its coordinates times the unit's metres, then the pose.
      const double scale = meshes::metres_per_unit(meshes::parse_length_unit(p.optimized_units, p.where));
      return DomainPose{p.optimized_pose, scale, p.where};
    }
  }
  return std::nullopt;
}

void fill_dynamics_cases(ShinSpec& spec, const dynamics::Model* model,
                         const std::vector<dynamics::TrajectoryRun>& runs, const mass::BodiesSpec* bodies,
                         std::vector<std::string>& sources, std::vector<std::string>& notes) {
  std::map<std::string, Check::GoverningLoad> governing;
  fill_dynamics_cases(spec, model, runs, StanceMotions{}, bodies, sources, notes, governing);
}

void fill_dynamics_cases(ShinSpec& spec, const dynamics::Model* model,
                         const std::vector<dynamics::TrajectoryRun>& runs, const StanceMotions& stance,
                         const mass::BodiesSpec* bodies, std::vector<std::string>& sources,
                         std::vector<std::string>& notes, std::map<std::string, Check::GoverningLoad>& governing) {
  const bool on_motions = stance.motions && !stance.motions->empty() && stance.foot >= 0;
  if (spec.dynamics_cases.empty()) return;
  const auto names = [&] {
    std::string t;
    for (const ShinLoadCase& c : spec.dynamics_cases) t += (t.empty() ? "'" : ", '") + c.name + "'";
    return t;
  };
  if (!model || (runs.empty() && !on_motions))
    return notes.push_back("shin load cases " + names() + " (from: dynamics) not checked: no dynamics result");
  const std::optional<DomainPose> pose = bodies ? stance_shin_pose(*bodies) : std::nullopt;
  if (!pose)
    return notes.push_back("shin load cases " + names() +
                           " (from: dynamics) not checked: no part of the base body (frame 0) has "
                           "`optimized_shin: true`, so the shin's place in the stance leg is unknown");
  for (const ShinLoadCase& dc : spec.dynamics_cases) {
    const ShinHole& hole = dc.hole == "upper" ? spec.upper_hole : spec.lower_hole;
    const Eigen::Vector3d hole_D = Eigen::Vector3d(hole.x, hole.y, spec.thickness / 2) * pose->scale;
    const std::vector<loads::HoleLoad> hl =
        on_motions ? loads::stance_hole_loads_from_motions(*model, *stance.motions, stance.foot, stance.p_foot_0,
                                                          stance.root_frame, pose->X_0D, hole_D, stance.knee_capacity,
                                                          dc.name)
                   : loads::stance_hole_loads(*model, runs, pose->X_0D, hole_D, dc.name);
    if (on_motions && hl.empty())
      notes.push_back("shin load case '" + dc.name + "' (from: dynamics) not checked: no motion has the stance shin's "
                      "foot on the ground");
    for (const loads::HoleLoad& h : hl) {
      ShinLoadCase c = dc;
      c.name = h.name;
      const double f = h.force.norm();
      c.force = f;
      if (f > 0) {
        c.direction_x = h.force.x() / f;
        c.direction_y = h.force.y() / f;
        c.direction_z = h.force.z() / f;
      }
      c.moment = h.moment.z();
      spec.load_cases.push_back(c);
      char buf[200];
      if (on_motions) {
        std::snprintf(buf, sizeof buf, "dynamics: %s, motion %s at t = %.3f s", h.description.c_str(),
                      h.trajectory.c_str(), h.time);
        Check::GoverningLoad g;
        g.demand = h.knee_demand;
        g.capacity = h.knee_capacity;
        g.capped = h.scale < 1.0;
        g.motion = h.trajectory;
        g.phase = h.phase;
        g.time = h.time;
        for (const dynamics::MotionResult& m : *stance.motions)
          if (m.name == h.trajectory && h.phase >= 0 && static_cast<std::size_t>(h.phase) < m.phases.size())
            g.phase_contacts = m.phases[static_cast<std::size_t>(h.phase)].contacts;
        g.stance_model = dynamics::to_string(dynamics::ContactKind::point);
        for (const dynamics::MotionResult& m : *stance.motions)
          if (m.name == h.trajectory && static_cast<std::size_t>(stance.foot) < m.foot_kinds.size())
            g.stance_model = dynamics::to_string(m.foot_kinds[static_cast<std::size_t>(stance.foot)]);
        governing[c.name] = g;
      } else {
        std::snprintf(buf, sizeof buf, "dynamics: %s, trajectory %s at t = %.3f s", h.description.c_str(),
                      h.trajectory.c_str(), h.time);
      }
      sources.push_back(buf);
      std::snprintf(buf, sizeof buf, "; out-of-plane moments M_x = %.3g, M_y = %.3g N*m are not applied", h.moment.x(),
                    h.moment.y());
      notes.push_back("shin load case '" + c.name + "' (" + sources.back() + "): force " + format_quantity(f, "N", 4) +
                      " (" + format_number(c.direction_x, 3) + ", " + format_number(c.direction_y, 3) + ", " +
                      format_number(c.direction_z, 3) + ") and moment " + format_quantity(c.moment, "N*m", 4) +
                      " about z at the " + dc.hole + " hole" + buf);
    }
  }
  if (on_motions)
    notes.push_back("the `from: dynamics` shin cases are the ground's wrench on the stance foot in the design's motions "
                    "(contact inverse dynamics on the robot's own feet), capped at what the knee actuator delivers (" +
                    format_quantity(stance.knee_capacity, "N*m", 4) +
                    "), moved to the hole through the rigid foot piece; they are checked, not optimized for (the "
                    "optimization runs before the dynamics, which needs the shin's mass)");
  else
    notes.push_back("the `from: dynamics` shin cases are the ground's wrench on the fixed stance foot along each "
                    "trajectory's reference motion (Newton-Euler of the moving bodies), moved to the hole through the "
                    "rigid foot piece; they are checked, not optimized for (the optimization runs before the "
                    "dynamics, which needs the shin's mass)");
}

}  // namespace blue::analysis
