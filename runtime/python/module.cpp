// The Python module's native part, vmsim._vmsim: the Simulation with stepping (the GIL released),
// signals, checkpoints and Python tasks, the models' tables and the LQ game's gains. The package
// vmsim (runtime/python/vmsim/) wraps it; docs/python.md describes the API.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "runtime/blocks/builtin.h"
#include "runtime/cli/library_kinds.h"
#include "runtime/control/arm_game.h"
#include "runtime/core/config_node.h"
#include "runtime/log/log_task.h"
#include "runtime/model/model_instance.h"
#include "runtime/scenario/lockstep.h"
#include "runtime/scenario/simulation.h"
#include "runtime/shared/shared_tasks.h"

namespace py = pybind11;

namespace vmsim::python {
namespace {

// The registry with every kind of the libraries built in, as the vmsim command has it.
const Registry& registry() {
  static const bool once = [] {
    register_library_kinds(default_registry());
    return true;
  }();
  (void)once;
  return default_registry();
}

/// A Python function as a task: called at its rate with the values of the signals it reads,
/// returning the values of the signals it writes (a mapping by name, or a sequence in the order of
/// `writes`). SIL only: it takes the GIL in the loop.
class PythonTask final : public Task {
 public:
  struct Spec {
    std::string name;
    std::string rate_class;
    py::function fn;
    std::vector<std::string> reads;
    std::vector<std::pair<std::string, std::string>> writes;  // name, unit
  };
  explicit PythonTask(std::shared_ptr<Spec> spec) : spec_(std::move(spec)) {}
  ~PythonTask() override {
    py::gil_scoped_acquire gil;
    keys_.clear();
    write_keys_.clear();
    error_ = py::object();
  }

  std::string_view name() const noexcept override { return spec_->name; }
  void declare(SignalBus& bus) override {
    for (const auto& [n, unit] : spec_->writes) {
      out_.push_back(bus.add(n, unit, spec_->name));
      write_keys_.push_back(py::str(n));
    }
  }
  void connect(const SignalBus& bus) override {
    for (const auto& n : spec_->reads) {
      in_.push_back(bus.require(n, spec_->name));
      keys_.push_back(py::str(n));
    }
  }
  void step(TaskIo& io) noexcept override {
    if (failed_) return io.fail();
    py::gil_scoped_acquire gil;
    try {
      py::dict inputs;
      for (size_t i = 0; i < in_.size(); ++i) inputs[keys_[i]] = io.read(in_[i]);
      py::object r = spec_->fn(io.t_s(), inputs);
      if (py::isinstance<py::dict>(r)) {
        auto d = r.cast<py::dict>();
        for (size_t i = 0; i < out_.size(); ++i) {
          if (d.contains(write_keys_[i])) io.write(out_[i], d[write_keys_[i]].cast<double>());
        }
      } else if (!r.is_none()) {
        auto seq = r.cast<py::sequence>();
        if (seq.size() != out_.size())
          throw std::invalid_argument("returned " + std::to_string(seq.size()) + " values for " +
                                      std::to_string(out_.size()) + " writes");
        for (size_t i = 0; i < out_.size(); ++i) io.write(out_[i], seq[i].cast<double>());
      }
    } catch (py::error_already_set& e) {
      message_ = e.what();
      error_ = py::reinterpret_borrow<py::object>(e.value());
      failed_ = true;
      io.fail();
    } catch (const std::exception& e) {
      message_ = e.what();
      failed_ = true;
      io.fail();
    }
  }
  std::string failure() const override { return "the Python function raised: " + message_; }
  // Nothing of its own to save: the function's own state (a closure, an object) is the caller's.
  bool save(StateWriter& w) const override {
    (void)w;
    return true;
  }
  void restore(StateReader& r) override { (void)r; }

  bool failed() const noexcept { return failed_; }
  const std::string& message() const noexcept { return message_; }
  py::object error() const { return error_; }

