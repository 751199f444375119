#pragma once

#include "runtime/integrate/integrator.h"
#include "runtime/model/model_instance.h"

namespace vmsim {

/// Advances one ModelInstance with a runtime-chosen fixed-step method and N inner steps per tick,
/// bypassing the solver baked into the generated step(). Allocates only in its constructor.
class Stepper {
 public:
  Stepper(ModelInstance& model, Method method, int substeps = 1);

  /// Advances the model by dt_s with its inputs held, then computes its outputs. Returns false,
  /// leaving the non-finite state in place for diagnosis, when a state turns NaN or Inf.
  bool step(double dt_s) noexcept;

  Method method() const noexcept { return integrator_.method(); }
  int substeps() const noexcept { return substeps_; }

 private:
  ModelInstance& model_;
  Integrator integrator_;
  int substeps_;
};

}  // namespace vmsim
