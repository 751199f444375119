#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace vmsim {

/// A fixed-bin histogram of durations: 1 us bins up to 1 ms, 10 us bins up to 10 ms, one overflow
/// bin. Exact count, min, max and mean. Fixed size (no allocation), so it can be copied in a tick.
class Histogram {
 public:
  static constexpr int kFineBins = 1000;   ///< [1 us] 0 .. 1 ms
  static constexpr int kCoarseBins = 900;  ///< [10 us] 1 .. 10 ms
  static constexpr int kBins = kFineBins + kCoarseBins + 1;

  void record(std::int64_t ns) noexcept;
  void reset() noexcept { *this = Histogram{}; }

  std::uint64_t count() const noexcept { return count_; }
  /// [ns] smallest and largest recorded values (0 when empty).
  std::int64_t min_ns() const noexcept { return count_ ? min_ : 0; }
  std::int64_t max_ns() const noexcept { return count_ ? max_ : 0; }
  double mean_ns() const noexcept {
    return count_ ? static_cast<double>(sum_) / static_cast<double>(count_) : 0.0;
  }
  /// [ns] upper edge of the bin holding quantile q (0..1); max_ns() for the overflow bin.
  std::int64_t quantile_ns(double q) const noexcept;
  /// Values in bin i, and its [lower, upper) edges in ns.
  std::uint64_t bin(int i) const noexcept { return bins_[static_cast<size_t>(i)]; }
  static std::int64_t bin_lower_ns(int i) noexcept;
  static std::int64_t bin_upper_ns(int i) noexcept;
  /// Values at or above t_ns (bin resolution).
  std::uint64_t count_at_or_above(std::int64_t t_ns) const noexcept;

  /// "n=.. min .. mean .. p50 .. p99 .. p99.9 .. max .. us" (non-RT).
  std::string summary_us() const;

 private:
  std::array<std::uint64_t, kBins> bins_{};
  std::uint64_t count_ = 0;
  std::int64_t min_ = 0, max_ = 0, sum_ = 0;
};

}  // namespace vmsim
