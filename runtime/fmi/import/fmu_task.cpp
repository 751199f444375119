#include "runtime/fmi/import/fmu_task.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "runtime/blocks/builtin.h"
#include "runtime/fmi/import/fmu.h"
#include "runtime/integrate/integrator.h"
#include "runtime/sched/signal_bus.h"
#include "runtime/sched/task.h"

namespace vmsim::fmi {
namespace {

// A parameter (or a String/Binary input) given in `params:`, set before initialisation.
struct ParamValue {
  const Variable* var = nullptr;
  double number = 0.0;
  std::string text;                 // String
  std::vector<std::uint8_t> bytes;  // Binary
};

// Values of one type moved in one call.
struct Group {
  VarType type;
  std::vector<std::uint32_t> vrs;
  std::vector<int> index;  // into the task's inputs_ / outputs_
};

std::vector<Group> group_by_type(const std::vector<const Variable*>& vars) {
  std::vector<Group> groups;
  for (std::size_t i = 0; i < vars.size(); ++i) {
    auto g =
        std::find_if(groups.begin(), groups.end(), [&](const Group& x) { return x.type == vars[i]->type; });
    if (g == groups.end()) g = groups.insert(groups.end(), Group{vars[i]->type, {}, {}});
    g->vrs.push_back(vars[i]->vr);
    g->index.push_back(static_cast<int>(i));
  }
  return groups;
}

class FmuTask;

// The Model Exchange FMU's derivatives as the integrators see them.
class FmuRhs final : public OdeRhs {
 public:
  FmuRhs(Fmu& fmu, int n) : fmu_(fmu), n_(n) {}
  int size() const noexcept override { return n_; }
  void derivatives(double t, const double* x, double* dx) noexcept override {
    const auto n = static_cast<std::size_t>(n_);
    if (!fmu_.set_time(t) || !fmu_.set_states(x, n) || !fmu_.derivatives(dx, n)) {
      bad = true;
      std::fill(dx, dx + n_, std::nan(""));
    }
  }
  bool bad = false;

 private:
  Fmu& fmu_;
  int n_;
};

class FmuTask final : public Task {
 public:
  struct Options {
    std::string name, prefix;
    SolverChoice solver;
    double period_s = 0.0;
    int max_event_iterations = 100;
    double event_tolerance_s = 1e-10;
  };

  FmuTask(std::unique_ptr<Fmu> fmu, Options o) : fmu_(std::move(fmu)), o_(std::move(o)) {
    const Description& d = fmu_->description();
    for (const auto& v : d.variables) {
      if (v.causality == Causality::kInput && on_bus(v.type)) inputs_.push_back(&v);
      if (v.causality == Causality::kOutput && on_bus(v.type)) outputs_.push_back(&v);
    }
    wires_.resize(inputs_.size());
    lo_.assign(inputs_.size(), 1.0);
    hi_.assign(inputs_.size(), 0.0);  // lo > hi: no range
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
      const Variable& v = *inputs_[i];
      // integer inputs (enumerations among them) saturate at their declared range
      if (v.type != VarType::kFloat64 && v.type != VarType::kFloat32 && v.type != VarType::kBoolean) {
        lo_[i] = v.min.value_or(-std::numeric_limits<double>::infinity());
        hi_[i] = v.max.value_or(std::numeric_limits<double>::infinity());
      }
      // an input holds its start value unless something drives it
      if (v.start) wires_[i].held = start_number(v);
    }
  }

  // ---- configuration (the factory) ----
  int find_input(const std::string& name) const {
    for (std::size_t i = 0; i < inputs_.size(); ++i)
      if (inputs_[i]->name == name) return static_cast<int>(i);
    return -1;
  }
  std::string input_names() const {
    std::string s;
    for (const auto* v : inputs_) s += (s.empty() ? "" : ", ") + v->name;
    return s.empty() ? "none" : s;
  }
  void wire(int i, const InputSource& src) {
    Wire& w = wires_[static_cast<std::size_t>(i)];
    w.given = true;
    if (src.held) {
      w.held = src.value;
      w.signal.clear();
    } else {
      w.signal = src.signal;
      w.gain = src.gain;
      w.offset = src.offset;
    }
  }
  void add_param(ParamValue p) { params_.push_back(std::move(p)); }

