#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "runtime/core/state_io.h"

/// The operator's side of vmsim: device-independent operator inputs and the feedback the
/// operator feels, and the one interface every source of them implements (evdev wheel and
/// joystick, SocketCAN joystick, the simulated human, replay of a recorded log).
namespace vmsim::hal {

/// Normalised operator inputs, sampled at the HAL rate. Neutral is all zero (buttons released).
struct OperatorInputs {
  double steering_wheel_angle_rad = 0.0;  ///< [rad] steering-wheel angle, positive to the left
  double throttle = 0.0;                  ///< [1] accelerator pedal, 0..1
  double brake = 0.0;                     ///< [1] brake pedal, 0..1
  double clutch = 0.0;                    ///< [1] clutch pedal, 0..1
  /// [1] joystick axes, -1..1, after mapping, inversion, dead zone, calibration and filtering.
  /// By convention for the arm: 0 reach (+ out), 1 height (+ up), 2 slew (+ left), 3 tool (+ up).
  std::array<double, 8> axes{};
  std::uint32_t buttons = 0;  ///< bit i: button i pressed
  bool valid = false;  ///< false: no fresh data (timeout, disconnected, error values): treat as neutral
};

/// What the operator feels: wheel torque and rumble. Devices without force feedback ignore it.
struct OperatorFeedback {
  double steering_torque = 0.0;  ///< [1] -1..1 of the device's full force, positive turns the wheel left
  /// [N m] the automation's shared-control torque the driver should feel, positive to the left. A
  /// Rig adds its steering feel (centring spring and damping, hal/feedback.h) to it and turns the
  /// sum into steering_torque for its devices.
  double automation_torque_Nm = 0.0;
  double centring_gain = 0.0;  ///< [1] 0..1 device auto-centre spring (0 when the runtime centres itself)
  double rumble = 0.0;         ///< [1] 0..1
};

/// Health of a source, for status topics and the run summary.
struct SourceStatus {
  bool connected = false;
  bool fault = false;              ///< latched until the source is healthy again
  std::uint64_t frames = 0;        ///< input frames/events accepted
  std::uint64_t rejected = 0;      ///< frames/events rejected (bad values, error codes, garbage)
  std::uint64_t timeouts = 0;      ///< times the input went neutral because nothing arrived in time
  std::uint64_t reconnects = 0;    ///< times the device was taken up again
  std::uint64_t error_frames = 0;  ///< CAN error frames (bus errors, error-passive, bus-off) seen
  std::uint64_t resyncs = 0;       ///< evdev SYN_DROPPED: events lost, state re-read from the device
  const char* last_fault = "";     ///< static string naming the last fault
};

/// What a channel of OperatorInputs carries.
enum class ChannelKind : std::uint8_t {
  kAnalog,   ///< a double: the steering wheel [rad], pedals 0..1, axes -1..1
  kButtons,  ///< the button bit mask, as an integer
  kValid     ///< 1 when the inputs are fresh, else 0
};

/// One channel of OperatorInputs: its name (the `operator.<name>` signal, the replay log's column,
/// the scenario's and the rig file's channel key, the DDS field), unit and valid range.
struct ChannelInfo {
  const char* name;
  const char* unit;
  double lo, hi;  ///< valid values
  ChannelKind kind;
  const char* description;
};

/// The operator channels, in the one order everything uses (bus signals, log columns, DDS
/// fields). The first kNumChannels are the analog ones, in the order of Channel.
inline constexpr std::array<ChannelInfo, 14> kOperatorChannels{{
    // [A] two turns each way: more than a truck's steering wheel has
    {"steering_wheel_angle_rad", "rad", -4 * 3.14159265358979323846, 4 * 3.14159265358979323846,
     ChannelKind::kAnalog, "steering-wheel angle, positive to the left"},
    {"throttle", "1", 0.0, 1.0, ChannelKind::kAnalog, "accelerator pedal"},
    {"brake", "1", 0.0, 1.0, ChannelKind::kAnalog, "brake pedal"},
    {"clutch", "1", 0.0, 1.0, ChannelKind::kAnalog, "clutch pedal"},
    {"axis0", "1", -1.0, 1.0, ChannelKind::kAnalog, "joystick axis 0: arm reach (+ out)"},
    {"axis1", "1", -1.0, 1.0, ChannelKind::kAnalog, "joystick axis 1: arm height (+ up)"},
    {"axis2", "1", -1.0, 1.0, ChannelKind::kAnalog, "joystick axis 2: slew (+ left)"},
    {"axis3", "1", -1.0, 1.0, ChannelKind::kAnalog, "joystick axis 3: tool (+ up)"},
    {"axis4", "1", -1.0, 1.0, ChannelKind::kAnalog, "joystick axis 4"},
    {"axis5", "1", -1.0, 1.0, ChannelKind::kAnalog, "joystick axis 5"},
    {"axis6", "1", -1.0, 1.0, ChannelKind::kAnalog, "joystick axis 6"},
    {"axis7", "1", -1.0, 1.0, ChannelKind::kAnalog, "joystick axis 7"},
    {"buttons", "1", 0.0, 4294967295.0, ChannelKind::kButtons, "button bit mask: bit i is button i"},
    {"valid", "1", 0.0, 1.0, ChannelKind::kValid, "1 when the inputs are fresh (computed, never assigned)"},
}};
/// Index of the buttons and of the valid channel in kOperatorChannels.
inline constexpr int kButtonsChannel = 12;
inline constexpr int kValidChannel = 13;

/// The counters of a status, for checkpoints (connected, fault and last_fault follow from the source).
inline void save_status(StateWriter& w, const SourceStatus& s) {
  w.u64(s.frames);
  w.u64(s.rejected);
  w.u64(s.timeouts);
  w.u64(s.reconnects);
  w.boolean(s.connected);
  w.boolean(s.fault);
}
inline void restore_status(StateReader& r, SourceStatus& s) {
  s.frames = r.u64();
  s.rejected = r.u64();
  s.timeouts = r.u64();
  s.reconnects = r.u64();
  s.connected = r.boolean();
  s.fault = r.boolean();
}

/// The analog channels of OperatorInputs, by index (for mapping targets, channel sets, logs).
enum class Channel : std::uint8_t {
  steering_wheel_angle = 0,
  throttle,
  brake,
  clutch,
  axis0,  ///< axis i is axis0 + i, up to axis7
  axis1,
  axis2,
  axis3,
  axis4,
  axis5,
  axis6,
  axis7,
};
inline constexpr int kNumChannels = 12;
static_assert(kOperatorChannels[kNumChannels - 1].kind == ChannelKind::kAnalog &&
              kOperatorChannels[kButtonsChannel].kind == ChannelKind::kButtons &&
              kOperatorChannels[kValidChannel].kind == ChannelKind::kValid);

/// Index of a channel in kOperatorChannels by name, or -1.
constexpr int operator_channel_index(std::string_view name) noexcept {
  for (int i = 0; i < static_cast<int>(kOperatorChannels.size()); ++i) {
    if (name == kOperatorChannels[static_cast<std::size_t>(i)].name) return i;
  }
  return -1;
}

/// Reads / writes one analog channel of `in` (steering in rad, the others normalised).
inline double& channel_ref(OperatorInputs& in, Channel c) noexcept {
  switch (c) {
    case Channel::steering_wheel_angle:
      return in.steering_wheel_angle_rad;
    case Channel::throttle:
      return in.throttle;
    case Channel::brake:
      return in.brake;
    case Channel::clutch:
      return in.clutch;
    default:
      return in.axes[static_cast<std::size_t>(static_cast<int>(c) - static_cast<int>(Channel::axis0))];
  }
}

/// Channel i of kOperatorChannels as a number (buttons as an integer, valid as 0 or 1).
inline double operator_channel(const OperatorInputs& in, int i) noexcept {
  if (i < kNumChannels) return channel_ref(const_cast<OperatorInputs&>(in), static_cast<Channel>(i));
  return i == kButtonsChannel ? static_cast<double>(in.buttons) : (in.valid ? 1.0 : 0.0);
}

/// Sets channel i of kOperatorChannels (buttons from an integer in 0..2^32-1, else released).
inline void set_operator_channel(OperatorInputs& in, int i, double v) noexcept {
  if (i < kNumChannels) {
    channel_ref(in, static_cast<Channel>(i)) = v;
  } else if (i == kButtonsChannel) {
    in.buttons = v >= 0.0 && v < 4294967296.0 ? static_cast<std::uint32_t>(v) : 0U;
  } else {
    in.valid = v != 0.0;
  }
}

/// Which parts of OperatorInputs a source provides. A composite of several sources (hal/rig/rig.h)
/// takes each channel from the one source that provides it.
struct ChannelSet {
  std::uint32_t analog = 0;   ///< bit i: Channel i
  std::uint32_t buttons = 0;  ///< bit i: OperatorInputs::buttons bit i
  static constexpr ChannelSet all() noexcept { return {(1u << kNumChannels) - 1u, 0xFFFFFFFFu}; }
  constexpr bool has(Channel c) const noexcept { return (analog >> static_cast<int>(c)) & 1u; }
  constexpr void add(Channel c) noexcept { analog |= 1u << static_cast<int>(c); }
};

/// One source of operator inputs. Lifecycle: construct (configure, may throw with a clear message)
/// -> open() (non-RT; may fail, then the source keeps trying to reopen at a bounded rate, from
/// poll() or from a helper thread of its own) -> poll() at the HAL rate from the real-time loop
/// -> close(). A source that loses its device sets its channels to neutral in that same poll().
///
/// poll() and apply_feedback() are real-time safe: they never block and never allocate.
class OperatorSource {
 public:
  virtual ~OperatorSource() = default;
  virtual std::string_view name() const noexcept = 0;
  /// Opens the device (non-RT). Returns false, with status().last_fault set, when it is not there.
  virtual bool open() = 0;
  /// Reads whatever is pending without blocking and updates `out` for time now_s (monotonic or
  /// virtual seconds). Returns the status after the poll.
  virtual const SourceStatus& poll(double now_s, OperatorInputs& out) noexcept = 0;
  /// Sends feedback to the device (no-op without force feedback). Never blocks.
  virtual void apply_feedback(const OperatorFeedback& fb) noexcept { (void)fb; }
  virtual const SourceStatus& status() const noexcept = 0;
  virtual void close() noexcept {}
  /// The channels poll() writes; the others in `out` are left as they were. Default: all of them.
  virtual ChannelSet channels() const noexcept { return ChannelSet::all(); }
  /// Simulation signals the source observes (the simulated human watches the task it performs);
  /// devices observe none. A name ending in '?' is optional: NaN when nothing writes it.
  /// Asked once, non-RT, when the simulation connects.
  virtual std::vector<std::string> observed_signals() const { return {}; }
  /// The observed values, in the order of observed_signals(), right before each poll(). RT-safe.
  virtual void observe(const double* values) noexcept { (void)values; }

  /// Saves what poll() changes (a replay's position, a simulated human's filters and noise
  /// generator), for a checkpoint between polls (non-RT). Returns false when the source cannot
  /// be rewound (a device, a network peer): the checkpoint is then refused, naming it.
  virtual bool save(StateWriter& w) const {
    (void)w;
    return false;
  }
  /// Reads back what save() wrote (the source was configured the same). Throws CheckpointError.
  virtual void restore(StateReader& r) { (void)r; }
};

}  // namespace vmsim::hal
