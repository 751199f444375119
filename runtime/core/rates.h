#pragma once

/// The one rule of rates: every task runs every N base ticks, and a model's fixed step fits a
/// whole number of times into its task's period.
namespace vmsim {

/// `whole` / `part` when it is a whole number >= 1 (within 1e-9 relative), else 0.
long whole_ratio(double whole, double part) noexcept;

/// Base ticks per run of a task at `hz` (>= 1). Throws std::invalid_argument, naming the rates
/// that would do, when `hz` is not the base rate divided by a whole number (or is above it).
int rate_divisor(double hz, double base_hz);

}  // namespace vmsim
