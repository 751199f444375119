#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>

#include "hal/operator.h"
#include "runtime/core/config_node.h"
#include "runtime/core/registry.h"
#include "runtime/core/schema.h"
#include "runtime/sched/scheduler.h"

/// What the blocks of a scenario are built from: the categories of the registry, the context a
/// factory gets, and the rate classes. Blocks (built in or from other libraries) register here;
/// the scenario loader only dispatches.
namespace vmsim {

/// How a run is paced.
enum class RunMode {
  kSil,      ///< virtual time, as fast as possible, deterministic
  kRealtime  ///< absolute deadlines on the monotonic clock, scaled by RealtimeOptions::speed
};

/// The named rate classes: defaults a task takes unless its section gives `rate:`. A class is
/// only a name for a rate (and a budget and priority); the scenario's `rates:` retunes them.
class RateTable {
 public:
  struct Class {
    std::string name;
    double hz;
    TaskSpec spec;  ///< divisor for the base rate, budget, priority
    std::string description;
  };

  /// The built-in classes for a base rate (plant, controller, operator, reference, automation,
  /// publish, log), with [A] budgets sized for a 500 us base period.
  explicit RateTable(double base_rate_hz);
  double base_rate_hz() const noexcept { return base_hz_; }
  /// Reads the scenario's `rates:` section (class -> Hz, or {hz, budget_us, priority}).
  void configure(const ConfigNode& rates);
  /// The class, or nullptr.
  const Class* find(std::string_view name) const noexcept;
  /// The class; fails at `where` listing the classes when unknown.
  const Class& require(const ConfigNode& where, std::string_view name) const;
  /// A task's rate from its `rate:` key: a class name, a number of Hz, or a map {class | hz |
  /// period_s, budget_us, priority}; `default_class` when the key is absent.
  TaskSpec resolve(const std::optional<ConfigNode>& rate, std::string_view default_class) const;
  const std::vector<Class>& classes() const noexcept { return classes_; }

  /// The schema of `rates:` and of a task's `rate:` (for docs and `vmsim schema`).
  static const Schema& rates_schema();
  static const Schema& rate_schema();

 private:
  TaskSpec read_rate(const ConfigNode& node, TaskSpec spec) const;
  double base_hz_;
  std::vector<Class> classes_;
};

class Registry;

/// What a factory gets besides its own (schema-bound) configuration section.
struct BuildContext {
  const Registry* registry = nullptr;  ///< for blocks that build blocks (sources inside a rig ...)
  std::uint64_t seed = 0;              ///< the run's seed (scenario `seed`, or `vmsim run --seed`)
  std::string scenario;                ///< the scenario's name (`scenario`), for messages
  std::string scenario_dir;            ///< folder of the scenario file, for relative paths
  std::string out_dir;                 ///< the run's output folder (logs)
  double base_rate_hz = 2000.0;        ///< [Hz]
  double duration_s = 0.0;             ///< [s] the run's simulated time (with overrides)
  RunMode mode = RunMode::kSil;
  const RateTable* rates = nullptr;
  /// The section being built (its `rate:` key), and the rate class of its kind.
  std::optional<ConfigNode> section;
  std::string rate_class;
  int index = 0;  ///< position of the section in its list (outputs.logs[i], model[i])

  /// This task's rate: the section's `rate:` key, else the kind's rate class.
  TaskSpec rate() const;
  /// The same with another default class (a kind whose class depends on its configuration).
  TaskSpec rate(std::string_view default_class) const;
  /// The row of a rate class as the scenario tuned it (for a source that runs inside another
  /// task, e.g. the simulated human polled by the operator task). Throws for an unknown class.
  const TaskSpec& class_rate(std::string_view rate_class) const;
  /// A path of the scenario made absolute against the scenario's folder.
  std::string path(const std::string& relative) const;

  /// Something one process holds once (a DDS domain's configuration ...): the first section to
  /// claim `key` sets `value`; a later claim with another value fails at `where`, naming the
  /// first. Shared by every section of one scenario.
  void claim(const std::string& key, const std::string& value, const ConfigNode& where) const;
  std::shared_ptr<std::map<std::string, std::pair<std::string, std::string>>> claims =
      std::make_shared<std::map<std::string, std::pair<std::string, std::string>>>();  ///< key -> value,
                                                                                       ///< where
};

/// A task a factory built, with its rate-table row.
struct BuiltTask {
  std::unique_ptr<Task> task;
  TaskSpec spec;
};

/// Builds an operator source from its scenario section (`operator.sources.NAME`), bound to the
/// kind's schema. It must not open the device: OperatorSource::open() is called when the run
/// starts (never by validate). Throws ConfigError via config.fail() for bad values.
using SourceFactory = std::function<std::unique_ptr<hal::OperatorSource>(const ConfigNode& config,
                                                                         const BuildContext& context)>;
/// Builds a task from its scenario section, bound to the kind's schema.
using TaskFactory = std::function<BuiltTask(const ConfigNode& config, const BuildContext& context)>;

/// The registry's categories of scenario blocks, with the key that selects a kind.
namespace category {
inline constexpr const char* kBlock = "block";            ///< built-in sections: model, operator, references
inline constexpr const char* kSource = "source";          ///< operator.sources.NAME, by `kind:`
inline constexpr const char* kController = "controller";  ///< controller.NAME, by NAME
inline constexpr const char* kAutomation = "automation";  ///< automation, by `mode:`
inline constexpr const char* kTask = "task";              ///< tasks[], by `kind:`
inline constexpr const char* kLog = "log";                ///< outputs.logs[], by `kind:` (default csv)
inline constexpr const char* kFile = "file";              ///< a configuration file of its own (a rig file)
}  // namespace category

/// Reads and checks a configuration file of a `file` kind; throws ConfigError naming the file, line,
/// column and key of the fault.
using FileCheck = std::function<void(const std::string& path)>;

/// Where a model input comes from, as an `inputs:` entry says: a number (held), a bus signal
/// name, or `{signal, gain, offset}`.
struct InputSource {
  bool held = false;
  double value = 0.0;  ///< when held
  std::string signal;  ///< otherwise: gain * signal + offset
  double gain = 1.0, offset = 0.0;
};
/// How an input is written, for the `forms` of schemas.
inline constexpr const char* kInputSourceForms =
    "input name -> a number (held: nothing else drives it), a bus signal, or {signal, gain, offset}";
/// Reads one `inputs:` entry (`unit` for the messages of numbers in the input's unit).
InputSource parse_input_source(const ConfigNode& node, const std::string& unit);

/// Declares the categories above (once, on a fresh registry).
void declare_scenario_categories(Registry& registry);

/// How a task's `rate:` is written, for schemas.
inline constexpr const char* kRateForms =
    "a rate class, a number of Hz, or {class | hz | period_s, budget_us, priority}";
/// Declares a task's `rate` key: its forms, the map form's keys, the default class (or none) and its meaning.
void add_rate_key(Schema& schema, const std::string& default_class, std::string description);

/// Registers a kind of a task-building category (block, controller, automation, task, log):
/// its schema gets the selecting key (`kind` or `mode`, where the category has one) and `rate`.
void add_task_kind(Registry& registry, const char* category, std::string name, std::string description,
                   std::string rate_class, Schema schema, TaskFactory factory);
/// Registers an operator source kind; its schema gets `kind`.
void add_source_kind(Registry& registry, std::string name, std::string description, Schema schema,
                     SourceFactory factory);

}  // namespace vmsim
