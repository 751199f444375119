#pragma once

#include <functional>
#include <string>

namespace CLI {
class App;
}

namespace vmsim::dds {

/// Adds `echo`, `<prefix>topics`, `<prefix>send`, `<prefix>bench` and `<prefix>config` (vmsim: prefix "dds-";
/// the standalone vmsim-dds: no prefix) to `app`; `bind(sub, run)` arranges that run() is the subcommand's
/// exit code.
void add_dds_commands(CLI::App& app, const std::string& send_bench_prefix,
                      const std::function<void(CLI::App*, std::function<int()>)>& bind);

}  // namespace vmsim::dds
