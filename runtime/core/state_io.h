#pragma once

#include <cstdint>
#include <span>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

/// The byte stream of checkpoints: what a run's parts write to save their state and read back to
/// restore it, in the same order. Numbers are stored bit for bit (little-endian), so a restored run
/// continues with exactly the values it had.
namespace vmsim {

/// A checkpoint that does not fit: another format version, another build or scenario, a part
/// that reads something else than was written, or a truncated blob.
class CheckpointError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Writes a state. Non-RT (it allocates).
class StateWriter {
 public:
  void u64(std::uint64_t v);
  void i64(std::int64_t v) { u64(static_cast<std::uint64_t>(v)); }
  void f64(double v);
  void boolean(bool v) { u64(v ? 1 : 0); }
  /// A length, then the values.
  void f64s(std::span<const double> v);
  void str(std::string_view s);
  /// A section name the reader checks, so that a part reading the wrong data fails at once.
  void tag(std::string_view name) { str(name); }
  /// A standard random engine or distribution, through its text form (exact for the engines of
  /// <random>: the same sequence continues after restore).
  template <typename Random>
  void random(const Random& r) {
    std::ostringstream os;
    os << r;
    str(os.str());
  }

  const std::vector<std::uint8_t>& bytes() const noexcept { return bytes_; }
  std::vector<std::uint8_t> take() noexcept { return std::move(bytes_); }

 private:
  std::vector<std::uint8_t> bytes_;
};

/// Reads a state back; every mismatch is a CheckpointError naming what was expected.
class StateReader {
 public:
  explicit StateReader(std::span<const std::uint8_t> bytes) noexcept : bytes_(bytes) {}

  std::uint64_t u64();
  std::int64_t i64() { return static_cast<std::int64_t>(u64()); }
  double f64();
  bool boolean() { return u64() != 0; }
  /// Reads values written by f64s() into `out`, which must have the written length.
  void f64s(std::span<double> out, std::string_view what);
  /// Values written by f64s(), whatever their number.
  std::vector<double> f64s();
  std::string str();
  /// Checks the next section name.
  void tag(std::string_view name);
  template <typename Random>
  void random(Random& r) {
    std::istringstream is(str());
    is >> r;
    if (!is) throw CheckpointError("checkpoint: a random generator's state does not read back");
  }

  bool at_end() const noexcept { return pos_ == bytes_.size(); }
  std::size_t position() const noexcept { return pos_; }

 private:
  void need(std::size_t n, std::string_view what) const;
  std::span<const std::uint8_t> bytes_;
  std::size_t pos_ = 0;
};

}  // namespace vmsim
