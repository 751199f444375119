#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/sched/clock.h"
#include "runtime/sched/histogram.h"
#include "runtime/sched/scheduler.h"

namespace vmsim {

/// What the real-time loop does when a tick ends after the next deadline.
enum class OverrunPolicy {
  kSkip,     ///< skip the missed periods and resync to the schedule's phase (default)
  kCatchUp,  ///< run missed ticks back to back, at most max_catchup, then resync
  kStop      ///< end the run as a failure
};

/// Options of the real-time mode.
struct RealtimeOptions {
  double speed = 1.0;  ///< [1] simulated seconds per wall second (0.5 slower, 2 faster)
  OverrunPolicy overrun = OverrunPolicy::kSkip;
  int max_catchup = 4;       ///< [ticks] longest catch-up burst
  int fifo_priority = 0;     ///< SCHED_FIFO priority 1..99 for the loop thread; 0 keeps SCHED_OTHER
  int cpu = -1;              ///< CPU to pin the loop thread to; -1 leaves it free
  bool lock_memory = false;  ///< mlockall(MCL_CURRENT | MCL_FUTURE) before the loop
};

/// Loop-level statistics.
struct LoopStats {
  std::uint64_t ticks = 0;
  std::uint64_t overruns = 0;        ///< ticks that ended after the next deadline
  std::uint64_t missed_periods = 0;  ///< periods skipped by resyncing
  std::uint64_t catchup_ticks = 0;   ///< ticks run late, back to back
  std::int64_t max_lateness_ns = 0;  ///< [ns] worst tick end after its next deadline
  Histogram wake_latency;            ///< [ns] actual wake-up minus deadline (real time only)
  Histogram tick_exec;               ///< [ns] whole tick (all tasks)
};

/// Why a run ended.
enum class StopReason {
  kCompleted,    ///< the duration was reached
  kSignal,       ///< SIGINT/SIGTERM
  kTaskFailed,   ///< a task called fail() (e.g. a non-finite state)
  kTaskStopped,  ///< a task asked to stop (e.g. a replay that ran out)
  kOverrun,      ///< a tick overran with overrun policy stop
  kEndedEarly    ///< the program stepping the simulation ended it before its duration
};
const char* stop_reason_name(StopReason r) noexcept;

struct RunOutcome {
  StopReason reason = StopReason::kCompleted;
  std::uint64_t ticks = 0;
  double sim_s = 0.0;   ///< [s] simulated time reached
  double wall_s = 0.0;  ///< [s] wall time of the loop
  int failed_task = -1;
};

/// Statistics copied out of a running loop on request (e.g. SIGUSR1), without stopping it.
struct StatsSnapshot {
  LoopStats loop;
  std::vector<TaskStats> tasks;
  double sim_s = 0.0;
};

/// Drives a Scheduler: as fast as possible in virtual time (SIL) or against absolute deadlines of
/// a Clock (real time). The loop body allocates nothing and makes no blocking call.
class Loop {
 public:
  /// `clock` times the tasks and paces real time; `stop` (may be null) ends the run after the
  /// current tick when set (SIGINT/SIGTERM).
  Loop(Scheduler& scheduler, Clock& clock, const std::atomic<bool>* stop = nullptr);

  /// Runs `ticks` base ticks back to back.
  RunOutcome run_sil(std::uint64_t ticks) noexcept;
  /// Runs `ticks` base ticks, one per (base period / speed) of wall time, from now on.
  /// Call apply_realtime_setup() first from the same thread for priority, affinity and mlock.
  RunOutcome run_realtime(std::uint64_t ticks, const RealtimeOptions& options) noexcept;

  const LoopStats& stats() const noexcept { return stats_; }
  /// Base ticks done so far (readable from another thread, for progress lines).
  std::uint64_t progress() const noexcept { return progress_.load(std::memory_order_relaxed); }
  /// Overruns so far and the worst lateness so far [ns] (readable from another thread, for the
  /// live status line of a real-time run).
  std::uint64_t overruns_so_far() const noexcept { return overruns_.load(std::memory_order_relaxed); }
  std::int64_t max_lateness_so_far_ns() const noexcept {
    return max_lateness_.load(std::memory_order_relaxed);
  }

  /// From another thread: asks the loop to copy its statistics at the end of the next tick.
  void request_snapshot() noexcept { snapshot_requested_.store(true, std::memory_order_relaxed); }
  /// From that thread: true, with `out` filled, once the copy is there.
  bool take_snapshot(StatsSnapshot& out);

 private:
  bool stop_requested() const noexcept { return stop_ != nullptr && stop_->load(std::memory_order_relaxed); }
  void after_tick() noexcept;

  Scheduler& sched_;
  Clock& clock_;
  const std::atomic<bool>* stop_;
  LoopStats stats_;
  std::atomic<std::uint64_t> progress_{0};
  std::atomic<std::uint64_t> overruns_{0};     // copies of stats_'s, for other threads
  std::atomic<std::int64_t> max_lateness_{0};  // [ns]
  std::atomic<bool> snapshot_requested_{false};
  std::atomic<bool> snapshot_ready_{false};
  StatsSnapshot snapshot_;
};

/// Applies SCHED_FIFO, CPU affinity and mlockall to the calling thread as `options` ask, and
/// prefaults the stack. Returns one warning per step that was not permitted, with the fix.
std::vector<std::string> apply_realtime_setup(const RealtimeOptions& options);

}  // namespace vmsim
