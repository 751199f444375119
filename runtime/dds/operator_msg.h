#pragma once

#include <cstddef>
#include <iterator>
#include <string_view>
#include <type_traits>
#include <utility>

#include "hal/operator.h"
#include "vmsim_types.h"  // idlc

/// The one mapping between the HAL's operator inputs and the OperatorInputs_ sample of
/// rt/vmsim/operator_inputs (out) and rt/vmsim/operator_cmd (in): the IDL's fields are the
/// channels of hal::kOperatorChannels, by name, checked at compile time. Header and sequence
/// number are the caller's.
namespace vmsim::dds {

namespace detail {

/// The index of an operator channel; a name that is not in the table does not compile.
consteval int channel(std::string_view name) {
  const int i = hal::operator_channel_index(name);
  if (i < 0) throw "not a channel of hal::kOperatorChannels";
  return i;
}

/// Converts to anything: counts the initializers an aggregate takes.
struct AnyValue {
  template <typename T>
  constexpr operator T() const noexcept {
    return T{};
  }
};
template <typename T, std::size_t... I>
constexpr bool initializable(std::index_sequence<I...>) {
  return requires { T{(static_cast<void>(I), AnyValue{})...}; };
}
/// How many values initialise T with brace elision: one per scalar member, one per element of an
/// array member, one per struct member (it converts whole).
template <typename T, std::size_t N = 0>
constexpr std::size_t initializer_count() {
  if constexpr (initializable<T>(std::make_index_sequence<N + 1>{})) {
    return initializer_count<T, N + 1>();
  } else {
    return N;
  }
}

}  // namespace detail

/// Calls f(channel index in hal::kOperatorChannels, field) for every operator field of an
/// OperatorInputs_ sample (const or not), each field named by its channel.
template <typename Msg, typename F>
constexpr void for_each_channel(Msg& m, F&& f) {
  f(detail::channel("steering_wheel_angle_rad"), m.steering_wheel_angle_rad);
  f(detail::channel("throttle"), m.throttle);
  f(detail::channel("brake"), m.brake);
  f(detail::channel("clutch"), m.clutch);
  for (std::size_t a = 0; a < std::size(m.axes); ++a)
    f(detail::channel("axis0") + static_cast<int>(a), m.axes[a]);
  f(detail::channel("buttons"), m.buttons);
  f(detail::channel("valid"), m.valid);
}

namespace detail {

/// Every channel of the table is one field of the IDL, and every field after header and
/// sequence_number one channel: adding a channel without the IDL field (or a field without the
/// channel) fails to compile.
constexpr bool idl_fields_are_the_channels() {
  using Msg = vmsim_msg_dds__OperatorInputs_;
  if (initializer_count<Msg>() != 2 + hal::kOperatorChannels.size()) return false;
  int seen[hal::kOperatorChannels.size()] = {};
  Msg m{};
  bool ok = true;
  for_each_channel(m, [&](int i, auto&) { ok = ok && ++seen[i] == 1; });
  for (std::size_t a = 0; a < std::size(m.axes); ++a) {
    const std::string_view name = hal::kOperatorChannels[static_cast<std::size_t>(channel("axis0")) + a].name;
    ok = ok && name.size() == 5 && name.substr(0, 4) == "axis" && name[4] == static_cast<char>('0' + a);
  }
  return ok;
}
static_assert(idl_fields_are_the_channels(),
              "vmsim::msg::dds_::OperatorInputs_ (runtime/dds/idl/vmsim_types.idl) must have one field per "
              "channel of hal::kOperatorChannels, after header and sequence_number");

}  // namespace detail

/// Fills the sample's operator fields from `in`.
inline void to_msg(const hal::OperatorInputs& in, vmsim_msg_dds__OperatorInputs_& m) noexcept {
  for_each_channel(m, [&](int i, auto& field) {
    field = static_cast<std::remove_reference_t<decltype(field)>>(hal::operator_channel(in, i));
  });
}

/// The sample's operator fields as HAL inputs (range checks are the reader's).
inline hal::OperatorInputs from_msg(const vmsim_msg_dds__OperatorInputs_& m) noexcept {
  hal::OperatorInputs in;
  for_each_channel(
      m, [&](int i, const auto& field) { hal::set_operator_channel(in, i, static_cast<double>(field)); });
  return in;
}

}  // namespace vmsim::dds
