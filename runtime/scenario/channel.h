#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "runtime/scenario/config_node.h"

namespace vmsim {

/// A signal as a function of time: a constant or a scripted time table (linear interpolation or
/// hold), plus optional Gaussian noise from a seeded generator (same seed, same values).
/// value() allocates nothing.
class ChannelFunction {
 public:
  enum class Interpolation { kLinear, kHold };

  static ChannelFunction constant(double v) noexcept;
  /// Knots (t_s ascending, strictly) with their values.
  static ChannelFunction script(std::vector<double> t_s, std::vector<double> v, Interpolation interp);

  /// Adds N(0, std^2) noise, drawn once per call of value(), from a generator seeded with `seed`.
  void set_noise(double std_dev, std::uint64_t seed);
  /// The value at time t_s (holding the first and last knots outside the table).
  double value(double t_s) noexcept;

 private:
  std::vector<double> t_, v_;
  Interpolation interp_ = Interpolation::kHold;
  size_t cursor_ = 0;  // last knot index used: time mostly moves forward
  double noise_ = 0.0;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

/// Reads a channel from a scenario: a number (constant), or a map with exactly one of
/// `constant: V` or `script: [[t_s, V], ...]` (then `interpolate: linear|hold`, default linear),
/// and optionally `noise_std: S` (same unit). Values must lie in [lo, hi] (unit for messages).
/// `extra_keys` are keys the caller reads itself from the same map (e.g. `unit`). `seed` seeds the
/// noise. Does not call done() when the caller has extra keys.
ChannelFunction parse_channel(const ConfigNode& node, double lo, double hi, const std::string& unit,
                              std::uint64_t seed);

/// Where a model input comes from, as a scenario's `inputs:` entry says: a number (held), a bus
/// signal name, or `{signal, gain, offset}`.
struct InputSource {
  bool held = false;
  double value = 0.0;  ///< when held
  std::string signal;  ///< otherwise: gain * signal + offset
  double gain = 1.0, offset = 0.0;
};
/// Reads one `inputs:` entry (`unit` for the messages of numbers in the input's unit).
InputSource parse_input_source(const ConfigNode& node, const std::string& unit);

/// A stable 64-bit hash of a name (FNV-1a), to derive per-channel seeds from the scenario seed.
std::uint64_t name_hash(const std::string& s) noexcept;

}  // namespace vmsim
