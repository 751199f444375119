#pragma once

#include <string>
#include <vector>

/// What the input devices and CAN interfaces of this machine offer (for `vmsim devices`).
namespace vmsim::hal::evdev {

struct AbsAxisInfo {
  int code = 0;
  std::string name;  ///< "ABS_X"
  int value = 0, minimum = 0, maximum = 0, fuzz = 0, flat = 0, resolution = 0;
};

struct InputDeviceInfo {
  std::string path;  ///< /dev/input/eventN
  std::string name;
  int vendor = 0, product = 0, bustype = 0;
  std::vector<AbsAxisInfo> axes;
  std::vector<std::string> keys;  ///< "BTN_TRIGGER", ...
  std::vector<std::string> ff;    ///< force-feedback abilities: "FF_CONSTANT", "FF_AUTOCENTER", ...
  int ff_effects_max = 0;         ///< simultaneous effects (EVIOCGEFFECTS)
  bool writable = false;          ///< opened read-write (force feedback needs it)
  std::string error;              ///< why it could not be opened ("" when it could)
};

/// Every /dev/input/event* in `dir`, sorted by path. Non-RT (allocates, opens files).
std::vector<InputDeviceInfo> list_input_devices(const std::string& dir = "/dev/input");

/// CAN interfaces (ARPHRD_CAN) from /sys/class/net: name, MTU (16 classic, 72 FD) and state.
struct CanInterfaceInfo {
  std::string name;
  int mtu = 0;
  std::string operstate;  ///< "up", "down", "unknown" (vcan reports unknown when up)
};
std::vector<CanInterfaceInfo> list_can_interfaces(const std::string& sys_class_net = "/sys/class/net");

}  // namespace vmsim::hal::evdev
