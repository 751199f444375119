#include "runtime/fmi/fmu/fmu_core.h"

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <new>

#include "runtime/fmi/layout.h"

namespace vmsim::fmi {

namespace {

/// Whether every x[i] is finite: x - x is 0 for a finite value and NaN otherwise, summed in four
/// independent chains (the check after each step, kept off the step's critical path).
bool all_finite(const double* x, int n) noexcept {
  double a[4] = {0.0, 0.0, 0.0, 0.0};
  int i = 0;
  for (; i + 4 <= n; i += 4)
    for (int l = 0; l < 4; ++l) a[l] += x[i + l] - x[i + l];
  for (; i < n; ++i) a[0] += x[i] - x[i];
  return (a[0] + a[1]) + (a[2] + a[3]) == 0.0;
}

const char* mode_name(Mode m) noexcept {
  switch (m) {
    case Mode::kInstantiated:
      return "instantiated";
    case Mode::kConfiguration:
      return "configuration";
    case Mode::kInitialization:
      return "initialization";
    case Mode::kStep:
      return "step";
    case Mode::kEvent:
      return "event";
    case Mode::kContinuous:
      return "continuous-time";
    case Mode::kTerminated:
      return "terminated";
    case Mode::kFailed:
      return "failed";
  }
  return "?";
}

constexpr char kMagic[8] = {'V', 'M', 'S', 'I', 'M', 'F', 'S', '1'};

}  // namespace

struct FmuCore::Snapshot {
  const gen::ModelInfo* model;
  Data data;
};

FmuCore::FmuCore(const gen::ModelInfo& m, Interface iface, const char* instance_name, LogFn log_fn,
                 void* log_self, bool logging_on)
    : m_(&m), iface_(iface), log_(log_fn), log_self_(log_self), logging_on_(logging_on) {
  std::snprintf(name_, sizeof name_, "%s", instance_name ? instance_name : "");
  const auto n = static_cast<std::size_t>(m.num_states);
  d_.x.assign(n, 0.0);
  x_user_.assign(n, 0.0);
  d_.state_set.assign(n, 0);
  d_.u.assign(m.default_inputs, m.default_inputs + m.num_inputs);
  d_.p.assign(static_cast<std::size_t>(m.num_param_slots), 0.0);
  for (int i = 0; i < m.num_params; ++i) d_.p[static_cast<std::size_t>(i)] = m.params[i].default_value;
  d_.y_latched.assign(static_cast<std::size_t>(m.num_outputs), 0.0);
  y_.assign(static_cast<std::size_t>(m.num_outputs), 0.0);
  dx_.assign(n, 0.0);
  x_next_.assign(n, 0.0);
  if (m.jacobian != nullptr) {
    const auto ni = static_cast<std::size_t>(m.num_inputs), ny = static_cast<std::size_t>(m.num_outputs);
    jx_.assign(n * n, 0.0);
    ju_.assign(n * ni, 0.0);
    jyx_.assign(ny * n, 0.0);
    jyu_.assign(ny * ni, 0.0);
  }
  solver_step_s_ = kDefaultSolverStep;
  solver_ = kDefaultSolver;
  refresh();
}

void FmuCore::log(Status s, const char* category, const char* fmt, va_list ap) noexcept {
  if (!log_) return;
  std::vsnprintf(msg_, sizeof msg_, fmt, ap);
  log_(log_self_, s, category, msg_);
}

Status FmuCore::error(const char* fmt, ...) noexcept {
  va_list ap;
  va_start(ap, fmt);
  log(Status::kError, "logStatusError", fmt, ap);
  va_end(ap);
  return Status::kError;
}

Status FmuCore::warning(const char* fmt, ...) noexcept {
  va_list ap;
  va_start(ap, fmt);
  log(Status::kWarning, "logStatusWarning", fmt, ap);
  va_end(ap);
  return Status::kWarning;
}

void FmuCore::info(const char* fmt, ...) noexcept {
  if (!logging_on_) return;
  va_list ap;
  va_start(ap, fmt);
  log(Status::kOk, "logAll", fmt, ap);
  va_end(ap);
}

Status FmuCore::check_mode(const char* function, std::initializer_list<Mode> allowed) noexcept {
  for (Mode m : allowed)
    if (m == d_.mode) return Status::kOk;
  return error("%s: not allowed in %s mode (model %s)", function, mode_name(d_.mode), m_->name);
}

void FmuCore::apply_initial_states() noexcept {
  m_->initial_states(d_.p.data(), d_.x.data());
  for (std::size_t i = 0; i < d_.x.size(); ++i)
    if (d_.state_set[i]) d_.x[i] = x_user_[i];
}

void FmuCore::refresh() noexcept {
  if (d_.params_dirty) {
    m_->update_derived(d_.p.data());
    d_.params_dirty = false;
    outputs_valid_ = false;
    if (before_initialized()) apply_initial_states();
  }
}

void FmuCore::compute_outputs() noexcept {
  refresh();
  if (outputs_valid_) return;
  m_->outputs_fn(d_.t, d_.x.data(), d_.u.data(), d_.p.data(), y_.data());
  outputs_valid_ = true;
}

void FmuCore::derivatives(double t, const double* x, double* dx) noexcept {
  m_->derivatives(t, x, d_.u.data(), d_.p.data(), dx);
}

bool FmuCore::jacobian(double t, const double* x, double* jx) noexcept {
  if (m_->jacobian == nullptr) return false;
  m_->jacobian(t, x, d_.u.data(), d_.p.data(), jx, ju_.data(), nullptr, nullptr);
  return true;
}

// ---------------------------------------------------------------------------- life cycle

Status FmuCore::enter_configuration() noexcept {
  if (Status s = check_mode("EnterConfigurationMode", {Mode::kInstantiated}); s != Status::kOk) return s;
  d_.mode = Mode::kConfiguration;
  return Status::kOk;
}

Status FmuCore::exit_configuration() noexcept {
  if (Status s = check_mode("ExitConfigurationMode", {Mode::kConfiguration}); s != Status::kOk) return s;
  d_.mode = Mode::kInstantiated;
  return Status::kOk;
}

Status FmuCore::enter_initialization(double start_time_s) noexcept {
  if (Status s = check_mode("EnterInitializationMode", {Mode::kInstantiated}); s != Status::kOk) return s;
  if (!std::isfinite(start_time_s))
    return error("EnterInitializationMode: start time %g is not finite", start_time_s);
  d_.t = start_time_s;
  d_.mode = Mode::kInitialization;
  d_.params_dirty = true;
  refresh();
  return Status::kOk;
}

Status FmuCore::exit_initialization() noexcept {
  if (Status s = check_mode("ExitInitializationMode", {Mode::kInitialization}); s != Status::kOk) return s;
  d_.params_dirty = true;
  refresh();
  if (!continuous()) {
    const double ts = m_->baked_step_s;
    d_.next_hit = static_cast<std::int64_t>(std::ceil(d_.t / ts - 1e-9));
  }
  if (iface_ == Interface::kCoSimulation && continuous() && !integrator_) {
    try {
      integrator_ = std::make_unique<Integrator>(*parse_method(kSolverNames[solver_ - 1]), m_->num_states);
    } catch (...) {
      d_.mode = Mode::kFailed;
      return error("ExitInitializationMode: out of memory creating the %s integrator",
                   kSolverNames[solver_ - 1]);
    }
  }
  d_.mode = iface_ == Interface::kCoSimulation ? Mode::kStep : Mode::kEvent;
  outputs_valid_ = false;
  return Status::kOk;
}

Status FmuCore::enter_event_mode() noexcept {
  if (Status s = check_mode("EnterEventMode", {Mode::kContinuous, Mode::kEvent, Mode::kStep});
      s != Status::kOk)
    return s;
  d_.mode = Mode::kEvent;
  return Status::kOk;
}

Status FmuCore::enter_continuous_mode() noexcept {
  if (Status s = check_mode("EnterContinuousTimeMode", {Mode::kEvent}); s != Status::kOk) return s;
  d_.mode = Mode::kContinuous;
  return Status::kOk;
}

Status FmuCore::enter_step_mode() noexcept {
  if (Status s = check_mode("EnterStepMode", {Mode::kEvent}); s != Status::kOk) return s;
  d_.mode = Mode::kStep;
  return Status::kOk;
}

Status FmuCore::terminate() noexcept {
  if (Status s = check_mode("Terminate", {Mode::kStep, Mode::kEvent, Mode::kContinuous}); s != Status::kOk)
    return s;
  d_.mode = Mode::kTerminated;
  return Status::kOk;
}

Status FmuCore::reset() noexcept {
  d_.t = 0.0;
  d_.u.assign(m_->default_inputs, m_->default_inputs + m_->num_inputs);
  for (int i = 0; i < m_->num_params; ++i) d_.p[static_cast<std::size_t>(i)] = m_->params[i].default_value;
  for (auto& s : d_.state_set) s = 0;
  d_.next_hit = 0;
  d_.latched = false;
  d_.mode = Mode::kInstantiated;
  d_.params_dirty = true;
  refresh();
  return Status::kOk;
}

// ---------------------------------------------------------------------------- values

Status FmuCore::get_one(std::uint32_t vr, double* v) noexcept {
  const std::uint32_t kind = vr / kVrRange * kVrRange, i = vr % kVrRange;
  switch (kind) {
    case kVrTime:
      if (vr != kVrTime) break;
      *v = d_.t;
      return Status::kOk;
    case kVrState:
      if (i >= static_cast<std::uint32_t>(m_->num_states)) break;
      refresh();
      *v = d_.x[i];
      return Status::kOk;
    case kVrDerivative:
      if (!continuous() || i >= static_cast<std::uint32_t>(m_->num_states)) break;
      refresh();
      m_->derivatives(d_.t, d_.x.data(), d_.u.data(), d_.p.data(), dx_.data());
      *v = dx_[i];
      return Status::kOk;
    case kVrInput:
      if (i >= static_cast<std::uint32_t>(m_->num_inputs)) break;
      *v = d_.u[i];
      return Status::kOk;
    case kVrOutput:
      if (i >= static_cast<std::uint32_t>(m_->num_outputs)) break;
      if (d_.latched) {
        *v = d_.y_latched[i];
      } else {
        compute_outputs();
        *v = y_[i];
      }
      return Status::kOk;
    case kVrParam:
      if (i >= static_cast<std::uint32_t>(m_->num_params)) break;
      *v = d_.p[i];
      return Status::kOk;
    default:
      if (vr == kVrSolverStep && iface_ == Interface::kCoSimulation && continuous()) {
        *v = solver_step_s_;
        return Status::kOk;
      }
      break;
  }
  return error("GetFloat64/GetReal: no Float64 variable has value reference %u (model %s)", vr, m_->name);
}

Status FmuCore::get_float64(const std::uint32_t* vr, std::size_t n, double* v) noexcept {
  if (d_.mode == Mode::kFailed) return error("get: the instance has failed");
  const auto ny = static_cast<std::uint32_t>(m_->num_outputs);
  for (std::size_t k = 0; k < n;) {
    // A run of outputs (what a master asks for after each step): computed once, copied.
    if (vr[k] - kVrOutput < ny) {
      const double* y = d_.latched ? d_.y_latched.data() : (compute_outputs(), y_.data());
      for (; k < n && vr[k] - kVrOutput < ny; ++k) v[k] = y[vr[k] - kVrOutput];
      continue;
    }
    if (Status s = get_one(vr[k], v + k); s != Status::kOk) return s;
    ++k;
  }
  return Status::kOk;
}

Status FmuCore::set_one(std::uint32_t vr, double v) noexcept {
  const std::uint32_t kind = vr / kVrRange * kVrRange, i = vr % kVrRange;
  switch (kind) {
    case kVrState:
      if (i >= static_cast<std::uint32_t>(m_->num_states)) break;
      if (!before_initialized())
        return error("SetReal: state %s can be set only before initialisation ends (in %s mode)%s",
                     m_->states[i].name, mode_name(d_.mode),
                     iface_ == Interface::kModelExchange ? "; use SetContinuousStates" : "");
      if (!std::isfinite(v)) return error("SetReal: state %s = %g is not finite", m_->states[i].name, v);
      x_user_[i] = v;
      d_.state_set[i] = 1;
      d_.x[i] = v;
      outputs_valid_ = false;
      return Status::kOk;
    case kVrInput:
      if (i >= static_cast<std::uint32_t>(m_->num_inputs)) break;
      if (d_.mode == Mode::kTerminated)
        return error("SetReal: input %s: the instance is terminated", m_->inputs[i].name);
      d_.u[i] = v;
      outputs_valid_ = false;
      return Status::kOk;
    case kVrParam: {
      if (i >= static_cast<std::uint32_t>(m_->num_params)) break;
      const gen::ParamInfo& pi = m_->params[i];
      if (d_.mode == Mode::kTerminated)
        return error("SetReal: parameter %s: the instance is terminated", pi.name);
      if (d_.mode == Mode::kContinuous)
        return error("SetReal: parameter %s is tunable in event mode only, not in continuous-time mode",
                     pi.name);
      if (!pi.admits(v))
        return error("SetReal: parameter %s = %.17g %s is outside its range %c%.17g, %.17g%c %s", pi.name, v,
                     pi.unit, pi.min_exclusive ? '(' : '[', pi.min_value, pi.max_value,
                     pi.max_exclusive ? ')' : ']', pi.unit);
      d_.p[i] = v;
      d_.params_dirty = true;
      outputs_valid_ = false;
      return Status::kOk;
    }
    default:
      if (vr == kVrSolverStep && iface_ == Interface::kCoSimulation && continuous()) {
        if (d_.mode != Mode::kInstantiated && d_.mode != Mode::kConfiguration)
          return error("SetReal: solver_step_s is structural: set it before initialisation (now in %s mode)",
                       mode_name(d_.mode));
        if (!(v > 0.0 && v <= 1.0)) return error("SetReal: solver_step_s = %g s must be in (0, 1] s", v);
        solver_step_s_ = v;
        return Status::kOk;
      }
      if (vr == kVrTime) return error("SetReal: time is not settable (use SetTime or DoStep)");
      if (kind == kVrOutput || kind == kVrDerivative)
        return error("SetReal: value reference %u is not settable", vr);
      break;
  }
  return error("SetFloat64/SetReal: no Float64 variable has value reference %u (model %s)", vr, m_->name);
}

Status FmuCore::set_float64(const std::uint32_t* vr, std::size_t n, const double* v) noexcept {
  if (d_.mode == Mode::kFailed) return error("set: the instance has failed");
  for (std::size_t k = 0; k < n; ++k)
    if (Status s = set_one(vr[k], v[k]); s != Status::kOk) return s;
  return Status::kOk;
}

Status FmuCore::get_int(const std::uint32_t* vr, std::size_t n, std::int64_t* v) noexcept {
  for (std::size_t k = 0; k < n; ++k) {
    if (vr[k] != kVrSolver || iface_ != Interface::kCoSimulation || !continuous())
      return error("GetInteger/GetInt64: no integer or enumeration variable has value reference %u", vr[k]);
    v[k] = solver_;
  }
  return Status::kOk;
}

Status FmuCore::set_int(const std::uint32_t* vr, std::size_t n, const std::int64_t* v) noexcept {
  for (std::size_t k = 0; k < n; ++k) {
    if (vr[k] != kVrSolver || iface_ != Interface::kCoSimulation || !continuous())
      return error("SetInteger/SetInt64: no integer or enumeration variable has value reference %u", vr[k]);
    if (d_.mode != Mode::kInstantiated && d_.mode != Mode::kConfiguration)
      return error("SetInteger: solver is structural: set it before initialisation (now in %s mode)",
                   mode_name(d_.mode));
    if (v[k] < 1 || v[k] > kNumSolvers)
      return error(
          "SetInteger: solver = %lld is not one of 1..%d (euler, heun, rk3, rk4, dopri5, rosenbrock)",
          static_cast<long long>(v[k]), kNumSolvers);
    solver_ = static_cast<int>(v[k]);
  }
  return Status::kOk;
}

Status FmuCore::no_variables_of_type(const char* function, const std::uint32_t* vr, std::size_t n) noexcept {
  if (n == 0) return Status::kOk;
  return error("%s: model %s has no variable of this type (value reference %u)", function, m_->name, vr[0]);
}

// ---------------------------------------------------------------------------- Co-Simulation

Status FmuCore::do_step(double t_s, double h_s) noexcept {
  if (Status s = check_mode("DoStep", {Mode::kStep}); s != Status::kOk) return s;
  if (!(h_s > 0.0) || !std::isfinite(t_s))
    return error("DoStep: communication step %g s from t = %g s: the step must be positive", h_s, t_s);
  if (std::abs(t_s - d_.t) > 1e-9 * std::max(1.0, std::abs(t_s)))
    return error("DoStep: current communication point %.17g s is not the FMU's time %.17g s", t_s, d_.t);
  refresh();
  double* x = d_.x.data();
  if (continuous()) {
    // as many equal sub-steps as needed for steps of at most the structural step
    double q = h_s / solver_step_s_;
    auto k = static_cast<long long>(std::llround(q));
    if (k < 1 || std::abs(q - static_cast<double>(k)) > 1e-9 * q)
      k = static_cast<long long>(std::ceil(q - 1e-9));
    if (k < 1) k = 1;
    const double h = h_s / static_cast<double>(k);
    for (long long j = 0; j < k; ++j) integrator_->step(*this, t_s + static_cast<double>(j) * h, h, x);
    for (int i = all_finite(x, m_->num_states) ? m_->num_states : 0; i < m_->num_states; ++i) {
      if (!std::isfinite(x[i])) {
        d_.mode = Mode::kFailed;
        return error("DoStep: state %s [%s] turned %g in the step from t = %.9g s by %g s (%s)",
                     m_->states[i].name, m_->states[i].unit, x[i], t_s, h_s, kSolverNames[solver_ - 1]);
      }
    }
  } else {
    const double ts = m_->baked_step_s;
    const double t_end = t_s + h_s;
    while (true) {
      const double hit = static_cast<double>(d_.next_hit) * ts;
      if (hit >= t_end - 1e-9 * ts) break;
      // the hit at the communication point itself uses that time as given
      const double th = std::abs(hit - t_s) <= 1e-9 * ts ? t_s : hit;
      m_->update(th, x, d_.u.data(), d_.p.data(), x_next_.data());
      for (std::size_t i = 0; i < x_next_.size(); ++i) x[i] = x_next_[i];
      ++d_.next_hit;
    }
  }
  d_.t = t_s + h_s;
  outputs_valid_ = false;
  return Status::kOk;
}

// ---------------------------------------------------------------------------- Model Exchange

Status FmuCore::set_time(double t_s) noexcept {
  if (!std::isfinite(t_s)) return error("SetTime: %g is not finite", t_s);
  d_.t = t_s;
  outputs_valid_ = false;
  return Status::kOk;
}

Status FmuCore::set_continuous_states(const double* x, std::size_t n) noexcept {
  if (n != num_continuous_states())
    return error("SetContinuousStates: %zu states given, the model has %zu", n, num_continuous_states());
  for (std::size_t i = 0; i < n; ++i) d_.x[i] = x[i];
  outputs_valid_ = false;
  return Status::kOk;
}

Status FmuCore::get_continuous_states(double* x, std::size_t n) noexcept {
  if (n != num_continuous_states())
    return error("GetContinuousStates: %zu states asked for, the model has %zu", n, num_continuous_states());
  refresh();
  for (std::size_t i = 0; i < n; ++i) x[i] = d_.x[i];
  return Status::kOk;
}

Status FmuCore::get_derivatives(double* dx, std::size_t n) noexcept {
  if (n != num_continuous_states())
    return error("GetDerivatives: %zu derivatives asked for, the model has %zu states", n,
                 num_continuous_states());
  if (n == 0) return Status::kOk;
  refresh();
  m_->derivatives(d_.t, d_.x.data(), d_.u.data(), d_.p.data(), dx);
  return Status::kOk;
}

Status FmuCore::get_nominals(double* v, std::size_t n) noexcept {
  if (n != num_continuous_states())
    return error("GetNominalsOfContinuousStates: %zu asked for, the model has %zu states", n,
                 num_continuous_states());
  for (std::size_t i = 0; i < n; ++i) v[i] = 1.0;
  return Status::kOk;
}

Status FmuCore::get_event_indicators(double*, std::size_t n) noexcept {
  if (n != 0) return error("GetEventIndicators: %zu asked for, the model has none", n);
  return Status::kOk;
}

Status FmuCore::update_discrete_states(bool* next_time_defined, double* next_time_s) noexcept {
  if (Status s = check_mode("NewDiscreteStates/UpdateDiscreteStates", {Mode::kEvent}); s != Status::kOk)
    return s;
  refresh();
  *next_time_defined = false;
  *next_time_s = 0.0;
  if (continuous()) return Status::kOk;
  const double ts = m_->baked_step_s;
  double hit = static_cast<double>(d_.next_hit) * ts;
  if (hit <= d_.t + 1e-9 * ts) {
    // Embedded Coder's order at a sample hit: the outputs from the states before the update
    compute_outputs();
    d_.y_latched = y_;
    d_.latched = true;
    m_->update(d_.t, d_.x.data(), d_.u.data(), d_.p.data(), x_next_.data());
    for (std::size_t i = 0; i < x_next_.size(); ++i) d_.x[i] = x_next_[i];
    ++d_.next_hit;
    hit = static_cast<double>(d_.next_hit) * ts;
    outputs_valid_ = false;
  }
  *next_time_defined = true;
  *next_time_s = hit;
  return Status::kOk;
}

// ---------------------------------------------------------------------------- directional derivatives

bool FmuCore::provides_directional_derivatives() const noexcept { return m_->jacobian != nullptr; }

Status FmuCore::directional_derivative(const std::uint32_t* unknowns, std::size_t nu,
                                       const std::uint32_t* knowns, std::size_t nk, const double* seed,
                                       double* sensitivity, bool adjoint) noexcept {
  const char* fn = adjoint ? "GetAdjointDerivative" : "GetDirectionalDerivative";
  if (m_->jacobian == nullptr) return error("%s: model %s provides no directional derivatives", fn, m_->name);
  if (Status s = check_mode(fn, {Mode::kInitialization, Mode::kEvent, Mode::kContinuous, Mode::kStep});
      s != Status::kOk)
    return s;
  const auto n = static_cast<std::uint32_t>(m_->num_states), ni = static_cast<std::uint32_t>(m_->num_inputs),
             ny = static_cast<std::uint32_t>(m_->num_outputs);
  // every reference first, so a bad one leaves the sensitivities untouched
  for (std::size_t i = 0; i < nu; ++i) {
    const std::uint32_t r = unknowns[i];
    if (!(r - kVrDerivative < n || r - kVrOutput < ny))
      return error(
          "%s: unknown %zu (value reference %u) is neither a state derivative nor an output of model %s", fn,
          i, r, m_->name);
  }
  for (std::size_t k = 0; k < nk; ++k) {
    const std::uint32_t r = knowns[k];
    if (!(r - kVrState < n || r - kVrInput < ni))
      return error("%s: known %zu (value reference %u) is neither a state nor an input of model %s", fn, k, r,
                   m_->name);
  }
  refresh();
  m_->jacobian(d_.t, d_.x.data(), d_.u.data(), d_.p.data(), jx_.data(), ju_.data(), jyx_.data(), jyu_.data());
  // entry d unknown / d known of the Jacobians of (dx, y) with respect to (x, u)
  auto entry = [&](std::uint32_t unknown, std::uint32_t known) {
    const bool state = known - kVrState < n;
    const std::size_t c = state ? known - kVrState : known - kVrInput;
    if (unknown - kVrDerivative < n) {
      const std::size_t r = unknown - kVrDerivative;
      return state ? jx_[r * n + c] : ju_[r * ni + c];
    }
    const std::size_t r = unknown - kVrOutput;
    return state ? jyx_[r * n + c] : jyu_[r * ni + c];
  };
  if (!adjoint) {  // sensitivity = J seed
    for (std::size_t i = 0; i < nu; ++i) {
      double acc = 0.0;
      for (std::size_t k = 0; k < nk; ++k) acc += entry(unknowns[i], knowns[k]) * seed[k];
      sensitivity[i] = acc;
    }
  } else {  // sensitivity = J^T seed
    for (std::size_t k = 0; k < nk; ++k) {
      double acc = 0.0;
      for (std::size_t i = 0; i < nu; ++i) acc += seed[i] * entry(unknowns[i], knowns[k]);
      sensitivity[k] = acc;
    }
  }
  return Status::kOk;
}

// ---------------------------------------------------------------------------- FMU state

FmuCore::Snapshot* FmuCore::get_state() noexcept {
  try {
    return new Snapshot{m_, d_};
  } catch (...) {
    error("GetFMUState: out of memory");
    return nullptr;
  }
}

Status FmuCore::set_state(const Snapshot* s) noexcept {
  if (!s || s->model != m_) return error("SetFMUState: the state is not one of model %s", m_->name);
  d_ = s->data;  // same sizes: copies into the existing storage
  outputs_valid_ = false;
  return Status::kOk;
}

void FmuCore::free_state(Snapshot* s) noexcept { delete s; }

std::size_t FmuCore::serialized_size() const noexcept {
  const std::size_t doubles = 1 + d_.x.size() + d_.u.size() + d_.p.size() + d_.y_latched.size();
  return sizeof kMagic + 4 * sizeof(std::int64_t) + doubles * sizeof(double) + d_.state_set.size() + 4;
}

namespace {
struct Writer {
  std::uint8_t* p;
  template <class T>
  void put(const T& v) noexcept {
    std::memcpy(p, &v, sizeof v);
    p += sizeof v;
  }
  void put(const std::vector<double>& v) noexcept {
    std::memcpy(p, v.data(), v.size() * sizeof(double));
    p += v.size() * sizeof(double);
  }
};
struct Reader {
  const std::uint8_t* p;
  const std::uint8_t* end;
  bool ok = true;
  template <class T>
  void get(T& v) noexcept {
    if (static_cast<std::size_t>(end - p) < sizeof v) {
      ok = false;
      return;
    }
    std::memcpy(&v, p, sizeof v);
    p += sizeof v;
  }
  void get(std::vector<double>& v) noexcept {
    if (static_cast<std::size_t>(end - p) < v.size() * sizeof(double)) {
      ok = false;
      return;
    }
    std::memcpy(v.data(), p, v.size() * sizeof(double));
    p += v.size() * sizeof(double);
  }
};
}  // namespace

Status FmuCore::serialize(const Snapshot* s, std::uint8_t* out, std::size_t size) noexcept {
  if (!s || s->model != m_) return error("SerializeFMUState: the state is not one of model %s", m_->name);
  if (size < serialized_size())
    return error("SerializeFMUState: buffer of %zu bytes, %zu needed", size, serialized_size());
  Writer w{out};
  for (char c : kMagic) w.put(c);
  const Data& d = s->data;
  w.put(static_cast<std::int64_t>(d.x.size()));
  w.put(static_cast<std::int64_t>(d.u.size()));
  w.put(static_cast<std::int64_t>(d.p.size()));
  w.put(d.next_hit);
  w.put(d.t);
  w.put(d.x);
  w.put(d.u);
  w.put(d.p);
  w.put(d.y_latched);
  for (char c : d.state_set) w.put(c);
  w.put(static_cast<std::uint8_t>(d.mode));
  w.put(static_cast<std::uint8_t>(d.params_dirty));
  w.put(static_cast<std::uint8_t>(d.latched));
  w.put(static_cast<std::uint8_t>(0));
  return Status::kOk;
}

FmuCore::Snapshot* FmuCore::deserialize(const std::uint8_t* in, std::size_t size) noexcept {
  Snapshot* s = get_state();
  if (!s) return nullptr;
  Reader r{in, in + size};
  char magic[8] = {};
  for (char& c : magic) r.get(c);
  std::int64_t nx = 0, nu = 0, np = 0;
  r.get(nx);
  r.get(nu);
  r.get(np);
  Data& d = s->data;
  if (!r.ok || std::memcmp(magic, kMagic, sizeof magic) != 0 || nx != static_cast<std::int64_t>(d.x.size()) ||
      nu != static_cast<std::int64_t>(d.u.size()) || np != static_cast<std::int64_t>(d.p.size()) ||
      size != serialized_size()) {
    delete s;
    error("DeserializeFMUState: %zu bytes are not a serialized state of model %s", size, m_->name);
    return nullptr;
  }
  r.get(d.next_hit);
  r.get(d.t);
  r.get(d.x);
  r.get(d.u);
  r.get(d.p);
  r.get(d.y_latched);
  for (char& c : d.state_set) r.get(c);
  std::uint8_t mode = 0, dirty = 0, latched = 0, pad = 0;
  r.get(mode);
  r.get(dirty);
  r.get(latched);
  r.get(pad);
  if (!r.ok || mode > static_cast<std::uint8_t>(Mode::kFailed)) {
    delete s;
    error("DeserializeFMUState: damaged state of model %s", m_->name);
    return nullptr;
  }
  d.mode = static_cast<Mode>(mode);
  d.params_dirty = dirty != 0;
  d.latched = latched != 0;
  return s;
}

}  // namespace vmsim::fmi
