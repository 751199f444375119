#include "runtime/shared/road.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vmsim::shared {

double LateralProfile::at(double s_m) const noexcept {
  double r = base_m;
  for (const auto& st : steps) {
    const double t = std::clamp((s_m - st.at_m) / st.width_m + 0.5, 0.0, 1.0);
    r += st.amplitude_m * t * t * t * (10.0 - 15.0 * t + 6.0 * t * t);
  }
  return r;
}

ObstacleView nearest_obstacle(const Road& road, const std::vector<Obstacle>& obstacles, double machine_s_m,
                              double ee_s_m) noexcept {
  const Obstacle* best = nullptr;
  for (const auto& o : obstacles)
    if (o.at_m + o.length_m >= machine_s_m && (!best || o.at_m < best->at_m)) best = &o;
  ObstacleView v;
  if (!best) return v;
  const double s = std::clamp(ee_s_m, best->at_m, best->at_m + best->length_m);
  double x = 0.0, y = 0.0, heading = 0.0;
  road.point(s, x, y, heading);
  v.present = true;
  v.x_W_m = x - best->lateral_m * std::sin(heading);
  v.y_W_m = y + best->lateral_m * std::cos(heading);
  v.radius_m = best->radius_m;
  return v;
}

Road::Road(const RoadShape& shape, double step_m) : shape_(shape), step_m_(step_m) {
  if (!(step_m > 0) || !(shape.length_m > step_m) || shape.clothoid_m < 0 || shape.arc_m < 0 ||
      std::abs(shape.radius_m) < 1.0) {
    throw std::invalid_argument("road: step > 0, length > step, clothoid and arc >= 0, |radius| >= 1 m");
  }
  const auto n = static_cast<size_t>(std::ceil(shape.length_m / step_m)) + 1;
  x_.resize(n);
  y_.resize(n);
  psi_.resize(n);
  x_[0] = shape.origin_x_W_m;
  y_[0] = shape.origin_y_W_m;
  psi_[0] = shape.origin_heading_rad;
  // Midpoint rule over each step: exact heading, second-order position.
  for (size_t i = 1; i < n; ++i) {
    const double s0 = static_cast<double>(i - 1) * step_m;
    const double k0 = curvature(s0), k1 = curvature(s0 + step_m), km = curvature(s0 + 0.5 * step_m);
    const double dpsi = step_m * (k0 + 4.0 * km + k1) / 6.0;
    const double psi_mid = psi_[i - 1] + 0.5 * step_m * (k0 + km) / 2.0;
    x_[i] = x_[i - 1] + step_m * std::cos(psi_mid);
    y_[i] = y_[i - 1] + step_m * std::sin(psi_mid);
    psi_[i] = psi_[i - 1] + dpsi;
  }
}

double Road::curvature(double s_m) const noexcept {
  const double k = 1.0 / shape_.radius_m;
  const double a = shape_.curve_start_m, c = shape_.clothoid_m, r = shape_.arc_m;
  if (s_m <= a || s_m >= a + 2 * c + r) return 0.0;
  if (s_m < a + c) return c > 0 ? k * (s_m - a) / c : k;
  if (s_m <= a + c + r) return k;
  return c > 0 ? k * (a + 2 * c + r - s_m) / c : k;
}

double Road::curvature_slope(double s_m) const noexcept {
  const double k = 1.0 / shape_.radius_m;
  const double a = shape_.curve_start_m, c = shape_.clothoid_m, r = shape_.arc_m;
  if (c <= 0) return 0.0;
  if (s_m > a && s_m < a + c) return k / c;
  if (s_m > a + c + r && s_m < a + 2 * c + r) return -k / c;
  return 0.0;
}

Frenet Road::project(double x, double y, int& hint) const noexcept {
  const int n = static_cast<int>(x_.size());
  int i = std::clamp(hint, 0, n - 1);
  auto d2 = [&](int k) {
    const double dx = x - x_[static_cast<size_t>(k)], dy = y - y_[static_cast<size_t>(k)];
    return dx * dx + dy * dy;
  };
  // Local descent: the foot point moves a few steps per call.
  while (i + 1 < n && d2(i + 1) < d2(i)) ++i;
  while (i > 0 && d2(i - 1) < d2(i)) --i;
  hint = i;
  const auto k = static_cast<size_t>(i);
  const double c = std::cos(psi_[k]), s = std::sin(psi_[k]);
  const double dx = x - x_[k], dy = y - y_[k];
  const double along = dx * c + dy * s;  // within half a step, or beyond an end (straight there)
  const double kap = curvature(static_cast<double>(i) * step_m_);
  Frenet f;
  f.s_m = static_cast<double>(i) * step_m_ + along;
  f.heading_rad = psi_[k] + kap * along;
  f.lateral_m = -dx * s + dy * c - 0.5 * kap * along * along;
  return f;
}

void Road::point(double s_m, double& x, double& y, double& heading) const noexcept {
  const int n = static_cast<int>(x_.size());
  const int i = std::clamp(static_cast<int>(std::floor(s_m / step_m_)), 0, n - 1);
  const auto k = static_cast<size_t>(i);
  const double ds = s_m - static_cast<double>(i) * step_m_;
  x = x_[k] + ds * std::cos(psi_[k]);
  y = y_[k] + ds * std::sin(psi_[k]);
  heading = psi_[k] + curvature(s_m) * ds;
}

}  // namespace vmsim::shared
