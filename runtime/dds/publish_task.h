#pragma once

#include <semaphore.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "runtime/core/spsc_ring.h"
#include "runtime/dds/domain.h"
#include "runtime/dds/samples.h"
#include "runtime/dds/topics.h"
#include "runtime/model/arm_kinematics.h"
#include "runtime/sched/task.h"

namespace vmsim::dds {

/// Configuration of the `dds` task.
struct PublishConfig {
  DomainOptions domain;
  /// Keys of the periodic topics of kTopics (periodic_out); empty: every topic whose signals the bus has.
  std::vector<std::string> topics;
  std::vector<std::string> signals;              ///< globs for rt/vmsim/signals
  std::vector<std::string> references{"ref.*"};  ///< globs for rt/vmsim/references
  std::string model = "plant";                   ///< generated model for the description and tf geometry
  std::string scenario;                          ///< scenario name (description)
  double rate_hz = 100.0;                        ///< [Hz] publish rate
  std::size_t ring_rows = 256;                   ///< samples the publisher thread may lag behind
};

/// Task kind `dds`, rate class `publish` (an observer: reads this tick's signals, writes none).
/// step() copies one row of signal values into a lock-free ring and wakes the publisher thread
/// with sem_post (a non-blocking futex wake); that thread builds the samples and writes them.
/// step() never blocks and never allocates; a full ring drops the row and counts it.
class PublishTask final : public Task {
 public:
  explicit PublishTask(PublishConfig config);
  ~PublishTask() override;
  std::string_view name() const noexcept override { return "dds"; }
  bool observer() const noexcept override { return true; }
  /// Nothing to save: a resumed run publishes from the checkpoint's time on.
  bool save(StateWriter& w) const override {
    (void)w;
    return true;
  }
  void connect(const SignalBus& bus) override;
  void start() override;
  void step(TaskIo& io) noexcept override;
  void finish() noexcept override;

  /// The topic keys being published (after connect()).
  const std::vector<std::string>& topics() const noexcept { return enabled_; }
  /// Rows queued by step(), rows dropped (ring full), samples written, writes that failed.
  std::uint64_t queued() const noexcept { return queued_.load(std::memory_order_relaxed); }
  std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }
  std::uint64_t written() const noexcept { return written_.load(std::memory_order_relaxed); }
  std::uint64_t write_errors() const noexcept { return write_errors_.load(std::memory_order_relaxed); }
  /// Test hook: start() without DDS (rows are consumed and counted but not written).
  void set_dry_run(bool dry) noexcept { dry_run_ = dry; }
  /// Test hook: the publisher thread stops draining the ring (a stalled network / thread).
  void pause_publisher(bool paused) noexcept { paused_.store(paused); }

 private:
  struct Writers;
  struct Messages;
  void run() noexcept;
  void publish(std::span<const double> row) noexcept;
  int slot(const SignalBus& bus, const std::string& name, bool required_for_topic, bool& ok);

  PublishConfig config_;
  std::vector<std::string> enabled_;
  std::vector<SignalId> ids_;  // row[kHead + i] = bus value of ids_[i] (-1: NaN)
  std::vector<double> row_;
  // offsets of each topic's values in the row (-1: topic off)
  int joints_ = -1, odom_ = -1, hydraulics_ = -1, operator_ = -1, refs_ = -1, signals_ = -1;
  bool tf_ = false, clock_ = false, status_ = false, arm_tf_ = false;
  std::vector<std::string> signal_names_, reference_names_;
  kinematics::ArmGeometry arm_;
  std::unique_ptr<SpscRing> ring_;
  std::unique_ptr<Writers> writers_;
  std::unique_ptr<Messages> msgs_;
  std::shared_ptr<Participant> pp_;
  sem_t wake_;
  std::atomic<bool> stop_{false}, paused_{false};
  std::thread thread_;
  bool dry_run_ = false;
  std::int64_t realtime0_ns_ = 0, mono0_ns_ = 0;
  std::atomic<std::uint64_t> queued_{0}, dropped_{0}, written_{0}, write_errors_{0};
  // publisher-thread state for the status topic
  double last_t_s_ = 0.0, last_wall_s_ = 0.0;
  std::uint64_t overruns_ = 0;
};

/// Row header: simulated time [s], base tick, CLOCK_REALTIME and CLOCK_MONOTONIC [ns] since start().
inline constexpr int kHead = 4;

}  // namespace vmsim::dds
