// vmsim-dds: the DDS tools without the simulator (echo, topics, send, bench), e.g. on an operator PC.
#include <CLI/CLI.hpp>
#include <functional>

#include "runtime/dds/cli/dds_commands.h"

int main(int argc, char** argv) {
  CLI::App app{"vmsim-dds: print vmsim DDS topics, send commands, measure DDS latency"};
  app.require_subcommand(1);
  std::function<int()> selected;
  CLI::App* chosen = nullptr;
  std::vector<std::pair<CLI::App*, std::function<int()>>> commands;
  vmsim::dds::add_dds_commands(
      app, "", [&](CLI::App* sub, std::function<int()> run) { commands.emplace_back(sub, std::move(run)); });
  CLI11_PARSE(app, argc, argv);
  for (auto& [sub, run] : commands) {
    if (sub->parsed()) {
      chosen = sub;
      selected = run;
    }
  }
  return chosen ? selected() : 2;
}
