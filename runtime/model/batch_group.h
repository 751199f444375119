#pragma once

#include <array>
#include <memory>
#include <vector>

#include "runtime/integrate/integrator.h"

namespace vmsim {

class ModelTask;

/// Up to four ModelTasks of one continuous generated model, each in its own scenario instance,
/// advanced together by the model's batched forms (ModelInfo::step_batch4 ..., one instance per
/// vector lane). Each lane's states, outputs, failure and diagnosis equal those of the same task
/// run alone, bit for bit: the batched forms and the runtime's explicit integrators do, lane by
/// lane, what the scalar forms do.
///
/// The lanes' schedulers tick in lockstep at the same rates, one after the other within a tick
/// (lane 0's tick n, lane 1's tick n, ..., then tick n + 1); a lane stepped at another time steps
/// alone. The first lane whose task steps in a tick gathers every
/// active lane's inputs from that lane's bus (the values latched at the end of the previous tick,
/// which no task of this tick has changed yet), advances all of them in one batched call and hands
/// each lane its states and outputs; the other lanes' tasks then only take theirs. A lane whose run
/// ended or failed is deactivated: its task's data is no longer touched. The group must not
/// outlive its tasks.
class BatchGroup {
 public:
  /// Joins `lanes` (1 to 4 tasks, connected, none in a group yet). Throws std::invalid_argument
  /// unless compatible() holds for every lane against the first.
  explicit BatchGroup(const std::vector<ModelTask*>& lanes);
  ~BatchGroup();
  BatchGroup(const BatchGroup&) = delete;
  BatchGroup& operator=(const BatchGroup&) = delete;

  /// True when `a` and `b` can share a group: the same continuous model with batched forms, the
  /// same solver (baked, or one of the runtime's explicit methods) and substeps. Rosenbrock and
  /// discrete models step alone.
  static bool compatible(const ModelTask& a, const ModelTask& b) noexcept;
  /// Stops advancing lane `lane` (its run has ended or failed); its task's data stays as it is.
  void deactivate(int lane) noexcept;
  int lanes() const noexcept { return n_; }

  /// Lane `lane`'s share of the step at t0_s (ModelTask::step): computes the batch when this
  /// tick's has not been computed yet, then copies the lane's states and outputs into its task.
  void advance(int lane, double t0_s, double dt_s) noexcept;

 private:
  struct Rhs;
  void compute(double t0_s, double dt_s) noexcept;

  int n_ = 0;
  std::array<ModelTask*, 4> task_{};
  unsigned active_ = 0;         // bit k: lane k is advanced
  unsigned pending_ = 0;        // bit k: lane k has not taken this tick's result yet
  double t0_ = 0.0, dt_ = 0.0;  // [s] time and period of that result
  int states_ = 0, inputs_ = 0, outputs_ = 0, params_ = 0;
  std::vector<double> x4_, u4_, p4_, y4_;  // instance-minor: a4[4 * i + k] is lane k's element i
  std::unique_ptr<Rhs> rhs_;
  std::unique_ptr<Integrator> integrator_;  // over 4 * states values; none when baked
};

}  // namespace vmsim