 private:
  std::shared_ptr<Spec> spec_;
  std::vector<SignalId> in_, out_;
  std::vector<py::str> keys_, write_keys_;  // built once: no string conversion per call
  py::object error_;
  std::string message_;
  bool failed_ = false;
};

std::string value_text(const py::handle& v) {
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::float_>(v)) return py::repr(v).cast<std::string>();
  if (py::isinstance<py::int_>(v)) return py::str(v).cast<std::string>();
  return py::module_::import("json").attr("dumps")(v).cast<std::string>();  // YAML reads JSON
}

constexpr const char* kSilOnly =
    "Python tasks run in SIL only: a real-time run cannot wait for the Python interpreter; run the function "
    "in "
    "its own process against DDS (automation mode `external`, docs/dds.md)";

/// The Python Simulation: a scenario loaded with its --set overrides and the Python tasks added.
class PySimulation {
 public:
  PySimulation(std::string path, const py::dict& set, const py::list& tasks) : path_(std::move(path)) {
    for (auto [k, v] : set) overrides_.set.push_back(py::str(k).cast<std::string>() + "=" + value_text(v));
    for (auto t : tasks) {
      auto d = t.cast<py::dict>();
      auto get = [&](const char* key, py::object fallback) { return d.contains(key) ? d[key] : fallback; };
      add_spec(d["fn"].cast<py::function>(), get("rate", py::str("automation")).cast<std::string>(),
               get("reads", py::list()).cast<std::vector<std::string>>(), get("writes", py::list()),
               get("name", py::str("python")).cast<std::string>());
    }
    load();
  }

  void add_task(py::function fn, const std::string& rate, std::vector<std::string> reads,
                const py::object& writes, const std::string& name) {
    if (started_)
      throw std::runtime_error("add_task: add tasks before the first step (the rate table is fixed then)");
    add_spec(std::move(fn), rate, std::move(reads), writes, name);
    try {
      load();
    } catch (...) {
      tasks_.pop_back();
      throw;
    }
  }

  void check_running() const {
    if (report_) throw std::runtime_error("the run is finished (finish() or run() ended it)");
  }
  std::string step(std::uint64_t n) {
    check_running();
    started_ = true;
    RunOutcome out;
    {
      py::gil_scoped_release nogil;
      out = sim_->step(n);
    }
    raise_task_error();
    return outcome_name(out);
  }
  std::string run_until(double t_s) {
    check_running();
    started_ = true;
    RunOutcome out;
    {
      py::gil_scoped_release nogil;
      out = sim_->run_until(t_s);
    }
    raise_task_error();
    return outcome_name(out);
  }
  py::dict run() {
    if (report_) return *report_;
    started_ = true;
    {
      py::gil_scoped_release nogil;
      while (!sim_->done()) sim_->step(1u << 20);
    }
    raise_task_error();
    return finish();
  }
  py::dict finish() {
    if (report_) return *report_;
    RunReport r;
    {
      py::gil_scoped_release nogil;
      r = sim_->finish();
    }
    return take_report(r);
  }
  /// The simulation as a lane of run_lockstep(): loaded, never stepped (from then on it is).
  Simulation& lockstep_lane() {
    check_running();
    if (started_)
      throw std::runtime_error("run_lockstep: a simulation already stepped cannot join a lockstep run");
    return *sim_;
  }
  void mark_started() { started_ = true; }
  py::dict take_report(const RunReport& r) {
    py::dict d;
    d["status"] = r.status;
    d["failure"] = r.failure;
    d["summary_path"] = r.summary_path;
    d["logs"] = r.logs;
    d["warnings"] = r.warnings;
    report_ = d;
    return d;
  }

  double time_s() const { return sim_->time_s(); }
  std::uint64_t ticks() const { return sim_->ticks(); }
  bool done() const { return sim_->done(); }
  const ScenarioSettings& settings() const { return sim_->settings(); }

