#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <thread>

#include "hal/operator.h"
#include "runtime/dds/domain.h"
#include "runtime/sched/task.h"

/// Commands into the simulator over DDS: external automation (steering, speed) and operator inputs
/// from another PC. A reader thread takes the samples, rejects (and counts) non-finite and
/// out-of-range ones and keeps the latest in a seqlock slot; the real-time side only reads that
/// slot (never blocks, never allocates). Staleness is judged in the reading task's time base.
namespace vmsim::dds {

/// Process-wide counters of all command readers (rt/vmsim/status).
struct CommandTotals {
  std::atomic<std::uint64_t> received{0};  ///< accepted samples
  std::atomic<std::uint64_t> rejected{0};  ///< non-finite or out-of-range samples
  std::atomic<std::uint64_t> stale{0};     ///< fresh -> stale transitions (the fallback took over)
  std::atomic<int> stale_now{0};           ///< command streams stale at the moment
};
CommandTotals& command_totals() noexcept;

/// Width of a command in doubles (the operator's 14 channels plus the sender's sequence number).
inline constexpr std::size_t kCommandWidth = 15;
using CommandValues = std::array<double, kCommandWidth>;

/// Single-writer, many-reader latest value; readers never block (a torn read is retried a few
/// times, then the caller keeps what it had).
class LatestSlot {
 public:
  /// Writer (one thread).
  void store(const CommandValues& v) noexcept;
  /// Reader: copies the latest value into `out` and returns how many values were stored so far
  /// (0: none yet; `out` untouched). A write in progress for every retry also leaves `out` untouched
  /// and returns the count of the value it last read.
  std::uint64_t load(CommandValues& out, std::uint64_t known_count) const noexcept;

 private:
  std::atomic<std::uint64_t> seq_{0};  // odd while a write is in progress
  std::atomic<std::uint64_t> count_{0};
  std::array<std::atomic<double>, kCommandWidth> v_{};
};

/// Ranges a command must lie in ([A] defaults: the plant's steering ratio 20 times its 0.68 rad
/// road-wheel limit is 13.6 rad; speeds of a road-maintenance truck).
struct CommandLimits {
  double max_steering_wheel_angle_rad = 15.0;
  double min_speed_mps = -5.0;
  double max_speed_mps = 30.0;
};

/// The kind of command a reader takes.
enum class CommandKind {
  kAutomation,  ///< vmsim::msg::dds_::AutomationCommand_: 0 steering [rad], 1 speed [m/s], 14 sequence
  kOperator     ///< vmsim::msg::dds_::OperatorInputs_: channels 0..13 as hal::kOperatorChannels, 14 sequence
};
/// Checks a sample and converts it; false (rejected) for a non-finite or out-of-range value.
bool accept_command(CommandKind kind, const void* sample, const CommandLimits& limits,
                    CommandValues& out) noexcept;

/// Scenario keys shared by command readers: domain keys, `topic`, `deadline_s` and the limits.
struct CommandConfig {
  DomainOptions domain;
  std::string topic;
  double deadline_s = 0.2;  ///< [s] a command older than this is stale
  CommandLimits limits;
};

/// A reader thread on one command topic.
class CommandReader {
 public:
  CommandReader(CommandKind kind, CommandConfig config);
  ~CommandReader();
  CommandReader(const CommandReader&) = delete;
  CommandReader& operator=(const CommandReader&) = delete;

  /// Joins the domain, creates the reader and starts the thread (non-RT; throws on DDS errors).
  void start();
  /// Stops and joins the thread, deletes the reader (non-RT).
  void stop() noexcept;
  /// RT: the latest accepted command (see LatestSlot::load).
  std::uint64_t latest(CommandValues& out, std::uint64_t known_count) const noexcept {
    return slot_.load(out, known_count);
  }
  std::uint64_t received() const noexcept { return received_.load(std::memory_order_relaxed); }
  std::uint64_t rejected() const noexcept { return rejected_.load(std::memory_order_relaxed); }
  const CommandConfig& config() const noexcept { return config_; }

