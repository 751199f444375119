#pragma once

#include <cstdio>
#include <string>

namespace CLI {
class App;
}

/// `vmsim devices`: the input devices and CAN interfaces at the rig, and live values for calibration.
namespace vmsim::hal {

/// Adds the subcommand `devices` to `app`:
///   devices [list]                         input devices (axes with ranges, buttons, force-feedback
///                                          abilities) and CAN interfaces
///   devices check RIG.yaml                 validates a rig config (exit 2 with FILE:LINE on errors)
///   devices monitor --rig RIG.yaml         live normalised OperatorInputs of the rig and each
///                                          source's health
///   devices monitor --device PATH          live raw and normalised axis values of one device, and on
///                                          exit the observed ranges as rig-config calibration lines
///   devices ff-test --device PATH          a short constant force, to check the wheel's direction
/// The work runs in the subcommand's callback, inside app.parse(); a failure throws
/// CLI::RuntimeError with exit code 1 (device or I/O) or 2 (bad input), which `app.exit(e)` reports.
void add_devices_command(CLI::App& app);

/// What the subcommand does, callable without CLI11 (tests). Returns the exit code.
struct DevicesOptions {
  std::string action = "list";  ///< list, check, monitor, ff-test
  std::string rig;              ///< rig config path (check, monitor)
  std::string device;           ///< /dev/input/eventN (monitor, ff-test)
  std::string input_dir = "/dev/input";
  double duration_s = 0.0;  ///< monitor / ff-test length; 0: monitor until Ctrl-C
  double rate_hz = 10.0;    ///< monitor print rate
  double torque = 0.3;      ///< ff-test command, -1..1 (+ left)
};
int run_devices(const DevicesOptions& o, std::FILE* out, std::FILE* err);

}  // namespace vmsim::hal
