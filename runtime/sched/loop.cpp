#include "runtime/sched/loop.h"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <cerrno>
#include <cmath>
#include <cstring>

namespace vmsim {

const char* stop_reason_name(StopReason r) noexcept {
  switch (r) {
    case StopReason::kCompleted:
      return "completed";
    case StopReason::kSignal:
      return "signal";
    case StopReason::kTaskFailed:
      return "task_failed";
    case StopReason::kTaskStopped:
      return "task_stopped";
    case StopReason::kOverrun:
      return "overrun";
    case StopReason::kEndedEarly:
      return "ended_early";
  }
  return "?";
}

Loop::Loop(Scheduler& scheduler, Clock& clock, const std::atomic<bool>* stop)
    : sched_(scheduler), clock_(clock), stop_(stop) {
  snapshot_.tasks.resize(static_cast<size_t>(scheduler.size()));
}

void Loop::after_tick() noexcept {
  ++stats_.ticks;
  progress_.store(sched_.ticks(), std::memory_order_relaxed);
  if (snapshot_requested_.load(std::memory_order_relaxed) &&
      !snapshot_ready_.load(std::memory_order_acquire)) {
    snapshot_requested_.store(false, std::memory_order_relaxed);
    snapshot_.loop = stats_;  // fixed-size copies: no allocation
    sched_.copy_stats(snapshot_.tasks);
    snapshot_.sim_s = static_cast<double>(sched_.ticks()) * sched_.base_period_s();
    snapshot_ready_.store(true, std::memory_order_release);
  }
}

bool Loop::take_snapshot(StatsSnapshot& out) {
  if (!snapshot_ready_.load(std::memory_order_acquire)) return false;
  out = snapshot_;
  snapshot_ready_.store(false, std::memory_order_release);
  return true;
}

namespace {

RunOutcome outcome(StopReason r, const Scheduler& s, std::int64_t wall_ns) noexcept {
  RunOutcome o;
  o.reason = r;
  o.ticks = s.ticks();
  o.sim_s = static_cast<double>(s.ticks()) * s.base_period_s();
  o.wall_s = static_cast<double>(wall_ns) * 1e-9;
  o.failed_task = s.failed_task();
  return o;
}

StopReason from_tick(Scheduler::TickResult r) noexcept {
  return r == Scheduler::TickResult::kFailed ? StopReason::kTaskFailed : StopReason::kTaskStopped;
}

}  // namespace

RunOutcome Loop::run_sil(std::uint64_t ticks) noexcept {
  // Ticks back to back: one clock read per tick, each tick timed from the end of the one before
  // (the loop's own bookkeeping between them, a few ns, is counted to the next).
  const std::int64_t start = clock_.now_ns();
  std::int64_t t0 = start;
  for (std::uint64_t k = 0; k < ticks; ++k) {
    if (stop_requested()) return outcome(StopReason::kSignal, sched_, t0 - start);
    const auto r = sched_.tick(clock_);
    const std::int64_t end = clock_.now_ns();
    stats_.tick_exec.record(end - t0);
    t0 = end;
    after_tick();
    if (r != Scheduler::TickResult::kOk) return outcome(from_tick(r), sched_, end - start);
  }
  return outcome(StopReason::kCompleted, sched_, t0 - start);
}

RunOutcome Loop::run_realtime(std::uint64_t ticks, const RealtimeOptions& opt) noexcept {
  const double speed = opt.speed > 0.0 ? opt.speed : 1.0;
  const auto period = static_cast<std::int64_t>(std::llround(sched_.base_period_s() * 1e9 / speed));
  const std::int64_t start = clock_.now_ns();
  std::int64_t next = start + period;
  for (std::uint64_t k = 0; k < ticks; ++k) {
    // Wait for the absolute deadline; a signal interrupts the sleep, so check the flag again.
    const bool late_start = clock_.now_ns() > next;  // a catch-up tick: its deadline has passed
    while (clock_.now_ns() < next && !stop_requested()) clock_.sleep_until_ns(next);
    if (stop_requested()) return outcome(StopReason::kSignal, sched_, clock_.now_ns() - start);
    const std::int64_t wake = clock_.now_ns();
    if (late_start) {
      ++stats_.catchup_ticks;
    } else {
      stats_.wake_latency.record(wake - next);
    }
    const auto r = sched_.tick(clock_);
    const std::int64_t end = clock_.now_ns();
    stats_.tick_exec.record(end - wake);
    after_tick();
    if (r != Scheduler::TickResult::kOk) return outcome(from_tick(r), sched_, end - start);
    next += period;
    if (end > next) {
      ++stats_.overruns;
      const std::int64_t late = end - next;
      if (late > stats_.max_lateness_ns) stats_.max_lateness_ns = late;
      overruns_.store(stats_.overruns, std::memory_order_relaxed);
      max_lateness_.store(stats_.max_lateness_ns, std::memory_order_relaxed);
      const std::int64_t behind = (late + period - 1) / period;  // deadlines that have passed
      switch (opt.overrun) {
        case OverrunPolicy::kStop:
          return outcome(StopReason::kOverrun, sched_, end - start);
        case OverrunPolicy::kSkip:
          next += behind * period;
          stats_.missed_periods += static_cast<std::uint64_t>(behind);
          break;
        case OverrunPolicy::kCatchUp:
          if (behind > opt.max_catchup) {
            const std::int64_t skip = behind - opt.max_catchup;
            next += skip * period;
            stats_.missed_periods += static_cast<std::uint64_t>(skip);
          }
          break;
      }
    }
  }
  return outcome(StopReason::kCompleted, sched_, clock_.now_ns() - start);
}

std::vector<std::string> apply_realtime_setup(const RealtimeOptions& opt) {
  std::vector<std::string> warnings;
  if (opt.lock_memory && mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    warnings.push_back(std::string("mlockall failed (") + std::strerror(errno) +
                       "): memory may page out; raise the limit with `ulimit -l unlimited` or a "
                       "`memlock unlimited` line in /etc/security/limits.conf");
  }
  if (opt.fifo_priority > 0) {
    sched_param sp{};
    sp.sched_priority = opt.fifo_priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    if (rc != 0) {
      warnings.push_back(std::string("SCHED_FIFO priority ") + std::to_string(opt.fifo_priority) +
                         " not permitted (" + std::strerror(rc) +
                         "): running under SCHED_OTHER; allow it with an `rtprio 99` line in "
                         "/etc/security/limits.conf, CAP_SYS_NICE, or run as root");
    }
  }
  if (opt.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(static_cast<unsigned>(opt.cpu), &set);
    const int rc = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
    if (rc != 0) {
      warnings.push_back("CPU affinity to CPU " + std::to_string(opt.cpu) + " failed (" + std::strerror(rc) +
                         "): the loop may migrate; check `nproc` and the cgroup's cpuset");
    }
  }
  // Prefault the stack the loop will use, so its first ticks do not page-fault.
  volatile char stack[256 * 1024];
  for (size_t i = 0; i < sizeof stack; i += 4096) stack[i] = 0;
  return warnings;
}

}  // namespace vmsim
