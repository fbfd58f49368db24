#pragma once
/// URDF export of the dynamics Model (http://wiki.ros.org/urdf/XML), and a re-reader for the
/// round-trip test and for cross-checks with other tools.
///
/// Export: the root link is a massless link named `world` (so KDL, which refuses a root link
/// with inertia, and Gazebo and Drake, which weld a link named `world` to the world, take the
/// robot as fixed-base); its frame is the world frame W (origin at the stance foot's contact
/// point, z up, so gravity is -z as URDF tools assume). A fixed joint `<base>_fixed` places the
/// fixed stance body (BLUE: r_shin) at DH frame {0} (pose X_W0), with its `<inertial>` from the
/// mass stage, so the file's total mass is the mass stage's. Each joint is a `revolute` joint
/// about its DH z axis (`<axis xyz="0 0 1"/>`) whose child link frame is the joint's
/// modified-DH frame {i}, so every `<inertial>` is the Model's link-frame inertial unchanged
/// (tensor form: ixy = -∫ x y dm). Joints appear in q order, each with `<limit lower upper
/// effort velocity>` and `<dynamics damping>`; the tool frame (BLUE: l_foot) is a fixed joint to
/// a massless link. The rotors are written as one `<transmission>` per joint
/// (transmission_interface/SimpleTransmission) whose `<actuator>` carries
/// `<mechanicalReduction>` N (ROS) and Drake's `<drake:gear_ratio value>` N and
/// `<drake:rotor_inertia value>` J_m (Drake's URDF parser reads both from
/// /robot/transmission/actuator; its reflected inertia N² J_m is the Model's armature). Drake
/// warns that it ignores a mechanicalReduction other than 1; the warning is harmless, since
/// drake:gear_ratio carries the same number. Numbers carry 17 significant digits.
///
/// Read: a small XML reader (elements, attributes, comments, declarations; enough for URDF)
/// turns a serial-chain URDF back into a Model. A joint origin that is a modified-DH transform
/// (RotX(α) TransX(a) RotZ(θ) TransZ(d)) becomes a DH row, any other origin the joint's
/// placement (model.hpp); the first joint's origin becomes X_W0 together with the fixed joints
/// before it; the base is the link the first revolute joint hangs from. Each joint's frame is
/// its child link frame (axis "0 0 1"), as the export writes it.
#include <optional>
#include <string>
#include <vector>

#include "analysis/dynamics/model.hpp"
#include "analysis/dynamics/motors.hpp"

namespace blue::dynamics {

/// What a robot file carries beyond the Model: the fixed base body's inertial and the rotors.
struct RobotExtras {
  /// The fixed base body (BLUE: the stance shin r_shin) about its COM, in DH frame {0} [kg,
  /// m, kg·m²]. Absent: the base link is written without `<inertial>` (massless).
  std::optional<Inertial> base_inertial;
  std::vector<double> gear_ratio;     ///< (n) N [-], > 0; empty: no transmissions
  std::vector<double> rotor_inertia;  ///< (n) J_m [kg·m²], >= 0; N² J_m must be the Model's armature
};
/// The former name of RobotExtras (rotor data only).
using UrdfActuation = RobotExtras;

/// The extras of a built robot: N and J_m of every actuator (J_m written as 0 behind a series
/// spring, where the rotor is not part of the rigid joint and the Model's armature is 0), and,
/// when `mass` is given, the body named robot.base_body (frame 0) of the mass stage. Throws
/// InputError when that body is in another frame than 0.
RobotExtras robot_extras(const BuiltRobot& robot, const DynamicsSpec& spec, const mass::MassResult* mass = nullptr);

/// Checks that `extras` fits `model` (see to_urdf); throws InputError naming the joint or body.
void validate(const Model& model, const RobotExtras& extras);

/// Sum of the masses the exported file carries [kg]: the base inertial's (if any) plus every
/// moving body's.
double exported_mass(const Model& model, const RobotExtras& extras);

/// The URDF text of `model` (validated first). `robot_name` becomes <robot name>. Throws
/// InputError when the extras do not fit the model (sizes, N <= 0, J_m < 0, N² J_m differing
/// from the armature, a base body named `world`, a base inertial that is not physical).
std::string to_urdf(const Model& model, const std::string& robot_name, const RobotExtras& extras = {});

/// Writes to_urdf(...) to `path` atomically. Throws InputError for an unwritable path.
void write_urdf(const std::string& path, const Model& model, const std::string& robot_name,
                const RobotExtras& extras = {});

/// Reads a serial-chain URDF into a Model (gravity 9.81 m/s² along -z unless given). When
/// `expected_joints` is not empty, the revolute joints must have exactly these names in this
/// order along the chain from the root ("joint order mismatch" otherwise). Throws InputError
/// naming `source`, the element and the rule for malformed XML, a branching tree, a joint type
/// other than revolute/fixed, an axis other than "0 0 1", a negative mass or a singular inertia.
Model read_urdf(const std::string& text, const std::string& source,
                const std::vector<std::string>& expected_joints = {}, double gravity = 9.81);

/// Reads the file at `path` (see read_urdf).
Model read_urdf_file(const std::string& path, const std::vector<std::string>& expected_joints = {},
                     double gravity = 9.81);

}  // namespace blue::dynamics
