// The HAL's part of the `vmsim` command: the `devices` subcommand (the kinds are in
// hal/cli/kinds.cpp).
#include <CLI/CLI.hpp>

#include "hal/cli/devices_command.h"
#include "runtime/cli/extension.h"

void vmsim_extension_hal(vmsim::Extension& ext) {
  vmsim::hal::add_devices_command(ext.app);
  // the subcommand does its work in its own callback inside parse(); nothing is left to run
  ext.add_command(ext.app.get_subcommand("devices"), [] { return 0; });
}
