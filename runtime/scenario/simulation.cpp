#include "runtime/scenario/simulation.h"

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "runtime/blocks/drive_controller.h"
#include "runtime/blocks/operator_task.h"
#include "runtime/log/log_task.h"
#include "runtime/model/model_task.h"
#include "runtime/scenario/channel.h"
#include "runtime/scenario/config_node.h"

namespace vmsim {
namespace fs = std::filesystem;

namespace {

constexpr double kPi = 3.14159265358979323846;

// Default rate table. Budgets are [A] assumptions sized for the 2 kHz base period (500 us).
struct DefaultRate {
  const char* rate_class;
  double hz;
  double budget_us;
  int priority;
  TaskPhase phase;
};
constexpr DefaultRate kDefaultRates[] = {
    {"plant", 2000, 250, 0, TaskPhase::kCompute},  {"controller", 1000, 50, 0, TaskPhase::kCompute},
    {"operator", 100, 50, 0, TaskPhase::kCompute}, {"reference", 100, 20, 0, TaskPhase::kCompute},
    {"human", 100, 200, 0, TaskPhase::kCompute},   {"automation", 100, 200, 0, TaskPhase::kCompute},
    {"publish", 100, 100, 0, TaskPhase::kObserve}, {"log", 100, 50, 0, TaskPhase::kObserve},
};

int divisor_for(const ConfigNode& where, double hz, double base_hz) {
  const double d = base_hz / hz;
  const long n = std::lround(d);
  if (n < 1 || std::abs(d - static_cast<double>(n)) > 1e-9 * d) {
    std::ostringstream os;
    os << hz << " Hz does not divide the base rate " << base_hz << " Hz (use base / N: " << base_hz << ", "
       << base_hz / 2 << ", " << base_hz / 4 << ", " << base_hz / 5 << ", " << base_hz / 10 << ", "
       << base_hz / 20 << " ... Hz)";
    where.fail(os.str());
  }
  return static_cast<int>(n);
}

}  // namespace

struct Simulation::Builder {
  Simulation& sim;
  const Registry& reg;
  const ScenarioOverrides& ov;
  BuildContext ctx;
  std::vector<std::pair<std::string, ConfigNode>> task_nodes;  // task name -> its section, for errors

  void add(BuiltTask bt, const ConfigNode& node) {
    const std::string name(bt.task->name());
    if (sim.sched_->find(name) >= 0) node.fail("a second task named '" + name + "'");
    sim.sched_->add(std::move(bt.task), bt.spec);
    task_nodes.emplace_back(name, node);
  }

  void rates(const ConfigNode& root) {
    for (const auto& d : kDefaultRates) {
      TaskSpec s;
      s.divisor = static_cast<int>(std::lround(ctx.base_rate_hz / d.hz));
      if (s.divisor < 1) s.divisor = 1;
      s.budget_s = d.budget_us * 1e-6;
      s.priority = d.priority;
      s.phase = d.phase;
      ctx.rates[d.rate_class] = s;
    }
    const auto r = root.get("rates");
    if (!r) return;
    for (const auto& [cls, node] : r->entries()) {
      auto it = ctx.rates.find(cls);
      if (it == ctx.rates.end()) {
        node.fail("unknown rate class '" + cls +
                  "' (known: plant, controller, operator, reference, human, automation, publish, log)");
      }
      TaskSpec& s = it->second;
      if (node.is_scalar()) {
        s.divisor = divisor_for(node, node.as_number(1e-3, ctx.base_rate_hz, "Hz"), ctx.base_rate_hz);
        continue;
      }
      if (auto hz = node.get("hz"))
        s.divisor = divisor_for(*hz, hz->as_number(1e-3, ctx.base_rate_hz, "Hz"), ctx.base_rate_hz);
      s.budget_s = node.number("budget_us", 0, 1e7, "us", s.budget_s * 1e6) * 1e-6;
      s.priority = static_cast<int>(node.integer("priority", -1000, 1000, s.priority));
      node.done();
    }
  }

