#pragma once

#include <array>
#include <cstdint>

namespace vmsim::dds {

/// When the publisher thread polls its ring for the next row instead of sleeping on the semaphore.
///
/// In real time the loop captures rows on a fixed grid, each late by the loop's own wake-up
/// jitter. The next row is due where the least delayed of the recent rows, carried forward by the
/// rows' period per base tick, puts it. The thread sleeps until `lead` before that and polls until
/// `2 lead` after it. Being woken from a sleep costs tens of µs to milliseconds on a stock kernel
/// (more in a VM); noticing a row while polling costs nanoseconds. Pure arithmetic on the rows'
/// time stamps: the caller owns the clock, so tests run it in virtual time.
class PollWindow {
 public:
  /// `lead_ns` <= 0: never poll.
  explicit PollWindow(std::int64_t lead_ns) noexcept : lead_ns_(lead_ns) {}

  /// A row of base tick `tick`, captured at `t_ns` (any clock, the same for every call).
  void arrived(double tick, std::int64_t t_ns) noexcept;

  /// [begin_ns, end_ns) on the rows' clock; empty (begin_ns >= end_ns) while fewer than three
  /// rows have come, when polling is off, or when rows come closer than four leads apart (the
  /// thread is then busy anyway, as in SIL).
  struct Window {
    std::int64_t begin_ns = 0, end_ns = 0;
    bool empty() const noexcept { return begin_ns >= end_ns; }
  };
  Window next() const noexcept;

  /// The period per row the window assumes [ns] (0 while unknown): the median interval per tick
  /// between recent rows half the history apart, times the smallest recent tick step.
  std::int64_t period_ns() const noexcept;

 private:
  static constexpr int kHistory = 8;
  struct Rate {
    double ns_per_tick = 0.0;  // the median interval per tick (period_ns())
    double ticks = 0.0;        // the smallest recent tick step (the rate's divisor)
  };
  Rate rate() const noexcept;
  /// The slot of the i-th oldest row held.
  int at(int i) const noexcept { return (head_ - count_ + i + kHistory) % kHistory; }

  std::int64_t lead_ns_;
  std::array<double, kHistory> tick_{};
  std::array<std::int64_t, kHistory> t_ns_{};
  int count_ = 0;  // rows held, at most kHistory
  int head_ = 0;   // where the next row goes
};

}  // namespace vmsim::dds
