#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

/// Names: "did you mean" suggestions and stable name hashes.
namespace vmsim {

/// Edit distance between two names: insertions, deletions, substitutions and swaps of two
/// neighbouring characters (optimal string alignment).
std::size_t edit_distance(std::string_view a, std::string_view b);

/// Up to `n` of `candidates`, the closest to `name` by edit distance first, joined by ", ": the
/// "did you mean" hint of every unknown-name error. Non-RT.
std::string closest_names(std::string_view name, const std::vector<std::string_view>& candidates,
                          std::size_t n);

/// " (did you mean 'X'?)" when a candidate is close enough to be a likely misspelling of `name`, else "".
std::string did_you_mean(std::string_view name, const std::vector<std::string_view>& candidates);

/// A stable 64-bit hash of a name (FNV-1a), to derive per-channel seeds from the scenario seed.
std::uint64_t name_hash(std::string_view s) noexcept;

}  // namespace vmsim
