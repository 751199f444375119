#include "runtime/log/csv_log.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iterator>
#include <stdexcept>

namespace vmsim {
namespace {

constexpr size_t kBufferBytes = 1 << 16;
constexpr size_t kNumberChars = 32;  // ",-1.2345678901234567e-308" and a margin

}  // namespace

void RowFile::note_error(int err) noexcept {
  if (errno_ == 0) errno_ = err != 0 ? err : EIO;
}

std::string RowFile::error() const {
  if (errno_ == 0) return {};
  return part_write_error(path_, std::strerror(errno_), "log");
}

CsvLog::~CsvLog() {
  if (fd_ >= 0) {
    flush();
    ::close(fd_);
  }
}

void CsvLog::open(const std::string& path, std::span<const Column> columns) {
  if (fd_ >= 0) throw std::logic_error("CsvLog::open: " + path_ + " is still open");
  path_ = path;
  const std::string part = part_path(path);
  fd_ = ::open(part.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(part_create_error(path, std::strerror(errno)));
  columns_ = columns.size();
  rows_ = 0;
  rows_on_disk_ = 0;
  rows_buffered_ = 0;
  file_bytes_ = 0;
  timing_ = false;
  errno_ = 0;
  std::string header;
  for (size_t i = 0; i < columns.size(); ++i)
    header += (i ? "," : "") + columns[i].name + " [" + columns[i].unit + "]";
  header += '\n';
  row_text_.assign(columns_ * kNumberChars + 2, '\0');
  buffer_.assign(std::max(kBufferBytes, std::max(header.size(), row_text_.size())), '\0');
  used_ = 0;
  header_waiting_ = true;
  append(header.data(), header.size());
  write_out();  // a reader (and a crash) sees the header at once
}

bool CsvLog::write_out() noexcept {
  size_t done = 0;
  while (done < used_) {
    const ssize_t n = ::write(fd_, buffer_.data() + done, used_ - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      note_error(n < 0 ? errno : EIO);
      // The rows that did reach the file: the whole lines before the break. A cut-off line after
      // them is cut from the file, so that its last line is a whole row.
      const char* const begin = buffer_.data();
      const char* const last_newline =
          std::find(std::make_reverse_iterator(begin + done), std::make_reverse_iterator(begin), '\n').base();
      const auto whole = static_cast<size_t>(last_newline - begin);
      if (whole < done &&
          ::ftruncate(fd_, static_cast<off_t>(file_bytes_ + static_cast<long long>(whole))) == 0)
        file_bytes_ += static_cast<long long>(whole);
      long lines = static_cast<long>(std::count(begin, begin + whole, '\n'));
      if (header_waiting_ && lines > 0) --lines;
      rows_on_disk_ += std::min(lines, rows_buffered_);
      used_ = 0;
      return false;
    }
    done += static_cast<size_t>(n);
  }
  file_bytes_ += static_cast<long long>(used_);
  rows_on_disk_ += rows_buffered_;
  rows_buffered_ = 0;
  header_waiting_ = false;
  used_ = 0;
  return true;
}

void CsvLog::append(const char* text, size_t n) noexcept {
  if (used_ + n > buffer_.size() && !write_out()) return;
  std::memcpy(buffer_.data() + used_, text, n);
  used_ += n;
}

void CsvLog::write_row(std::span<const double> values) noexcept {
  if (fd_ < 0 || errno_ != 0) return;
  char* p = row_text_.data();
  char* const end = p + row_text_.size();
  for (size_t i = 0; i < columns_; ++i) {
    const double v = i < values.size() ? values[i] : 0.0;
    if (i > 0 && p < end - 1) *p++ = ',';
    // the text of printf's "%.17g" (the standard defines it so), about four times as fast as glibc's
    const auto r = std::to_chars(p, end - 1, v, std::chars_format::general, 17);
    if (r.ec == std::errc()) p = r.ptr;
  }
  *p++ = '\n';
  append(row_text_.data(), static_cast<size_t>(p - row_text_.data()));
  if (errno_ != 0) return;
  ++rows_;
  ++rows_buffered_;
}

void CsvLog::flush() noexcept {
  if (fd_ < 0 || errno_ != 0 || used_ == 0) return;
  write_out();
}

bool CsvLog::flush_if_due(std::int64_t now_ns) noexcept {
  if (!timing_) {
    timing_ = true;
    next_flush_ns_ = now_ns + flush_interval_ns_;
    if (flush_interval_ns_ > 0) return false;
  }
  if (now_ns < next_flush_ns_) return false;
  next_flush_ns_ = now_ns + flush_interval_ns_;
  if (fd_ < 0 || errno_ != 0 || used_ == 0) return false;
  write_out();
  return true;
}

void CsvLog::close() {
  if (fd_ < 0) return;
  flush();
  if (::close(fd_) != 0) note_error(errno);
  fd_ = -1;
  if (errno_ != 0) throw std::runtime_error(error());
  rename_part(path_, "log");
}

}  // namespace vmsim
