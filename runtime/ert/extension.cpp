// The ERT adapter's part of the `vmsim` command: `vmsim ert init` (its scenario kind `ert` and the
// model YAML's schema are in kinds.cpp, for every front end).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

#include "runtime/cli/extension.h"
#include "runtime/ert/ert_init.h"

namespace {

int run_init(const vmsim::ert::InitOptions& o) {
  try {
    const vmsim::ert::InitResult r = vmsim::ert::init_model(o);
    std::printf("vmsim ert init: %s\n", r.notes.empty() ? r.model.c_str() : r.notes.front().c_str());
    for (std::size_t i = 1; i < r.notes.size(); ++i) std::printf("  %s\n", r.notes[i].c_str());
    std::printf("built: %s\n  %s\nsources:", r.library.c_str(), r.command.c_str());
    for (const auto& s : r.sources) std::printf(" %s", s.c_str());
    std::printf("\nwrote: %s (the model's interface)\n       %s (a starter scenario)\n", r.yaml.c_str(),
                r.scenario.c_str());
    std::printf("check in %s:\n", r.yaml.c_str());
    for (const auto& c : r.checks) std::printf("  - %s\n", c.c_str());
    std::printf("then: vmsim validate -v %s; vmsim run %s\n", r.scenario.c_str(), r.scenario.c_str());
    return 0;
  } catch (const vmsim::ert::InitRefusal& e) {
    std::fprintf(stderr, "vmsim ert init: %s\n", e.what());
    return 2;
  } catch (const vmsim::ert::InitBuildError& e) {
    std::fprintf(stderr, "vmsim ert init: %s\n", e.what());
    return 1;
  }
}

}  // namespace

void vmsim_extension_ert(vmsim::Extension& ext) {
  auto* ert =
      ext.app.add_subcommand("ert", "Embedded Coder models: `vmsim ert init DIR` reads generated code");
  ert->require_subcommand(1);
  auto opts = std::make_shared<vmsim::ert::InitOptions>();
  auto* init = ert->add_subcommand(
      "init",
      "read an Embedded Coder code folder (model.h, model.c, defines.txt, rtwtypes.h), build its shared "
      "library and write its model YAML and a starter scenario, saying what to check");
  init->add_option("dir", opts->dir, "the generated folder (model_ert_rtw)")
      ->required()
      ->check(CLI::ExistingDirectory);
  init->add_option("--out", opts->out,
                   "where the library, MODEL.yaml and MODEL_scenario.yaml go (default: DIR)");
  init->add_option("--model", opts->model,
                   "the model's name (default: defines.txt's MODEL, or the folder's one model)");
  init->add_option("-I,--include", opts->include_dirs,
                   "a further folder of headers and their sources: the shared utilities "
                   "(slprj/ert/_sharedutils, found by itself next to DIR), MATLAB's simulink/include ... "
                   "(repeatable)");
  init->add_option("-D,--define", opts->defines, "NAME or NAME=VALUE besides defines.txt's (repeatable)");
  init->add_option("--step", opts->step_s,
                   "[s] the fixed step, when the code does not state it (discrete models)")
      ->check(CLI::Range(1e-7, 1e4));
  init->add_option("--cc", opts->cc, "the C compiler (default: $CC, else cc)");
  init->add_option("--compat", opts->compat_dir, "vmsim's compat headers (default: those of this build)");
  init->add_option("--duration", opts->duration_s, "[s] the starter scenario's duration")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 1e7));
  init->add_option("--base-rate", opts->base_rate_hz, "[Hz] the starter scenario's base rate")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 1e5));
  init->add_flag("--force", opts->force, "overwrite an earlier MODEL.yaml and MODEL_scenario.yaml");
  init->footer(
      "Exit codes: 0 written, 1 the build failed, 2 a shape it does not handle or bad input (the message "
      "says what to do instead).");
  ext.add_command(init, [opts] { return run_init(*opts); });
}
