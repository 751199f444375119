#pragma once

#include <array>
#include <string_view>

/// The machine's geometry and forward kinematics for drawing: the chassis pose and the four joint
/// angles give the pose of every link. Frames as in the plant model (generated/plant/SIGNALS.md):
/// world W (x forward at the start, z up, road at z = 0), chassis C at the chassis centre of
/// gravity (x forward, y left, z up), slew about C's z, boom, arm and tool about their -y axes.
namespace vmsim::viewer {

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
/// Rotation about z (yaw), y, x by an angle, with a translation.
Pose rot_z(double angle_rad, Vec3 p = {});
Pose rot_y(double angle_rad, Vec3 p = {});
Pose rot_x(double angle_rad, Vec3 p = {});

/// Dimensions the viewer draws, defaults from the generated plant's parameter defaults; the
/// simulator's description topic overrides them (set_parameter with the plant's names).
struct Geometry {
  double wheelbase_m, cog_to_front_axle_m, cog_height_m, track_front_m, track_rear_m, tire_radius_m;
  double slew_bearing_x_m, slew_bearing_y_m, slew_bearing_z_m;
  double boom_pivot_radius_m, boom_pivot_height_m, boom_length_m, arm_length_m, tool_length_m;

  /// The generated plant's defaults.
  static Geometry plant_defaults();
  /// Sets the dimension of that plant parameter name; false when it is not one the viewer draws.
  bool set_parameter(std::string_view name, double value);
};

/// Chassis pose in the world: position of the centre of gravity, ZYX Euler angles (the plant's
/// conventions: pitch positive nose down, roll positive right side down).
struct ChassisPose {
  double x_W_m = 0.0, y_W_m = 0.0, z_W_m = 0.0, roll_rad = 0.0, pitch_rad = 0.0, yaw_rad = 0.0;
};

/// Link frames in the world. Each link's x axis points along it from its joint.
struct Links {
  Pose chassis, slew, boom, arm, tool;
  Vec3 tip_W;  ///< [m] tool tip (end effector) in the world
};

/// Joint angles [rad] in the order slew, boom, arm, tool.
Links forward_kinematics(const Geometry& g, const ChassisPose& c, const std::array<double, 4>& q_rad);

}  // namespace vmsim::viewer
