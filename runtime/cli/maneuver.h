#pragma once

#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "runtime/integrate/integrator.h"

namespace vmsim {

/// The built-in vehicle manoeuvre of `vmsim maneuver`: stand, accelerate, a gentle left curve, brake.
struct ManeuverOptions {
  Method method = Method::kRk4;
  int substeps = 1;
  double step_s = 0.0005;                              ///< [s] tick (2 kHz)
  double duration_s = 45.0;                            ///< [s]
  double speed_mps = 5.0;                              ///< [m/s] cruise speed
  double steer_deg = 180.0;                            ///< [deg] steering-wheel angle in the curve
  double brake_Nm = 4000.0;                            ///< [N m] brake torque per wheel when stopping
  std::string csv_path;                                ///< optional CSV log of inputs and outputs
  int log_every = 20;                                  ///< log every N-th tick (20 -> 100 Hz)
  std::vector<std::pair<std::string, double>> params;  ///< parameter overrides by name
};

struct ManeuverSummary {
  double sim_s = 0, wall_s = 0;
  double max_speed_mps = 0, max_abs_ay_mps2 = 0, max_abs_roll_rad = 0, max_abs_pitch_rad = 0;
  double min_wheel_load_N = std::numeric_limits<double>::infinity();
  double max_abs_slip = 0, stopping_distance_m = 0, distance_m = 0;
  double final_x_m = 0, final_y_m = 0, final_yaw_rad = 0, final_speed_mps = 0;
  std::string failure;  ///< empty when the run completed
};

/// "" when every parameter override names a vehicle parameter and lies in its range, else what is wrong.
std::string check_maneuver_params(const ManeuverOptions& options);
ManeuverSummary run_vehicle_maneuver(const ManeuverOptions& options);
void print_summary(const ManeuverOptions& options, const ManeuverSummary& summary, std::FILE* out);

}  // namespace vmsim
