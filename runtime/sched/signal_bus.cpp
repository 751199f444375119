#include "runtime/sched/signal_bus.h"

#include <fnmatch.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace vmsim {

std::string closest_names(std::string_view name, const std::vector<std::string_view>& candidates, size_t n) {
  auto distance = [](std::string_view a, std::string_view b) {
    std::vector<size_t> prev(b.size() + 1), cur(b.size() + 1);
    for (size_t j = 0; j <= b.size(); ++j) prev[j] = j;
    for (size_t i = 1; i <= a.size(); ++i) {
      cur[0] = i;
      for (size_t j = 1; j <= b.size(); ++j) {
        cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      }
      std::swap(prev, cur);
    }
    return prev[b.size()];
  };
  std::vector<std::pair<size_t, std::string_view>> c;
  for (const auto candidate : candidates) c.emplace_back(distance(name, candidate), candidate);
  std::sort(c.begin(), c.end());
  std::string out;
  for (size_t i = 0; i < std::min(n, c.size()); ++i) {
    if (i) out += ", ";
    out += c[i].second;
  }
  return out;
}

SignalId SignalBus::add(std::string name, std::string unit, std::string writer, double initial) {
  if (const SignalId old = find(name); old >= 0) {
    throw std::invalid_argument("signal '" + name + "' of task '" + writer +
                                "' is already written by task '" + writers_[static_cast<size_t>(old)] + "'");
  }
  names_.push_back(std::move(name));
  units_.push_back(std::move(unit));
  writers_.push_back(std::move(writer));
  current_.push_back(initial);
  next_.push_back(initial);
  return static_cast<SignalId>(names_.size() - 1);
}

SignalId SignalBus::find(std::string_view name) const noexcept {
  for (size_t i = 0; i < names_.size(); ++i) {
    if (names_[i] == name) return static_cast<SignalId>(i);
  }
  return -1;
}

SignalId SignalBus::require(std::string_view name, std::string_view who) const {
  const SignalId id = find(name);
  if (id >= 0) return id;
  std::vector<std::string_view> candidates(names_.begin(), names_.end());
  std::ostringstream os;
  os << who << ": no signal '" << name << "'";
  if (!candidates.empty()) os << " (closest: " << closest_names(name, candidates, 4) << ")";
  throw std::invalid_argument(os.str());
}

void SignalBus::latch() noexcept { std::copy(next_.begin(), next_.end(), current_.begin()); }

std::vector<SignalId> SignalBus::match(std::string_view pattern) const {
  std::vector<SignalId> out;
  if (pattern.find_first_of("*?[") != std::string_view::npos) {
    const std::string p(pattern);
    for (size_t i = 0; i < names_.size(); ++i) {
      if (fnmatch(p.c_str(), names_[i].c_str(), 0) == 0) out.push_back(static_cast<SignalId>(i));
    }
  } else if (const SignalId id = find(pattern); id >= 0) {
    out.push_back(id);
  }
  return out;
}

}  // namespace vmsim
