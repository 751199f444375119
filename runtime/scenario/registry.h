#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "hal/operator.h"
#include "runtime/scenario/config_node.h"
#include "runtime/sched/scheduler.h"

namespace vmsim {

/// What a factory gets besides its own configuration section.
struct BuildContext {
  std::uint64_t seed = 0;        ///< the run's seed (scenario `seed`, or `vmsim run --seed`)
  std::string scenario_dir;      ///< folder of the scenario file, for relative paths
  double base_rate_hz = 2000.0;  ///< [Hz]
  /// The scenario's rate table: rate class (plant, controller, operator, reference, human,
  /// automation, publish, log) -> spec. A task takes the row of its class.
  std::map<std::string, TaskSpec> rates;
  /// The row of a rate class; throws std::invalid_argument for an unknown class.
  const TaskSpec& rate(const std::string& rate_class) const;
};

/// A task a factory built, with its rate-table row.
struct BuiltTask {
  std::unique_ptr<Task> task;
  TaskSpec spec;
};

/// Builds an operator source from its scenario section (`operator.sources.NAME`). The section's
/// `kind` key is already read; the factory reads its own keys with `config` (unknown keys are
/// rejected after it returns) and throws ConfigError via config.fail() for bad values. It must
/// not open the device: OperatorSource::open() is called when the run starts (never by validate).
using SourceFactory = std::function<std::unique_ptr<hal::OperatorSource>(const ConfigNode& config,
                                                                         const BuildContext& context)>;
/// Builds a task from its scenario section (an entry of `tasks:`, or the `automation:` section).
using TaskFactory = std::function<BuiltTask(const ConfigNode& config, const BuildContext& context)>;

/// The pluggable kinds a scenario can name: operator sources (`replay` built in; the simulated
/// human of issue 5 and the devices of issue 6 add theirs), extra tasks (DDS publishing ...) and
/// automation modes. Register before loading scenarios; not thread-safe.
class Registry {
 public:
  void add_source_kind(const std::string& kind, const std::string& description, SourceFactory factory);
  void add_task_kind(const std::string& kind, const std::string& description, TaskFactory factory);
  void add_automation(const std::string& mode, const std::string& description, TaskFactory factory);

  const SourceFactory* source_kind(std::string_view kind) const;
  const TaskFactory* task_kind(std::string_view kind) const;
  const TaskFactory* automation(std::string_view mode) const;
  /// "kind: description" lines, for error messages and `vmsim run --help`.
  std::string describe() const;
  std::vector<std::string> source_kinds() const;
  std::vector<std::string> task_kinds() const;

 private:
  template <typename F>
  struct Entry {
    std::string description;
    F factory;
  };
  std::map<std::string, Entry<SourceFactory>, std::less<>> sources_;
  std::map<std::string, Entry<TaskFactory>, std::less<>> tasks_;
  std::map<std::string, Entry<TaskFactory>, std::less<>> automation_;
};

/// The process-wide registry with the built-in kinds; `vmsim` adds its extensions' kinds here.
Registry& default_registry();

}  // namespace vmsim