  py::dict signal_names() const {
    py::dict d;
    for (const auto& s : sim_->signals()) d[py::str(s.name)] = s.unit;
    return d;
  }
  py::list signals() const {
    py::list l;
    for (const auto& s : sim_->signals()) {
      py::dict d;
      d["name"] = s.name;
      d["unit"] = s.unit;
      d["writer"] = s.writer;
      l.append(d);
    }
    return l;
  }
  double get(const std::string& name) const { return sim_->get(name); }
  py::array_t<double> get_many(const std::vector<std::string>& names) const {
    py::array_t<double> out(static_cast<py::ssize_t>(names.size()));
    auto v = out.mutable_unchecked<1>();
    for (size_t i = 0; i < names.size(); ++i) v(static_cast<py::ssize_t>(i)) = sim_->get(names[i]);
    return out;
  }
  void set(const std::string& name, double value) { sim_->set(name, value); }

  py::bytes checkpoint() const {
    const auto blob = sim_->checkpoint();
    return py::bytes(reinterpret_cast<const char*>(blob.data()), blob.size());
  }
  void restore(const py::bytes& blob) {
    const std::string_view b(blob);
    started_ = true;
    sim_->restore(std::span(reinterpret_cast<const std::uint8_t*>(b.data()), b.size()));
  }

  /// The logs as (task name, the file as it stands), flushed first.
  py::list log_files() {
    py::list l;
    Scheduler& s = sim_->scheduler();
    for (int i : s.added_order()) {
      if (auto* log = dynamic_cast<LogTask*>(&s.task(i))) {
        log->flush();
        l.append(py::make_tuple(std::string(log->name()), log->current_path()));
      }
    }
    return l;
  }
  std::string describe() const { return sim_->describe(); }

  void add_spec(py::function fn, const std::string& rate, std::vector<std::string> reads,
                const py::object& writes, const std::string& name) {
    if (mode_ == RunMode::kRealtime) throw std::runtime_error(kSilOnly);
    auto spec = std::make_shared<PythonTask::Spec>();
    spec->name = name;
    spec->rate_class = rate;
    spec->fn = std::move(fn);
    spec->reads = std::move(reads);
    if (py::isinstance<py::dict>(writes)) {
      for (auto [k, v] : writes.cast<py::dict>())
        spec->writes.emplace_back(py::str(k).cast<std::string>(), py::str(v).cast<std::string>());
    } else {
      for (auto w : writes.cast<py::sequence>())
        spec->writes.emplace_back(py::str(w).cast<std::string>(), "");
    }
    for (const auto& t : tasks_)
      if (t->name == name)
        throw std::invalid_argument("add_task: a second task named '" + name + "' (name=...)");
    tasks_.push_back(spec);
  }
  /// [Hz] a task's rate (the rate table's row of that task name).
  double rate_hz(const std::string& task) const {
    const Scheduler& s = sim_->scheduler();
    const int i = s.find(task);
    if (i < 0) throw py::key_error("no task '" + task + "'");
    return s.base_rate_hz() / s.spec(i).divisor;
  }

 private:
  void load() {
    std::vector<ExternalTask> ext;
    for (const auto& spec : tasks_) {
      ext.push_back({spec->rate_class, [spec](const BuildContext& ctx) -> std::unique_ptr<Task> {
                       if (ctx.mode == RunMode::kRealtime) throw std::runtime_error(kSilOnly);
                       return std::make_unique<PythonTask>(spec);
                     }});
    }
    sim_ = Simulation::load(path_, registry(), overrides_, ext);
    mode_ = sim_->mode();
  }
  void raise_task_error() {
    Scheduler& s = sim_->scheduler();
    for (int i = 0; i < s.size(); ++i) {
      auto* t = dynamic_cast<PythonTask*>(&s.task(i));
      if (t == nullptr || !t->failed()) continue;
      py::object e = t->error();
      if (e && !e.is_none()) {
        PyErr_SetObject(reinterpret_cast<PyObject*>(Py_TYPE(e.ptr())), e.ptr());
        throw py::error_already_set();
      }
      throw std::runtime_error("task '" + std::string(t->name()) + "': " + t->message());
    }
  }
  // "running" while the scenario goes on, else how it ended ("completed", "stopped", "failed").
  std::string outcome_name(const RunOutcome& o) const {
    if (!sim_->done()) return "running";
    return stop_reason_name(o.reason);
  }

