#pragma once

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

/// The viewer's data model: the latest value and a short history of every named signal received,
/// plus the run status. Plain C++ (no SDL, no DDS), so it is unit-tested on its own. The feed
/// (DDS) writes into it on the render thread; the scene and the plots read from it.
namespace vmsim::viewer {

/// A fixed-capacity ring of (time, value) samples, oldest first.
class History {
 public:
  explicit History(std::size_t capacity = 3000);
  void push(double t_s, double value);
  void clear() noexcept;
  std::size_t size() const noexcept { return size_; }
  std::size_t capacity() const noexcept { return t_.size(); }
  /// Sample i, 0 = oldest.
  double t(std::size_t i) const noexcept { return t_[index(i)]; }
  double v(std::size_t i) const noexcept { return v_[index(i)]; }
  /// The first sample index with t(i) >= t_s (size() when none); times are non-decreasing.
  std::size_t lower_bound(double t_s) const noexcept;

 private:
  std::size_t index(std::size_t i) const noexcept { return (head_ + t_.size() - size_ + i) % t_.size(); }
  std::vector<double> t_, v_;
  std::size_t head_ = 0, size_ = 0;
};

/// One named signal: its latest value and its history.
struct Channel {
  double t_s = 0.0;    ///< [s] simulation time of the latest value
  double value = 0.0;  ///< latest value
  History history;
};

/// The run's health as the simulator reports it (rt/vmsim/status).
struct RunStatus {
  bool received = false;  ///< at least one status sample since the last (re)start
  double sim_time_s = 0.0;
  double real_time_factor = 0.0;
  std::uint64_t overruns = 0;
  std::uint64_t samples_dropped = 0;
  std::uint32_t faults = 0;
  std::string last_fault;
  std::string scenario;
};

/// Latest values, histories and status. Time is the simulation's; wall time (for "is anything
/// arriving?") is passed in by the caller, so tests use virtual time.
class ViewerModel {
 public:
  /// history_s: seconds of history kept per signal at rate_hz samples per second.
  explicit ViewerModel(double history_s = 30.0, double rate_hz = 100.0);

  /// A sample of `stream` (one per topic, 0 .. kStreams - 1) arrived at wall time wall_s carrying
  /// simulation time t_s. When a stream's time jumps back by more than restart_jump_s (the
  /// simulator was restarted), every history is cleared first. Streams are compared only with
  /// themselves: a frame takes one topic's samples after the other's, so their times interleave.
  void begin_sample(double t_s, double wall_s, int stream = 0);
  static constexpr int kStreams = 8;
  /// Sets a signal's latest value at the time of the last begin_sample() (the sample's time, which
  /// may be older than time_s() when several topics' samples are taken in one frame).
  void set(std::string_view name, double value);
  /// Sets a value the viewer derives (view.*) at the newest sample time.
  void set_derived(std::string_view name, double value);
  /// Latest value, or `fallback` when the signal never arrived.
  double get(std::string_view name, double fallback = 0.0) const;
  bool has(std::string_view name) const;
  /// The channel, or nullptr.
  const Channel* channel(std::string_view name) const;
  /// Names of every signal received, sorted.
  std::vector<std::string> names() const;

  RunStatus& status() noexcept { return status_; }
  const RunStatus& status() const noexcept { return status_; }

  /// Simulation time of the newest sample.
  double time_s() const noexcept { return t_s_; }
  /// True when a sample arrived within timeout_s before wall_s.
  bool receiving(double wall_s, double timeout_s = 1.0) const noexcept;
  /// Wall seconds since the last sample (infinity when none ever came).
  double silence_s(double wall_s) const noexcept;
  std::uint64_t samples() const noexcept { return samples_; }
  /// Samples of one stream since the start (not reset by clear()).
  std::uint64_t stream_samples(int stream) const noexcept {
    return stream_samples_[static_cast<std::size_t>(std::clamp(stream, 0, kStreams - 1))];
  }
  /// How often the simulation time jumped back (simulator restarts seen).
  std::uint64_t restarts() const noexcept { return restarts_; }

  /// Forget everything (as after a restart).
  void clear();

  static constexpr double restart_jump_s = 0.5;

 private:
  std::size_t history_capacity_;
  std::map<std::string, Channel, std::less<>> channels_;
  RunStatus status_;
  double t_s_ = 0.0;         // newest sample time
  double sample_t_s_ = 0.0;  // time of the sample being set
  double last_wall_s_ = -1.0;
  bool any_ = false;
  std::uint64_t samples_ = 0;
  std::uint64_t restarts_ = 0;
  std::array<double, kStreams> stream_t_s_;  // last time per stream, NaN: none yet
  std::array<std::uint64_t, kStreams> stream_samples_{};
};

}  // namespace vmsim::viewer
