#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "runtime/log/part_file.h"

namespace vmsim {

/// Where a log's rows go: a file of one format (CSV, MAT ...) written to `<path>.part` and renamed
/// to `<path>` only by close(), so a crash never leaves a file that looks complete. open() and
/// close() are non-RT; write_row(), flush() and flush_if_due() allocate nothing.
///
/// The first write error (a full disk, a file-size limit) is kept: failed() turns true, further
/// rows are not written, and rows_on_disk() stays at the rows known to be in the file.
class RowFile {
 public:
  struct Column {
    std::string name;
    std::string unit;
  };

  virtual ~RowFile() = default;

  /// Creates `<path>.part`. Throws std::runtime_error naming the path.
  virtual void open(const std::string& path, std::span<const Column> columns) = 0;
  /// Appends one row of values (as many as columns). Does nothing once failed().
  virtual void write_row(std::span<const double> values) noexcept = 0;
  /// Pushes the rows written so far to the `.part` file, when the format writes as it goes.
  virtual void flush() noexcept = 0;
  /// flush() when the flush interval has passed since the last one (the first call starts the
  /// interval); `now_ns` from any monotonic clock. Returns true when it flushed.
  virtual bool flush_if_due(std::int64_t now_ns) noexcept {
    (void)now_ns;
    return false;
  }
  /// [ns] the longest time rows wait in memory before flush_if_due() writes them; 0: every call.
  void set_flush_interval_ns(std::int64_t ns) noexcept { flush_interval_ns_ = ns < 0 ? 0 : ns; }
  /// Writes what is left, closes and renames to the final path. Throws std::runtime_error on an
  /// I/O error, naming the file, its folder and the cause.
  virtual void close() = 0;
  /// Ends the file of a failed run without renaming: what was logged stays in `<path>.part`.
  /// Non-RT.
  virtual void keep_incomplete() noexcept { flush(); }

  virtual bool is_open() const noexcept = 0;
  const std::string& path() const noexcept { return path_; }
  /// Rows handed to write_row() and kept.
  long rows() const noexcept { return rows_; }
  /// Rows known to be in the file (all of them after close()).
  long rows_on_disk() const noexcept { return rows_on_disk_; }
  /// A write failed; error() says why.
  bool failed() const noexcept { return errno_ != 0; }
  /// "write error on FILE.part (folder DIR): CAUSE; ...", or empty. Non-RT (allocates).
  virtual std::string error() const;

 protected:
  void note_error(int err) noexcept;

  std::string path_;
  long rows_ = 0;
  long rows_on_disk_ = 0;
  int errno_ = 0;  // the first write error's errno, 0 while none
  std::int64_t flush_interval_ns_ = 500'000'000;
};

}  // namespace vmsim
