#pragma once

#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/core/config_node.h"
#include "runtime/core/schema.h"
#include "runtime/core/state_io.h"

namespace vmsim {

/// A signal as a function of time: a constant or a scripted time table (linear interpolation or
/// hold), plus optional Gaussian noise from a seeded generator (same seed, same values).
/// value() allocates nothing.
class ChannelFunction {
 public:
  enum class Interpolation { kLinear, kHold };

  ChannelFunction() = default;
  ChannelFunction(const ChannelFunction& other);
  ChannelFunction& operator=(const ChannelFunction& other);
  ChannelFunction(ChannelFunction&&) noexcept = default;
  ChannelFunction& operator=(ChannelFunction&&) noexcept = default;
  ~ChannelFunction() = default;

  static ChannelFunction constant(double v) noexcept;
  /// Knots (t_s ascending, strictly) with their values.
  static ChannelFunction script(std::vector<double> t_s, std::vector<double> v, Interpolation interp);

  /// Adds N(0, std^2) noise, drawn once per call of value(), from a generator seeded with `seed`.
  void set_noise(double std_dev, std::uint64_t seed);
  /// The value at time t_s (holding the first and last knots outside the table).
  double value(double t_s) noexcept;

  /// The state value() changes (the table cursor and the noise generator), for checkpoints.
  void save(StateWriter& w) const;
  void restore(StateReader& r);

 private:
  std::vector<double> t_, v_;
  Interpolation interp_ = Interpolation::kHold;
  size_t cursor_ = 0;  // last knot index used: time mostly moves forward
  double noise_ = 0.0;
  // The generator (2.5 KB of state) only for a channel with noise: a scenario may hold very many
  // noiseless channels (references). Non-null whenever noise_ > 0.
  struct Noise {
    std::mt19937_64 rng;
    std::normal_distribution<double> normal{0.0, 1.0};
  };
  std::unique_ptr<Noise> gen_;
};

/// The keys of a channel function's map form: `constant` or `script` (with `interpolate`), and
/// `noise_std`. A block whose channels take more keys includes these in its own schema.
const Schema& channel_function_schema();
/// How a channel function is written, for the `forms` of schemas.
inline constexpr const char* kChannelFunctionForms =
    "a number, or {constant: V} or {script: [[t_s, V], ...], interpolate: linear|hold}, with noise_std";

/// Reads a channel function: a number (constant), or a map with exactly one of `constant: V` or
/// `script: [[t_s, V], ...]` (then `interpolate: linear|hold`, default linear), and optionally
/// `noise_std: S` (same unit). Values must lie in `range` (`unit` for messages). A map not bound to
/// a schema is bound to channel_function_schema(); a caller with keys of its own binds it to a
/// schema that includes those first. `seed` seeds the noise.
ChannelFunction parse_channel(const ConfigNode& node, const Range& range, std::string_view unit,
                              std::uint64_t seed);

}  // namespace vmsim