  void model(const ConfigNode& m) {
    const ConfigNode name_node = m.at("name");
    const std::string name = name_node.as_string();
    const gen::ModelInfo* info = find_model(name);
    if (info == nullptr) {
      std::string known;
      for (const auto* i : builtin_models()) known += (known.empty() ? "" : ", ") + std::string(i->name);
      name_node.fail("no model '" + name + "' in this build (models: " + known +
                     "; `vmsim models` lists them)");
    }
    SolverChoice solver;
    const bool discrete = info->kind == gen::ModelKind::kDiscrete;
    if (discrete && m.has("solver")) {
      m.at("solver").fail("model '" + name + "' is discrete (updated every " +
                          std::to_string(info->baked_step_s) + " s); it has no solver to choose");
    }
    if (auto s = m.get("solver")) {
      auto method_of = [](const ConfigNode& n) {
        const std::string v = n.as_string();
        if (v == "baked") return std::optional<Method>();
        const auto mm = parse_method(v);
        if (!mm)
          n.fail("unknown solver '" + v + "' (baked, euler, heun, rk3, rk4, dopri5, rosenbrock, ode1..ode5)");
        return mm;
      };
      if (s->is_scalar()) {
        const auto mm = method_of(*s);
        solver.baked = !mm;
        if (mm) solver.method = *mm;
      } else {
        const auto mm = method_of(s->at("method"));
        solver.baked = !mm;
        if (mm) solver.method = *mm;
        solver.substeps = static_cast<int>(s->integer("substeps", 1, 1000, 1));
        if (solver.baked && s->has("substeps"))
          s->at("substeps").fail("substeps do not apply to the baked solver");
        s->done();
      }
    }
    // Continuous models run at the plant rate, discrete ones (controllers) at the controller rate.
    TaskSpec spec = ctx.rate(discrete ? "controller" : "plant");
    std::unique_ptr<ModelTask> task;
    try {
      task = std::make_unique<ModelTask>(*info, solver, spec.divisor / ctx.base_rate_hz);
    } catch (const std::invalid_argument& e) {
      (m.get("solver") ? *m.get("solver") : name_node).fail(e.what());
    }
    ModelInstance& mi = task->model();
    if (auto p = m.get("params")) {
      for (const auto& [k, v] : p->entries()) {
        const int i = mi.param_index(k);
        if (i < 0) {
          try {
            mi.require_param(k);
          } catch (const std::exception& e) {
            v.fail(e.what());
          }
        }
        const double x = v.as_number(-1e300, 1e300, info->params[i].unit);
        if (const std::string e = mi.param_range_error(i, x); !e.empty()) v.fail(e);
        mi.params()[static_cast<size_t>(i)] = x;
      }
    }
    mi.reset();
    if (auto x0 = m.get("initial_state")) {
      for (const auto& [k, v] : x0->entries()) {
        const int i = mi.state_index(k);
        if (i < 0) {
          try {
            mi.require_state(k);
          } catch (const std::exception& e) {
            v.fail(e.what());
          }
        }
        mi.states()[static_cast<size_t>(i)] = v.as_number(-1e300, 1e300, info->states[i].unit);
      }
      mi.compute_outputs();
    }
    if (auto in = m.get("inputs")) {
      for (const auto& [k, v] : in->entries()) {
        const int i = mi.input_index(k);
        if (i < 0) {
          try {
            mi.require_input(k);
          } catch (const std::exception& e) {
            v.fail(e.what());
          }
        }
        const InputSource src = parse_input_source(v, info->inputs[i].unit);
        if (src.held) {
          mi.inputs()[static_cast<size_t>(i)] = src.value;
        } else {
          task->connect_input(k, src.signal, src.gain, src.offset);
        }
      }
    }
    m.done();
    sim.models_.push_back(task.get());
    add({std::move(task), spec}, m);
  }

