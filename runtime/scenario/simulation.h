#pragma once

#include <atomic>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/core/config_node.h"
#include "runtime/core/registry.h"
#include "runtime/scenario/kinds.h"
#include "runtime/sched/loop.h"
#include "runtime/sched/scheduler.h"

namespace vmsim {

/// Values that override the scenario's, as `vmsim run` options give them. Each becomes a `--set`
/// assignment of the key named; `set` holds further "KEY=VALUE" assignments for any key.
struct ScenarioOverrides {
  std::optional<double> duration_s;      ///< duration_s
  std::optional<std::uint64_t> seed;     ///< seed
  std::optional<std::string> out_dir;    ///< outputs.folder
  std::optional<RunMode> mode;           ///< mode
  std::optional<double> speed;           ///< realtime.speed
  std::optional<OverrunPolicy> overrun;  ///< realtime.overrun
  std::optional<int> fifo_priority;      ///< realtime.fifo_priority
  std::optional<int> cpu;                ///< realtime.cpu
  std::optional<bool> lock_memory;       ///< realtime.lock_memory
  std::vector<std::string> set;          ///< "KEY=VALUE", any key by dotted path
  /// Everything above as KEY=VALUE assignments (the typed values first).
  std::vector<std::string> assignments() const;
};

/// How a run reports while it goes.
struct RunControl {
  const std::atomic<bool>* stop = nullptr;  ///< set by SIGINT/SIGTERM: finish the tick, stop
  std::atomic<bool>* dump = nullptr;        ///< set by SIGUSR1: print the statistics now
  bool progress = false;            ///< a throttled progress (SIL) or status (real time) line, to progress_to
  std::FILE* report = stderr;       ///< where warnings and statistics go
  std::FILE* progress_to = stderr;  ///< where the progress line goes
  /// SIL: write a checkpoint when simulated time reaches this [s], to checkpoint_path, and go on.
  std::optional<double> checkpoint_at_s;
  std::string checkpoint_path;
};

/// What a run produced.
struct RunReport {
  RunOutcome outcome;
  std::string status;   ///< "completed", "stopped" (signal, or a task asked) or "failed"
  std::string failure;  ///< diagnosis when failed
  std::string summary_path;
  std::vector<std::string> logs;  ///< final (or .part) output paths
  std::vector<std::string> warnings;
  std::string realtime_verdict;  ///< real-time runs: RealtimeVerdict::text (empty in SIL)
  int exit_code = 0;             ///< 0 completed or stopped, 1 failed
};

/// The scenario-wide settings, as loaded.
struct ScenarioSettings {
  std::string file, name, description, out_dir;
  RunMode mode = RunMode::kSil;
  double duration_s = 0.0;
  std::uint64_t seed = 0;
  double base_rate_hz = 2000.0;
  RealtimeOptions realtime;
  std::string automation_mode = "none";
  bool write_summary = true;
};

/// A task added to a scenario from outside its file (the Python module's tasks): built after the
/// scenario's blocks and before the rate table connects, at the row of a rate class (`rates:`).
struct ExternalTask {
  std::string rate_class;  ///< "automation", "controller" ... (`vmsim schema rates`)
  /// Builds the task; the context gives the mode, the rates and the seed. May throw.
  std::function<std::unique_ptr<Task>(const BuildContext& context)> build;
};

/// A bus signal as the simulation offers it.
struct SignalInfo {
  std::string name, unit, writer;
};

/// A scenario built into a runnable simulation, usable as a library object: load it, step it in
/// virtual time, read and write signals by name, checkpoint and restore it, or run it whole as
/// `vmsim run` does. Loading checks everything (schema, names, rates, files to replay) and creates
/// nothing on disk, so `vmsim validate` is load() alone.
class Simulation {
 public:
  /// Throws ConfigError ("FILE:LINE:COLUMN: KEY.PATH: message") for anything wrong.
  /// `tasks` are added to the scenario's own (ExternalTask).
  static std::unique_ptr<Simulation> load(const std::string& path, const Registry& registry,
                                          const ScenarioOverrides& overrides = {},
                                          std::span<const ExternalTask> tasks = {});
  /// The same from a parsed document (its overrides already applied).
  static std::unique_ptr<Simulation> load(const ConfigNode& root, const Registry& registry,
                                          std::span<const ExternalTask> tasks = {});
  ~Simulation();

