#pragma once

#include <vector>

/// Road geometry and lateral reference profiles of the validation scenario (shared-control.md §4,
/// a reconstruction [R]): a road line of straights, clothoids and one arc, projected onto in the
/// real-time loop without allocating.
namespace vmsim::shared {

/// Quintic smooth step 10t^3 - 15t^4 + 6t^5 of `amplitude_m`, centred at `at_m`, over `width_m`.
struct SmoothStep {
  double at_m = 0.0;
  double width_m = 1.0;
  double amplitude_m = 0.0;
};

/// A lateral reference over arc length: base plus smooth steps.
struct LateralProfile {
  double base_m = 0.0;
  std::vector<SmoothStep> steps;
  /// [m] value at arc length s.
  double at(double s_m) const noexcept;
};

/// Straight, clothoid (curvature ramps to 1/R), arc, clothoid back, straight.
struct RoadShape {
  double curve_start_m = 60.0;  ///< [m] start of the first clothoid [R]
  double clothoid_m = 10.0;     ///< [m] length of each clothoid [R]
  double arc_m = 30.0;          ///< [m] length of the constant arc [R]
  double radius_m = 100.0;      ///< [m] arc radius; > 0 curves left, < 0 right [R]
  double length_m = 200.0;      ///< [m] tabulated length (straight beyond the curve)
  double origin_x_W_m = 0.0, origin_y_W_m = 0.0, origin_heading_rad = 0.0;  ///< where s = 0 is
};

/// A point of the road line in road (Frenet) coordinates.
struct Frenet {
  double s_m = 0.0;          ///< arc length of the foot point
  double lateral_m = 0.0;    ///< offset from the line, + left of its direction
  double heading_rad = 0.0;  ///< direction of the line at the foot point (world)
};

/// An obstacle beside the road, in road coordinates: information for the viewer, not physics
/// (nothing collides with it).
struct Obstacle {
  double at_m = 0.0;       ///< [m] station of its near end
  double length_m = 0.0;   ///< [m] extent along the road from at_m (0: a post)
  double lateral_m = 0.0;  ///< [m] offset of its axis from the road line, + left
  double radius_m = 0.3;   ///< [m] half its width
};

class Road;

/// The obstacle to show, in world coordinates: `present` false when none is ahead.
struct ObstacleView {
  bool present = false;
  double x_W_m = 0.0, y_W_m = 0.0, radius_m = 0.0;
};

/// The nearest obstacle at or ahead of the machine: of those whose far end (at_m + length_m) is not
/// behind the station `machine_s_m`, the one with the smallest at_m. It is shown at the station
/// of its extent closest to `ee_s_m` (a long obstacle is drawn beside the end effector while the
/// end effector passes it), at its lateral offset, on the road line. Never allocates.
ObstacleView nearest_obstacle(const Road& road, const std::vector<Obstacle>& obstacles, double machine_s_m,
                              double ee_s_m) noexcept;

class Road {
 public:
  explicit Road(const RoadShape& shape, double step_m = 0.05);
  /// [1/m] curvature at arc length s (+ left).
  double curvature(double s_m) const noexcept;
  /// [1/m^2] d kappa / ds.
  double curvature_slope(double s_m) const noexcept;
  /// Projects a world point; `hint` (index of the last foot point, kept by the caller) makes the
  /// search local. Beyond the ends the line continues straight. Never allocates.
  Frenet project(double x_W_m, double y_W_m, int& hint) const noexcept;
  /// World point and heading at arc length s (for plots and tests).
  void point(double s_m, double& x_W_m, double& y_W_m, double& heading_rad) const noexcept;

 private:
  RoadShape shape_;
  double step_m_;
  std::vector<double> x_, y_, psi_;
};

}  // namespace vmsim::shared