  void operator_section(const std::optional<ConfigNode>& op) {
    std::vector<OperatorTask::NamedSource> sources;
    std::array<ChannelAssignment, kOperatorChannels> channels;
    if (op) {
      if (auto src = op->get("sources")) {
        for (const auto& [sname, node] : src->entries()) {
          const ConfigNode kind_node = node.at("kind");
          const std::string kind = kind_node.as_string();
          const SourceFactory* f = reg.source_kind(kind);
          if (f == nullptr) {
            std::string known;
            for (const auto& k : reg.source_kinds()) known += (known.empty() ? "" : ", ") + k;
            std::string hint;
            if (kind == "human") hint = "; the simulated human comes with issue 5";
            if (kind == "evdev" || kind == "can" || kind == "device")
              hint = "; devices come with issue 6 (hal/)";
            kind_node.fail("unknown operator source kind '" + kind + "' in this build (kinds: " + known +
                           hint + ")");
          }
          auto s = (*f)(node, ctx);
          node.done();
          sim.source_kinds_.push_back(kind);
          sources.push_back({sname, std::move(s)});
        }
      }
      if (auto ch = op->get("channels")) {
        for (const auto& [cname, node] : ch->entries()) {
          const int i = operator_channel_index(cname);
          if (i < 0 || i == kOperatorChannels - 1) {
            node.fail(i < 0
                          ? "unknown operator channel '" + cname +
                                "' (steering_wheel_angle_rad, throttle, brake, clutch, axis0..axis7, buttons)"
                          : std::string("'valid' is computed from the sources, not assigned"));
          }
          double lo = -1.0, hi = 1.0;
          std::string unit = "1";
          if (i == 0) {
            lo = -4 * kPi;  // [A] two turns each way: more than a truck's steering wheel has
            hi = 4 * kPi;
            unit = "rad";
          } else if (i <= 3) {
            lo = 0.0;
          } else if (i == 12) {
            lo = 0.0;
            hi = 4294967295.0;
          }
          ChannelAssignment& a = channels[static_cast<size_t>(i)];
          if (node.is_map() && node.has("source")) {
            const ConfigNode sn = node.at("source");
            const std::string want = sn.as_string();
            a.source = -1;
            for (size_t k = 0; k < sources.size(); ++k) {
              if (sources[k].name == want) a.source = static_cast<int>(k);
            }
            if (a.source < 0) sn.fail("no operator source named '" + want + "' under operator.sources");
            a.source_channel = i;
            if (auto c = node.get("channel")) {
              a.source_channel = operator_channel_index(c->as_string());
              if (a.source_channel < 0) c->fail("unknown operator channel '" + c->as_string() + "'");
            }
            node.done();
          } else {
            a.function = parse_channel(node, lo, hi, unit, ctx.seed ^ name_hash("operator." + cname));
            if (node.is_map()) node.done();
          }
        }
      }
      op->done();
    }
    auto task = std::make_unique<OperatorTask>(std::move(sources), std::move(channels));
    sim.operator_ = task.get();
    add({std::move(task), ctx.rate("operator")}, op ? *op : ConfigNode::parse_string("{}", sim.file_));
  }

  void references(const ConfigNode& r) {
    std::vector<ReferenceTask::Reference> refs;
    for (const auto& [name, node] : r.entries()) {
      for (char c : name) {
        if (!(std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) ||
              c == '_')) {
          node.fail("reference names use a-z, 0-9 and _ (with a unit suffix, e.g. speed_mps)");
        }
      }
      std::string unit;
      if (node.is_map()) unit = node.string("unit", "");
      auto f = parse_channel(node, -1e12, 1e12, unit, ctx.seed ^ name_hash("ref." + name));
      if (node.is_map()) node.done();
      refs.push_back({name, unit, std::move(f)});
    }
    r.done();
    add({std::make_unique<ReferenceTask>(std::move(refs)), ctx.rate("reference")}, r);
  }

