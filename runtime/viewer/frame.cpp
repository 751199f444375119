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

std::vector<Vec3> road_centre_line(const ViewerModel& m, const SceneSpec& spec, const Links& links,
                                   double& heading_rad, bool& from_signals) {
  constexpr double kStep_m = 2.0, kBehind_m = 60.0, kAhead_m = 150.0;
  const Vec3 cog = links.chassis.p;
  const double yaw = m.get("chassis.yaw_rad");
  from_signals = m.has(spec.road_vehicle_lateral) && m.has(spec.road_heading_error);
  Vec3 start;       // centre-line point abreast of the reference point
  double s0 = 0.0;  // its arc length
  double kappa = 0.0;
  if (from_signals) {
    heading_rad = yaw - m.get(spec.road_heading_error);
    const Vec3 ref_point = cog - spec.ref_point_behind_cog_m * Vec3{std::cos(yaw), std::sin(yaw), 0.0};
    const Vec3 left{-std::sin(heading_rad), std::cos(heading_rad), 0.0};
    start = ref_point - m.get(spec.road_vehicle_lateral) * left;
    start.z = 0.0;
    s0 = m.get(spec.road_s, 0.0);
    kappa = m.get(spec.road_kappa, 0.0);
  } else {
    heading_rad = 0.0;
    start = {cog.x, 0.0, 0.0};
    s0 = cog.x;
  }
  // A local arc of constant curvature through the start point, from the first station behind
  // that is a multiple of the step in arc length.
  const double first = std::floor((s0 - kBehind_m) / kStep_m) * kStep_m;
  const int n = static_cast<int>((kBehind_m + kAhead_m) / kStep_m) + 2;
  std::vector<Vec3> pts;
  pts.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const double ds = first + i * kStep_m - s0;  // arc length from the start point
    if (std::abs(kappa) < 1e-9) {
      pts.push_back(start + ds * Vec3{std::cos(heading_rad), std::sin(heading_rad), 0.0});
    } else {
      const double th = heading_rad + kappa * ds;
      pts.push_back(start + (1.0 / kappa) * Vec3{std::sin(th) - std::sin(heading_rad),
                                                 std::cos(heading_rad) - std::cos(th), 0.0});
    }
  }
  return pts;
}

SceneInput make_scene(ViewerModel& m, const Geometry& g, const SceneSpec& spec, Trail& tip_trail,
                      Trail& ref_trail, Trail& tool_ref_trail, bool stale) {
  SceneInput in;
  in.geometry = g;
  in.stale = stale;
  in.links = kinematics::forward_kinematics(g.arm, chassis_pose(m, g), joint_angles(m));
  tip_trail.push(in.links.tip_W);
  in.tip_trail_W = tip_trail.points();

  double road_heading = 0.0;
  in.road_centre_W = road_centre_line(m, spec, in.links, road_heading, in.road_from_signals);
  const Vec3 left{-std::sin(road_heading), std::cos(road_heading), 0.0};

  // References in road coordinates: the actual position shifted by (reference - actual) lateral
  // offset along the road's left normal (exact on a straight road, first order on a curve).
  if (in.road_from_signals && m.has(spec.vehicle_ref_lateral)) {
    in.has_vehicle_ref = true;
    const double yaw = m.get("chassis.yaw_rad");
    const Vec3 ref_point =
        in.links.chassis.p - spec.ref_point_behind_cog_m * Vec3{std::cos(yaw), std::sin(yaw), 0.0};
    in.vehicle_ref_W =
        ref_point + (m.get(spec.vehicle_ref_lateral) - m.get(spec.road_vehicle_lateral)) * left;
    in.vehicle_ref_W.z = 0.0;
  }
  if (m.has(spec.tool_ref_lateral) && m.has(spec.tool_lateral)) {
    in.has_tool_ref = true;
    in.tool_ref_W = in.links.tip_W + (m.get(spec.tool_ref_lateral) - m.get(spec.tool_lateral)) * left;
  }
  // References in world coordinates (they win when both are there).
  if (m.has(spec.tool_ref_x) && m.has(spec.tool_ref_y) && m.has(spec.tool_ref_z)) {
    in.has_tool_ref = true;
    in.tool_ref_W = {m.get(spec.tool_ref_x), m.get(spec.tool_ref_y), m.get(spec.tool_ref_z)};
  }
  if (m.has(spec.vehicle_ref_x) && m.has(spec.vehicle_ref_y)) {
    in.has_vehicle_ref = true;
    in.vehicle_ref_W = {m.get(spec.vehicle_ref_x), m.get(spec.vehicle_ref_y), 0.0};
  }
  if (in.has_tool_ref) {
    const Vec3 e = in.links.tip_W - in.tool_ref_W;
    m.set_derived("view.tool_error_m", std::sqrt(e.x * e.x + e.y * e.y + e.z * e.z));
    tool_ref_trail.push(in.tool_ref_W);
    in.tool_ref_trail_W = tool_ref_trail.points();
  }
  if (in.has_vehicle_ref) {
    ref_trail.push(in.vehicle_ref_W);
    in.vehicle_ref_path_W = ref_trail.points();
  }
  // A radius of 0 says "no obstacle ahead" (the road task's convention).
  const double radius = m.get(spec.obstacle_radius, 0.5);
  if (m.has(spec.obstacle_x) && m.has(spec.obstacle_y) && radius > 0.0 &&
      std::isfinite(m.get(spec.obstacle_x) + m.get(spec.obstacle_y))) {
    in.has_obstacle = true;
    in.obstacle_W = {m.get(spec.obstacle_x), m.get(spec.obstacle_y), 0.0};
    in.obstacle_radius_m = std::max(0.05, radius);
  }
  return in;
}

}  // namespace vmsim::viewer
