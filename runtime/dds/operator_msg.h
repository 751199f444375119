#pragma once

#include <cstddef>

#include "hal/operator.h"
#include "vmsim_types.h"  // idlc

/// The one mapping between the HAL's operator inputs and the OperatorInputs_ sample of
/// rt/vmsim/operator_inputs (out) and rt/vmsim/operator_cmd (in). Header and sequence number are
/// the caller's.
namespace vmsim::dds {

/// Fills the sample's operator fields from `in`.
inline void to_msg(const hal::OperatorInputs& in, vmsim_msg_dds__OperatorInputs_& m) noexcept {
  static_assert(sizeof(m.axes) / sizeof(m.axes[0]) == std::tuple_size_v<decltype(in.axes)>,
                "IDL and HAL disagree on the number of joystick axes");
  m.steering_wheel_angle_rad = in.steering_wheel_angle_rad;
  m.throttle = in.throttle;
  m.brake = in.brake;
  m.clutch = in.clutch;
  for (std::size_t i = 0; i < in.axes.size(); ++i) m.axes[i] = in.axes[i];
  m.buttons = in.buttons;
  m.valid = in.valid;
}

/// The sample's operator fields as HAL inputs (range checks are the reader's).
inline hal::OperatorInputs from_msg(const vmsim_msg_dds__OperatorInputs_& m) noexcept {
  hal::OperatorInputs in;
  in.steering_wheel_angle_rad = m.steering_wheel_angle_rad;
  in.throttle = m.throttle;
  in.brake = m.brake;
  in.clutch = m.clutch;
  for (std::size_t i = 0; i < in.axes.size(); ++i) in.axes[i] = m.axes[i];
  in.buttons = m.buttons;
  in.valid = m.valid;
  return in;
}

}  // namespace vmsim::dds
