#include "runtime/log/log_task.h"

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "runtime/core/work_count.h"
#include "runtime/log/csv_log.h"
#include "runtime/log/part_file.h"

namespace vmsim {

LogTask::LogTask(std::string name, std::string path, std::vector<std::string> patterns, Writing writing,
                 size_t ring_rows)
    : LogTask(std::move(name), std::move(path), std::move(patterns), writing, [&] {
        Options o;
        o.ring_rows = ring_rows;
        return o;
      }()) {}

LogTask::LogTask(std::string name, std::string path, std::vector<std::string> patterns, Writing writing,
                 Options options)
    : name_(std::move(name)),
      path_(std::move(path)),
      patterns_(std::move(patterns)),
      writing_(writing),
      ring_rows_(options.ring_rows),
      log_(options.file ? std::move(options.file) : std::make_unique<CsvLog>()),
      flush_clock_(options.flush_clock != nullptr ? options.flush_clock : &coarse_clock_) {
  log_->set_flush_interval_ns(static_cast<std::int64_t>(options.flush_interval_s * 1e9));
}

LogTask::~LogTask() {
  finish();
  if (!closed_ && log_->is_open()) log_->keep_incomplete();  // keeps .part: an unfinished run
}

void LogTask::connect(const SignalBus& bus) {
  ids_.clear();
  std::vector<char> taken(static_cast<size_t>(bus.size()), 0);  // per signal: already a column
  for (const auto& p : patterns_) {
    std::vector<SignalId> m;
    if (p == "*") {
      for (SignalId i = 0; i < bus.size(); ++i) m.push_back(i);
    } else {
      m = bus.match(p);
    }
    if (m.empty()) bus.require(p, "log '" + path_ + "'");  // throws with the closest names
    count_lookup_steps(m.size());
    for (SignalId id : m) {
      if (taken[static_cast<size_t>(id)] != 0) continue;
      taken[static_cast<size_t>(id)] = 1;
      ids_.push_back(id);
    }
  }
  columns_.clear();
  columns_.push_back({"t", "s"});
  for (SignalId id : ids_) columns_.push_back({bus.name(id), bus.unit(id)});
  row_.assign(columns_.size(), 0.0);
}

void LogTask::start() {
  namespace fs = std::filesystem;
  const auto dir = fs::path(path_).parent_path();
  if (!dir.empty()) fs::create_directories(dir);
  std::error_code ec;
  if (fs::is_directory(path_, ec))
    throw std::runtime_error("log " + path_ + ": a folder of that name is in the way");
  // A log of an earlier run must not stand beside this run's .part as if it were its result.
  fs::remove(path_);
  log_->open(path_, columns_);
  log_->flush_if_due(flush_clock_->now_ns());  // the flush interval starts now
  write_failed_ = false;
  on_disk_ = 0;
  if (writing_ == Writing::kThreaded) {
    try {
      ring_ = std::make_unique<SpscRing>(ring_rows_, columns_.size());
      LogWriter::shared().add(this);
    } catch (const std::exception& e) {
      throw std::runtime_error("log " + path_ + ": cannot start its writer (a ring of " +
                               std::to_string(ring_rows_) + " rows x " + std::to_string(columns_.size()) +
                               " columns): " + e.what());
    }
    registered_ = true;
  }
}

long LogTask::drain() noexcept {
  long n = 0;
  for (auto r = ring_->front(); !r.empty(); r = ring_->front()) {
    log_->write_row(r);
    ring_->pop();
    ++n;
  }
  log_->flush_if_due(flush_clock_->now_ns());
  if (log_->failed()) write_failed_.store(true, std::memory_order_release);
  on_disk_.store(log_->rows_on_disk(), std::memory_order_relaxed);
  return n;
}

void LogTask::step(TaskIo& io) noexcept {
  if (write_failed_.load(std::memory_order_acquire)) {
    io.fail();
    return;
  }
  row_[0] = io.t_s();
  for (size_t i = 0; i < ids_.size(); ++i) row_[i + 1] = io.read(ids_[i]);
  if (writing_ == Writing::kDirect) {
    log_->write_row(row_);
    if (log_->flush_if_due(flush_clock_->now_ns()))
      on_disk_.store(log_->rows_on_disk(), std::memory_order_relaxed);
    if (log_->failed()) {
      write_failed_.store(true, std::memory_order_release);
      io.fail();
    }
  } else if (!ring_->push(row_)) {
    dropped_.fetch_add(1, std::memory_order_relaxed);
  }
}

std::string LogTask::failure() const {
  const std::string e = log_->error();
  return e.empty() ? "log " + path_ + " failed" : e;
}

void LogTask::flush() noexcept {
  if (writing_ == Writing::kDirect && log_->is_open()) {
    log_->flush();
    on_disk_.store(log_->rows_on_disk(), std::memory_order_relaxed);
  }
}

void LogTask::finish() noexcept {
  if (registered_) {
    LogWriter::shared().remove(this);  // writes the rows left in the ring
    registered_ = false;
  }
  if (log_->is_open()) log_->flush();
  on_disk_.store(log_->rows_on_disk(), std::memory_order_relaxed);
}

std::string LogTask::close_outputs(bool complete) {
  finish();
  closed_ = true;
  if (!log_->is_open()) return {};
  if (!complete) {
    log_->keep_incomplete();
    on_disk_.store(log_->rows_on_disk(), std::memory_order_relaxed);
    return {};
  }
  try {
    log_->close();
  } catch (const std::exception& e) {
    on_disk_.store(log_->rows_on_disk(), std::memory_order_relaxed);
    return e.what();
  }
  on_disk_.store(log_->rows_on_disk(), std::memory_order_relaxed);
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
  summary["logs"].push_back({{"file", complete_ ? path_ : part_path(path_)},
                             {"rows", rows()},
                             {"dropped_rows", dropped()},
                             {"complete", complete_}});
}

}  // namespace vmsim
