#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

/// Frame pacing and the frame-time statistics of `vmsim-viewer --stats`. Plain C++ on times the
/// caller passes in (wall or virtual), so both are unit-tested without a clock.
namespace vmsim::viewer {

/// Paces a loop to a frame rate: after each frame, how long to sleep. A frame that ends late
/// restarts the schedule from its end (no burst of short frames to catch up).
class FramePacer {
 public:
  FramePacer(double fps, double start_s) : period_s_(1.0 / fps), next_s_(start_s) {}
  /// [s] sleep before the next frame, given the time now_s at the end of this one (>= 0).
  double sleep_s(double now_s) noexcept;
  double period_s() const noexcept { return period_s_; }

 private:
  double period_s_;
  double next_s_;
};

/// p50 / p95 / max of a set of durations.
struct Percentiles {
  double p50 = 0.0, p95 = 0.0, max = 0.0;
};

/// Frame intervals (start to start: what the user sees), the work per frame (start to the end of
/// the swap, sleep excluded) and the rate of samples received, over a run.
class FrameStats {
 public:
  /// Keeps the last `capacity` frames (preallocated: adding never allocates).
  explicit FrameStats(std::size_t capacity = 1 << 16);
  /// A frame that started at start_s and whose work ended at work_end_s.
  void frame(double start_s, double work_end_s);
  /// Samples received so far of all topics and of odometry (rt/odom, the plant's rate), at now_s.
  void samples(std::uint64_t total, std::uint64_t odometry, double now_s);
  std::uint64_t frames() const noexcept { return frames_; }
  /// [1/s] frames over the time from the first frame's start to the last's.
  double fps() const noexcept;
  /// [ms] over the kept frames.
  Percentiles interval_ms() const;
  Percentiles work_ms() const;
  /// [1/s] from the first call of samples() with samples to the last.
  double sample_rate_hz() const noexcept;
  double odometry_rate_hz() const noexcept;
  /// The report, one line each: frames and fps, interval and work percentiles, sample rates.
  std::string report() const;

 private:
  static Percentiles percentiles(std::vector<double> v);
  std::vector<double> interval_ms_, work_ms_;  // rings
  std::size_t next_ = 0, kept_ = 0;
  std::uint64_t frames_ = 0;
  double first_start_s_ = 0.0, last_start_s_ = 0.0;
  bool any_samples_ = false;
  double samples_t0_s_ = 0.0, samples_t1_s_ = 0.0;
  std::uint64_t total0_ = 0, total1_ = 0, odom0_ = 0, odom1_ = 0;
};

}  // namespace vmsim::viewer
