#pragma once

#include <span>
#include <string>
#include <vector>

namespace vmsim {

/// A CSV log: one header line "name [unit],...", then one row per call. Written to `<path>.part`
/// and renamed to `<path>` only by close(), so a crash never leaves a file that looks complete.
/// Rows go through a buffer of fixed size allocated at open(), written out whole rows at a time;
/// write_row() does not allocate.
///
/// The first write error (a full disk, a file-size limit) is kept: failed() turns true, further
/// rows are not written, and rows_on_disk() stays at the rows of the last successful flush.
class CsvLog {
 public:
  struct Column {
    std::string name;
    std::string unit;
  };

  CsvLog() = default;
  ~CsvLog();  ///< Without close(): flushes the .part file and leaves it, incomplete by its name.
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;

  /// Creates `<path>.part` and writes the header. Throws std::runtime_error naming the path.
  void open(const std::string& path, std::span<const Column> columns);
  /// Appends one row of values (as many as columns). Full precision (%.17g), "nan"/"inf" as such.
  /// Does nothing once failed().
  void write_row(std::span<const double> values) noexcept;
  /// Flushes without renaming (after a failure, to keep what was logged).
  void flush() noexcept;
  /// Flushes, closes and renames to the final path. Throws std::runtime_error on an I/O error,
  /// naming the file, its folder and the cause.
  void close();

  bool is_open() const noexcept { return fd_ >= 0; }
  const std::string& path() const noexcept { return path_; }
  /// Rows handed to write_row() (and written to the buffer).
  long rows() const noexcept { return rows_; }
  /// Rows known to be in the file: those of the last successful flush (all of them after close()).
  long rows_on_disk() const noexcept { return rows_on_disk_; }
  /// A write or flush failed; error() says why.
  bool failed() const noexcept { return errno_ != 0; }
  /// "write error on FILE.part (folder DIR): CAUSE; ...", or empty. Non-RT (allocates).
  std::string error() const;

 private:
  void note_error(int err) noexcept;
  void append(const char* text, size_t n) noexcept;
  bool write_out() noexcept;  // the buffer to the file; false on an error

  int fd_ = -1;
  std::string path_;
  std::vector<char> buffer_;  // whole rows waiting for the file
  size_t used_ = 0;
  long rows_buffered_ = 0;       // rows in buffer_
  bool header_waiting_ = false;  // the header is in buffer_, not yet in the file
  std::vector<char> row_text_;   // one formatted row
  size_t columns_ = 0;
  long rows_ = 0;
  long rows_on_disk_ = 0;
  int errno_ = 0;  // the first write error's errno, 0 while none
};

}  // namespace vmsim
