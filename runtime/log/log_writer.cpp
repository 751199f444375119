#include "runtime/log/log_writer.h"

#include <algorithm>
#include <chrono>

namespace vmsim {

LogWriter& LogWriter::shared() {
  static LogWriter w;
  return w;
}

LogWriter::~LogWriter() {
  std::jthread t;
  {
    std::lock_guard lock(m_);
    t = std::move(thread_);
  }
  // std::jthread asks its thread to stop and joins it.
}

void LogWriter::add(Drained* d) {
  std::lock_guard lock(m_);
  logs_.reserve(logs_.size() + 1);  // a failure below leaves the list as it was
  if (!thread_.joinable()) thread_ = std::jthread([this](std::stop_token st) { main(st); });
  logs_.push_back(d);
}

void LogWriter::remove(Drained* d) {
  std::jthread t;
  {
    std::lock_guard lock(m_);
    const auto it = std::find(logs_.begin(), logs_.end(), d);
    if (it == logs_.end()) return;
    d->drain();
    logs_.erase(it);
    // The last log: this thread ends (a log added meanwhile starts a new one).
    if (logs_.empty()) t = std::move(thread_);
  }
  // t's destructor asks its thread to stop (waking its wait) and joins it, outside the lock.
}

int LogWriter::threads() const {
  std::lock_guard lock(m_);
  return thread_.joinable() ? 1 : 0;
}

void LogWriter::main(std::stop_token stop) {
  std::unique_lock lock(m_);
  while (!stop.stop_requested()) {
    long rows = 0;
    for (Drained* d : logs_) rows += d->drain();
    if (rows == 0) {
      wake_.wait_for(lock, stop, std::chrono::milliseconds(2), [] { return false; });
    } else {
      // Let add() and remove() in between busy passes.
      lock.unlock();
      std::this_thread::yield();
      lock.lock();
    }
  }
}

}  // namespace vmsim
