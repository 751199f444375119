#pragma once

#include <CLI/CLI.hpp>
#include <charconv>
#include <cstdint>
#include <string>

// Checks of command-line values shared by the built-in subcommands and the libraries' ones.
namespace vmsim::cli {

/// A seed: a decimal integer from 0 to 2^64 - 1 (CLI11 alone would read "-1" as 2^64 - 1).
inline CLI::Validator seed_check() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        std::uint64_t value = 0;
        const char* end = text.data() + text.size();
        const auto [ptr, ec] = std::from_chars(text.data(), end, value);
        if (text.empty() || ec != std::errc() || ptr != end)
          return "'" + text + "' is not a seed: a whole number from 0 to 18446744073709551615";
        return {};
      },
      "SEED");
}

}  // namespace vmsim::cli
