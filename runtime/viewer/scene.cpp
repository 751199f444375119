#include "runtime/viewer/scene.h"

#define GL_GLEXT_PROTOTYPES 1
#include <GL/gl.h>
#include <GL/glext.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>
#include <string>

namespace vmsim::viewer {

namespace {

constexpr std::array<float, 3> kRoad{0.32f, 0.32f, 0.34f};
constexpr std::array<float, 3> kGrass{0.30f, 0.50f, 0.22f};
constexpr std::array<float, 3> kMarking{0.92f, 0.92f, 0.88f};
constexpr std::array<float, 3> kTyre{0.10f, 0.10f, 0.10f};
constexpr std::array<float, 3> kFrame{0.25f, 0.25f, 0.28f};
constexpr std::array<float, 3> kGlass{0.15f, 0.25f, 0.40f};
constexpr std::array<float, 3> kToolRef{0.05f, 0.90f, 0.95f};  // cyan: stands out on road and grass
constexpr std::array<float, 3> kVehicleRef{0.20f, 0.55f, 1.00f};
constexpr std::array<float, 3> kObstacle{0.85f, 0.10f, 0.10f};
constexpr std::array<float, 3> kTrail{0.85f, 0.30f, 0.85f};

constexpr double kRoadHalfWidth_m = 3.5;

// Lit per vertex: every triangle is flat (its three vertices share its normal), so this is the
// same picture as per-pixel lighting, and the fragment shader, run for every pixel (on the CPU
// with a software renderer), only passes the colour on.
const char* kVertexShader = R"(#version 330 core
layout(location = 0) in vec3 pos;
layout(location = 1) in vec3 normal;
layout(location = 2) in vec3 colour;
uniform mat4 view_proj;
uniform vec3 light;
uniform float grey;
flat out vec3 v_colour;
void main() {
  gl_Position = view_proj * vec4(pos, 1.0);
  float d = abs(dot(normalize(normal), light));
  vec3 c = colour * (0.45 + 0.55 * d);
  float l = dot(c, vec3(0.3, 0.59, 0.11));
  v_colour = mix(c, vec3(l), grey);
}
)";

const char* kFragmentShader = R"(#version 330 core
flat in vec3 v_colour;
out vec4 frag;
void main() { frag = vec4(v_colour, 1.0); }
)";

constexpr double kFovy_rad = 0.8;

/// The vertex shader's colour of a face whose normal makes |cos| = d with the light.
std::array<float, 3> shade(const std::array<float, 3>& colour, double d, float grey) {
  const float k = static_cast<float>(0.45 + 0.55 * d);
  const std::array<float, 3> c{colour[0] * k, colour[1] * k, colour[2] * k};
  const float l = 0.3f * c[0] + 0.59f * c[1] + 0.11f * c[2];
  return {c[0] + grey * (l - c[0]), c[1] + grey * (l - c[1]), c[2] + grey * (l - c[2])};
}

GLuint compile(GLenum type, const char* source) {
  const GLuint s = glCreateShader(type);
  glShaderSource(s, 1, &source, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[1024];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw std::runtime_error(std::string("viewer: shader does not compile: ") + log);
  }
  return s;
}

