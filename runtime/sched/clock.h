#pragma once

#include <cstdint>

/// Wall-clock access for the real-time loop, behind an interface so tests run on virtual time.
namespace vmsim {

/// A monotonic clock the loop reads and sleeps on. Both calls are real-time safe.
class Clock {
 public:
  virtual ~Clock() = default;
  /// [ns] monotonic time.
  virtual std::int64_t now_ns() noexcept = 0;
  /// Sleeps until the absolute time t_ns (returns at once when it has passed). May return early
  /// when a signal arrives; callers re-check their stop flag and the time.
  virtual void sleep_until_ns(std::int64_t t_ns) noexcept = 0;
};

/// CLOCK_MONOTONIC, sleeping with clock_nanosleep(TIMER_ABSTIME): absolute deadlines, no drift.
class MonotonicClock final : public Clock {
 public:
  std::int64_t now_ns() noexcept override;
  void sleep_until_ns(std::int64_t t_ns) noexcept override;
};

/// CLOCK_MONOTONIC_COARSE: read from the vDSO in a few nanoseconds, at the resolution of the
/// kernel's tick (1 to 10 ms); for timers that need no precision (a log's flush interval). Sleeps
/// as MonotonicClock.
class CoarseMonotonicClock final : public Clock {
 public:
  std::int64_t now_ns() noexcept override;
  void sleep_until_ns(std::int64_t t_ns) noexcept override;
};

/// Virtual time for tests: it moves only when the loop sleeps (to the deadline plus an injected
/// wake-up latency) or when a test's task calls advance() to model its execution time.
class VirtualClock final : public Clock {
 public:
  std::int64_t now_ns() noexcept override { return now_; }
  void sleep_until_ns(std::int64_t t_ns) noexcept override {
    if (t_ns > now_) now_ = t_ns + wake_latency_ns;
  }
  void advance(std::int64_t dt_ns) noexcept { now_ += dt_ns; }
  std::int64_t wake_latency_ns = 0;  ///< [ns] added to every sleep that actually waits

 private:
  std::int64_t now_ = 1'000'000'000;
};

}  // namespace vmsim
