#include "runtime/viewer/stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace vmsim::viewer {

double FramePacer::sleep_s(double now_s) noexcept {
  next_s_ += period_s_;
  if (next_s_ > now_s) return next_s_ - now_s;
  next_s_ = now_s;
  return 0.0;
}

FrameStats::FrameStats(std::size_t capacity)
    : interval_ms_(std::max<std::size_t>(capacity, 1)), work_ms_(interval_ms_.size()) {}

void FrameStats::frame(double start_s, double work_end_s) {
  if (frames_ > 0) {
    // The interval ending at this frame's start is the previous frame's (its work plus its sleep).
    interval_ms_[next_] = 1000.0 * (start_s - last_start_s_);
    next_ = (next_ + 1) % interval_ms_.size();
    kept_ = std::min(kept_ + 1, interval_ms_.size());
  } else {
    first_start_s_ = start_s;
  }
  work_ms_[frames_ % work_ms_.size()] = 1000.0 * (work_end_s - start_s);
  last_start_s_ = start_s;
  ++frames_;
}

void FrameStats::samples(std::uint64_t total, std::uint64_t odometry, double now_s) {
  if (total == 0) return;
  if (!any_samples_ || total < total1_) {  // the first, or counts restarted
    any_samples_ = true;
    samples_t0_s_ = now_s;
    total0_ = total;
    odom0_ = odometry;
  }
  samples_t1_s_ = now_s;
  total1_ = total;
  odom1_ = odometry;
}

double FrameStats::fps() const noexcept {
  const double span = last_start_s_ - first_start_s_;
  return frames_ > 1 && span > 0 ? static_cast<double>(frames_ - 1) / span : 0.0;
}

Percentiles FrameStats::percentiles(std::vector<double> v) {
  Percentiles p;
  if (v.empty()) return p;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) {
    return v[std::min(v.size() - 1,
                      static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1)];
  };
  p.p50 = at(0.50);
  p.p95 = at(0.95);
  p.max = v.back();
  return p;
}

Percentiles FrameStats::interval_ms() const {
  return percentiles({interval_ms_.begin(), interval_ms_.begin() + static_cast<std::ptrdiff_t>(kept_)});
}

Percentiles FrameStats::work_ms() const {
  const auto n = static_cast<std::ptrdiff_t>(std::min<std::uint64_t>(frames_, work_ms_.size()));
  return percentiles({work_ms_.begin(), work_ms_.begin() + n});
}

double FrameStats::sample_rate_hz() const noexcept {
  const double span = samples_t1_s_ - samples_t0_s_;
  return span > 0 ? static_cast<double>(total1_ - total0_) / span : 0.0;
}

double FrameStats::odometry_rate_hz() const noexcept {
  const double span = samples_t1_s_ - samples_t0_s_;
  return span > 0 ? static_cast<double>(odom1_ - odom0_) / span : 0.0;
}

std::string FrameStats::report() const {
  const Percentiles i = interval_ms(), w = work_ms();
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "frames %llu, %.1f frames/s\n"
                "frame interval ms: p50 %.1f, p95 %.1f, max %.1f\n"
                "work per frame ms: p50 %.1f, p95 %.1f, max %.1f\n"
                "samples received: %.0f /s, odometry %.1f /s\n",
                static_cast<unsigned long long>(frames_), fps(), i.p50, i.p95, i.max, w.p50, w.p95, w.max,
                sample_rate_hz(), odometry_rate_hz());
  return buf;
}

}  // namespace vmsim::viewer
