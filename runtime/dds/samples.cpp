#include "runtime/dds/samples.h"

#include <cmath>

#include "generated/plant/plant_signals.h"

namespace vmsim::dds {

namespace {

constexpr bool joints_are_the_plants() {
  const auto& joint = gen::plant::signals::index::joint;
  if (std::size(joint) != kJoints.size()) return false;
  for (size_t j = 0; j < kJoints.size(); ++j) {
    if (joint[j] != kJoints[j]) return false;
  }
  return true;
}
static_assert(joints_are_the_plants(), "the published joints must be the plant's joints, in order");
}  // namespace

Time to_time(double t_s) noexcept {
  double sec = std::floor(t_s);
  auto ns = static_cast<long long>(std::llround((t_s - sec) * 1e9));
  if (ns >= 1000000000LL) {
    ns -= 1000000000LL;
    sec += 1.0;
  }
  Time t;
  t.sec = static_cast<std::int32_t>(sec);
  t.nanosec = static_cast<std::uint32_t>(ns);
  return t;
}

double to_seconds(const Time& t) noexcept {
  return static_cast<double>(t.sec) + 1e-9 * static_cast<double>(t.nanosec);
}

Quat quat_from_rpy(double roll_rad, double pitch_rad, double yaw_rad) noexcept {
  const double cr = std::cos(0.5 * roll_rad), sr = std::sin(0.5 * roll_rad);
  const double cp = std::cos(0.5 * pitch_rad), sp = std::sin(0.5 * pitch_rad);
  const double cy = std::cos(0.5 * yaw_rad), sy = std::sin(0.5 * yaw_rad);
  return {sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy, cr * cp * sy - sr * sp * cy,
          cr * cp * cy + sr * sp * sy};
}

Quat quat_axis_angle(double ax, double ay, double az, double angle_rad) noexcept {
  const double s = std::sin(0.5 * angle_rad);
  return {ax * s, ay * s, az * s, std::cos(0.5 * angle_rad)};
}

Quat multiply(const Quat& a, const Quat& b) noexcept {
  return {a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y, a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
          a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w, a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z};
}

std::array<double, 3> rotate(const Quat& q, const std::array<double, 3>& v) noexcept {
  const Quat p{v[0], v[1], v[2], 0.0};
  const Quat r = multiply(multiply(q, p), Quat{-q.x, -q.y, -q.z, q.w});
  return {r.x, r.y, r.z};
}

Quat rotation(const kinematics::JointFrame& f) noexcept {
  return quat_axis_angle(f.axis.x, f.axis.y, f.axis.z, f.angle_rad);
}

std::uint32_t layout_id(const std::vector<std::string>& names) noexcept {
  std::uint32_t h = 2166136261u;
  for (const auto& n : names) {
    for (char c : n) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
    h = (h ^ 0u) * 16777619u;
  }
  return h;
}

}  // namespace vmsim::dds
