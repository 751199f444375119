#pragma once

#include <array>
#include <cstddef>
#include <iosfwd>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "hal/operator.h"

/// Replay of a recorded operator-input log, and the log's format.
namespace vmsim::hal::replay {

/// One column of an operator-input log: the CSV header cell is "name [unit]" (runtime/log/csv_log.h).
struct LogColumn {
  const char* name;
  const char* unit;
};

/// The columns of an operator-input log, in the order the recorder writes them: "t [s]", then every
/// channel of kOperatorChannels in its order (buttons as the bit mask's integer, valid 1 or 0). A
/// replayed file needs "t [s]" and any subset of the others, in any order.
inline constexpr std::array<LogColumn, kOperatorChannels.size() + 1> kOperatorLogColumns = [] {
  std::array<LogColumn, kOperatorChannels.size() + 1> c{};
  c[0] = {"t", "s"};
  for (std::size_t i = 0; i < kOperatorChannels.size(); ++i)
    c[i + 1] = {kOperatorChannels[i].name, kOperatorChannels[i].unit};
  return c;
}();

/// Fills one log row (kOperatorLogColumns order) for time t_s; allocation-free, for the recorder.
void operator_log_row(double t_s, const OperatorInputs& in,
                      std::span<double, kOperatorLogColumns.size()> row) noexcept;

/// A loaded log: time column and the channels present.
struct OperatorLog {
  std::string path;
  std::vector<int> columns;    ///< index into kOperatorLogColumns of each file column
  std::vector<double> t_s;     ///< strictly increasing
  std::vector<double> values;  ///< row-major, rows x kOperatorLogColumns.size() (absent columns 0)
  bool has(int column) const noexcept;
};

/// Reads and checks a log. Throws std::runtime_error "PATH:LINE: ..." naming the column and the
/// value at fault: unknown column or unit, missing t, a row with too few or too many cells, a
/// non-numeric or non-finite cell, an analog value outside its channel's range (kOperatorChannels),
/// time not strictly increasing, buttons not a 32-bit integer, valid not 0 or 1, no rows.
OperatorLog load_operator_log(const std::string& path, const std::string& column_prefix = "");
/// The same from a stream (the log's text); `path` names it in the messages.
OperatorLog parse_operator_log(std::istream& in, const std::string& path,
                               const std::string& column_prefix = "");

struct ReplayConfig {
  std::string name = "replay";
  std::string path;
  /// [s] log time at the first poll: playback starts there (default: the first row's time).
  double start_at_s = -1e300;
  bool loop = false;         ///< start again at the end; otherwise neutral and not valid after it
  bool interpolate = true;   ///< linear between rows for the analog channels; else hold the previous row
  bool hold_at_end = false;  ///< after the last row (without loop): keep it instead of going neutral
  /// Non-empty: the log is a wider one (a run's signal log): only "t" and the columns named
  /// PREFIX<channel> are read ("operator." for vmsim run's operator.* signals), the others skipped.
  std::string column_prefix = "";
  /// Where the configuration names the file ("rig.yaml:4:25: sources[1].file"): the constructor's
  /// errors start with it. Empty: the errors name the log alone.
  std::string where = "";
};

/// Plays a log back by time: the first poll's now_s maps to start_at_s, later polls advance with
/// now_s. Buttons and valid hold the previous row's value. A file that does not load throws in
/// the constructor. After the end (without loop or hold_at_end): neutral, not valid, connected false.
class ReplaySource final : public OperatorSource {
 public:
  explicit ReplaySource(ReplayConfig config);
  /// Plays `log`, already loaded (config.path is not read again; save() and restore() still name it).
  ReplaySource(ReplayConfig config, OperatorLog log);
  std::string_view name() const noexcept override { return config_.name; }
  bool open() override;
  const SourceStatus& poll(double now_s, OperatorInputs& out) noexcept override;
  const SourceStatus& status() const noexcept override { return status_; }
  ChannelSet channels() const noexcept override { return channels_; }
  /// The playback position (the log itself is loaded again from the same file).
  bool save(StateWriter& w) const override;
  void restore(StateReader& r) override;
  bool finished() const noexcept { return finished_; }
  const OperatorLog& log() const noexcept { return log_; }

 private:
  ReplayConfig config_;
  OperatorLog log_;
  ChannelSet channels_;
  SourceStatus status_;
  bool started_ = false;
  bool finished_ = false;
  double start_now_s_ = 0.0;
  double start_log_s_ = 0.0;
  std::size_t cursor_ = 0;
};

}  // namespace vmsim::hal::replay