Vec3 cross(Vec3 a, Vec3 b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
double dot(Vec3 a, Vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Vec3 normalized(Vec3 a) {
  const double n = std::sqrt(dot(a, a));
  return n > 0.0 ? (1.0 / n) * a : Vec3{0, 0, 1};
}

/// Column-major 4x4 for GL.
using Mat4 = std::array<float, 16>;

Mat4 multiply(const Mat4& a, const Mat4& b) {
  Mat4 out{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) {
      float s = 0.0f;
      for (int k = 0; k < 4; ++k) s += a[static_cast<size_t>(k * 4 + r)] * b[static_cast<size_t>(c * 4 + k)];
      out[static_cast<size_t>(c * 4 + r)] = s;
    }
  return out;
}

Mat4 perspective(double fovy_rad, double aspect, double near_m, double far_m) {
  const double f = 1.0 / std::tan(fovy_rad / 2.0);
  Mat4 m{};
  m[0] = static_cast<float>(f / aspect);
  m[5] = static_cast<float>(f);
  m[10] = static_cast<float>((far_m + near_m) / (near_m - far_m));
  m[11] = -1.0f;
  m[14] = static_cast<float>(2.0 * far_m * near_m / (near_m - far_m));
  return m;
}

Mat4 look_at(Vec3 eye, Vec3 target, Vec3 up) {
  const Vec3 f = normalized(target - eye);
  const Vec3 s = normalized(cross(f, up));
  const Vec3 u = cross(s, f);
  Mat4 m{};
  m[0] = static_cast<float>(s.x);
  m[4] = static_cast<float>(s.y);
  m[8] = static_cast<float>(s.z);
  m[1] = static_cast<float>(u.x);
  m[5] = static_cast<float>(u.y);
  m[9] = static_cast<float>(u.z);
  m[2] = static_cast<float>(-f.x);
  m[6] = static_cast<float>(-f.y);
  m[10] = static_cast<float>(-f.z);
  m[12] = static_cast<float>(-dot(s, eye));
  m[13] = static_cast<float>(-dot(u, eye));
  m[14] = static_cast<float>(dot(f, eye));
  m[15] = 1.0f;
  return m;
}

}  // namespace

void Camera::orbit(double dx_px, double dy_px) {
  yaw_rad -= 0.008 * dx_px;
  pitch_rad = std::clamp(pitch_rad + 0.008 * dy_px, 0.02, 1.5);
}

void Camera::pan(double dx_px, double dy_px) {
  // In the ground plane, scaled with the distance so the point under the mouse roughly follows it.
  const double k = 0.0015 * distance_m;
  const Vec3 right{-std::sin(yaw_rad), std::cos(yaw_rad), 0.0};
  const Vec3 forward{-std::cos(yaw_rad), -std::sin(yaw_rad), 0.0};
  pan_W = pan_W + (-k * dx_px) * right + (k * dy_px) * forward;
}

void Camera::zoom(double wheel_steps) {
  distance_m = std::clamp(distance_m * std::pow(0.9, wheel_steps), 3.0, 300.0);
}

SceneRenderer::SceneRenderer() {
  const GLuint vs = compile(GL_VERTEX_SHADER, kVertexShader);
  const GLuint fs = compile(GL_FRAGMENT_SHADER, kFragmentShader);
  program_ = glCreateProgram();
  glAttachShader(program_, vs);
  glAttachShader(program_, fs);
  glLinkProgram(program_);
  glDeleteShader(vs);
  glDeleteShader(fs);
  GLint ok = 0;
  glGetProgramiv(program_, GL_LINK_STATUS, &ok);
  if (!ok) throw std::runtime_error("viewer: shader program does not link");
  u_view_proj_ = glGetUniformLocation(program_, "view_proj");
  u_light_ = glGetUniformLocation(program_, "light");
  u_grey_ = glGetUniformLocation(program_, "grey");

  glGenVertexArrays(1, &vao_);
  glGenBuffers(1, &vbo_);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  for (GLuint i = 0; i < 3; ++i) {
    glEnableVertexAttribArray(i);
    glVertexAttribPointer(i, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex),
                          reinterpret_cast<const void*>(static_cast<std::uintptr_t>(i * 3 * sizeof(float))));
  }
  glBindVertexArray(0);
  vertices_.reserve(20000);
}

SceneRenderer::~SceneRenderer() {
  glDeleteBuffers(1, &vbo_);
  glDeleteVertexArrays(1, &vao_);
  glDeleteProgram(program_);
}

void SceneRenderer::add_triangle(Vec3 a, Vec3 b, Vec3 c, const std::array<float, 3>& col) {
  const Vec3 n = normalized(cross(b - a, c - a));
  for (const Vec3& p : {a, b, c})
    vertices_.push_back({{static_cast<float>(p.x), static_cast<float>(p.y), static_cast<float>(p.z)},
                         {static_cast<float>(n.x), static_cast<float>(n.y), static_cast<float>(n.z)},
                         {col[0], col[1], col[2]}});
}

void SceneRenderer::add_quad(Vec3 a, Vec3 b, Vec3 c, Vec3 d, const std::array<float, 3>& col) {
  add_triangle(a, b, c, col);
  add_triangle(a, c, d, col);
}

