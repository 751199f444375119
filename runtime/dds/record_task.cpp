#include "runtime/dds/record_task.h"

#include <sched.h>
#include <time.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "runtime/dds/ros2msg_schemas.h"
#include "runtime/dds/topic_types.h"
#include "runtime/log/part_file.h"

namespace vmsim::dds {

namespace {

std::int64_t monotonic_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

/// The schema of an IDL type, from the table ros2_files.py generates from the IDL.
const Ros2Schema& schema_of(TopicType type) {
  const std::string_view dds_name = type_name(type);
  for (const Ros2Schema& s : kRos2Schemas) {
    if (s.dds_type == dds_name) return s;
  }
  throw std::logic_error("no ros2msg schema for " + std::string(dds_name));
}

/// A topic's ROS name: the DDS name without ROS 2's "rt" prefix ("rt/joint_states" -> "/joint_states").
std::string ros_name(const TopicInfo& t) { return std::string(t.name.substr(2)); }

std::uint64_t to_ns(double t_s) noexcept {
  return t_s <= 0.0 ? 0 : static_cast<std::uint64_t>(std::llround(t_s * 1e9));
}

std::string joined(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

}  // namespace

RecordTask::RecordTask(std::string name, RecordConfig config)
    : name_(std::move(name)), config_(std::move(config)), samples_(config_) {
  channel_of_.fill(-1);
}

RecordTask::~RecordTask() {
  finish();
  // an unfinished run: the file stays `.part`, readable up to its last chunk (McapWriter's destructor)
}

void RecordTask::connect(const SignalBus& bus) {
  samples_.connect(bus);
  row_.assign(samples_.row_size(), 0.0);
  channel_topics_.clear();
  for (const TopicInfo& t : kTopics) {
    if (samples_.enabled(t.id) || t.id == Topic::kDescription) channel_topics_.push_back(ros_name(t));
  }
}

void RecordTask::start() {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(config_.path).parent_path();
  if (!dir.empty()) fs::create_directories(dir);
  // A recording of an earlier run must not stand beside this run's .part as if it were its result.
  fs::remove(config_.path);
  McapWriter::Options o;
  o.compression = config_.compression;
  writer_.open(config_.path, o);
  samples_.start_clocks();
  samples_.prepare();
  std::array<int, kNumTopicTypes> schema_of_type{};
  schema_of_type.fill(-1);
  channel_of_.fill(-1);
  for (const TopicInfo& t : kTopics) {
    if (!samples_.enabled(t.id) && t.id != Topic::kDescription) continue;
    int& sid = schema_of_type[static_cast<std::size_t>(t.type)];
    if (sid < 0) {
      const Ros2Schema& s = schema_of(t.type);
      sid = writer_.add_schema(s.name, "ros2msg", s.text);
    }
    McapWriter::Metadata meta;
    // the names and units of the values (on DDS: in the description)
    if (t.id == Topic::kSignals) {
      meta["signal_names"] = joined(samples_.signal_names());
      meta["signal_units"] = joined(samples_.signal_units());
    }
    if (t.id == Topic::kReferences) {
      meta["signal_names"] = joined(samples_.reference_names());
      meta["signal_units"] = joined(samples_.reference_units());
    }
    channel_of_[static_cast<std::size_t>(t.id)] =
        writer_.add_channel(static_cast<std::uint16_t>(sid), ros_name(t), "cdr", meta);
  }
  sink_ = [this](Topic t, const void* sample) {
    const int ch = channel_of_[static_cast<std::size_t>(t)];
    if (ch < 0) return;
    writer_.write(static_cast<std::uint16_t>(ch), log_time_ns_, log_time_ns_,
                  cdr_.serialize(topic(t).type, sample));
  };
  log_time_ns_ = 0;
  samples_.describe(sink_);  // once, at t = 0 (on DDS: transient-local)
  ring_ = std::make_unique<SpscRing>(config_.ring_rows, row_.size());
  write_failed_ = false;
  rows_ = 0;
  dropped_ = 0;
  last_chunk_ns_ = monotonic_ns();
  LogWriter::shared().add(this);
  registered_ = true;
}

void RecordTask::step(TaskIo& io) noexcept {
  if (write_failed_.load(std::memory_order_acquire)) {
    io.fail();
    return;
  }
  samples_.capture(io, row_);
  while (!ring_->push(row_)) {
    if (!config_.lossless) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return;
    }
    sched_yield();  // SIL only: the writer thread is behind; wait for room rather than lose the row
  }
}

long RecordTask::drain() noexcept {
  long n = 0;
  for (auto r = ring_->front(); !r.empty(); r = ring_->front()) {
    log_time_ns_ = to_ns(r[0]);
    samples_.build(r, {dropped_.load(std::memory_order_relaxed)}, sink_);
    ring_->pop();
    rows_.fetch_add(1, std::memory_order_relaxed);
    ++n;
  }
  const std::int64_t now = monotonic_ns();
  if (static_cast<double>(now - last_chunk_ns_) >= config_.chunk_interval_s * 1e9) {
    writer_.close_chunk();
    last_chunk_ns_ = now;
  }
  if (writer_.failed()) write_failed_.store(true, std::memory_order_release);
  return n;
}

void RecordTask::finish() noexcept {
  if (registered_) {
    LogWriter::shared().remove(this);  // writes the rows left in the ring
    registered_ = false;
  }
}

std::string RecordTask::failure() const {
  const std::string e = writer_.error();
  return e.empty() ? "recording " + config_.path + " failed" : e;
}

std::string RecordTask::close_outputs(bool complete) {
  finish();
  if (closed_ || !writer_.is_open()) return {};
  closed_ = true;
  if (!complete) {
    writer_.close_chunk();  // keeps `.part`, readable up to here
    return {};
  }
  try {
    writer_.close();
  } catch (const std::exception& e) {
    return e.what();
  }
  complete_ = true;
  return {};
}

std::string RecordTask::describe() const {
  return "  " + config_.path + ": " + std::to_string(channel_topics_.size()) + " topics (" +
         joined(channel_topics_) + ")\n";
}

void RecordTask::summarize(nlohmann::json& summary) const {
  nlohmann::json messages = nlohmann::json::object();
  for (const TopicInfo& t : kTopics) {
    const int ch = channel_of_[static_cast<std::size_t>(t.id)];
    if (ch >= 0) messages[ros_name(t)] = writer_.channel_messages(static_cast<std::uint16_t>(ch));
  }
  summary["logs"].push_back({{"file", complete_ ? config_.path : part_path(config_.path)},
                             {"format", "mcap"},
                             {"rows", rows()},
                             {"dropped_rows", dropped()},
                             {"complete", complete_},
                             {"messages", messages}});
}

}  // namespace vmsim::dds
