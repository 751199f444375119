#pragma once

#include <functional>
#include <string>

namespace CLI {
class App;
}

namespace vmsim {
class Registry;
}

namespace vmsim::dds {

/// Registers the task kind `dds`, the automation mode `external` and the operator-source kind `dds`.
void add_dds_kinds(Registry& registry);

/// Adds `echo`, `<prefix>topics`, `<prefix>send` and `<prefix>bench` (vmsim: prefix "dds-"; the
/// standalone vmsim-dds: no prefix) to `app`; `bind(sub, run)` arranges that run() is the
/// subcommand's exit code.
void add_dds_commands(CLI::App& app, const std::string& send_bench_prefix,
                      const std::function<void(CLI::App*, std::function<int()>)>& bind);

}  // namespace vmsim::dds
