#include "runtime/model/batch_group.h"

#include <stdexcept>
#include <string>

#include "runtime/model/model_task.h"

namespace vmsim {

/// The batched derivatives as one system of 4 * states values, for the runtime's integrators:
/// their stages are element by element, so each lane sees the scalar integrator's operations.
struct BatchGroup::Rhs final : OdeRhs {
  const gen::ModelInfo* info = nullptr;
  const double* u4 = nullptr;
  const double* p4 = nullptr;
  int n4 = 0;
  int size() const noexcept override { return n4; }
  void derivatives(double t, const double* x, double* dx) noexcept override {
    info->derivatives_batch4(t, x, u4, p4, dx);
  }
};

bool BatchGroup::compatible(const ModelTask& a, const ModelTask& b) noexcept {
  const gen::ModelInfo& info = a.model_.info();
  if (&info != &b.model_.info() || a.discrete_ || info.step_batch4 == nullptr ||
      info.derivatives_batch4 == nullptr)
    return false;
  if (a.baked_ != b.baked_ || a.substeps_ != b.substeps_) return false;
  return a.baked_ || (a.method_ == b.method_ && a.method_ != Method::kRosenbrock);
}

BatchGroup::BatchGroup(const std::vector<ModelTask*>& lanes) {
  if (lanes.empty() || lanes.size() > 4)
    throw std::invalid_argument("a batch group has 1 to 4 lanes, not " + std::to_string(lanes.size()));
  for (ModelTask* t : lanes) {
    if (t == nullptr || t->group_ != nullptr || t->bus_ == nullptr)
      throw std::invalid_argument("a batch group's tasks must be connected and in no other group");
    if (!compatible(*lanes[0], *t)) {
      throw std::invalid_argument("model task '" + std::string(t->name()) + "' (" + t->solver_name() +
                                  ") cannot share a batch with '" + std::string(lanes[0]->name()) + "' (" +
                                  lanes[0]->solver_name() + ")");
    }
  }
  const gen::ModelInfo& info = lanes[0]->model_.info();
  n_ = static_cast<int>(lanes.size());
  states_ = info.num_states;
  inputs_ = info.num_inputs;
  outputs_ = info.num_outputs;
  params_ = info.num_param_slots;
  x4_.assign(4 * static_cast<size_t>(states_), 0.0);
  u4_.assign(4 * static_cast<size_t>(inputs_), 0.0);
  p4_.assign(4 * static_cast<size_t>(params_), 0.0);
  y4_.assign(4 * static_cast<size_t>(outputs_), 0.0);
  for (int k = 0; k < 4; ++k) {
    // lanes beyond n_ compute a copy of lane 0: finite numbers nobody reads
    const ModelTask& t = *lanes[static_cast<size_t>(k < n_ ? k : 0)];
    const auto p = t.model_.param_slots();
    for (int i = 0; i < params_; ++i) p4_[static_cast<size_t>(4 * i + k)] = p[static_cast<size_t>(i)];
  }
  for (int k = 0; k < n_; ++k) {
    task_[static_cast<size_t>(k)] = lanes[static_cast<size_t>(k)];
    lanes[static_cast<size_t>(k)]->group_ = this;
    lanes[static_cast<size_t>(k)]->lane_ = k;
    active_ |= 1u << k;
  }
  if (!lanes[0]->baked_) {
    rhs_ = std::make_unique<Rhs>();
    rhs_->info = &info;
    rhs_->u4 = u4_.data();
    rhs_->p4 = p4_.data();
    rhs_->n4 = 4 * states_;
    integrator_ = std::make_unique<Integrator>(lanes[0]->method_, 4 * states_);
  }
}

BatchGroup::~BatchGroup() {
  for (int k = 0; k < n_; ++k) task_[static_cast<size_t>(k)]->group_ = nullptr;
}

void BatchGroup::deactivate(int lane) noexcept {
  active_ &= ~(1u << lane);
  pending_ &= ~(1u << lane);
}

void BatchGroup::advance(int lane, double t0, double dt) noexcept {
  const unsigned bit = 1u << lane;
  ModelTask& task = *task_[static_cast<size_t>(lane)];
  // deactivated yet stepped, or stepped at another time or period than the tick's batch (lanes out
  // of lockstep): alone, as without a group (the batch wrote none of this lane's states)
  const bool batched_now = (pending_ & bit) != 0;
  if ((active_ & bit) == 0 || (batched_now && (t0 != t0_ || dt != dt_))) {
    pending_ &= ~bit;
    task.begin_step(t0);
    task.advance_alone(t0, dt);
    return;
  }
  if (!batched_now) {  // the first lane of this tick: advance every active lane
    compute(t0, dt);
    t0_ = t0;
    dt_ = dt;
    pending_ = active_;
  }
  pending_ &= ~bit;
  ModelInstance& m = task.model_;
  auto x = m.states();
  auto y = m.outputs();
  const auto k = static_cast<size_t>(lane);
  for (size_t i = 0; i < x.size(); ++i) x[i] = x4_[4 * i + k];
  for (size_t i = 0; i < y.size(); ++i) y[i] = y4_[4 * i + k];
}

void BatchGroup::compute(double t0, double dt) noexcept {
  int first = -1;
  for (int k = 0; k < n_; ++k) {
    if ((active_ & (1u << k)) == 0) continue;
    ModelTask& t = *task_[static_cast<size_t>(k)];
    t.begin_step(t0);  // this lane's inputs from its bus: last tick's values, as when it steps alone
    if (first < 0) first = k;
  }
  for (int k = 0; k < 4; ++k) {
    // an inactive lane (ended, failed) or a slot beyond n_ computes a copy of an active lane
    const int from = (k < n_ && (active_ & (1u << k)) != 0) ? k : first;
    const ModelInstance& m = task_[static_cast<size_t>(from)]->model_;
    const auto x = m.states();
    const auto u = m.inputs();
    for (int i = 0; i < states_; ++i) x4_[static_cast<size_t>(4 * i + k)] = x[static_cast<size_t>(i)];
    for (int i = 0; i < inputs_; ++i) u4_[static_cast<size_t>(4 * i + k)] = u[static_cast<size_t>(i)];
  }
  const ModelTask& t = *task_[static_cast<size_t>(first)];
  const gen::ModelInfo& info = t.model_.info();
  if (t.baked_) {  // ModelInstance::baked_steps for four
    const double h = info.baked_step_s;
    for (int k = 0; k < t.substeps_; ++k)
      info.step_batch4(t0 + k * h, x4_.data(), u4_.data(), p4_.data(), k == 0 ? y4_.data() : nullptr);
  } else {  // ModelTask::advance_alone's runtime solver for four
    info.outputs_batch4(t0, x4_.data(), u4_.data(), p4_.data(), y4_.data());
    const double h = dt / t.substeps_;
    for (int k = 0; k < t.substeps_; ++k) integrator_->step(*rhs_, t0 + k * h, h, x4_.data());
  }
}

}  // namespace vmsim
