#pragma once

#include <atomic>
#include <cstddef>
#include <span>
#include <vector>

namespace vmsim {

/// A single-producer single-consumer ring of fixed-width rows of doubles. The producer (the
/// real-time loop) never blocks and never allocates: push() fails when the ring is full.
class SpscRing {
 public:
  /// Allocates capacity rows of width values (non-RT).
  SpscRing(size_t capacity_rows, size_t width)
      : width_(width), cap_(capacity_rows), data_(capacity_rows * width) {}

  size_t width() const noexcept { return width_; }
  size_t capacity() const noexcept { return cap_; }

  /// Producer: copies one row in; false (nothing written) when full.
  bool push(std::span<const double> row) noexcept {
    const size_t h = head_.load(std::memory_order_relaxed);
    const size_t t = tail_.load(std::memory_order_acquire);
    if (h - t >= cap_) return false;
    double* dst = &data_[(h % cap_) * width_];
    for (size_t i = 0; i < width_; ++i) dst[i] = i < row.size() ? row[i] : 0.0;
    head_.store(h + 1, std::memory_order_release);
    return true;
  }
  /// Consumer: the oldest row, or an empty span when there is none; pop() releases it.
  std::span<const double> front() const noexcept {
    const size_t t = tail_.load(std::memory_order_relaxed);
    if (head_.load(std::memory_order_acquire) == t) return {};
    return {&data_[(t % cap_) * width_], width_};
  }
  void pop() noexcept { tail_.store(tail_.load(std::memory_order_relaxed) + 1, std::memory_order_release); }
  size_t size() const noexcept {
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
  }

 private:
  size_t width_, cap_;
  std::vector<double> data_;
  alignas(64) std::atomic<size_t> head_{0};
  alignas(64) std::atomic<size_t> tail_{0};
};

}  // namespace vmsim
