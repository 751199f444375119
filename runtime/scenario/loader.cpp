// The scenario loader: reads the scenario's own keys and dispatches every section to the kind
// the registry has for it. It constructs no block itself.
#include <cctype>
#include <filesystem>
#include <sstream>

#include "runtime/core/names.h"
#include "runtime/scenario/loader.h"
#include "runtime/scenario/simulation.h"

namespace vmsim {
namespace fs = std::filesystem;

const Schema& realtime_schema() {
  static const Schema s = [] {
    Schema k("options of the real-time mode (ignored in SIL)");
    k.key("speed")
        .number("x real time", Range::between(0.01, 100))
        .def(1.0)
        .doc("simulated seconds per wall second");
    k.key("overrun")
        .choice({"skip", "catch_up", "stop"})
        .def("skip")
        .doc(
            "a tick that ends after the next deadline: skip the missed periods, catch up, or stop the run as "
            "failed");
    k.key("max_catchup").integer(Range::between(1, 1000)).def(4).doc("[ticks] longest catch-up burst");
    k.key("fifo_priority")
        .integer(Range::between(0, 99))
        .def(0)
        .doc("SCHED_FIFO priority of the loop; 0 keeps SCHED_OTHER");
    k.key("cpu").integer(Range::between(-1, 1023)).def(-1).doc("CPU to pin the loop to; -1 leaves it free");
    k.key("lock_memory").boolean().def(false).doc("mlockall() before the loop");
    return k;
  }();
  return s;
}

const Schema& outputs_schema() {
  static_assert(kMaxLogs == 64, "the schema's text below names the limit");
  static const Schema s = [] {
    Schema k("where a run writes");
    k.key("folder").string().doc(
        "output folder, relative to the working directory (default out/<scenario>); logs and summary.json go "
        "there");
    k.key("summary").boolean().def(true).doc("write summary.json at the end");
    k.key("logs")
        .custom("a list of logs (`vmsim schema csv`, `vmsim schema mat`, `vmsim schema mcap`)")
        .doc("the logs, each an observer task; at most 64, each with its own file");
    return k;
  }();
  return s;
}

const Schema& scenario_schema() {
  static const Schema s = [] {
    Schema k("a scenario file");
    k.key("scenario")
        .string()
        .required()
        .doc("the run's name (letters, digits, _ and -); default output folder out/<name>");
    k.key("description").string().def("").doc("one line on what the scenario does");
    k.key("duration_s").number("s", Range::between(0, 1e7)).required().doc("simulated time");
    k.key("seed")
        .integer(Range::between(0, 9007199254740991.0))
        .def(0)
        .doc("seeds every random source (channel noise, the simulated human)");
    k.key("mode")
        .choice({"sil", "realtime"})
        .def("sil")
        .doc("sil: virtual time, as fast as possible; realtime: paced by the clock");
    k.key("base_rate_hz")
        .number("Hz", Range::between(1, 100000))
        .def(2000.0)
        .doc("the base rate; every task's rate divides it");
    k.key("rates").map(RateTable::rates_schema()).doc("the rate classes (`vmsim schema rates`)");
    k.key("realtime").map(realtime_schema()).doc("real-time options (`vmsim schema realtime`)");
    k.key("model")
        .custom("a model (`vmsim schema model`), or a list of them")
        .doc("the generated model(s); may be left out when tasks: brings the models (FMUs, Embedded Coder)");
    k.key("operator").custom("a map (`vmsim schema operator`)").doc("operator sources and channels");
    k.key("references").custom("a map (`vmsim schema references`)").doc("scripted references ref.<name>");
    k.key("controller")
        .custom("a map: controller name -> its keys (`vmsim schema drive`)")
        .doc("machine controllers");
    k.key("automation")
        .custom("a map with mode (`vmsim schema automation`)")
        .doc("what drives the vehicle beside the human; default none");
    k.key("tasks")
        .custom("a list of maps with kind (`vmsim schema task`)")
        .doc("tasks of other libraries by kind (dds, ert, road ...)");
    k.key("outputs").map(outputs_schema()).doc("output folder, logs, summary (`vmsim schema outputs`)");
    return k;
  }();
  return s;
}

namespace {

// A log without `kind`: by its file's extension (.mat: mat, .mcap: mcap), else csv.
std::string default_log_kind(const ConfigNode& log) {
  const auto file = log.get("file");
  if (!file || !file->is_scalar()) return "csv";
  const std::string ext = fs::path(file->as_string()).extension().string();
  if (ext == ".mat") return "mat";
  if (ext == ".mcap") return "mcap";
  return "csv";
}

}  // namespace

ScenarioLoader::ScenarioLoader(Simulation& sim, const Registry& registry) : sim_(sim), reg_(registry) {}

void ScenarioLoader::add(BuiltTask bt, const ConfigNode& node) {
  if (!bt.task) return;
  const std::string name(bt.task->name());
  if (sim_.sched_->find(name) >= 0) node.fail("a second task named '" + name + "'");
  sim_.sched_->add(std::move(bt.task), bt.spec);
  task_nodes_.emplace_back(name, node);
}

void ScenarioLoader::build_kind(const BlockKind& kind, const ConfigNode& section, int index) {
  const ConfigNode bound = section.bind(kind.schema);
  BuildContext ctx = ctx_;
  ctx.section = bound;
  ctx.rate_class = kind.rate_class;
  ctx.index = index;
  add(Registry::factory<TaskFactory>(kind)(bound, ctx), bound);
}

void ScenarioLoader::settings(const ConfigNode& root) {
  ScenarioSettings& s = sim_.settings_;
  s.name = root.string("scenario");
  for (char c : s.name) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'))
      root.at("scenario").fail("a scenario name uses letters, digits, '_' and '-'");
  }
  s.description = root.string("description");
  s.duration_s = root.number("duration_s");
  s.seed = static_cast<std::uint64_t>(root.integer("seed"));
  s.mode = root.choice("mode") == "sil" ? RunMode::kSil : RunMode::kRealtime;
  s.base_rate_hz = root.number("base_rate_hz");
  const ConfigNode rt = root.get("realtime") ? root.at("realtime")
                                             : ConfigNode::parse_string("{}", s.file).bind(realtime_schema());
  RealtimeOptions& o = s.realtime;
  o.speed = rt.number("speed");
  const std::string p = rt.choice("overrun");
  o.overrun = p == "skip"   ? OverrunPolicy::kSkip
              : p == "stop" ? OverrunPolicy::kStop
                            : OverrunPolicy::kCatchUp;
  o.max_catchup = static_cast<int>(rt.integer("max_catchup"));
  o.fifo_priority = static_cast<int>(rt.integer("fifo_priority"));
  o.cpu = static_cast<int>(rt.integer("cpu"));
  o.lock_memory = rt.boolean("lock_memory");

