#pragma once

#include <atomic>
#include <cstdint>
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

/// Whether a real-time run kept real time: it did when every tick ended before its next deadline.
struct RealtimeVerdict {
  bool kept = true;
  /// "kept: all 4000 ticks ended before their next deadline ..." or "NOT kept: 12 of 4000 ticks
  /// overran ..., max lateness 1.250 ms".
  std::string text;
};
RealtimeVerdict realtime_verdict(const LoopStats& loop);

/// This build's version: the project's ("0.1.0"), with `git describe` of the source tree at
/// configure time when it was a git checkout ("0.1.0 (git 80c8193-dirty)").
std::string version_text();

/// Writes `text` to PATH.part, then renames it to PATH: a reader never sees half a file.
void write_atomically(const std::string& path, const std::string& text);

/// A thread beside the loop (never touching its data): a progress line once a second in SIL, a
/// status line twice a second in real time (time, real-time factor, overruns), and the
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
  std::uint64_t tick0_;  // the tick the run starts at (a resumed run starts later): read before the
                         // loop runs, since the loop thread writes the scheduler's count
  std::atomic<bool> done_{false};
  std::thread thread_;
};

}  // namespace vmsim
