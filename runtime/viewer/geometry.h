#pragma once

#include <string_view>

#include "runtime/model/arm_kinematics.h"

/// The machine's geometry for drawing: the truck's dimensions and the arm's (forward kinematics
/// in runtime/model/arm_kinematics.h, the one implementation the DDS tf frames use too).
namespace vmsim::viewer {

using kinematics::ChassisPose;
using kinematics::Links;
using kinematics::Pose;
using kinematics::Vec3;

/// Dimensions the viewer draws, defaults from the generated plant's parameter defaults; the
/// simulator's description topic overrides them (set_parameter with the plant's names).
struct Geometry {
  double wheelbase_m, cog_to_front_axle_m, cog_height_m, track_front_m, track_rear_m, tire_radius_m;
  kinematics::ArmGeometry arm;

  /// The generated plant's defaults.
  static Geometry plant_defaults();
  /// Sets the truck dimension or arm parameter (ArmGeometry::set_parameter) of that plant parameter
  /// name; false when it is neither.
  bool set_parameter(std::string_view name, double value);
};

}  // namespace vmsim::viewer