  void controller(const ConfigNode& c) {
    if (auto d = c.get("drive")) {
      DriveController::Config cfg;
      const std::string mode = d->choice("mode", {"pedals", "speed", "automation"}, "pedals");
      cfg.mode = mode == "speed"        ? DriveController::Mode::kSpeed
                 : mode == "automation" ? DriveController::Mode::kAutomation
                                        : DriveController::Mode::kPedals;
      cfg.reference = d->string("reference", cfg.reference);
      cfg.speed_signal = d->string("speed_signal", cfg.speed_signal);
      cfg.kp_Nm_per_mps = d->number("kp_Nm_per_mps", 0, 1e7, "N m/(m/s)", cfg.kp_Nm_per_mps);
      cfg.ki_Nm_per_m = d->number("ki_Nm_per_m", 0, 1e7, "N m/m", cfg.ki_Nm_per_m);
      cfg.integral_limit_m = d->number("integral_limit_m", 0, 1e6, "m", cfg.integral_limit_m);
      cfg.max_drive_torque_Nm = d->number("max_drive_torque_Nm", 0, 1e6, "N m", cfg.max_drive_torque_Nm);
      cfg.min_drive_torque_Nm = d->number("min_drive_torque_Nm", -1e6, 0, "N m", cfg.min_drive_torque_Nm);
      cfg.max_brake_torque_Nm = d->number("max_brake_torque_Nm", 0, 1e6, "N m", cfg.max_brake_torque_Nm);
      const std::string axles = d->choice("driven_axles", {"rear", "front", "both"}, "rear");
      cfg.front_drive = axles != "rear";
      cfg.rear_drive = axles != "front";
      d->done();
      add({std::make_unique<DriveController>(cfg), ctx.rate("controller")}, *d);
    }
    c.done();
  }

  void automation(const ConfigNode& a) {
    const ConfigNode mode_node = a.at("mode");
    const std::string mode = mode_node.as_choice({"none", "non-cooperative", "cooperative", "external"});
    sim.automation_mode_ = mode;
    if (mode != "none") {
      const TaskFactory* f = reg.automation(mode);
      if (f == nullptr) {
        mode_node.fail("automation mode '" + mode +
                       "' is not in this build (no linked library registers it); use mode: none");
      }
      add((*f)(a, ctx), a);
    }
    a.done();
  }

  void tasks(const ConfigNode& t) {
    for (const auto& node : t.items()) {
      const ConfigNode kind_node = node.at("kind");
      const TaskFactory* f = reg.task_kind(kind_node.as_string());
      if (f == nullptr) {
        std::string known;
        for (const auto& k : reg.task_kinds()) known += (known.empty() ? "" : ", ") + k;
        kind_node.fail("unknown task kind '" + kind_node.as_string() +
                       "' in this build (kinds: " + (known.empty() ? std::string("none") : known) + ")");
      }
      add((*f)(node, ctx), node);
      node.done();
    }
  }

  void outputs(const std::optional<ConfigNode>& o) {
    sim.out_dir_ = "out/" + sim.name_;
    std::vector<std::tuple<std::string, std::vector<std::string>, int, ConfigNode>> logs;
    if (o) {
      sim.out_dir_ = o->string("folder", sim.out_dir_);
      sim.write_summary_ = o->boolean("summary", true);
      if (auto l = o->get("logs")) {
        int k = 0;
        for (const auto& node : l->items()) {
          const std::string file = node.string("file");
          if (file.empty() || file.find('/') != std::string::npos) {
            node.at("file").fail("a file name inside the output folder, without '/'");
          }
          std::vector<std::string> pats;
          const ConfigNode sig = node.at("signals");
          if (sig.is_scalar()) {
            pats.push_back(sig.as_string());
          } else {
            for (const auto& s : sig.items()) pats.push_back(s.as_string());
          }
          if (pats.empty()) sig.fail("list at least one signal (or \"*\" for all)");
          const int dec = static_cast<int>(node.integer("decimation", 1, 100000000, ctx.rate("log").divisor));
          node.done();
          logs.emplace_back(file, pats, dec, node);
          ++k;
        }
      }
      o->done();
    }
    if (ov.out_dir) sim.out_dir_ = *ov.out_dir;
    const auto writing = sim.mode_ == RunMode::kSil ? LogTask::Writing::kDirect : LogTask::Writing::kThreaded;
    int k = 0;
    for (auto& [file, pats, dec, node] : logs) {
      TaskSpec spec = ctx.rate("log");
      spec.divisor = dec;
      auto t = std::make_unique<LogTask>(k == 0 ? "log" : "log" + std::to_string(k + 1),
                                         (fs::path(sim.out_dir_) / file).string(), pats, writing);
      sim.logs_.push_back(t.get());
      add({std::move(t), spec}, node);
      ++k;
    }
  }

