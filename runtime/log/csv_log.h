#pragma once

#include <span>
#include <string>
#include <vector>

#include "runtime/log/row_file.h"

namespace vmsim {

/// A CSV log: one header line "name [unit],...", then one row per call. Written to `<path>.part`
/// and renamed to `<path>` only by close(), so a crash never leaves a file that looks complete.
/// The header reaches the file at open(). Rows go through a buffer of fixed size allocated at
/// open(), and reach the file when it is full, at flush(), and at flush_if_due() once the flush
/// interval (default 0.5 s) has passed; write_row() does not allocate.
///
/// Only whole rows are written: the buffer holds whole rows, a short write() is continued, and
/// after a failed write the file is cut back to its last whole row. What a crash (SIGKILL, a
/// power cut) loses is the rows not yet flushed: at most the flush interval of wall time (plus,
/// in threaded writing, the rows waiting in the ring). A kill that lands inside a write() of
/// several pages may leave an unterminated last line; every row ends with '\n', so a reader of a
/// `.part` file drops a last line without one.
///
/// The first write error (a full disk, a file-size limit) is kept: failed() turns true, further
/// rows are not written, and rows_on_disk() stays at the rows of the last successful flush.
class CsvLog final : public RowFile {
 public:
  CsvLog() = default;
  ~CsvLog() override;  ///< Without close(): flushes the .part file and leaves it, incomplete by its name.
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;

  /// Creates `<path>.part` and writes the header. Throws std::runtime_error naming the path.
  void open(const std::string& path, std::span<const Column> columns) override;
  /// Appends one row of values (as many as columns). Full precision (%.17g), "nan"/"inf" as such.
  /// Does nothing once failed().
  void write_row(std::span<const double> values) noexcept override;
  /// Writes the buffered rows to the file without renaming (also after a failure of the run, to
  /// keep what was logged).
  void flush() noexcept override;
  bool flush_if_due(std::int64_t now_ns) noexcept override;
  /// Flushes, closes and renames to the final path. Throws std::runtime_error on an I/O error,
  /// naming the file, its folder and the cause.
  void close() override;

  bool is_open() const noexcept override { return fd_ >= 0; }

 private:
  void append(const char* text, size_t n) noexcept;
  bool write_out() noexcept;  // the buffer to the file; false on an error

  int fd_ = -1;
  std::vector<char> buffer_;  // whole rows waiting for the file
  size_t used_ = 0;
  long rows_buffered_ = 0;       // rows in buffer_
  bool header_waiting_ = false;  // the header is in buffer_, not yet in the file
  long long file_bytes_ = 0;     // bytes in the file, all of them whole lines
  std::vector<char> row_text_;   // one formatted row
  size_t columns_ = 0;
  bool timing_ = false;             // next_flush_ns_ is set
  std::int64_t next_flush_ns_ = 0;  // when flush_if_due() writes next
};

}  // namespace vmsim
