#include "runtime/log/log_task.h"

#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace vmsim {

LogTask::LogTask(std::string name, std::string path, std::vector<std::string> patterns, Writing writing,
                 size_t ring_rows)
    : name_(std::move(name)),
      path_(std::move(path)),
      patterns_(std::move(patterns)),
      writing_(writing),
      ring_rows_(ring_rows) {}

LogTask::~LogTask() {
  finish();
  if (!closed_ && log_.is_open()) log_.flush();  // keeps .part: an unfinished run
}

void LogTask::connect(const SignalBus& bus) {
  ids_.clear();
  for (const auto& p : patterns_) {
    std::vector<SignalId> m;
    if (p == "*") {
      for (SignalId i = 0; i < bus.size(); ++i) m.push_back(i);
    } else {
      m = bus.match(p);
    }
    if (m.empty()) bus.require(p, "log '" + path_ + "'");  // throws with the closest names
    for (SignalId id : m) {
      bool dup = false;
      for (SignalId o : ids_) dup = dup || o == id;
      if (!dup) ids_.push_back(id);
    }
  }
  columns_.clear();
  columns_.push_back({"t", "s"});
  for (SignalId id : ids_) columns_.push_back({bus.name(id), bus.unit(id)});
  row_.assign(columns_.size(), 0.0);
}

void LogTask::start() {
  const auto dir = std::filesystem::path(path_).parent_path();
  if (!dir.empty()) std::filesystem::create_directories(dir);
  // A log of an earlier run must not stand beside this run's .part as if it were its result.
  std::filesystem::remove(path_);
  log_.open(path_, columns_);
  if (writing_ == Writing::kThreaded) {
    ring_ = std::make_unique<SpscRing>(ring_rows_, columns_.size());
    stop_writer_ = false;
    writer_ = std::thread([this] { writer_main(); });
  }
}

void LogTask::writer_main() {
  for (;;) {
    const bool stopping = stop_writer_.load(std::memory_order_acquire);
    bool any = false;
    for (auto r = ring_->front(); !r.empty(); r = ring_->front()) {
      log_.write_row(r);
      ring_->pop();
      written_.fetch_add(1, std::memory_order_relaxed);
      any = true;
    }
    if (stopping && ring_->size() == 0) break;
    if (!any) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  log_.flush();
}

void LogTask::step(TaskIo& io) noexcept {
  row_[0] = io.t_s();
  for (size_t i = 0; i < ids_.size(); ++i) row_[i + 1] = io.read(ids_[i]);
  if (writing_ == Writing::kDirect) {
    log_.write_row(row_);
    written_.fetch_add(1, std::memory_order_relaxed);
  } else if (!ring_->push(row_)) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
  }
}

void LogTask::flush() noexcept {
  if (writing_ == Writing::kDirect && log_.is_open()) log_.flush();
}

void LogTask::finish() noexcept {
  if (writer_.joinable()) {
    stop_writer_.store(true, std::memory_order_release);
    writer_.join();
  }
  if (log_.is_open()) log_.flush();
}

std::string LogTask::close_outputs(bool complete) {
  finish();
  closed_ = true;
  if (!log_.is_open()) return {};
  if (!complete) {
    log_.flush();
    return {};
  }
  try {
    log_.close();
  } catch (const std::exception& e) {
    return e.what();
  }
  complete_ = true;
  return {};
}

bool LogTask::save(StateWriter& w) const {
  (void)w;
  return true;
}

std::string LogTask::describe() const {
  return "  " + path_ + ": " + std::to_string(columns()) + " columns\n";
}

void LogTask::summarize(nlohmann::json& summary) const {
  summary["logs"].push_back({{"file", complete_ ? path_ : path_ + ".part"},
                             {"rows", rows()},
                             {"dropped_rows", dropped()},
                             {"complete", complete_}});
}

}  // namespace vmsim
