#include "hal/replay/replay_source.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "hal/mapping.h"
#include "runtime/core/config_node.h"

namespace vmsim::hal::replay {

namespace {

constexpr std::size_t kCols = kOperatorLogColumns.size();
constexpr int kColT = 0;
constexpr int kColButtons = kButtonsChannel + 1;
constexpr int kColValid = kValidChannel + 1;

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> cells;
  std::size_t start = 0;
  for (;;) {
    const auto comma = line.find(',', start);
    cells.push_back(trim(line.substr(start, comma == std::string::npos ? std::string::npos : comma - start)));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}

std::string num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

[[noreturn]] void fail(const std::string& path, int line, const std::string& what) {
  throw std::runtime_error(path + ":" + std::to_string(line) + ": " + what);
}

}  // namespace

void operator_log_row(double t_s, const OperatorInputs& in, std::span<double, kCols> row) noexcept {
  row[0] = t_s;
  for (std::size_t i = 0; i < kOperatorChannels.size(); ++i)
    row[i + 1] = operator_channel(in, static_cast<int>(i));
}

bool OperatorLog::has(int column) const noexcept {
  for (int c : columns)
    if (c == column) return true;
  return false;
}

OperatorLog load_operator_log(const std::string& path, const std::string& column_prefix) {
  check_input_file(path, kMaxReplayBytes, "recorded operator-input log");
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the operator-input log");
  return parse_operator_log(in, path, column_prefix);
}

OperatorLog parse_operator_log(std::istream& in, const std::string& path, const std::string& column_prefix) {
  OperatorLog log;
  log.path = path;
  std::string line;
  int lineno = 0;
  if (!std::getline(in, line)) fail(path, 1, "empty file: expected a header \"t [s],...\"");
  ++lineno;
  std::vector<bool> skip;          // columns of a wider log that are not operator inputs
  std::vector<std::string> names;  // as the file names them, for messages
  for (const auto& cell : split(line)) {
    const auto open = cell.find(" [");
    if (open == std::string::npos || cell.back() != ']')
      fail(path, lineno, "header cell \"" + cell + "\" is not \"name [unit]\"");
    std::string name = cell.substr(0, open);
    const std::string unit = cell.substr(open + 2, cell.size() - open - 3);
    names.push_back(name);
    if (!column_prefix.empty() && name != "t") {
      if (name.rfind(column_prefix, 0) != 0) {
        skip.push_back(true);
        log.columns.push_back(-1);
        continue;
      }
      name = name.substr(column_prefix.size());
    }
    skip.push_back(false);
    int found = -1;
    for (std::size_t i = 0; i < kCols; ++i)
      if (name == kOperatorLogColumns[i].name) found = static_cast<int>(i);
    if (found < 0) {
      std::string known;
      for (const auto& c : kOperatorLogColumns) known += (known.empty() ? "" : ", ") + std::string(c.name);
      fail(path, lineno, "unknown column \"" + name + "\" (known: " + known + ")");
    }
    if (unit != kOperatorLogColumns[static_cast<std::size_t>(found)].unit)
      fail(path, lineno,
           "column \"" + name + "\" has unit [" + unit + "], expected [" +
               kOperatorLogColumns[static_cast<std::size_t>(found)].unit + "]");
    if (log.has(found)) fail(path, lineno, "column \"" + name + "\" appears twice");
    log.columns.push_back(found);
  }
  if (!log.has(kColT)) fail(path, lineno, "no time column \"t [s]\"");
  if (!column_prefix.empty() && std::count(skip.begin(), skip.end(), false) < 2)
    fail(path, lineno,
         "no operator-input columns (" + column_prefix + "steering_wheel_angle_rad, " + column_prefix +
             "axis0, ...)");

  // The time column's cell in each row (the columns come in any order).
  const auto t_cell = static_cast<std::size_t>(std::find(log.columns.begin(), log.columns.end(), kColT) -
                                               log.columns.begin());
  while (std::getline(in, line)) {
    ++lineno;
    if (trim(line).empty()) continue;
    const auto cells = split(line);
    if (cells.size() != log.columns.size())
      fail(path, lineno,
           std::to_string(cells.size()) + " cells, the header has " + std::to_string(log.columns.size()));
    std::array<double, kCols> row{};
    row[kColValid] = 1.0;  // a log without a valid column is valid throughout
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (skip[i]) continue;
      const int col = log.columns[i];
      const std::string& name = names[i];
      char* end = nullptr;
      const double v = std::strtod(cells[i].c_str(), &end);
      if (cells[i].empty() || *end != '\0' || !std::isfinite(v))
        fail(path, lineno, "column \"" + name + "\": \"" + cells[i] + "\" is not a finite number");
      if (col == kColButtons && (v < 0.0 || v > 4294967295.0 || v != std::floor(v)))
        fail(path, lineno, "column \"buttons\": \"" + cells[i] + "\" is not a 32-bit unsigned integer");
      if (col == kColValid && v != 0.0 && v != 1.0)
        fail(path, lineno, "column \"valid\": \"" + cells[i] + "\" is neither 0 nor 1");
      if (col >= 1 && col <= kNumChannels) {
        const auto& ch = kOperatorChannels[static_cast<std::size_t>(col - 1)];
        if (v < ch.lo || v > ch.hi)
          fail(path, lineno,
               "column \"" + name + "\": \"" + cells[i] + "\" is outside the channel's range [" + num(ch.lo) +
                   ", " + num(ch.hi) + "] " + ch.unit);
      }
      row[static_cast<std::size_t>(col)] = v;
    }
    if (!log.t_s.empty() && !(row[kColT] > log.t_s.back()))
      fail(path, lineno,
           "column \"t\": " + cells[t_cell] + " does not increase (previous row " +
               std::to_string(log.t_s.back()) + ")");
    log.t_s.push_back(row[kColT]);
    log.values.insert(log.values.end(), row.begin(), row.end());
  }
  if (log.t_s.empty()) fail(path, lineno, "no data rows");
  std::erase(log.columns, -1);
  return log;
}

