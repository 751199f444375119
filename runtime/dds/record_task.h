#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/core/spsc_ring.h"
#include "runtime/dds/cdr.h"
#include "runtime/dds/topic_samples.h"
#include "runtime/log/log_writer.h"
#include "runtime/log/mcap_writer.h"
#include "runtime/sched/task.h"

namespace vmsim::dds {

/// Configuration of an `mcap` log: which topics and signals (SampleConfig) and how they are written.
struct RecordConfig : SampleConfig {
  std::string path;  ///< the .mcap file (written as `.part` until the run completes)
  McapWriter::Compression compression = McapWriter::Compression::kZstd;
  double chunk_interval_s = 0.5;  ///< [s] of wall time at most between two chunks in the file
  std::size_t ring_rows = 4096;   ///< rows the writer thread may lag behind the loop
  /// SIL: the loop waits for room in the ring (nothing is lost); real time: a full ring drops the
  /// row and counts it (the loop never waits).
  bool lossless = true;
};

/// Log kind `mcap`: a recording of the run as ROS 2 tools read it. Every topic the `dds` task
/// would publish (the same samples, serialised to exactly the bytes DDS sends: `cdr` messages with
/// `ros2msg` schemas), on its ROS name (`/joint_states`, `/tf`, `/vmsim/signals` ...), log and
/// publish time = simulated time; the description once at t = 0.
///
/// step() copies one row into a preallocated ring (no allocation, no system call); the process's
/// log writer thread builds the samples, serialises them and writes chunks (McapWriter), closing a
/// chunk at least every chunk_interval_s of wall time so that a crash loses at most that much.
class RecordTask final : public Task, private Drained {
 public:
  RecordTask(std::string name, RecordConfig config);
  ~RecordTask() override;

  std::string_view name() const noexcept override { return name_; }
  bool observer() const noexcept override { return true; }
  void connect(const SignalBus& bus) override;
  void start() override;
  void step(TaskIo& io) noexcept override;
  void finish() noexcept override;
  std::string failure() const override;
  /// Nothing to save: a resumed run records from the checkpoint's time on.
  bool save(StateWriter& w) const override {
    (void)w;
    return true;
  }
  /// Its file is its own; it serialises the samples itself, with no DDS participant.
  bool lockstep_safe() const override { return true; }
  /// "  PATH: N topics".
  std::string describe() const override;
  /// An entry of "logs": the file, rows, dropped rows, complete, format "mcap" and messages per topic.
  void summarize(nlohmann::json& summary) const override;
  std::string close_outputs(bool complete) override;

  /// The recorded topics' ROS names, in channel order (after connect()).
  const std::vector<std::string>& channels() const noexcept { return channel_topics_; }
  std::uint64_t rows() const noexcept { return rows_.load(); }
  std::uint64_t dropped() const noexcept { return dropped_.load(); }

 private:
  long drain() noexcept override;

  std::string name_;
  RecordConfig config_;
  TopicSamples samples_;
  std::vector<double> row_;
  std::unique_ptr<SpscRing> ring_;
  McapWriter writer_;
  CdrSerializer cdr_;
  TopicSamples::Sink sink_;
  std::array<int, kNumTopics> channel_of_{};  // topic -> MCAP channel id (-1: not recorded)
  std::vector<std::string> channel_topics_;
  std::uint64_t log_time_ns_ = 0;  // of the row being written
  std::int64_t last_chunk_ns_ = 0;
  bool registered_ = false, closed_ = false, complete_ = false;
  std::atomic<bool> write_failed_{false};
  std::atomic<std::uint64_t> rows_{0}, dropped_{0};
};

}  // namespace vmsim::dds
