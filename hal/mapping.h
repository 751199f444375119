#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "hal/operator.h"

/// From a device's raw value to one normalised OperatorInputs channel: calibration, inversion,
/// dead zone, scale and a first-order low-pass filter. Pure and allocation-free; shared by every
/// device backend (evdev, SocketCAN).
namespace vmsim::hal {

/// How one raw device value becomes one channel. Filled from the rig config (hal/rig_config.h).
/// For evdev devices min, center, max and dead_zone may be NaN: taken from the device at open.
struct AxisMapping {
  Channel target = Channel::axis0;
  /// Bipolar (-1..1 around `center`) for sticks and the wheel; unipolar (0..1 from `min` to `max`)
  /// for pedals. Default: unipolar for throttle, brake and clutch, bipolar otherwise.
  bool unipolar = false;
  bool invert = false;     ///< bipolar: x -> -x; unipolar: x -> 1 - x (pedals that read max at rest)
  double min = -1.0;       ///< [raw] calibrated end stop (left, back, pedal released)
  double center = 0.0;     ///< [raw] calibrated rest position (bipolar only)
  double max = 1.0;        ///< [raw] calibrated end stop (right, forward, pedal floored)
  double dead_zone = 0.0;  ///< [1] 0..<1 of the normalised range around rest that reads 0; rescaled outside
  /// [rad] steering-wheel angle at normalised +-1 (half the lock-to-lock rotation); only for the
  /// steering channel, 1 (no unit) for the others. Sign: + turns the wheel left.
  double full_scale = 1.0;
  double filter_tau_s = 0.0;  ///< [s] first-order low-pass time constant; 0: no filter
};

/// One device button to one bit of OperatorInputs::buttons.
struct ButtonMapping {
  int bit = 0;  ///< 0..31
  bool invert = false;
};

/// Calibration, inversion and dead zone: raw -> [-1, 1] (bipolar) or [0, 1] (unipolar), clamped.
/// A non-finite raw value, or a calibration without a range (max <= min, or min, center and max
/// not in order for the side of center the value lies on), gives 0 (neutral).
double normalise(const AxisMapping& m, double raw) noexcept;

/// Stateful part of a mapping: the low-pass filter.
class AxisFilter {
 public:
  /// Filters x at time now_s; the first sample after reset() passes through unfiltered.
  double apply(double tau_s, double x, double now_s) noexcept;
  void reset() noexcept { primed_ = false; }

 private:
  double y_ = 0.0;
  double t_ = 0.0;
  bool primed_ = false;
};

/// Writes neutral (0) to every analog channel in `set` and clears its buttons.
void set_neutral(OperatorInputs& out, const ChannelSet& set) noexcept;

/// A device axis (`source`: an evdev code such as ABS_X, or a CAN field index) bound to a channel.
struct AxisBinding {
  int source = 0;
  AxisMapping map;
};
/// A device button (`source`: an evdev key code, or a CAN button number) bound to a button bit.
struct ButtonBinding {
  int source = 0;
  ButtonMapping map;
};

/// All channels one source provides. Each channel is the target of at most one axis.
struct SourceMapping {
  std::vector<AxisBinding> axes;
  std::vector<ButtonBinding> buttons;
  ChannelSet channels() const noexcept;
};

/// Applies a SourceMapping to raw values. Allocates only in the constructor.
class Mapper {
 public:
  explicit Mapper(SourceMapping m) : m_(std::move(m)), filters_(m_.axes.size()), channels_(m_.channels()) {}

  /// Writes every mapped channel. raw_axis(i) / raw_button(i) give the raw value of
  /// mapping().axes[i] / the pressed state of mapping().buttons[i].
  template <class RawAxis, class RawButton>
  void write(OperatorInputs& out, double now_s, RawAxis&& raw_axis, RawButton&& raw_button) noexcept {
    for (std::size_t i = 0; i < m_.axes.size(); ++i) {
      const AxisMapping& a = m_.axes[i].map;
      const double x = normalise(a, raw_axis(i)) * a.full_scale;
      channel_ref(out, a.target) = filters_[i].apply(a.filter_tau_s, x, now_s);
    }
    out.buttons &= ~channels_.buttons;
    for (std::size_t i = 0; i < m_.buttons.size(); ++i) {
      const ButtonMapping& b = m_.buttons[i].map;
      if (static_cast<bool>(raw_button(i)) != b.invert) out.buttons |= 1u << b.bit;
    }
  }
  /// Neutral on every mapped channel; the filters start afresh.
  void neutral(OperatorInputs& out) noexcept {
    set_neutral(out, channels_);
    for (auto& f : filters_) f.reset();
  }
  /// Calibration found at run time (evdev absinfo); allocation-free.
  void set_calibration(std::size_t i, double min, double center, double max, double dead_zone) noexcept {
    AxisMapping& a = m_.axes[i].map;
    a.min = min;
    a.center = center;
    a.max = max;
    a.dead_zone = dead_zone;
  }
  const SourceMapping& mapping() const noexcept { return m_; }
  ChannelSet channels() const noexcept { return channels_; }

 private:
  SourceMapping m_;
  std::vector<AxisFilter> filters_;
  ChannelSet channels_;
};

}  // namespace vmsim::hal
