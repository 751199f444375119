#pragma once

#include <cstdio>
#include <span>
#include <string>
#include <vector>

namespace vmsim {

/// A CSV log: one header line "name [unit],...", then one row per call. Written to `<path>.part`
/// and renamed to `<path>` only by close(), so a crash never leaves a file that looks complete.
/// Rows go through a buffer of fixed size allocated at open(); write_row() does not allocate.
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
  void write_row(std::span<const double> values) noexcept;
  /// Flushes without renaming (after a failure, to keep what was logged).
  void flush() noexcept;
  /// Flushes, closes and renames to the final path. Throws std::runtime_error on an I/O error.
  void close();

  bool is_open() const noexcept { return f_ != nullptr; }
  const std::string& path() const noexcept { return path_; }
  long rows() const noexcept { return rows_; }

 private:
  std::FILE* f_ = nullptr;
  std::string path_;
  std::vector<char> buffer_;
  size_t columns_ = 0;
  long rows_ = 0;
  bool error_ = false;
};

}  // namespace vmsim
