#include "runtime/core/state_io.h"

#include <bit>
#include <cstring>

namespace vmsim {

void StateWriter::u64(std::uint64_t v) {
  for (int i = 0; i < 8; ++i) bytes_.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}

void StateWriter::f64(double v) { u64(std::bit_cast<std::uint64_t>(v)); }

void StateWriter::f64s(std::span<const double> v) {
  u64(v.size());
  for (double x : v) f64(x);
}

void StateWriter::str(std::string_view s) {
  u64(s.size());
  bytes_.insert(bytes_.end(), s.begin(), s.end());
}

void StateReader::need(std::size_t n, std::string_view what) const {
  if (bytes_.size() - pos_ < n)
    throw CheckpointError("checkpoint: truncated (" + std::string(what) + " at byte " + std::to_string(pos_) +
                          ")");
}

std::uint64_t StateReader::u64() {
  need(8, "a number");
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i)
    v |= static_cast<std::uint64_t>(bytes_[pos_ + static_cast<std::size_t>(i)]) << (8 * i);
  pos_ += 8;
  return v;
}

double StateReader::f64() { return std::bit_cast<double>(u64()); }

void StateReader::f64s(std::span<double> out, std::string_view what) {
  const std::uint64_t n = u64();
  if (n != out.size()) {
    throw CheckpointError("checkpoint: " + std::string(what) + " has " + std::to_string(n) +
                          " values in the checkpoint, " + std::to_string(out.size()) + " here");
  }
  for (double& x : out) x = f64();
}

std::vector<double> StateReader::f64s() {
  const std::uint64_t n = u64();
  if (n > (bytes_.size() - pos_) / 8) need(bytes_.size(), "a list of numbers");
  std::vector<double> out(n);
  for (double& x : out) x = f64();
  return out;
}

std::string StateReader::str() {
  const std::uint64_t n = u64();
  need(n, "a text");
  std::string s(reinterpret_cast<const char*>(bytes_.data() + pos_), n);
  pos_ += n;
  return s;
}

void StateReader::tag(std::string_view name) {
  const std::size_t at = pos_;
  std::string got;
  try {
    got = str();
  } catch (const CheckpointError&) {
    throw CheckpointError("checkpoint: truncated: expected the part '" + std::string(name) + "' at byte " +
                          std::to_string(at));
  }
  if (got != name) {
    throw CheckpointError("checkpoint: expected the part '" + std::string(name) + "' at byte " +
                          std::to_string(at) + ", found '" + got.substr(0, 60) +
                          "': it was written by another scenario or build");
  }
}

}  // namespace vmsim
