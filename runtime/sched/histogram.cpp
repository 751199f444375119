#include "runtime/sched/histogram.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vmsim {

void Histogram::record(std::int64_t ns) noexcept {
  if (ns < 0) ns = 0;
  int b;
  if (ns < kFineBins * 1000LL) {
    b = static_cast<int>(ns / 1000);
  } else if (ns < kFineBins * 1000LL + kCoarseBins * 10000LL) {
    b = kFineBins + static_cast<int>((ns - kFineBins * 1000LL) / 10000);
  } else {
    b = kBins - 1;
  }
  ++bins_[static_cast<size_t>(b)];
  if (count_ == 0 || ns < min_) min_ = ns;
  if (count_ == 0 || ns > max_) max_ = ns;
  sum_ += ns;
  ++count_;
}

std::int64_t Histogram::bin_lower_ns(int i) noexcept {
  if (i <= kFineBins) return i * 1000LL;
  return kFineBins * 1000LL + (i - kFineBins) * 10000LL;
}

std::int64_t Histogram::bin_upper_ns(int i) noexcept { return bin_lower_ns(i + 1); }

std::int64_t Histogram::quantile_ns(double q) const noexcept {
  if (count_ == 0) return 0;
  const double want = std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_));
  const std::uint64_t target = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(want));
  std::uint64_t seen = 0;
  for (int i = 0; i < kBins; ++i) {
    seen += bins_[static_cast<size_t>(i)];
    if (seen >= target) return i == kBins - 1 ? max_ : std::min(bin_upper_ns(i), max_);
  }
  return max_;
}

std::uint64_t Histogram::count_at_or_above(std::int64_t t_ns) const noexcept {
  std::uint64_t n = 0;
  for (int i = 0; i < kBins; ++i) {
    if (bin_lower_ns(i) >= t_ns) n += bins_[static_cast<size_t>(i)];
  }
  return n;
}

std::string Histogram::summary_us() const {
  char buf[256];
  std::snprintf(buf, sizeof buf, "n=%llu min %.1f mean %.1f p50 %.0f p99 %.0f p99.9 %.0f max %.1f us",
                static_cast<unsigned long long>(count_), static_cast<double>(min_ns()) / 1e3, mean_ns() / 1e3,
                static_cast<double>(quantile_ns(0.5)) / 1e3, static_cast<double>(quantile_ns(0.99)) / 1e3,
                static_cast<double>(quantile_ns(0.999)) / 1e3, static_cast<double>(max_ns()) / 1e3);
  return buf;
}

}  // namespace vmsim
