#include "runtime/viewer/frame.h"

#include <algorithm>
#include <cmath>

namespace vmsim::viewer {

void Trail::push(Vec3 p) {
  if (!points_.empty()) {
    const Vec3 d = p - points_.back();
    if (d.x * d.x + d.y * d.y + d.z * d.z < min_step_m_ * min_step_m_) return;
  }
  if (points_.size() >= capacity_) points_.erase(points_.begin());
  points_.push_back(p);
}

ChassisPose chassis_pose(const ViewerModel& m, const Geometry& g) {
  return {m.get("chassis.x_W_m"),    m.get("chassis.y_W_m"),     m.get("chassis.z_W_m", g.cog_height_m),
          m.get("chassis.roll_rad"), m.get("chassis.pitch_rad"), m.get("chassis.yaw_rad")};
}

std::array<double, 4> joint_angles(const ViewerModel& m) {
  return {m.get("joint.slew.position_rad"), m.get("joint.boom.position_rad"), m.get("joint.arm.position_rad"),
          m.get("joint.tool.position_rad")};
}

SceneInput make_scene(ViewerModel& m, const Geometry& g, const SceneSpec& spec, Trail& tip_trail,
                      Trail& ref_trail, bool stale) {
  SceneInput in;
  in.geometry = g;
  in.stale = stale;
  in.links = forward_kinematics(g, chassis_pose(m, g), joint_angles(m));
  tip_trail.push(in.links.tip_W);
  in.tip_trail_W = tip_trail.points();

  if (m.has(spec.tool_ref_x) && m.has(spec.tool_ref_y) && m.has(spec.tool_ref_z)) {
    in.has_tool_ref = true;
    in.tool_ref_W = {m.get(spec.tool_ref_x), m.get(spec.tool_ref_y), m.get(spec.tool_ref_z)};
    const Vec3 e = in.links.tip_W - in.tool_ref_W;
    m.set("view.tool_error_m", std::sqrt(e.x * e.x + e.y * e.y + e.z * e.z));
  }
  if (m.has(spec.vehicle_ref_x) && m.has(spec.vehicle_ref_y)) {
    in.has_vehicle_ref = true;
    in.vehicle_ref_W = {m.get(spec.vehicle_ref_x), m.get(spec.vehicle_ref_y), 0.0};
    ref_trail.push(in.vehicle_ref_W);
    in.vehicle_ref_path_W = ref_trail.points();
    m.set("view.vehicle_error_m",
          std::hypot(in.links.chassis.p.x - in.vehicle_ref_W.x, in.links.chassis.p.y - in.vehicle_ref_W.y));
  }
  if (m.has(spec.obstacle_x) && m.has(spec.obstacle_y)) {
    in.has_obstacle = true;
    in.obstacle_W = {m.get(spec.obstacle_x), m.get(spec.obstacle_y), 0.0};
    in.obstacle_radius_m = std::max(0.05, m.get(spec.obstacle_radius, 0.5));
  }
  return in;
}

}  // namespace vmsim::viewer