void SceneRenderer::add_box(const Pose& f, Vec3 lo, Vec3 hi, const std::array<float, 3>& col) {
  Vec3 v[8];
  for (int i = 0; i < 8; ++i)
    v[i] = f.apply({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
  add_quad(v[0], v[2], v[3], v[1], col);  // bottom
  add_quad(v[4], v[5], v[7], v[6], col);  // top
  add_quad(v[0], v[1], v[5], v[4], col);  // -y
  add_quad(v[2], v[6], v[7], v[3], col);  // +y
  add_quad(v[0], v[4], v[6], v[2], col);  // -x
  add_quad(v[1], v[3], v[7], v[5], col);  // +x
}

void SceneRenderer::add_cylinder(const Pose& f, int axis, Vec3 from, double length, double r,
                                 const std::array<float, 3>& col) {
  constexpr int kSides = 16;
  auto point = [&](double along, double angle) {
    const double a = r * std::cos(angle), b = r * std::sin(angle);
    Vec3 local = from;
    if (axis == 0) local = local + Vec3{along, a, b};
    if (axis == 1) local = local + Vec3{a, along, b};
    if (axis == 2) local = local + Vec3{a, b, along};
    return f.apply(local);
  };
  const Vec3 dir{axis == 0 ? length : 0.0, axis == 1 ? length : 0.0, axis == 2 ? length : 0.0};
  const Vec3 c0 = f.apply(from), c1 = f.apply(from + dir);
  for (int i = 0; i < kSides; ++i) {
    const double a0 = 2.0 * std::numbers::pi * i / kSides, a1 = 2.0 * std::numbers::pi * (i + 1) / kSides;
    add_quad(point(0.0, a0), point(0.0, a1), point(length, a1), point(length, a0), col);
    add_triangle(c0, point(0.0, a1), point(0.0, a0), col);
    add_triangle(c1, point(length, a0), point(length, a1), col);
  }
}

void SceneRenderer::add_sphere(Vec3 c, double r, const std::array<float, 3>& col) {
  constexpr int kRings = 8, kSides = 12;
  auto point = [&](int ring, int side) {
    const double th = std::numbers::pi * ring / kRings, ph = 2.0 * std::numbers::pi * side / kSides;
    return c + r * Vec3{std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)};
  };
  for (int i = 0; i < kRings; ++i)
    for (int j = 0; j < kSides; ++j)
      add_quad(point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1), col);
}

void SceneRenderer::add_ribbon(const std::vector<Vec3>& pts, double hw, double lift,
                               const std::array<float, 3>& col, double offset, double dash_m) {
  double along = 0.0;
  for (size_t i = 1; i < pts.size(); ++i) {
    const Vec3 a = pts[i - 1], b = pts[i];
    const Vec3 d = b - a;
    const double len = std::sqrt(dot(d, d));
    if (len < 1e-4) continue;
    const double a_along = along;
    along += len;
    if (dash_m > 0.0 && static_cast<long>(std::floor(a_along / dash_m)) % 2 != 0) continue;
    const Vec3 left = normalized(cross({0, 0, 1}, d));
    const Vec3 side = hw * left, shift = offset * left + Vec3{0, 0, lift};
    add_quad(a - side + shift, b - side + shift, b + side + shift, a + side + shift, col);
  }
}

void SceneRenderer::build(const SceneInput& in) {
  vertices_.clear();
  const Geometry& g = in.geometry;
  const Links& l = in.links;

  // Truck, in the chassis frame (origin at the centre of gravity, road at z = -cog_height).
  const Pose& C = l.chassis;
  const double h = g.cog_height_m;
  const double xf = g.cog_to_front_axle_m, xr = g.cog_to_front_axle_m - g.wheelbase_m;
  add_box(C, {xr - 1.3, -0.45, 0.85 - h}, {xf + 1.0, 0.45, 1.1 - h}, kFrame);         // frame rails
  add_box(C, {xr - 1.3, -1.2, 1.1 - h}, {xf - 0.55, 1.2, 1.25 - h}, kChassisColour);  // platform
  add_box(C, {xf - 0.5, -1.2, 1.0 - h}, {xf + 1.3, 1.2, 3.0 - h}, kChassisColour);    // cab
  add_box(C, {xf + 1.3, -1.0, 2.1 - h}, {xf + 1.32, 1.0, 2.8 - h}, kGlass);           // windscreen
  for (double x : {xf, xr})
    for (double side : {1.0, -1.0}) {
      const double track = x == xf ? g.track_front_m : g.track_rear_m;
      add_cylinder(C, 1, {x, side * track / 2.0 - 0.15, g.tire_radius_m - h}, 0.3, g.tire_radius_m, kTyre);
    }

  // Arm: slew column, boom, arm, tool with its mower head.
  add_cylinder(l.slew, 2, {0, 0, 0}, g.arm.boom_pivot_height_m, 0.4, kArmColour);
  add_box(l.slew, {0.0, -0.25, g.arm.boom_pivot_height_m - 0.3},
          {g.arm.boom_pivot_radius_m + 0.2, 0.25, g.arm.boom_pivot_height_m + 0.2}, kArmColour);
  add_box(l.boom, {-0.2, -0.17, -0.2}, {g.arm.boom_length_m + 0.15, 0.17, 0.2}, kArmColour);
  add_box(l.arm, {-0.15, -0.14, -0.15}, {g.arm.arm_length_m + 0.1, 0.14, 0.15}, kArmColour);
  add_box(l.tool, {-0.1, -0.12, -0.12}, {g.arm.tool_length_m * 0.6, 0.12, 0.12}, kArmColour);
  add_box(l.tool, {g.arm.tool_length_m * 0.6, -0.7, -0.25}, {g.arm.tool_length_m, 0.7, 0.1},
          kChassisColour);  // mower head

  // References and the obstacle.
  // The trails on the ground (seen from above, a ribbon at the tip's height would be edge-on).
  auto on_ground = [](std::vector<Vec3> pts) {
    for (Vec3& p : pts) p.z = 0.0;
    return pts;
  };
  if (in.tip_trail_W.size() > 1) add_ribbon(on_ground(in.tip_trail_W), 0.08, 0.03, kTrail);
  if (in.tool_ref_trail_W.size() > 1) add_ribbon(on_ground(in.tool_ref_trail_W), 0.12, 0.04, kToolRef);
  if (in.has_tool_ref) {
    add_sphere(in.tool_ref_W, 0.3, kToolRef);
    add_box(Pose{{1, 0, 0, 0, 1, 0, 0, 0, 1}, {in.tool_ref_W.x, in.tool_ref_W.y, 0.0}}, {-0.03, -0.03, 0.0},
            {0.03, 0.03, std::max(0.0, in.tool_ref_W.z)}, kToolRef);
  }
  if (in.has_vehicle_ref) {
    if (in.vehicle_ref_path_W.size() > 1) add_ribbon(in.vehicle_ref_path_W, 0.15, 0.02, kVehicleRef);
    add_cylinder(Pose{}, 2, in.vehicle_ref_W, 0.3, 0.35, kVehicleRef);
  }
  if (in.has_obstacle) add_cylinder(Pose{}, 2, in.obstacle_W, 1.0, in.obstacle_radius_m, kObstacle);
  // Last, front to back: markings (dashes anchored to the road), the road along its centre line
  // (the grass is the clear colour, render()). What is hidden then fails the depth test before it
  // is shaded, instead of each layer being painted over the one before.
  for (double side : {-1.0, 1.0})
    add_ribbon(in.road_centre_W, 0.08, 0.01, kMarking, side * (kRoadHalfWidth_m - 0.2));
  add_ribbon(in.road_centre_W, 0.06, 0.01, kMarking, 0.0, 4.0);
  add_ribbon(in.road_centre_W, kRoadHalfWidth_m, 0.0, kRoad);
}

