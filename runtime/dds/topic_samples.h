#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "runtime/dds/topics.h"
#include "runtime/model/arm_kinematics.h"
#include "runtime/sched/task.h"

namespace vmsim::dds {

/// Which topics to build and from which signals: the `dds` task's and the MCAP recording's keys.
struct SampleConfig {
  /// Keys of the periodic topics of kTopics (periodic_out); empty: every topic whose signals the bus has.
  std::vector<std::string> topics;
  std::vector<std::string> signals;              ///< globs for rt/vmsim/signals
  std::vector<std::string> references{"ref.*"};  ///< globs for rt/vmsim/references
  std::string model = "plant";                   ///< generated model for the description and tf geometry
  std::string scenario;                          ///< scenario name (description)
  double rate_hz = 100.0;                        ///< [Hz] the rate samples are built at (description)
};

/// Counters the status topic reports, from whoever sends the samples.
struct SampleCounters {
  std::uint64_t samples_dropped = 0;
};

/// The one mapping from bus signals to vmsim's topic samples (the IDL's C structs), for every
/// transport: the `dds` task writes them to DDS, the MCAP recording serialises the same samples.
///
/// connect() lays out a row: kHead header values (simulated time, tick, wall clocks), then the
/// bus values the enabled topics need. capture() fills a row in the loop (no allocation);
/// build() turns a row into samples off the loop, in the buffers prepare() allocated.
class TopicSamples {
 public:
  /// Row header: simulated time [s], base tick, CLOCK_REALTIME and CLOCK_MONOTONIC [ns] since
  /// start_clocks().
  static constexpr int kHead = 4;

  /// Throws std::invalid_argument for a topic key that is not a periodic output topic.
  explicit TopicSamples(SampleConfig config);
  ~TopicSamples();
  TopicSamples(const TopicSamples&) = delete;
  TopicSamples& operator=(const TopicSamples&) = delete;

  /// Lays out the row for this bus. A topic named in `topics` whose signals the bus lacks is an
  /// std::invalid_argument naming the signal; an automatic one is left out.
  void connect(const SignalBus& bus);
  /// Allocates the samples' buffers (non-RT); after connect().
  void prepare();
  /// The reference of the row's wall-clock columns (non-RT).
  void start_clocks() noexcept;

  /// Values per row.
  std::size_t row_size() const noexcept { return static_cast<std::size_t>(kHead) + ids_.size(); }
  /// This tick's row (RT: no allocation, no blocking). `row` has row_size() values.
  void capture(TaskIo& io, std::span<double> row) const noexcept;

  /// Every enabled topic's sample of one row, each handed to `sink(topic, sample)` (a pointer to
  /// Message<topic>) in the order of kTopics. Not RT-safe only in that it reads the status
  /// counters; it allocates nothing.
  using Sink = std::function<void(Topic, const void*)>;
  void build(std::span<const double> row, const SampleCounters& counters, const Sink& sink) noexcept;
  /// The static description (rt/vmsim/description), handed to `sink` (non-RT: allocates).
  void describe(const Sink& sink) const;

  /// The enabled periodic topics' keys (after connect()).
  const std::vector<std::string>& topics() const noexcept { return enabled_; }
  /// Whether a topic is built (after connect()).
  bool enabled(Topic t) const noexcept;
  /// The names of rt/vmsim/signals' and rt/vmsim/references' values, in order.
  const std::vector<std::string>& signal_names() const noexcept { return signal_names_; }
  const std::vector<std::string>& reference_names() const noexcept { return reference_names_; }
  /// Their units, in the same order.
  const std::vector<std::string>& signal_units() const noexcept { return signal_units_; }
  const std::vector<std::string>& reference_units() const noexcept { return reference_units_; }
  /// CLOCK_REALTIME at start_clocks() [ns] (source time stamps are this plus the row's column 2).
  std::int64_t realtime0_ns() const noexcept { return realtime0_ns_; }
  /// CLOCK_MONOTONIC at start_clocks() [ns] (the row's column 3 counts from it).
  std::int64_t mono0_ns() const noexcept { return mono0_ns_; }
  const SampleConfig& config() const noexcept { return config_; }

 private:
  struct Messages;
  int slot(const SignalBus& bus, const std::string& name, bool required_for_topic, bool& ok);

  SampleConfig config_;
  std::vector<std::string> enabled_;
  std::vector<SignalId> ids_;  // row[kHead + i] = bus value of ids_[i] (-1: NaN)
  // offsets of each topic's values in the row (-1: topic off)
  int joints_ = -1, odom_ = -1, hydraulics_ = -1, operator_ = -1, refs_ = -1, signals_ = -1;
  bool tf_ = false, arm_tf_ = false;
  std::array<bool, kNumTopics> on_{};  // per topic of kTopics: built
  std::vector<std::string> signal_names_, reference_names_, signal_units_, reference_units_;
  kinematics::ArmGeometry arm_;
  std::unique_ptr<Messages> msgs_;
  std::int64_t realtime0_ns_ = 0, mono0_ns_ = 0;
  // for the status topic
  double last_t_s_ = 0.0, last_wall_s_ = 0.0;
  std::uint64_t overruns_ = 0;
};

}  // namespace vmsim::dds
