// vmsim: the command-line front end.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include <functional>
#include <utility>

#include "runtime/blocks/builtin.h"
#include "runtime/cli/checks.h"
#include "runtime/cli/commands.h"
#include "runtime/cli/extension.h"
#include "runtime/cli/library_kinds.h"
#include "runtime/model/model_instance.h"
#include "runtime/scenario/report.h"

// Entry points of the libraries linked in with vmsim_add_extension() (runtime/CMakeLists.txt).
#define VMSIM_EXTENSION(name) void vmsim_extension_##name(vmsim::Extension& ext);
#include "vmsim_extensions.inc"
#undef VMSIM_EXTENSION

namespace {

using vmsim::cli::kExitFailure;
using vmsim::cli::kExitOk;
using vmsim::cli::kExitUsage;

const char* kExitCodes =
    "Exit codes: 0 success (also a run stopped by SIGINT/SIGTERM), 1 simulation or I/O failure "
    "(non-finite state, overrun with policy stop, write error), 2 bad command line or input (scenario "
    "errors).";

vmsim::OverrunPolicy parse_overrun(const std::string& s) {
  if (s == "stop") return vmsim::OverrunPolicy::kStop;
  if (s == "catch_up") return vmsim::OverrunPolicy::kCatchUp;
  return vmsim::OverrunPolicy::kSkip;
}

int list_models(const std::string& name) {
  for (const auto* m : vmsim::builtin_models()) {
    if (!name.empty() && name != m->name) continue;
    std::printf("%s: %s\n  sources: %s\n  generator: %s; baked-in solver %s at %g s\n", m->name,
                m->description, m->sources, m->generator, m->baked_solver, m->baked_step_s);
    if (name.empty()) {
      std::printf("  %d states, %d inputs, %d outputs, %d parameters (vmsim models %s lists them)\n\n",
                  m->num_states, m->num_inputs, m->num_outputs, m->num_params, m->name);
      continue;
    }
    std::printf("\nstates (%d):\n%s", m->num_states,
                vmsim::describe_signals(m->states, m->num_states).c_str());
    std::printf("\ninputs (%d):\n%s", m->num_inputs,
                vmsim::describe_signals(m->inputs, m->num_inputs).c_str());
    std::printf("\noutputs (%d):\n%s", m->num_outputs,
                vmsim::describe_signals(m->outputs, m->num_outputs).c_str());
    std::printf("\nparameters (%d):\n", m->num_params);
    for (int i = 0; i < m->num_params; ++i) {
      const auto& p = m->params[i];
      std::printf("  %-36s %14.6g %-10s %-20s %s  (%s)\n", p.name, p.default_value, p.unit,
                  vmsim::format_range(p).c_str(), p.description, p.source);
    }
    return kExitOk;
  }
  if (!name.empty()) {
    std::fprintf(stderr, "vmsim models: no model named '%s' (vmsim models lists them)\n", name.c_str());
    return kExitUsage;
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  // A run honours SIGINT/SIGTERM from its first instant (also while the scenario loads).
  if (argc > 1 && std::string(argv[1]) == "run") vmsim::cli::install_signal_handlers();
  CLI::App app{"vmsim: real-time simulator of large vehicle manipulators"};
  app.footer(kExitCodes);
  app.require_subcommand(0, 1);
  app.set_version_flag("--version", "vmsim " + vmsim::version_text());

  std::string model_name;
  auto* models =
      app.add_subcommand("models", "list the generated models, or one model's signals and parameters");
  models->add_option("model", model_name, "model name");
  models->footer(kExitCodes);

  // vmsim run SCENARIO
  vmsim::cli::RunArgs ra;
  std::string mode, overrun;
  double duration = 0, speed = 0;
  std::uint64_t seed = 0;
  std::string out_dir;
  int fifo = 0, cpu = -1;
  bool mlock = false;
  auto* run = app.add_subcommand("run", "run a scenario (scenarios/*.yaml) in SIL or in real time");
  run->add_option("scenario", ra.scenario, "scenario file")->required();
  auto* o_mode = run->add_option("--mode", mode, "sil (virtual time, as fast as possible) or realtime")
                     ->check(CLI::IsMember({"sil", "realtime"}));
  auto* o_speed =
      run->add_option("--speed", speed, "real-time mode: simulated seconds per wall second (0.5, 2 ...)")
          ->check(CLI::Range(0.01, 100.0));
  auto* o_out =
      run->add_option("--out", out_dir, "output folder (logs, summary.json); default from the scenario");
  auto* o_dur = run->add_option("--duration", duration, "simulated time [s], instead of the scenario's")
                    ->check(CLI::Range(0.0, 1e7));
  auto* o_seed = run->add_option("--seed", seed, "seed of every random source, instead of the scenario's")
                     ->check(vmsim::cli::seed_check());
  auto* o_over =
      run->add_option("--overrun", overrun, "real-time overrun policy: skip (default), catch_up, stop")
          ->check(CLI::IsMember({"skip", "catch_up", "stop"}));
  auto* o_fifo = run->add_option("--fifo", fifo, "real-time mode: SCHED_FIFO priority 1..99 for the loop")
                     ->check(CLI::Range(1, 99));
  auto* o_cpu =
      run->add_option("--cpu", cpu, "real-time mode: pin the loop to this CPU")->check(CLI::Range(0, 1023));
  auto* o_mlock = run->add_flag("--mlock", mlock, "real-time mode: mlockall() before the loop");
  run->add_option("--set", ra.overrides.set,
                  "KEY=VALUE: any scenario key by its dotted path, list items by index, e.g. "
                  "model[0].params.boom_mass_kg=2000 or operator.sources.human.delay_s=0.3 (repeatable; "
                  "checked like the file)");
  run->add_option_function<std::string>(
         "--record",
         [&ra](const std::string& file) {
           // a log of kind mcap, appended to outputs.logs: the file goes into the output folder
           ra.overrides.set.push_back("outputs.logs[+]={kind: mcap, file: '" + file + "', signals: '*'}");
         },
         "also record the run as MCAP (every DDS topic and all bus signals; Foxglove, PlotJuggler and ros2 "
         "bag read it) to FILE in the output folder (docs/recording.md)")
      ->type_name("FILE")
      ->check([](const std::string& f) -> std::string {
        if (f.empty() || f.find('/') != std::string::npos || f.find('\'') != std::string::npos)
          return "--record: a file name for the output folder (--out), without '/' or quotes: '" + f + "'";
        return {};
      });
  run->add_option(
         "--batch-set", ra.batch_set,
         "LANE:KEY=VALUE: run up to four variants of the scenario at once in lockstep, lanes 0 to the "
         "largest LANE given, each with the --set options plus its own (repeatable; LANE: alone adds none), "
         "its "
         "output in OUT/lane<LANE>; the models they share advance together, four per vector instruction, "
         "with "
         "the results each lane gives alone (docs/studies.md)")
      ->type_name("LANE:KEY=VALUE");
  run->add_option("--checkpoint-at", ra.checkpoint_at_s,
                  "SIL: save the whole run state when simulated time reaches T [s], and go on")
      ->check(CLI::Range(0.0, 1e7));
  run->add_option("--checkpoint-out", ra.checkpoint_out,
                  "where --checkpoint-at writes (default OUT/checkpoint.vmsimckp)");
  run->add_option(
         "--resume", ra.resume,
         "continue from a checkpoint of this scenario and build (its logs start at the checkpoint's time)")
      ->check(CLI::ExistingFile);
  run->add_flag(
      "--progress", ra.progress,
      "print a progress line to stderr, in real time a status line with the overruns (default: on a "
      "terminal, for real-time runs and SIL runs of 60 s or more; also with -q)");
  run->add_flag("-q,--quiet", ra.quiet,
                "print no statistics and no default progress line (the summary and the real-time verdict "
                "are still written)");
  run->footer(std::string("SIGINT/SIGTERM finish the tick, flush the logs, print the statistics and exit 0; "
                          "SIGUSR1 prints the statistics without stopping.\n") +
              kExitCodes);

  // vmsim validate SCENARIO...
  std::vector<std::string> vfiles;
  bool verbose = false;
  auto* val = app.add_subcommand("validate", "check scenario files against the schema; nothing runs");
  val->add_option("scenarios", vfiles, "scenario files")->required();
  val->add_flag("-v,--verbose", verbose, "also print the rate table, the model wiring and the outputs");
  std::vector<std::string> vset;
  val->add_option("--set", vset, "KEY=VALUE overrides, as for vmsim run (repeatable)");

  // vmsim schema [NAME]
  std::string schema_name;
  bool schema_md = false;
  auto* schema =
      app.add_subcommand("schema",
                         "the keys of a scenario block or a configuration file: type, unit, range, "
                         "default, meaning");
  schema->add_option(
      "name", schema_name,
      "a block (model, operator, drive, csv, human, dds ...), a section (scenario, rates, realtime, "
      "outputs), a configuration file (rig-file) or CATEGORY/KIND; without it, the list");
  schema->add_flag("--markdown", schema_md, "print a Markdown table (as in docs/)");
  schema->footer(kExitCodes);
  val->footer(kExitCodes);

  // vmsim bench
  vmsim::cli::BenchArgs ba;
  auto* bench =
      app.add_subcommand("bench", "benchmarks: model step cost, SIL real-time factor, wake-up latency");
  bench->add_option("--scenario", ba.scenario, "scenario for the SIL and real-time parts")
      ->capture_default_str();
  bench->add_option("--sil-duration", ba.sil_duration_s, "simulated seconds of the SIL run")
      ->check(CLI::Range(0.1, 1e5))
      ->capture_default_str();
  bench->add_option("--steps", ba.steps, "model steps per repetition of each step-cost measurement")
      ->check(CLI::Range(1, 10000000))
      ->capture_default_str();
  bench->add_option("--rt-seconds", ba.rt_seconds, "seconds of the real-time and cyclictest runs")
      ->check(CLI::Range(0.1, 3600.0))
      ->capture_default_str();
  bench
      ->add_option("--fifo", ba.fifo_priority, "SCHED_FIFO priority for both real-time runs (0: SCHED_OTHER)")
      ->check(CLI::Range(0, 99));
  bench->add_flag("--no-realtime", ba.skip_realtime, "skip the real-time and cyclictest runs");
  bench->add_flag("--no-cyclictest", ba.skip_cyclictest, "skip cyclictest");
  bench->add_option("--json", ba.json_path, "also write the results to this JSON file");
  bench->footer(kExitCodes);

  // The scenario kinds and the subcommands of the libraries linked in.
  vmsim::register_library_kinds(vmsim::default_registry());
  std::vector<std::pair<CLI::App*, std::function<int()>>> ext_commands;
  vmsim::Extension ext{app, vmsim::default_registry(), [&](CLI::App* sub, std::function<int()> fn) {
                         ext_commands.emplace_back(sub, std::move(fn));
                       }};
#define VMSIM_EXTENSION(name) vmsim_extension_##name(ext);
#include "vmsim_extensions.inc"
#undef VMSIM_EXTENSION
  (void)ext;

  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a subcommand that did its work inside parse() (vmsim devices) failed
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() != 0) {
      // A misspelt subcommand or option: name it and the closest spelling.
      if (const std::string why = vmsim::cli::unknown_argument_message(app); !why.empty()) {
        std::fprintf(stderr, "%s\n", why.c_str());
        return kExitUsage;
      }
    }
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitUsage;
  }

