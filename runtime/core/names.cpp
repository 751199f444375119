#include "runtime/core/names.h"

#include <algorithm>
#include <utility>

namespace vmsim {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  // optimal string alignment: Levenshtein plus the swap of two neighbours, the commonest typo
  std::vector<std::size_t> before(b.size() + 1), prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1])
        cur[j] = std::min(cur[j], before[j - 2] + 1);
    }
    std::swap(before, prev);
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

std::string closest_names(std::string_view name, const std::vector<std::string_view>& candidates,
                          std::size_t n) {
  std::vector<std::pair<std::size_t, std::string_view>> c;
  for (const auto candidate : candidates) c.emplace_back(edit_distance(name, candidate), candidate);
  std::sort(c.begin(), c.end());
  std::string out;
  for (std::size_t i = 0; i < std::min(n, c.size()); ++i) {
    if (i) out += ", ";
    out += c[i].second;
  }
  return out;
}

std::string did_you_mean(std::string_view name, const std::vector<std::string_view>& candidates) {
  if (name.empty() || candidates.empty()) return "";
  const std::string close = closest_names(name, candidates, 1);
  if (close.empty() || close == name) return "";
  if (edit_distance(name, close) > std::max<std::size_t>(2, name.size() / 3)) return "";
  return " (did you mean '" + close + "'?)";
}

std::uint64_t name_hash(std::string_view s) noexcept {
  std::uint64_t h = 1469598103934665603ULL;
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ULL;
  }
  return h;
}

}  // namespace vmsim
