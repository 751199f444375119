// In-process tests of the DDS bridge: geometry of the published frames against the plant, stamps,
// command checks and staleness on virtual time, and the real-time path (no allocation, no blocking,
// the loop's statistics unchanged with DDS on), the late joiner's description and ROS 2 names.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "generated/all_models.h"
#include "generated/plant/plant_signals.h"
#include "runtime/blocks/builtin.h"
#include "runtime/dds/cdr.h"
#include "runtime/dds/commands.h"
#include "runtime/dds/kinds.h"
#include "runtime/dds/operator_msg.h"
#include "runtime/dds/poll_window.h"
#include "runtime/dds/publish_task.h"
#include "runtime/dds/record_task.h"
#include "runtime/dds/samples.h"
#include "runtime/dds/topic_types.h"
#include "runtime/model/model_instance.h"
#include "runtime/scenario/kinds.h"
#include "runtime/scenario/simulation.h"
#include "runtime/sched/loop.h"
#include "tests/support/alloc_counter.h"
#include "vmsim_types.h"

#include <dds/ddsi/ddsi_serdata.h>

namespace vmsim::dds {
namespace {

namespace fs = std::filesystem;

// ---- geometry: what rt/tf says must be where the plant has its bodies

/// A tf transform as published: translation, then the quaternion.
std::array<double, 3> transform_point(const std::array<double, 3>& translation_m, const Quat& q,
                                      const std::array<double, 3>& p) {
  auto r = rotate(q, p);
  return {r[0] + translation_m[0], r[1] + translation_m[1], r[2] + translation_m[2]};
}

TEST(Geometry, QuaternionFollowsThePlantsEulerAngles) {
  // pitch positive is nose down: the body x axis points below the horizon
  auto x = rotate(quat_from_rpy(0, 0.3, 0), {1, 0, 0});
  EXPECT_NEAR(x[2], -std::sin(0.3), 1e-12);
  // roll positive is right side down: the body y (left) axis points up
  auto y = rotate(quat_from_rpy(0.2, 0, 0), {0, 1, 0});
  EXPECT_NEAR(y[2], std::sin(0.2), 1e-12);
  // yaw positive turns x towards y
  auto z = rotate(quat_from_rpy(0, 0, 0.5), {1, 0, 0});
  EXPECT_NEAR(z[1], std::sin(0.5), 1e-12);
}

// The tf chain as the publisher writes it (each arm frame's origin and quaternion, odom->base_link
// from the chassis pose) ends at the plant's tool tip. The kinematics itself is checked against the
// plant in tests/unit/arm_kinematics_test.cpp; this checks its conversion to tf.
TEST(Geometry, ArmFramesEndAtThePlantsToolTip) {
  namespace sig = gen::plant::signals;
  ModelInstance plant(gen::plant::info());
  const auto g = kinematics::ArmGeometry::from_model(plant.info());
  ASSERT_TRUE(g.has_value());
  for (const kinematics::JointAngles q :
       {kinematics::JointAngles{0.3, 0.4, -1.0, 0.2}, {-1.2, 0.9, -0.3, -0.8}}) {
    plant.reset();
    for (size_t j = 0; j < kJoints.size(); ++j) plant.set_state(sig::state::joint_rad[j], q[j]);
    plant.set_state(sig::state::roll_rad, 0.05);
    plant.set_state(sig::state::pitch_rad, -0.03);
    plant.set_state(sig::state::yaw_rad, 0.7);
    plant.compute_outputs();
    const auto frames = kinematics::arm_frames(*g, q);
    std::array<double, 3> p{0, 0, 0};
    for (int i = kinematics::kArmFrames - 1; i >= 0; --i) {
      const auto& f = frames[static_cast<size_t>(i)];
      p = transform_point({f.origin_m.x, f.origin_m.y, f.origin_m.z}, rotation(f), p);
    }
    EXPECT_NEAR(p[0], plant.output(sig::out::tool_tip_x_C_m), 1e-9);
    EXPECT_NEAR(p[1], plant.output(sig::out::tool_tip_y_C_m), 1e-9);
    EXPECT_NEAR(p[2], plant.output(sig::out::tool_tip_z_C_m), 1e-9);
    const auto w = transform_point(
        {plant.output(sig::out::chassis_x_W_m), plant.output(sig::out::chassis_y_W_m),
         plant.output(sig::out::chassis_z_W_m)},
        quat_from_rpy(plant.output(sig::out::chassis_roll_rad), plant.output(sig::out::chassis_pitch_rad),
                      plant.output(sig::out::chassis_yaw_rad)),
        p);
    EXPECT_NEAR(w[0], plant.output(sig::out::tool_tip_x_W_m), 1e-9);
    EXPECT_NEAR(w[1], plant.output(sig::out::tool_tip_y_W_m), 1e-9);
    EXPECT_NEAR(w[2], plant.output(sig::out::tool_tip_z_W_m), 1e-9);
  }
}

TEST(Stamps, SimulatedTimeAsRosTime) {
  Time t = to_time(1.5);
  EXPECT_EQ(t.sec, 1);
  EXPECT_EQ(t.nanosec, 500000000u);
  t = to_time(-0.25);
  EXPECT_EQ(t.sec, -1);
  EXPECT_EQ(t.nanosec, 750000000u);
  t = to_time(2.9999999999);
  EXPECT_EQ(t.sec, 3);
  EXPECT_EQ(t.nanosec, 0u);
  EXPECT_DOUBLE_EQ(to_seconds(to_time(12.01)), 12.01);
}

// ---- the topic table: type tags, QoS profiles, lookup, the operator message

TEST(Topics, TypeTagsMapToTheIdlTypesWithRos2Names) {
  // the ROS 2 type names (rmw_cyclonedds: <pkg>::msg::dds_::<Type>_) each tag must carry
  const std::map<TopicType, std::string> ros = {
      {TopicType::kJointState, "sensor_msgs::msg::dds_::JointState_"},
      {TopicType::kOdometry, "nav_msgs::msg::dds_::Odometry_"},
      {TopicType::kTfMessage, "tf2_msgs::msg::dds_::TFMessage_"},
      {TopicType::kClock, "rosgraph_msgs::msg::dds_::Clock_"},
      {TopicType::kHydraulics, "vmsim::msg::dds_::Hydraulics_"},
      {TopicType::kOperatorInputs, "vmsim::msg::dds_::OperatorInputs_"},
      {TopicType::kSignals, "vmsim::msg::dds_::Signals_"},
      {TopicType::kRunStatus, "vmsim::msg::dds_::RunStatus_"},
      {TopicType::kMachineDescription, "vmsim::msg::dds_::MachineDescription_"},
      {TopicType::kAutomationCommand, "vmsim::msg::dds_::AutomationCommand_"},
  };
  ASSERT_EQ(ros.size(), static_cast<size_t>(kNumTopicTypes));
  for (const auto& [tag, name] : ros) {
    ASSERT_NE(descriptor(tag), nullptr);
    EXPECT_EQ(type_name(tag), name);
  }
  // each tag's C struct is the one of its descriptor
  const auto sizes = []<std::size_t... I>(std::index_sequence<I...>) {
    return std::array<std::size_t, sizeof...(I)>{sizeof(typename Idl<static_cast<TopicType>(I)>::type)...};
  }
  (std::make_index_sequence<kNumTopicTypes>{});
  for (int i = 0; i < kNumTopicTypes; ++i) {
    const auto tag = static_cast<TopicType>(i);
    EXPECT_EQ(sizes[static_cast<size_t>(i)], descriptor(tag)->m_size) << type_name(tag);
  }
  static_assert(std::is_same_v<Message<Topic::kOdom>, nav_msgs_msg_dds__Odometry_>);
  static_assert(std::is_same_v<Message<Topic::kOperatorCmd>, vmsim_msg_dds__OperatorInputs_>);
}

TEST(Topics, QosObjectsAreTheProfiles) {
  for (const TopicQos kind :
       {TopicQos::kState, TopicQos::kTf, TopicQos::kClock, TopicQos::kDescription, TopicQos::kCommand}) {
    const QosProfile p = qos_profile(kind);
    dds_qos_t* q = make_qos(kind);
    dds_reliability_kind_t r;
    dds_duration_t blocking = -1;
    ASSERT_TRUE(dds_qget_reliability(q, &r, &blocking));
    EXPECT_EQ(r, p.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT);
    EXPECT_EQ(blocking, 0) << "writers never block";
    dds_durability_kind_t d;
    ASSERT_TRUE(dds_qget_durability(q, &d));
    EXPECT_EQ(d, p.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
    dds_history_kind_t h;
    int32_t depth = 0;
    ASSERT_TRUE(dds_qget_history(q, &h, &depth));
    EXPECT_EQ(h, DDS_HISTORY_KEEP_LAST);
    EXPECT_EQ(depth, p.history_depth);
    dds_delete_qos(q);
  }
  EXPECT_EQ(qos_text(TopicQos::kState), "reliable, keep last 10, volatile");
  EXPECT_EQ(qos_text(TopicQos::kClock), "best effort, keep last 1, volatile");
  EXPECT_EQ(qos_text(TopicQos::kDescription), "reliable, keep last 1, transient-local");
}

TEST(Topics, FoundByKeyDdsNameAndRosName) {
  EXPECT_EQ(find_topic("joint_states"), &topic(Topic::kJointStates));
  EXPECT_EQ(find_topic("rt/vmsim/status"), &topic(Topic::kStatus));
  EXPECT_EQ(find_topic("/vmsim/operator_cmd"), &topic(Topic::kOperatorCmd));
  EXPECT_EQ(find_topic("/tf"), &topic(Topic::kTf));
  EXPECT_EQ(find_topic("nope"), nullptr);
  EXPECT_EQ(find_topic("/"), nullptr);
  // the dds task publishes the periodic out topics; a command topic is not one of its keys
  EXPECT_TRUE(periodic_out(topic(Topic::kSignals)));
  EXPECT_FALSE(periodic_out(topic(Topic::kDescription)));
  EXPECT_FALSE(periodic_out(topic(Topic::kAutomationCmd)));
  PublishConfig c;
  c.topics = {"automation_cmd"};
  EXPECT_THROW(PublishTask{c}, std::invalid_argument);
  c.topics = {"odom", "status"};
  EXPECT_NO_THROW(PublishTask{c});
}

TEST(Topics, MarkdownHasOneRowPerTopic) {
  const std::string md = topics_text(true, 100.0);
  std::istringstream in(md);
  std::string line;
  int rows = 0;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 2 + static_cast<int>(kNumTopics));
  EXPECT_NE(md.find("| `joint_states` | `rt/joint_states` | `sensor_msgs::msg::dds_::JointState_` | out | "
                    "reliable, keep last 10, volatile | the task's `rate` (default 100 Hz) |"),
            std::string::npos)
      << md;
  EXPECT_NE(
      md.find("| `operator_cmd` | `rt/vmsim/operator_cmd` | `vmsim::msg::dds_::OperatorInputs_` | in | "),
      std::string::npos)
      << md;
}

TEST(OperatorMessage, EveryChannelGoesThroughTheIdlAndBack) {
  hal::OperatorInputs in;
  for (int i = 0; i < hal::kNumChannels; ++i) hal::set_operator_channel(in, i, 0.01 * (i + 1));
  in.buttons = 0xA5A5F00Fu;
  in.valid = true;
  vmsim_msg_dds__OperatorInputs_ m{};
  to_msg(in, m);
  EXPECT_EQ(m.steering_wheel_angle_rad, in.steering_wheel_angle_rad);
  EXPECT_EQ(m.clutch, in.clutch);
  EXPECT_EQ(m.axes[7], in.axes[7]);
  EXPECT_EQ(m.buttons, 0xA5A5F00Fu);
  EXPECT_TRUE(m.valid);
  const hal::OperatorInputs back = from_msg(m);
  for (int i = 0; i < static_cast<int>(hal::kOperatorChannels.size()); ++i) {
    EXPECT_EQ(hal::operator_channel(back, i), hal::operator_channel(in, i))
        << hal::kOperatorChannels[static_cast<std::size_t>(i)].name;
  }
  // each IDL field is the channel of its name
  std::vector<std::string> names;
  for_each_channel(
      m, [&](int i, auto&) { names.emplace_back(hal::kOperatorChannels[static_cast<size_t>(i)].name); });
  ASSERT_EQ(names.size(), hal::kOperatorChannels.size());
  for (size_t i = 0; i < names.size(); ++i) EXPECT_EQ(names[i], hal::kOperatorChannels[i].name);
}

// ---- commands: checks, counters, staleness on virtual time

vmsim_msg_dds__AutomationCommand_ automation(double steer, double speed) {
  vmsim_msg_dds__AutomationCommand_ m{};
  m.header.frame_id = const_cast<char*>("");
  m.steering_wheel_angle_rad = steer;
  m.speed_mps = speed;
  return m;
}

TEST(Commands, NonFiniteAndOutOfRangeAreRejectedAndCounted) {
  CommandLimits lim;
  CommandValues v;
  auto ok = automation(0.5, 3.0);
  EXPECT_TRUE(accept_command(CommandKind::kAutomation, &ok, lim, v));
  EXPECT_EQ(v[0], 0.5);
  EXPECT_EQ(v[1], 3.0);
  for (auto bad : {automation(std::nan(""), 1), automation(0, std::numeric_limits<double>::infinity()),
                   automation(16.0, 1), automation(0, 31), automation(0, -6)}) {
    EXPECT_FALSE(accept_command(CommandKind::kAutomation, &bad, lim, v));
  }
  vmsim_msg_dds__OperatorInputs_ op{};
  op.throttle = 0.5;
  op.axes[2] = -0.7;
  op.valid = true;
  EXPECT_TRUE(accept_command(CommandKind::kOperator, &op, lim, v));
  EXPECT_EQ(v[1], 0.5);
  EXPECT_EQ(v[6], -0.7);  // axis2
  EXPECT_EQ(v[13], 1.0);  // valid
  op.axes[2] = -1.5;
  EXPECT_FALSE(accept_command(CommandKind::kOperator, &op, lim, v));
  op.axes[2] = 0;
  op.brake = std::nan("");
  EXPECT_FALSE(accept_command(CommandKind::kOperator, &op, lim, v));
  op.brake = 0;
  op.steering_wheel_angle_rad = 13.0;  // inside the 15 rad limit, outside the channel's two turns
  EXPECT_FALSE(accept_command(CommandKind::kOperator, &op, lim, v));
  op.steering_wheel_angle_rad = 12.0;
  EXPECT_TRUE(accept_command(CommandKind::kOperator, &op, lim, v));
  lim.max_steering_wheel_angle_rad = 10.0;  // a tighter limit is kept
  EXPECT_FALSE(accept_command(CommandKind::kOperator, &op, lim, v));

  CommandConfig cc;
  CommandReader r(CommandKind::kAutomation, cc);
  auto bad = automation(std::nan(""), 0);
  r.inject(&ok);
  r.inject(&bad);
  r.inject(&bad);
  EXPECT_EQ(r.received(), 1u);
  EXPECT_EQ(r.rejected(), 2u);
  v.fill(-1);
  EXPECT_EQ(r.latest(v, 0), 1u);
  EXPECT_EQ(v[1], 3.0) << "a rejected sample must not replace the last good one";
}

struct AutomationRig {
  Scheduler sched{2000.0};
  ExternalAutomation* task;
  VirtualClock clock;
  explicit AutomationRig(Fallback f) {
    CommandConfig cc;
    cc.deadline_s = 0.2;
    auto t = std::make_unique<ExternalAutomation>(cc, f);
    task = t.get();
    TaskSpec spec;
    spec.divisor = 20;  // 100 Hz
    sched.add(std::move(t), spec);
    sched.connect();
  }
  void run_s(double s) {
    for (int i = 0; i < static_cast<int>(std::lround(s * 2000)); ++i) sched.tick(clock);
  }
  double read(const char* name) { return sched.bus().read(sched.bus().find(name)); }
};

TEST(Commands, StaleCommandLeadsToTheFallback) {
  for (Fallback f : {Fallback::kStop, Fallback::kHold, Fallback::kZero}) {
    AutomationRig rig(f);
    rig.run_s(0.1);
    EXPECT_EQ(rig.read("automation.command_fresh"), 0.0) << "no command yet: fallback";
    EXPECT_EQ(rig.read("automation.speed_mps"), 0.0);
    auto m = automation(0.4, 2.5);
    for (int k = 0; k < 10; ++k) {  // a command every 50 ms for 0.5 s
      rig.task->reader().inject(&m);
      rig.run_s(0.05);
    }
    EXPECT_EQ(rig.read("automation.command_fresh"), 1.0);
    EXPECT_EQ(rig.read("automation.steering_wheel_angle_rad"), 0.4);
    EXPECT_EQ(rig.read("automation.speed_mps"), 2.5);
    rig.run_s(0.15);  // younger than the 0.2 s deadline: still fresh
    EXPECT_EQ(rig.read("automation.command_fresh"), 1.0);
    rig.run_s(0.1);  // now older
    EXPECT_EQ(rig.read("automation.command_fresh"), 0.0);
    EXPECT_GT(rig.read("automation.command_age_s"), 0.2);
    EXPECT_EQ(rig.task->freshness().stale_transitions(), 1u);
    const double steer = rig.read("automation.steering_wheel_angle_rad");
    const double speed = rig.read("automation.speed_mps");
    EXPECT_EQ(steer, f == Fallback::kZero ? 0.0 : 0.4);
    EXPECT_EQ(speed, f == Fallback::kHold ? 2.5 : 0.0);
    rig.task->reader().inject(&m);  // a new command takes over again
    rig.run_s(0.02);
    EXPECT_EQ(rig.read("automation.speed_mps"), 2.5);
  }
}

TEST(Commands, TheSummaryCountsTheAutomationsAcceptedAndRejectedCommands) {
  AutomationRig rig(Fallback::kStop);
  auto ok = automation(0.2, 1.0);
  auto bad = automation(0, 31);  // beyond the speed limit
  rig.task->reader().inject(&ok);
  for (int k = 0; k < 3; ++k) rig.task->reader().inject(&bad);
  rig.run_s(0.05);
  nlohmann::json j;
  rig.task->summarize(j);
  ASSERT_TRUE(j.contains("automation_commands")) << j.dump();
  const auto& c = j["automation_commands"];
  EXPECT_EQ(c["accepted"], 1);
  EXPECT_EQ(c["rejected"], 3);
  EXPECT_EQ(c["topic"], rig.task->reader().config().topic);
  EXPECT_EQ(c["fresh_at_end"], true);
}

TEST(Commands, OperatorSourceGoesNeutralWhenStale) {
  CommandConfig cc;
  cc.deadline_s = 0.1;
  DdsOperatorSource src(cc);
  vmsim_msg_dds__OperatorInputs_ op{};
  op.steering_wheel_angle_rad = 1.0;
  op.throttle = 0.3;
  op.axes[0] = 0.8;
  op.buttons = 5;
  op.valid = true;
  src.reader().inject(&op);
  hal::OperatorInputs in;
  const auto& st = src.poll(1.0, in);
  EXPECT_TRUE(in.valid);
  EXPECT_EQ(in.steering_wheel_angle_rad, 1.0);
  EXPECT_EQ(in.throttle, 0.3);
  EXPECT_EQ(in.axes[0], 0.8);
  EXPECT_EQ(in.buttons, 5u);
  EXPECT_TRUE(st.connected);
  src.poll(1.05, in);
  EXPECT_TRUE(in.valid);
  src.poll(1.2, in);
  EXPECT_FALSE(in.valid);
  EXPECT_EQ(in.throttle, 0.0);
  EXPECT_EQ(in.axes[0], 0.0);
  EXPECT_EQ(src.status().timeouts, 1u);
  EXPECT_TRUE(src.status().fault);
}

// ---- the real-time path with real DDS on loopback

Registry& registry() {
  static Registry r = [] {
    Registry reg = default_registry();
    add_dds_kinds(reg);
    return reg;
  }();
  return r;
}

fs::path temp_dir(const std::string& name) {
  fs::path d = fs::temp_directory_path() / ("vmsim_dds_test_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// plant_dds.yaml on its own domain, with or without its `tasks:` section.
std::string plant_scenario(const fs::path& dir, int domain, bool with_dds, const std::string& extra = "") {
  std::string text = slurp(fs::path(VMSIM_SOURCE_DIR) / "scenarios/plant_dds.yaml");
  // std::regex is avoided: GCC 12 warns about its internals under ASan (-Wmaybe-uninitialized)
  for (size_t at = text.find("domain: 42"); at != std::string::npos; at = text.find("domain: 42", at)) {
    text.replace(at, 10, "domain: " + std::to_string(domain));
  }
  if (!with_dds) {
    const size_t a = text.find("\ntasks:"), b = text.find("\noutputs:");
    text.erase(a, b - a);
  }
  text += extra;
  const fs::path f = dir / (with_dds ? "with_dds.yaml" : "without_dds.yaml");
  std::ofstream(f) << text;
  return f.string();
}

struct LoopResult {
  LoopStats loop;
  std::vector<TaskStats> tasks;
  std::vector<std::string> names;
  long allocations = 0;
  std::string log;
};

// As the runtime's own allocation test: build, start, then count on this (the loop) thread only.
LoopResult run_loop(const std::string& file, const fs::path& out, double duration_s) {
  ScenarioOverrides ov;
  ov.mode = RunMode::kRealtime;
  ov.duration_s = duration_s;
  ov.out_dir = out.string();
  auto sim = Simulation::load(file, registry(), ov);
  Scheduler& s = sim->scheduler();
  for (int i = 0; i < s.size(); ++i) s.task(i).start();
  VirtualClock clock;
  Loop loop(s, clock);
  const auto ticks = static_cast<std::uint64_t>(duration_s * s.base_rate_hz());
  LoopResult r;
  RunOutcome o;
  {
    test::Counting counting;
    o = loop.run_realtime(ticks, RealtimeOptions{});
    r.allocations = counting.allocations();
  }
  EXPECT_EQ(o.reason, StopReason::kCompleted);
  r.loop = loop.stats();
  r.tasks.resize(static_cast<size_t>(s.size()));
  s.copy_stats(r.tasks);
  for (int i = 0; i < s.size(); ++i) r.names.emplace_back(s.task(i).name());
  s.finish();
  // the loop is driven by hand here: the log keeps its .part name (Simulation::run renames it)
  r.log = slurp(fs::exists(out / "log.csv") ? out / "log.csv" : out / "log.csv.part");
  return r;
}

TEST(RealTimePath, CountingWorks) {
  test::Counting c;
  auto* p = new std::vector<int>(100);
  test::keep(p);
  delete p;
  EXPECT_GE(c.allocations(), 1) << "the counter must see allocations, or the tests below prove nothing";
}

TEST(RealTimePath, LoopStatisticsUnchangedAndNoAllocationWithDdsOn) {
  const auto dir = temp_dir("loop");
  // external automation (commands in) and a DDS operator source too, so the whole RT side is there
  const std::string extra =
      "automation: {mode: external, domain: " + std::to_string(VMSIM_TEST_DOMAIN_AUTOMATION) +
      ", loopback: true}\n";
  const std::string with = plant_scenario(dir, VMSIM_TEST_DOMAIN_AUTOMATION, true, extra);
  const std::string without = plant_scenario(dir, VMSIM_TEST_DOMAIN_AUTOMATION, false, extra);
  const LoopResult a = run_loop(without, dir / "a", 1.0);
  const LoopResult b = run_loop(with, dir / "b", 1.0);
  EXPECT_EQ(b.allocations, 0) << "DDS on: the loop thread allocated";
  EXPECT_EQ(a.allocations, 0);
  EXPECT_EQ(a.loop.overruns, b.loop.overruns);
  EXPECT_EQ(a.loop.missed_periods, b.loop.missed_periods);
  EXPECT_EQ(a.loop.catchup_ticks, b.loop.catchup_ticks);
  EXPECT_EQ(a.loop.ticks, b.loop.ticks);
  EXPECT_EQ(a.loop.max_lateness_ns, b.loop.max_lateness_ns);
  for (int i = 0; i < Histogram::kBins; ++i) {
    ASSERT_EQ(a.loop.wake_latency.bin(i), b.loop.wake_latency.bin(i)) << "wake-up latency bin " << i;
  }
  // every task of the run without DDS ran as often, as long and as often over budget with it
  for (size_t i = 0; i < a.names.size(); ++i) {
    size_t k = 0;
    while (k < b.names.size() && b.names[k] != a.names[i]) ++k;
    ASSERT_LT(k, b.names.size()) << a.names[i];
    EXPECT_EQ(a.tasks[i].runs, b.tasks[k].runs) << a.names[i];
    EXPECT_EQ(a.tasks[i].budget_overruns, b.tasks[k].budget_overruns) << a.names[i];
    EXPECT_EQ(a.tasks[i].exec.count(), b.tasks[k].exec.count()) << a.names[i];
    EXPECT_EQ(a.tasks[i].exec.max_ns(), b.tasks[k].exec.max_ns()) << a.names[i];
  }
  // and DDS does not change the simulation: the logs are identical
  EXPECT_EQ(a.log, b.log);
  EXPECT_FALSE(a.log.empty());
}

// A minimal observer bus for the publish task: a few joint signals written by a test task.
class Writer final : public Task {
 public:
  std::string_view name() const noexcept override { return "writer"; }
  void declare(SignalBus& bus) override {
    for (const char* j : kJoints) {
      ids_.push_back(bus.add(std::string("joint_") + j + "_rad", "rad", "writer"));
      ids_.push_back(bus.add(std::string("joint_") + j + "_rate_radps", "rad/s", "writer"));
      ids_.push_back(bus.add(std::string(j) + "_joint_torque_Nm", "N m", "writer"));
    }
  }
  void connect(const SignalBus&) override {}
  void step(TaskIo& io) noexcept override {
    for (size_t i = 0; i < ids_.size(); ++i) io.write(ids_[i], io.t_s() + static_cast<double>(i));
  }

 private:
  std::vector<SignalId> ids_;
};

TEST(RealTimePath, StepNeverWaitsForAStalledPublisher) {
  Scheduler s(2000.0);
  s.add(std::make_unique<Writer>(), TaskSpec{});
  PublishConfig pc;
  pc.domain.domain_id = VMSIM_TEST_DOMAIN_PUBLISHER;
  pc.domain.loopback = true;
  pc.topics = {"joint_states", "status"};
  pc.ring_rows = 8;
  auto t = std::make_unique<PublishTask>(pc);
  PublishTask* pub = t.get();
  TaskSpec spec;
  s.add(std::move(t), spec);  // every base tick: 2 kHz, harder than any publish rate
  s.connect();
  pub->start();
  pub->pause_publisher(true);
  VirtualClock clock;
  {
    test::Counting c;
    for (int i = 0; i < 1000; ++i) ASSERT_EQ(s.tick(clock), Scheduler::TickResult::kOk);
    EXPECT_EQ(c.allocations(), 0);
  }
  // the publisher took nothing: the ring filled, every further row was dropped and counted
  EXPECT_EQ(pub->queued(), 8u);
  EXPECT_EQ(pub->dropped(), 992u);
  pub->pause_publisher(false);  // the publisher drains the ring within its 100 ms poll
  for (int i = 0; i < 500 && pub->written() < 2 * 8; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(pub->written(), 2u * 8u) << "8 rows, two topics each";
  for (int i = 0; i < 4; ++i) s.tick(clock);  // each wakes the publisher
  for (int i = 0; i < 500 && pub->written() < 2 * 12; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(pub->written(), 2u * 12u) << "8 + 4 rows, two topics each";
  EXPECT_EQ(pub->dropped(), 992u);
  EXPECT_EQ(pub->write_errors(), 0u);
  s.finish();
}

// The publisher's polling window, in virtual time: rows of a 100 Hz publish class on a 2 kHz
// base rate (20 ticks), each late by up to `jitter` after its tick's schedule.
namespace {
constexpr std::int64_t kLead = 200000;      // [ns]
constexpr std::int64_t kPeriod = 10000000;  // [ns] one row
constexpr std::int64_t kStart = 123456789;  // [ns] the schedule's origin
}  // namespace

TEST(PollWindow, OpensBeforeTheNextRowAndClosesAfterIt) {
  PollWindow w(kLead);
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::int64_t> jitter(0, 60000);  // 0..60 µs late
  int inside = 0, rows = 0;
  for (int k = 0; k < 500; ++k) {
    const std::int64_t t = kStart + k * kPeriod + jitter(rng);
    if (k >= 3) {
      const auto win = w.next();
      ASSERT_FALSE(win.empty()) << "row " << k;
      ++rows;
      if (win.begin_ns <= t && t < win.end_ns) ++inside;
      // opens at most the lead and the jitter (and a little: the period is an estimate carried
      // forward over up to eight rows) before the row's schedule, closes as soon after it
      EXPECT_GE(win.begin_ns, kStart + k * kPeriod - kLead - 100000) << "row " << k;
      EXPECT_LE(win.end_ns, kStart + k * kPeriod + 2 * kLead + 100000) << "row " << k;
    }
    w.arrived(20.0 * k, t);
  }
  EXPECT_EQ(inside, rows) << "every row came inside its window";
  EXPECT_NEAR(static_cast<double>(w.period_ns()), static_cast<double>(kPeriod), 60000.0);
}

TEST(PollWindow, ALateRowDoesNotMoveTheNextWindowLate) {
  PollWindow w(kLead);
  for (int k = 0; k < 8; ++k) w.arrived(20.0 * k, kStart + k * kPeriod);
  w.arrived(20.0 * 8, kStart + 8 * kPeriod + 3000000);  // 3 ms late (the loop overran)
  const auto win = w.next();
  const std::int64_t due = kStart + 9 * kPeriod;
  EXPECT_LE(win.begin_ns, due);
  EXPECT_GT(win.end_ns, due) << "the on-time rows carry the schedule forward";
}

TEST(PollWindow, DroppedRowsKeepTheGrid) {
  PollWindow w(kLead);
  for (int k : {0, 1, 2, 5, 6, 9}) w.arrived(20.0 * k, kStart + k * kPeriod);  // 3, 4, 7, 8 dropped
  const auto win = w.next();
  const std::int64_t due = kStart + 10 * kPeriod;  // the next tick step is still 20
  EXPECT_TRUE(win.begin_ns <= due && due < win.end_ns) << win.begin_ns - due << " .. " << win.end_ns - due;
  EXPECT_EQ(w.period_ns(), kPeriod);
}

TEST(PollWindow, NoWindowWhenOffTooFewRowsTooFastOrRestarted) {
  PollWindow off(0);
  for (int k = 0; k < 8; ++k) off.arrived(20.0 * k, kStart + k * kPeriod);
  EXPECT_TRUE(off.next().empty()) << "lead 0: never poll";
  PollWindow w(kLead);
  EXPECT_TRUE(w.next().empty());
  w.arrived(0, kStart);
  w.arrived(20, kStart + kPeriod);
  EXPECT_TRUE(w.next().empty()) << "two rows are no period";
  w.arrived(40, kStart + 2 * kPeriod);
  EXPECT_FALSE(w.next().empty());
  w.arrived(0, kStart + 3 * kPeriod);  // the tick went back: a restarted loop
  EXPECT_TRUE(w.next().empty());
  PollWindow fast(kLead);  // rows 0.5 ms apart (SIL pace, or 2 kHz): the thread is busy anyway
  for (int k = 0; k < 8; ++k) fast.arrived(k, kStart + k * 500000);
  EXPECT_TRUE(fast.next().empty());
}

namespace {
// Runs `rows` ticks of a dry-run publisher (100 Hz rows on a 2 kHz base rate, 2 ms of wall time
// between rows) from a thread with the given scheduling policy, and returns its summary.
nlohmann::json publish_from_thread(int policy, int rows, bool& policy_set) {
  Scheduler s(2000.0);
  s.add(std::make_unique<Writer>(), TaskSpec{});
  PublishConfig pc;
  pc.topics = {"joint_states"};
  pc.poll_lead_ns = 200000;
  auto t = std::make_unique<PublishTask>(pc);
  PublishTask* pub = t.get();
  TaskSpec spec;
  spec.divisor = 20;
  s.add(std::move(t), spec);
  s.connect();
  pub->set_dry_run(true);
  pub->start();
  VirtualClock clock;
  policy_set = true;
  std::thread loop([&] {
    if (policy != SCHED_OTHER) {
      sched_param sp{};
      sp.sched_priority = 10;
      policy_set = pthread_setschedparam(pthread_self(), policy, &sp) == 0;
      if (!policy_set) return;
    }
    auto next = std::chrono::steady_clock::now();
    for (int i = 0; i < rows * 20; ++i) {
      s.tick(clock);
      if (i % 20 == 19) {
        next += std::chrono::milliseconds(2);
        std::this_thread::sleep_until(next);
      }
    }
  });
  loop.join();
  for (int i = 0; i < 500 && pub->written() < static_cast<std::uint64_t>(rows); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  s.finish();
  nlohmann::json j;
  pub->summarize(j);
  return j["dds"];
}
}  // namespace

// Polling beside a SCHED_FIFO loop only; either way every row is published. How many rows are
// found polling depends on the machine's timing, so it is printed, not asserted.
TEST(Publisher, PollsBesideAFifoLoopOnlyAndPublishesEveryRow) {
  bool set = false;
  const nlohmann::json other = publish_from_thread(SCHED_OTHER, 200, set);
  EXPECT_FALSE(other["polling"].get<bool>()) << other.dump();
  EXPECT_EQ(other["rows"], 200);
  EXPECT_EQ(other["samples_written"], 200);
  EXPECT_EQ(other["batches_polled"], 0);
  const nlohmann::json fifo = publish_from_thread(SCHED_FIFO, 200, set);
  if (!set) GTEST_SKIP() << "NOT RUN: SCHED_FIFO is not permitted here (needs root or CAP_SYS_NICE)";
  std::printf("beside SCHED_FIFO: %s\n", fifo.dump().c_str());
  EXPECT_TRUE(fifo["polling"].get<bool>()) << fifo.dump();
  EXPECT_EQ(fifo["rows"], 200);
  EXPECT_EQ(fifo["samples_written"], 200);
  EXPECT_EQ(fifo["dropped_rows"], 0);
}

// The recorder in real time: step() copies a row into its ring and returns, whatever the writer
// thread does (no allocation, no waiting); a full ring drops rows and counts them.
TEST(RealTimePath, RecorderStepNeitherAllocatesNorWaits) {
  const auto dir = temp_dir("record_rt");
  Scheduler s(2000.0);
  s.add(std::make_unique<Writer>(), TaskSpec{});
  RecordConfig rc;
  rc.path = (dir / "rt.mcap").string();
  rc.topics = {"joint_states", "clock"};
  rc.ring_rows = 8;
  rc.lossless = false;  // real time
  auto t = std::make_unique<RecordTask>("log", rc);
  RecordTask* rec = t.get();
  s.add(std::move(t), TaskSpec{});
  s.connect();
  EXPECT_EQ(rec->channels(), (std::vector<std::string>{"/joint_states", "/clock", "/vmsim/description"}));
  rec->start();
  VirtualClock clock;
  {
    test::Counting c;
    for (int i = 0; i < 5000; ++i) ASSERT_EQ(s.tick(clock), Scheduler::TickResult::kOk);
    EXPECT_EQ(c.allocations(), 0);
  }
  // at 2 kHz of virtual time the ticks come faster than the writer thread takes them: some rows are
  // dropped and counted, none is lost silently
  EXPECT_EQ(rec->close_outputs(true), "");
  EXPECT_EQ(rec->rows() + rec->dropped(), 5000u);
  EXPECT_GT(rec->rows(), 0u);
  EXPECT_TRUE(fs::exists(dir / "rt.mcap"));
  EXPECT_FALSE(fs::exists(dir / "rt.mcap.part"));
  s.finish();
}

// In SIL the loop waits for room instead: every row reaches the file.
TEST(Recorder, SilLosesNoRow) {
  const auto dir = temp_dir("record_sil");
  Scheduler s(2000.0);
  s.add(std::make_unique<Writer>(), TaskSpec{});
  RecordConfig rc;
  rc.path = (dir / "sil.mcap").string();
  rc.topics = {"joint_states"};
  rc.ring_rows = 4;
  auto t = std::make_unique<RecordTask>("log", rc);
  RecordTask* rec = t.get();
  s.add(std::move(t), TaskSpec{});
  s.connect();
  rec->start();
  VirtualClock clock;
  for (int i = 0; i < 3000; ++i) ASSERT_EQ(s.tick(clock), Scheduler::TickResult::kOk);
  EXPECT_EQ(rec->close_outputs(true), "");
  EXPECT_EQ(rec->rows(), 3000u);
  EXPECT_EQ(rec->dropped(), 0u);
  s.finish();
}

TEST(Discovery, DescriptionReachesALateJoinerAndNamesFollowRos2) {
  const auto dir = temp_dir("late");
  ScenarioOverrides ov;
  ov.out_dir = (dir / "out").string();
  auto sim = Simulation::load(plant_scenario(dir, VMSIM_TEST_DOMAIN_LATE_JOINER, true), registry(), ov);
  Scheduler& s = sim->scheduler();
  for (int i = 0; i < s.size(); ++i) s.task(i).start();
  // the late joiner: a reader created after the description was written (transient-local)
  DomainOptions d;
  d.domain_id = VMSIM_TEST_DOMAIN_LATE_JOINER;
  d.loopback = true;
  auto pp = Participant::get(d);
  const dds_entity_t rd = make_reader(*pp, topic(Topic::kDescription));
  void* samples[1] = {nullptr};
  dds_sample_info_t info[1];
  int got = 0;
  for (int i = 0; i < 500 && got == 0; ++i) {
    if (dds_take(rd, samples, info, 1, 1) > 0) {
      if (info[0].valid_data) {
        const auto& m = *static_cast<const Message<Topic::kDescription>*>(samples[0]);
        ++got;
        ASSERT_EQ(m.joints._length, 4u);
        EXPECT_STREQ(m.joints._buffer[1].name, "boom");
        EXPECT_STREQ(m.joints._buffer[1].child_frame, "boom_link");
        EXPECT_DOUBLE_EQ(m.joints._buffer[1].max_position_rad, 1.2);
        EXPECT_GT(m.parameters._length, 100u);
        EXPECT_GT(m.signal_names._length, 8u);  // joint_*_rad, tool_tip_*_W_m, valve_cmd_* ...
        EXPECT_EQ(m.signals_layout_id,
                  layout_id(std::vector<std::string>(m.signal_names._buffer,
                                                     m.signal_names._buffer + m.signal_names._length)));
      }
      dds_return_loan(rd, samples, 1);
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }
  EXPECT_EQ(got, 1);
  // ROS 2 names and QoS as seen by discovery (what `ros2 topic info -v` reads)
  const dds_entity_t pubs =
      dds_create_reader(pp->handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr);
  std::map<std::string, std::string> types;
  std::map<std::string, dds_durability_kind_t> durability;
  std::map<std::string, dds_reliability_kind_t> reliability;
  std::map<std::string, int> depth;
  for (int i = 0; i < 300 && types.size() < 5; ++i) {
    while (dds_take(pubs, samples, info, 1, 1) > 0) {
      if (info[0].valid_data) {
        const auto& e = *static_cast<const dds_builtintopic_endpoint_t*>(samples[0]);
        types[e.topic_name] = e.type_name;
        dds_durability_kind_t k;
        if (dds_qget_durability(e.qos, &k)) durability[e.topic_name] = k;
        dds_reliability_kind_t r;
        if (dds_qget_reliability(e.qos, &r, nullptr)) reliability[e.topic_name] = r;
        dds_history_kind_t h;
        int32_t n = 0;
        if (dds_qget_history(e.qos, &h, &n)) depth[e.topic_name] = n;
      }
      dds_return_loan(pubs, samples, 1);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  // every publication seen is a topic of the table, with the table's type and QoS
  for (const auto& [name, type] : types) {
    const TopicInfo* t = find_topic(name);
    ASSERT_NE(t, nullptr) << name << " is not in kTopics";
    const QosProfile q = qos_profile(t->qos);
    EXPECT_EQ(type, type_name(t->type)) << name;
    EXPECT_EQ(durability[name], q.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE)
        << name;
    EXPECT_EQ(reliability[name], q.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT) << name;
    EXPECT_EQ(depth[name], q.history_depth) << name;
  }
  EXPECT_EQ(types["rt/joint_states"], "sensor_msgs::msg::dds_::JointState_");
  EXPECT_EQ(types["rt/odom"], "nav_msgs::msg::dds_::Odometry_");
  EXPECT_EQ(types["rt/tf"], "tf2_msgs::msg::dds_::TFMessage_");
  EXPECT_EQ(types["rt/clock"], "rosgraph_msgs::msg::dds_::Clock_");
  EXPECT_EQ(types["rt/vmsim/description"], "vmsim::msg::dds_::MachineDescription_");
  EXPECT_EQ(durability["rt/vmsim/description"], DDS_DURABILITY_TRANSIENT_LOCAL);
  EXPECT_EQ(durability["rt/joint_states"], DDS_DURABILITY_VOLATILE);
  dds_delete(pubs);
  dds_delete(rd);
  s.finish();
}

// The bytes on the wire, written out by hand from the CDR rules (XCDR1, little endian: 4-byte
// encapsulation header 00 01 00 00; every primitive aligned to its size from the body start,
// doubles to 8; strings as uint32 length with the NUL, then the bytes; sequences as uint32 count,
// then the elements): what rmw_cyclonedds and every ROS 2 node expect of a sensor_msgs/JointState.
TEST(Wire, JointStateIsPlainCdrInRosFieldOrder) {
  DomainOptions d;
  d.domain_id = VMSIM_TEST_DOMAIN_WIRE;
  d.loopback = true;
  auto pp = Participant::get(d);
  const dds_entity_t rd = make_reader(*pp, topic(Topic::kJointStates));
  const dds_entity_t wr = make_writer(*pp, topic(Topic::kJointStates));
  char* names[2] = {const_cast<char*>("slew"), const_cast<char*>("boom")};
  double pos[2] = {0.5, -1.0}, eff[1] = {2.0};
  sensor_msgs_msg_dds__JointState_ m{};
  m.header.stamp.sec = 1;
  m.header.stamp.nanosec = 2;
  m.header.frame_id = const_cast<char*>("base_link");
  m.name = {2, 2, names, false};
  m.position = {2, 2, pos, false};
  m.velocity = {0, 0, nullptr, false};
  m.effort = {1, 1, eff, false};
  ASSERT_EQ(dds_write(wr, &m), DDS_RETCODE_OK);

  std::vector<unsigned char> want = {0x00, 0x01, 0x00, 0x00};  // CDR_LE
  auto u32 = [&](std::uint32_t v) {
    while ((want.size() - 4) % 4) want.push_back(0);
    for (int i = 0; i < 4; ++i) want.push_back(static_cast<unsigned char>(v >> (8 * i)));
  };
  auto f64 = [&](double v) {
    while ((want.size() - 4) % 8) want.push_back(0);
    std::uint64_t b;
    std::memcpy(&b, &v, 8);
    for (int i = 0; i < 8; ++i) want.push_back(static_cast<unsigned char>(b >> (8 * i)));
  };
  auto str = [&](const char* s) {
    u32(static_cast<std::uint32_t>(std::strlen(s) + 1));
    for (const char* c = s; *c; ++c) want.push_back(static_cast<unsigned char>(*c));
    want.push_back(0);
  };
  u32(1);  // header.stamp.sec
  u32(2);  // header.stamp.nanosec
  str("base_link");
  u32(2);  // name
  str("slew");
  str("boom");
  u32(2);  // position
  f64(0.5);
  f64(-1.0);
  u32(0);  // velocity
  u32(1);  // effort
  f64(2.0);

  ddsi_serdata* sd = nullptr;
  dds_sample_info_t info;
  int n = 0;
  for (int i = 0; i < 300 && n <= 0; ++i) {
    n = dds_takecdr(rd, &sd, 1, &info, DDS_ANY_STATE);
    if (n <= 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  ASSERT_EQ(n, 1);
  std::vector<unsigned char> got(ddsi_serdata_size(sd));
  ddsi_serdata_to_ser(sd, 0, got.size(), got.data());
  ddsi_serdata_unref(sd);
  // Cyclone pads the body to a multiple of 4 and notes the padding in the options bytes
  ASSERT_GE(got.size(), want.size());
  EXPECT_EQ(std::vector<unsigned char>(got.begin(), got.begin() + static_cast<long>(want.size())), want);
  // the recorder's serialiser gives exactly the bytes the reader received, padding and options too
  CdrSerializer cdr;
  const auto mine = cdr.serialize(TopicType::kJointState, &m);
  EXPECT_EQ(std::vector<unsigned char>(reinterpret_cast<const unsigned char*>(mine.data()),
                                       reinterpret_cast<const unsigned char*>(mine.data()) + mine.size()),
            got);
  dds_delete(wr);
  dds_delete(rd);
}

TEST(Config, BadKeysAndValuesNameTheFileAndKey) {
  const auto dir = temp_dir("config");
  auto load = [&](const std::string& tasks) {
    std::string text = slurp(fs::path(VMSIM_SOURCE_DIR) / "scenarios/plant_dds.yaml");
    const size_t a = text.find("\ntasks:"), b = text.find("\noutputs:");
    text.replace(a, b - a, "\n" + tasks);
    const fs::path f = dir / "bad.yaml";
    std::ofstream(f) << text;
    try {
      Simulation::load(f.string(), registry());
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("loaded");
  };
  EXPECT_NE(load("tasks:\n  - {kind: dds, rate: 1000}\n")
                .find("tasks[0].rate: 1000 Hz is above the publisher's 500 Hz"),
            std::string::npos);
  EXPECT_NE(load("tasks:\n  - {kind: dds, rate: 300}\n").find("tasks[0].rate: 300 Hz does not divide"),
            std::string::npos);
  EXPECT_NE(load("tasks:\n  - {kind: dds, topics: [joint_state]}\n").find("unknown DDS topic 'joint_state'"),
            std::string::npos);
  EXPECT_NE(load("tasks:\n  - {kind: dds, domian: 3}\n").find("domian"), std::string::npos);
  EXPECT_NE(load("tasks:\n  - {kind: dds, domain: 300}\n").find("bad.yaml"), std::string::npos);
  EXPECT_EQ(load("tasks:\n  - {kind: dds, rate: 500, topics: [joint_states, tf]}\n"), "loaded");
}

// ---- the URDF (docs/ros2/vmsim/urdf/vmsim.urdf, from the parameter files by runtime/dds/ros2_files.py)

/// One element of a small XML reader: enough for a URDF (elements, attributes; text is ignored).
struct XmlElement {
  std::string name;
  std::map<std::string, std::string> attributes;
  std::vector<XmlElement> children;
  const XmlElement* child(const std::string& n) const {
    for (const auto& c : children)
      if (c.name == n) return &c;
    return nullptr;
  }
};

XmlElement parse_xml(const std::string& text) {
  XmlElement root;
  std::vector<XmlElement*> open{&root};
  size_t i = 0;
  while ((i = text.find('<', i)) != std::string::npos) {
    if (text.compare(i, 4, "<!--") == 0) {
      i = text.find("-->", i);
      if (i == std::string::npos) throw std::runtime_error("unterminated XML comment");
      continue;
    }
    const size_t end = text.find('>', i);
    if (end == std::string::npos) throw std::runtime_error("unterminated XML tag");
    std::string tag = text.substr(i + 1, end - i - 1);
    i = end + 1;
    if (tag.empty() || tag[0] == '?') continue;
    if (tag[0] == '/') {
      if (open.size() < 2 || open.back()->name != tag.substr(1))
        throw std::runtime_error("mismatched </" + tag);
      open.pop_back();
      continue;
    }
    const bool closed = tag.back() == '/';
    if (closed) tag.pop_back();
    std::istringstream in(tag);
    XmlElement e;
    in >> e.name;
    std::string rest((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (size_t k = 0; (k = rest.find('=', k)) != std::string::npos;) {
      size_t ks = rest.find_last_of(" \t\n", k);
      ks = ks == std::string::npos ? 0 : ks + 1;
      const size_t q1 = rest.find('"', k), q2 = rest.find('"', q1 + 1);
      if (q1 == std::string::npos || q2 == std::string::npos)
        throw std::runtime_error("bad attribute in <" + tag);
      e.attributes[rest.substr(ks, k - ks)] = rest.substr(q1 + 1, q2 - q1 - 1);
      k = q2 + 1;
    }
    open.back()->children.push_back(std::move(e));
    if (!closed) open.push_back(&open.back()->children.back());
  }
  if (open.size() != 1) throw std::runtime_error("unclosed XML element <" + open.back()->name + ">");
  return root;
}

kinematics::Vec3 xyz(const XmlElement* e, const char* attribute) {
  kinematics::Vec3 v;
  if (e == nullptr || e->attributes.count(attribute) == 0) return v;
  std::istringstream in(e->attributes.at(attribute));
  in >> v.x >> v.y >> v.z;
  return v;
}

// The URDF's kinematic chain, composed from its joint origins (xyz, rpy) and axes, ends at the
// plant's own tool tip; its joints and frames are the names vmsim publishes (rt/joint_states,
// rt/tf) and its limits the plant's end stops.
TEST(Urdf, ChainEndsAtThePlantsToolTipWithRos2Names) {
  namespace sig = gen::plant::signals;
  using kinematics::Pose;
  const XmlElement doc = parse_xml(slurp(fs::path(VMSIM_SOURCE_DIR) / "docs/ros2/vmsim/urdf/vmsim.urdf"));
  const XmlElement* robot = doc.child("robot");
  ASSERT_NE(robot, nullptr);
  std::map<std::string, const XmlElement*> joint_of_child;
  for (const auto& e : robot->children) {
    if (e.name == "joint") joint_of_child[e.child("child")->attributes.at("link")] = &e;
  }
  std::vector<const XmlElement*> chain;  // base_link ... tool_tip
  for (std::string link = "tool_tip"; joint_of_child.count(link) > 0;) {
    chain.insert(chain.begin(), joint_of_child[link]);
    link = joint_of_child[link]->child("parent")->attributes.at("link");
    ASSERT_LT(chain.size(), 10u) << "a cycle in the URDF";
  }
  ASSERT_EQ(chain.size(), static_cast<size_t>(kinematics::kArmFrames));
  EXPECT_EQ(chain.front()->child("parent")->attributes.at("link"), "base_link");

  ModelInstance plant(gen::plant::info());
  const auto g = kinematics::ArmGeometry::from_model(plant.info());
  ASSERT_TRUE(g.has_value());
  const auto frames = kinematics::arm_frames(*g, {});
  for (size_t i = 0; i < chain.size(); ++i) {
    EXPECT_EQ(chain[i]->child("parent")->attributes.at("link"), frames[i].parent);
    EXPECT_EQ(chain[i]->child("child")->attributes.at("link"), frames[i].child);
    if (i < kJoints.size()) {
      EXPECT_EQ(chain[i]->attributes.at("name"), kJoints[i]);
      EXPECT_EQ(chain[i]->attributes.at("type"), "revolute");
      const XmlElement* limit = chain[i]->child("limit");
      ASSERT_NE(limit, nullptr);
      EXPECT_NEAR(std::stod(limit->attributes.at("lower")), g->limits_rad[i][0], 1e-12);
      EXPECT_NEAR(std::stod(limit->attributes.at("upper")), g->limits_rad[i][1], 1e-12);
    } else {
      EXPECT_EQ(chain[i]->attributes.at("type"), "fixed");
    }
  }
  for (const kinematics::JointAngles q :
       {kinematics::JointAngles{0.3, 0.4, -1.0, 0.2}, {-1.2, 0.9, -0.3, -0.8}, {2.5, -0.5, 0.2, 1.1}}) {
    plant.reset();
    for (size_t j = 0; j < kJoints.size(); ++j) plant.set_state(sig::state::joint_rad[j], q[j]);
    plant.compute_outputs();
    Pose
        tip;  // tool_tip in base_link: origin (rpy as URDF: Rz(yaw) Ry(pitch) Rx(roll)) then the joint's turn
    for (size_t i = 0; i < chain.size(); ++i) {
      const XmlElement* origin = chain[i]->child("origin");
      const auto rpy = xyz(origin, "rpy");
      Pose step = kinematics::compose(
          kinematics::compose(kinematics::rot_z(rpy.z, xyz(origin, "xyz")), kinematics::rot_y(rpy.y)),
          kinematics::rot_x(rpy.x));
      if (i < kJoints.size())
        step = kinematics::compose(step, kinematics::axis_angle(xyz(chain[i]->child("axis"), "xyz"), q[i]));
      tip = kinematics::compose(tip, step);
    }
    EXPECT_NEAR(tip.p.x, plant.output(sig::out::tool_tip_x_C_m), 1e-9);
    EXPECT_NEAR(tip.p.y, plant.output(sig::out::tool_tip_y_C_m), 1e-9);
    EXPECT_NEAR(tip.p.z, plant.output(sig::out::tool_tip_z_C_m), 1e-9);
  }
}

// ---- the domain id: an explicit key or option > ROS_DOMAIN_ID > 0

TEST(Domain, RosDomainIdIsTheDefaultAndAnExplicitDomainWins) {
  auto read = [](const std::string& yaml) {
    const auto c = ConfigNode::parse_string(yaml, "test.yaml").bind(DomainOptions::schema());
    return DomainOptions::from_config(c, "").domain_id;
  };
  unsetenv("ROS_DOMAIN_ID");
  EXPECT_EQ(default_domain_id(), 0u);
  EXPECT_EQ(read("loopback: true\n"), 0u);
  setenv("ROS_DOMAIN_ID", "", 1);  // empty: unset, as ROS 2 reads it
  EXPECT_EQ(read("loopback: true\n"), 0u);
  setenv("ROS_DOMAIN_ID", "17", 1);
  EXPECT_EQ(default_domain_id(), 17u);
  EXPECT_EQ(default_domain_origin(), "ROS_DOMAIN_ID=17");
  EXPECT_EQ(read("loopback: true\n"), 17u);
  EXPECT_EQ(read("domain: 5\n"), 5u);
  EXPECT_EQ(read("domain: 0\n"), 0u);
  for (const char* bad : {"abc", "300", "-1", "7x"}) {
    setenv("ROS_DOMAIN_ID", bad, 1);
    EXPECT_THROW(default_domain_id(), std::runtime_error) << bad;
    try {
      read("loopback: true\n");
      ADD_FAILURE() << "ROS_DOMAIN_ID=" << bad << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("ROS_DOMAIN_ID='" + std::string(bad) + "'"), std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find("test.yaml"), std::string::npos) << e.what();
    }
    EXPECT_EQ(read("domain: 9\n"), 9u);  // an explicit key does not read the variable
  }
  unsetenv("ROS_DOMAIN_ID");
}

}  // namespace
}  // namespace vmsim::dds
