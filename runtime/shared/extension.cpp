// Shared control's and studies' part of the `vmsim` command: `vmsim study`, `vmsim sweep` (a
// study's grid form) and `vmsim validation` (the scenario kinds are in runtime/shared/kinds.cpp).
#include <sys/stat.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "runtime/cli/checks.h"
#include "runtime/cli/extension.h"
#include "runtime/cli/install_paths.h"

namespace {

// The Python tools live in share/vmsim/tools (runtime/cli/install_paths.h; runtime/CMakeLists.txt
// copies them there in the build tree).
constexpr const char* kPython = "/usr/bin/python3";

int exec_tool(const std::string& command, const std::string& tool_name, std::vector<std::string> args) {
  std::string self = vmsim::cli::self_path();
  if (self.empty()) {
    std::fprintf(stderr, "vmsim %s: cannot find this binary: %s\n", command.c_str(), std::strerror(errno));
    return 1;
  }
  const std::string tool = vmsim::cli::share_dir() + "/tools/" + tool_name;
  struct stat st {};
  if (stat(tool.c_str(), &st) != 0) {
    std::fprintf(stderr,
                 "vmsim %s: its tool %s is missing (%s): vmsim's share/vmsim/tools must sit next to its "
                 "bin/ (cmake --install puts them there)\n",
                 command.c_str(), tool.c_str(), std::strerror(errno));
    return 1;
  }
  std::vector<std::string> all = {kPython, tool};
  all.insert(all.end(), args.begin(), args.end());
  all.insert(all.end(), {"--vmsim", self});
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(argv[0], argv.data());
  std::fprintf(stderr, "vmsim %s: cannot run %s with %s: %s (ci/setup installs it)\n", command.c_str(),
               tool.c_str(), kPython, std::strerror(errno));
  return 1;
}

struct ToolArgs {
  std::string scenario, out;
  std::vector<std::string> grid;
  int jobs = 0;
  std::uint64_t seed = 0;
  bool publication = false;
};

}  // namespace

void vmsim_extension_shared(vmsim::Extension& ext) {
  auto a = std::make_shared<ToolArgs>();
  // `vmsim study`: every option belongs to the tool (its --help lists them), so they pass through.
  auto* study = ext.app.add_subcommand(
      "study",
      "run a scenario many times (grid, random or Latin-hypercube samples, seeds) on this machine's "
      "cores or a Dask cluster, with a results table (vmsim study --help, docs/studies.md)");
  study->set_help_flag();
  study->allow_extras();
  study->prefix_command();
  ext.add_command(study, [study] { return exec_tool("study", "study.py", study->remaining()); });

  auto* sweep = ext.app.add_subcommand(
      "sweep", "run a scenario over a grid of parameters in parallel (vmsim study's grid form)");
  sweep->add_option("scenario", a->scenario, "scenario file")->required();
  sweep
      ->add_option("--grid", a->grid,
                   "KEY=V1,V2,... (KEY a dotted path, e.g. operator.sources.human.delay_s)")
      ->required();
  sweep->add_option("--out", a->out, "output folder (default out/sweep)");
  sweep->add_option("-j,--jobs", a->jobs, "runs at a time (default: all cores)");
  ext.add_command(sweep, [a] {
    std::vector<std::string> args = {a->scenario, "--out", a->out.empty() ? "out/sweep" : a->out};
    for (const auto& g : a->grid) args.insert(args.end(), {"--grid", g});
    if (a->jobs > 0) args.insert(args.end(), {"-j", std::to_string(a->jobs)});
    return exec_tool("sweep", "study.py", args);
  });
  auto* val = ext.app.add_subcommand(
      "validation",
      "run a scenario for both automations: metrics table and the paper's figures (shared control)");
  val->add_option("scenario", a->scenario, "scenario file (scenarios/validation.yaml)")->required();
  val->add_option("--out", a->out, "output folder (default out/validation)");
  // An integer, checked here as for `vmsim run --seed`: a bad value is refused before the tool runs.
  auto* seed = val->add_option("--seed", a->seed, "seed of both runs, instead of the scenario's")
                   ->check(vmsim::cli::seed_check());
  val->add_flag(
      "--publication", a->publication,
      "figures for a paper: no title (each caption, with the [R] note, in fig_*.caption.txt), PNG at "
      "300 dpi and PDF");
  ext.add_command(val, [a, seed] {
    std::vector<std::string> args = {"run", a->scenario, "--out", a->out.empty() ? "out/validation" : a->out};
    if (*seed) args.insert(args.end(), {"--seed", std::to_string(a->seed)});
    if (a->publication) args.emplace_back("--publication");
    return exec_tool("validation", "shared_control.py", args);
  });
}
