#pragma once

#include <atomic>
#include <cstdint>

/// A count of the steps that name lookups take while a simulation is built (signal names on the
/// bus, keys of configuration maps): a deterministic measure of building work, for tests that
/// check that loading a scenario grows linearly with its size (wall-clock time is too noisy to
/// assert). Never counted on the real-time path.
namespace vmsim {

namespace detail {
inline std::atomic<std::uint64_t> lookup_steps{0};
}  // namespace detail

/// Adds `n` steps (names compared, entries visited).
inline void count_lookup_steps(std::uint64_t n) noexcept {
  detail::lookup_steps.fetch_add(n, std::memory_order_relaxed);
}

/// The steps counted in this process so far (take the difference around the work to measure).
inline std::uint64_t lookup_steps() noexcept { return detail::lookup_steps.load(std::memory_order_relaxed); }

}  // namespace vmsim
