#include "runtime/ert/ert_task.h"
#include "runtime/core/rates.h"

#include <cmath>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "runtime/core/channel_function.h"

namespace vmsim::ert {

std::string rate_for_step(double step_s, double base_hz) {
  const int d = step_divisor(step_s, base_hz);
  if (d == 0) return {};
  std::ostringstream os;
  os.precision(12);
  const double hz = base_hz / d;
  if (hz == std::round(hz)) {
    os << hz;
  } else {
    os << "{period_s: " << d / base_hz << "}";
  }
  return os.str();
}

ErtTask::ErtTask(std::unique_ptr<ErtModel> model, std::string name, std::string prefix, double period_s,
                 double base_rate_hz)
    : model_(std::move(model)), name_(std::move(name)), prefix_(std::move(prefix)) {
  const Config& c = model_->config();
  const long n = whole_ratio(period_s, c.base_step_s);
  if (n == 0) {
    std::ostringstream os;
    os << "model '" << c.name << "': its fixed step " << c.base_step_s * 1e3 << " ms (base_step_s in "
       << c.file << ") does not divide the task's tick " << period_s * 1e3
       << " ms, and its solver is compiled in: ";
    const std::string rate = base_rate_hz > 0 ? rate_for_step(c.base_step_s, base_rate_hz) : "";
    if (!rate.empty()) {
      const std::string slower = rate_for_step(2.0 * c.base_step_s, base_rate_hz);
      os << "give the task `rate: " << rate
         << "` (one step per run; any rate whose period is a whole multiple "
         << "of the step will do, e.g. `rate: " << slower << "`), or ";
    } else if (base_rate_hz > 0) {
      os << "no rate of the base rate " << base_rate_hz
         << " Hz has a period that is a whole multiple of it; ";
    }
    os << "generate the model at the tick divided by a whole number (it then runs several steps per tick)";
    throw std::invalid_argument(os.str());
  }
  substeps_ = static_cast<int>(n);
  held_.assign(c.inputs.fields.size(), 0.0);
  held_given_.assign(c.inputs.fields.size(), false);
  for (std::size_t i = 0; i < c.outputs.fields.size(); ++i) {
    const Field& f = c.outputs.fields[i];
    floating_.push_back(f.type == FieldType::kDouble || f.type == FieldType::kSingle ? 1 : 0);
    (f.timing == Timing::kStepEnd ? step_end_outputs_ : tick_outputs_).push_back(static_cast<int>(i));
  }
  step_end_values_.assign(step_end_outputs_.size(), 0.0);
}

int ErtTask::require_input(const std::string& input) const {
  const int i = model_->config().inputs.find(input);
  if (i < 0) {
    std::string known;
    for (const auto& f : model_->config().inputs.fields) known += (known.empty() ? "" : ", ") + f.signal;
    throw std::invalid_argument("model '" + name_ + "' has no input '" + input +
                                "' (inputs: " + (known.empty() ? "none" : known) + ")");
  }
  return i;
}

void ErtTask::connect_input(const std::string& input, const std::string& signal, double gain, double offset) {
  wires_.push_back({require_input(input), signal, gain, offset});
}

void ErtTask::hold_input(const std::string& input, double value) {
  const auto i = static_cast<std::size_t>(require_input(input));
  held_[i] = value;
  held_given_[i] = true;
}

void ErtTask::declare(SignalBus& bus) {
  const auto& fields = model_->config().outputs.fields;
  out_ids_.clear();
  for (const auto& f : fields) out_ids_.push_back(bus.add(prefix_ + f.signal, f.unit, name_, 0.0));
}

void ErtTask::connect(const SignalBus& bus) {
  const auto& fields = model_->config().inputs.fields;
  const std::size_t n = fields.size();
  in_ids_.assign(n, -1);
  in_gain_.assign(n, 1.0);
  in_offset_.assign(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    if (held_given_[i]) continue;  // a number given for the input is that input
    const std::string sig = prefix_ + fields[i].signal;
    SignalId id = bus.find("cmd." + sig);
    if (id < 0) {
      id = bus.find(sig);
      if (id >= 0 && bus.writer(id) == name_) id = -1;  // never its own output
    }
    in_ids_[i] = id;
  }
  for (const auto& w : wires_) {
    const auto i = static_cast<std::size_t>(w.input);
    in_ids_[i] = bus.require(w.signal, "model '" + name_ + "' input " + fields[i].signal);
    in_gain_[i] = w.gain;
    in_offset_[i] = w.offset;
  }
  in_names_.assign(n, {});
  for (std::size_t i = 0; i < n; ++i) {
    if (in_ids_[i] >= 0) in_names_[i] = bus.name(in_ids_[i]);
  }
}

void ErtTask::start() {
  model_->initialize();
  // The held values replace what initialize() left in ExtU.
  for (std::size_t i = 0; i < held_.size(); ++i) model_->set_input(static_cast<int>(i), held_[i]);
  // step_end outputs at t = 0: no step has run yet, so the values initialize() left.
  for (std::size_t j = 0; j < step_end_outputs_.size(); ++j)
    step_end_values_[j] = model_->output(step_end_outputs_[j]);
}

void ErtTask::put(TaskIo& io, int output, double value) noexcept {
  io.write(out_ids_[static_cast<std::size_t>(output)], value);
  if (floating_[static_cast<std::size_t>(output)] != 0 && !std::isfinite(value) && bad_output_ < 0) {
    bad_output_ = output;
    bad_value_ = value;
    bad_t_ = io.t_s();
    io.fail();
  }
}

void ErtTask::step(TaskIo& io) noexcept {
  for (std::size_t i = 0; i < in_ids_.size(); ++i) {
    if (in_ids_[i] >= 0)
      model_->set_input(static_cast<int>(i), in_gain_[i] * io.read(in_ids_[i]) + in_offset_[i]);
  }
  // Read after the previous run's last step, these belong to this tick's time.
  for (std::size_t j = 0; j < step_end_outputs_.size(); ++j)
    put(io, step_end_outputs_[j], step_end_values_[j]);
  for (int k = 0; k < substeps_; ++k) {
    model_->output_phase();
    if (k == 0) {
      for (int i : tick_outputs_) put(io, i, model_->output(i));
    }
    model_->update_phase();
  }
  for (std::size_t j = 0; j < step_end_outputs_.size(); ++j)
    step_end_values_[j] = model_->output(step_end_outputs_[j]);
}

void ErtTask::finish() noexcept { model_->terminate(); }

std::string ErtTask::failure() const {
  if (bad_output_ < 0) return {};
  const Field& f = model_->config().outputs.fields[static_cast<std::size_t>(bad_output_)];
  std::ostringstream os;
  os.precision(9);
  os << "model '" << name_ << "': output " << prefix_ << f.signal << " [" << f.unit << "] turned "
     << bad_value_ << " at t = " << bad_t_ << " s (Embedded Coder model " << model_->config().file
     << ", solver " << model_->config().solver << ")";
  return os.str();
}

std::string ErtTask::wiring() const {
  const Config& c = model_->config();
  std::ostringstream os;
  os << "model " << name_ << " (Embedded Coder, " << c.library << "): solver " << c.solver << " compiled in, "
     << "step " << c.base_step_s << " s, " << substeps_ << " step(s) per tick, " << c.rates.size()
     << " rate(s)\n";
  for (std::size_t i = 0; i < c.inputs.fields.size(); ++i) {
    os << "  " << prefix_ << c.inputs.fields[i].signal;
    const SignalId id = i < in_ids_.size() ? in_ids_[i] : -1;
    if (id >= 0) {
      os << " <- ";
      if (in_gain_[i] != 1.0) os << in_gain_[i] << " * ";
      os << in_names_[i];
      if (in_offset_[i] != 0.0) os << " + " << in_offset_[i];
    } else {
      os << " = " << held_[i] << " (held)";
    }
    os << "\n";
  }
  std::string step_end;
  for (int i : step_end_outputs_)
    step_end +=
        (step_end.empty() ? "" : ", ") + prefix_ + c.outputs.fields[static_cast<std::size_t>(i)].signal;
  if (!step_end.empty()) os << "  at the end of the step (timing: step_end): " << step_end << "\n";
  return os.str();
}

Schema ert_task_schema() {
  Schema s("an Embedded Coder model from its own shared library, described by a model YAML (docs/ert.md)");
  s.key("config").string().required().doc(
      "the model YAML (entry points, fields, base step), relative to the scenario's folder");
  s.key("name").string().doc("the task's name (default: the model's name)");
  s.key("prefix").string().def("").doc("prefix of its signals on the bus, e.g. ctrl. for ctrl.<output>");
  s.key("inputs")
      .entries(kInputSourceForms)
      .doc("where each input field comes from; unlisted ones read a signal of their name, else hold 0");
  return s;
}

BuiltTask make_ert_task(const ConfigNode& node, const BuildContext& context) {
  const ConfigNode cfg_node = node.at("config");
  Config cfg;
  try {
    cfg = load_config(context.path(cfg_node.as_string()));
  } catch (const ConfigError& e) {
    cfg_node.fail(e.what());
  }
  const std::string name = node.string("name", cfg.name);
  const std::string prefix = node.string("prefix");
  const ConfigNode rate_node = node.has("rate") ? node.at("rate") : cfg_node;
  BuiltTask bt;
  bt.spec = context.rate();
  std::unique_ptr<ErtTask> task;
  try {
    auto model = std::make_unique<ErtModel>(std::move(cfg));
    task = std::make_unique<ErtTask>(std::move(model), name, prefix, bt.spec.divisor / context.base_rate_hz,
                                     context.base_rate_hz);
  } catch (const std::invalid_argument& e) {
    rate_node.fail(e.what());
  } catch (const std::exception& e) {
    cfg_node.fail(e.what());
  }
  if (auto in = node.get("inputs")) {
    for (const auto& [k, v] : in->entries()) {
      try {
        const auto& fields = task->model().config().inputs.fields;
        const int f = task->model().config().inputs.find(k);
        const InputSource src = parse_input_source(v, f >= 0 ? fields[static_cast<std::size_t>(f)].unit : "");
        if (src.held) {
          task->hold_input(k, src.value);
        } else {
          task->connect_input(k, src.signal, src.gain, src.offset);
        }
      } catch (const std::invalid_argument& e) {
        v.fail(e.what());
      }
    }
  }
  bt.task = std::move(task);
  return bt;
}

}  // namespace vmsim::ert
