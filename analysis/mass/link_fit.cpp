#include "analysis/mass/link_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "analysis/dynamics/spec.hpp"
#include "core/format.hpp"
#include "core/input_error.hpp"

namespace blue::mass {
namespace {
}  // namespace

std::vector<std::string> check_bodies_fit_links(const MassResult& mass, const dynamics::DynamicsSpec& spec,
                                                const LinkFitOptions& o) {
  std::vector<std::string> warnings;
  const auto& joints = spec.robot.joints;
  for (const BodyResult& b : mass.bodies) {
    if (b.frame < 0 || b.frame > static_cast<int>(joints.size()) || b.parts.empty()) continue;
    // The link: the next joint's axis (a of frame i), or the tool point for the last body.
    const bool last = b.frame == static_cast<int>(joints.size());
    const double L = last ? spec.robot.p_tool.x() : joints[b.frame].dh.a;
    const std::string link = last ? "robot.tool (" + spec.robot.tool_name + ", x = " + (format_g(L * 1e3) + " mm") + ")"
                                  : "robot.joints[" + std::to_string(b.frame) + "] " + joints[b.frame].name +
                                        ", a = " + (format_g(L * 1e3) + " mm");
    if (!(L > 1e-3)) continue;  // no length along x to fit (an axis offset along z only)
    double xmax = -INFINITY, xmin = INFINITY;
    const PartResult* far = &b.parts.front();
    const PartResult* near = &b.parts.front();
    for (const PartResult& p : b.parts) {
      if (p.bounds_L.isEmpty()) continue;
      if (p.bounds_L.max().x() > xmax) {
        xmax = p.bounds_L.max().x();
        far = &p;
      }
      if (p.bounds_L.min().x() < xmin) {
        xmin = p.bounds_L.min().x();
        near = &p;
      }
    }
    if (!std::isfinite(xmax)) continue;
    const double reach = std::max(o.reach_floor, o.reach_fraction * L);
    const double over = std::max(o.overhang_floor, o.overhang_fraction * L);
    const std::string body = "bodies: " + b.name;
    const std::string hint = "; write the parts' poses from robot.dimensions (e.g. `femur - 40 mm`) so that they "
                             "follow the link";
    if (xmax < L - reach)
      throw InputError(far->where + ": " + body + ": its parts reach x = " + (format_g(xmax * 1e3) + " mm") + " in the link frame, but its link is " +
                       (format_g(L * 1e3) + " mm") + " long (" + link + "): the body stops " + (format_g((L - xmax) * 1e3) + " mm") +
                       " short of the joint it carries" + hint);
    if (xmax > L + over)
      throw InputError(far->where + ": " + body + ": part '" + far->name + "' reaches x = " + (format_g(xmax * 1e3) + " mm") +
                       ", more than " + (format_g(over * 1e3) + " mm") + " past the end of its link (" + link + ")" + hint);
    if (xmin < -over)
      throw InputError(near->where + ": " + body + ": part '" + near->name + "' reaches x = " + (format_g(xmin * 1e3) + " mm") +
                       ", more than " + (format_g(over * 1e3) + " mm") + " behind the joint that moves the body (" + link + ")" + hint);
    if (xmax < L - reach / 2)
      warnings.push_back(body + ": its parts span x = " + (format_g(xmin * 1e3) + " mm") + " to " + (format_g(xmax * 1e3) + " mm") + " for a link of " + (format_g(L * 1e3) + " mm") +
                         " (" + link + "): check that they follow the link");
  }
  return warnings;
}

}  // namespace blue::mass
