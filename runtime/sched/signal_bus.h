#pragma once

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "runtime/core/names.h"
#include "runtime/core/state_io.h"

namespace vmsim {

/// Index of a signal on a SignalBus.
using SignalId = int;

/// The named signals (doubles) that tasks exchange, double-buffered per base tick.
///
/// A task reads the values as they stood at the end of the previous base tick and writes into the
/// next buffer; Scheduler::tick() latches next into current once every computing task of the tick
/// has run. Data crossing between rates is therefore sample-and-hold and deterministic, whatever
/// the order of tasks within a tick (Simulink's rate transition with a unit delay at the base
/// rate): a slow reader samples the fast writer's last value at its own hit, and a slow writer's
/// value holds for fast readers until it writes again.
///
/// Signals are added while the simulation is built (non-RT, may allocate); read() and write() are
/// real-time safe.
class SignalBus {
 public:
  /// Adds a signal written by task `writer`. Throws std::invalid_argument when the name is taken.
  SignalId add(std::string name, std::string unit, std::string writer, double initial = 0.0);
  /// The signal of that name, or -1.
  SignalId find(std::string_view name) const noexcept;
  /// The signal of that name; throws std::invalid_argument naming `who` and close matches.
  SignalId require(std::string_view name, std::string_view who) const;

  /// Value at the end of the previous base tick.
  double read(SignalId id) const noexcept { return current_[static_cast<size_t>(id)]; }
  /// Sets the value that becomes visible at the end of this base tick.
  void write(SignalId id, double v) noexcept { next_[static_cast<size_t>(id)] = v; }
  /// Makes this tick's writes visible (called by the scheduler).
  void latch() noexcept;

  int size() const noexcept { return static_cast<int>(names_.size()); }
  const std::string& name(SignalId id) const { return names_[static_cast<size_t>(id)]; }
  const std::string& unit(SignalId id) const { return units_[static_cast<size_t>(id)]; }
  const std::string& writer(SignalId id) const { return writers_[static_cast<size_t>(id)]; }
  /// Signals matching a pattern: an exact name, or a shell glob ("operator.*", "joint_*_rad").
  std::vector<SignalId> match(std::string_view pattern) const;

  /// Every value (as of the last latch and as written since), for checkpoints; restore() checks
  /// that the signals are the same, by name, in the same order.
  void save(StateWriter& w) const;
  void restore(StateReader& r);

 private:
  // Hashes names for lookups by std::string_view without a copy.
  struct NameHash {
    using is_transparent = void;
    size_t operator()(std::string_view s) const noexcept { return std::hash<std::string_view>{}(s); }
  };
  std::vector<std::string> names_, units_, writers_;
  std::unordered_map<std::string, SignalId, NameHash, std::equal_to<>> index_;  // name -> id
  std::vector<double> current_, next_;
};

}  // namespace vmsim
