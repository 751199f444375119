#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "runtime/viewer/geometry.h"

/// The 3D view: road, truck, arm, references and obstacle, drawn with OpenGL 3.3 straight into a
/// rectangle of the window's framebuffer, under the UI (no offscreen target to copy: with a
/// software renderer every pixel counts). Needs a current GL context for every call but orbit().
namespace vmsim::viewer {

/// Orbit camera around a target point: mouse drag turns, right/middle drag pans, wheel zooms.
struct Camera {
  double yaw_rad = -2.3;     ///< azimuth of the eye around the target (0: eye on +x)
  double pitch_rad = 0.45;   ///< elevation of the eye
  double distance_m = 22.0;  ///< eye to target
  Vec3 pan_W;                ///< offset of the target from the followed point
  bool follow = true;        ///< target follows the chassis

  void orbit(double dx_px, double dy_px);
  void pan(double dx_px, double dy_px);
  void zoom(double wheel_steps);
};

/// What to draw in one frame, in world coordinates.
struct SceneInput {
  Links links;
  Geometry geometry;
  std::vector<Vec3> road_centre_W;  ///< centre line of the road, in order of travel (z = 0)
  bool road_from_signals = false;   ///< true: from the road task's signals; false: straight along x
  bool has_tool_ref = false;
  Vec3 tool_ref_W;
  std::vector<Vec3> tool_ref_trail_W;  ///< recent end-effector reference points
  bool has_vehicle_ref = false;
  std::vector<Vec3> vehicle_ref_path_W;  ///< recent reference points, oldest first
  Vec3 vehicle_ref_W;
  bool has_obstacle = false;
  Vec3 obstacle_W;  ///< obstacle centre on the road
  double obstacle_radius_m = 0.5;
  std::vector<Vec3> tip_trail_W;  ///< recent end-effector positions
  bool stale = false;             ///< no data: drawn greyed
};

/// Machine colours (the screenshot test looks for them).
inline constexpr std::array<float, 3> kChassisColour{0.95f, 0.50f, 0.05f};
inline constexpr std::array<float, 3> kArmColour{0.98f, 0.80f, 0.10f};

class SceneRenderer {
 public:
  SceneRenderer();
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  /// Draws into the rectangle (x, y: lower left corner, GL window coordinates; width x height
  /// pixels) of the current framebuffer, which needs a depth buffer. Leaves depth test off and the
  /// viewport changed.
  void render(const SceneInput& in, const Camera& cam, int x, int y, int width, int height);

 private:
  struct Vertex {
    float pos[3], normal[3], colour[3];
  };
  void add_triangle(Vec3 a, Vec3 b, Vec3 c, const std::array<float, 3>& colour);
  void add_quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d, const std::array<float, 3>& colour);
  void add_box(const Pose& frame, Vec3 min, Vec3 max, const std::array<float, 3>& colour);
  /// A cylinder along the frame's axis (0 x, 1 y, 2 z) from `from` over `length`.
  void add_cylinder(const Pose& frame, int axis, Vec3 from, double length, double radius,
                    const std::array<float, 3>& colour);
  void add_sphere(Vec3 centre, double radius, const std::array<float, 3>& colour);
  /// A flat band along a polyline, `offset` to its left, `lift` above z; with dash_m > 0 only
  /// every other dash_m of it.
  void add_ribbon(const std::vector<Vec3>& points, double half_width, double lift,
                  const std::array<float, 3>& colour, double offset = 0.0, double dash_m = 0.0);
  void build(const SceneInput& in);

  std::vector<Vertex> vertices_;
  std::uint32_t program_ = 0, vao_ = 0, vbo_ = 0;
  int u_view_proj_ = -1, u_light_ = -1, u_grey_ = -1;
};

}  // namespace vmsim::viewer
