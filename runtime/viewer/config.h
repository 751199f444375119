#pragma once

#include <string>
#include <vector>

/// What the viewer shows, by signal name: the plot panels and the scene's references. Defaults
/// in default_config() (docs/viewer.md lists them); a YAML file (--config) replaces them.
namespace vmsim::viewer {

/// One line of a plot: a signal, its legend label, and a factor from the signal's unit to the
/// plot's (e.g. 57.3 for rad -> deg).
struct SeriesSpec {
  std::string signal;
  std::string label;
  double scale = 1.0;
  bool dashed = false;  ///< drawn dashed (desired values, references)
};

struct PlotSpec {
  std::string title;
  std::string unit;  ///< of the plotted values, after scale
  std::vector<SeriesSpec> series;
};

/// Signal names the 3D view reads for the road, the references and the obstacle. A reference is
/// drawn when its signals arrive: in road coordinates (the shared-control road task's lateral
/// offsets, + left) or in world coordinates.
struct SceneSpec {
  // The road: arc length and lateral offset of the vehicle reference point, the curvature there
  // and the chassis heading relative to the road. Missing: a straight road along world x.
  std::string road_s = "road.s_m", road_vehicle_lateral = "road.vehicle_lateral_m",
              road_kappa = "road.kappa_1pm";
  std::string road_heading_error = "err.heading_rad";
  double ref_point_behind_cog_m = 2.5;  ///< [m] where road.vehicle_lateral_m is measured (rear axle)
  // References in road coordinates.
  std::string vehicle_ref_lateral = "ref.vehicle_lateral_m";
  std::string tool_lateral = "road.ee_lateral_m", tool_ref_lateral = "ref.ee_lateral_m";
  // References in world coordinates.
  std::string vehicle_ref_x = "ref.vehicle_x_W_m", vehicle_ref_y = "ref.vehicle_y_W_m";
  std::string tool_ref_x = "ref.tool_x_W_m", tool_ref_y = "ref.tool_y_W_m", tool_ref_z = "ref.tool_z_W_m";
  std::string obstacle_x = "obstacle.x_W_m", obstacle_y = "obstacle.y_W_m",
              obstacle_radius = "obstacle.radius_m";
  /// Signal whose value is the automation mode, and the text of each value (0, 1, 2 ...); values
  /// without a text are shown as numbers. Default: the shared-control automation's design.
  std::string automation_mode = "automation.design";
  std::vector<std::string> automation_mode_labels{"none", "non-cooperative", "cooperative"};
};

struct ViewerConfig {
  std::vector<PlotSpec> plots;
  SceneSpec scene;
  double window_s = 20.0;   ///< [s] time span of the plots
  double history_s = 60.0;  ///< [s] history kept per signal
};

/// The automation mode as text: the label of the signal's value, "" when the signal is missing.
std::string automation_mode_text(const SceneSpec& scene, bool present, double value);

/// Roll and pitch, joint velocities (desired dashed), pressures, flows, tracking errors.
ViewerConfig default_config();
/// Reads a YAML file (keys as in docs/viewer.md); errors name file, line and key.
ViewerConfig load_config(const std::string& path);
/// The same from YAML text; `name` stands for the file in errors.
ViewerConfig parse_config(const std::string& text, const std::string& name);

}  // namespace vmsim::viewer