namespace {

OperatorLog load_located(const ReplayConfig& c) {
  try {
    return load_operator_log(c.path, c.column_prefix);
  } catch (const std::runtime_error& e) {
    if (c.where.empty()) throw;
    throw std::runtime_error(c.where + ": " + e.what());
  }
}

}  // namespace

ReplaySource::ReplaySource(ReplayConfig config) : ReplaySource(config, load_located(config)) {}

ReplaySource::ReplaySource(ReplayConfig config, OperatorLog log)
    : config_(std::move(config)), log_(std::move(log)) {
  for (int c : log_.columns) {
    if (c >= 1 && c <= 12) channels_.add(static_cast<Channel>(c - 1));
    if (c == kColButtons) channels_.buttons = 0xFFFFFFFFu;
  }
}

bool ReplaySource::open() {
  started_ = false;
  finished_ = false;
  cursor_ = 0;
  status_.connected = true;
  status_.fault = false;
  return true;
}

// A row logged at t is seen at the tick of time t despite rounding in the time arithmetic.
constexpr double kTimeTolerance_s = 1e-9;

const SourceStatus& ReplaySource::poll(double now_s, OperatorInputs& out) noexcept {
  const auto& t = log_.t_s;
  if (!started_) {
    started_ = true;
    start_now_s_ = now_s;
    start_log_s_ = config_.start_at_s > -1e299 ? config_.start_at_s : t.front();
  }
  double lt = start_log_s_ + (now_s - start_now_s_);
  const double span = t.back() - t.front();
  if (config_.loop && span > 0.0 && lt > t.back()) lt = t.front() + std::fmod(lt - t.front(), span);
  if (config_.hold_at_end && lt > t.back()) lt = t.back();
  if (lt > t.back() || lt < t.front() - kTimeTolerance_s) {
    set_neutral(out, channels_);
    out.valid = false;
    if (lt > t.back() && !finished_) {
      finished_ = true;
      status_.connected = false;
      status_.last_fault = "replay finished";
    }
    return status_;
  }
  if (cursor_ >= t.size() || t[cursor_] > lt) cursor_ = 0;  // time went back (loop or a new start)
  while (cursor_ + 1 < t.size() && t[cursor_ + 1] <= lt + kTimeTolerance_s) ++cursor_;
  const double* a = &log_.values[cursor_ * kCols];
  const double* b = cursor_ + 1 < t.size() ? &log_.values[(cursor_ + 1) * kCols] : a;
  // the time tolerance can put lt a rounding before t[cursor_]: no extrapolation
  const double w = (config_.interpolate && b != a)
                       ? std::clamp((lt - t[cursor_]) / (t[cursor_ + 1] - t[cursor_]), 0.0, 1.0)
                       : 0.0;
  if (a[kColValid] == 0.0) {
    set_neutral(out, channels_);
    out.valid = false;
  } else {
    for (int c = 0; c < kNumChannels; ++c) {
      if (channels_.has(static_cast<Channel>(c))) {
        // both rows are in the channel's range (checked at load); the interpolation can still
        // land a rounding outside it
        const auto& ch = kOperatorChannels[static_cast<std::size_t>(c)];
        channel_ref(out, static_cast<Channel>(c)) =
            std::clamp(a[c + 1] + w * (b[c + 1] - a[c + 1]), ch.lo, ch.hi);
      }
    }
    if (channels_.buttons) out.buttons = static_cast<std::uint32_t>(a[kColButtons]);
    out.valid = true;
  }
  ++status_.frames;
  return status_;
}

bool ReplaySource::save(StateWriter& w) const {
  w.u64(log_.t_s.size());
  w.boolean(started_);
  w.boolean(finished_);
  w.f64(start_now_s_);
  w.f64(start_log_s_);
  w.u64(cursor_);
  save_status(w, status_);
  return true;
}

void ReplaySource::restore(StateReader& r) {
  if (r.u64() != log_.t_s.size())
    throw CheckpointError("checkpoint: the replayed log " + log_.path + " has another number of rows now");
  started_ = r.boolean();
  finished_ = r.boolean();
  start_now_s_ = r.f64();
  start_log_s_ = r.f64();
  cursor_ = static_cast<std::size_t>(r.u64());
  restore_status(r, status_);
}

}  // namespace vmsim::hal::replay
