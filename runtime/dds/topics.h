#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

/// The one table of vmsim's DDS topics: key, DDS name, IDL type, QoS, direction, rate and content.
/// The publishing task, the command readers, `vmsim echo` / `dds-send` and the viewer take their
/// topics from it, and `vmsim dds-topics --markdown` prints docs/dds.md's table from it. Plain
/// constants: no DDS headers (runtime/dds/topic_types.h maps the type tags to the IDL's C types).
namespace vmsim::dds {

/// The IDL struct a topic carries (runtime/dds/idl/): a tag, mapped to the C type and the Cyclone
/// type descriptor once, in topic_types.h.
enum class TopicType : std::uint8_t {
  kJointState,          ///< sensor_msgs::msg::dds_::JointState_
  kOdometry,            ///< nav_msgs::msg::dds_::Odometry_
  kTfMessage,           ///< tf2_msgs::msg::dds_::TFMessage_
  kClock,               ///< rosgraph_msgs::msg::dds_::Clock_
  kHydraulics,          ///< vmsim::msg::dds_::Hydraulics_
  kOperatorInputs,      ///< vmsim::msg::dds_::OperatorInputs_
  kSignals,             ///< vmsim::msg::dds_::Signals_
  kRunStatus,           ///< vmsim::msg::dds_::RunStatus_
  kMachineDescription,  ///< vmsim::msg::dds_::MachineDescription_
  kAutomationCommand,   ///< vmsim::msg::dds_::AutomationCommand_
};
inline constexpr int kNumTopicTypes = 10;

/// How a topic is delivered: a named QoS profile (qos_profile() says what it is).
enum class TopicQos : std::uint8_t {
  kState,        ///< periodic state (ROS's default publisher)
  kTf,           ///< tf (ROS /tf)
  kClock,        ///< simulation time (latest only)
  kDescription,  ///< the static description (late joiners get it; ROS /tf_static)
  kCommand,      ///< commands in (only the latest counts)
};

/// What a QoS profile sets. Every writer also has max_blocking_time 0 and plain CDR (XCDR1).
struct QosProfile {
  bool reliable;         ///< reliable, else best effort
  bool transient_local;  ///< transient-local, else volatile
  int history_depth;     ///< keep last N
};
constexpr QosProfile qos_profile(TopicQos q) noexcept {
  switch (q) {
    case TopicQos::kState:
      return {true, false, 10};
    case TopicQos::kTf:
      return {true, false, 100};
    case TopicQos::kClock:
      return {false, false, 1};
    case TopicQos::kDescription:
      return {true, true, 1};
    case TopicQos::kCommand:
      return {true, false, 1};
  }
  return {true, false, 10};
}

/// Who writes a topic.
enum class Direction : std::uint8_t {
  kOut,  ///< the simulator publishes it
  kIn,   ///< the simulator reads it (commands)
};

/// When samples are written.
enum class TopicRate : std::uint8_t {
  kPeriodic,  ///< every period of the `dds` task (its `rate`, by default the rate class kPublishRateClass)
  kOnce,      ///< once at start (transient-local)
  kSender,    ///< at the sender's rate
};
/// The rate class of the `dds` task.
inline constexpr const char* kPublishRateClass = "publish";

/// The topics, by their position in kTopics.
enum class Topic : std::uint8_t {
  kJointStates,
  kOdom,
  kTf,
  kClock,
  kHydraulics,
  kOperatorInputs,
  kReferences,
  kSignals,
  kStatus,
  kDescription,
  kAutomationCmd,
  kOperatorCmd,
};

/// One topic. Its texts are string literals: data() is NUL-terminated.
struct TopicInfo {
  Topic id;               ///< its position in kTopics (checked at compile time)
  std::string_view key;   ///< the `dds` task's `topics:` key and `vmsim echo`'s name for it
  std::string_view name;  ///< DDS topic name: ROS 2's "rt/" + the ROS topic name
  TopicType type;
  TopicQos qos;
  Direction direction;
  TopicRate rate;
  std::string_view content;  ///< what it carries, with units (docs/dds.md)
};

inline constexpr std::array<TopicInfo, 12> kTopics{{
    {Topic::kJointStates, "joint_states", "rt/joint_states", TopicType::kJointState, TopicQos::kState,
     Direction::kOut, TopicRate::kPeriodic,
     "arm joints `slew boom arm tool`: position [rad], velocity [rad/s], effort = joint torque [N m]"},
    {Topic::kOdom, "odom", "rt/odom", TopicType::kOdometry, TopicQos::kState, Direction::kOut,
     TopicRate::kPeriodic,
     "frame `odom`, child `base_link`: chassis CoG position [m], orientation (quaternion from roll, pitch, "
     "yaw), twist in `base_link`: linear [m/s], angular [rad/s]; covariances 0"},
    {Topic::kTf, "tf", "rt/tf", TopicType::kTfMessage, TopicQos::kTf, Direction::kOut, TopicRate::kPeriodic,
     "`odom→base_link`, `base_link→slew_link`, `slew_link→boom_link`, `boom_link→arm_link`, "
     "`arm_link→tool_link`, `tool_link→tool_tip` (translations [m])"},
    {Topic::kClock, "clock", "rt/clock", TopicType::kClock, TopicQos::kClock, Direction::kOut,
     TopicRate::kPeriodic, "simulation time"},
    {Topic::kHydraulics, "hydraulics", "rt/vmsim/hydraulics", TopicType::kHydraulics, TopicQos::kState,
     Direction::kOut, TopicRate::kPeriodic,
     "supply pressure [Pa], pump and relief flow [m^3/s], pump motor speed [rad/s]; per actuator (`slew "
     "boom arm tool`): p_A, p_B [Pa], Q_A, Q_B [m^3/s], spool and command [1], power [W]"},
    {Topic::kOperatorInputs, "operator_inputs", "rt/vmsim/operator_inputs", TopicType::kOperatorInputs,
     TopicQos::kState, Direction::kOut, TopicRate::kPeriodic,
     "the operator inputs the simulator uses (steering [rad], pedals [1], axes [1], buttons)"},
    {Topic::kReferences, "references", "rt/vmsim/references", TopicType::kSignals, TopicQos::kState,
     Direction::kOut, TopicRate::kPeriodic,
     "values of the bus signals matching `references` (default `ref.*`), names in the description"},
    {Topic::kSignals, "signals", "rt/vmsim/signals", TopicType::kSignals, TopicQos::kState, Direction::kOut,
     TopicRate::kPeriodic, "values of the bus signals matching `signals` (globs), names in the description"},
    {Topic::kStatus, "status", "rt/vmsim/status", TopicType::kRunStatus, TopicQos::kState, Direction::kOut,
     TopicRate::kPeriodic,
     "sim time [s], wall time [s], real-time factor, ticks, overruns, dropped samples, command counters, "
     "faults"},
    {Topic::kDescription, "description", "rt/vmsim/description", TopicType::kMachineDescription,
     TopicQos::kDescription, Direction::kOut, TopicRate::kOnce,
     "static: joints (frames, origin [m], axis, limits [rad]), all model parameters (name, value, unit), "
     "actuator names, the signal and reference names with their layout ids; late joiners get it"},
    {Topic::kAutomationCmd, "automation_cmd", "rt/vmsim/automation_cmd", TopicType::kAutomationCommand,
     TopicQos::kCommand, Direction::kIn, TopicRate::kSender,
     "steering-wheel angle [rad], speed [m/s] from an external automation"},
    {Topic::kOperatorCmd, "operator_cmd", "rt/vmsim/operator_cmd", TopicType::kOperatorInputs,
     TopicQos::kCommand, Direction::kIn, TopicRate::kSender,
     "operator inputs from an operator station on another PC"},
}};
inline constexpr std::size_t kNumTopics = kTopics.size();

namespace detail {
constexpr bool topics_in_order() {
  for (std::size_t i = 0; i < kTopics.size(); ++i) {
    if (static_cast<std::size_t>(kTopics[i].id) != i) return false;
    if (kTopics[i].name.substr(0, 3) != "rt/") return false;  // ROS 2's prefix for topics
    for (std::size_t j = 0; j < i; ++j) {
      if (kTopics[i].key == kTopics[j].key || kTopics[i].name == kTopics[j].name) return false;
    }
  }
  return true;
}
}  // namespace detail
static_assert(detail::topics_in_order(),
              "kTopics: every entry at its Topic's position, keys and names unique");

/// The table's entry of a topic.
constexpr const TopicInfo& topic(Topic t) noexcept { return kTopics[static_cast<std::size_t>(t)]; }

/// The topic of a key ("joint_states"), a DDS name ("rt/joint_states") or a ROS name
/// ("/joint_states"); nullptr when there is none.
constexpr const TopicInfo* find_topic(std::string_view key_or_name) noexcept {
  for (const TopicInfo& t : kTopics) {
    if (key_or_name == t.key || key_or_name == t.name ||
        (key_or_name.size() > 1 && key_or_name[0] == '/' && key_or_name.substr(1) == t.name.substr(3))) {
      return &t;
    }
  }
  return nullptr;
}

/// A topic the `dds` task publishes every period (its `topics:` keys).
constexpr bool periodic_out(const TopicInfo& t) noexcept {
  return t.direction == Direction::kOut && t.rate == TopicRate::kPeriodic;
}

}  // namespace vmsim::dds
