#pragma once

#include <array>
#include <optional>
#include <string_view>

namespace vmsim::gen {
struct ModelInfo;
}

/// The machine's forward kinematics, once for everything that needs it (the tf frames on DDS, the
/// viewer's drawing): chassis pose and joint angles to the pose of every arm link. Frames as in the
/// plant model (codegen_in/plant/arm.py, generated/plant/SIGNALS.md): world W (x forward at the
/// start, z up), chassis C at the chassis centre of gravity (x forward, y left, z up), the slew
/// about C's z at the slew bearing, boom, arm and tool each about its -y axis (positive = up),
/// every link along its own x. The dimensions are the generated model's parameters, by name.
namespace vmsim::kinematics {

struct Vec3 {
  double x = 0.0, y = 0.0, z = 0.0;
};
inline Vec3 operator+(Vec3 a, Vec3 b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline Vec3 operator-(Vec3 a, Vec3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline Vec3 operator*(double s, Vec3 a) { return {s * a.x, s * a.y, s * a.z}; }

/// A rigid transform: rotation R (row-major 3x3) and translation p. Maps child to parent.
struct Pose {
  std::array<double, 9> R{1, 0, 0, 0, 1, 0, 0, 0, 1};
  Vec3 p;
  Vec3 apply(Vec3 v) const {
    return {R[0] * v.x + R[1] * v.y + R[2] * v.z + p.x, R[3] * v.x + R[4] * v.y + R[5] * v.z + p.y,
            R[6] * v.x + R[7] * v.y + R[8] * v.z + p.z};
  }
  Vec3 rotate(Vec3 v) const { return apply(v) - p; }
};
/// a * b: first b, then a.
Pose compose(const Pose& a, const Pose& b);
/// Rotation by an angle about the unit axis (Rodrigues), with a translation.
Pose axis_angle(Vec3 axis, double angle_rad, Vec3 p = {});
/// Rotation about z (yaw), y, x by an angle, with a translation.
Pose rot_z(double angle_rad, Vec3 p = {});
Pose rot_y(double angle_rad, Vec3 p = {});
Pose rot_x(double angle_rad, Vec3 p = {});

/// The arm's joints, in the plant's order (gen::plant::signals::index::joint).
inline constexpr int kJoints = 4;
using JointAngles = std::array<double, kJoints>;  ///< [rad] slew, boom, arm, tool

/// The arm's fixed dimensions and joint limits. No values of its own: they come from a generated
/// model's parameters (from_model) and may be updated by parameter name (set_parameter).
struct ArmGeometry {
  Vec3 slew_bearing_m;               ///< [m] slew bearing centre in C (from the centre of gravity)
  double boom_pivot_radius_m = 0.0;  ///< [m] boom pivot from the slew axis, along the slew link's x
  double boom_pivot_height_m = 0.0;  ///< [m] boom pivot above the slew bearing
  double boom_length_m = 0.0;        ///< [m] boom pivot to elbow
  double arm_length_m = 0.0;         ///< [m] elbow to tool joint
  double tool_length_m = 0.0;        ///< [m] tool joint to tool tip
  std::array<std::array<double, 2>, kJoints> limits_rad{};  ///< [rad] end stops (min, max) per joint

  /// From a model's default parameters; nullopt when the model has no arm (the vehicle).
  static std::optional<ArmGeometry> from_model(const gen::ModelInfo& info);
  /// The generated plant's defaults.
  static ArmGeometry plant();
  /// Sets the dimension or limit of that parameter name (the plant's names); false when the name
  /// is none of them or the value is not finite.
  bool set_parameter(std::string_view name, double value);
};

/// One joint frame relative to its parent: at `origin_m` in the parent, turned by `angle_rad`
/// about the unit `axis` (in the parent; the zero vector for the fixed tool-tip frame).
struct JointFrame {
  const char* parent;  ///< tf frame names: base_link (C), slew_link, boom_link, arm_link, tool_link
  const char* child;
  Vec3 origin_m;
  Vec3 axis;
  double angle_rad;
  Pose pose() const { return axis_angle(axis, angle_rad, origin_m); }
};

/// Number of arm frames: base_link->slew_link->boom_link->arm_link->tool_link->tool_tip.
inline constexpr int kArmFrames = kJoints + 1;
/// The arm's frames for joint angles q, each relative to the one before (the first to C).
std::array<JointFrame, kArmFrames> arm_frames(const ArmGeometry& g, const JointAngles& q_rad) noexcept;

/// Chassis pose in the world: position of the centre of gravity, ZYX Euler angles (the plant's
/// conventions: pitch positive nose down, roll positive right side down).
struct ChassisPose {
  double x_W_m = 0.0, y_W_m = 0.0, z_W_m = 0.0, roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;
  /// C in W: R = Rz(yaw) Ry(pitch) Rx(roll).
  Pose pose() const;
};

/// Link frames in the world. Each link's x axis points along it from its joint.
struct Links {
  Pose chassis, slew, boom, arm, tool;
  Vec3 tip_W;  ///< [m] tool tip (end effector) in the world
};

/// The poses of chassis and links in the world.
Links forward_kinematics(const ArmGeometry& g, const ChassisPose& c, const JointAngles& q_rad);

}  // namespace vmsim::kinematics
