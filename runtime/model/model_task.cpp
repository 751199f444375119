#include "runtime/model/model_task.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vmsim {

ModelTask::ModelTask(const gen::ModelInfo& info, const SolverChoice& solver, double period_s)
    : model_(info), substeps_(solver.substeps), baked_(solver.baked) {
  Method m = solver.method;
  if (solver.baked) {
    const auto bm = parse_method(info.baked_solver);
    if (!bm) {
      throw std::invalid_argument(std::string("model '") + info.name + "': its baked-in solver '" +
                                  info.baked_solver + "' is not one the runtime can run");
    }
    m = *bm;
    const double ratio = period_s / info.baked_step_s;
    const long n = std::lround(ratio);
    if (n < 1 || std::abs(ratio - static_cast<double>(n)) > 1e-9 * ratio) {
      std::ostringstream os;
      os << "model '" << info.name << "': its baked-in step " << info.baked_step_s
         << " s does not divide the task period " << period_s
         << " s; choose a rate whose period is a multiple of it, or a runtime solver";
      throw std::invalid_argument(os.str());
    }
    substeps_ = static_cast<int>(n);
  }
  if (substeps_ < 1) throw std::invalid_argument("substeps must be >= 1, got " + std::to_string(substeps_));
  integrator_ = std::make_unique<Integrator>(m, model_.size());
  bad_inputs_.resize(static_cast<size_t>(info.num_inputs));
}

void ModelTask::connect_input(const std::string& input, const std::string& signal) {
  explicit_inputs_.emplace_back(model_.require_input(input), signal);
}

void ModelTask::declare(SignalBus& bus) {
  const auto& info = model_.info();
  model_.compute_outputs();
  out_ids_.resize(static_cast<size_t>(info.num_outputs));
  for (int i = 0; i < info.num_outputs; ++i) {
    out_ids_[static_cast<size_t>(i)] =
        bus.add(info.outputs[i].name, info.outputs[i].unit, std::string(info.name),
                model_.outputs()[static_cast<size_t>(i)]);
  }
}

void ModelTask::connect(const SignalBus& bus) {
  const auto& info = model_.info();
  const std::string who = "model '" + std::string(info.name) + "'";
  in_ids_.assign(static_cast<size_t>(info.num_inputs), -1);
  for (int i = 0; i < info.num_inputs; ++i) {
    in_ids_[static_cast<size_t>(i)] = bus.find(std::string("cmd.") + info.inputs[i].name);
  }
  for (const auto& [i, signal] : explicit_inputs_) {
    in_ids_[static_cast<size_t>(i)] = bus.require(signal, who + " input " + info.inputs[i].name);
  }
  in_names_.assign(in_ids_.size(), {});
  for (size_t i = 0; i < in_ids_.size(); ++i) {
    if (in_ids_[i] >= 0) in_names_[i] = bus.name(in_ids_[i]);
  }
}

void ModelTask::step(TaskIo& io) noexcept {
  auto u = model_.inputs();
  for (size_t i = 0; i < in_ids_.size(); ++i) {
    if (in_ids_[i] >= 0) u[i] = io.read(in_ids_[i]);
  }
  const double t0 = io.t_s();
  model_.set_time(t0);
  model_.compute_outputs();
  const auto y = model_.outputs();
  for (size_t i = 0; i < out_ids_.size(); ++i) io.write(out_ids_[i], y[i]);
  const double dt = io.period_s();
  const double h = dt / substeps_;
  double* x = model_.states().data();
  for (int k = 0; k < substeps_; ++k) integrator_->step(model_, t0 + k * h, h, x);
  model_.set_time(t0 + dt);
  if (const int bad = model_.first_nonfinite_state(); bad >= 0) {
    bad_state_ = bad;
    bad_t0_ = t0;
    bad_t1_ = t0 + dt;
    for (size_t i = 0; i < u.size(); ++i) bad_inputs_[i] = u[i];
    io.fail();
  }
}

std::string ModelTask::failure() const {
  if (bad_state_ < 0) return {};
  const auto& info = model_.info();
  std::ostringstream os;
  os.precision(9);
  os << "model '" << info.name << "': state " << info.states[bad_state_].name << " ["
     << info.states[bad_state_].unit << "] turned " << model_.states()[static_cast<size_t>(bad_state_)]
     << " at t = " << bad_t1_ << " s (step from " << bad_t0_ << " s, " << method_name(method()) << ", "
     << substeps_ << " substep(s)); inputs of that step:";
  for (int i = 0; i < info.num_inputs; ++i) {
    os << (i ? ", " : " ") << info.inputs[i].name << "=" << bad_inputs_[static_cast<size_t>(i)];
  }
  return os.str();
}

std::string ModelTask::wiring() const {
  const auto& info = model_.info();
  std::ostringstream os;
  for (int i = 0; i < info.num_inputs; ++i) {
    os << "  " << info.inputs[i].name;
    const SignalId id = i < static_cast<int>(in_ids_.size()) ? in_ids_[static_cast<size_t>(i)] : -1;
    if (id >= 0) {
      os << " <- " << in_names_[static_cast<size_t>(i)] << "\n";
    } else {
      os << " = " << model_.inputs()[static_cast<size_t>(i)] << " (held)\n";
    }
  }
  return os.str();
}

}  // namespace vmsim
