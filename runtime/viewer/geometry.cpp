#include "runtime/viewer/geometry.h"

#include <cmath>
#include <string>

#include "generated/plant/plant.h"
#include "generated/plant/plant_signals.h"

namespace vmsim::viewer {

Pose compose(const Pose& a, const Pose& b) {
  Pose out;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out.R[static_cast<size_t>(3 * i + j)] =
          a.R[static_cast<size_t>(3 * i)] * b.R[static_cast<size_t>(j)] +
          a.R[static_cast<size_t>(3 * i + 1)] * b.R[static_cast<size_t>(3 + j)] +
          a.R[static_cast<size_t>(3 * i + 2)] * b.R[static_cast<size_t>(6 + j)];
  out.p = a.apply(b.p);
  return out;
}

Pose rot_z(double a, Vec3 p) {
  const double c = std::cos(a), s = std::sin(a);
  return {{c, -s, 0, s, c, 0, 0, 0, 1}, p};
}
Pose rot_y(double a, Vec3 p) {
  const double c = std::cos(a), s = std::sin(a);
  return {{c, 0, s, 0, 1, 0, -s, 0, c}, p};
}
Pose rot_x(double a, Vec3 p) {
  const double c = std::cos(a), s = std::sin(a);
  return {{1, 0, 0, 0, c, -s, 0, s, c}, p};
}

Geometry Geometry::plant_defaults() {
  const gen::plant::Params P{};
  return {P.wheelbase_m,      P.cog_to_front_axle_m, P.cog_height_m,        P.track_front_m,
          P.track_rear_m,     P.tire_radius_m,       P.slew_bearing_x_m,    P.slew_bearing_y_m,
          P.slew_bearing_z_m, P.boom_pivot_radius_m, P.boom_pivot_height_m, P.boom_length_m,
          P.arm_length_m,     P.tool_length_m};
}

bool Geometry::set_parameter(std::string_view name, double value) {
  struct Field {
    std::string_view name;
    double Geometry::*member;
  };
  namespace param = gen::plant::signals::param;
  static constexpr Field kFields[] = {{param::wheelbase_m, &Geometry::wheelbase_m},
                                      {param::cog_to_front_axle_m, &Geometry::cog_to_front_axle_m},
                                      {param::cog_height_m, &Geometry::cog_height_m},
                                      {param::track_front_m, &Geometry::track_front_m},
                                      {param::track_rear_m, &Geometry::track_rear_m},
                                      {param::tire_radius_m, &Geometry::tire_radius_m},
                                      {param::slew_bearing_x_m, &Geometry::slew_bearing_x_m},
                                      {param::slew_bearing_y_m, &Geometry::slew_bearing_y_m},
                                      {param::slew_bearing_z_m, &Geometry::slew_bearing_z_m},
                                      {param::boom_pivot_radius_m, &Geometry::boom_pivot_radius_m},
                                      {param::boom_pivot_height_m, &Geometry::boom_pivot_height_m},
                                      {param::boom_length_m, &Geometry::boom_length_m},
                                      {param::arm_length_m, &Geometry::arm_length_m},
                                      {param::tool_length_m, &Geometry::tool_length_m}};
  if (!std::isfinite(value)) return false;
  for (const Field& f : kFields) {
    if (name == f.name) {
      this->*f.member = value;
      return true;
    }
  }
  return false;
}

Links forward_kinematics(const Geometry& g, const ChassisPose& c, const std::array<double, 4>& q) {
  Links l;
  // ZYX Euler: R = Rz(yaw) Ry(pitch) Rx(roll); positive pitch turns x down, positive roll y up.
  l.chassis =
      compose(compose(rot_z(c.yaw_rad, {c.x_W_m, c.y_W_m, c.z_W_m}), rot_y(c.pitch_rad)), rot_x(c.roll_rad));
  l.slew = compose(l.chassis, rot_z(q[0], {g.slew_bearing_x_m, g.slew_bearing_y_m, g.slew_bearing_z_m}));
  // Boom, arm and tool turn about their -y axes: a positive angle lifts the link's x axis.
  l.boom = compose(l.slew, rot_y(-q[1], {g.boom_pivot_radius_m, 0.0, g.boom_pivot_height_m}));
  l.arm = compose(l.boom, rot_y(-q[2], {g.boom_length_m, 0.0, 0.0}));
  l.tool = compose(l.arm, rot_y(-q[3], {g.arm_length_m, 0.0, 0.0}));
  l.tip_W = l.tool.apply({g.tool_length_m, 0.0, 0.0});
  return l;
}

}  // namespace vmsim::viewer
