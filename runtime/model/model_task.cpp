#include "runtime/model/model_task.h"
#include "runtime/core/rates.h"
#include "runtime/model/batch_group.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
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
  x_start_.resize(static_cast<size_t>(info.num_states));
  bad_x0_.resize(static_cast<size_t>(info.num_states));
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
  bus_ = &bus;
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
  const double t0 = io.t_s();
  const double dt = io.period_s();
  if (group_ != nullptr) {
    group_->advance(lane_, t0, dt);  // begin_step() and the batched advance of every lane
  } else {
    begin_step(t0);
    advance_alone(t0, dt);
  }
  end_step(io, t0, dt);
}

void ModelTask::begin_step(double t0) noexcept {
  auto u = model_.inputs();
  for (size_t i = 0; i < in_ids_.size(); ++i) {
    if (in_ids_[i] >= 0) u[i] = in_gain_[i] * bus_->read(in_ids_[i]) + in_offset_[i];
  }
  model_.set_time(t0);
  const double* x = model_.states().data();
  std::copy(x, x + x_start_.size(), x_start_.begin());  // for failure()'s replay of this step
}

void ModelTask::advance_alone(double t0, double dt) noexcept {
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
    info.update(t0, x, model_.inputs().data(), model_.param_slots().data(), x_next_.data());
    for (size_t i = 0; i < x_next_.size(); ++i) x[i] = x_next_[i];
  }
}

void ModelTask::end_step(TaskIo& io, double t0, double dt) noexcept {
  const auto u = model_.inputs();
  const auto y = model_.outputs();  // at t0
  for (size_t i = 0; i < out_ids_.size(); ++i) io.write(out_ids_[i], y[i]);
  model_.set_time(t0 + dt);
  if (const int bad = model_.first_nonfinite_state(); bad >= 0) {
    if (bad_state_ < 0) {  // the first failure is the one to explain
      bad_state_ = bad;
      bad_t0_ = t0;
      bad_t1_ = t0 + dt;
      bad_dt_ = dt;
      for (size_t i = 0; i < u.size(); ++i) bad_inputs_[i] = u[i];
      std::copy(x_start_.begin(), x_start_.end(), bad_x0_.begin());
    }
    io.fail();
  }
}

std::string ModelTask::failure() const {
  if (bad_state_ < 0) return {};
  return diagnose();
}

namespace {

bool finite(const double* v, size_t n) noexcept {
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

std::vector<int> nonfinite(const double* v, size_t n) {
  std::vector<int> out;
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) out.push_back(static_cast<int>(i));
  }
  return out;
}

// "a [u], b [u] and 3 more" of the states `idx`.
std::string state_list(const gen::ModelInfo& info, const std::vector<int>& idx, size_t most = 4) {
  std::ostringstream os;
  for (size_t k = 0; k < idx.size() && k < most; ++k) {
    os << (k == 0                ? ""
           : k + 1 == idx.size() ? " and "
                                 : ", ")
       << info.states[idx[k]].name << " [" << info.states[idx[k]].unit << "]";
  }
  if (idx.size() > most) os << " and " << idx.size() - most << " more";
  return os.str();
}

// "name value [unit]/s" of the `most` finite entries of v largest in magnitude (`per` "/s" for
// derivatives, "" for states); "none" when no entry is finite.
std::string largest(const gen::ModelInfo& info, const std::vector<double>& v, const char* per,
                    size_t most = 5) {
  std::vector<int> order;
  for (size_t i = 0; i < v.size(); ++i) {
    if (std::isfinite(v[i])) order.push_back(static_cast<int>(i));
  }
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return std::abs(v[static_cast<size_t>(a)]) > std::abs(v[static_cast<size_t>(b)]);
  });
  if (order.empty()) return "none";
  std::ostringstream os;
  os.precision(6);
  for (size_t k = 0; k < order.size() && k < most; ++k) {
    const int i = order[k];
    os << (k ? ", " : "") << info.states[i].name << " " << v[static_cast<size_t>(i)] << " ["
       << info.states[i].unit << "]" << per;
  }
  return os.str();
}

