#pragma once

#include <cstddef>
#include <vector>

#include "runtime/viewer/config.h"
#include "runtime/viewer/geometry.h"
#include "runtime/viewer/scene.h"
#include "runtime/viewer/viewer_model.h"

/// From the model to what one frame draws: link poses, references, trails and the derived
/// tracking errors. No GL: unit-tested.
namespace vmsim::viewer {

/// Recent positions, at most `capacity`, a new one only when it moved more than min_step_m.
class Trail {
 public:
  explicit Trail(std::size_t capacity = 400, double min_step_m = 0.05)
      : capacity_(capacity), min_step_m_(min_step_m) {}
  void push(Vec3 p);
  void clear() noexcept { points_.clear(); }
  const std::vector<Vec3>& points() const noexcept { return points_; }

 private:
  std::size_t capacity_;
  double min_step_m_;
  std::vector<Vec3> points_;
};

/// The chassis pose and joint angles received (zeros / plant initial pose when missing).
ChassisPose chassis_pose(const ViewerModel& m, const Geometry& g);
std::array<double, 4> joint_angles(const ViewerModel& m);

/// Builds the frame's scene and writes the derived signals view.tool_error_m (|tip - tool ref|)
/// and view.vehicle_error_m (horizontal |CoG - vehicle ref|) into the model when the
/// references are there. Trails get the new tip and reference positions.
SceneInput make_scene(ViewerModel& m, const Geometry& g, const SceneSpec& spec, Trail& tip_trail,
                      Trail& ref_trail, Trail& tool_ref_trail, bool stale);

/// The road's centre line around the vehicle: from the road task's signals (lateral offset of the
/// reference point, curvature, heading error; a local arc), else straight along world x at y = 0.
/// Points every 2 m from 60 m behind to 150 m ahead, aligned to the road's arc length so that
/// markings stay in place. heading_rad: the road's heading at the vehicle.
std::vector<Vec3> road_centre_line(const ViewerModel& m, const SceneSpec& spec, const Links& links,
                                   double& heading_rad, bool& from_signals);

}  // namespace vmsim::viewer
