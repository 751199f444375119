#pragma once

/// The one rule of rates: every task runs every N base ticks, and a model's fixed step fits a
/// whole number of times into its task's period.
namespace vmsim {

/// `whole` / `part` when it is a whole number >= 1 (within 1e-9 relative), else 0.
long whole_ratio(double whole, double part) noexcept;

/// Base ticks per run of a task at `hz` (>= 1). Throws std::invalid_argument, naming the rates
/// that would do, when `hz` is not the base rate divided by a whole number (or is above it).
int rate_divisor(double hz, double base_hz);

/// The fastest rate of a `base_hz` base rate whose period is a whole multiple (up to `max_steps`)
/// of `step_s`, as its divisor (base ticks per run), or 0 when there is none: the rate at which a
/// model with that fixed step can run.
int step_divisor(double step_s, double base_hz, int max_steps = 1000) noexcept;

}  // namespace vmsim
