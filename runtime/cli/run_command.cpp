// `vmsim run` and `vmsim validate`.
#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <exception>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "runtime/blocks/builtin.h"
#include "runtime/cli/commands.h"
#include "runtime/core/config_node.h"
#include "runtime/sched/clock.h"

namespace vmsim::cli {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<bool> g_dump{false};

extern "C" void on_stop_signal(int sig) {
  if (g_stop.load()) {
    // A second Ctrl-C: the run did not stop in time; leave the default way.
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
  g_stop.store(true);
}
extern "C" void on_dump_signal(int) { g_dump.store(true); }

}  // namespace

void install_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = 0;  // no SA_RESTART: the loop's sleep returns at once and sees the flag
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  struct sigaction su {};
  su.sa_handler = on_dump_signal;
  sigemptyset(&su.sa_mask);
  su.sa_flags = SA_RESTART;
  sigaction(SIGUSR1, &su, nullptr);
  // Past a file-size limit (ulimit -f) a write fails with EFBIG and the log reports it, instead of
  // the process being killed.
  std::signal(SIGXFSZ, SIG_IGN);
}
const std::atomic<bool>* stop_flag() { return &g_stop; }
std::atomic<bool>* dump_flag() { return &g_dump; }

namespace {

bool read_blob(const std::string& path, std::vector<std::uint8_t>& out) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return false;
  out.assign(std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>());
  return true;
}

// Checks and applies --resume and --checkpoint-at; an error message, or empty.
std::string prepare_checkpoints(Simulation& sim, const RunArgs& args, RunControl& ctl) {
  if (!args.resume.empty()) {
    std::vector<std::uint8_t> blob;
    if (!read_blob(args.resume, blob)) return "--resume " + args.resume + ": cannot read the file";
    try {
      sim.restore(blob);
    } catch (const CheckpointError& e) {
      return "--resume " + args.resume + ": " + e.what();
    }
  }
  if (!args.checkpoint_at_s) {
    if (!args.checkpoint_out.empty()) return "--checkpoint-out needs --checkpoint-at";
    return {};
  }
  const double at = *args.checkpoint_at_s;
  if (sim.mode() != RunMode::kSil) return "--checkpoint-at: checkpoints are taken in SIL runs (--mode sil)";
  if (const std::string why = sim.checkpoint_refusal(); !why.empty()) return "--checkpoint-at: " + why;
  if (at < sim.time_s() || at > sim.duration_s()) {
    char b[200];
    std::snprintf(b, sizeof b, "--checkpoint-at %g: outside the run (%g to %g s)", at, sim.time_s(),
                  sim.duration_s());
    return b;
  }
  ctl.checkpoint_at_s = at;
  ctl.checkpoint_path = args.checkpoint_out.empty()
                            ? (std::filesystem::path(sim.out_dir()) / "checkpoint.vmsimckp").string()
                            : args.checkpoint_out;
  return {};
}

}  // namespace

int run_scenario(const RunArgs& args) {
  install_signal_handlers();  // first: a signal while the scenario loads stops the run too
  std::unique_ptr<Simulation> sim;
  try {
    sim = Simulation::load(args.scenario, default_registry(), args.overrides);
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "vmsim run: %s\n", e.what());
    return kExitUsage;
  }
  if (!args.realtime_options.empty() && sim->mode() != RunMode::kRealtime) {
    std::string names;
    for (const auto& o : args.realtime_options) names += (names.empty() ? "" : ", ") + o;
    const bool one = args.realtime_options.size() == 1;
    std::fprintf(stderr,
                 "vmsim run: %s %s to real-time runs only, and this one is in SIL (%s); run with --mode "
                 "realtime or leave %s out\n",
                 names.c_str(), one ? "applies" : "apply",
                 args.overrides.mode ? "--mode sil" : "the scenario's mode", one ? "it" : "them");
    return kExitUsage;
  }
  RunControl ctl;
  if (const std::string err = prepare_checkpoints(*sim, args, ctl); !err.empty()) {
    std::fprintf(stderr, "vmsim run: %s\n", err.c_str());
    return kExitUsage;
  }
  MonotonicClock clock;
  ctl.stop = stop_flag();
  ctl.dump = dump_flag();
  // On a terminal by default: the status line of every real-time run, the progress of long SIL runs.
  ctl.progress = args.progress || (!args.quiet && isatty(STDERR_FILENO) != 0 &&
                                   (sim->mode() == RunMode::kRealtime || sim->duration_s() >= 60.0));
  if (!args.quiet) {
    std::fprintf(
        stderr, "vmsim run %s: %.3f s %s, seed %llu, output in %s/%s\n", sim->name().c_str(),
        sim->duration_s(), sim->mode() == RunMode::kSil ? "in SIL (virtual time)" : "in real time",
        static_cast<unsigned long long>(sim->seed()), sim->out_dir().c_str(),
        args.resume.empty() ? "" : (", resumed at t = " + std::to_string(sim->time_s()) + " s").c_str());
  }
  FILE* null_out = nullptr;
  if (args.quiet) {
    null_out = std::fopen("/dev/null", "w");
    ctl.report = null_out != nullptr ? null_out : stderr;
  }
  RunReport rep;
  try {
    rep = sim->run(clock, ctl);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vmsim run: %s\n", e.what());
    if (null_out != nullptr) std::fclose(null_out);
    return kExitFailure;
  }
  if (null_out != nullptr) std::fclose(null_out);
  if (args.quiet && !rep.failure.empty())
    std::fprintf(stderr, "vmsim run: FAILED: %s\n", rep.failure.c_str());
  for (const auto& l : rep.logs) std::printf("log: %s\n", l.c_str());
  if (!rep.summary_path.empty()) std::printf("summary: %s\n", rep.summary_path.c_str());
  if (!rep.realtime_verdict.empty()) std::printf("real time: %s\n", rep.realtime_verdict.c_str());
  std::printf("status: %s\n", rep.status.c_str());
  return rep.exit_code;
}

int validate_scenarios(const std::vector<std::string>& files, const std::vector<std::string>& set,
                       bool verbose) {
  int bad = 0;
  ScenarioOverrides ov;
  ov.set = set;
  for (const auto& f : files) {
    try {
      const auto sim = Simulation::load(f, default_registry(), ov);
      std::printf("%s: OK\n", f.c_str());
      if (verbose) std::printf("%s", sim->describe().c_str());
    } catch (const ConfigError& e) {
      std::fprintf(stderr, "%s\n", e.what());
      ++bad;
    }
  }
  return bad == 0 ? kExitOk : kExitUsage;
}

}  // namespace vmsim::cli
