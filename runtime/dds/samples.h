#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ros_types.h"  // idlc
#include "runtime/model/arm_kinematics.h"

/// What the vmsim topics carry, independent of the transport: joint names, rotations of the
/// machine's frames (tf), stamps and layout ids. Pure functions, tested as geometry.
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

/// The rotation of an arm frame (runtime/model/arm_kinematics.h) as a quaternion.
Quat rotation(const kinematics::JointFrame& frame) noexcept;

/// FNV-1a of the names (NUL-separated): identifies a Signals_ layout.
std::uint32_t layout_id(const std::vector<std::string>& names) noexcept;

}  // namespace vmsim::dds
