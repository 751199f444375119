#include "runtime/scenario/replay_source.h"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace vmsim {
namespace {

constexpr const char* kNames[kOperatorChannels] = {"steering_wheel_angle_rad",
                                                   "throttle",
                                                   "brake",
                                                   "clutch",
                                                   "axis0",
                                                   "axis1",
                                                   "axis2",
                                                   "axis3",
                                                   "axis4",
                                                   "axis5",
                                                   "axis6",
                                                   "axis7",
                                                   "buttons",
                                                   "valid"};
constexpr const char* kUnits[kOperatorChannels] = {"rad", "1", "1", "1", "1", "1", "1",
                                                   "1",   "1", "1", "1", "1", "1", "1"};

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream is(line);
  while (std::getline(is, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

// "name [unit]" -> "name"
std::string column_name(const std::string& h) {
  const auto b = h.find(" [");
  return b == std::string::npos ? h : h.substr(0, b);
}

}  // namespace

const char* operator_channel_name(int i) noexcept { return kNames[i]; }
const char* operator_channel_unit(int i) noexcept { return kUnits[i]; }
int operator_channel_index(std::string_view name) noexcept {
  for (int i = 0; i < kOperatorChannels; ++i) {
    if (name == kNames[i]) return i;
  }
  return -1;
}

double get_operator_channel(const hal::OperatorInputs& in, int i) noexcept {
  switch (i) {
    case 0:
      return in.steering_wheel_angle_rad;
    case 1:
      return in.throttle;
    case 2:
      return in.brake;
    case 3:
      return in.clutch;
    case 12:
      return static_cast<double>(in.buttons);
    case 13:
      return in.valid ? 1.0 : 0.0;
    default:
      return in.axes[static_cast<size_t>(i - 4)];
  }
}

void set_operator_channel(hal::OperatorInputs& in, int i, double v) noexcept {
  switch (i) {
    case 0:
      in.steering_wheel_angle_rad = v;
      break;
    case 1:
      in.throttle = v;
      break;
    case 2:
      in.brake = v;
      break;
    case 3:
      in.clutch = v;
      break;
    case 12:
      in.buttons = v >= 0.0 && v < 4294967296.0 ? static_cast<std::uint32_t>(v) : 0U;
      break;
    case 13:
      in.valid = v != 0.0;
      break;
    default:
      in.axes[static_cast<size_t>(i - 4)] = v;
  }
}

ReplaySource::ReplaySource(const std::string& path, double offset_s) : path_(path), offset_s_(offset_s) {
  std::ifstream f(path);
  if (!f) throw std::runtime_error(path + ": cannot open the replay log");
  std::string line;
  if (!std::getline(f, line)) throw std::runtime_error(path + ":1: empty file, expected a CSV header");
  const auto header = split(line);
  int t_col = -1;
  std::vector<std::pair<size_t, int>> map;  // column -> channel
  for (size_t c = 0; c < header.size(); ++c) {
    std::string n = column_name(header[c]);
    if (n == "t") t_col = static_cast<int>(c);
    if (n.rfind("operator.", 0) == 0) n = n.substr(9);
    if (const int ch = operator_channel_index(n); ch >= 0) map.emplace_back(c, ch);
  }
  if (t_col < 0) throw std::runtime_error(path + ":1: no 't [s]' column in the header");
  if (map.empty()) {
    throw std::runtime_error(path +
                             ":1: no operator channel columns (operator.steering_wheel_angle_rad, "
                             "operator.throttle, ...) in the header");
  }
  bool has_valid = false;
  for (const auto& [c, ch] : map) has_valid = has_valid || ch == 13;
  long lineno = 1;
  while (std::getline(f, line)) {
    ++lineno;
    if (line.empty()) continue;
    const auto cells = split(line);
    if (cells.size() != header.size()) {
      throw std::runtime_error(path + ":" + std::to_string(lineno) + ": " + std::to_string(cells.size()) +
                               " values, the header has " + std::to_string(header.size()));
    }
    auto num = [&](size_t c) {
      char* end = nullptr;
      const double v = std::strtod(cells[c].c_str(), &end);
      if (cells[c].empty() || *end != '\0') {
        throw std::runtime_error(path + ":" + std::to_string(lineno) + ": column '" + header[c] +
                                 "': not a number: '" + cells[c] + "'");
      }
      return v;
    };
    const double t = num(static_cast<size_t>(t_col));
    if (!t_.empty() && !(t > t_.back())) {
      throw std::runtime_error(path + ":" + std::to_string(lineno) + ": time " +
                               cells[static_cast<size_t>(t_col)] + " s does not increase");
    }
    hal::OperatorInputs in;
    in.valid = true;
    for (const auto& [c, ch] : map) set_operator_channel(in, ch, num(c));
    if (!has_valid) in.valid = true;
    t_.push_back(t);
    rows_.push_back(in);
  }
  if (t_.empty()) throw std::runtime_error(path + ": no data rows");
}

bool ReplaySource::open() {
  status_.connected = true;
  cursor_ = 0;
  return true;
}

const hal::SourceStatus& ReplaySource::poll(double now_s, hal::OperatorInputs& out) noexcept {
  // A small tolerance so a row logged at t is seen at the tick of time t despite rounding.
  const double t = now_s + offset_s_ + 1e-9;
  if (cursor_ < t_.size() && t_[cursor_] > t) cursor_ = 0;
  while (cursor_ + 1 < t_.size() && t_[cursor_ + 1] <= t) ++cursor_;
  if (t_[cursor_] <= t) {
    out = rows_[cursor_];
    ++status_.frames;
  } else {
    out = hal::OperatorInputs{};  // before the first row: neutral, not valid
  }
  return status_;
}

std::unique_ptr<hal::OperatorSource> make_replay_source(const ConfigNode& config,
                                                        const BuildContext& context) {
  const ConfigNode file = config.at("file");
  std::filesystem::path p = file.as_string();
  if (p.is_relative() && !context.scenario_dir.empty()) p = std::filesystem::path(context.scenario_dir) / p;
  const double offset = config.number("offset_s", -1e9, 1e9, "s", 0.0);
  try {
    return std::make_unique<ReplaySource>(p.string(), offset);
  } catch (const std::runtime_error& e) {
    file.fail(e.what());
  }
}

}  // namespace vmsim
