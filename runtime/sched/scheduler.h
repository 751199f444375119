#pragma once

#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "runtime/sched/clock.h"
#include "runtime/sched/histogram.h"
#include "runtime/sched/signal_bus.h"
#include "runtime/sched/task.h"

namespace vmsim {

/// A task's declare() or connect() failed; what() starts with "task 'NAME': ".
class TaskError : public std::runtime_error {
 public:
  TaskError(std::string task, const std::string& message)
      : std::runtime_error("task '" + task + "': " + message), task_(std::move(task)) {}
  const std::string& task() const noexcept { return task_; }

 private:
  std::string task_;
};

/// One row of the rate table. When in a tick a task runs (computing, or observing after the
/// latch) is the task's own: Task::observer().
struct TaskSpec {
  int divisor = 1;        ///< runs every `divisor` base ticks (1 = base rate, 2 kHz by default)
  double budget_s = 0.0;  ///< [s] execution-time budget per run; 0 = none. Runs over it are counted
  int priority = 0;       ///< order among tasks of the same rate (higher first)
};

/// Per-task statistics: runs, execution time (min/mean/max and histogram), budget overruns.
struct TaskStats {
  std::uint64_t runs = 0;
  std::uint64_t budget_overruns = 0;
  Histogram exec;
};

/// The one table of periodic tasks, run single-threaded in rate-monotonic order (highest rate
/// first, then priority, then the order of adding): in each base tick every due computing task
/// runs, the bus latches, then every due observer runs.
class Scheduler {
 public:
  enum class TickResult { kOk, kFailed, kStopRequested };

  explicit Scheduler(double base_rate_hz = 2000.0);

  /// Adds a task the scheduler owns. Throws std::invalid_argument for a duplicate name or a bad spec.
  Task& add(std::unique_ptr<Task> task, const TaskSpec& spec);
  /// Sorts the table, then every task declares its signals and connects to the bus (non-RT;
  /// throws TaskError).
  void connect();
  /// Runs one base tick. Real-time safe. `clock` times each task.
  TickResult tick(Clock& clock) noexcept;
  /// Calls every task's finish() (once).
  void finish() noexcept;

  SignalBus& bus() noexcept { return bus_; }
  double base_rate_hz() const noexcept { return base_rate_hz_; }
  double base_period_s() const noexcept { return 1.0 / base_rate_hz_; }
  std::uint64_t ticks() const noexcept { return tick_; }

  int size() const noexcept { return static_cast<int>(entries_.size()); }
  Task& task(int i) const noexcept { return *entries_[static_cast<size_t>(i)].task; }
  const TaskSpec& spec(int i) const noexcept { return entries_[static_cast<size_t>(i)].spec; }
  const TaskStats& stats(int i) const noexcept { return stats_[static_cast<size_t>(i)]; }
  /// Copies all statistics into `out` (resized by the caller to size(): then no allocation).
  void copy_stats(std::vector<TaskStats>& out) const noexcept;
  /// The task that failed in the last tick, or -1.
  int failed_task() const noexcept { return failed_; }
  /// Index of a task by name, or -1.
  int find(std::string_view name) const noexcept;
  /// Task indices in the order the tasks were added (the table itself is sorted by rate).
  std::vector<int> added_order() const;

  /// The rate table as text: name, rate, divisor, budget, priority, phase.
  std::string table() const;

  /// The tick count, the bus and every task's state, for a checkpoint between ticks (non-RT).
  /// Returns the name of the first task that cannot save its state, or empty when all did.
  std::string save(StateWriter& w) const;
  /// Reads back what save() wrote, into the same rate table. Throws CheckpointError.
  void restore(StateReader& r);

 private:
  struct Entry {
    std::unique_ptr<Task> task;
    TaskSpec spec;
    std::int64_t budget_ns;
    std::size_t added;  // position in the order of add()
  };
  /// Task i if it is due; t_ns: when it starts (< 0: read the clock), set to when it ended.
  bool run(size_t i, Clock& clock, std::int64_t& t_ns) noexcept;

  double base_rate_hz_;
  SignalBus bus_;
  TaskIo io_;
  std::vector<Entry> entries_;
  std::vector<TaskStats> stats_;
  std::uint64_t tick_ = 0;
  int failed_ = -1;
  bool connected_ = false, finished_ = false;
};

}  // namespace vmsim
