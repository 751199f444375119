#include "runtime/dds/topic_samples.h"

#include <time.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <iterator>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "generated/all_models.h"
#include "generated/plant/plant_signals.h"
#include "hal/operator.h"
#include "runtime/core/work_count.h"
#include "runtime/dds/commands.h"
#include "runtime/dds/operator_msg.h"
#include "runtime/dds/samples.h"
#include "runtime/dds/topic_types.h"

namespace vmsim::dds {

namespace {

std::int64_t now_ns(clockid_t c) noexcept {
  timespec ts{};
  clock_gettime(c, &ts);  // vDSO: no system call, never blocks
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

char* str(const std::string& s) noexcept { return const_cast<char*>(s.c_str()); }
char* str(const char* s) noexcept { return const_cast<char*>(s); }

template <typename Seq, typename T>
void point(Seq& seq, std::vector<T>& storage) noexcept {
  seq._maximum = seq._length = static_cast<std::uint32_t>(storage.size());
  seq._buffer = storage.data();
  seq._release = false;
}

namespace out = gen::plant::signals::out;  // the vehicle's outputs carry the same names

constexpr std::string_view kOdomNames[] = {
    out::chassis_x_W_m,     out::chassis_y_W_m,      out::chassis_z_W_m,      out::chassis_roll_rad,
    out::chassis_pitch_rad, out::chassis_yaw_rad,    out::chassis_vx_B_mps,   out::chassis_vy_B_mps,
    out::chassis_vz_B_mps,  out::chassis_wx_B_radps, out::chassis_wy_B_radps, out::chassis_wz_B_radps};
const std::vector<std::string> kOdomSignals(std::begin(kOdomNames), std::end(kOdomNames));
constexpr int kActuatorValues = 7;  // p_A, p_B, Q_A, Q_B, valve, valve_cmd, power

void append(std::vector<std::string>& names, std::span<const std::string_view> more) {
  for (const auto n : more) names.emplace_back(n);
}

/// The `topics:` key of a topic.
const char* key(Topic t) noexcept { return topic(t).key.data(); }

}  // namespace

struct TopicSamples::Messages {
  Message<Topic::kJointStates> joints{};
  std::vector<char*> joint_names;
  std::vector<double> position, velocity, effort;
  Message<Topic::kOdom> odom{};
  Message<Topic::kTf> tf{};
  std::vector<geometry_msgs_msg_dds__TransformStamped_> transforms;
  Message<Topic::kClock> clock{};
  Message<Topic::kHydraulics> hydraulics{};
  std::vector<vmsim_msg_dds__ActuatorHydraulics_> actuators;
  Message<Topic::kOperatorInputs> op{};
  Message<Topic::kReferences> refs{};
  Message<Topic::kSignals> signals{};
  std::vector<double> ref_values, signal_values;
  Message<Topic::kStatus> status{};
};

TopicSamples::TopicSamples(SampleConfig config) : config_(std::move(config)) {
  for (const auto& t : config_.topics) {
    if (std::none_of(kTopics.begin(), kTopics.end(),
                     [&](const TopicInfo& k) { return periodic_out(k) && t == k.key; })) {
      throw std::invalid_argument("unknown DDS topic '" + t + "'");
    }
  }
}

TopicSamples::~TopicSamples() = default;

bool TopicSamples::enabled(Topic t) const noexcept { return on_[static_cast<std::size_t>(t)]; }

int TopicSamples::slot(const SignalBus& bus, const std::string& name, bool required, bool& ok) {
  const SignalId id = bus.find(name);
  if (id < 0 && required) ok = false;
  ids_.push_back(id);
  return kHead + static_cast<int>(ids_.size()) - 1;
}

void TopicSamples::connect(const SignalBus& bus) {
  ids_.clear();
  enabled_.clear();
  const bool all = config_.topics.empty();
  auto wanted = [&](const char* key) {
    return all || std::find(config_.topics.begin(), config_.topics.end(), key) != config_.topics.end();
  };
  // Adds the signals of one topic; a topic named explicitly must have them all, an automatic one is
  // skipped when any is missing.
  auto add_topic = [&](const char* key, const std::vector<std::string>& names,
                       const std::vector<bool>& optional, bool force = false) {
    if (!force && !wanted(key)) return -1;
    const size_t mark = ids_.size();
    bool ok = true;
    int first = -1;
    for (size_t i = 0; i < names.size(); ++i) {
      const int s = slot(bus, names[i], optional.empty() || !optional[i], ok);
      if (first < 0) first = s;
      if (!ok && !all) {
        throw std::invalid_argument("DDS topic '" + std::string(key) + "' needs bus signal '" + names[i] +
                                    "', which this scenario does not have");
      }
    }
    if (!ok) {
      ids_.resize(mark);
      return -1;
    }
    enabled_.emplace_back(key);
    return first < 0 ? kHead + static_cast<int>(mark) : first;
  };

  std::vector<std::string> names;
  append(names, out::joint_rad);
  append(names, out::joint_rate_radps);
  append(names, out::joint_torque_Nm);
  joints_ = add_topic(key(Topic::kJointStates), names, {});
  odom_ = add_topic(key(Topic::kOdom), kOdomSignals, {});
  if (wanted(key(Topic::kTf))) {
    // tf needs the chassis pose (from odom's signals) and, when there is an arm, the joints
    bool ok = true;
    for (const auto& n : kOdomSignals) ok = ok && bus.find(n) >= 0;
    if (!ok && !all)
      throw std::invalid_argument(
          "DDS topic 'tf' needs the chassis pose signals (chassis_*_W_m, chassis_*_rad)");
    if (ok) {
      tf_ = true;
      enabled_.emplace_back(key(Topic::kTf));
      if (odom_ < 0) {
        odom_ = add_topic("odom_for_tf", kOdomSignals, {}, true);
        enabled_.pop_back();
      }
      arm_tf_ = joints_ >= 0 || bus.find(out::joint_slew_rad) >= 0;
      if (arm_tf_ && joints_ < 0) {
        std::vector<std::string> q;
        append(q, out::joint_rad);
        joints_ = add_topic("joints_for_tf", q, {}, true);
        enabled_.pop_back();
      }
    }
  }
  if (wanted(key(Topic::kClock))) enabled_.emplace_back(key(Topic::kClock));
  names.clear();
  append(names, std::initializer_list<std::string_view>{out::p_supply_Pa, out::pump_flow_m3ps,
                                                        out::relief_flow_m3ps, out::pump_motor_speed_radps});
  std::vector<bool> optional(4, false);
  namespace in = gen::plant::signals::in;
  for (size_t j = 0; j < kJoints.size(); ++j) {
    for (const auto n : {out::p_A_Pa[j], out::p_B_Pa[j], out::Q_A_m3ps[j], out::Q_B_m3ps[j], out::valve[j],
                         in::valve_cmd[j], out::hydraulic_power_W[j]}) {
      names.emplace_back(n);
      optional.push_back(n == in::valve_cmd[j]);  // a plant input: on the bus only with a controller
    }
  }
  hydraulics_ = add_topic(key(Topic::kHydraulics), names, optional);
  names.clear();
  for (const auto& c : hal::kOperatorChannels) names.push_back(std::string("operator.") + c.name);
  operator_ = add_topic(key(Topic::kOperatorInputs), names, {});
  auto globbed = [&](const std::vector<std::string>& globs, std::vector<std::string>& out,
                     std::vector<std::string>& units) {
    out.clear();
    units.clear();
    std::vector<char> taken(static_cast<size_t>(bus.size()), 0);  // per signal: already in `out`
    for (const auto& g : globs) {
      const std::vector<SignalId> m = bus.match(g);
      count_lookup_steps(m.size());
      for (SignalId id : m) {
        if (taken[static_cast<size_t>(id)] != 0) continue;
        taken[static_cast<size_t>(id)] = 1;
        out.push_back(bus.name(id));
        units.push_back(bus.unit(id));
      }
    }
    return out;
  };
  globbed(config_.references, reference_names_, reference_units_);
  if (!reference_names_.empty() || (!all && wanted(key(Topic::kReferences)))) {
    refs_ = add_topic(key(Topic::kReferences), reference_names_, {});
  }
  globbed(config_.signals, signal_names_, signal_units_);
  if (!config_.signals.empty() && signal_names_.empty()) {
    throw std::invalid_argument("DDS signals: no bus signal matches the patterns given");
  }
  if (!signal_names_.empty() || (!all && wanted(key(Topic::kSignals))))
    signals_ = add_topic(key(Topic::kSignals), signal_names_, {});
  if (wanted(key(Topic::kStatus))) enabled_.emplace_back(key(Topic::kStatus));

  std::optional<kinematics::ArmGeometry> arm;
  for (int i = 0; i < gen::kNumModels; ++i) {
    if (config_.model == gen::model_info(i).name)
      arm = kinematics::ArmGeometry::from_model(gen::model_info(i));
  }
  arm_tf_ = arm_tf_ && arm.has_value();
  if (arm) arm_ = *arm;
  on_.fill(false);
  for (const auto& k : enabled_) on_[static_cast<std::size_t>(find_topic(k)->id)] = true;
}

void TopicSamples::start_clocks() noexcept {
  realtime0_ns_ = now_ns(CLOCK_REALTIME);
  mono0_ns_ = now_ns(CLOCK_MONOTONIC);
  last_t_s_ = last_wall_s_ = 0.0;
  overruns_ = 0;
}

void TopicSamples::prepare() {
  msgs_ = std::make_unique<Messages>();
  Messages& m = *msgs_;
  // The samples' buffers, allocated once here: build() only fills them in.
  for (const char* j : kJoints) m.joint_names.push_back(str(j));
  m.position.assign(kJoints.size(), 0.0);
  m.velocity.assign(kJoints.size(), 0.0);
  m.effort.assign(kJoints.size(), 0.0);
  point(m.joints.name, m.joint_names);
  point(m.joints.position, m.position);
  point(m.joints.velocity, m.velocity);
  point(m.joints.effort, m.effort);
  m.joints.header.frame_id = str("base_link");
  m.odom.header.frame_id = str("odom");
  m.odom.child_frame_id = str("base_link");
  m.transforms.resize(arm_tf_ ? 1 + kinematics::kArmFrames : 1);
  m.transforms[0].header.frame_id = str("odom");
  m.transforms[0].child_frame_id = str("base_link");
  if (arm_tf_) {
    const auto frames = kinematics::arm_frames(arm_, {0, 0, 0, 0});
    for (int i = 0; i < kinematics::kArmFrames; ++i) {
      m.transforms[static_cast<size_t>(i) + 1].header.frame_id = str(frames[static_cast<size_t>(i)].parent);
      m.transforms[static_cast<size_t>(i) + 1].child_frame_id = str(frames[static_cast<size_t>(i)].child);
    }
  }
  point(m.tf.transforms, m.transforms);
  m.actuators.resize(kJoints.size());
  for (size_t j = 0; j < kJoints.size(); ++j) m.actuators[j].name = str(kJoints[j]);
  point(m.hydraulics.actuators, m.actuators);
  m.hydraulics.header.frame_id = str("");
  m.op.header.frame_id = str("");
  m.ref_values.assign(reference_names_.size(), 0.0);
  m.signal_values.assign(signal_names_.size(), 0.0);
  point(m.refs.values, m.ref_values);
  point(m.signals.values, m.signal_values);
  m.refs.header.frame_id = m.signals.header.frame_id = m.status.header.frame_id = str("");
  m.refs.layout_id = layout_id(reference_names_);
  m.signals.layout_id = layout_id(signal_names_);
  m.status.last_fault = str("");
}

void TopicSamples::capture(TaskIo& io, std::span<double> row) const noexcept {
  row[0] = io.t_s();
  row[1] = static_cast<double>(io.tick());
  row[2] = static_cast<double>(now_ns(CLOCK_REALTIME) - realtime0_ns_);
  row[3] = static_cast<double>(now_ns(CLOCK_MONOTONIC) - mono0_ns_);
  for (size_t i = 0; i < ids_.size(); ++i) {
    row[static_cast<size_t>(kHead) + i] = ids_[i] >= 0 ? io.read(ids_[i]) : std::nan("");
  }
}

void TopicSamples::describe(const Sink& sink) const {
  Message<Topic::kDescription> d{};
  d.header.stamp = to_time(0.0);
  d.header.frame_id = str("base_link");
  d.scenario = str(config_.scenario);
  d.model = str(config_.model);
  d.publish_rate_hz = config_.rate_hz;
  d.world_frame = str("odom");
  d.base_frame = str("base_link");
  std::vector<vmsim_msg_dds__JointInfo_> joints;
  if (arm_tf_) {
    const auto frames = kinematics::arm_frames(arm_, {0, 0, 0, 0});
    for (size_t j = 0; j < kJoints.size(); ++j) {
      vmsim_msg_dds__JointInfo_ ji{};
      ji.name = str(kJoints[j]);
      ji.type = str("revolute");
      ji.parent_frame = str(frames[j].parent);
      ji.child_frame = str(frames[j].child);
      ji.origin_m = {frames[j].origin_m.x, frames[j].origin_m.y, frames[j].origin_m.z};
      ji.axis = {frames[j].axis.x, frames[j].axis.y, frames[j].axis.z};
      ji.min_position_rad = arm_.limits_rad[j][0];
      ji.max_position_rad = arm_.limits_rad[j][1];
      joints.push_back(ji);
    }
  }
  point(d.joints, joints);
  std::vector<vmsim_msg_dds__Parameter_> params;
  for (int i = 0; i < gen::kNumModels; ++i) {
    const gen::ModelInfo& info = gen::model_info(i);
    if (config_.model != info.name) continue;
    for (int k = 0; k < info.num_params; ++k) {
      params.push_back({str(info.params[k].name), info.params[k].default_value, str(info.params[k].unit)});
    }
  }
  point(d.parameters, params);
  std::vector<char*> actuators, sig, ref;
  if (hydraulics_ >= 0) {
    for (const char* j : kJoints) actuators.push_back(str(j));
  }
  for (const auto& s : signal_names_) sig.push_back(str(s));
  for (const auto& s : reference_names_) ref.push_back(str(s));
  point(d.actuators, actuators);
  point(d.signal_names, sig);
  point(d.reference_names, ref);
  d.signals_layout_id = layout_id(signal_names_);
  d.references_layout_id = layout_id(reference_names_);
  sink(Topic::kDescription, &d);
}

void TopicSamples::build(std::span<const double> r, const SampleCounters& counters,
                         const Sink& sink) noexcept {
  Messages& m = *msgs_;
  const Time stamp = to_time(r[0]);
  auto v = [&](int offset, int i) { return r[static_cast<size_t>(offset + i)]; };
  if (joints_ >= 0) {
    for (int j = 0; j < 4; ++j) {
      m.position[static_cast<size_t>(j)] = v(joints_, j);
      if (enabled(Topic::kJointStates)) {
        m.velocity[static_cast<size_t>(j)] = v(joints_, 4 + j);
        m.effort[static_cast<size_t>(j)] = v(joints_, 8 + j);
      }
    }
    m.joints.header.stamp = stamp;
    if (enabled(Topic::kJointStates)) sink(Topic::kJointStates, &m.joints);
  }
  if (odom_ >= 0) {
    const Quat q = quat_from_rpy(v(odom_, 3), v(odom_, 4), v(odom_, 5));
    auto& o = m.odom;
    o.header.stamp = stamp;
    o.pose.pose.position = {v(odom_, 0), v(odom_, 1), v(odom_, 2)};
    o.pose.pose.orientation = {q.x, q.y, q.z, q.w};
    o.twist.twist.linear = {v(odom_, 6), v(odom_, 7), v(odom_, 8)};
    o.twist.twist.angular = {v(odom_, 9), v(odom_, 10), v(odom_, 11)};
    if (enabled(Topic::kOdom)) sink(Topic::kOdom, &o);
    if (tf_) {
      auto& t0 = m.transforms[0];
      t0.header.stamp = stamp;
      t0.transform.translation = {o.pose.pose.position.x, o.pose.pose.position.y, o.pose.pose.position.z};
      t0.transform.rotation = o.pose.pose.orientation;
      if (arm_tf_) {
        const auto frames =
            kinematics::arm_frames(arm_, {m.position[0], m.position[1], m.position[2], m.position[3]});
        for (size_t i = 0; i < frames.size(); ++i) {
          auto& t = m.transforms[i + 1];
          t.header.stamp = stamp;
          t.transform.translation = {frames[i].origin_m.x, frames[i].origin_m.y, frames[i].origin_m.z};
          const Quat rot = rotation(frames[i]);
          t.transform.rotation = {rot.x, rot.y, rot.z, rot.w};
        }
      }
      sink(Topic::kTf, &m.tf);
    }
  }
  if (enabled(Topic::kClock)) {
    m.clock.clock = stamp;
    sink(Topic::kClock, &m.clock);
  }
  if (hydraulics_ >= 0) {
    auto& h = m.hydraulics;
    h.header.stamp = stamp;
    h.p_supply_pa = v(hydraulics_, 0);
    h.pump_flow_m3ps = v(hydraulics_, 1);
    h.relief_flow_m3ps = v(hydraulics_, 2);
    h.pump_motor_speed_radps = v(hydraulics_, 3);
    for (int j = 0; j < 4; ++j) {
      auto& a = m.actuators[static_cast<size_t>(j)];
      const int o = hydraulics_ + 4 + j * kActuatorValues;
      a.p_a_pa = r[static_cast<size_t>(o)];
      a.p_b_pa = r[static_cast<size_t>(o + 1)];
      a.q_a_m3ps = r[static_cast<size_t>(o + 2)];
      a.q_b_m3ps = r[static_cast<size_t>(o + 3)];
      a.valve = r[static_cast<size_t>(o + 4)];
      a.valve_cmd = r[static_cast<size_t>(o + 5)];
      a.power_w = r[static_cast<size_t>(o + 6)];
    }
    sink(Topic::kHydraulics, &h);
  }
  if (operator_ >= 0) {
    hal::OperatorInputs in;
    for (int i = 0; i < static_cast<int>(hal::kOperatorChannels.size()); ++i)
      hal::set_operator_channel(in, i, v(operator_, i));
    auto& o = m.op;
    o.header.stamp = stamp;
    o.sequence_number = static_cast<std::uint32_t>(r[1]);
    to_msg(in, o);
    sink(Topic::kOperatorInputs, &o);
  }
  if (refs_ >= 0) {
    for (size_t i = 0; i < m.ref_values.size(); ++i) m.ref_values[i] = v(refs_, static_cast<int>(i));
    m.refs.header.stamp = stamp;
    sink(Topic::kReferences, &m.refs);
  }
  if (signals_ >= 0) {
    for (size_t i = 0; i < m.signal_values.size(); ++i) m.signal_values[i] = v(signals_, static_cast<int>(i));
    m.signals.header.stamp = stamp;
    sink(Topic::kSignals, &m.signals);
  }
  const double wall_s = 1e-9 * r[3];
  const double dt = r[0] - last_t_s_, dwall = wall_s - last_wall_s_;
  // Behind real time by more than a period (meaningful in real-time runs at speed 1).
  if (last_wall_s_ > 0.0 && dwall > 2.0 * dt) ++overruns_;
  if (enabled(Topic::kStatus)) {
    auto& s = m.status;
    const CommandTotals& c = command_totals();
    s.header.stamp = stamp;
    s.sim_time_s = r[0];
    s.wall_time_s = wall_s;
    s.real_time_factor = dwall > 0.0 ? dt / dwall : 0.0;
    s.ticks = static_cast<std::uint64_t>(r[1]);
    s.overruns = overruns_;
    s.samples_dropped = counters.samples_dropped;
    s.commands_received = c.received.load(std::memory_order_relaxed);
    s.commands_rejected = c.rejected.load(std::memory_order_relaxed);
    s.commands_stale = c.stale.load(std::memory_order_relaxed);
    const int stale_now = c.stale_now.load(std::memory_order_relaxed);
    s.faults = static_cast<std::uint32_t>(std::max(stale_now, 0));
    s.last_fault = str(stale_now > 0 ? "command stale: fallback active" : "");
    sink(Topic::kStatus, &s);
  }
  last_t_s_ = r[0];
  last_wall_s_ = wall_s;
}

}  // namespace vmsim::dds