  void realtime(const std::optional<ConfigNode>& r) {
    if (r) {
      sim.rt_.speed = r->number("speed", 0.01, 100, "x real time", 1.0);
      const std::string p = r->choice("overrun", {"skip", "catch_up", "stop"}, "skip");
      sim.rt_.overrun = p == "skip"   ? OverrunPolicy::kSkip
                        : p == "stop" ? OverrunPolicy::kStop
                                      : OverrunPolicy::kCatchUp;
      sim.rt_.max_catchup = static_cast<int>(r->integer("max_catchup", 1, 1000, 4));
      sim.rt_.fifo_priority = static_cast<int>(r->integer("fifo_priority", 0, 99, 0));
      sim.rt_.cpu = static_cast<int>(r->integer("cpu", -1, 1023, -1));
      sim.rt_.lock_memory = r->boolean("lock_memory", false);
      r->done();
    }
    if (ov.speed) sim.rt_.speed = *ov.speed;
    if (ov.overrun) sim.rt_.overrun = *ov.overrun;
    if (ov.fifo_priority) sim.rt_.fifo_priority = *ov.fifo_priority;
    if (ov.cpu) sim.rt_.cpu = *ov.cpu;
    if (ov.lock_memory) sim.rt_.lock_memory = *ov.lock_memory;
  }

  void build(const ConfigNode& root) {
    if (!root.is_map()) root.fail("a scenario is a map of keys (scenario, duration_s, model, ...)");
    sim.name_ = root.string("scenario");
    for (char c : sim.name_) {
      if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-')) {
        root.at("scenario").fail("a scenario name uses letters, digits, '_' and '-'");
      }
    }
    sim.description_ = root.string("description", "");
    sim.duration_s_ = root.number("duration_s", 0.0, 1e7, "s");
    sim.seed_ = static_cast<std::uint64_t>(root.integer("seed", 0, 9007199254740991LL, 0));
    if (ov.duration_s) sim.duration_s_ = *ov.duration_s;
    if (ov.seed) sim.seed_ = *ov.seed;
    sim.mode_ = root.choice("mode", {"sil", "realtime"}, "sil") == "sil" ? RunMode::kSil : RunMode::kRealtime;
    if (ov.mode) sim.mode_ = *ov.mode;
    ctx.seed = sim.seed_;
    ctx.scenario_dir = fs::path(sim.file_).parent_path().string();
    ctx.base_rate_hz = root.number("base_rate_hz", 1.0, 100000.0, "Hz", 2000.0);
    sim.sched_ = std::make_unique<Scheduler>(ctx.base_rate_hz);
    rates(root);
    realtime(root.get("realtime"));

    // The computing tasks first (the scheduler sorts by rate anyway), then the observers.
    const ConfigNode m = root.at("model");
    if (m.is_sequence()) {
      for (const auto& one : m.items()) model(one);
    } else {
      model(m);
    }
    operator_section(root.get("operator"));
    if (auto r = root.get("references")) references(*r);
    if (auto c = root.get("controller")) controller(*c);
    if (auto a = root.get("automation")) automation(*a);
    if (auto t = root.get("tasks")) tasks(*t);
    outputs(root.get("outputs"));
    root.done();

    try {
      sim.sched_->connect();
    } catch (const TaskError& e) {
      // Name the scenario section of the task that could not connect.
      for (const auto& [tname, node] : task_nodes) {
        if (tname == e.task()) node.fail(e.what());
      }
      root.fail(e.what());
    }
  }
};

std::unique_ptr<Simulation> Simulation::load(const std::string& path, const Registry& registry,
                                             const ScenarioOverrides& overrides) {
  std::unique_ptr<Simulation> sim(new Simulation());
  sim->file_ = path;
  const ConfigNode root = ConfigNode::parse_file(path);
  Builder b{*sim, registry, overrides, {}, {}};
  try {
    b.build(root);
  } catch (const ConfigError&) {
    throw;
  } catch (const std::exception& e) {
    throw ConfigError(path + ": " + e.what());
  }
  return sim;
}

Simulation::~Simulation() = default;