// "stage 2 of 4" and the like.
std::string stage_name(const StageView& s, const gen::ModelInfo& info) {
  if (s.kind == StageView::Kind::kJacobianColumn)
    return std::string("the Jacobian column of ") + info.states[s.index].name;
  return "stage " + std::to_string(s.index + 1) + " of " + std::to_string(s.count);
}

}  // namespace

std::string ModelTask::diagnose() const {
  const auto& info = model_.info();
  const size_t n = static_cast<size_t>(info.num_states);
  std::ostringstream os;
  os.precision(9);
  os << "model '" << info.name << "': ";
  auto inputs = [&] {
    os << "; inputs of that step:";
    for (int i = 0; i < info.num_inputs; ++i)
      os << (i ? ", " : " ") << info.inputs[i].name << "=" << bad_inputs_[static_cast<size_t>(i)];
  };
  auto step_text = [&] {
    std::ostringstream t;
    t.precision(9);
    t << "step from " << bad_t0_ << " s to " << bad_t1_ << " s, " << solver_name() << ", " << substeps_
      << " substep(s)";
    return t.str();
  };
  // The end of the failed step as the loop saw it: what the first-by-index report used to say.
  auto at_the_end = [&] {
    const auto x = model_.states();
    const std::vector<int> bad = nonfinite(x.data(), n);
    os << "; at the end of the step " << bad.size() << " of " << n
       << " states were non-finite (the first by index: " << info.states[bad_state_].name << " = "
       << x[static_cast<size_t>(bad_state_)] << ")";
  };

  // Already non-finite when the step began (a value set from outside the model).
  if (const std::vector<int> bad0 = nonfinite(bad_x0_.data(), n); !bad0.empty()) {
    os << "state " << state_list(info, bad0) << " was already " << bad_x0_[static_cast<size_t>(bad0[0])]
       << " at the start of the step (" << step_text() << "): set from outside the model";
    inputs();
    at_the_end();
    return os.str();
  }

  // Replay with the same parameters and inputs: the model's data are copied, not shared.
  ModelInstance m(info);
  std::copy(model_.params().begin(), model_.params().end(), m.params().begin());
  m.params_changed();
  std::copy(bad_inputs_.begin(), bad_inputs_.end(), m.inputs().begin());
  const double* u = m.inputs().data();
  const double* p = m.param_slots().data();
  std::vector<double> x = bad_x0_;

  if (discrete_) {
    std::vector<double> next(n);
    info.update(bad_t0_, x.data(), u, p, next.data());
    const std::vector<int> bad = nonfinite(next.data(), n);
    std::vector<double> delta(n);
    for (size_t i = 0; i < n; ++i) delta[i] = next[i] - x[i];
    if (bad.empty()) {
      os << "state " << info.states[bad_state_].name
         << " turned non-finite, but a replay of the update stays finite (" << step_text() << ")";
    } else {
      os << "state " << state_list(info, bad) << " went non-finite first: turned "
         << next[static_cast<size_t>(bad[0])] << " in the update at t = " << bad_t0_
         << " s from finite states (" << step_text()
         << "); largest changes of the update: " << largest(info, delta, "");
    }
    inputs();
    at_the_end();
    return os.str();
  }

  // The substep that first leaves the finite numbers.
  const double h = baked_ ? info.baked_step_s : bad_dt_ / substeps_;
  Integrator integ(method_, info.num_states);
  int sub = -1;
  std::vector<double> xk;
  for (int k = 0; k < substeps_ && sub < 0; ++k) {
    xk = x;
    const double tk = bad_t0_ + k * h;
    if (baked_) {
      info.step_raw(tk, x.data(), u, p, nullptr);
    } else {
      integ.step(m, tk, h, x.data());
    }
    if (!finite(x.data(), n)) sub = k;
  }
  if (sub < 0) {
    os << "state " << info.states[bad_state_].name
       << " turned non-finite, but a replay of the step stays finite (" << step_text() << ")";
    inputs();
    at_the_end();
    return os.str();
  }

  // That substep stage by stage: the first derivative evaluation with a non-finite state or
  // derivative. Baked steps are traced with the runtime's implementation of the same method.
  struct Moment {
    bool found = false;
    bool derivative = false;  // a derivative went non-finite at finite states (else a state did)
    std::string stage;
    double t = 0.0;
    std::vector<int> bad;
    std::vector<double> x, dx, prev_dx;
    std::string prev_stage;
  } first;
  std::vector<double> last_dx;
  std::string last_stage;
  std::vector<double> y = xk;
  integ.trace(m, bad_t0_ + sub * h, h, y.data(), [&](const StageView& s) {
    if (first.found) return;
    const bool x_bad = !finite(s.x, n);
    if (x_bad || !finite(s.dx, n)) {  // the stage's states, else its derivatives, left the finite numbers
      first = {true,
               !x_bad,
               stage_name(s, info),
               s.t,
               nonfinite(x_bad ? s.x : s.dx, n),
               std::vector<double>(s.x, s.x + n),
               std::vector<double>(s.dx, s.dx + n),
               last_dx,
               last_stage};
    }
    last_dx.assign(s.dx, s.dx + n);
    last_stage = stage_name(s, info);
  });
  const std::string where =
      (substeps_ > 1 ? " of substep " + std::to_string(sub + 1) + " of " + std::to_string(substeps_)
                     : std::string());
  if (first.found && first.derivative) {
    const int i = first.bad[0];
    os << "state " << state_list(info, first.bad) << " went non-finite first: its derivative turned "
       << first.dx[static_cast<size_t>(i)] << " [" << info.states[i].unit << "]/s in " << first.stage << where
       << " at t = " << first.t << " s, where every state was finite (" << step_text() << "); "
       << info.states[i].name << " was " << first.x[static_cast<size_t>(i)] << " " << info.states[i].unit
       << " there; largest finite |dx/dt| there: " << largest(info, first.dx, "/s")
       << "; largest |x| there: " << largest(info, first.x, "");
  } else if (first.found) {
    const int i = first.bad[0];
    os << "state " << state_list(info, first.bad) << " went non-finite first: turned "
       << first.x[static_cast<size_t>(i)] << " " << info.states[i].unit << " as the input of " << first.stage
       << where << " at t = " << first.t << " s, from finite derivatives (" << step_text() << ")";
    if (!first.prev_dx.empty())
      os << "; largest |dx/dt| of " << first.prev_stage << ": " << largest(info, first.prev_dx, "/s");
  } else if (!finite(y.data(), n)) {
    const std::vector<int> bad = nonfinite(y.data(), n);
    os << "state " << state_list(info, bad) << " went non-finite first: turned "
       << y[static_cast<size_t>(bad[0])] << " " << info.states[bad[0]].unit
       << " when the stages were summed at the end of the step" << where << ", from finite derivatives ("
       << step_text() << "); largest |dx/dt| of " << last_stage << ": " << largest(info, last_dx, "/s");
  } else {
    // Only a baked step can get here: its own arithmetic left the finite numbers, the runtime's did not.
    const std::vector<int> bad = nonfinite(x.data(), n);
    os << "state " << state_list(info, bad) << " turned non-finite in baked substep " << sub + 1 << " of "
       << substeps_ << " (" << step_text() << "); a stage-by-stage replay with the runtime's "
       << method_name(method_) << " stays finite, largest |dx/dt| of its " << last_stage << ": "
       << largest(info, last_dx, "/s");
  }
  inputs();
  at_the_end();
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
