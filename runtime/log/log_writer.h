#pragma once

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <stop_token>
#include <thread>
#include <vector>

namespace vmsim {

/// Something the log writer drains: it moves rows from a ring to a file (the writer's thread).
class Drained {
 public:
  virtual ~Drained() = default;
  /// Writes the rows waiting; returns how many. Called with the writer's lock held, from one
  /// thread at a time.
  virtual long drain() noexcept = 0;
};

/// The one writer thread of every threaded log in the process: it drains each registered log's
/// ring in turn, and sleeps 2 ms when all were empty. Started with the first log, stopped with
/// the last, so a run with many logs has one writer thread, not one per log.
class LogWriter {
 public:
  /// The process's writer.
  static LogWriter& shared();

  /// Registers a log (non-RT); starts the thread if it is the first.
  void add(Drained* d);
  /// Drains the log's rows, unregisters it and stops the thread if it was the last (non-RT).
  void remove(Drained* d);
  /// Threads running now (0 or 1): for tests.
  int threads() const;

  ~LogWriter();

 private:
  LogWriter() = default;
  void main(std::stop_token stop);

  mutable std::mutex m_;
  std::condition_variable_any wake_;
  std::vector<Drained*> logs_;
  std::jthread thread_;
};

}  // namespace vmsim