std::string Simulation::describe() const {
  std::ostringstream os;
  os << "scenario " << name_ << " (" << file_ << "): " << duration_s_ << " s, seed " << seed_ << ", "
     << (mode_ == RunMode::kSil ? "sil" : "realtime") << ", automation " << automation_mode_ << "\n";
  if (!description_.empty()) os << "  " << description_ << "\n";
  os << "rate table (base " << sched_->base_rate_hz() << " Hz):\n" << sched_->table();
  for (const auto* m : models_) {
    os << "model " << m->name() << ": " << m->solver_name() << ", " << m->substeps()
       << " substep(s) per period\n"
       << m->wiring();
  }
  os << "outputs: " << out_dir_ << "/\n";
  for (const auto* l : logs_) os << "  " << l->path() << ": " << l->columns() << " columns\n";
  return os.str();
}

std::string Simulation::format_stats(const LoopStats& loop, const std::vector<TaskStats>& tasks) const {
  std::ostringstream os;
  os << "execution time per task:\n";
  char line[256];
  for (int i = 0; i < sched_->size() && i < static_cast<int>(tasks.size()); ++i) {
    const auto& s = tasks[static_cast<size_t>(i)];
    std::snprintf(line, sizeof line, "  %-16s %6.0f Hz  %s, over budget %llu\n",
                  std::string(sched_->task(i).name()).c_str(),
                  sched_->base_rate_hz() / sched_->spec(i).divisor, s.exec.summary_us().c_str(),
                  static_cast<unsigned long long>(s.budget_overruns));
    os << line;
  }
  os << "  whole tick              " << loop.tick_exec.summary_us() << "\n";
  if (mode_ == RunMode::kRealtime) {
    os << "wake-up latency:      " << loop.wake_latency.summary_us() << "\n";
    std::snprintf(
        line, sizeof line, "overruns %llu, missed periods %llu, catch-up ticks %llu, max lateness %.1f us\n",
        static_cast<unsigned long long>(loop.overruns), static_cast<unsigned long long>(loop.missed_periods),
        static_cast<unsigned long long>(loop.catchup_ticks), static_cast<double>(loop.max_lateness_ns) / 1e3);
    os << line;
  }
  return os.str();
}

namespace {

nlohmann::json histogram_json(const Histogram& h) {
  nlohmann::json j;
  j["count"] = h.count();
  j["min_us"] = static_cast<double>(h.min_ns()) / 1e3;
  j["mean_us"] = h.mean_ns() / 1e3;
  j["p50_us"] = static_cast<double>(h.quantile_ns(0.5)) / 1e3;
  j["p99_us"] = static_cast<double>(h.quantile_ns(0.99)) / 1e3;
  j["p999_us"] = static_cast<double>(h.quantile_ns(0.999)) / 1e3;
  j["max_us"] = static_cast<double>(h.max_ns()) / 1e3;
  nlohmann::json lo = nlohmann::json::array(), n = nlohmann::json::array();
  for (int i = 0; i < Histogram::kBins; ++i) {
    if (h.bin(i) == 0) continue;
    lo.push_back(static_cast<double>(Histogram::bin_lower_ns(i)) / 1e3);
    n.push_back(h.bin(i));
  }
  j["histogram"] = {{"bin_lower_us", lo}, {"count", n}};
  return j;
}

void write_atomically(const std::string& path, const std::string& text) {
  const std::string part = path + ".part";
  {
    std::ofstream f(part);
    if (!f) throw std::runtime_error("cannot create " + part);
    f << text;
    if (!f.flush()) throw std::runtime_error("write error on " + part);
  }
  fs::rename(part, path);
}

}  // namespace