  // ---- Task ----
  std::string_view name() const noexcept override { return o_.name; }

  void declare(SignalBus& bus) override {
    out_ids_.clear();
    for (const auto* v : outputs_)
      out_ids_.push_back(bus.add(o_.prefix + v->name, v->unit, o_.name, v->start ? start_number(*v) : 0.0));
  }

  void connect(const SignalBus& bus) override {
    in_ids_.assign(inputs_.size(), -1);
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
      Wire& w = wires_[i];
      if (!w.signal.empty()) {
        in_ids_[i] = bus.require(w.signal, "FMU '" + o_.name + "' input " + inputs_[i]->name);
      } else if (!w.given) {
        const std::string sig = o_.prefix + inputs_[i]->name;
        SignalId id = bus.find("cmd." + sig);
        if (id < 0) {
          id = bus.find(sig);
          if (id >= 0 && bus.writer(id) == o_.name) id = -1;  // never its own output
        }
        in_ids_[i] = id;
      }
      if (in_ids_[i] >= 0) in_names_[inputs_[i]->name] = bus.name(in_ids_[i]);
    }
  }

  /// Instantiates and initialises the FMU (when the scenario is read: a refusal is an error of the
  /// scenario, and `vmsim validate` finds it).
  void initialise() {
    in_groups_ = group_by_type(inputs_);
    out_groups_ = group_by_type(outputs_);
    std::size_t most = 1;
    for (const auto& g : in_groups_) most = std::max(most, g.vrs.size());
    for (const auto& g : out_groups_) most = std::max(most, g.vrs.size());
    in_values_.assign(inputs_.size(), 0.0);
    group_in_.assign(most, 0.0);
    fmu_->instantiate(o_.name, most);
    for (const auto& p : params_) {
      const Variable& v = *p.var;
      if (v.type == VarType::kString) {
        fmu_->set_string(v.vr, p.text);
      } else if (v.type == VarType::kBinary) {
        fmu_->set_binary(v.vr, p.bytes);
      } else if (!fmu_->set(v.type, &v.vr, 1, &p.number)) {
        throw std::runtime_error(fmu_->path() + ": setting parameter " + v.name + ": " + fmu_->failure());
      }
    }
    fmu_->enter_initialization(0.0);
    for (std::size_t i = 0; i < inputs_.size(); ++i) in_values_[i] = wires_[i].held;
    set_inputs();
    if (fmu_->failure().size()) throw std::runtime_error(fmu_->path() + ": " + fmu_->failure());
    fmu_->exit_initialization();
    if (me()) {
      const std::size_t n = fmu_->state_count();
      nz_ = fmu_->event_indicator_count();
      x_.assign(n, 0.0);
      xs_.assign(n, 0.0);
      z0_.assign(nz_, 0.0);
      z1_.assign(nz_, 0.0);
      rhs_ = std::make_unique<FmuRhs>(*fmu_, static_cast<int>(n));
      if (n > 0) integ_ = std::make_unique<Integrator>(o_.solver.method, static_cast<int>(n));
      // after initialisation a Model Exchange FMU is in event mode
      if (!event_iteration(0.0, true) && !stopped_)
        throw std::runtime_error(fmu_->path() + ": the initial event iteration failed: " + failure());
    }
  }

