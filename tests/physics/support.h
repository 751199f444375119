#pragma once

#include <complex>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/integrate/integrator.h"
#include "vehicle/vehicle.h"

namespace vmsim::test {

namespace veh = gen::vehicle;

/// The generated vehicle stepped at 2 kHz either by its own baked-in RK4 step() or by a runtime
/// integrator (to compare solvers). Outputs in m.Y are those at m.t_s after each step.
class VehicleRig {
 public:
  /// method empty: the generated step() with its baked-in solver.
  explicit VehicleRig(std::optional<Method> method = std::nullopt, double step_s = veh::kBakedStep_s);

  veh::Model m;

  /// Re-initialises the states from the current parameters (keeps P and U).
  void reset();
  /// One tick. Returns false when a state turned non-finite (then `failure` says which).
  bool step();
  /// Runs for `seconds`, calling `each(rig)` before every tick; stops early on failure.
  bool run(double seconds, const std::function<void(VehicleRig&)>& each = {});

  double h() const { return h_; }
  std::string failure;

  /// Total mass of the vehicle and the distances of its centre of gravity to the axles.
  double total_mass() const;
  double front_static_load_N() const;  ///< sum of both front wheel loads, flat ground
  double rear_static_load_N() const;

 private:
  std::unique_ptr<Integrator> integrator_;
  double h_;
};

/// PI speed controller on the rear drive torque (body-x speed), for driving tests.
struct SpeedController {
  double kp = 4000.0, ki = 800.0, integral = 0.0;
  double command(double v_ref, double v, double dt);
};

}  // namespace vmsim::test

namespace vmsim::test {

/// Eigenvalues of the finite-difference Jacobian of the vehicle's derivatives at its current
/// state and inputs.
std::vector<std::complex<double>> vehicle_spectrum(const veh::Model& m);

/// |R(z)| of a fixed-step explicit method's stability function (Rosenbrock: its rational R).
double stability_modulus(Method method, std::complex<double> z);

}  // namespace vmsim::test
