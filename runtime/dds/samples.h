#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ros_types.h"  // idlc

namespace vmsim::gen {
struct ModelInfo;
}

/// What the vmsim topics carry, independent of the transport: the bus signals behind each topic,
/// the frames of the machine (tf), stamps and layout ids. Pure functions, tested as geometry.
namespace vmsim::dds {

using Time = builtin_interfaces_msg_dds__Time_;

/// The arm's joints, in JointState / Hydraulics order: the plant's joints (samples.cpp checks it
/// against gen::plant::signals::index::joint at compile time).
inline constexpr std::array<const char*, 4> kJoints = {"slew", "boom", "arm", "tool"};

/// A simulated time as a ROS builtin_interfaces/Time (floor to whole seconds, nanoseconds in [0, 1e9)).
Time to_time(double t_s) noexcept;
/// Back to seconds.
double to_seconds(const Time& t) noexcept;

/// Unit quaternion (x, y, z, w).
struct Quat {
  double x = 0, y = 0, z = 0, w = 1;
};
/// From ZYX Euler angles (yaw about z, then pitch about y, then roll about x): the plant's
/// chassis angles (roll positive right side down, pitch positive nose down) are exactly these.
Quat quat_from_rpy(double roll_rad, double pitch_rad, double yaw_rad) noexcept;
/// Rotation by `angle_rad` about the unit axis (ax, ay, az).
Quat quat_axis_angle(double ax, double ay, double az, double angle_rad) noexcept;
/// q * v (rotates v).
std::array<double, 3> rotate(const Quat& q, const std::array<double, 3>& v) noexcept;
Quat multiply(const Quat& a, const Quat& b) noexcept;

/// One tf frame relative to its parent.
struct Frame {
  const char* parent;
  const char* child;
  std::array<double, 3> translation_m;
  Quat rotation;
};

/// The arm's fixed geometry (the plant's parameters; codegen_in/plant/arm.py): slew about z at the
/// slew bearing, boom, arm and tool about -y (positive = up), each link along its own x.
struct ArmGeometry {
  std::array<double, 3> slew_bearing_m{0.5, 0.0, 0.3};  ///< [m] in base_link (chassis CoG)
  double boom_pivot_radius_m = 1.0, boom_pivot_height_m = 1.0;
  double boom_length_m = 3.5, arm_length_m = 3.0, tool_length_m = 1.0;
  std::array<double, 2> limits_rad[4] = {{-2.8, 2.8}, {-0.6, 1.2}, {-2.2, 0.25}, {-1.2, 1.2}};
  /// From a model's default parameters; false when the model has no arm.
  bool from_model(const gen::ModelInfo& info);
};

/// Number of arm frames: base_link->slew_link->boom_link->arm_link->tool_link->tool_tip.
inline constexpr int kArmFrames = 5;
/// The arm's frames for joint angles q (slew, boom, arm, tool) [rad].
std::array<Frame, kArmFrames> arm_frames(const ArmGeometry& g, const std::array<double, 4>& q_rad) noexcept;

/// FNV-1a of the names (NUL-separated): identifies a Signals_ layout.
std::uint32_t layout_id(const std::vector<std::string>& names) noexcept;

}  // namespace vmsim::dds
