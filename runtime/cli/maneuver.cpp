// `vmsim maneuver`: the vehicle model through a built-in manoeuvre, with a printed summary.
#include "runtime/cli/maneuver.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "generated/vehicle/vehicle_signals.h"
#include "runtime/log/csv_log.h"
#include "runtime/model/stepper.h"

namespace vmsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Piecewise-linear interpolation over (t, v) knots.
double ramp(double t, std::initializer_list<std::pair<double, double>> knots) {
  const auto* prev = knots.begin();
  if (t <= prev->first) return prev->second;
  for (const auto* k = knots.begin() + 1; k != knots.end(); ++k) {
    if (t <= k->first) {
      const double a = (t - prev->first) / (k->first - prev->first);
      return prev->second + a * (k->second - prev->second);
    }
    prev = k;
  }
  return prev->second;
}

}  // namespace

std::string check_maneuver_params(const ManeuverOptions& opt) {
  const gen::ModelInfo* info = find_model("vehicle");
  if (info == nullptr) return "the vehicle model is not linked into this build";
  const ModelInstance m(*info);
  for (const auto& [name, value] : opt.params) {
    try {
      if (std::string e = m.param_range_error(m.require_param(name), value); !e.empty()) return e;
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
  }
  return {};
}

ManeuverSummary run_vehicle_maneuver(const ManeuverOptions& opt) {
  const gen::ModelInfo* info = find_model("vehicle");
  if (info == nullptr) throw std::runtime_error("the vehicle model is not linked into this build");
  ModelInstance m(*info);
  for (const auto& [name, value] : opt.params) m.set_param(name, value);
  m.reset();
  Stepper stepper(m, opt.method, opt.substeps);

  namespace in = gen::vehicle::signals::in;
  namespace out = gen::vehicle::signals::out;
  const int i_steer = m.require_input(in::steering_wheel_angle_rad);
  // rear-wheel drive: the wheels rl and rr (index::wheel is fl, fr, rl, rr)
  const int i_drive[2] = {m.require_input(in::drive_torque_Nm[2]), m.require_input(in::drive_torque_Nm[3])};
  int i_brake[4];
  for (int k = 0; k < 4; ++k) i_brake[k] = m.require_input(in::brake_torque_Nm[k]);
  const int o_speed = m.require_output(out::chassis_vx_B_mps);
  const int o_ay = m.require_output(out::chassis_ay_B_mps2);
  const int o_roll = m.require_output(out::chassis_roll_rad);
  const int o_pitch = m.require_output(out::chassis_pitch_rad);
  const int o_x = m.require_output(out::chassis_x_W_m);
  const int o_y = m.require_output(out::chassis_y_W_m);
  const int o_yaw = m.require_output(out::chassis_yaw_rad);
  int o_load[4], o_slip[4];
  for (int k = 0; k < 4; ++k) {
    o_load[k] = m.require_output(out::wheel_load_N[k]);
    o_slip[k] = m.require_output(out::slip_x[k]);
  }

  CsvLog log;
  std::vector<double> row;
  if (!opt.csv_path.empty()) {
    std::vector<CsvLog::Column> cols{{"t", "s"}};
    for (int i = 0; i < info->num_inputs; ++i) cols.push_back({info->inputs[i].name, info->inputs[i].unit});
    for (int i = 0; i < info->num_outputs; ++i)
      cols.push_back({info->outputs[i].name, info->outputs[i].unit});
    log.open(opt.csv_path, cols);
    row.resize(cols.size());
  }

  const double dt = opt.step_s;
  const long n = std::lround(opt.duration_s / dt);
  ManeuverSummary s;
  double integ = 0.0;
  double brake_start_x = 0.0;
  bool braking = false;
  const auto wall0 = std::chrono::steady_clock::now();
  auto y = [&](int i) { return m.outputs()[static_cast<size_t>(i)]; };
  for (long k = 0; k < n; ++k) {
    const double t = m.time();
    // driver: speed profile, a gentle left curve, then a stop
    const double v_ref = ramp(t, {{2, 0}, {12, opt.speed_mps}, {30, opt.speed_mps}, {30.01, 0}});
    const double steer =
        ramp(t, {{14, 0}, {17, opt.steer_deg * kPi / 180}, {23, opt.steer_deg * kPi / 180}, {26, 0}});
    const bool stop = t >= 30.0;
    const double v = y(o_speed);
    double drive = 0.0;
    if (!stop && t >= 2.0) {
      const double e = v_ref - v;
      integ = std::clamp(integ + e * dt, -20.0, 20.0);
      drive = std::clamp(4000.0 * e + 800.0 * integ, -3000.0, 6000.0);
    }
    if (stop && !braking) {
      braking = true;
      brake_start_x = s.distance_m;
    }
    m.inputs()[static_cast<size_t>(i_steer)] = steer;
    for (int w : i_drive) m.inputs()[static_cast<size_t>(w)] = drive / 2;
    // brake pressure builds up over 0.3 s, as in an air brake [A]
    const double brake = stop ? opt.brake_Nm * std::min(1.0, (t - 30.0) / 0.3) : 0.0;
    for (int w : i_brake) m.inputs()[static_cast<size_t>(w)] = brake;

    if (!stepper.step(dt)) {
      const int bad = m.first_nonfinite_state();
      s.failure = "state " + std::string(info->states[bad].name) +
                  " turned non-finite at t = " + std::to_string(t) + " s";
      break;
    }
    s.distance_m += std::abs(y(o_speed)) * dt;
    s.max_speed_mps = std::max(s.max_speed_mps, y(o_speed));
    s.max_abs_ay_mps2 = std::max(s.max_abs_ay_mps2, std::abs(y(o_ay)));
    s.max_abs_roll_rad = std::max(s.max_abs_roll_rad, std::abs(y(o_roll)));
    s.max_abs_pitch_rad = std::max(s.max_abs_pitch_rad, std::abs(y(o_pitch)));
    for (int w = 0; w < 4; ++w) {
      s.min_wheel_load_N = std::min(s.min_wheel_load_N, y(o_load[w]));
      if (std::abs(y(o_speed)) > 0.5) s.max_abs_slip = std::max(s.max_abs_slip, std::abs(y(o_slip[w])));
    }
    if (log.is_open() && k % opt.log_every == 0) {
      size_t c = 0;
      row[c++] = m.time();
      for (double u : m.inputs()) row[c++] = u;
      for (double o : m.outputs()) row[c++] = o;
      log.write_row(row);
    }
  }
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  s.sim_s = m.time();
  s.final_x_m = y(o_x);
  s.final_y_m = y(o_y);
  s.final_yaw_rad = y(o_yaw);
  s.final_speed_mps = y(o_speed);
  s.stopping_distance_m = braking ? s.distance_m - brake_start_x : 0.0;
  if (log.is_open()) {
    if (s.failure.empty()) {
      log.close();
    } else {
      log.flush();
    }
  }
  return s;
}

void print_summary(const ManeuverOptions& o, const ManeuverSummary& s, std::FILE* out) {
  std::fprintf(out, "vmsim maneuver: vehicle model, %s with %d substep(s) at %.4g s\n",
               std::string(method_name(o.method)).c_str(), o.substeps, o.step_s);
  std::fprintf(
      out, "  manoeuvre: stand 2 s, accelerate to %.3g m/s, left curve (steering wheel %.3g deg), brake\n",
      o.speed_mps, o.steer_deg);
  std::fprintf(out, "  simulated             %10.3f s in %.3f s wall (%.1fx real time)\n", s.sim_s, s.wall_s,
               s.wall_s > 0 ? s.sim_s / s.wall_s : 0.0);
  std::fprintf(out, "  max speed             %10.3f m/s\n", s.max_speed_mps);
  std::fprintf(out, "  max |lateral accel.|  %10.3f m/s^2\n", s.max_abs_ay_mps2);
  std::fprintf(out, "  max |roll|            %10.4f rad\n", s.max_abs_roll_rad);
  std::fprintf(out, "  max |pitch|           %10.4f rad\n", s.max_abs_pitch_rad);
  std::fprintf(out, "  min wheel load        %10.0f N\n", s.min_wheel_load_N);
  std::fprintf(out, "  max |slip| (v > 0.5)  %10.4f\n", s.max_abs_slip);
  std::fprintf(out, "  distance travelled    %10.3f m\n", s.distance_m);
  std::fprintf(out, "  stopping distance     %10.3f m\n", s.stopping_distance_m);
  std::fprintf(out, "  final position        %10.3f m, %.3f m, yaw %.4f rad, speed %.2e m/s\n", s.final_x_m,
               s.final_y_m, s.final_yaw_rad, s.final_speed_mps);
  if (!s.failure.empty()) std::fprintf(out, "  FAILED: %s\n", s.failure.c_str());
}

}  // namespace vmsim
