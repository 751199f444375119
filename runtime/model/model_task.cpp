#include "runtime/model/model_task.h"
#include "runtime/core/rates.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace vmsim {

ModelTask::ModelTask(const gen::ModelInfo& info, const SolverChoice& solver, double period_s)
    : model_(info),
      substeps_(solver.substeps),
      baked_(solver.baked),
      discrete_(info.kind == gen::ModelKind::kDiscrete) {
  Method m = solver.method;
  bad_inputs_.resize(static_cast<size_t>(info.num_inputs));
  if (info.kind == gen::ModelKind::kDiscrete) {
    if (std::abs(period_s - info.baked_step_s) > 1e-9 * info.baked_step_s) {
      std::ostringstream os;
      os << "model '" << info.name << "' is discrete with a sample time of " << info.baked_step_s
         << " s; its task period is " << period_s << " s (set its rate class to " << 1.0 / info.baked_step_s
         << " Hz)";
      throw std::invalid_argument(os.str());
    }
    substeps_ = 1;
    baked_ = false;
    x_next_.resize(static_cast<size_t>(info.num_states));
    return;
  }
  if (solver.baked) {
    const auto bm = parse_method(info.baked_solver);
    if (!bm) {
      throw std::invalid_argument(std::string("model '") + info.name + "': its baked-in solver '" +
                                  info.baked_solver + "' is not one the runtime can run");
    }
    if (info.step_raw == nullptr) {
      throw std::invalid_argument(std::string("model '") + info.name + "' has no generated step (step_raw)");
    }
    m = *bm;
    const long n = whole_ratio(period_s, info.baked_step_s);
    if (n == 0) {
      std::ostringstream os;
      os << "model '" << info.name << "': its baked-in step " << info.baked_step_s
         << " s does not divide the task period " << period_s
         << " s; choose a rate whose period is a multiple of it, or a runtime solver";
      throw std::invalid_argument(os.str());
    }
    substeps_ = static_cast<int>(n);
  }
  if (substeps_ < 1) throw std::invalid_argument("substeps must be >= 1, got " + std::to_string(substeps_));
  method_ = m;
  if (!baked_) integrator_ = std::make_unique<Integrator>(m, model_.size());
}

void ModelTask::connect_input(const std::string& input, const std::string& signal, double gain,
                              double offset) {
  explicit_inputs_.push_back({model_.require_input(input), signal, gain, offset});
}

void ModelTask::hold_input(const std::string& input, double value) {
  const int i = model_.require_input(input);
  held_.resize(static_cast<size_t>(model_.info().num_inputs), 0);
  held_[static_cast<size_t>(i)] = 1;
  model_.inputs()[static_cast<size_t>(i)] = value;
}

std::string ModelTask::solver_name() const {
  if (discrete()) return "discrete";
  return (baked_ ? "baked " : "") + std::string(baked_ ? model_.info().baked_solver : method_name(method()));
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
  const size_t n = static_cast<size_t>(info.num_inputs);
  in_ids_.assign(n, -1);
  in_gain_.assign(n, 1.0);
  in_offset_.assign(n, 0.0);
  held_.resize(n, 0);
  for (size_t i = 0; i < n; ++i) {
    if (held_[i]) continue;
    SignalId id = bus.find(std::string("cmd.") + info.inputs[i].name);
    if (id < 0) {
      id = bus.find(info.inputs[i].name);
      if (id >= 0 && bus.writer(id) == info.name) id = -1;  // never its own output
    }
    in_ids_[i] = id;
  }
  for (const auto& e : explicit_inputs_) {
    const auto i = static_cast<size_t>(e.input);
    in_ids_[i] = bus.require(e.signal, who + " input " + info.inputs[e.input].name);
    in_gain_[i] = e.gain;
    in_offset_[i] = e.offset;
  }
  in_names_.assign(in_ids_.size(), {});
  for (size_t i = 0; i < in_ids_.size(); ++i) {
    if (in_ids_[i] >= 0) in_names_[i] = bus.name(in_ids_[i]);
  }
}

