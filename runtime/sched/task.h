#pragma once

#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <string_view>

#include "runtime/core/state_io.h"
#include "runtime/sched/signal_bus.h"

/// The scheduler's task contract: what the plant, controllers, operator input, logging and the
/// other libraries' tasks (HAL polling, DDS publishing) implement.
namespace vmsim {

/// What a task sees while it runs. Everything here is real-time safe.
class TaskIo {
 public:
  TaskIo(SignalBus& bus, double base_period_s) noexcept : bus_(&bus), base_period_s_(base_period_s) {}

  /// [s] time of this tick (tick * base period): virtual in SIL, the schedule's time in real time.
  double t_s() const noexcept { return static_cast<double>(tick_) * base_period_s_; }
  /// Base ticks since the start.
  std::uint64_t tick() const noexcept { return tick_; }
  /// [s] this task's period (its rate divisor times the base period).
  double period_s() const noexcept { return period_s_; }

  /// Values as of the end of the previous base tick (computing tasks) or of this tick (observers).
  double read(SignalId id) const noexcept { return bus_->read(id); }
  /// Visible to every task from the next base tick on. Observers must not write.
  void write(SignalId id, double v) noexcept { bus_->write(id, v); }

  /// Stops the run at the end of this tick as a failure; the scheduler then asks the task's
  /// failure() for the diagnosis (so nothing is formatted here).
  void fail() noexcept { failed_ = true; }
  /// Stops the run at the end of this tick as a normal end (e.g. a replay that ran out).
  void request_stop() noexcept { stop_ = true; }

 private:
  friend class Scheduler;
  SignalBus* bus_;
  double base_period_s_;
  double period_s_ = 0.0;
  std::uint64_t tick_ = 0;
  bool failed_ = false;
  bool stop_ = false;
};

/// One periodic piece of work. Lifecycle: construct (may throw on bad configuration) ->
/// declare() then connect() once each, non-RT (every task declares before any connects, so the
/// order of tasks does not matter) -> start() once, non-RT, when a run begins (`vmsim validate` stops
/// before it) -> step() at its rate from the loop thread, real-time safe -> finish() once,
/// non-RT, also after a failure or a stop (flush and close here).
class Task {
 public:
  virtual ~Task() = default;
  /// Short unique name: the key of the task in the rate table and the statistics.
  virtual std::string_view name() const noexcept = 0;
  /// Adds the signals the task writes (bus.add). May allocate and throw.
  virtual void declare(SignalBus& bus) { (void)bus; }
  /// Looks up the signals the task reads (bus.require). May allocate and throw (std::exception
  /// with a message naming what is wrong).
  virtual void connect(const SignalBus& bus) = 0;
  /// Opens devices and files, starts helper threads. May throw.
  virtual void start() {}
  /// One period. Never blocks, never allocates, never throws.
  virtual void step(TaskIo& io) noexcept = 0;
  /// After the last tick. Non-RT.
  virtual void finish() noexcept {}
  /// Why the task called io.fail() (non-RT, after the run).
  virtual std::string failure() const { return {}; }

  /// An observer runs after the tick's latch, sees that tick's values and writes none (logs,
  /// publishers); a computing task runs before it. Fixed for the task's life.
  virtual bool observer() const noexcept { return false; }

  /// Saves everything step() changes (states, filters, counters, random generators), for a
  /// checkpoint between ticks (non-RT). Returns false when the task's state cannot be saved (a
  /// device or a network peer it cannot rewind): the checkpoint is then refused, naming the task.
  virtual bool save(StateWriter& w) const {
    (void)w;
    return false;
  }
  /// Reads back what save() wrote (the task was built from the same scenario). Throws CheckpointError.
  virtual void restore(StateReader& r) { (void)r; }
  /// Why save() returns false, for the refusal's message.
  virtual std::string save_refusal() const { return "its state cannot be saved"; }

  /// True when several instances of the task, each in its own scenario instance, can run side by
  /// side in one process in lockstep (runtime/scenario/lockstep.h): everything step() uses is the
  /// instance's own, with no device, network participant, writer thread or global shared with
  /// another instance. Non-RT.
  virtual bool lockstep_safe() const { return false; }

  /// Sets a value the task holds, from outside the loop between ticks (an operator channel, a
  /// reference, a held model input); true when the task owns `name`. Non-RT.
  virtual bool set_value(std::string_view name, double value) {
    (void)name;
    (void)value;
    return false;
  }

  /// What `vmsim validate -v` prints about the task (its wiring, its files), or empty.
  virtual std::string describe() const { return {}; }
  /// Adds the task's part of the run summary (summary.json), e.g. an entry of "models" or "logs".
  virtual void summarize(nlohmann::json& summary) const { (void)summary; }
  /// Ends the task's outputs after the run, after finish(): final names when `complete`, else
  /// what was written stays, marked incomplete. Returns an error message, or empty. Non-RT.
  virtual std::string close_outputs(bool complete) {
    (void)complete;
    return {};
  }
};

}  // namespace vmsim
