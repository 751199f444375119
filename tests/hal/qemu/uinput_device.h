#pragma once

#include <linux/input.h>
#include <linux/uinput.h>

#include <atomic>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

/// A fake input device through the kernel's uinput (raw ioctls: libevdev's uinput helper cannot
/// create force-feedback devices, runtime-hal-dds.md §4.5). With force feedback, a thread services
/// the effect uploads and erases (EVIOCSFF on the client blocks until it does) and records them,
/// together with the EV_FF play/gain/autocentre events the client writes.
namespace vmsim::test {

struct AbsAxis {
  int code;
  int minimum, maximum, flat = 0;
  int value = 0;
};

class UinputDevice {
 public:
  struct Upload {
    ff_effect effect;
  };
  struct FfEvent {
    int code;
    int value;
  };

  UinputDevice(std::string name, std::vector<AbsAxis> axes, std::vector<int> keys,
               bool force_feedback = false, int vendor = 0x1234, int product = 0x5678);
  ~UinputDevice();
  UinputDevice(const UinputDevice&) = delete;
  UinputDevice& operator=(const UinputDevice&) = delete;

  /// Creates the device (again); throws std::runtime_error with errno on failure.
  void create();
  /// UI_DEV_DESTROY: the same as pulling the USB plug.
  void destroy();
  void emit(int type, int code, int value);
  void syn() { emit(EV_SYN, SYN_REPORT, 0); }
  /// /dev/input/eventN of the created device (UI_GET_SYSNAME).
  std::string event_path() const;

  std::vector<Upload> uploads();
  std::vector<FfEvent> ff_events();
  int erases() const { return erases_.load(); }

 private:
  void service();

  std::string name_;
  std::vector<AbsAxis> axes_;
  std::vector<int> keys_;
  bool ff_;
  int vendor_, product_;
  int fd_ = -1;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::vector<Upload> uploads_;
  std::vector<FfEvent> ff_events_;
  std::atomic<int> erases_{0};
};

}  // namespace vmsim::test
