#include "runtime/model/stepper.h"

#include <stdexcept>
#include <string>

namespace vmsim {

Stepper::Stepper(ModelInstance& model, Method method, int substeps)
    : model_(model), integrator_(method, model.size()), substeps_(substeps) {
  if (substeps < 1) throw std::invalid_argument("substeps must be >= 1, got " + std::to_string(substeps));
}

bool Stepper::step(double dt_s) noexcept {
  const double h = dt_s / substeps_;
  const double t0 = model_.time();
  double* x = model_.states().data();
  for (int i = 0; i < substeps_; ++i) integrator_.step(model_, t0 + i * h, h, x);
  model_.set_time(t0 + dt_s);
  if (model_.first_nonfinite_state() >= 0) return false;
  model_.compute_outputs();
  return true;
}

}  // namespace vmsim
