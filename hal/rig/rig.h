#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "hal/can/can_source.h"
#include "hal/evdev/evdev_source.h"
#include "hal/feedback.h"
#include "hal/operator.h"
#include "hal/replay/replay_source.h"
#include "runtime/core/config_node.h"
#include "runtime/core/schema.h"

/// A rig: the operator devices of one simulator set-up, configured from a YAML file, combined
/// into one OperatorSource for the runtime.
namespace vmsim::hal {

/// One configured source: which backend, with its settings.
using SourceConfig = std::variant<evdev::EvdevSourceConfig, can::CanSourceConfig, replay::ReplayConfig>;

struct RigConfig {
  std::string path;  ///< the file it came from ("" when built in code)
  std::vector<SourceConfig> sources;
  SteeringFeel steering_feel;  ///< for steering_torque_command()
};

/// Reads a rig config (format in docs/hal.md), checked against rig_file_schema() and the schema of
/// each source's type. Throws ConfigError (a std::runtime_error) "FILE:LINE:COLUMN: KEY: message"
/// naming the value at fault: unknown keys (with the closest known one), wrong types, values out
/// of range, unknown axis/button names, two sources feeding one channel or button bit; and
/// std::runtime_error when the file cannot be read. Relative replay paths are taken from the
/// config file's folder.
RigConfig load_rig_config(const std::string& path);
/// The same from YAML text; `origin` names it in messages; relative paths from `base_dir`.
RigConfig parse_rig_config(const std::string& yaml_text, const std::string& origin,
                           const std::string& base_dir = ".");

/// One type of source in a rig file: the keys of a `sources[]` item of that `type` (and, for CAN,
/// `protocol`), and the reader that turns such an item into its SourceConfig.
struct RigSourceType {
  std::string name;                    ///< evdev, can-j1939, can-generic, replay (`vmsim schema NAME`)
  std::string type;                    ///< the item's `type:`
  std::vector<std::string> protocols;  ///< CAN: the `protocol:` values it covers; the first is the default
  std::string description;
  Schema schema;
  /// Reads an item bound to `schema`; relative paths from `base_dir`. Throws ConfigError.
  std::function<SourceConfig(const ConfigNode& item, const std::string& base_dir)> read;
};
/// The category of the source types in the registry, for `vmsim schema rig-source/evdev`.
inline constexpr const char* kRigSourceCategory = "rig-source";
/// The rig file's top-level keys; each `sources[]` item has `name` and `type`, its other keys are
/// those of its type in rig_source_types().
const Schema& rig_file_schema();
/// The source types, in the order the docs list them.
const std::vector<RigSourceType>& rig_source_types();

/// Builds one source (throws std::invalid_argument / std::runtime_error on a bad config or log).
std::unique_ptr<OperatorSource> make_source(const SourceConfig& config);
/// The name of a configured source.
const std::string& source_name(const SourceConfig& config) noexcept;

/// Several sources as one. Each channel and button bit comes from the one source that provides
/// it; a source that is not valid contributes neutral. `valid` is true only when every source
/// is valid. Allocates only in the constructor.
class Rig final : public OperatorSource {
 public:
  /// Throws std::invalid_argument when two sources provide the same channel or button bit. With
  /// a steering feel, apply_feedback() synthesises the wheel torque from the polled wheel angle
  /// and rate plus the feedback's automation torque (steering_torque_command()).
  explicit Rig(std::vector<std::unique_ptr<OperatorSource>> sources,
               std::optional<SteeringFeel> steering_feel = std::nullopt);
  std::string_view name() const noexcept override { return "rig"; }
  /// Opens every source; true when all opened (the others keep trying on their own). When one
  /// does not, status().last_fault names each that did not and why, until the first poll.
  bool open() override;
  const SourceStatus& poll(double now_s, OperatorInputs& out) noexcept override;
  /// Forwards fb to every source; with a steering feel, steering_torque becomes fb.steering_torque
  /// plus the centring, damping and automation torque, normalised to the device's full force.
  void apply_feedback(const OperatorFeedback& fb) noexcept override;
  /// Connected: all; fault: any; counters: sums; last_fault: of the first source with a fault.
  const SourceStatus& status() const noexcept override { return status_; }
  void close() noexcept override;
  ChannelSet channels() const noexcept override { return channels_; }
  /// The signals every source observes, source after source (a simulated human inside a rig
  /// sees what it would see on its own).
  std::vector<std::string> observed_signals() const override;
  /// Hands each source its part of `values`, in the order of observed_signals(). RT-safe.
  void observe(const double* values) noexcept override;
  /// Every source's state (refused when one of them cannot save it, as a device cannot).
  bool save(StateWriter& w) const override;
  void restore(StateReader& r) override;

  std::size_t size() const noexcept { return sources_.size(); }
  OperatorSource& source(std::size_t i) noexcept { return *sources_[i]; }

 private:
  std::vector<std::unique_ptr<OperatorSource>> sources_;
  std::vector<std::size_t> observed_counts_;  // signals each source observes (asked at construction)
  ChannelSet channels_;
  SourceStatus status_;
  std::optional<SteeringFeel> feel_;
  WheelRateEstimator wheel_rate_;
  double wheel_angle_rad_ = 0.0, wheel_rate_radps_ = 0.0;  // as last polled (0 when not valid)
  std::string open_fault_;  // what open() found, for status().last_fault (set only in open())
};

/// All sources of a config as one Rig.
std::unique_ptr<Rig> make_rig(const RigConfig& config);

}  // namespace vmsim::hal
