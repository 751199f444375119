#pragma once

#include <pthread.h>
#include <semaphore.h>

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "runtime/core/spsc_ring.h"
#include "runtime/dds/domain.h"
#include "runtime/dds/topic_samples.h"
#include "runtime/sched/histogram.h"
#include "runtime/sched/task.h"

namespace vmsim::dds {

/// Configuration of the `dds` task: what to publish (SampleConfig) and how.
struct PublishConfig : SampleConfig {
  DomainOptions domain;
  std::size_t ring_rows = 256;  ///< samples the publisher thread may lag behind
  /// [ns] how long before a row is due the publisher thread stops sleeping and polls the ring
  /// (PollWindow) when the loop thread runs SCHED_FIFO or SCHED_RR; 0, or a SCHED_OTHER loop:
  /// it sleeps until the loop wakes it, adding a wake-up's latency.
  std::int64_t poll_lead_ns = 0;
};

/// Task kind `dds`, rate class `publish` (an observer: reads this tick's signals, writes none).
/// step() copies one row of signal values into a lock-free ring and wakes the publisher thread
/// with sem_post (a non-blocking futex wake); that thread builds the samples and writes them.
/// Beside a SCHED_FIFO loop the thread polls the ring around the time the next row is due
/// (`poll_lead_ns`), so a row leaves without waiting for the thread to be woken and step() makes
/// no futex call.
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
  /// "dds" in summary.json: rows, drops, samples written, write errors and the hand-over latency.
  void summarize(nlohmann::json& summary) const override;

  /// The topic keys being published (after connect()).
  const std::vector<std::string>& topics() const noexcept { return samples_.topics(); }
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
  void run() noexcept;
  void wait_until(std::int64_t mono_ns) noexcept;  // on wake_, at most until then (CLOCK_MONOTONIC)
  bool loop_preempts() const noexcept;             // the loop thread runs SCHED_FIFO or SCHED_RR
  void publish(std::span<const double> row) noexcept;

  PublishConfig config_;
  TopicSamples samples_;
  TopicSamples::Sink sink_;  // writes one sample to its topic's writer
  std::vector<double> row_;
  std::unique_ptr<SpscRing> ring_;
  std::unique_ptr<Writers> writers_;
  std::shared_ptr<Participant> pp_;
  sem_t wake_;
  std::atomic<bool> stop_{false}, paused_{false};
  std::thread thread_;
  bool dry_run_ = false;
  std::int64_t source_ts_ns_ = 0;  // of the row being published
  // Written by the publisher thread only, read after finish(): the hand-over latency, the batches
  // of rows it found polling or after being woken, and whether it polled.
  Histogram handover_;
  std::uint64_t rows_polled_ = 0, rows_woken_ = 0;
  bool polling_ = false;
  pthread_t loop_thread_{};  // set by the first step(), published by loop_thread_known_
  std::atomic<bool> loop_thread_known_{false};
  std::atomic<std::uint64_t> queued_{0}, dropped_{0}, written_{0}, write_errors_{0};
};

}  // namespace vmsim::dds
