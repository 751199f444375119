#pragma once

#include <dds/dds.h>

#include <array>
#include <cstddef>
#include <string>
#include <tuple>
#include <utility>

#include "runtime/dds/topics.h"
#include "vmsim_types.h"  // idlc (includes ros_types.h)

/// The one mapping from the topic table's type tags to the C types idlc generates from the IDL and
/// their Cyclone type descriptors.
namespace vmsim::dds {

/// A C struct of the IDL and its Cyclone type descriptor.
template <typename T, const dds_topic_descriptor_t* D>
struct IdlType {
  using type = T;
  static constexpr const dds_topic_descriptor_t* descriptor = D;
};

/// The IDL types, in the order of TopicType.
using IdlTypes =
    std::tuple<IdlType<sensor_msgs_msg_dds__JointState_, &sensor_msgs_msg_dds__JointState__desc>,
               IdlType<nav_msgs_msg_dds__Odometry_, &nav_msgs_msg_dds__Odometry__desc>,
               IdlType<tf2_msgs_msg_dds__TFMessage_, &tf2_msgs_msg_dds__TFMessage__desc>,
               IdlType<rosgraph_msgs_msg_dds__Clock_, &rosgraph_msgs_msg_dds__Clock__desc>,
               IdlType<vmsim_msg_dds__Hydraulics_, &vmsim_msg_dds__Hydraulics__desc>,
               IdlType<vmsim_msg_dds__OperatorInputs_, &vmsim_msg_dds__OperatorInputs__desc>,
               IdlType<vmsim_msg_dds__Signals_, &vmsim_msg_dds__Signals__desc>,
               IdlType<vmsim_msg_dds__RunStatus_, &vmsim_msg_dds__RunStatus__desc>,
               IdlType<vmsim_msg_dds__MachineDescription_, &vmsim_msg_dds__MachineDescription__desc>,
               IdlType<vmsim_msg_dds__AutomationCommand_, &vmsim_msg_dds__AutomationCommand__desc>>;
static_assert(std::tuple_size_v<IdlTypes> == kNumTopicTypes, "one IDL type per TopicType");

/// Idl<T>::type is the C struct of tag T, Idl<T>::descriptor its Cyclone type descriptor.
template <TopicType T>
using Idl = std::tuple_element_t<static_cast<std::size_t>(T), IdlTypes>;

/// The C struct a topic of the table carries: Message<Topic::kOdom> is nav_msgs_msg_dds__Odometry_.
template <Topic T>
using Message = typename Idl<topic(T).type>::type;

namespace detail {
template <std::size_t... I>
constexpr std::array<const dds_topic_descriptor_t*, sizeof...(I)> descriptors(std::index_sequence<I...>) {
  return {std::tuple_element_t<I, IdlTypes>::descriptor...};
}
inline constexpr auto kDescriptors = descriptors(std::make_index_sequence<kNumTopicTypes>{});
}  // namespace detail

/// The Cyclone type descriptor of a type tag.
constexpr const dds_topic_descriptor_t* descriptor(TopicType type) noexcept {
  return detail::kDescriptors[static_cast<std::size_t>(type)];
}
/// Its IDL type name as DDS discovery reports it ("sensor_msgs::msg::dds_::JointState_").
const char* type_name(TopicType type) noexcept;

/// A QoS profile in words: "reliable, keep last 10, volatile".
std::string qos_text(TopicQos qos);
/// When a topic's samples are written, in words (periodic ones at publish_rate_hz by default).
std::string rate_text(TopicRate rate, double publish_rate_hz);
/// The topic table (`vmsim dds-topics`): aligned text, or the Markdown table of docs/dds.md.
std::string topics_text(bool markdown, double publish_rate_hz);

}  // namespace vmsim::dds
