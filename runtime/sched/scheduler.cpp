#include "runtime/sched/scheduler.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace vmsim {

Scheduler::Scheduler(double base_rate_hz) : base_rate_hz_(base_rate_hz), io_(bus_, 1.0 / base_rate_hz) {
  if (!(base_rate_hz > 0.0) || !std::isfinite(base_rate_hz)) {
    throw std::invalid_argument("base rate must be a positive number of Hz");
  }
}

Task& Scheduler::add(std::unique_ptr<Task> task, const TaskSpec& spec) {
  if (connected_) throw std::logic_error("Scheduler::add after connect()");
  const std::string name(task->name());
  if (find(name) >= 0) throw std::invalid_argument("task '" + name + "' is in the rate table twice");
  if (spec.divisor < 1) {
    throw std::invalid_argument("task '" + name + "': rate divisor must be >= 1, got " +
                                std::to_string(spec.divisor));
  }
  if (!(spec.budget_s >= 0.0)) throw std::invalid_argument("task '" + name + "': budget must be >= 0 s");
  Task& ref = *task;
  entries_.push_back(
      {std::move(task), spec, static_cast<std::int64_t>(std::llround(spec.budget_s * 1e9)), entries_.size()});
  return ref;
}

int Scheduler::find(std::string_view name) const noexcept {
  for (size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].task->name() == name) return static_cast<int>(i);
  }
  return -1;
}

std::vector<int> Scheduler::added_order() const {
  std::vector<int> order(entries_.size());
  for (size_t i = 0; i < entries_.size(); ++i) order[entries_[i].added] = static_cast<int>(i);
  return order;
}

void Scheduler::connect() {
  if (connected_) return;
  // Rate-monotonic: computing tasks before observers, then the highest rate, then priority.
  std::stable_sort(entries_.begin(), entries_.end(), [](const Entry& a, const Entry& b) {
    if (a.task->observer() != b.task->observer()) return !a.task->observer();
    if (a.spec.divisor != b.spec.divisor) return a.spec.divisor < b.spec.divisor;
    return a.spec.priority > b.spec.priority;
  });
  for (int pass = 0; pass < 2; ++pass) {
    for (auto& e : entries_) {
      try {
        if (pass == 0) {
          e.task->declare(bus_);
        } else {
          e.task->connect(bus_);
        }
      } catch (const std::exception& ex) {
        throw TaskError(std::string(e.task->name()), ex.what());
      }
    }
  }
  stats_.assign(entries_.size(), TaskStats{});
  connected_ = true;
}

bool Scheduler::run(size_t i, Clock& clock, std::int64_t& t_ns) noexcept {
  Entry& e = entries_[i];
  if (tick_ % static_cast<std::uint64_t>(e.spec.divisor) != 0) return true;
  io_.period_s_ = e.spec.divisor / base_rate_hz_;
  io_.failed_ = false;
  if (t_ns < 0) t_ns = clock.now_ns();
  e.task->step(io_);
  // one clock read per task: its end is the next task's start (the bookkeeping between them, a
  // few ns, is counted to the next)
  const std::int64_t end_ns = clock.now_ns();
  const std::int64_t dt = end_ns - t_ns;
  t_ns = end_ns;
  TaskStats& s = stats_[i];
  ++s.runs;
  s.exec.record(dt);
  if (e.budget_ns > 0 && dt > e.budget_ns) ++s.budget_overruns;
  if (io_.failed_ && failed_ < 0) failed_ = static_cast<int>(i);
  return !io_.failed_;
}

Scheduler::TickResult Scheduler::tick(Clock& clock) noexcept {
  io_.tick_ = tick_;
  io_.stop_ = false;
  failed_ = -1;
  const size_t n = entries_.size();
  size_t i = 0;
  std::int64_t t_ns = -1;  // read when the first due task starts
  for (; i < n && !entries_[i].task->observer(); ++i) run(i, clock, t_ns);
  bus_.latch();
  t_ns = -1;  // the latch is nobody's time
  for (; i < n; ++i) run(i, clock, t_ns);
  ++tick_;
  if (failed_ >= 0) return TickResult::kFailed;
  return io_.stop_ ? TickResult::kStopRequested : TickResult::kOk;
}

void Scheduler::finish() noexcept {
  if (finished_) return;
  finished_ = true;
  for (auto& e : entries_) e.task->finish();
}

void Scheduler::copy_stats(std::vector<TaskStats>& out) const noexcept {
  const size_t n = std::min(out.size(), stats_.size());
  for (size_t i = 0; i < n; ++i) out[i] = stats_[i];
}

std::string Scheduler::table() const {
  std::string s = "  task              rate [Hz]  divisor  budget [us]  priority  phase\n";
  char line[160];
  for (const auto& e : entries_) {
    std::snprintf(line, sizeof line, "  %-16s %10.6g %8d %12.0f %9d  %s\n",
                  std::string(e.task->name()).c_str(), base_rate_hz_ / e.spec.divisor, e.spec.divisor,
                  e.spec.budget_s * 1e6, e.spec.priority, e.task->observer() ? "observe" : "compute");
    s += line;
  }
  return s;
}

std::string Scheduler::save(StateWriter& w) const {
  w.tag("scheduler");
  w.u64(tick_);
  w.u64(entries_.size());
  bus_.save(w);
  for (const auto& e : entries_) {
    w.tag(e.task->name());
    if (!e.task->save(w)) return std::string(e.task->name());
  }
  return {};
}

void Scheduler::restore(StateReader& r) {
  r.tag("scheduler");
  const auto tick = r.u64();
  const auto n = r.u64();
  if (n != entries_.size()) {
    throw CheckpointError("checkpoint: it has " + std::to_string(n) + " tasks, this simulation " +
                          std::to_string(entries_.size()) + ": another scenario or build");
  }
  bus_.restore(r);
  for (auto& e : entries_) {
    r.tag(e.task->name());
    e.task->restore(r);
  }
  tick_ = tick;
}

}  // namespace vmsim