RunReport Simulation::run(Clock& clock, const RunControl& ctl) {
  RunReport rep;
  const auto ticks = static_cast<std::uint64_t>(std::llround(duration_s_ * sched_->base_rate_hz()));
  fs::create_directories(out_dir_);
  fs::remove(fs::path(out_dir_) / "summary.json");  // written again at the end; none while running
  for (int i = 0; i < sched_->size(); ++i) sched_->task(i).start();

  Loop loop(*sched_, clock, ctl.stop);
  std::atomic<bool> done{false};
  // Non-RT monitor: progress line and on-demand statistics, never touching the loop's data.
  std::thread monitor([&] {
    const bool tty = ctl.report != nullptr && isatty(fileno(ctl.report)) != 0;
    const bool progress = ctl.progress && ctl.report != nullptr;
    const auto t0 = std::chrono::steady_clock::now();
    auto last = t0;
    StatsSnapshot snap;
    bool waiting = false;
    while (!done.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      if (ctl.dump != nullptr && ctl.dump->exchange(false)) {
        loop.request_snapshot();
        waiting = true;
      }
      if (waiting && loop.take_snapshot(snap) && ctl.report != nullptr) {
        waiting = false;
        std::fprintf(ctl.report, "\nvmsim: statistics at t = %.3f s\n%s", snap.sim_s,
                     format_stats(snap.loop, snap.tasks).c_str());
      }
      const auto now = std::chrono::steady_clock::now();
      if (progress && now - last >= std::chrono::seconds(1)) {
        last = now;
        const double sim_t = static_cast<double>(loop.progress()) * sched_->base_period_s();
        const double wall = std::chrono::duration<double>(now - t0).count();
        std::fprintf(ctl.report, "%st = %.1f / %.1f s (%.0f%%), %.1fx real time%s", tty ? "\r" : "", sim_t,
                     duration_s_, duration_s_ > 0 ? 100.0 * sim_t / duration_s_ : 100.0, sim_t / wall,
                     tty ? "" : "\n");
        std::fflush(ctl.report);
      }
    }
    if (progress && tty) std::fprintf(ctl.report, "\n");
  });

  std::vector<std::string> warnings;
  if (mode_ == RunMode::kSil) {
    rep.outcome = loop.run_sil(ticks);
  } else {
    warnings = apply_realtime_setup(rt_);
    for (const auto& w : warnings)
      std::fprintf(ctl.report != nullptr ? ctl.report : stderr, "vmsim: warning: %s\n", w.c_str());
    rep.outcome = loop.run_realtime(ticks, rt_);
  }
  done = true;
  monitor.join();
  sched_->finish();

  const bool failed =
      rep.outcome.reason == StopReason::kTaskFailed || rep.outcome.reason == StopReason::kOverrun;
  rep.status = failed ? "failed" : rep.outcome.reason == StopReason::kCompleted ? "completed" : "stopped";
  if (rep.outcome.reason == StopReason::kTaskFailed && rep.outcome.failed_task >= 0) {
    rep.failure = sched_->task(rep.outcome.failed_task).failure();
    if (rep.failure.empty())
      rep.failure = "task '" + std::string(sched_->task(rep.outcome.failed_task).name()) + "' failed";
  } else if (rep.outcome.reason == StopReason::kOverrun) {
    char b[160];
    std::snprintf(b, sizeof b, "tick %llu overran its deadline by %.1f us (overrun policy: stop)",
                  static_cast<unsigned long long>(rep.outcome.ticks),
                  static_cast<double>(loop.stats().max_lateness_ns) / 1e3);
    rep.failure = b;
  }
  for (auto* l : logs_) {
    const std::string err = l->close(!failed);
    if (!err.empty()) {
      rep.status = "failed";
      rep.failure += (rep.failure.empty() ? "" : "; ") + err;
    }
    rep.logs.push_back(failed || !err.empty() ? l->path() + ".part" : l->path());
  }
  rep.exit_code = rep.status == "failed" ? 1 : 0;

  std::vector<TaskStats> stats(static_cast<size_t>(sched_->size()));
  sched_->copy_stats(stats);
  if (ctl.report != nullptr) {
    std::fprintf(ctl.report, "vmsim run %s: %s after %.3f s simulated in %.3f s wall (%.1fx real time)%s%s\n",
                 name_.c_str(), rep.status.c_str(), rep.outcome.sim_s, rep.outcome.wall_s,
                 rep.outcome.wall_s > 0 ? rep.outcome.sim_s / rep.outcome.wall_s : 0.0,
                 rep.outcome.reason == StopReason::kSignal ? " (signal)" : "", rep.failure.empty() ? "" : "");
    if (!rep.failure.empty()) std::fprintf(ctl.report, "  FAILED: %s\n", rep.failure.c_str());
    std::fprintf(ctl.report, "%s", format_stats(loop.stats(), stats).c_str());
  }

  if (write_summary_) {
    nlohmann::json j;
    j["vmsim_summary_version"] = 1;
    j["scenario"] = name_;
    j["file"] = file_;
    j["seed"] = seed_;
    j["mode"] = mode_ == RunMode::kSil ? "sil" : "realtime";
    j["automation"] = automation_mode_;
    j["status"] = rep.status;
    j["stop_reason"] = stop_reason_name(rep.outcome.reason);
    if (!rep.failure.empty()) j["failure"] = rep.failure;
    j["ticks"] = rep.outcome.ticks;
    j["sim_time_s"] = rep.outcome.sim_s;
    j["wall_time_s"] = rep.outcome.wall_s;
    j["real_time_factor"] = rep.outcome.wall_s > 0 ? rep.outcome.sim_s / rep.outcome.wall_s : 0.0;
    j["base_rate_hz"] = sched_->base_rate_hz();
    if (mode_ == RunMode::kRealtime) {
      const char* pol[] = {"skip", "catch_up", "stop"};
      j["realtime"] = {{"speed", rt_.speed},
                       {"overrun_policy", pol[static_cast<int>(rt_.overrun)]},
                       {"fifo_priority", rt_.fifo_priority},
                       {"cpu", rt_.cpu},
                       {"lock_memory", rt_.lock_memory},
                       {"warnings", warnings}};
    }
    nlohmann::json tasks = nlohmann::json::array();
    for (int i = 0; i < sched_->size(); ++i) {
      const auto& sp = sched_->spec(i);
      const auto& st = stats[static_cast<size_t>(i)];
      tasks.push_back({{"name", std::string(sched_->task(i).name())},
                       {"rate_hz", sched_->base_rate_hz() / sp.divisor},
                       {"divisor", sp.divisor},
                       {"budget_us", sp.budget_s * 1e6},
                       {"priority", sp.priority},
                       {"phase", sp.phase == TaskPhase::kCompute ? "compute" : "observe"},
                       {"runs", st.runs},
                       {"budget_overruns", st.budget_overruns},
                       {"exec", histogram_json(st.exec)}});
    }
    j["tasks"] = tasks;
    const auto& ls = loop.stats();
    j["loop"] = {{"ticks", ls.ticks},
                 {"overruns", ls.overruns},
                 {"missed_periods", ls.missed_periods},
                 {"catchup_ticks", ls.catchup_ticks},
                 {"max_lateness_us", static_cast<double>(ls.max_lateness_ns) / 1e3},
                 {"tick_exec", histogram_json(ls.tick_exec)},
                 {"wake_latency", histogram_json(ls.wake_latency)}};
    nlohmann::json models = nlohmann::json::array();
    for (const auto* m : models_) {
      models.push_back(
          {{"name", std::string(m->name())}, {"solver", m->solver_name()}, {"substeps", m->substeps()}});
    }
    j["models"] = models;
    nlohmann::json logs = nlohmann::json::array();
    for (size_t i = 0; i < logs_.size(); ++i) {
      logs.push_back({{"file", rep.logs[i]},
                      {"rows", logs_[i]->rows()},
                      {"dropped_rows", logs_[i]->dropped()},
                      {"complete", rep.logs[i] == logs_[i]->path()}});
    }
    j["logs"] = logs;
    nlohmann::json src = nlohmann::json::array();
    if (operator_ != nullptr) {
      size_t k = 0;
      for (const auto& s : operator_->sources()) {
        const auto& st = s.source->status();
        src.push_back({{"name", s.name},
                       {"kind", k < source_kinds_.size() ? source_kinds_[k] : std::string(s.source->name())},
                       {"connected", st.connected},
                       {"fault", st.fault},
                       {"frames", st.frames},
                       {"rejected", st.rejected},
                       {"timeouts", st.timeouts},
                       {"reconnects", st.reconnects},
                       {"last_fault", st.last_fault}});
        ++k;
      }
    }
    j["operator_sources"] = src;
    rep.summary_path = (fs::path(out_dir_) / "summary.json").string();
    try {
      write_atomically(rep.summary_path, j.dump(2) + "\n");
    } catch (const std::exception& e) {
      rep.status = "failed";
      rep.failure += std::string(rep.failure.empty() ? "" : "; ") + e.what();
      rep.exit_code = 1;
    }
  }
  return rep;
}

}  // namespace vmsim