  /// For tests without a network: as if a sample had arrived (the same checks and counters).
  void inject(const void* sample) noexcept;

 private:
  void run() noexcept;
  CommandKind kind_;
  CommandConfig config_;
  LatestSlot slot_;
  std::atomic<std::uint64_t> received_{0}, rejected_{0};
  std::shared_ptr<Participant> pp_;
  dds_entity_t reader_ = 0, waitset_ = 0, guard_ = 0;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

/// Freshness of a command stream in the time base of its user: fresh while the last new sample
/// is at most deadline_s old.
class Freshness {
 public:
  explicit Freshness(double deadline_s) noexcept : deadline_s_(deadline_s) {}
  /// `count` from LatestSlot::load at time now_s; true when fresh.
  bool update(std::uint64_t count, double now_s) noexcept;
  bool fresh() const noexcept { return !stale_; }
  /// [s] age of the latest command at the last update (-1: none yet).
  double age_s() const noexcept { return last_count_ > 0 ? age_s_ : -1.0; }
  std::uint64_t stale_transitions() const noexcept { return transitions_; }

 private:
  double deadline_s_;
  std::uint64_t last_count_ = 0;
  double last_rx_s_ = -std::numeric_limits<double>::infinity();
  double age_s_ = 0.0;
  bool stale_ = true;
  bool ever_fresh_ = false;
  std::uint64_t transitions_ = 0;
};

/// What the `external` automation does when its command is stale.
enum class Fallback {
  kHold,  ///< keep the last command's steering and speed
  kStop,  ///< keep the steering, speed 0
  kZero   ///< steering 0, speed 0
};

/// Automation mode `external`: writes `automation.steering_wheel_angle_rad` [rad] and
/// `automation.speed_mps` [m/s] from the latest command on rt/vmsim/automation_cmd, the fallback
/// when it is stale, `automation.command_fresh` [1] (1 fresh, 0 fallback) and
/// `automation.command_age_s` [s] (age of the latest command, -1 before the first).
class ExternalAutomation final : public Task {
 public:
  ExternalAutomation(CommandConfig config, Fallback fallback);
  std::string_view name() const noexcept override { return "automation"; }
  void declare(SignalBus& bus) override;
  void connect(const SignalBus& bus) override { (void)bus; }
  void start() override { reader_.start(); }
  void step(TaskIo& io) noexcept override;
  void finish() noexcept override { reader_.stop(); }
  std::string save_refusal() const override {
    return "the external automation's commands come from a DDS peer, which cannot be rewound";
  }
  /// "automation_commands": the topic, commands accepted and rejected (non-finite or out of
  /// range), stale transitions, and whether the stream was fresh at the end.
  void summarize(nlohmann::json& summary) const override;

  CommandReader& reader() noexcept { return reader_; }
  const Freshness& freshness() const noexcept { return fresh_; }

 private:
  CommandReader reader_;
  Fallback fallback_;
  Freshness fresh_;
  CommandValues cmd_{};
  std::uint64_t count_ = 0;
  double steer_ = 0.0, speed_ = 0.0;  // the last fresh command
  SignalId steer_id_ = -1, speed_id_ = -1, fresh_id_ = -1, age_id_ = -1;
};

/// Operator source kind `dds`: operator inputs from rt/vmsim/operator_cmd (another PC). Neutral
/// (valid false) while the stream is stale.
class DdsOperatorSource final : public hal::OperatorSource {
 public:
  explicit DdsOperatorSource(CommandConfig config, std::string name = "dds");
  std::string_view name() const noexcept override { return name_; }
  bool open() override;
  const hal::SourceStatus& poll(double now_s, hal::OperatorInputs& out) noexcept override;
  const hal::SourceStatus& status() const noexcept override { return status_; }
  void close() noexcept override { reader_.stop(); }

  CommandReader& reader() noexcept { return reader_; }

 private:
  std::string name_;
  CommandReader reader_;
  Freshness fresh_;
  CommandValues cmd_{};
  std::uint64_t count_ = 0;
  hal::SourceStatus status_;
};

}  // namespace vmsim::dds
