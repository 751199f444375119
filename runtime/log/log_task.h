#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <vector>

#include "runtime/core/spsc_ring.h"
#include "runtime/log/log_writer.h"
#include "runtime/log/row_file.h"
#include "runtime/sched/clock.h"
#include "runtime/sched/task.h"

namespace vmsim {

/// Logs bus signals to a file (an observer task: it sees each tick's values after the latch): a
/// CSV file (CsvLog) unless another RowFile is given (MatLog). The first column is `t [s]`; every
/// signal keeps its unit. Rows are written to `FILE.part`, renamed to FILE only by a completed or
/// stopped run; a failed run leaves the flushed `.part`.
///
/// Two ways to write: `kDirect` writes rows from the loop (SIL: lossless, deterministic);
/// `kThreaded` pushes them into a preallocated ring that the process's one writer thread drains
/// (LogWriter), so the real-time loop never waits for the disk (a full ring drops the row and
/// counts it).
///
/// A file that writes as it goes (CSV) is flushed at least every `flush_interval_s` of wall time
/// (read on a coarse monotonic clock, a few ns): by the loop after a row in direct writing, by
/// the writer thread (which wakes every 2 ms) in threaded writing. A crash (SIGKILL, a power cut)
/// therefore loses at most the rows of the last flush interval, plus in threaded writing the rows
/// still in the ring; what is in the `.part` file is whole rows (CsvLog).
///
/// A write error (a full disk, a file-size limit) fails the run at the next tick of the log (in
/// threaded writing: at the next tick after the writer met it); failure() names the file, its
/// folder and the cause, and rows() counts only the rows that reached the file.
class LogTask final : public Task, private Drained {
 public:
  enum class Writing { kDirect, kThreaded };

  struct Options {
    size_t ring_rows = 16384;       ///< threaded writing: the ring's rows
    double flush_interval_s = 0.5;  ///< [s] wall time between flushes at the most
    Clock* flush_clock = nullptr;   ///< the clock of the flush interval; nullptr: CoarseMonotonicClock
    std::unique_ptr<RowFile> file;  ///< the format; nullptr: CSV
  };

  /// `name` is the task's name ("log", "log2" ...); `patterns` are signal names or shell globs
  /// ("operator.*", "joint_*_rad"); "*" logs everything.
  LogTask(std::string name, std::string path, std::vector<std::string> patterns, Writing writing,
          size_t ring_rows = 16384);
  LogTask(std::string name, std::string path, std::vector<std::string> patterns, Writing writing,
          Options options);
  ~LogTask() override;

  std::string_view name() const noexcept override { return name_; }
  void connect(const SignalBus& bus) override;
  void start() override;
  void step(TaskIo& io) noexcept override;
  void finish() noexcept override;
  /// The write error that failed the run.
  std::string failure() const override;
  bool observer() const noexcept override { return true; }
  /// Nothing to save: which ticks log a row follows from the tick count; a resumed run writes a
  /// new file with the rows from the checkpoint's time on.
  bool save(StateWriter& w) const override;
  /// Its file is its own (a threaded log shares the process's writer thread, as a run's logs do).
  bool lockstep_safe() const override { return true; }
  /// "  PATH: N columns".
  std::string describe() const override;
  /// An entry of "logs": the file as it ended, rows, dropped rows, complete.
  void summarize(nlohmann::json& summary) const override;

  /// Ends the log: rename to the final path when `complete`, else flush and keep `.part`.
  /// Returns an error message, or empty. Call after the run (finish() only stops the thread).
  std::string close_outputs(bool complete) override;

  /// Between ticks, direct writing (SIL): pushes the rows written so far to the file (`.part`
  /// while the run goes), so that a reader sees them. Threaded writing: nothing (its thread flushes).
  void flush() noexcept;
  /// The file being written: `.part` until a completed run renamed it.
  std::string current_path() const { return complete_ ? path_ : path_ + ".part"; }
  const std::string& path() const noexcept { return path_; }
  /// Rows in the file: all rows written once the log closed; after a write error, those of the
  /// last successful flush.
  long rows() const noexcept { return on_disk_.load(); }
  std::uint64_t dropped() const noexcept { return dropped_.load(); }
  int columns() const noexcept { return static_cast<int>(ids_.size()) + 1; }

 private:
  long drain() noexcept override;

  std::string name_, path_;
  std::vector<std::string> patterns_;
  Writing writing_;
  size_t ring_rows_;
  std::vector<RowFile::Column> columns_;
  std::vector<SignalId> ids_;
  std::vector<double> row_;
  std::unique_ptr<RowFile> log_;
  CoarseMonotonicClock coarse_clock_;
  Clock* flush_clock_;
  std::unique_ptr<SpscRing> ring_;
  bool registered_ = false;  // with the LogWriter
  std::atomic<bool> write_failed_{false};
  std::atomic<long> on_disk_{0};
  std::atomic<std::uint64_t> dropped_{0};
  bool closed_ = false;
  bool complete_ = false;  // renamed to its final path
};

}  // namespace vmsim