void ModelTask::step(TaskIo& io) noexcept {
  auto u = model_.inputs();
  for (size_t i = 0; i < in_ids_.size(); ++i) {
    if (in_ids_[i] >= 0) u[i] = in_gain_[i] * io.read(in_ids_[i]) + in_offset_[i];
  }
  const double t0 = io.t_s();
  const double dt = io.period_s();
  model_.set_time(t0);
  double* x = model_.states().data();
  if (baked_) {
    model_.baked_steps(substeps_);  // the outputs at t0 come from the first step's first stage
  } else if (integrator_) {
    model_.compute_outputs();
    const double h = dt / substeps_;
    for (int k = 0; k < substeps_; ++k) integrator_->step(model_, t0 + k * h, h, x);
  } else {
    model_.compute_outputs();
    const auto& info = model_.info();
    info.update(t0, x, u.data(), model_.param_slots().data(), x_next_.data());
    for (size_t i = 0; i < x_next_.size(); ++i) x[i] = x_next_[i];
  }
  const auto y = model_.outputs();  // at t0
  for (size_t i = 0; i < out_ids_.size(); ++i) io.write(out_ids_[i], y[i]);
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
     << " at t = " << bad_t1_ << " s (step from " << bad_t0_ << " s, " << solver_name() << ", " << substeps_
     << " substep(s)); inputs of that step:";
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
      os << " <- ";
      const auto k = static_cast<size_t>(i);
      if (in_gain_[k] != 1.0) os << in_gain_[k] << " * ";
      os << in_names_[k];
      if (in_offset_[k] != 0.0) os << " + " << in_offset_[k];
      os << "\n";
    } else {
      os << " = " << model_.inputs()[static_cast<size_t>(i)] << " (held)\n";
    }
  }
  return os.str();
}

bool ModelTask::save(StateWriter& w) const {
  w.f64(model_.time());
  w.f64s(model_.states());
  w.f64s(model_.inputs());
  return true;
}

void ModelTask::restore(StateReader& r) {
  model_.set_time(r.f64());
  r.f64s(model_.states(), "model '" + std::string(model_.name()) + "' states");
  r.f64s(model_.inputs(), "model '" + std::string(model_.name()) + "' inputs");
}

bool ModelTask::set_value(std::string_view name, double value) {
  const std::string_view model = model_.name();
  if (name.size() <= model.size() + 1 || name.substr(0, model.size()) != model || name[model.size()] != '.')
    return false;
  const std::string input(name.substr(model.size() + 1));
  const int i = model_.require_input(input);
  if (in_ids_.size() > static_cast<size_t>(i) && in_ids_[static_cast<size_t>(i)] >= 0) {
    throw std::invalid_argument("set " + std::string(name) + ": the input is wired to signal '" +
                                in_names_[static_cast<size_t>(i)] +
                                "', not held (hold it with a number in the scenario's inputs:)");
  }
  model_.inputs()[static_cast<size_t>(i)] = value;
  return true;
}

std::string ModelTask::describe() const {
  std::ostringstream os;
  os << "model " << name() << ": " << solver_name() << ", " << substeps() << " substep(s) per period\n";
  if (initial_.converged) os << "  initial state: " << initial_.text << "\n";
  os << wiring();
  return os.str();
}

void ModelTask::summarize(nlohmann::json& summary) const {
  nlohmann::json m = {{"name", std::string(name())}, {"solver", solver_name()}, {"substeps", substeps()}};
  m["initial"] = initial_.converged ? "equilibrium" : "as_given";
  if (initial_.converged) {
    m["equilibrium"] = {{"iterations", initial_.iterations},
                        {"evaluations", initial_.evaluations},
                        {"residual", initial_.residual},
                        {"initial_residual", initial_.initial_residual},
                        {"rest_residual", initial_.rest_residual},
                        {"pressure_rate_Paps", initial_.pressure_rate_Paps},
                        {"max_eigenvalue_1ps2", initial_.max_eigenvalue_1ps2},
                        {"solve_s", initial_.seconds}};
  }
  summary["models"].push_back(std::move(m));
}

}  // namespace vmsim
