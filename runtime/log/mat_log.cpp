#include "runtime/log/mat_log.h"

#include <matio.h>

#include <array>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <set>
#include <stdexcept>
#include <string_view>

namespace vmsim {
namespace {

constexpr size_t kMaxName = 63;  // MATLAB's namelengthmax
// MAT v5 stores a variable's size in 32 bits: the struct of a log holds less than 2^31 bytes.
constexpr double kMaxBytes = 2147483648.0 - 65536.0;

constexpr std::array<std::string_view, 20> kKeywords = {
    "break",  "case", "catch",     "classdef", "continue",   "else",   "elseif", "end",    "for", "function",
    "global", "if",   "otherwise", "parfor",   "persistent", "return", "spmd",   "switch", "try", "while"};

struct VarFree {
  void operator()(matvar_t* v) const noexcept { Mat_VarFree(v); }
};
using Var = std::unique_ptr<matvar_t, VarFree>;

// A 1 x n char array (0 x 0 when empty), matio copying the text.
matvar_t* char_var(const std::string& text) {
  size_t dims[2] = {text.empty() ? size_t{0} : size_t{1}, text.size()};
  return Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT8, 2, dims, const_cast<char*>(text.data()), 0);
}

std::string base_name(std::string s) {
  for (char& c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (!(std::isalnum(u) || c == '_') || u >= 0x80) c = '_';
  }
  if (s.empty() || !std::isalpha(static_cast<unsigned char>(s[0]))) s = "x" + s;
  for (auto k : kKeywords)
    if (s == k) s += '_';
  if (s.size() > kMaxName) s.resize(kMaxName);
  return s;
}

}  // namespace

std::vector<std::string> mat_field_names(std::span<const std::string> names,
                                         std::span<const std::string> reserved) {
  std::set<std::string> taken(reserved.begin(), reserved.end());
  std::vector<std::string> out;
  out.reserve(names.size());
  for (const auto& n : names) {
    const std::string base = base_name(n);
    std::string name = base;
    for (int k = 2; taken.count(name) != 0; ++k) {
      const std::string suffix = "_" + std::to_string(k);
      name = base.substr(0, std::min(base.size(), kMaxName - suffix.size())) + suffix;
    }
    taken.insert(name);
    out.push_back(name);
  }
  return out;
}

MatLog::MatLog(long reserve_rows, bool may_grow)
    : reserve_rows_(reserve_rows < 0 ? 0 : reserve_rows), may_grow_(may_grow) {}

MatLog::~MatLog() { keep_incomplete(); }

void MatLog::open(const std::string& path, std::span<const Column> columns) {
  if (mat_ != nullptr) throw std::logic_error("MatLog::open: " + path_ + " is still open");
  path_ = path;
  rows_ = 0;
  rows_on_disk_ = 0;
  errno_ = 0;
  detail_.clear();
  columns_.assign(columns.begin(), columns.end());
  // The first column is the time: field `time`; the signals' fields never take that name.
  std::vector<std::string> names;
  for (size_t i = 1; i < columns_.size(); ++i) names.push_back(columns_[i].name);
  const std::string time = "time";
  fields_ = mat_field_names(names, std::span(&time, 1));
  fields_.insert(fields_.begin(), time);
  variable_ = mat_field_names(std::vector<std::string>{std::filesystem::path(path).stem().string()})[0];
  if (variable_.size() > kMaxName - 8) variable_.resize(kMaxName - 8);  // room for _signals
  const double bytes = static_cast<double>(reserve_rows_) * static_cast<double>(columns_.size()) * 8.0;
  if (bytes > kMaxBytes) {
    throw std::runtime_error(
        "log " + path + ": " + std::to_string(reserve_rows_) + " rows of " + std::to_string(columns_.size()) +
        " columns are more than a MAT v5 variable holds (2 GiB); log fewer signals, at a "
        "lower rate, or as CSV");
  }
  data_.clear();
  data_.reserve(static_cast<size_t>(reserve_rows_) * columns_.size());
  const std::string part = part_path(path);
  errno = 0;
  mat_ = Mat_CreateVer(part.c_str(), nullptr, MAT_FT_MAT5);
  if (mat_ == nullptr) {
    const int e = errno;
    throw std::runtime_error(part_create_error(path, e != 0 ? std::strerror(e) : "libmatio refused it"));
  }
}