  try {
    if (*models) return list_models(model_name);
    if (*run) {
      auto& ov = ra.overrides;
      if (*o_mode) ov.mode = mode == "sil" ? vmsim::RunMode::kSil : vmsim::RunMode::kRealtime;
      if (*o_speed) ov.speed = speed;
      if (*o_out) ov.out_dir = out_dir;
      if (*o_dur) ov.duration_s = duration;
      if (*o_seed) ov.seed = seed;
      if (*o_over) ov.overrun = parse_overrun(overrun);
      if (*o_fifo) ov.fifo_priority = fifo;
      if (*o_cpu) ov.cpu = cpu;
      if (*o_mlock) ov.lock_memory = mlock;
      for (const CLI::Option* o : {o_speed, o_over, o_fifo, o_cpu, o_mlock})
        if (*o) ra.realtime_options.push_back(o->get_name());
      return vmsim::cli::run_scenario(ra);
    }
    if (*val) return vmsim::cli::validate_scenarios(vfiles, vset, verbose);
    if (*schema) return vmsim::cli::print_schema(vmsim::default_registry(), schema_name, schema_md);
    if (*bench) return vmsim::cli::run_bench(ba);
    for (auto& [sub, fn] : ext_commands) {
      if (*sub) return fn();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vmsim: %s\n", e.what());
    return kExitFailure;
  }
  std::fprintf(stderr, "%s", app.help().c_str());
  return kExitUsage;
}