  std::string path_;
  ScenarioOverrides overrides_;
  std::vector<std::shared_ptr<PythonTask::Spec>> tasks_;
  std::unique_ptr<Simulation> sim_;
  RunMode mode_ = RunMode::kSil;
  std::optional<py::dict> report_;  // once finished
  bool started_ = false;
};

py::list signal_table(const gen::SignalInfo* s, int n) {
  py::list l;
  for (int i = 0; i < n; ++i) {
    py::dict d;
    d["name"] = s[i].name;
    d["unit"] = s[i].unit;
    d["description"] = s[i].description;
    l.append(d);
  }
  return l;
}

py::dict model_info(const std::string& name) {
  const gen::ModelInfo* m = find_model(name);
  if (m == nullptr) {
    std::string known;
    for (const gen::ModelInfo* i : builtin_models())
      known += std::string(known.empty() ? "" : ", ") + i->name;
    throw py::key_error("no model '" + name + "' (models: " + known + ")");
  }
  py::dict d;
  d["name"] = m->name;
  d["description"] = m->description;
  d["sources"] = m->sources;
  d["kind"] = m->kind == gen::ModelKind::kContinuous ? "continuous" : "discrete";
  d["baked_solver"] = m->baked_solver;
  d["baked_step_s"] = m->baked_step_s;
  d["states"] = signal_table(m->states, m->num_states);
  d["inputs"] = signal_table(m->inputs, m->num_inputs);
  d["outputs"] = signal_table(m->outputs, m->num_outputs);
  py::list params;
  for (int i = 0; i < m->num_params; ++i) {
    const gen::ParamInfo& p = m->params[i];
    py::dict e;
    e["name"] = p.name;
    e["unit"] = p.unit;
    e["description"] = p.description;
    e["source"] = p.source;
    e["default"] = p.default_value;
    e["min"] = p.min_value;
    e["max"] = p.max_value;
    e["min_exclusive"] = p.min_exclusive;
    e["max_exclusive"] = p.max_exclusive;
    e["range"] = format_range(p);
    params.append(e);
  }
  d["params"] = params;
  return d;
}

double field(const py::dict& d, const char* key, double fallback) {
  return d.contains(key) ? d[key].cast<double>() : fallback;
}

}  // namespace
}  // namespace vmsim::python

