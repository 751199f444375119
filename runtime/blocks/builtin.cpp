// The built-in blocks of a scenario, each registered with its schema: the generated models, the
// operator input and its replay source, the references, the drive controller, the CSV and MAT logs
// and the automation mode `none`.
#include "runtime/blocks/builtin.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "hal/replay/replay_source.h"
#include "runtime/blocks/drive_controller.h"
#include "runtime/blocks/log_file.h"
#include "runtime/blocks/operator_task.h"
#include "runtime/core/channel_function.h"
#include "runtime/core/names.h"
#include "runtime/log/log_task.h"
#include "runtime/log/mat_log.h"
#include "runtime/model/equilibrium.h"
#include "runtime/model/model_instance.h"
#include "runtime/model/model_task.h"

namespace vmsim {

const char* const kSolverForms =
    "baked, a method (euler, heun, rk3, rk4, dopri5, rosenbrock, ode1..ode5), or {method, substeps}";

Schema solver_schema() {
  Schema s("the map form of solver");
  s.key("method").string().required().doc("baked, euler, heun, rk3, rk4, dopri5, rosenbrock, ode1..ode5");
  s.key("substeps")
      .integer(Range::between(1, 1000))
      .def(1)
      .doc("inner steps per task period (not with baked)");
  return s;
}

SolverChoice parse_solver(const ConfigNode& s) {
  SolverChoice solver;
  auto method_of = [](const ConfigNode& n, SolverChoice& c) {
    const std::string v = n.as_string();
    if (v == "baked") {
      c.baked = true;
      return;
    }
    const auto mm = parse_method(v);
    if (!mm) n.fail("unknown solver '" + v + "' (" + kSolverForms + ")");
    c.method = *mm;
  };
  if (s.is_scalar()) {
    method_of(s, solver);
    return solver;
  }
  if (!s.is_map()) s.fail(std::string("expected ") + kSolverForms);
  method_of(s.at("method"), solver);
  solver.substeps = static_cast<int>(s.integer("substeps"));
  if (solver.baked && s.has("substeps")) s.at("substeps").fail("substeps do not apply to the baked solver");
  return solver;
}

namespace {

// --- model ------------------------------------------------------------------------------------

Schema model_schema() {
  Schema s("a generated model (`vmsim models` lists them) as a task");
  s.key("name").string().required().doc("the model: vehicle, plant, arm_controller ...");
  s.key("solver")
      .custom(kSolverForms, solver_schema())
      .def("rk4")
      .doc(
          "continuous models: the runtime's fixed-step method, or the one baked into the model's step(); "
          "substeps 1..1000 per period");
  s.key("params")
      .entries("parameter name -> number, inside the parameter's range (`vmsim models NAME`)")
      .doc("parameters instead of their defaults; derived values are recomputed");
  s.key("initial_state")
      .entries("state name -> number")
      .doc("states after their initialisation from the parameters; the equilibrium keeps them as given");
  s.key("initial")
      .choice({"equilibrium", "as_given"})
      .def("equilibrium")
      .doc(
          "models with a chassis (vehicle, plant): equilibrium starts them at rest, solving chassis height, "
          "roll and pitch, axles and chamber pressures for the given joint angles with the valves closed; "
          "as_given starts from the parameters' initial values and initial_state. Other models: as_given");
  s.key("inputs")
      .entries(kInputSourceForms)
      .doc(
          "where each input comes from; unlisted inputs read cmd.<input>, else a signal of their own name, "
          "else hold");
  add_rate_key(s, "",
               "default: plant for continuous models, controller for discrete ones (which must equal their "
               "sample time)");
  return s;
}

SolverChoice read_solver(const ConfigNode& m, const gen::ModelInfo& info) {
  const auto s = m.get("solver");
  if (!s) return SolverChoice{};
  if (info.kind == gen::ModelKind::kDiscrete) {
    s->fail("model '" + std::string(info.name) + "' is discrete (updated every " +
            std::to_string(info.baked_step_s) + " s); it has no solver to choose");
  }
  return parse_solver(*s);
}

const gen::ModelInfo& require_model(const ConfigNode& name_node) {
  const std::string name = name_node.as_string();
  if (const gen::ModelInfo* info = find_model(name)) return *info;
  std::string known;
  std::vector<std::string_view> names;
  for (const auto* i : builtin_models()) {
    known += (known.empty() ? "" : ", ") + std::string(i->name);
    names.emplace_back(i->name);
  }
  name_node.fail("no model '" + name + "' in this build" + did_you_mean(name, names) + " (models: " + known +
                 "; `vmsim models` lists them)");
}

// Index of a model's signal by name, failing at `where` with the model's own error (close names).
template <typename Lookup, typename Require>
int index_of(const ConfigNode& where, const std::string& key, Lookup lookup, Require require) {
  const int i = lookup(key);
  if (i >= 0) return i;
  try {
    require(key);
  } catch (const std::exception& e) {
    where.fail(e.what());
  }
  where.fail("no such signal '" + key + "'");
}

void read_params(const ConfigNode& m, ModelInstance& mi) {
  const auto p = m.get("params");
  if (!p) return;
  const auto& info = mi.info();
  for (const auto& [k, v] : p->entries()) {
    const int i = index_of(
        v, k, [&](const std::string& n) { return mi.param_index(n); },
        [&](const std::string& n) { return mi.require_param(n); });
    const double x = v.as_number(-1e300, 1e300, info.params[i].unit);
    if (const std::string e = mi.param_range_error(i, x); !e.empty()) v.fail(e);
    mi.params()[static_cast<size_t>(i)] = x;
  }
}

// The states the scenario gives (their indices).
std::vector<int> read_initial_state(const ConfigNode& m, ModelInstance& mi) {
  std::vector<int> given;
  const auto x0 = m.get("initial_state");
  if (!x0) return given;
  const auto& info = mi.info();
  for (const auto& [k, v] : x0->entries()) {
    const int i = index_of(
        v, k, [&](const std::string& n) { return mi.state_index(n); },
        [&](const std::string& n) { return mi.require_state(n); });
    mi.states()[static_cast<size_t>(i)] = v.as_number(-1e300, 1e300, info.states[i].unit);
    given.push_back(i);
  }
  mi.compute_outputs();
  return given;
}

// `initial: equilibrium` (the default for models with a chassis): the static equilibrium at load,
// with the inputs as held or defaulted (valves closed).
void put_at_rest(const ConfigNode& m, const BuildContext& ctx, ModelTask& task,
                 const std::vector<int>& given) {
  ModelInstance& mi = task.model();
  const auto node = m.get("initial");
  const bool supported = equilibrium_supported(mi.info());
  if (m.choice("initial") != "equilibrium" || (!supported && !node)) return;
  if (!supported) {
    node->fail("model '" + std::string(mi.name()) +
               "' has no chassis to put at rest (initial: equilibrium is for the vehicle and the plant); use "
               "initial: as_given");
  }
  const EquilibriumResult r = solve_equilibrium(mi, given);
  if (!r.converged) {
    (node ? *node : m.at("name"))
        .fail("scenario '" + ctx.scenario + "', model '" + std::string(mi.name()) + "': " + r.text +
              ". Check the initial pose (initial_*_rad) and the loads, or start from the given state with "
              "initial: as_given");
  }
  task.set_initial(r);
}

void read_inputs(const ConfigNode& m, ModelTask& task) {
  const auto in = m.get("inputs");
  if (!in) return;
  ModelInstance& mi = task.model();
  const auto& info = mi.info();
  for (const auto& [k, v] : in->entries()) {
    const int i = index_of(
        v, k, [&](const std::string& n) { return mi.input_index(n); },
        [&](const std::string& n) { return mi.require_input(n); });
    const InputSource src = parse_input_source(v, info.inputs[i].unit);
    if (src.held) {
      task.hold_input(k, src.value);
    } else {
      task.connect_input(k, src.signal, src.gain, src.offset);
    }
  }
}

BuiltTask make_model(const ConfigNode& m, const BuildContext& ctx) {
  const ConfigNode name_node = m.at("name");
  const gen::ModelInfo& info = require_model(name_node);
  const SolverChoice solver = read_solver(m, info);
  const bool discrete = info.kind == gen::ModelKind::kDiscrete;
  const TaskSpec spec = ctx.rate(discrete ? "controller" : "plant");
  std::unique_ptr<ModelTask> task;
  try {
    task = std::make_unique<ModelTask>(info, solver, spec.divisor / ctx.base_rate_hz);
  } catch (const std::invalid_argument& e) {
    (m.get("rate") ? *m.get("rate") : m.get("solver") ? *m.get("solver") : name_node).fail(e.what());
  }
  ModelInstance& mi = task->model();
  read_params(m, mi);
  mi.reset();
  const std::vector<int> given = read_initial_state(m, mi);
  read_inputs(m, *task);
  put_at_rest(m, ctx, *task, given);
  return {std::move(task), spec};
}

// --- operator ---------------------------------------------------------------------------------

Schema channel_schema() {
  Schema s;
  s.include(channel_function_schema());
  s.key("source").string().doc("take the channel from this operator source (instead of a function)");
  s.key("channel").string().doc("the source's channel to take (default: the same name)");
  return s;
}

Schema channels_schema() {
  Schema s("the operator channels (hal/operator.h), each from a function or a source");
  for (const auto& c : hal::kOperatorChannels) {
    if (c.kind == hal::ChannelKind::kValid) {
      s.key(c.name).custom("(computed)").doc(std::string(c.description));
      continue;
    }
    s.key(c.name)
        .custom(
            "a number in " + Range::between(c.lo, c.hi).text(c.unit) + ", a function or {source, channel}",
            channel_schema())
        .doc(c.description);
  }
  return s;
}

Schema operator_schema() {
  Schema s(
      "operator input: the sources (devices, the simulated human, replay, DDS) and where each channel comes "
      "from");
  s.key("sources")
      .entries("source name -> {kind, ...} (`vmsim schema source`)")
      .doc("the operator sources, by name; each is polled at the operator rate");
  s.key("channels")
      .map(channels_schema())
      .doc("where each channel comes from: " + std::string(kChannelFunctionForms) +
           ", or {source: NAME, channel: C}; unlisted channels are neutral (0)");
  add_rate_key(s, "operator", "how often the sources are polled");
  return s;
}

std::vector<OperatorTask::NamedSource> read_sources(const ConfigNode& op, const BuildContext& ctx) {
  std::vector<OperatorTask::NamedSource> sources;
  const auto src = op.get("sources");
  if (!src) return sources;
  for (const auto& [name, node] : src->entries()) {
    if (!node.is_map()) node.fail("expected a map with kind (`vmsim schema source`)");
    const ConfigNode kind_node = node.at("kind");
    const std::string kind = kind_node.as_string();
    const BlockKind& k = ctx.registry->require(kind_node, category::kSource, kind);
    const ConfigNode bound = node.bind(k.schema);
    sources.push_back({name, kind, Registry::factory<SourceFactory>(k)(bound, ctx)});
  }
  return sources;
}

ChannelAssignment read_channel(const std::string& cname, const ConfigNode& node,
                               const std::vector<OperatorTask::NamedSource>& sources, std::uint64_t seed) {
  const int i = hal::operator_channel_index(cname);  // the schema admits only channel names
  std::vector<std::string_view> names;
  for (const auto& c : hal::kOperatorChannels) names.emplace_back(c.name);
  if (i == hal::kValidChannel) node.fail("'valid' is computed from the sources, not assigned");
  const auto& info = hal::kOperatorChannels[static_cast<size_t>(i)];
  ChannelAssignment a;
  if (node.is_map() && node.has("source")) {
    const ConfigNode sn = node.at("source");
    for (size_t k = 0; k < sources.size(); ++k) {
      if (sources[k].name == sn.as_string()) a.source = static_cast<int>(k);
    }
    if (a.source < 0) sn.fail("no operator source named '" + sn.as_string() + "' under operator.sources");
    a.source_channel = i;
    if (auto c = node.get("channel")) {
      a.source_channel = hal::operator_channel_index(c->as_string());
      if (a.source_channel < 0)
        c->fail("unknown operator channel '" + c->as_string() + "'" + did_you_mean(c->as_string(), names));
    }
    if (node.has("constant") || node.has("script")) node.fail("give a source or a function, not both");
    return a;
  }
  a.function =
      parse_channel(node, Range::between(info.lo, info.hi), info.unit, seed ^ name_hash("operator." + cname));
  return a;
}

BuiltTask make_operator(const ConfigNode& op, const BuildContext& ctx) {
  std::vector<OperatorTask::NamedSource> sources = read_sources(op, ctx);
  OperatorTask::Channels channels;
  if (auto ch = op.get("channels")) {
    for (const auto& [cname, node] : ch->entries())
      channels[static_cast<size_t>(std::max(0, hal::operator_channel_index(cname)))] =
          read_channel(cname, node, sources, ctx.seed);
  }
  return {std::make_unique<OperatorTask>(std::move(sources), std::move(channels)), ctx.rate()};
}

Schema replay_schema() {
  Schema s("replays a recorded operator-input CSV log (a run's operator.* columns, or an operator log)");
  s.key("file").string().required().doc("the log, relative to the scenario's folder");
  s.key("offset_s").number("s", Range::between(-1e9, 1e9)).def(0.0).doc("log time at t = 0");
  return s;
}

std::unique_ptr<hal::OperatorSource> make_replay(const ConfigNode& c, const BuildContext& ctx) {
  const ConfigNode file = c.at("file");
  hal::replay::ReplayConfig rc;
  rc.path = ctx.path(file.as_string());
  rc.start_at_s = c.number("offset_s");
  rc.interpolate = false;  // a replayed run sees exactly the recorded values
  rc.hold_at_end = true;
  rc.column_prefix = "operator.";
  try {
    return std::make_unique<hal::replay::ReplaySource>(rc);
  } catch (const std::runtime_error& e) {
    file.fail(e.what());
  }
}

// --- references -------------------------------------------------------------------------------

const Schema& reference_value_schema() {
  static const Schema v = [] {
    Schema k;
    k.include(channel_function_schema());
    k.key("unit").string().def("").doc("the reference's unit (for logs and plots)");
    return k;
  }();
  return v;
}

Schema references_schema() {
  Schema s("scripted references: each NAME becomes the signal ref.NAME");
  add_rate_key(s, "reference", "how often the references are computed");
  s.other_keys("NAME", std::string(kChannelFunctionForms) + ", with unit",
               "a reference: a-z, 0-9 and _, with a unit suffix (speed_mps)", reference_value_schema());
  return s;
}

BuiltTask make_references(const ConfigNode& r, const BuildContext& ctx) {
  std::vector<ReferenceTask::Reference> refs;
  const auto entries = r.entries();
  refs.reserve(entries.size());
  for (const auto& [name, node] : entries) {
    if (name == "rate") continue;
    for (char c : name) {
      if (!(std::islower(static_cast<unsigned char>(c)) || std::isdigit(static_cast<unsigned char>(c)) ||
            c == '_'))
        node.fail("reference names use a-z, 0-9 and _ (with a unit suffix, e.g. speed_mps)");
    }
    const std::string unit = node.is_map() ? node.string("unit") : "";
    refs.push_back(
        {name, unit,
         parse_channel(node, Range::between(-1e12, 1e12), unit, ctx.seed ^ name_hash("ref." + name))});
  }
  return {std::make_unique<ReferenceTask>(std::move(refs)), ctx.rate()};
}

// --- drive controller -------------------------------------------------------------------------

Schema drive_schema() {
  const DriveController::Config d;
  Schema s(
      "the vehicle's drive controller: pedals or a speed reference to wheel torques; the steering wheel "
      "passes through");
  s.key("mode")
      .choice({"pedals", "speed", "automation"})
      .def("pedals")
      .doc(
          "pedals: torque from the throttle; speed: PI on ref.<reference>; automation: steering and speed "
          "from automation.*");
  s.key("reference").string().def(d.reference).doc("speed mode: the reference name (ref.<name>)");
  s.key("speed_signal").string().def(d.speed_signal).doc("the measured forward speed");
  s.key("kp_Nm_per_mps")
      .number("N m/(m/s)", Range::between(0, 1e7))
      .def(d.kp_Nm_per_mps)
      .doc("proportional gain, total over the driven wheels");
  s.key("ki_Nm_per_m").number("N m/m", Range::between(0, 1e7)).def(d.ki_Nm_per_m).doc("integral gain");
  s.key("integral_limit_m")
      .number("m", Range::between(0, 1e6))
      .def(d.integral_limit_m)
      .doc("anti-windup clamp of the integral");
  s.key("max_drive_torque_Nm")
      .number("N m", Range::between(0, 1e6))
      .def(d.max_drive_torque_Nm)
      .doc("total drive torque at full throttle or demand");
  s.key("min_drive_torque_Nm")
      .number("N m", Range::between(-1e6, 0))
      .def(d.min_drive_torque_Nm)
      .doc("total (engine braking)");
  s.key("max_brake_torque_Nm")
      .number("N m", Range::between(0, 1e6))
      .def(d.max_brake_torque_Nm)
      .doc("per wheel at full brake pedal");
  s.key("driven_axles")
      .choice({"rear", "front", "both"})
      .def("rear")
      .doc("which axles the drive torque goes to");
  return s;
}

BuiltTask make_drive(const ConfigNode& d, const BuildContext& ctx) {
  DriveController::Config cfg;
  const std::string mode = d.choice("mode");
  cfg.mode = mode == "speed"        ? DriveController::Mode::kSpeed
             : mode == "automation" ? DriveController::Mode::kAutomation
                                    : DriveController::Mode::kPedals;
  cfg.reference = d.string("reference");
  cfg.speed_signal = d.string("speed_signal");
  cfg.kp_Nm_per_mps = d.number("kp_Nm_per_mps");
  cfg.ki_Nm_per_m = d.number("ki_Nm_per_m");
  cfg.integral_limit_m = d.number("integral_limit_m");
  cfg.max_drive_torque_Nm = d.number("max_drive_torque_Nm");
  cfg.min_drive_torque_Nm = d.number("min_drive_torque_Nm");
  cfg.max_brake_torque_Nm = d.number("max_brake_torque_Nm");
  const std::string axles = d.choice("driven_axles");
  cfg.front_drive = axles != "rear";
  cfg.rear_drive = axles != "front";
  return {std::make_unique<DriveController>(cfg), ctx.rate()};
}

// --- logs -------------------------------------------------------------------------------------

Schema csv_schema() {
  Schema s(
      "a CSV log of bus signals: the header names each column with its unit; written to FILE.part, renamed "
      "at the end");
  add_log_keys(s);
  s.key("flush_interval_s")
      .number("s", Range::between(0, 3600))
      .def(0.5)
      .doc(
          "wall time between writes to the file at the most (0: after every row); a crash loses at most the "
          "rows of this interval (real time: and those waiting in the writer's ring)");
  return s;
}

BuiltTask make_csv_log(const ConfigNode& node, const BuildContext& ctx) {
  LogSection l = read_log_section(node, ctx);
  const auto writing = l.threaded ? LogTask::Writing::kThreaded : LogTask::Writing::kDirect;
  LogTask::Options o;
  o.flush_interval_s = node.number("flush_interval_s");
  return {std::make_unique<LogTask>(l.name, l.path.string(), std::move(l.patterns), writing, std::move(o)),
          l.spec};
}

Schema mat_schema() {
  Schema s(
      "a MATLAB log (MAT v5) of bus signals: a struct named after the file's stem with field time [s] "
      "and one column vector per signal (names made MATLAB identifiers), NAME_units (the unit of each "
      "field) and NAME_signals (a cell array {field, signal, unit}); kept in memory, written to FILE.part "
      "at the end and renamed");
  add_log_keys(s);
  return s;
}

BuiltTask make_mat_log(const ConfigNode& node, const BuildContext& ctx) {
  LogSection l = read_log_section(node, ctx);
  // The rows of the whole run, allocated at the start: the loop allocates nothing. (Ticks 0 up to
  // the duration, one row every `divisor` ticks, and a margin.)
  const double ticks = std::ceil(ctx.duration_s * ctx.base_rate_hz);
  const auto rows = static_cast<long>(ticks / std::max(1, l.spec.divisor)) + 2;
  LogTask::Options o;
  o.file = std::make_unique<MatLog>(rows, l.threaded);
  const auto writing = l.threaded ? LogTask::Writing::kThreaded : LogTask::Writing::kDirect;
  return {std::make_unique<LogTask>(l.name, l.path.string(), std::move(l.patterns), writing, std::move(o)),
          l.spec};
}

}  // namespace

void register_builtin_blocks(Registry& registry) {
  declare_scenario_categories(registry);
  add_task_kind(registry, category::kBlock, "model", "a generated model as a task", "plant", model_schema(),
                make_model);
  add_task_kind(registry, category::kBlock, "operator",
                "operator input: polls the sources, writes operator.*", "operator", operator_schema(),
                make_operator);
  add_task_kind(registry, category::kBlock, "references", "scripted references ref.<name>", "reference",
                references_schema(), make_references);
  add_task_kind(registry, category::kController, "drive", "the vehicle's drive controller", "controller",
                drive_schema(), make_drive);
  add_task_kind(registry, category::kAutomation, "none", "no automation: a human drives", "",
                Schema("no automation: the operator drives"),
                [](const ConfigNode&, const BuildContext&) { return BuiltTask{}; });
  add_task_kind(registry, category::kLog, "csv", "a CSV log of bus signals", "log", csv_schema(),
                make_csv_log);
  add_task_kind(registry, category::kLog, "mat", "a MATLAB (MAT v5) log of bus signals", "log", mat_schema(),
                make_mat_log);
  add_source_kind(registry, "replay", "replays a recorded operator-input CSV log", replay_schema(),
                  make_replay);
}

Registry& default_registry() {
  static Registry r = [] {
    Registry reg;
    register_builtin_blocks(reg);
    return reg;
  }();
  return r;
}

}  // namespace vmsim
