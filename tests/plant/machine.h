#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "arm_controller/arm_controller.h"
#include "plant/plant.h"
#include "runtime/integrate/integrator.h"

namespace vmsim::test {

namespace pl = gen::plant;
namespace ac = gen::arm_controller;

/// Connects outputs of one generated model to inputs of another with the same names.
struct NameWiring {
  std::vector<std::pair<int, int>> links;  // (output index of the source, input index of the sink)
  NameWiring(const gen::ModelInfo& from, const gen::ModelInfo& to);
  void copy(const double* y_from, double* u_to) const;
};

/// The coupled plant at 2 kHz (its baked RK4 step, or a runtime integrator) with the arm
/// controller at 1 kHz, wired by signal names, as the runtime's scheduler will run them.
class Machine {
 public:
  explicit Machine(std::optional<Method> method = std::nullopt, double step_s = pl::kBakedStep_s,
                   bool with_controller = true);

  pl::Model plant;
  ac::Model ctrl;

  /// Re-initialises both models from their current parameters.
  void reset();
  /// One plant tick (and a controller sample every 1 ms). False when a state turned non-finite.
  bool step();
  bool run(double seconds, const std::function<void(Machine&)>& each = {});
  double h() const { return h_; }
  std::string failure;
  bool with_controller = true;

 private:
  NameWiring to_ctrl_, to_plant_;
  std::optional<Integrator> integrator_;
  double h_;
  int ctrl_every_;
};

}  // namespace vmsim::test