  const ScenarioSettings& settings() const noexcept { return settings_; }
  const std::string& name() const noexcept { return settings_.name; }
  RunMode mode() const noexcept { return settings_.mode; }
  double duration_s() const noexcept { return settings_.duration_s; }
  std::uint64_t seed() const noexcept { return settings_.seed; }
  const std::string& out_dir() const noexcept { return settings_.out_dir; }
  const RealtimeOptions& realtime() const noexcept { return settings_.realtime; }
  Scheduler& scheduler() noexcept { return *sched_; }
  const Scheduler& scheduler() const noexcept { return *sched_; }
  /// The rate table, the model wiring and the outputs as text (for validate -v).
  std::string describe() const;

  // --- stepping in virtual time ------------------------------------------------------------
  /// Opens devices and files and starts helper threads (once; step() and run() call it).
  void start();
  /// Runs up to `ticks` base ticks in virtual time; fewer when the run ends (duration reached, a
  /// task failed or asked to stop). Returns the outcome so far.
  RunOutcome step(std::uint64_t ticks = 1);
  /// Steps until simulated time reaches t_s (or the run ends).
  RunOutcome run_until(double t_s);
  /// [s] simulated time: base ticks done times the base period.
  double time_s() const noexcept;
  std::uint64_t ticks() const noexcept { return sched_->ticks(); }
  /// The scenario's end: its duration reached, or a task failed or asked to stop.
  bool done() const noexcept;
  /// Closes the outputs and writes the summary after stepping (run() does it itself). `report`:
  /// where the statistics go (none when null). `signalled`: a run that ended before its duration
  /// was stopped by a signal (SIGINT/SIGTERM), not by the program stepping it.
  RunReport finish(std::FILE* report = nullptr, bool signalled = false);
  /// Creates the output folder and removes an earlier run's summary, as run() does first; for a
  /// program that steps the simulation itself. Throws std::runtime_error naming the folder.
  void prepare_outputs() const;
  /// Why this simulation cannot run in lockstep with others in one process (LockstepRun): not
  /// SIL, or a task that is not lockstep-safe ("task 'dds' (...)"); empty when it can.
  std::string lockstep_refusal() const;

  // --- signals -----------------------------------------------------------------------------
  std::vector<SignalInfo> signals() const;
  /// A bus signal's value as of the last tick. Throws std::invalid_argument naming close matches.
  double get(std::string_view name) const;
  /// Sets an operator channel (`operator.throttle`), a reference (`ref.speed_mps`) or a model's
  /// held input (`plant.tool_force_z_W_N`) from now on. Throws std::invalid_argument when no
  /// task holds that name.
  void set(std::string_view name, double value);

  // --- checkpoints -------------------------------------------------------------------------
  /// The whole run state (tick, bus, every task's state) as a versioned blob that names the build
  /// and the scenario. Throws CheckpointError when a task cannot save its state.
  std::vector<std::uint8_t> checkpoint() const;
  /// Why this simulation cannot be checkpointed ("task 'operator': source 'station' ..."), or
  /// empty when it can (a trial save, non-RT).
  std::string checkpoint_refusal() const;
  /// Continues from a checkpoint of this scenario and build (it starts the simulation first, so
  /// that sources opened at the start keep the restored state). Throws CheckpointError for another
  /// scenario, another build or a damaged blob.
  void restore(std::span<const std::uint8_t> blob);
  /// A fingerprint of what the checkpoint must match: the rate table, the signals, the models
  /// with their parameters.
  std::string fingerprint() const;

  // --- whole runs --------------------------------------------------------------------------
  /// Starts, runs the loop to the end (SIL, or real time against `clock`), closes the outputs,
  /// writes `summary.json` and prints the statistics to control.report.
  RunReport run(Clock& clock, const RunControl& control = {});

 private:
  Simulation() = default;
  friend struct ScenarioLoader;
  std::uint64_t total_ticks() const noexcept;
  RunOutcome run_sil_with_checkpoint(Loop& loop, std::uint64_t ticks, const RunControl& control);
  /// `real_time`: the loop ran against the wall clock (run() in real-time mode), so the report
  /// has a verdict on keeping it.
  RunReport report(const RunOutcome& outcome, const Loop& loop, bool real_time,
                   std::vector<std::string> warnings, std::FILE* out);

  ScenarioSettings settings_;
  std::unique_ptr<Scheduler> sched_;
  std::unique_ptr<Clock> step_clock_;  // times the tasks in step(); virtual time is the tick
  std::unique_ptr<Loop> loop_;         // of step(): one loop, so its statistics cover every step
  RunOutcome last_;
  bool started_ = false, ended_ = false;
};

/// Build and format of checkpoints: a blob starts with "VMSIMCKP", this version and the build's id.
inline constexpr std::uint64_t kCheckpointVersion = 1;
/// This build's id: the vmsim version and a hash of the generated models' tables.
std::string build_id();

}  // namespace vmsim
