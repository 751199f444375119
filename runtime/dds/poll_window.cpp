#include "runtime/dds/poll_window.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace vmsim::dds {

void PollWindow::arrived(double tick, std::int64_t t_ns) noexcept {
  if (count_ > 0) {
    const auto last = static_cast<std::size_t>(at(count_ - 1));
    // A tick or time that does not advance (a restarted loop, a resumed checkpoint) starts over.
    if (!(tick > tick_[last]) || t_ns < t_ns_[last]) count_ = 0;
  }
  tick_[static_cast<std::size_t>(head_)] = tick;
  t_ns_[static_cast<std::size_t>(head_)] = t_ns;
  head_ = (head_ + 1) % kHistory;
  count_ = std::min(count_ + 1, kHistory);
}

PollWindow::Rate PollWindow::rate() const noexcept {
  Rate r;
  if (count_ < 3) return r;
  r.ticks = std::numeric_limits<double>::infinity();
  for (int i = 1; i < count_; ++i) {
    r.ticks = std::min(r.ticks,
                       tick_[static_cast<std::size_t>(at(i))] - tick_[static_cast<std::size_t>(at(i - 1))]);
  }
  // Rows half the history apart: each pair's jitter is spread over several periods, and the
  // median of the pairs ignores one late row.
  const int h = count_ / 2;
  std::array<double, kHistory> per_tick{};
  int n = 0;
  for (int i = 0; i + h < count_; ++i) {
    const auto a = static_cast<std::size_t>(at(i)), b = static_cast<std::size_t>(at(i + h));
    per_tick[static_cast<std::size_t>(n++)] =
        static_cast<double>(t_ns_[b] - t_ns_[a]) / (tick_[b] - tick_[a]);
  }
  // at most four values: an insertion sort (std::sort trips GCC 12's -Warray-bounds here)
  for (int i = 1; i < n; ++i) {
    for (int j = i;
         j > 0 && per_tick[static_cast<std::size_t>(j)] < per_tick[static_cast<std::size_t>(j - 1)]; --j)
      std::swap(per_tick[static_cast<std::size_t>(j)], per_tick[static_cast<std::size_t>(j - 1)]);
  }
  const auto mid = static_cast<std::size_t>(n / 2);
  r.ns_per_tick = (n % 2 == 1) ? per_tick[mid] : 0.5 * (per_tick[mid - 1] + per_tick[mid]);
  return r;
}

std::int64_t PollWindow::period_ns() const noexcept {
  const Rate r = rate();
  return static_cast<std::int64_t>(std::llround(r.ns_per_tick * r.ticks));
}

PollWindow::Window PollWindow::next() const noexcept {
  if (lead_ns_ <= 0) return {};
  const Rate r = rate();
  if (r.ns_per_tick * r.ticks < 4.0 * static_cast<double>(lead_ns_)) return {};
  const double next_tick = tick_[static_cast<std::size_t>(at(count_ - 1))] + r.ticks;
  // The least delayed recent row, carried forward to the next tick.
  double due = std::numeric_limits<double>::infinity();
  for (int i = 0; i < count_; ++i) {
    const auto s = static_cast<std::size_t>(at(i));
    due = std::min(due, static_cast<double>(t_ns_[s]) + (next_tick - tick_[s]) * r.ns_per_tick);
  }
  const auto due_ns = static_cast<std::int64_t>(std::llround(due));
  return {due_ns - lead_ns_, due_ns + 2 * lead_ns_};
}

}  // namespace vmsim::dds