  s.out_dir = "out/" + s.name;
  if (auto out = root.get("outputs")) {
    s.out_dir = out->string("folder", s.out_dir);
    s.write_summary = out->boolean("summary");
  }
  ctx_.registry = &reg_;
  ctx_.seed = s.seed;
  ctx_.scenario = s.name;
  ctx_.scenario_dir = fs::path(s.file).parent_path().string();
  ctx_.out_dir = s.out_dir;
  ctx_.base_rate_hz = s.base_rate_hz;
  ctx_.duration_s = s.duration_s;
  ctx_.mode = s.mode;
  rates_ = std::make_unique<RateTable>(s.base_rate_hz);
  if (auto r = root.get("rates")) rates_->configure(*r);
  ctx_.rates = rates_.get();
  sim_.sched_ = std::make_unique<Scheduler>(s.base_rate_hz);
}

void ScenarioLoader::blocks(const ConfigNode& root) {
  // The computing tasks first, then the observers, each in the order of the file (the scheduler
  // sorts by rate; ties keep this order, and so does the bus's order of signals).
  if (!root.has("model") && !root.has("tasks"))
    root.fail(
        "missing key 'model' (a model (`vmsim schema model`), or a list of them), and no tasks: nothing to "
        "simulate");
  if (auto m = root.get("model")) {
    const BlockKind& model = reg_.require(*m, category::kBlock, "model");
    if (m->is_sequence()) {
      for (const auto& one : m->items()) build_kind(model, one);
    } else {
      build_kind(model, *m);
    }
  }
  const auto op = root.get("operator");
  build_kind(reg_.require(root, category::kBlock, "operator"),
             op ? *op : ConfigNode::parse_string("{}", sim_.settings_.file));
  if (auto r = root.get("references")) build_kind(reg_.require(*r, category::kBlock, "references"), *r);
  if (auto c = root.get("controller")) {
    for (const auto& [name, node] : c->entries())
      build_kind(reg_.require(node, category::kController, name), node);
  }
  if (auto a = root.get("automation")) {
    if (!a->is_map()) a->fail("expected a map with mode (`vmsim schema automation`)");
    const ConfigNode mode = a->at("mode");
    sim_.settings_.automation_mode = mode.as_string();
    build_kind(reg_.require(mode, category::kAutomation, mode.as_string()), *a);
  }
  if (auto t = root.get("tasks")) {
    for (const auto& node : t->items()) {
      if (!node.is_map()) node.fail("expected a map with kind (`vmsim schema task`)");
      const ConfigNode kind = node.at("kind");
      build_kind(reg_.require(kind, category::kTask, kind.as_string()), node);
    }
  }
  if (auto out = root.get("outputs")) {
    if (auto logs = out->get("logs")) {
      int index = 0;
      std::vector<std::pair<std::string, std::string>> files;  // file, the key path that names it
      for (const auto& node : logs->items()) {
        if (!node.is_map()) node.fail("expected a map (`vmsim schema csv`)");
        if (index == kMaxLogs) {
          node.fail("more than " + std::to_string(kMaxLogs) +
                    " logs; a run writes at most that many (log more signals per file)");
        }
        if (auto file = node.get("file"); file && file->is_scalar()) {
          const std::string f = file->as_string();
          for (const auto& [other, path] : files) {
            if (other == f)
              file->fail("'" + f + "' is already the file of " + path + "; every log needs its own");
          }
          files.emplace_back(f, file->path());
        }
        const auto kind = node.get("kind");
        const std::string name = kind ? kind->as_string() : default_log_kind(node);
        if (!kind && reg_.find(category::kLog, name) == nullptr) {
          node.at("file").fail(
              "a file named *" + fs::path(node.at("file").as_string()).extension().string() +
              " is a log of kind '" + name +
              "', which this build does not have; give another name, or a kind (`vmsim schema "
              "log`)");
        }
        build_kind(reg_.require(kind ? *kind : node, category::kLog, name), node, index++);
      }
    }
  }
}

void ScenarioLoader::connect(const ConfigNode& root) {
  try {
    sim_.sched_->connect();
  } catch (const TaskError& e) {
    // Name the scenario section of the task that could not connect.
    for (const auto& [tname, node] : task_nodes_) {
      if (tname == e.task()) node.fail(e.what());
    }
    root.fail(e.what());
  }
}

void ScenarioLoader::external(const ConfigNode& root, std::span<const ExternalTask> tasks) {
  for (const auto& t : tasks) {
    BuildContext ctx = ctx_;
    ctx.rate_class = t.rate_class;
    // Errors other than ConfigError get the scenario file from Simulation::load.
    TaskSpec spec = ctx.rate();
    add({t.build(ctx), spec}, root);
  }
}

void ScenarioLoader::load(const ConfigNode& document, std::span<const ExternalTask> tasks) {
  if (!document.is_map()) document.fail("a scenario is a map of keys (scenario, duration_s, model, ...)");
  sim_.settings_.file = document.file();
  const ConfigNode root = document.bind(scenario_schema());
  settings(root);
  blocks(root);
  external(root, tasks);
  connect(root);
}

}  // namespace vmsim
