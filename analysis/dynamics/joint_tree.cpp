// A joint tree in URDF conventions as the serial chain of model.hpp (spec.hpp: chain_of_tree,
// combine_link_inertials).
#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "analysis/design/design_node.hpp"
#include "analysis/dynamics/spec.hpp"
#include "core/input_error.hpp"

namespace blue::dynamics {

namespace {

// R_a: a fixed rotation taking z to the unit axis a (identity for +z, RotX(π) for -z).
Eigen::Matrix3d z_to(const Eigen::Vector3d& a) {
  if (a == Eigen::Vector3d::UnitZ()) return Eigen::Matrix3d::Identity();
  if (a == -Eigen::Vector3d::UnitZ()) return Eigen::Vector3d(1, -1, -1).asDiagonal();
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), a).toRotationMatrix();
}

// RotX(π).
Eigen::Matrix3d rot_x_pi() { return Eigen::Vector3d(1, -1, -1).asDiagonal(); }

Eigen::Isometry3d rotation(const Eigen::Matrix3d& R) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  return X;
}

std::string names_list(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : " ") + n;
  return s;
}

std::string unknown_link(const std::string& field, const std::string& name, const std::vector<std::string>& links) {
  const std::string hint = design::nearest(name, links);
  return field + " = " + name + ": unknown link" + (hint.empty() ? "" : "; did you mean '" + hint + "'?") +
         " (links: " + names_list(links) + ")";
}

}  // namespace

const LinkFrame* RobotSpec::find_link(const std::string& link) const {
  for (const LinkFrame& l : link_frames)
    if (l.link == link) return &l;
  return nullptr;
}

ChainOfTree chain_of_tree(const std::vector<TreeJointSpec>& joints, const std::string& base,
                          const std::string& tool, const Eigen::Vector3d& p_tool, const std::string& where) {
  // Links, and the one joint each child hangs from.
  std::vector<std::string> links;
  auto add_link = [&](const std::string& l) {
    if (std::find(links.begin(), links.end(), l) == links.end()) links.push_back(l);
  };
  std::map<std::string, int> parent_joint;
  for (int j = 0; j < static_cast<int>(joints.size()); ++j) {
    const TreeJointSpec& t = joints[j];
    add_link(t.parent);
    add_link(t.child);
    if (t.parent == t.child) throw InputError(t.where + ": joint " + t.name + ": parent and child are both " + t.child);
    if (parent_joint.count(t.child))
      throw InputError(t.where + ": joint " + t.name + ": link " + t.child + " already hangs from joint " +
                       joints[parent_joint[t.child]].name + " (" + joints[parent_joint[t.child]].where +
                       "); in a tree each link has one parent joint");
    parent_joint[t.child] = j;
  }
  if (std::find(links.begin(), links.end(), base) == links.end())
    throw InputError(where + ": " + unknown_link("robot.base_body", base, links));
  if (std::find(links.begin(), links.end(), tool) == links.end())
    throw InputError(where + ": " + unknown_link("robot.tool", tool, links));
  if (base == tool) throw InputError(where + ": robot.tool = " + tool + ": must differ from robot.base_body");
  // No loops: from every link the parents lead to one root.
  for (const std::string& l : links) {
    std::string at = l;
    for (std::size_t steps = 0; parent_joint.count(at); ++steps) {
      if (steps > links.size())
        throw InputError(joints[parent_joint[l]].where + ": the joints form a loop through link " + l);
      at = joints[parent_joint[at]].parent;
    }
  }
  // The path base -> tool: up from each end to the common ancestor.
  auto ancestors = [&](const std::string& l) {
    std::vector<std::string> up{l};
    while (parent_joint.count(up.back())) up.push_back(joints[parent_joint[up.back()]].parent);
    return up;
  };
  const std::vector<std::string> from_base = ancestors(base), from_tool = ancestors(tool);
  std::string common;
  for (const std::string& l : from_base)
    if (std::find(from_tool.begin(), from_tool.end(), l) != from_tool.end()) {
      common = l;
      break;
    }
  if (common.empty())
    throw InputError(where + ": robot.tool = " + tool + ": not connected to robot.base_body " + base +
                     " (they are in separate trees: " + from_base.back() + " and " + from_tool.back() + ")");
  // Steps (joint index, forward?) along the path.
  std::vector<std::pair<int, bool>> steps;
  for (const std::string& l : from_base) {
    if (l == common) break;
    steps.emplace_back(parent_joint[l], false);  // child -> parent
  }
  std::vector<std::pair<int, bool>> down;
  for (const std::string& l : from_tool) {
    if (l == common) break;
    down.emplace_back(parent_joint[l], true);  // parent -> child
  }
  steps.insert(steps.end(), down.rbegin(), down.rend());

  ChainOfTree out;
  std::set<int> path_joints;
  int body = 0;
  out.link_frames.push_back(LinkFrame{base, 0, Eigen::Isometry3d::Identity()});
  Eigen::Isometry3d S = Eigen::Isometry3d::Identity();  // URDF frame of the current link in its chain frame
  for (const auto& [j, forward] : steps) {
    const TreeJointSpec& t = joints[j];
    path_joints.insert(j);
    const std::string next = forward ? t.child : t.parent;
    if (t.type == "fixed") {
      S = forward ? S * t.origin : S * t.origin.inverse();
      out.link_frames.push_back(LinkFrame{next, body, S});
      continue;
    }
    const Eigen::Matrix3d Ra = z_to(t.axis);
    JointSpec js;
    js.name = t.name;
    js.body = next;
    js.lower = t.lower;
    js.upper = t.upper;
    js.reversed = !forward;
    if (forward) {
      js.dh = placed_link(S * t.origin * rotation(Ra));  // P = S O R_a
      S = rotation(Ra.transpose());                      // X_LU(child) = R_aᵀ
    } else {
      const Eigen::Matrix3d Rm = Ra * rot_x_pi();        // R_-: z to -a
      js.dh = placed_link(S * rotation(Rm));             // P = S R_-
      S = rotation(Rm.transpose()) * t.origin.inverse();  // X_LU(parent) = R_-ᵀ O⁻¹
    }
    ++body;
    out.joints.push_back(js);
    out.link_frames.push_back(LinkFrame{next, body, S});
  }
  if (out.joints.empty())
    throw InputError(where + ": the path from robot.base_body " + base + " to robot.tool " + tool +
                     " has no movable joint");
  // The tool frame: the tool link is the path's last link, on the last chain body.
  out.X_nT = S * Eigen::Translation3d(p_tool);
  // Links off the path: merged through fixed joints, refused through movable ones.
  for (bool grew = true; grew;) {
    grew = false;
    for (int j = 0; j < static_cast<int>(joints.size()); ++j) {
      if (path_joints.count(j)) continue;
      const TreeJointSpec& t = joints[j];
      auto frame_of = [&](const std::string& l) -> const LinkFrame* {
        for (const LinkFrame& f : out.link_frames)
          if (f.link == l) return &f;
        return nullptr;
      };
      const LinkFrame* p = frame_of(t.parent);
      const LinkFrame* c = frame_of(t.child);
      if ((p != nullptr) == (c != nullptr)) continue;  // not yet reached (or both, impossible in a tree)
      const std::string& off = p ? t.child : t.parent;
      if (t.type != "fixed")
        throw InputError(t.where + ": joint " + t.name + " (" + t.type + ") moves link " + off +
                         ", which is not on the chain from robot.base_body " + base + " to robot.tool " + tool +
                         ": the dynamics model is that chain; make the joint type: fixed (its link is then merged "
                         "into " + (p ? t.parent : t.child) + ") or leave the link out");
      const LinkFrame f = p ? LinkFrame{off, p->chain_body, p->X_LU * t.origin}
                            : LinkFrame{off, c->chain_body, c->X_LU * t.origin.inverse()};
      out.link_frames.push_back(f);
      path_joints.insert(j);
      grew = true;
    }
  }
  // Links in another tree than the base's.
  for (const std::string& l : links) {
    bool found = false;
    for (const LinkFrame& f : out.link_frames) found = found || f.link == l;
    if (!found)
      throw InputError(where + ": link " + l + " is not connected to robot.base_body " + base);
  }
  return out;
}

