// The HAL's part of the `vmsim` command: the `devices` subcommand and the `rig` operator-source
// kind (every device of a rig config file as one source).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <string>

#include "hal/cli/devices_command.h"
#include "hal/rig.h"
#include "runtime/cli/extension.h"
#include "runtime/scenario/registry.h"

namespace {

std::unique_ptr<vmsim::hal::OperatorSource> make_rig_source(const vmsim::ConfigNode& config,
                                                            const vmsim::BuildContext& context) {
  std::filesystem::path file = config.string("config");
  if (file.is_relative()) file = std::filesystem::path(context.scenario_dir) / file;
  try {
    return vmsim::hal::make_rig(vmsim::hal::load_rig_config(file.string()));  // opened when the run starts
  } catch (const std::exception& e) {
    config.fail(std::string("rig config: ") + e.what());
  }
}

}  // namespace

void vmsim_extension_hal(vmsim::Extension& ext) {
  vmsim::hal::add_devices_command(ext.app);
  // the subcommand does its work in its own callback inside parse(); nothing is left to run
  ext.add_command(ext.app.get_subcommand("devices"), [] { return 0; });
  ext.registry.add_source_kind(
      "rig", "the operator devices of a rig config (keys: config, a YAML file as in hal/rig_example.yaml)",
      make_rig_source);
}
