#include "runtime/log/csv_log.h"

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace vmsim {

CsvLog::~CsvLog() {
  if (f_ != nullptr) {
    std::fflush(f_);
    std::fclose(f_);
  }
}

void CsvLog::open(const std::string& path, std::span<const Column> columns) {
  if (f_ != nullptr) throw std::logic_error("CsvLog::open: " + path_ + " is still open");
  path_ = path;
  const std::string part = path + ".part";
  f_ = std::fopen(part.c_str(), "w");
  if (f_ == nullptr) throw std::runtime_error("cannot create " + part + ": " + std::strerror(errno));
  buffer_.resize(1 << 16);
  std::setvbuf(f_, buffer_.data(), _IOFBF, buffer_.size());
  columns_ = columns.size();
  for (size_t i = 0; i < columns.size(); ++i) {
    std::fprintf(f_, "%s%s [%s]", i ? "," : "", columns[i].name.c_str(), columns[i].unit.c_str());
  }
  std::fputc('\n', f_);
  rows_ = 0;
  error_ = false;
}

void CsvLog::write_row(std::span<const double> values) noexcept {
  if (f_ == nullptr) return;
  for (size_t i = 0; i < columns_; ++i) {
    const double v = i < values.size() ? values[i] : 0.0;
    if (std::fprintf(f_, i ? ",%.17g" : "%.17g", v) < 0) error_ = true;
  }
  if (std::fputc('\n', f_) == EOF) error_ = true;
  ++rows_;
}

void CsvLog::flush() noexcept {
  if (f_ != nullptr) std::fflush(f_);
}

void CsvLog::close() {
  if (f_ == nullptr) return;
  const bool ok = std::fflush(f_) == 0 && !error_ && std::ferror(f_) == 0;
  std::fclose(f_);
  f_ = nullptr;
  const std::string part = path_ + ".part";
  if (!ok)
    throw std::runtime_error("write error on " + part + "; the incomplete log is kept under that name");
  if (std::rename(part.c_str(), path_.c_str()) != 0) {
    throw std::runtime_error("cannot rename " + part + " to " + path_ + ": " + std::strerror(errno));
  }
}

}  // namespace vmsim
