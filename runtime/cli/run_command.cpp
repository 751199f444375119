// `vmsim run` and `vmsim validate`.
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <exception>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "runtime/blocks/builtin.h"
#include "runtime/cli/commands.h"
#include "runtime/core/config_node.h"
#include "runtime/scenario/lockstep.h"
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

namespace {

// --batch-set's lanes: lane k's own KEY=VALUE assignments; an error message, or empty.
std::string parse_batch_sets(const std::vector<std::string>& given,
                             std::vector<std::vector<std::string>>& lanes) {
  for (const auto& g : given) {
    const auto colon = g.find(':');
    const std::string lane = g.substr(0, colon);
    // "K:" alone: lane K with the common options only
    const bool none = colon != std::string::npos && colon + 1 == g.size();
    if (colon == std::string::npos || lane.size() != 1 || lane[0] < '0' || lane[0] > '3' ||
        (!none && g.find('=', colon) == std::string::npos)) {
      return "--batch-set '" + g +
             "': expected LANE:KEY=VALUE (or LANE: alone) with LANE 0 to 3, e.g. 2:seed=7";
    }
    const auto k = static_cast<size_t>(lane[0] - '0');
    if (lanes.size() <= k) lanes.resize(k + 1);
    if (!none) lanes[k].push_back(g.substr(colon + 1));
  }
  return {};
}

bool sets_folder(const std::vector<std::string>& sets) {
  for (const auto& s : sets)
    if (s.rfind("outputs.folder=", 0) == 0) return true;
  return false;
}

// `vmsim run S --batch-set ...`: the lanes in lockstep, each with its own output folder.
int run_lockstep(const RunArgs& args) {
  const char* refused = !args.resume.empty()             ? "--resume"
                        : args.checkpoint_at_s           ? "--checkpoint-at"
                        : args.progress                  ? "--progress"
                        : !args.realtime_options.empty() ? args.realtime_options[0].c_str()
                                                         : nullptr;
  if (refused != nullptr) {
    std::fprintf(
        stderr,
        "vmsim run: %s cannot be combined with --batch-set (lockstep runs are SIL runs from the start)\n",
        refused);
    return kExitUsage;
  }
  std::vector<std::vector<std::string>> sets;
  if (const std::string err = parse_batch_sets(args.batch_set, sets); !err.empty()) {
    std::fprintf(stderr, "vmsim run: %s\n", err.c_str());
    return kExitUsage;
  }
  std::string base_out, name;
  try {  // the options every lane shares: checked once, and the folder the lanes' folders go in
    const auto base = Simulation::load(args.scenario, default_registry(), args.overrides);
    base_out = base->out_dir();
    name = base->name();
  } catch (const ConfigError& e) {
    std::fprintf(stderr, "vmsim run: %s\n", e.what());
    return kExitUsage;
  }
  int rc = kExitOk;
  std::vector<std::unique_ptr<Simulation>> sims(sets.size());
  std::vector<Simulation*> lanes(sets.size(), nullptr);  // null: the lane did not load
  for (size_t k = 0; k < sets.size(); ++k) {
    ScenarioOverrides ov = args.overrides;
    ov.set.insert(ov.set.end(), sets[k].begin(), sets[k].end());
    if (!sets_folder(sets[k])) ov.set.push_back("outputs.folder=" + base_out + "/lane" + std::to_string(k));
    try {
      sims[k] = Simulation::load(args.scenario, default_registry(), ov);
    } catch (const ConfigError& e) {
      std::fprintf(stderr, "vmsim run: lane %zu: %s\n", k, e.what());
      rc = kExitUsage;
      continue;
    }
    for (size_t j = 0; j < k; ++j) {
      if (lanes[j] != nullptr && std::filesystem::path(lanes[j]->out_dir()).lexically_normal() ==
                                     std::filesystem::path(sims[k]->out_dir()).lexically_normal()) {
        std::fprintf(stderr, "vmsim run: lanes %zu and %zu write to the same folder %s\n", j, k,
                     sims[k]->out_dir().c_str());
        return kExitUsage;
      }
    }
    lanes[k] = sims[k].get();
  }
  if (std::count(lanes.begin(), lanes.end(), nullptr) == static_cast<std::ptrdiff_t>(lanes.size())) return rc;
  std::unique_ptr<LockstepRun> batch;
  try {
    batch = std::make_unique<LockstepRun>(lanes);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "vmsim run: %s\n", e.what());
    return kExitUsage;
  }
  if (!args.quiet) {
    std::fprintf(stderr, "vmsim run %s: %zu lanes in lockstep in SIL (virtual time), output in %s/lane<k>\n",
                 name.c_str(), sets.size(), base_out.c_str());
    for (const auto& line : batch->describe()) std::fprintf(stderr, "  %s\n", line.c_str());
  }
  RunControl ctl;
  ctl.stop = stop_flag();
  FILE* null_out = nullptr;
  if (args.quiet) {
    null_out = std::fopen("/dev/null", "w");
    ctl.report = null_out != nullptr ? null_out : stderr;
  }
  std::vector<LockstepRun::Lane> results;
  try {
    results = batch->run(ctl);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vmsim run: %s\n", e.what());
    if (null_out != nullptr) std::fclose(null_out);
    return kExitFailure;
  }
  if (null_out != nullptr) std::fclose(null_out);
  for (size_t k = 0; k < results.size(); ++k) {
    if (lanes[k] == nullptr) continue;
    const LockstepRun::Lane& r = results[k];
    if (!r.error.empty()) {
      std::fprintf(stderr, "vmsim run: lane %zu: %s\n", k, r.error.c_str());
      std::printf("lane %zu: status: failed\n", k);
      rc = std::max(rc, kExitFailure);
      continue;
    }
    if (args.quiet && !r.report.failure.empty())
      std::fprintf(stderr, "vmsim run: lane %zu: FAILED: %s\n", k, r.report.failure.c_str());
    for (const auto& l : r.report.logs) std::printf("lane %zu: log: %s\n", k, l.c_str());
    if (!r.report.summary_path.empty())
      std::printf("lane %zu: summary: %s\n", k, r.report.summary_path.c_str());
    std::printf("lane %zu: status: %s\n", k, r.report.status.c_str());
    rc = std::max(rc, r.report.exit_code);
  }
  return rc;
}

}  // namespace

int run_scenario(const RunArgs& args) {
  install_signal_handlers();  // first: a signal while the scenario loads stops the run too
  if (!args.batch_set.empty()) return run_lockstep(args);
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