  void step(TaskIo& io) noexcept override {
    if (stopped_) return;
    const double t = io.t_s();
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
      const Wire& w = wires_[i];
      double v = in_ids_[i] >= 0 ? w.gain * io.read(in_ids_[i]) + w.offset : w.held;
      if (lo_[i] <= hi_[i]) v = std::clamp(v, lo_[i], hi_[i]);  // NaN stays NaN (0 once converted)
      in_values_[i] = v;
    }
    if (!me()) {
      if (!set_inputs() || !get_outputs(io, t)) return io.fail();
      bool terminate = false;
      if (!fmu_->do_step(t, io.period_s(), terminate)) return io.fail();
      if (terminate) finish_early(io);
      return;
    }
    // Model Exchange: inputs held over the task's period; outputs at t before integrating
    if (!fmu_->set_time(t) || !set_inputs() || !fmu_->set_states(x_.data(), x_.size()) ||
        !fmu_->event_indicators(z0_.data(), nz_) || !get_outputs(io, t))
      return io.fail();
    const double period = io.period_s();
    const int n = std::max(1, o_.solver.substeps);
    const double h = period / n;
    for (int k = 0; k < n && !stopped_; ++k) {
      if (!advance(t + k * h, h)) return io.fail();
    }
    if (stopped_) io.request_stop();
  }

  void finish() noexcept override { fmu_->free_instance(); }

  std::string failure() const override {
    std::ostringstream os;
    os.precision(9);
    os << "FMU '" << o_.name << "' (" << fmu_->path() << ", " << interface_name(fmu_->interface()) << "): ";
    if (bad_output_ >= 0) {
      os << "output " << o_.prefix << outputs_[static_cast<std::size_t>(bad_output_)]->name << " turned "
         << bad_value_ << " at t = " << bad_t_ << " s";
    } else if (bad_state_ >= 0) {
      const auto& names = fmu_->description().state_names;
      os << "state "
         << (static_cast<std::size_t>(bad_state_) < names.size() ? names[static_cast<std::size_t>(bad_state_)]
                                                                 : std::to_string(bad_state_))
         << " turned " << bad_value_ << " at t = " << bad_t_ << " s (solver " << method_name(o_.solver.method)
         << ", " << o_.solver.substeps << " substep(s) per " << o_.period_s << " s)";
    } else if (event_overflow_) {
      os << "event iteration at t = " << bad_t_ << " s did not settle within " << o_.max_event_iterations
         << " rounds (max_event_iterations)";
    } else {
      const std::string f = fmu_->failure();
      if (f.empty()) return {};
      os << f;
    }
    return os.str();
  }

  std::string save_refusal() const override { return "an FMU's state is not saved in checkpoints"; }

  std::string describe() const override {
    const Description& d = fmu_->description();
    std::ostringstream os;
    os.precision(12);
    os << "fmu " << o_.name << ": " << fmu_->path() << " (FMI " << d.fmi_version << ", "
       << interface_name(fmu_->interface()) << ", model " << d.model_name;
    if (!d.generation_tool.empty()) os << ", from " << d.generation_tool;
    os << ")\n";
    if (me()) {
      os << "  solver " << method_name(o_.solver.method) << ", " << o_.solver.substeps << " substep(s) per "
         << o_.period_s << " s; " << d.state_names.size() << " continuous state(s), " << d.event_indicators
         << " event indicator(s)\n";
    } else {
      os << "  communication step " << o_.period_s << " s\n";
    }
    for (std::size_t i = 0; i < inputs_.size(); ++i) {
      const Variable& v = *inputs_[i];
      const Wire& w = wires_[i];
      os << "  input  " << v.name << " [" << var_type_name(v.type) << (v.unit.empty() ? "" : ", " + v.unit)
         << "]";
      auto it = in_names_.find(v.name);
      if (it != in_names_.end()) {
        os << " <- ";
        if (w.gain != 1.0) os << w.gain << " * ";
        os << it->second;
        if (w.offset != 0.0) os << " + " << w.offset;
      } else {
        os << " = " << w.held << " (held)";
      }
      os << "\n";
    }
    for (const auto* v : outputs_)
      os << "  output " << o_.prefix << v->name << " [" << var_type_name(v->type)
         << (v->unit.empty() ? "" : ", " + v->unit) << "]\n";
    for (const auto& v : d.variables) {
      if (v.causality != Causality::kParameter && v.causality != Causality::kStructuralParameter) continue;
      os << "  param  " << v.name << " [" << var_type_name(v.type) << (v.unit.empty() ? "" : ", " + v.unit)
         << "] = ";
      auto p = std::find_if(params_.begin(), params_.end(), [&](const ParamValue& x) { return x.var == &v; });
      if (p == params_.end()) {
        os << v.start.value_or("(no start)") << " (start)";
      } else if (v.type == VarType::kString || v.type == VarType::kBinary) {
        os << p->text << " (params)";
      } else {
        os << p->number << " (params)";
      }
      os << "\n";
    }
    for (const auto& v : d.variables)
      if (v.causality == Causality::kOutput && !on_bus(v.type))
        os << "  not on the bus: output " << v.name << " [" << var_type_name(v.type) << "]\n";
    return os.str();
  }

  void summarize(nlohmann::json& summary) const override {
    nlohmann::json f = {{"file", fmu_->path()},
                        {"interface", interface_name(fmu_->interface())},
                        {"events", events_},
                        {"fmu_warnings", fmu_->log().warnings},
                        {"fmu_errors", fmu_->log().errors}};
    if (fmu_->log().last[0]) f["fmu_last_message"] = std::string(fmu_->log().last);
    summary["fmu"][o_.name] = f;
  }

 private:
  struct Wire {
    bool given = false;
    double held = 0.0;
    std::string signal;
    double gain = 1.0, offset = 0.0;
  };

  static double start_number(const Variable& v) {
    if (!v.start) return 0.0;
    if (v.type == VarType::kBoolean) return *v.start == "true" || *v.start == "1" ? 1.0 : 0.0;
    return std::strtod(v.start->c_str(), nullptr);
  }

  bool me() const noexcept { return fmu_->interface() == Interface::kModelExchange; }

  bool set_inputs() noexcept {
    for (const auto& g : in_groups_) {
      for (std::size_t j = 0; j < g.index.size(); ++j)
        group_in_[j] = in_values_[static_cast<std::size_t>(g.index[j])];
      if (!fmu_->set(g.type, g.vrs.data(), g.vrs.size(), group_in_.data())) return false;
    }
    return true;
  }

  bool get_outputs(TaskIo& io, double t) noexcept {
    for (const auto& g : out_groups_) {
      if (!fmu_->get(g.type, g.vrs.data(), g.vrs.size(), group_in_.data())) return false;
      for (std::size_t j = 0; j < g.index.size(); ++j) {
        const auto i = static_cast<std::size_t>(g.index[j]);
        const double v = group_in_[j];
        io.write(out_ids_[i], v);
        if (!std::isfinite(v) && bad_output_ < 0) {
          bad_output_ = static_cast<int>(i);
          bad_value_ = v;
          bad_t_ = t;
          return false;
        }
      }
    }
    return true;
  }

  static bool crossed(const std::vector<double>& a, const std::vector<double>& b) noexcept {
    for (std::size_t i = 0; i < a.size(); ++i)
      if ((a[i] > 0.0) != (b[i] > 0.0)) return true;
    return false;
  }

  // x_ from xs_ at ta by one integrator step of h, the FMU set to it.
  bool integrate(double ta, double h) noexcept {
    std::copy(xs_.begin(), xs_.end(), x_.begin());
    if (!x_.empty() && h > 0.0) integ_->step(*rhs_, ta, h, x_.data());
    if (rhs_->bad) return false;
    const double t = ta + h;
    for (std::size_t i = 0; i < x_.size(); ++i) {
      if (!std::isfinite(x_[i])) {
        bad_state_ = static_cast<int>(i);
        bad_value_ = x_[i];
        bad_t_ = t;
        return false;
      }
    }
    return fmu_->set_time(t) && fmu_->set_states(x_.data(), x_.size()) &&
           fmu_->event_indicators(z1_.data(), nz_);
  }

  // Integrates from ta by h (to tb = ta + h), stopping at time events (hit exactly) and at state
  // events (located by bisection to event_tolerance_s) to handle them. Without events the step is
  // h as given, as a generated model's task takes it.
  bool advance(double ta, double h) noexcept {
    const double tb = ta + h;
    const double tol = 1e-12 * std::max(1.0, std::abs(tb));
    while (ta < tb - tol && !stopped_) {
      if (next_event_defined_ && next_event_s_ <= ta + tol) {  // a time event now
        if (!event_iteration(ta)) return false;
        continue;
      }
      double hs = tb - ta;
      if (hs > h) hs = h;  // the whole step: h itself, not a difference of times
      if (std::abs(hs - h) <= tol) hs = h;
      bool time_event = false;
      if (next_event_defined_ && next_event_s_ <= ta + hs + tol) {
        time_event = true;
        if (next_event_s_ < ta + hs - tol) hs = next_event_s_ - ta;
      }
      std::copy(x_.begin(), x_.end(), xs_.begin());
      if (!integrate(ta, hs)) return false;
      bool state_event = false;
      if (crossed(z0_, z1_)) {
        state_event = true;
        time_event = false;
        double lo = 0.0, hi = hs;
        while (hi - lo > o_.event_tolerance_s) {
          const double mid = 0.5 * (lo + hi);
          if (mid <= lo || mid >= hi) break;
          if (!integrate(ta, mid)) return false;
          (crossed(z0_, z1_) ? hi : lo) = mid;
        }
        hs = hi;
        if (!integrate(ta, hs)) return false;
      }
      bool enter = false, terminate = false;
      if (!fmu_->completed_step(enter, terminate)) return false;
      if (terminate) {
        stopped_ = true;
        return true;
      }
      const double t1 = time_event ? next_event_s_ : ta + hs;
      if (state_event || time_event || enter) {
        if (!event_iteration(t1)) return false;
      } else {
        std::swap(z0_, z1_);
      }
      if (hs == h && !state_event && !time_event) return true;  // the step as one
      ta = t1;
    }
    return true;
  }

  // Event mode at t: discrete states updated until they settle (at most max_event_iterations).
  // `initial`: the FMU is in event mode already (after initialisation) and its states are read.
  bool event_iteration(double t, bool initial = false) noexcept {
    if (!initial && (!fmu_->set_time(t) || !fmu_->enter_event_mode())) return false;
    EventUpdate u;
    int rounds = 0;
    do {
      if (++rounds > o_.max_event_iterations) {
        event_overflow_ = true;
        bad_t_ = t;
        return false;
      }
      u = EventUpdate{};
      if (!fmu_->update_discrete_states(u)) return false;
      if (u.terminate) {
        stopped_ = true;
        return true;
      }
    } while (u.discrete_states_need_update);
    if (!initial) ++events_;
    if (!fmu_->enter_continuous_time_mode()) return false;
    if (u.state_values_changed || initial) {
      if (!fmu_->get_states(x_.data(), x_.size())) return false;
    }
    next_event_defined_ = u.next_event_time_defined;
    next_event_s_ = u.next_event_time_s;
    return fmu_->set_time(t) && fmu_->set_states(x_.data(), x_.size()) &&
           fmu_->event_indicators(z0_.data(), nz_);
  }

  void finish_early(TaskIo& io) noexcept {
    stopped_ = true;
    io.request_stop();
  }

  std::unique_ptr<Fmu> fmu_;
  Options o_;
  std::vector<const Variable*> inputs_, outputs_;
  std::vector<Wire> wires_;
  std::vector<double> lo_, hi_;  // per input: the saturation of integer inputs (lo > hi: none)
  std::vector<ParamValue> params_;
  std::map<std::string, std::string> in_names_;  // input -> the bus signal it reads
  std::vector<SignalId> in_ids_, out_ids_;
  std::vector<Group> in_groups_, out_groups_;
  std::vector<double> in_values_, group_in_;  // group_in_: one group's values
  // Model Exchange
  std::unique_ptr<FmuRhs> rhs_;
  std::unique_ptr<Integrator> integ_;
  std::vector<double> x_, xs_, z0_, z1_;
  std::size_t nz_ = 0;
  bool next_event_defined_ = false;
  double next_event_s_ = 0.0;
  long events_ = 0;
  bool stopped_ = false, event_overflow_ = false;
  int bad_output_ = -1, bad_state_ = -1;
  double bad_value_ = 0.0, bad_t_ = 0.0;
};

