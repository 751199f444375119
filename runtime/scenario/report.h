#pragma once

#include <atomic>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "runtime/sched/loop.h"
#include "runtime/sched/scheduler.h"

/// What a run reports: the statistics text, summary.json, `validate -v`'s description, and the
/// progress line while it runs. Kept apart from Simulation, which only runs.
namespace vmsim {

class Simulation;
struct RunReport;

/// The rate table, each task's description (model wiring, log files) and the output folder.
std::string describe_simulation(const Simulation& sim);

/// Execution time per task, the whole tick and, in real time, the wake-up latency and overruns.
std::string format_stats(const Scheduler& sched, bool realtime, const LoopStats& loop,
                         const std::vector<TaskStats>& tasks);

/// summary.json: the run's settings, outcome, every task's statistics, and each task's own part
/// (models, logs, operator sources: Task::summarize).
nlohmann::json summary_json(const Simulation& sim, const RunReport& report, const LoopStats& loop,
                            const std::vector<TaskStats>& tasks);

/// Writes `text` to PATH.part, then renames it to PATH: a reader never sees half a file.
void write_atomically(const std::string& path, const std::string& text);

/// A thread beside the loop (never touching its data): a progress line once a second, and the
/// statistics when `dump` is set (SIGUSR1). Stops on destruction.
class RunMonitor {
 public:
  /// `progress`: where the progress line goes (null: none); `out`: where statistics go.
  RunMonitor(Loop& loop, const Scheduler& sched, bool realtime, double duration_s, std::FILE* progress,
             std::atomic<bool>* dump, std::FILE* out);
  ~RunMonitor();
  RunMonitor(const RunMonitor&) = delete;
  RunMonitor& operator=(const RunMonitor&) = delete;

 private:
  void main();
  Loop& loop_;
  const Scheduler& sched_;
  bool realtime_;
  double duration_s_;
  std::FILE* progress_;
  std::atomic<bool>* dump_;
  std::FILE* out_;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

}  // namespace vmsim
