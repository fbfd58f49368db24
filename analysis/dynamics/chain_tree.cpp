#include "analysis/dynamics/chain_tree.hpp"

#include <sstream>

#include "core/input_error.hpp"

namespace blue::dynamics {

namespace {

std::string chain_body_name(const Model& chain, int k) { return k == 0 ? chain.base_name : chain.body_names[k - 1]; }

// The inertial `in` (in link frame L) expressed in a frame B with X_BL = pose of L in B.
Inertial carried(const Inertial& in, const Eigen::Isometry3d& X_BL) {
  Inertial out;
  out.mass = in.mass;
  out.p_LLcm_L = X_BL * in.p_LLcm_L;
  out.I_LLcm_L = X_BL.linear() * in.I_LLcm_L * X_BL.linear().transpose();
  out.I_LLcm_L = 0.5 * (out.I_LLcm_L + out.I_LLcm_L.transpose());
  return out;
}

Inertial massless() {
  Inertial in;
  in.mass = 0;
  in.p_LLcm_L.setZero();
  in.I_LLcm_L.setZero();
  return in;
}

}  // namespace

TreeModel tree_from_chain(const Model& chain, const ChainTreeOptions& opt) {
  validate(chain);
  const int n = chain.nq();
  if (opt.root_body < 0 || opt.root_body > n)
    throw InputError("tree_from_chain: root_body = " + std::to_string(opt.root_body) + ": must be 0.." +
                     std::to_string(n) + " (0 = " + chain.base_name + ")");
  Eigen::VectorXd qref = opt.reference_q.size() ? opt.reference_q : Eigen::VectorXd::Zero(n);
  if (qref.size() != n) {
    std::ostringstream s;
    s << "tree_from_chain: reference_q has " << qref.size() << " entries, expected " << n;
    throw InputError(s.str());
  }
  const int r = opt.root_body;
  TreeModel t;
  t.root = opt.root;
  t.gravity_W = chain.gravity_W;
  t.joint_names = chain.joint_names;
  t.dof.clear();
  // Reference pose of the root: X_W0 T_1(q_1) ... T_r(q_r).
  t.X_W_root = chain.X_W0;
  for (int k = 1; k <= r; ++k) t.X_W_root = t.X_W_root * dh_transform(chain.link[k - 1], qref[k - 1]);
  const Inertial base = opt.base_inertial ? *opt.base_inertial : massless();
  auto chain_inertial = [&](int k) { return k == 0 ? base : chain.body[k - 1]; };
  std::vector<int> tree_of(n + 1, -1);  // chain body -> tree body
  // The root.
  {
    TreeBody b;
    b.name = chain_body_name(chain, r);
    b.inertial = chain_inertial(r);
    t.bodies.push_back(b);
    t.dof.push_back(-1);
    tree_of[r] = 0;
  }
  // Forward bodies: joint k moves chain body k about its own +z.
  for (int k = r + 1; k <= n; ++k) {
    TreeBody b;
    b.name = chain_body_name(chain, k);
    b.joint_name = chain.joint_names[k - 1];
    b.parent = tree_of[k - 1];
    b.type = TreeJointType::revolute;
    b.X_PJ = t.bodies[b.parent].X_BL * dh_transform(chain.link[k - 1], 0.0);
    b.axis = Eigen::Vector3d::UnitZ();
    b.inertial = chain_inertial(k);
    b.armature = chain.armature[k - 1];
    b.limit = chain.limit[k - 1];
    tree_of[k] = t.nb();
    t.bodies.push_back(b);
    t.dof.push_back(k - 1);
  }
  // Reversed bodies: chain joint k+1 moves chain body k against the chain's direction.
  for (int k = r - 1; k >= 0; --k) {
    TreeBody b;
    b.name = chain_body_name(chain, k);
    b.joint_name = chain.joint_names[k];
    b.parent = tree_of[k + 1];
    b.type = TreeJointType::revolute;
    b.reversed = true;
    b.X_PJ = t.bodies[b.parent].X_BL;                          // at the parent's DH frame {k+1}
    b.axis = -Eigen::Vector3d::UnitZ();                        // frame {k} in {k+1}: RotZ(-q) T⁻¹
    b.X_BL = dh_transform(chain.link[k], 0.0).inverse();       // DH frame {k} in the body frame
    b.inertial = carried(chain_inertial(k), b.X_BL);
    b.armature = chain.armature[k];
    b.limit = chain.limit[k];
    tree_of[k] = t.nb();
    t.bodies.push_back(b);
    t.dof.push_back(k);
  }
  // The chain's tool frame as a site on body n.
  TreeSite tool;
  tool.name = chain.tool_name;
  tool.body = tree_of[n];
  tool.X_BS = t.bodies[tool.body].X_BL * chain.X_nT;
  t.sites.push_back(tool);
  finalize(t);
  return t;
}

Eigen::Vector3d chain_point_in_tree(const TreeModel& tree, const Model& chain, int k, const Eigen::Vector3d& p_L) {
  if (k < 0 || k > chain.nq()) throw InputError("chain_point_in_tree: chain body " + std::to_string(k) + " out of range");
  const int b = tree.body_index(chain_body_name(chain, k));
  if (b < 0) throw InputError("chain_point_in_tree: body " + chain_body_name(chain, k) + " is not in the tree");
  return tree.bodies[b].X_BL * p_L;
}

}  // namespace blue::dynamics