std::vector<std::uint8_t> parse_hex(const ConfigNode& node) {
  const std::string s = node.as_string();
  if (s.size() % 2 != 0) node.fail("a Binary value is written as hex digits, two per byte: '" + s + "'");
  std::vector<std::uint8_t> out;
  for (std::size_t i = 0; i < s.size(); i += 2) {
    const auto hex = [&](char c) -> int {
      if (c >= '0' && c <= '9') return c - '0';
      if (c >= 'a' && c <= 'f') return c - 'a' + 10;
      if (c >= 'A' && c <= 'F') return c - 'A' + 10;
      node.fail("'" + s + "' is not hex (a Binary value is written as hex digits, two per byte)");
    };
    out.push_back(static_cast<std::uint8_t>(hex(s[i]) * 16 + hex(s[i + 1])));
  }
  return out;
}

}  // namespace

Schema fmu_task_schema() {
  Schema s("an FMU (FMI 2.0 or 3.0, Co-Simulation or Model Exchange) as a task (docs/fmi.md)");
  s.key("file").string().required().doc("the .fmu file, relative to the scenario's folder");
  s.key("name").string().doc("the task's name (default: the FMU's model identifier)");
  s.key("prefix").string().doc("prefix of its outputs on the bus (default: NAME.)");
  s.key("interface")
      .choice({"cs", "me"})
      .doc("cs (Co-Simulation) or me (Model Exchange); default cs when the FMU has it, else me");
  s.key("solver")
      .custom(kSolverForms, solver_schema())
      .def("rk4")
      .doc("Model Exchange: the runtime's fixed-step method and substeps per period (not baked)");
  s.key("params")
      .entries("parameter name -> number (Boolean: true/false), text (String) or hex digits (Binary)")
      .doc("start values of parameters (and of String or Binary inputs), set before initialisation");
  s.key("inputs")
      .entries(kInputSourceForms)
      .doc(
          "where each input comes from; unlisted inputs read cmd.PREFIX<input>, else PREFIX<input>, else "
          "hold "
          "their start value");
  s.key("max_event_iterations")
      .integer(Range::between(1, 100000))
      .def(100)
      .doc("Model Exchange: rounds of event iteration at one instant before the run fails");
  s.key("event_tolerance_s")
      .number("s", Range::between(1e-15, 1.0))
      .def(1e-10)
      .doc("Model Exchange: how closely a state event is located in time (bisection)");
  return s;
}

