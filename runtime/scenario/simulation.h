#pragma once

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "runtime/scenario/registry.h"
#include "runtime/sched/loop.h"
#include "runtime/sched/scheduler.h"

namespace vmsim {

class LogTask;
class ModelTask;
class OperatorTask;

/// How a run is paced.
enum class RunMode {
  kSil,      ///< virtual time, as fast as possible, deterministic
  kRealtime  ///< absolute deadlines on the monotonic clock, scaled by RealtimeOptions::speed
};

/// Command-line values that override the scenario's.
struct ScenarioOverrides {
  std::optional<double> duration_s;
  std::optional<std::uint64_t> seed;
  std::optional<std::string> out_dir;
  std::optional<RunMode> mode;
  std::optional<double> speed;
  std::optional<OverrunPolicy> overrun;
  std::optional<int> fifo_priority;
  std::optional<int> cpu;
  std::optional<bool> lock_memory;
};

/// How a run reports while it goes.
struct RunControl {
  const std::atomic<bool>* stop = nullptr;  ///< set by SIGINT/SIGTERM: finish the tick, stop
  std::atomic<bool>* dump = nullptr;        ///< set by SIGUSR1: print the statistics now
  bool progress = false;                    ///< a throttled progress line on stderr
  std::FILE* report = stderr;               ///< where warnings, progress and statistics go
};

/// What a run produced.
struct RunReport {
  RunOutcome outcome;
  std::string status;   ///< "completed", "stopped" (signal, or a task asked) or "failed"
  std::string failure;  ///< diagnosis when failed
  std::string summary_path;
  std::vector<std::string> logs;  ///< final (or .part) log paths
  int exit_code = 0;              ///< 0 completed or stopped, 1 failed
};

/// A scenario file built into a runnable simulation: the rate table with the model, operator
/// input, references, controllers, automation, extension tasks and logs. Loading checks
/// everything (schema, names, rates, files to replay) and creates nothing on disk, so `vmsim
/// validate` is load() alone.
class Simulation {
 public:
  /// Throws ConfigError ("FILE:LINE:COLUMN: KEY.PATH: message") for anything wrong.
  static std::unique_ptr<Simulation> load(const std::string& path,
                                          const Registry& registry = default_registry(),
                                          const ScenarioOverrides& overrides = {});
  ~Simulation();

  /// Starts the tasks, runs the loop, flushes and closes logs, writes `summary.json`, prints the
  /// statistics to control.report. Clock: MonotonicClock for real runs, VirtualClock in tests.
  RunReport run(Clock& clock, const RunControl& control = {});

  const std::string& name() const noexcept { return name_; }
  RunMode mode() const noexcept { return mode_; }
  double duration_s() const noexcept { return duration_s_; }
  std::uint64_t seed() const noexcept { return seed_; }
  const std::string& out_dir() const noexcept { return out_dir_; }
  Scheduler& scheduler() noexcept { return *sched_; }
  const RealtimeOptions& realtime() const noexcept { return rt_; }
  /// The rate table, the model wiring and the outputs as text (for validate).
  std::string describe() const;
  /// The statistics of a run as text.
  std::string format_stats(const LoopStats& loop, const std::vector<TaskStats>& tasks) const;

 private:
  Simulation() = default;
  struct Builder;

  std::string file_, name_, description_, out_dir_;
  RunMode mode_ = RunMode::kSil;
  double duration_s_ = 0.0;
  std::uint64_t seed_ = 0;
  RealtimeOptions rt_;
  std::string automation_mode_ = "none";
  std::unique_ptr<Scheduler> sched_;
  std::vector<ModelTask*> models_;
  std::vector<LogTask*> logs_;
  OperatorTask* operator_ = nullptr;
  std::vector<std::string> source_kinds_;
  bool write_summary_ = true;
};

}  // namespace vmsim
