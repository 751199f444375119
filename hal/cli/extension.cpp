// The HAL's part of the `vmsim` command: the `devices` subcommand, the `rig` operator-source kind
// (every device of a rig config file as one source), and the rig file's schemas for `vmsim schema`.
#include <CLI/CLI.hpp>
#include <filesystem>
#include <memory>
#include <string>

#include "hal/cli/devices_command.h"
#include "hal/rig/rig.h"
#include "runtime/cli/extension.h"
#include "runtime/scenario/kinds.h"

namespace {

vmsim::Schema rig_schema() {
  vmsim::Schema s(
      "the operator devices of a rig file (evdev wheel and joysticks, CAN joysticks, replay; docs/hal.md)");
  s.key("config").string().required().doc(
      "the rig file, relative to the scenario (`vmsim schema rig-file` lists its keys; hal/rig_example.yaml "
      "shows one)");
  return s;
}

std::unique_ptr<vmsim::hal::OperatorSource> make_rig_source(const vmsim::ConfigNode& config,
                                                            const vmsim::BuildContext& context) {
  try {
    return vmsim::hal::make_rig(
        vmsim::hal::load_rig_config(context.path(config.string("config"))));  // opened when the run starts
  } catch (const std::exception& e) {
    config.at("config").fail(std::string("rig config: ") + e.what());
  }
}

}  // namespace

void vmsim_extension_hal(vmsim::Extension& ext) {
  vmsim::hal::add_devices_command(ext.app);
  // the subcommand does its work in its own callback inside parse(); nothing is left to run
  ext.add_command(ext.app.get_subcommand("devices"), [] { return 0; });
  vmsim::add_source_kind(ext.registry, "rig", "the operator devices of a rig file", rig_schema(),
                         make_rig_source);
  ext.registry.add(
      vmsim::category::kFile, "rig-file",
      "a rig file: the operator devices of a simulator set-up (`vmsim devices check` checks one)",
      vmsim::hal::rig_file_schema(),
      vmsim::FileCheck([](const std::string& path) { (void)vmsim::hal::load_rig_config(path); }));
  // The keys of a rig file's sources[] items, by type; the factory reads a bound item.
  ext.registry.add_category({vmsim::hal::kRigSourceCategory, "rig-file source type",
                             "sources[].type and, for can, protocol in a rig file"});
  for (const auto& t : vmsim::hal::rig_source_types())
    ext.registry.add(vmsim::hal::kRigSourceCategory, t.name, t.description, t.schema, t.read);
}