void SceneRenderer::render(const SceneInput& in, const Camera& cam, int x, int y, int width, int height) {
  width = std::max(width, 16);
  height = std::max(height, 16);
  build(in);

  const Vec3 follow = cam.follow ? Vec3{in.links.chassis.p.x, in.links.chassis.p.y, 1.5} : Vec3{0, 0, 1.5};
  const Vec3 target = follow + cam.pan_W;
  const Vec3 eye = target + cam.distance_m * Vec3{std::cos(cam.pitch_rad) * std::cos(cam.yaw_rad),
                                                  std::cos(cam.pitch_rad) * std::sin(cam.yaw_rad),
                                                  std::sin(cam.pitch_rad)};
  const Mat4 vp = multiply(perspective(kFovy_rad, static_cast<double>(width) / height, 0.5, 600.0),
                           look_at(eye, target, {0, 0, 1}));
  const Vec3 light = normalized({0.4, 0.3, 0.85});
  const float grey = in.stale ? 0.85f : 0.0f;

  glViewport(x, y, width, height);
  glEnable(GL_SCISSOR_TEST);  // the clear, only the view's rectangle
  glScissor(x, y, width, height);
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  // The grass is an endless plane: the clear colour, lit as the shader lights a horizontal face,
  // up to the horizon, then the sky. The camera does not roll, so the horizon is a row of pixels:
  // at the direction pitch_rad above the view's axis. Clearing costs next to nothing per pixel,
  // a ground quad over most of the view (shaded on the CPU by a software renderer) does.
  const std::array<float, 3> grass = shade(kGrass, std::abs(light.z), grey);
  glClearColor(grass[0], grass[1], grass[2], 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const double horizon_ndc = std::tan(cam.pitch_rad) / std::tan(kFovy_rad / 2.0);
  if (horizon_ndc < 1.0) {
    const int sky_y = y + static_cast<int>(std::ceil((horizon_ndc + 1.0) / 2.0 * height));
    glScissor(x, sky_y, width, y + height - sky_y);
    glClearColor(0.62f, 0.75f, 0.90f, 1.0f);  // sky
    glClear(GL_COLOR_BUFFER_BIT);
    glScissor(x, y, width, height);
  }
  glUseProgram(program_);
  glUniformMatrix4fv(u_view_proj_, 1, GL_FALSE, vp.data());
  glUniform3f(u_light_, static_cast<float>(light.x), static_cast<float>(light.y),
              static_cast<float>(light.z));
  glUniform1f(u_grey_, grey);
  glBindVertexArray(vao_);
  glBindBuffer(GL_ARRAY_BUFFER, vbo_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(vertices_.size() * sizeof(Vertex)), vertices_.data(),
               GL_STREAM_DRAW);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(vertices_.size()));
  glBindVertexArray(0);
  glUseProgram(0);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_SCISSOR_TEST);
}

}  // namespace vmsim::viewer
