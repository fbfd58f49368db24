#pragma once
/// The serial modified-DH chain of model.hpp written as a kinematic tree (tree.hpp), rooted at
/// any of its bodies: at body 0 (the chain's base, clamped: today's fixed-base model, or free),
/// or at a middle body (BLUE: C, the pelvis) with both parts of the chain as branches.
///
/// Chain body k (0 = the base, k = 1..n moved by joint k) carries DH frame {k}; T_k(q) =
/// T_k(0) RotZ(q_k) is frame {k} in frame {k-1} (model.hpp). Rooted at body r:
/// - forward bodies k > r hang from k-1: X_PJ = T_k(0), axis +z, body frame = DH frame {k};
/// - reversed bodies k < r hang from k+1 through chain joint k+1: frame {k} in frame {k+1} is
///   RotZ(-q) T_{k+1}(0)⁻¹, so the tree joint sits at the parent's DH frame with axis -z and the
///   body frame of k is that joint frame; its DH frame is X_BL = T_{k+1}(0)⁻¹ in it, and its
///   inertial is carried into the body frame.
/// Sign convention of a reversed joint: its coordinate is the chain's q_k (same sign, same
/// range), and its generalized force is the chain's joint torque τ_k: the torque the joint
/// applies to the chain's child body (the tree's parent) about the chain's +z_k axis. τ_k > 0
/// drives q_k up in both trees, and τ q̇ is the same power.
/// Joint coordinates keep the chain's q order (TreeModel::dof), armature and limits go with the
/// joint, the chain's tool frame becomes a site.
#include <optional>

#include "analysis/dynamics/model.hpp"
#include "analysis/dynamics/tree.hpp"

namespace blue::dynamics {

/// How to root the tree.
struct ChainTreeOptions {
  int root_body = 0;                   ///< chain body at the root (0..n)
  RootJoint root = RootJoint::fixed;   ///< clamped to the world, or a 6-DoF free joint
  /// Chain body 0's inertial, in DH frame {0} (the chain Model leaves the fixed base out); none:
  /// massless. A free root needs it for the whole robot's mass.
  std::optional<Inertial> base_inertial;
  /// Joint angles [rad] (chain q order) at which the root's reference pose X_W_root is taken
  /// (X_W0 T_1 ... T_r); empty: zero.
  Eigen::VectorXd reference_q;
};

/// The tree of `chain` (validated first). Throws InputError for a root_body out of range or a
/// reference_q of the wrong size.
TreeModel tree_from_chain(const Model& chain, const ChainTreeOptions& options = {});

/// A point given in chain body k's DH frame {k} [m] (k = 0..n), in the tree body frame of that body.
Eigen::Vector3d chain_point_in_tree(const TreeModel& tree, const Model& chain, int chain_body,
                                    const Eigen::Vector3d& p_L);

}  // namespace blue::dynamics
