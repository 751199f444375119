// Shared control's part of the `vmsim` command: `vmsim sweep` and `vmsim validation` (the scenario
// kinds are in runtime/shared/kinds.cpp).
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "runtime/cli/extension.h"

namespace {

// `vmsim sweep` and `vmsim validation` hand over to runtime/tools/shared_control.py (metrics and
// plots live there, in one place), with this vmsim binary.
int exec_tool(const std::string& command, std::vector<std::string> args) {
  char self[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) {
    std::fprintf(stderr, "vmsim %s: cannot find this binary: %s\n", command.c_str(), std::strerror(errno));
    return 1;
  }
  self[n] = '\0';
  const std::string tool = VMSIM_SHARED_CONTROL_TOOL;
  std::vector<std::string> all = {"/usr/bin/python3", tool, command, "--vmsim", self};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(argv[0], argv.data());
  std::fprintf(stderr, "vmsim %s: cannot run %s with /usr/bin/python3: %s (ci/setup installs it)\n",
               command.c_str(), tool.c_str(), std::strerror(errno));
  return 1;
}

struct ToolArgs {
  std::string scenario, out;
  std::vector<std::string> grid;
  int jobs = 0;
  std::string seed;
  bool publication = false;
};

}  // namespace

void vmsim_extension_shared(vmsim::Extension& ext) {
  auto a = std::make_shared<ToolArgs>();
  auto* sweep = ext.app.add_subcommand(
      "sweep",
      "run a scenario over a grid of parameters in parallel, with a metrics summary (shared control)");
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
    return exec_tool("sweep", args);
  });
  auto* val = ext.app.add_subcommand(
      "validation",
      "run a scenario for both automations: metrics table and the paper's figures (shared control)");
  val->add_option("scenario", a->scenario, "scenario file (scenarios/validation.yaml)")->required();
  val->add_option("--out", a->out, "output folder (default out/validation)");
  val->add_option("--seed", a->seed, "seed of both runs");
  val->add_flag(
      "--publication", a->publication,
      "figures for a paper: no title (each caption, with the [R] note, in fig_*.caption.txt), PNG at "
      "300 dpi and PDF");
  ext.add_command(val, [a] {
    std::vector<std::string> args = {a->scenario, "--out", a->out.empty() ? "out/validation" : a->out};
    if (!a->seed.empty()) args.insert(args.end(), {"--seed", a->seed});
    if (a->publication) args.emplace_back("--publication");
    return exec_tool("run", args);
  });
}
