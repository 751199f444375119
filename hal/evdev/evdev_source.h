#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#include "hal/evdev/event_state.h"
#include "hal/mapping.h"
#include "hal/operator.h"

/// A steering wheel, pedals or joystick on Linux evdev (libevdev), with force feedback.
namespace vmsim::hal::evdev {

/// Which device: every given criterion must hold. At least one is needed.
struct DeviceMatch {
  std::string path;  ///< /dev/input/eventN or a stable /dev/input/by-id/... link
  std::string name;  ///< exact device name as `vmsim devices` shows it
  int vendor = -1;   ///< USB vendor id (0x046d Logitech); -1: any
  int product = -1;  ///< USB product id (0xc24f G29); -1: any
};

struct ForceFeedbackConfig {
  bool enabled = false;
  double gain = 1.0;         ///< [1] FF_GAIN, 0..1 of the device's full force
  bool invert = false;       ///< direction 0xC000 instead of 0x4000: for wheels that turn the other way
  double update_hz = 500.0;  ///< [Hz] how often the constant force is re-uploaded when it changed [A]
};

struct EvdevSourceConfig {
  std::string name = "evdev";
  DeviceMatch match;
  bool grab = false;               ///< exclusive access (EVIOCGRAB): the desktop no longer sees it
  double timeout_s = 0.0;          ///< [s] neutral + fault after this long without events; 0: none
  double reopen_interval_s = 0.5;  ///< [s] between scans for the device while it is absent
  ForceFeedbackConfig ff;
  /// axes[i].source: ABS_* code; buttons[i].source: KEY_*/BTN_* code. Calibration values that are
  /// NaN (min, center, max, dead_zone) are taken from the device's absinfo at open: min, max,
  /// their midpoint, and `flat` as the dead zone.
  SourceMapping mapping;
};

/// The source. The real-time side (poll, apply_feedback) reads with libevdev without blocking and
/// without allocating; a helper thread of the source does everything that may block or allocate:
/// scanning /dev/input and opening the device (at start and after an unplug), and uploading
/// force-feedback effects (EVIOCSFF waits for the driver). The two hand devices over through
/// atomics. On ENODEV the inputs go neutral in the same poll and a fault is reported; the helper
/// finds the device again and the next poll takes it up (status().reconnects counts it).
class EvdevSource final : public OperatorSource {
 public:
  /// Throws std::invalid_argument naming the source on an empty match or bad codes.
  explicit EvdevSource(EvdevSourceConfig config);
  ~EvdevSource() override;
  EvdevSource(const EvdevSource&) = delete;
  EvdevSource& operator=(const EvdevSource&) = delete;

  std::string_view name() const noexcept override { return config_.name; }
  /// Looks for the device once and starts the helper thread (which keeps looking when absent).
  bool open() override;
  const SourceStatus& poll(double now_s, OperatorInputs& out) noexcept override;
  /// Stores the wanted force; the helper thread uploads it (at most update_hz). Never blocks.
  void apply_feedback(const OperatorFeedback& fb) noexcept override;
  const SourceStatus& status() const noexcept override { return status_; }
  void close() noexcept override;
  ChannelSet channels() const noexcept override { return mapper_.channels(); }

  /// Path of the device in use, or "" (non-RT: for messages).
  std::string device_path() const;
  /// Force-feedback uploads done by the helper thread (for tests and the run summary).
  std::uint64_t ff_uploads() const noexcept { return ff_uploads_.load(std::memory_order_relaxed); }
  /// The last FF error, or "" (static string).
  const char* ff_error() const noexcept { return ff_error_.load(std::memory_order_relaxed); }

 private:
  struct Device;
  Device* find_and_open(const char** why);
  void destroy(Device* d) noexcept;
  void helper_loop();
  void service_ff(Device& d);
  void take_up(Device* d, double now_s) noexcept;
  void lose(const char* why) noexcept;

  EvdevSourceConfig config_;
  Mapper mapper_;
  EventState state_;
  SourceStatus status_;
  Device* active_ = nullptr;             // owned by the real-time side while set
  std::atomic<Device*> fresh_{nullptr};  // helper -> RT: a newly opened device
  std::atomic<Device*> dead_{nullptr};   // RT -> helper: a device to close
  Device* current_ = nullptr;            // helper: the device it last handed over
  std::thread helper_;
  std::atomic<bool> stop_{false};
  bool ever_connected_ = false;
  double last_event_s_ = -1.0;
  bool timed_out_ = false;
  std::atomic<std::int32_t> want_level_{0};  // FF command as level (-32767..32767)
  std::atomic<std::uint32_t> want_centring_{0};
  std::atomic<std::uint32_t> want_rumble_{0};
  std::atomic<std::uint64_t> ff_uploads_{0};
  std::atomic<const char*> ff_error_{""};
  std::atomic<const char*> open_error_{""};
};

/// Resolves "ABS_X" / "BTN_TRIGGER" / "KEY_A" / a decimal or 0x number to a code of the given
/// event type (EV_ABS or EV_KEY); -1 when unknown.
int event_code_from_name(int type, const std::string& name);
/// "ABS_X" for (EV_ABS, 0); "?" when unknown.
const char* event_code_name(int type, int code) noexcept;

}  // namespace vmsim::hal::evdev
