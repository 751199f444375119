// vmsim-devices: the `devices` subcommand alone (for testing it and for rigs without the full vmsim).
#include <CLI/CLI.hpp>

#include "hal/cli/devices_command.h"

int main(int argc, char** argv) {
  CLI::App app{"vmsim-devices: operator input devices at the rig"};
  app.require_subcommand(1);
  vmsim::hal::add_devices_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  return 0;
}
