#include "plant/machine.h"

#include <cmath>
#include <stdexcept>
#include <string_view>

namespace vmsim::test {

NameWiring::NameWiring(const gen::ModelInfo& from, const gen::ModelInfo& to) {
  for (int i = 0; i < to.num_inputs; ++i) {
    for (int o = 0; o < from.num_outputs; ++o) {
      if (std::string_view(to.inputs[i].name) == from.outputs[o].name) links.emplace_back(o, i);
    }
  }
}

void NameWiring::copy(const double* y_from, double* u_to) const {
  for (const auto& [o, i] : links) u_to[i] = y_from[o];
}

namespace {
class PlantRhs final : public OdeRhs {
 public:
  explicit PlantRhs(pl::Model& m) : m_(m) {}
  int size() const noexcept override { return pl::kNumStates; }
  void derivatives(double t, const double* x, double* dx) noexcept override {
    pl::derivatives_raw(t, x, reinterpret_cast<const double*>(&m_.U), reinterpret_cast<const double*>(&m_.P),
                        dx);
  }

 private:
  pl::Model& m_;
};
}  // namespace

Machine::Machine(std::optional<Method> method, double step_s, bool with_ctrl)
    : with_controller(with_ctrl),
      to_ctrl_(pl::info(), ac::info()),
      to_plant_(ac::info(), pl::info()),
      h_(step_s) {
  if (method) integrator_.emplace(*method, pl::kNumStates);
  const double ratio = ac::kBakedStep_s / step_s;
  ctrl_every_ = static_cast<int>(std::lround(ratio));
  if (ctrl_every_ < 1 || std::abs(ratio - ctrl_every_) > 1e-9) {
    throw std::invalid_argument("the controller's 1 ms must be a multiple of the plant step");
  }
  reset();
}

void Machine::reset() {
  pl::initialize(plant);
  ac::initialize(ctrl);
}

bool Machine::step() {
  if (with_controller && plant.tick % static_cast<std::uint64_t>(ctrl_every_) == 0) {
    to_ctrl_.copy(reinterpret_cast<const double*>(&plant.Y), reinterpret_cast<double*>(&ctrl.U));
    ac::step(ctrl);
    to_plant_.copy(reinterpret_cast<const double*>(&ctrl.Y), reinterpret_cast<double*>(&plant.U));
  }
  if (!integrator_) {
    pl::step(plant);
    if (plant.error_status != nullptr) {
      failure = std::string(plant.error_status) + " at t = " + std::to_string(plant.t_s);
      return false;
    }
    pl::outputs(plant);
    return true;
  }
  PlantRhs rhs(plant);
  double* x = reinterpret_cast<double*>(&plant.X);
  integrator_->step(rhs, plant.t_s, h_, x);
  ++plant.tick;
  plant.t_s = static_cast<double>(plant.tick) * h_;
  for (int i = 0; i < pl::kNumStates; ++i) {
    if (!std::isfinite(x[i])) {
      failure = std::string("state ") + pl::info().states[i].name +
                " non-finite at t = " + std::to_string(plant.t_s);
      return false;
    }
  }
  pl::outputs(plant);
  return true;
}

bool Machine::run(double seconds, const std::function<void(Machine&)>& each) {
  const long n = std::lround(seconds / h_);
  for (long i = 0; i < n; ++i) {
    if (each) each(*this);
    if (!step()) return false;
  }
  return true;
}

}  // namespace vmsim::test
