// In-process tests of the DDS bridge: geometry of the published frames against the plant, stamps,
// command checks and staleness on virtual time, and the real-time path (no allocation, no blocking,
// the loop's statistics unchanged with DDS on), the late joiner's description and ROS 2 names.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <thread>

#include "generated/all_models.h"
#include "runtime/dds/cli/dds_commands.h"
#include "runtime/dds/commands.h"
#include "runtime/dds/publish_task.h"
#include "runtime/dds/samples.h"
#include "runtime/model/model_instance.h"
#include "runtime/scenario/registry.h"
#include "runtime/scenario/simulation.h"
#include "runtime/sched/loop.h"
#include "tests/support/alloc_counter.h"
#include "vmsim_types.h"

#include <dds/ddsi/ddsi_serdata.h>

namespace vmsim::dds {
namespace {

namespace fs = std::filesystem;

// ---- geometry: what rt/tf says must be where the plant has its bodies

std::array<double, 3> transform_point(const Frame& f, const std::array<double, 3>& p) {
  auto r = rotate(f.rotation, p);
  return {r[0] + f.translation_m[0], r[1] + f.translation_m[1], r[2] + f.translation_m[2]};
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

TEST(Geometry, ArmFramesEndAtThePlantsToolTip) {
  ModelInstance plant(gen::plant::info());
  ArmGeometry g;
  ASSERT_TRUE(g.from_model(plant.info()));
  for (const std::array<double, 4> q :
       {std::array<double, 4>{0.3, 0.4, -1.0, 0.2}, {-1.2, 0.9, -0.3, -0.8}}) {
    plant.reset();
    for (size_t j = 0; j < kJoints.size(); ++j)
      plant.set_state(std::string("joint_") + kJoints[j] + "_rad", q[j]);
    plant.set_state("roll_rad", 0.05);
    plant.set_state("pitch_rad", -0.03);
    plant.set_state("yaw_rad", 0.7);
    plant.compute_outputs();
    const auto frames = arm_frames(g, q);
    std::array<double, 3> p{0, 0, 0};
    for (int i = kArmFrames - 1; i >= 0; --i) p = transform_point(frames[static_cast<size_t>(i)], p);
    EXPECT_NEAR(p[0], plant.output("tool_tip_x_C_m"), 1e-9);
    EXPECT_NEAR(p[1], plant.output("tool_tip_y_C_m"), 1e-9);
    EXPECT_NEAR(p[2], plant.output("tool_tip_z_C_m"), 1e-9);
    // and odom -> base_link from the chassis pose, as rt/tf and rt/odom publish it
    const Frame base{
        "odom",
        "base_link",
        {plant.output("chassis_x_W_m"), plant.output("chassis_y_W_m"), plant.output("chassis_z_W_m")},
        quat_from_rpy(plant.output("chassis_roll_rad"), plant.output("chassis_pitch_rad"),
                      plant.output("chassis_yaw_rad"))};
    const auto w = transform_point(base, p);
    EXPECT_NEAR(w[0], plant.output("tool_tip_x_W_m"), 1e-9);
    EXPECT_NEAR(w[1], plant.output("tool_tip_y_W_m"), 1e-9);
    EXPECT_NEAR(w[2], plant.output("tool_tip_z_W_m"), 1e-9);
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
  const std::string extra = "automation: {mode: external, domain: 74, loopback: true}\n";
  const std::string with = plant_scenario(dir, 74, true, extra);
  const std::string without = plant_scenario(dir, 74, false, extra);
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
  pc.domain.domain_id = 75;
  pc.domain.loopback = true;
  pc.topics = {"joint_states", "status"};
  pc.ring_rows = 8;
  auto t = std::make_unique<PublishTask>(pc);
  PublishTask* pub = t.get();
  TaskSpec spec;
  spec.phase = TaskPhase::kObserve;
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

TEST(Discovery, DescriptionReachesALateJoinerAndNamesFollowRos2) {
  const auto dir = temp_dir("late");
  ScenarioOverrides ov;
  ov.out_dir = (dir / "out").string();
  auto sim = Simulation::load(plant_scenario(dir, 76, true), registry(), ov);
  Scheduler& s = sim->scheduler();
  for (int i = 0; i < s.size(); ++i) s.task(i).start();
  // the late joiner: a reader created after the description was written (transient-local)
  DomainOptions d;
  d.domain_id = 76;
  d.loopback = true;
  auto pp = Participant::get(d);
  const dds_entity_t rd = make_reader(*pp, &vmsim_msg_dds__MachineDescription__desc, "rt/vmsim/description",
                                      TopicQos::kDescription);
  void* samples[1] = {nullptr};
  dds_sample_info_t info[1];
  int got = 0;
  for (int i = 0; i < 500 && got == 0; ++i) {
    if (dds_take(rd, samples, info, 1, 1) > 0) {
      if (info[0].valid_data) {
        const auto& m = *static_cast<const vmsim_msg_dds__MachineDescription_*>(samples[0]);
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
  for (int i = 0; i < 300 && types.size() < 5; ++i) {
    while (dds_take(pubs, samples, info, 1, 1) > 0) {
      if (info[0].valid_data) {
        const auto& e = *static_cast<const dds_builtintopic_endpoint_t*>(samples[0]);
        types[e.topic_name] = e.type_name;
        dds_durability_kind_t k;
        if (dds_qget_durability(e.qos, &k)) durability[e.topic_name] = k;
      }
      dds_return_loan(pubs, samples, 1);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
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
  d.domain_id = 77;
  d.loopback = true;
  auto pp = Participant::get(d);
  const dds_entity_t rd =
      make_reader(*pp, &sensor_msgs_msg_dds__JointState__desc, "rt/joint_states", TopicQos::kState);
  const dds_entity_t wr =
      make_writer(*pp, &sensor_msgs_msg_dds__JointState__desc, "rt/joint_states", TopicQos::kState);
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
  EXPECT_NE(load("tasks:\n  - {kind: dds, rate_hz: 700}\n").find("tasks[0].rate_hz"), std::string::npos);
  EXPECT_NE(load("tasks:\n  - {kind: dds, rate_hz: 300}\n").find("divide"), std::string::npos);
  EXPECT_NE(load("tasks:\n  - {kind: dds, topics: [joint_state]}\n").find("unknown DDS topic 'joint_state'"),
            std::string::npos);
  EXPECT_NE(load("tasks:\n  - {kind: dds, domian: 3}\n").find("domian"), std::string::npos);
  EXPECT_NE(load("tasks:\n  - {kind: dds, domain: 300}\n").find("bad.yaml"), std::string::npos);
  EXPECT_EQ(load("tasks:\n  - {kind: dds, rate_hz: 500, topics: [joint_states, tf]}\n"), "loaded");
}

}  // namespace
}  // namespace vmsim::dds
