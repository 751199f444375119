#pragma once

#include <span>
#include <string>
#include <vector>

#include "runtime/log/row_file.h"

struct _mat_t;

namespace vmsim {

/// A MATLAB log (MAT v5, written by libmatio), so that `load run.mat` gives timeseries-ready
/// column vectors. The file holds three variables, named after the file's stem made a MATLAB
/// identifier (`run.mat` -> `run`):
///   - `run`: a struct with field `time` [s] and one field per signal, each a column vector of
///     doubles (the bus names made field names: `operator.steering_rad` -> `operator_steering_rad`,
///     see mat_field_names());
///   - `run_units`: a struct with the same fields, each the unit as a string ('s' for time);
///   - `run_signals`: a cell array of N x 3, one row per field: {field, signal name, unit}.
///
/// Rows are kept in memory (allocated at open() for the rows the run will have, so write_row()
/// allocates nothing; with `may_grow`, as for a writer thread off the real-time path, the memory
/// grows past that) and the file is written at close(): `<path>.part` is created by open() (and
/// stays empty until then: libmatio buffers its header), filled by close() and renamed. A run
/// that fails keeps what it logged: the LogTask writes it to the `.part` (keep_incomplete()); a
/// crash leaves the `.part` empty. MAT v5 holds at most 2^31 bytes per variable: about 268
/// million values per log.
class MatLog final : public RowFile {
 public:
  /// `reserve_rows`: the rows allocated at open(); past them a row is refused with an error
  /// (failed()) unless `may_grow`.
  MatLog(long reserve_rows, bool may_grow);
  ~MatLog() override;  ///< Without close(): writes what it has to the .part file, leaves it.
  MatLog(const MatLog&) = delete;
  MatLog& operator=(const MatLog&) = delete;

  /// Creates `<path>.part` (the MAT header). Throws std::runtime_error naming the path.
  void open(const std::string& path, std::span<const Column> columns) override;
  void write_row(std::span<const double> values) noexcept override;
  /// Nothing: a MAT file is written whole at close().
  void flush() noexcept override {}
  /// Writes the file and renames it. Throws std::runtime_error naming the file, its folder and
  /// the cause.
  void close() override;
  /// Writes the rows kept so far to the `.part` file and closes it, without renaming (a failed
  /// run). Non-RT.
  void keep_incomplete() noexcept override;

  bool is_open() const noexcept override { return mat_ != nullptr; }
  std::string error() const override;
  /// The variables' base name (the struct's name).
  const std::string& variable() const noexcept { return variable_; }
  /// The field of each column (the first: "time").
  const std::vector<std::string>& fields() const noexcept { return fields_; }

 private:
  bool write_variables() noexcept;  // false on an error (noted)

  long reserve_rows_;
  bool may_grow_;
  _mat_t* mat_ = nullptr;
  std::vector<Column> columns_;
  std::vector<std::string> fields_;
  std::string variable_;
  std::vector<double> data_;  // row after row
  std::string detail_;        // an error without an errno (too many rows, matio's refusal)
};

/// MATLAB identifiers for `names` (struct field names, variable names): every character outside
/// [A-Za-z0-9_] becomes '_', a name not starting with a letter gets an 'x' before it, a MATLAB
/// keyword gets a '_' after it, names are cut to 63 characters, and a name taken by an earlier one
/// (or one of `reserved`) gets a suffix _2, _3 ...: in order, so the mapping is the same on every run.
std::vector<std::string> mat_field_names(std::span<const std::string> names,
                                         std::span<const std::string> reserved = {});

}  // namespace vmsim