PYBIND11_MODULE(_vmsim, m) {
  using namespace vmsim;
  using namespace vmsim::python;
  m.doc() = "vmsim's native part; use the package vmsim (docs/python.md)";

  static py::exception<ConfigError> scenario_error(m, "ScenarioError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ConfigError& e) {
      py::object err = py::reinterpret_borrow<py::object>(scenario_error.ptr())(e.what());
      err.attr("file") = e.file();
      err.attr("line") = e.has_position() ? py::object(py::int_(e.line())) : py::none();
      err.attr("column") = e.has_position() ? py::object(py::int_(e.column())) : py::none();
      err.attr("key") = e.key() ? py::object(py::str(*e.key())) : py::none();
      err.attr("origin") = e.origin();
      err.attr("message") = e.message();
      PyErr_SetObject(scenario_error.ptr(), err.ptr());
    } catch (const CheckpointError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });

  py::class_<PySimulation>(m, "Simulation")
      .def(py::init<std::string, py::dict, py::list>(), py::arg("path"), py::arg("set") = py::dict(),
           py::arg("tasks") = py::list())
      .def("add_task", &PySimulation::add_task, py::arg("fn"), py::arg("rate") = "automation",
           py::arg("reads") = std::vector<std::string>{}, py::arg("writes") = py::list(),
           py::arg("name") = "python")
      .def("step", &PySimulation::step, py::arg("n") = 1)
      .def("run_until", &PySimulation::run_until, py::arg("t_s"))
      .def("run", &PySimulation::run)
      .def("finish", &PySimulation::finish)
      .def_property_readonly("time_s", &PySimulation::time_s)
      .def_property_readonly("ticks", &PySimulation::ticks)
      .def_property_readonly("done", &PySimulation::done)
      .def_property_readonly("name", [](const PySimulation& s) { return s.settings().name; })
      .def_property_readonly("duration_s", [](const PySimulation& s) { return s.settings().duration_s; })
      .def_property_readonly("seed", [](const PySimulation& s) { return s.settings().seed; })
      .def_property_readonly("base_rate_hz", [](const PySimulation& s) { return s.settings().base_rate_hz; })
      .def_property_readonly("out_dir", [](const PySimulation& s) { return s.settings().out_dir; })
      .def_property_readonly(
          "mode",
          [](const PySimulation& s) { return s.settings().mode == RunMode::kRealtime ? "realtime" : "sil"; })
      .def("signal_names", &PySimulation::signal_names)
      .def("signals", &PySimulation::signals)
      .def("get", &PySimulation::get, py::arg("name"))
      .def("__getitem__", &PySimulation::get)
      .def("get_many", &PySimulation::get_many, py::arg("names"))
      .def("set", &PySimulation::set, py::arg("name"), py::arg("value"))
      .def("__setitem__", &PySimulation::set)
      .def("checkpoint", &PySimulation::checkpoint)
      .def("restore", &PySimulation::restore, py::arg("blob"))
      .def("_log_files", &PySimulation::log_files)
      .def("describe", &PySimulation::describe)
      .def("rate_hz", &PySimulation::rate_hz, py::arg("task"));

  m.def(
      "run_lockstep",
      [](const std::vector<PySimulation*>& sims) {
        std::vector<Simulation*> lanes;
        for (PySimulation* s : sims) {
          if (s == nullptr) throw std::invalid_argument("run_lockstep: a lane is None");
          Simulation* l = &s->lockstep_lane();
          if (std::find(lanes.begin(), lanes.end(), l) != lanes.end())
            throw std::invalid_argument("run_lockstep: a simulation given twice");
          lanes.push_back(l);
        }
        LockstepRun run(lanes);
        for (PySimulation* s : sims) s->mark_started();
        std::vector<LockstepRun::Lane> got;
        {
          py::gil_scoped_release nogil;
          RunControl quiet;
          quiet.report = nullptr;  // as sim.run(): the report is returned, not printed
          got = run.run(quiet);
        }
        py::list out;
        for (size_t k = 0; k < got.size(); ++k) {
          RunReport r = got[k].report;
          if (!got[k].error.empty()) {
            r.status = "failed";
            r.failure = got[k].error;
          }
          out.append(sims[k]->take_report(r));
        }
        return out;
      },
      py::arg("simulations"));
  m.def("models", [] {
    std::vector<std::string> names;
    for (const gen::ModelInfo* i : builtin_models()) names.emplace_back(i->name);
    return names;
  });
  m.def("model_info", &model_info, py::arg("name"));
  m.def("build_id", &build_id);
  m.def(
      "arm_game_gains",
      [](const py::dict& game, bool cooperative) {
        control::ArmGameModel model;
        model.speed_mps = field(game, "speed_mps", model.speed_mps);
        model.wheelbase_m = field(game, "wheelbase_m", model.wheelbase_m);
        model.ee_ahead_m = field(game, "ee_ahead_m", model.ee_ahead_m);
        control::HumanWeights h;
        if (game.contains("human")) {
          auto d = game["human"].cast<py::dict>();
          h = {field(d, "q_ee", h.q_ee), field(d, "r_hh", h.r_hh), field(d, "r_ha", h.r_ha)};
        }
        control::AutomationWeights w;
        const char* key = cooperative ? "cooperative" : "non_cooperative";
        if (game.contains(key)) {
          auto d = game[key].cast<py::dict>();
          w = {field(d, "q_v", w.q_v),   field(d, "q_psi", w.q_psi), field(d, "q_delta", w.q_delta),
               field(d, "q_ee", w.q_ee), field(d, "r_aa", w.r_aa),   field(d, "r_ah", w.r_ah)};
        }
        const auto g = shared::AutomationTask::design(model, h, w, cooperative);
        return std::vector<double>{g.K_automation(0), g.K_automation(1), g.K_automation(2),
                                   g.K_automation(3)};
      },
      py::arg("game"), py::arg("cooperative") = false);
}