BuiltTask make_fmu_task(const ConfigNode& node, const BuildContext& context) {
  const ConfigNode file_node = node.at("file");
  const std::string path = context.path(file_node.as_string());
  std::unique_ptr<Fmu> fmu;
  Description described;
  try {
    described = Fmu::read_description(path);
  } catch (const std::exception& e) {
    file_node.fail(e.what());
  }
  // the interface asked for, else the FMU's own (Co-Simulation when it has both)
  Interface iface = described.cs_identifier.empty() ? Interface::kModelExchange : Interface::kCoSimulation;
  if (auto i = node.get("interface")) {
    iface = i->as_string() == "me" ? Interface::kModelExchange : Interface::kCoSimulation;
    if (const std::string why = missing_interface(described, iface); !why.empty()) i->fail(path + ": " + why);
  }
  try {
    fmu = Fmu::open(path, std::move(described), iface);
  } catch (const std::exception& e) {
    file_node.fail(e.what());
  }
  const Description& d = fmu->description();
  FmuTask::Options o;
  o.name = node.string("name", iface == Interface::kCoSimulation ? d.cs_identifier : d.me_identifier);
  o.prefix = node.has("prefix") ? node.string("prefix") : o.name + ".";
  if (auto s = node.get("solver")) {
    if (iface == Interface::kCoSimulation)
      s->fail("a Co-Simulation FMU integrates itself: solver applies to Model Exchange (interface: me)");
    o.solver = parse_solver(*s);
    if (o.solver.baked)
      s->fail("an FMU has no baked solver: choose a method (" + std::string(kSolverForms) + ")");
  }
  if (iface == Interface::kCoSimulation) {
    for (const char* k : {"max_event_iterations", "event_tolerance_s"})
      if (node.has(k)) node.at(k).fail(std::string(k) + " applies to Model Exchange (interface: me)");
  }
  o.max_event_iterations = static_cast<int>(node.integer("max_event_iterations"));
  o.event_tolerance_s = node.number("event_tolerance_s");
  BuiltTask bt;
  bt.spec = context.rate();
  o.period_s = bt.spec.divisor / context.base_rate_hz;
  auto task = std::make_unique<FmuTask>(std::move(fmu), o);
  const Description& desc = d;  // owned by the task's FMU from here on
  if (auto ps = node.get("params")) {
    for (const auto& [k, v] : ps->entries()) {
      const Variable* var = desc.find(k);
      std::string known;
      for (const auto& x : desc.variables)
        if (x.causality == Causality::kParameter || x.causality == Causality::kStructuralParameter)
          known += (known.empty() ? "" : ", ") + x.name;
      if (!var)
        v.fail("the FMU has no variable '" + k + "' (parameters: " + (known.empty() ? "none" : known) + ")");
      const bool param =
          var->causality == Causality::kParameter || var->causality == Causality::kStructuralParameter;
      const bool text_input = var->causality == Causality::kInput && !on_bus(var->type);
      if (!param && !text_input)
        v.fail("'" + k + "' is a " + causality_name(var->causality) +
               " variable, not a parameter (parameters: " + (known.empty() ? "none" : known) + ")");
      if (var->variability == "constant") v.fail("'" + k + "' is a constant of the FMU");
      ParamValue p;
      p.var = var;
      if (var->type == VarType::kString) {
        p.text = v.as_string();
      } else if (var->type == VarType::kBinary) {
        p.bytes = parse_hex(v);
        p.text = v.as_string();
      } else if (var->type == VarType::kBoolean) {
        const std::string t = v.as_string();
        p.number = (t == "true" || t == "True")     ? 1.0
                   : (t == "false" || t == "False") ? 0.0
                                                    : v.as_number(Range::all(), "");
      } else {
        p.number = v.as_number(var->min.value_or(-std::numeric_limits<double>::infinity()),
                               var->max.value_or(std::numeric_limits<double>::infinity()), var->unit);
      }
      task->add_param(std::move(p));
    }
  }
  if (auto in = node.get("inputs")) {
    for (const auto& [k, v] : in->entries()) {
      const int i = task->find_input(k);
      if (i < 0) {
        const Variable* var = desc.find(k);
        if (var && var->causality == Causality::kInput)
          v.fail("input '" + k + "' is a " + var_type_name(var->type) +
                 ", which the bus does not carry: give it in params");
        v.fail("the FMU has no input '" + k + "' (inputs: " + task->input_names() + ")");
      }
      const Variable* var = desc.find(k);
      task->wire(i, parse_input_source(v, var ? var->unit : ""));
    }
  }
  try {
    task->initialise();
  } catch (const std::exception& e) {
    file_node.fail(e.what());
  }
  bt.task = std::move(task);
  return bt;
}

void register_kinds(Registry& registry) {
  add_task_kind(registry, category::kTask, "fmu",
                "an FMU (FMI 2.0 or 3.0, Co-Simulation or Model Exchange) stepped at its rate", "plant",
                fmu_task_schema(), make_fmu_task);
}

}  // namespace vmsim::fmi
