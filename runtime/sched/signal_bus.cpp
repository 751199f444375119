#include "runtime/sched/signal_bus.h"

#include <fnmatch.h>

#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "runtime/core/work_count.h"

namespace vmsim {

SignalId SignalBus::add(std::string name, std::string unit, std::string writer, double initial) {
  const auto id = static_cast<SignalId>(names_.size());
  const auto [it, added] = index_.try_emplace(name, id);
  if (!added) {
    throw std::invalid_argument("signal '" + name + "' of task '" + writer +
                                "' is already written by task '" + writers_[static_cast<size_t>(it->second)] +
                                "'");
  }
  names_.push_back(std::move(name));
  units_.push_back(std::move(unit));
  writers_.push_back(std::move(writer));
  current_.push_back(initial);
  next_.push_back(initial);
  return id;
}

SignalId SignalBus::find(std::string_view name) const noexcept {
  count_lookup_steps(1);
  const auto it = index_.find(name);
  return it == index_.end() ? -1 : it->second;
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
    count_lookup_steps(names_.size());
    for (size_t i = 0; i < names_.size(); ++i) {
      if (fnmatch(p.c_str(), names_[i].c_str(), 0) == 0) out.push_back(static_cast<SignalId>(i));
    }
  } else if (const SignalId id = find(pattern); id >= 0) {
    out.push_back(id);
  }
  return out;
}

void SignalBus::save(StateWriter& w) const {
  w.tag("bus");
  w.u64(names_.size());
  for (const auto& n : names_) w.str(n);
  w.f64s(current_);
  w.f64s(next_);
}

void SignalBus::restore(StateReader& r) {
  r.tag("bus");
  const auto n = r.u64();
  if (n != names_.size()) {
    throw CheckpointError("checkpoint: it has " + std::to_string(n) + " signals, this simulation " +
                          std::to_string(names_.size()) + ": another scenario or build");
  }
  for (const auto& name : names_) {
    const std::string got = r.str();
    if (got != name)
      throw CheckpointError("checkpoint: signal '" + got + "' where this simulation has '" + name + "'");
  }
  r.f64s(current_, "the signal values");
  r.f64s(next_, "the signal values");
}

}  // namespace vmsim
