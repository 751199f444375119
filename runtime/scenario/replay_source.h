#pragma once

#include <memory>
#include <string>
#include <vector>

#include "hal/operator.h"
#include "runtime/scenario/registry.h"

namespace vmsim {

/// Operator inputs replayed from a CSV log that vmsim wrote (a `t [s]` column and `operator.<channel>`
/// columns, e.g. from `outputs.logs: [{signals: [operator.*]}]`). At time t it gives the last row at or
/// before t + offset (sample and hold, so a replayed run sees exactly the recorded values); after
/// the last row it holds it. The whole file is read by the constructor; poll() allocates nothing.
class ReplaySource final : public hal::OperatorSource {
 public:
  /// Throws std::runtime_error naming the file and line for a file that is not such a log.
  explicit ReplaySource(const std::string& path, double offset_s = 0.0);

  std::string_view name() const noexcept override { return "replay"; }
  bool open() override;
  const hal::SourceStatus& poll(double now_s, hal::OperatorInputs& out) noexcept override;
  const hal::SourceStatus& status() const noexcept override { return status_; }

  size_t rows() const noexcept { return t_.size(); }

 private:
  std::string path_;
  double offset_s_;
  std::vector<double> t_;
  std::vector<hal::OperatorInputs> rows_;
  size_t cursor_ = 0;
  hal::SourceStatus status_;
};

/// The `replay` source kind: keys `file` (relative to the scenario's folder) and `offset_s`.
std::unique_ptr<hal::OperatorSource> make_replay_source(const ConfigNode& config,
                                                        const BuildContext& context);

/// Operator channels by index: 0 steering_wheel_angle_rad, 1 throttle, 2 brake, 3 clutch,
/// 4..11 axis0..axis7, 12 buttons, 13 valid.
inline constexpr int kOperatorChannels = 14;
const char* operator_channel_name(int i) noexcept;
const char* operator_channel_unit(int i) noexcept;
/// Index of a channel by name, or -1.
int operator_channel_index(std::string_view name) noexcept;
double get_operator_channel(const hal::OperatorInputs& in, int i) noexcept;
void set_operator_channel(hal::OperatorInputs& in, int i, double v) noexcept;

}  // namespace vmsim