void MatLog::write_row(std::span<const double> values) noexcept {
  if (mat_ == nullptr || errno_ != 0) return;
  if (data_.size() + columns_.size() > data_.capacity() && !may_grow_) {
    note_error(ENOSPC);
    detail_ = "more rows than the run's duration gives";
    return;
  }
  for (size_t i = 0; i < columns_.size(); ++i) data_.push_back(i < values.size() ? values[i] : 0.0);
  ++rows_;
}

bool MatLog::write_variables() noexcept {
  try {
    const size_t n = columns_.size();
    const auto rows = static_cast<size_t>(rows_);
    if (static_cast<double>(rows) * static_cast<double>(n) * 8.0 > kMaxBytes) {
      note_error(EFBIG);
      detail_ = std::to_string(rows) + " rows of " + std::to_string(n) +
                " columns are more than a MAT v5 variable holds (2 GiB); log fewer signals or a lower rate";
      return false;
    }
    std::vector<const char*> names;
    for (const auto& f : fields_) names.push_back(f.c_str());
    names.push_back(nullptr);
    size_t one[2] = {1, 1};
    Var data(Mat_VarCreateStruct2(variable_.c_str(), 2, one, names.data()));
    Var units(Mat_VarCreateStruct2((variable_ + "_units").c_str(), 2, one, names.data()));
    size_t cell_dims[2] = {n, 3};
    Var table(
        Mat_VarCreate((variable_ + "_signals").c_str(), MAT_C_CELL, MAT_T_CELL, 2, cell_dims, nullptr, 0));
    if (!data || !units || !table) throw std::runtime_error("libmatio cannot create the variables");
    std::vector<double> column(rows);
    for (size_t c = 0; c < n; ++c) {
      for (size_t r = 0; r < rows; ++r) column[r] = data_[r * n + c];
      size_t dims[2] = {rows, 1};
      Mat_VarSetStructFieldByIndex(
          data.get(), c, 0, Mat_VarCreate(nullptr, MAT_C_DOUBLE, MAT_T_DOUBLE, 2, dims, column.data(), 0));
      Mat_VarSetStructFieldByIndex(units.get(), c, 0, char_var(columns_[c].unit));
      Mat_VarSetCell(table.get(), static_cast<int>(c), char_var(fields_[c]));
      Mat_VarSetCell(table.get(), static_cast<int>(n + c),
                     char_var(c == 0 ? std::string("t") : columns_[c].name));
      Mat_VarSetCell(table.get(), static_cast<int>(2 * n + c), char_var(columns_[c].unit));
    }
    for (matvar_t* v : {data.get(), units.get(), table.get()}) {
      errno = 0;
      if (Mat_VarWrite(mat_, v, MAT_COMPRESSION_NONE) != 0) {
        note_error(errno);
        if (errno == 0) detail_ = "libmatio could not write the variable " + std::string(v->name);
        return false;
      }
    }
  } catch (const std::exception& e) {  // out of memory for the columns
    note_error(ENOMEM);
    detail_ = e.what();
    return false;
  }
  return true;
}

void MatLog::keep_incomplete() noexcept {
  if (mat_ == nullptr) return;
  // Also after a refused row: the rows kept so far are whole.
  if (write_variables()) rows_on_disk_ = rows_;
  errno = 0;
  if (Mat_Close(mat_) != 0) note_error(errno);
  mat_ = nullptr;
}

void MatLog::close() {
  if (mat_ == nullptr) return;
  keep_incomplete();
  if (errno_ != 0) {
    rows_on_disk_ = 0;
    throw std::runtime_error(error());
  }
  rename_part(path_, "log");
}

std::string MatLog::error() const {
  if (errno_ == 0) return {};
  return part_write_error(path_, detail_.empty() ? std::string(std::strerror(errno_)) : detail_, "log");
}

}  // namespace vmsim
