#pragma once

#include <string_view>

#include "hal/operator.h"

/// The operator-input channels as signals (`operator.<name>` on the signal bus), in the order of
/// hal::replay::kOperatorLogColumns (without its time column).
namespace vmsim {

/// 0 steering_wheel_angle_rad, 1 throttle, 2 brake, 3 clutch, 4..11 axis0..axis7, 12 buttons, 13 valid.
inline constexpr int kOperatorChannels = 14;
const char* operator_channel_name(int i) noexcept;
const char* operator_channel_unit(int i) noexcept;
/// Index of a channel by name, or -1.
int operator_channel_index(std::string_view name) noexcept;
double get_operator_channel(const hal::OperatorInputs& in, int i) noexcept;
void set_operator_channel(hal::OperatorInputs& in, int i, double v) noexcept;

}  // namespace vmsim
