#pragma once

// Shared by the libFuzzer harnesses (docs/fuzzing.md): what counts as a clean rejection of bad
// input, and how a harness reports a finding of its own (a broken property, not a crash).

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#include "hal/operator.h"

namespace vmsim::fuzz {

/// The fuzzer's bytes read as values, little-endian; zeros once they run out.
struct Bytes {
  const std::uint8_t* p;
  std::size_t n;
  bool empty() const { return n == 0; }
  std::uint8_t byte() {
    if (n == 0) return 0;
    --n;
    return *p++;
  }
  std::uint32_t u32() {
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v |= std::uint32_t{byte()} << (8 * i);
    return v;
  }
  std::int32_t i32() { return static_cast<std::int32_t>(u32()); }
  /// A quarter of the time any double (NaN and infinities included), else a value in +-32.768.
  double number() {
    const std::uint8_t sel = byte();
    if (sel % 4 == 0) {
      std::uint64_t bits = 0;
      for (int i = 0; i < 8; ++i) bits |= std::uint64_t{byte()} << (8 * i);
      double v;
      std::memcpy(&v, &bits, sizeof v);
      return v;
    }
    const int lo = byte();
    const auto raw = static_cast<std::int16_t>(lo | byte() << 8);
    return raw / 1000.0;
  }
};

/// A finding: prints what broke and aborts, so libFuzzer saves the input as a crash.
[[noreturn]] inline void finding(const char* harness, std::string_view what) {
  std::fprintf(stderr, "FUZZ FINDING (%s): %.*s\n", harness, static_cast<int>(what.size()), what.data());
  std::abort();
}

/// Checks the text of an error that a parser threw for bad input. An error is clean when it says
/// what is wrong in the project's words; the text of a library's internal exception (a string
/// index, a failed conversion, a filesystem call, yaml-cpp's node access) that reached the user
/// through a catch-all means a check is missing: that is a finding. A marker that the input itself
/// contains is not one (the message may quote the input, and libFuzzer learns the markers from
/// these very comparisons).
inline void expect_clean(const char* harness, std::string_view what, std::string_view input) {
  if (what.empty()) finding(harness, "an error without a message");
  static constexpr std::string_view kInternal[] = {
      "basic_string::",
      "_M_range_check",
      "vector::",
      "map::at",
      "bad_alloc",
      "bad_variant_access",
      "bad optional access",
      "bad_function_call",
      "std::bad_cast",
      "filesystem error:",
      "yaml-cpp: error",
      "bad conversion",
      "invalid node;",
      "operator[] call on a scalar",
      "bad dereference",
  };
  for (const auto marker : kInternal) {
    if (what.find(marker) != std::string_view::npos && input.find(marker) == std::string_view::npos)
      finding(harness, what);
  }
  // std::stoi and its kin throw with their bare name as the whole message.
  static constexpr std::string_view kConversions[] = {"stoi",   "stol", "stoll", "stoul",
                                                      "stoull", "stof", "stod"};
  for (const auto name : kConversions) {
    if (input.find(name) != std::string_view::npos) continue;
    if (what == name || (what.size() > name.size() + 2 && what.substr(what.size() - name.size()) == name &&
                         what.substr(what.size() - name.size() - 2, 2) == ": "))
      finding(harness, what);
  }
}

/// Every analog channel in `set` is a finite number inside the channel table's range: what a
/// source hands the simulation, whatever its device sent.
inline void expect_in_range(const char* harness, const hal::OperatorInputs& in, const hal::ChannelSet& set) {
  for (int i = 0; i < hal::kNumChannels; ++i) {
    if (!set.has(static_cast<hal::Channel>(i))) continue;
    const auto& c = hal::kOperatorChannels[static_cast<std::size_t>(i)];
    const double v = hal::operator_channel(in, i);
    if (!std::isfinite(v) || v < c.lo || v > c.hi)
      finding(harness, std::string("channel ") + c.name + " = " + std::to_string(v) + " outside [" +
                           std::to_string(c.lo) + ", " + std::to_string(c.hi) + "]");
  }
}

}  // namespace vmsim::fuzz
