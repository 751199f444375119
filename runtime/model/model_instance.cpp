#include "runtime/model/model_instance.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "all_models.h"
#include "runtime/sched/signal_bus.h"

namespace vmsim {
namespace {

size_t sz(int n) { return static_cast<size_t>(n); }

template <typename Info>
int find(const Info* table, int n, std::string_view name) noexcept {
  for (int i = 0; i < n; ++i) {
    if (name == table[i].name) return i;
  }
  return -1;
}

template <typename Info>
[[noreturn]] void unknown(std::string_view model, const char* kind, std::string_view name, const Info* table,
                          int n) {
  std::vector<std::string_view> candidates;
  for (int i = 0; i < n; ++i) candidates.emplace_back(table[i].name);
  std::ostringstream os;
  os << "model '" << model << "' has no " << kind << " '" << name << "'";
  if (!candidates.empty()) os << "; closest: " << closest_names(name, candidates, 3);
  throw std::invalid_argument(os.str());
}

// The shortest text that reads back as v ("0.5", "1e+07", "inf"): a value as the user wrote it.
std::string number(double v) {
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// " kg"; nothing for dimensionless parameters (unit "1").
std::string unit_suffix(const char* unit) {
  const std::string_view u(unit);
  return u.empty() || u == "1" ? std::string() : " " + std::string(u);
}

}  // namespace

std::string format_range(const gen::ParamInfo& p) {
  return (p.min_exclusive ? "(" : "[") + number(p.min_value) + ", " + number(p.max_value) +
         (p.max_exclusive ? ")" : "]");
}

std::string param_range_error(const gen::ParamInfo& p, double value) {
  if (p.admits(value)) return {};
  const std::string unit = unit_suffix(p.unit);
  return std::string(p.name) + " = " + number(value) + unit + " is outside its range " + format_range(p) +
         unit;
}

ModelInstance::ModelInstance(const gen::ModelInfo& info)
    : info_(&info),
      x_(sz(info.num_states)),
      u_(sz(info.num_inputs)),
      p_(sz(info.num_param_slots)),
      y_(sz(info.num_outputs)),
      ju_(info.jacobian != nullptr ? sz(info.num_states * info.num_inputs) : 0) {
  for (int i = 0; i < info.num_params; ++i) p_[sz(i)] = info.params[i].default_value;
  for (int i = 0; i < info.num_inputs; ++i) u_[sz(i)] = info.default_inputs[i];
  reset();
}

void ModelInstance::params_changed() noexcept { info_->update_derived(p_.data()); }

void ModelInstance::reset() noexcept {
  params_changed();
  info_->initial_states(p_.data(), x_.data());
  t_ = 0.0;
  compute_outputs();
}

void ModelInstance::compute_outputs() noexcept {
  info_->outputs_fn(t_, x_.data(), u_.data(), p_.data(), y_.data());
}

void ModelInstance::baked_steps(int n) noexcept {
  const double h = info_->baked_step_s, t0 = t_;
  for (int k = 0; k < n; ++k)
    info_->step_raw(t0 + k * h, x_.data(), u_.data(), p_.data(), k == 0 ? y_.data() : nullptr);
  t_ = t0 + n * h;
}

void ModelInstance::derivatives(double t, const double* x, double* dx) noexcept {
  info_->derivatives(t, x, u_.data(), p_.data(), dx);
}

bool ModelInstance::jacobian(double t, const double* x, double* jx) noexcept {
  if (info_->jacobian == nullptr) return false;
  info_->jacobian(t, x, u_.data(), p_.data(), jx, ju_.data(), nullptr, nullptr);
  return true;
}

int ModelInstance::state_index(std::string_view n) const noexcept {
  return find(info_->states, info_->num_states, n);
}
int ModelInstance::input_index(std::string_view n) const noexcept {
  return find(info_->inputs, info_->num_inputs, n);
}
int ModelInstance::output_index(std::string_view n) const noexcept {
  return find(info_->outputs, info_->num_outputs, n);
}
int ModelInstance::param_index(std::string_view n) const noexcept {
  return find(info_->params, info_->num_params, n);
}

int ModelInstance::require_state(std::string_view n) const {
  const int i = state_index(n);
  if (i < 0) unknown(name(), "state", n, info_->states, info_->num_states);
  return i;
}
int ModelInstance::require_input(std::string_view n) const {
  const int i = input_index(n);
  if (i < 0) unknown(name(), "input", n, info_->inputs, info_->num_inputs);
  return i;
}
int ModelInstance::require_output(std::string_view n) const {
  const int i = output_index(n);
  if (i < 0) unknown(name(), "output", n, info_->outputs, info_->num_outputs);
  return i;
}
int ModelInstance::require_param(std::string_view n) const {
  const int i = param_index(n);
  if (i < 0) unknown(name(), "parameter", n, info_->params, info_->num_params);
  return i;
}

void ModelInstance::set_param(std::string_view n, double v) {
  const int i = require_param(n);
  if (std::string e = param_range_error(i, v); !e.empty())
    throw std::invalid_argument("model '" + std::string(name()) + "': " + e);
  p_[sz(i)] = v;
  params_changed();
}

std::string ModelInstance::param_range_error(int index, double value) const {
  return vmsim::param_range_error(info_->params[index], value);
}

int ModelInstance::first_nonfinite_state() const noexcept {
  for (size_t i = 0; i < x_.size(); ++i) {
    if (!std::isfinite(x_[i])) return static_cast<int>(i);
  }
  return -1;
}

std::string describe_signals(const gen::SignalInfo* s, int n) {
  std::ostringstream os;
  size_t w = 0;
  for (int i = 0; i < n; ++i) w = std::max(w, std::string_view(s[i].name).size());
  for (int i = 0; i < n; ++i) {
    std::string name = s[i].name;
    name.resize(w, ' ');
    std::string unit = std::string("[") + s[i].unit + "]";
    unit.resize(10, ' ');
    os << "  " << name << "  " << unit << " " << s[i].description << "\n";
  }
  return os.str();
}

std::span<const gen::ModelInfo* const> builtin_models() noexcept {
  static const auto kModels = [] {
    std::array<const gen::ModelInfo*, gen::kNumModels> a{};
    for (int i = 0; i < gen::kNumModels; ++i) a[sz(i)] = &gen::model_info(i);
    return a;
  }();
  return kModels;
}

const gen::ModelInfo* find_model(std::string_view name) noexcept {
  for (const auto* m : builtin_models()) {
    if (name == m->name) return m;
  }
  return nullptr;
}

}  // namespace vmsim
