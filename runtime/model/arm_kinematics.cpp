#include "runtime/model/arm_kinematics.h"

#include <cmath>
#include <iterator>

#include "generated/plant/plant.h"
#include "generated/plant/plant_signals.h"

namespace vmsim::kinematics {

namespace {

namespace param = gen::plant::signals::param;
static_assert(std::size(gen::plant::signals::index::joint) == kJoints, "the arm has the plant's joints");

/// Calls f(parameter name, field) for every field of the geometry: the one list of which plant
/// parameter sets which dimension.
template <typename G, typename F>
void for_each_field(G& g, F&& f) {
  f(param::slew_bearing_x_m, g.slew_bearing_m.x);
  f(param::slew_bearing_y_m, g.slew_bearing_m.y);
  f(param::slew_bearing_z_m, g.slew_bearing_m.z);
  f(param::boom_pivot_radius_m, g.boom_pivot_radius_m);
  f(param::boom_pivot_height_m, g.boom_pivot_height_m);
  f(param::boom_length_m, g.boom_length_m);
  f(param::arm_length_m, g.arm_length_m);
  f(param::tool_length_m, g.tool_length_m);
  for (std::size_t j = 0; j < kJoints; ++j) {
    f(param::min_rad[j], g.limits_rad[j][0]);
    f(param::max_rad[j], g.limits_rad[j][1]);
  }
}

}  // namespace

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

Pose axis_angle(Vec3 k, double a, Vec3 p) {
  // R = c I + s [k]x + (1 - c) k k^T
  const double c = std::cos(a), s = std::sin(a), t = 1.0 - c;
  return {{c + t * k.x * k.x, t * k.x * k.y - s * k.z, t * k.x * k.z + s * k.y,  //
           t * k.x * k.y + s * k.z, c + t * k.y * k.y, t * k.y * k.z - s * k.x,  //
           t * k.x * k.z - s * k.y, t * k.y * k.z + s * k.x, c + t * k.z * k.z},
          p};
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

std::optional<ArmGeometry> ArmGeometry::from_model(const gen::ModelInfo& info) {
  ArmGeometry g;
  bool ok = true;
  for_each_field(g, [&](std::string_view name, double& field) {
    bool found = false;
    for (int i = 0; i < info.num_params && !found; ++i) {
      if (name == info.params[i].name) {
        field = info.params[i].default_value;
        found = true;
      }
    }
    ok = ok && found;
  });
  if (!ok) return std::nullopt;
  return g;
}

ArmGeometry ArmGeometry::plant() {
  // The plant has every arm parameter: generated/plant/plant_signals.h names them all.
  return *from_model(gen::plant::info());
}

bool ArmGeometry::set_parameter(std::string_view name, double value) {
  if (!std::isfinite(value)) return false;
  bool set = false;
  for_each_field(*this, [&](std::string_view field_name, double& field) {
    if (field_name == name) {
      field = value;
      set = true;
    }
  });
  return set;
}

std::array<JointFrame, kArmFrames> arm_frames(const ArmGeometry& g, const JointAngles& q) noexcept {
  // Boom, arm and tool turn about -y: a positive angle raises the link's x axis.
  constexpr Vec3 kUp{0.0, 0.0, 1.0}, kMinusY{0.0, -1.0, 0.0};
  return {{
      {"base_link", "slew_link", g.slew_bearing_m, kUp, q[0]},
      {"slew_link", "boom_link", {g.boom_pivot_radius_m, 0.0, g.boom_pivot_height_m}, kMinusY, q[1]},
      {"boom_link", "arm_link", {g.boom_length_m, 0.0, 0.0}, kMinusY, q[2]},
      {"arm_link", "tool_link", {g.arm_length_m, 0.0, 0.0}, kMinusY, q[3]},
      {"tool_link", "tool_tip", {g.tool_length_m, 0.0, 0.0}, {}, 0.0},
  }};
}

Pose ChassisPose::pose() const {
  // ZYX Euler: R = Rz(yaw) Ry(pitch) Rx(roll); positive pitch turns x down, positive roll y up.
  return compose(compose(rot_z(yaw_rad, {x_W_m, y_W_m, z_W_m}), rot_y(pitch_rad)), rot_x(roll_rad));
}

Links forward_kinematics(const ArmGeometry& g, const ChassisPose& c, const JointAngles& q) {
  const auto frames = arm_frames(g, q);
  Links l;
  l.chassis = c.pose();
  l.slew = compose(l.chassis, frames[0].pose());
  l.boom = compose(l.slew, frames[1].pose());
  l.arm = compose(l.boom, frames[2].pose());
  l.tool = compose(l.arm, frames[3].pose());
  l.tip_W = l.tool.apply(frames[4].origin_m);
  return l;
}

}  // namespace vmsim::kinematics
