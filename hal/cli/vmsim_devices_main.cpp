// vmsim-devices: the `devices` subcommand alone (for testing it and for rigs without the full vmsim).
#include <CLI/CLI.hpp>

#include "hal/cli/devices_command.h"

int main(int argc, char** argv) {
  CLI::App app{"vmsim-devices: operator input devices at the rig"};
  app.require_subcommand(1);
  vmsim::hal::add_devices_command(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // 1: device or I/O failure, 2: bad input (the message is printed)
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 2;  // --help: 0; a bad command line: 2, as vmsim
  }
  return 0;
}
