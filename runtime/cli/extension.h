#pragma once

#include <functional>

namespace CLI {
class App;
}

namespace vmsim {

class Registry;

/// What a library that plugs into the `vmsim` command gets at start-up. A library `foo` defines
///
///     void vmsim_extension_foo(vmsim::Extension& ext);   // global namespace
///
/// and calls `vmsim_add_extension(NAME foo TARGET <its library>)` in its CMakeLists.txt; vmsim
/// then links it and calls the function before parsing the command line.
struct Extension {
  CLI::App& app;       ///< add subcommands here (ext.app.add_subcommand("devices", "..."))
  Registry& registry;  ///< add operator source kinds, task kinds and automation modes here
  /// Runs `run` (returning the exit code) when subcommand `sub` was given.
  std::function<void(CLI::App* sub, std::function<int()> run)> add_command;
};

}  // namespace vmsim