std::vector<Inertial> combine_link_inertials(const RobotSpec& robot, const std::vector<NamedInertial>& by_link,
                                             const std::string& what) {
  const int n = static_cast<int>(robot.joints.size());
  std::vector<std::vector<Inertial>> parts(n + 1);
  std::vector<std::string> names;
  for (const LinkFrame& f : robot.link_frames) names.push_back(f.link);
  for (const NamedInertial& ni : by_link) {
    const LinkFrame* f = robot.find_link(ni.body);
    if (!f) {
      const std::string hint = design::nearest(ni.body, names);
      throw InputError(what + ": body " + ni.body + " is not a link of the chain" +
                       (hint.empty() ? "" : "; did you mean '" + hint + "'?") + " (links: " + names_list(names) + ")");
    }
    // Carried into the chain body's link frame.
    Inertial c;
    c.mass = ni.inertial.mass;
    c.p_LLcm_L = f->X_LU * ni.inertial.p_LLcm_L;
    c.I_LLcm_L = f->X_LU.linear() * ni.inertial.I_LLcm_L * f->X_LU.linear().transpose();
    parts[f->chain_body].push_back(c);
  }
  std::vector<Inertial> out(n + 1);
  for (int k = 0; k <= n; ++k) {
    Inertial& o = out[k];
    o.mass = 0;
    o.p_LLcm_L.setZero();
    o.I_LLcm_L.setZero();
    for (const Inertial& p : parts[k]) o.mass += p.mass, o.p_LLcm_L += p.mass * p.p_LLcm_L;
    if (o.mass > 0) o.p_LLcm_L /= o.mass;
    // Parallel axes about the combined centre of mass: I = Σ R I_i Rᵀ + m_i (|d|² 1 - d dᵀ).
    for (const Inertial& p : parts[k]) {
      const Eigen::Vector3d d = p.p_LLcm_L - o.p_LLcm_L;
      o.I_LLcm_L += p.I_LLcm_L + p.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    o.I_LLcm_L = 0.5 * (o.I_LLcm_L + o.I_LLcm_L.transpose());
  }
  return out;
}

}  // namespace blue::dynamics
