#include "physics/support.h"

#include <algorithm>
#include <cmath>

namespace vmsim::test {
namespace {

class StructRhs final : public OdeRhs {
 public:
  explicit StructRhs(veh::Model& m) : m_(m) {}
  int size() const noexcept override { return veh::kNumStates; }
  void derivatives(double t, const double* x, double* dx) noexcept override {
    veh::derivatives_raw(t, x, reinterpret_cast<const double*>(&m_.U), reinterpret_cast<const double*>(&m_.P),
                         dx);
  }

 private:
  veh::Model& m_;
};

}  // namespace

VehicleRig::VehicleRig(std::optional<Method> method, double step_s) : h_(step_s) {
  veh::initialize(m);
  if (method) integrator_ = std::make_unique<Integrator>(*method, veh::kNumStates);
}

void VehicleRig::reset() { veh::initialize(m); }

bool VehicleRig::step() {
  if (!integrator_) {
    veh::step(m);
    if (m.error_status != nullptr) {
      failure = std::string(m.error_status) + " at t = " + std::to_string(m.t_s);
      return false;
    }
    veh::outputs(m);
    return true;
  }
  StructRhs rhs(m);
  double* x = reinterpret_cast<double*>(&m.X);
  integrator_->step(rhs, m.t_s, h_, x);
  ++m.tick;
  m.t_s = static_cast<double>(m.tick) * h_;
  for (int i = 0; i < veh::kNumStates; ++i) {
    if (!std::isfinite(x[i])) {
      failure =
          std::string("state ") + veh::info().states[i].name + " non-finite at t = " + std::to_string(m.t_s);
      return false;
    }
  }
  veh::outputs(m);
  return true;
}

bool VehicleRig::run(double seconds, const std::function<void(VehicleRig&)>& each) {
  const long n = std::lround(seconds / h_);
  for (long i = 0; i < n; ++i) {
    if (each) each(*this);
    if (!step()) return false;
  }
  return true;
}

double VehicleRig::total_mass() const {
  return m.P.chassis_mass_kg + m.P.front_axle_mass_kg + m.P.rear_axle_mass_kg;
}

double VehicleRig::front_static_load_N() const {
  const auto& p = m.P;
  const double lr = p.wheelbase_m - p.cog_to_front_axle_m;
  return (p.chassis_mass_kg * lr / p.wheelbase_m + p.front_axle_mass_kg) * p.gravity_mps2;
}

double VehicleRig::rear_static_load_N() const {
  const auto& p = m.P;
  return (p.chassis_mass_kg * p.cog_to_front_axle_m / p.wheelbase_m + p.rear_axle_mass_kg) * p.gravity_mps2;
}

double SpeedController::command(double v_ref, double v, double dt) {
  const double e = v_ref - v;
  integral = std::clamp(integral + e * dt, -20.0, 20.0);
  return std::clamp(kp * e + ki * integral, -3000.0, 8000.0);
}

}  // namespace vmsim::test

#include <Eigen/Dense>

namespace vmsim::test {

std::vector<std::complex<double>> vehicle_spectrum(const veh::Model& m) {
  const int n = veh::kNumStates;
  Eigen::MatrixXd J(n, n);
  std::vector<double> x(static_cast<size_t>(n)), f0(static_cast<size_t>(n)), f1(static_cast<size_t>(n));
  const double* X = reinterpret_cast<const double*>(&m.X);
  const double* u = reinterpret_cast<const double*>(&m.U);
  const double* p = reinterpret_cast<const double*>(&m.P);
  veh::derivatives_raw(m.t_s, X, u, p, f0.data());
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) x[static_cast<size_t>(i)] = X[i];
    const double e = 1e-7 * std::max(1.0, std::abs(X[j]));
    x[static_cast<size_t>(j)] += e;
    veh::derivatives_raw(m.t_s, x.data(), u, p, f1.data());
    for (int i = 0; i < n; ++i) J(i, j) = (f1[static_cast<size_t>(i)] - f0[static_cast<size_t>(i)]) / e;
  }
  Eigen::EigenSolver<Eigen::MatrixXd> es(J, false);
  std::vector<std::complex<double>> ev(es.eigenvalues().data(), es.eigenvalues().data() + n);
  return ev;
}

double stability_modulus(Method method, std::complex<double> z) {
  using C = std::complex<double>;
  const C z2 = z * z, z3 = z2 * z, z4 = z3 * z, z5 = z4 * z, z6 = z5 * z;
  switch (method) {
    case Method::kEuler:
      return std::abs(1.0 + z);
    case Method::kHeun:
      return std::abs(1.0 + z + z2 / 2.0);
    case Method::kRk3:
      return std::abs(1.0 + z + z2 / 2.0 + z3 / 6.0);
    case Method::kRk4:
      return std::abs(1.0 + z + z2 / 2.0 + z3 / 6.0 + z4 / 24.0);
    case Method::kDopri5:
      return std::abs(1.0 + z + z2 / 2.0 + z3 / 6.0 + z4 / 24.0 + z5 / 120.0 + z6 / 600.0);
    case Method::kRosenbrock: {
      const double g = 1.0 + 1.0 / std::sqrt(2.0);
      return std::abs((1.0 + (1.0 - 2.0 * g) * z) / ((1.0 - g * z) * (1.0 - g * z)));
    }
  }
  return 0.0;
}

}  // namespace vmsim::test
