#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "runtime/scenario/simulation.h"

namespace CLI {
class App;
}

// The built-in subcommands of `vmsim` (internal to the CLI).
namespace vmsim::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;  // the simulation failed (non-finite state, overrun stop, I/O error)
inline constexpr int kExitUsage = 2;    // bad command line or input (scenario errors included)

struct RunArgs {
  std::string scenario;
  ScenarioOverrides overrides;
  bool progress = false;
  bool quiet = false;
  std::optional<double> checkpoint_at_s;  ///< --checkpoint-at
  std::string checkpoint_out;             ///< --checkpoint-out (default OUT/checkpoint.vmsimckp)
  std::string resume;                     ///< --resume
  /// The real-time options given (--speed, --fifo ...): refused unless the run is in real time.
  std::vector<std::string> realtime_options;
  /// --batch-set "LANE:KEY=VALUE": run lanes 0 .. the largest LANE in lockstep (LockstepRun).
  std::vector<std::string> batch_set;
};
int run_scenario(const RunArgs& args);
int validate_scenarios(const std::vector<std::string>& files, const std::vector<std::string>& set,
                       bool verbose);
/// `vmsim schema [NAME] [--markdown]`.
int print_schema(const Registry& registry, const std::string& name, bool markdown);

struct BenchArgs {
  std::string scenario = "scenarios/vehicle_demo.yaml";
  double sil_duration_s = 20.0;
  int steps = 2000;  ///< calls per repetition of each step-cost measurement
  double rt_seconds = 10.0;
  int fifo_priority = 0;
  bool skip_realtime = false;
  bool skip_cyclictest = false;
  std::string json_path;
};
int run_bench(const BenchArgs& args);

/// After a failed parse: "vmsim run: unknown option '--mdoe' (did you mean '--mode'?); ..." for the
/// first argument the deepest subcommand reached did not take, or "" when every argument was taken.
std::string unknown_argument_message(const CLI::App& root);

/// Installs SIGINT/SIGTERM (stop after the tick) and SIGUSR1 (statistics now) handlers.
void install_signal_handlers();
const std::atomic<bool>* stop_flag();
std::atomic<bool>* dump_flag();

}  // namespace vmsim::cli
