#include "runtime/viewer/feed.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

#include "runtime/dds/topic_types.h"

namespace vmsim::viewer {

namespace {

constexpr int kMaxTake = 64;
// One stream per topic for ViewerModel's restart detection.
enum Stream {
  kStreamOdom = DdsFeed::kOdometryStream,
  kStreamJoints,
  kStreamHydraulics,
  kStreamStatus,
  kStreamSignals,
  kStreamReferences
};

double stamp_s(const builtin_interfaces_msg_dds__Time_& t) { return t.sec + 1e-9 * t.nanosec; }

/// Takes the waiting samples of a reader (loaned, oldest first) and hands each valid one to f.
template <typename T, typename F>
int take(dds_entity_t reader, F&& f) {
  int valid = 0;
  for (int round = 0; round < 8; ++round) {  // at most 8 x kMaxTake per frame: the frame stays short
    void* buf[kMaxTake] = {};
    dds_sample_info_t info[kMaxTake];
    const dds_return_t n = dds_take(reader, buf, info, kMaxTake, kMaxTake);
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!info[i].valid_data) continue;
      f(*static_cast<const T*>(buf[i]));
      ++valid;
    }
    dds_return_loan(reader, buf, n);
    if (n < kMaxTake) break;
  }
  return valid;
}

using dds::Message;
using dds::Topic;

/// A reader of a topic of the table with its QoS, but keeping the last 200 samples: at 100 Hz that
/// covers frames of up to 2 s (a slow software renderer) without losing plot points.
dds_entity_t make_deep_reader(dds::Participant& pp, Topic id) {
  const dds::TopicInfo& info = dds::topic(id);
  const std::string name(info.name);
  const dds_entity_t t = pp.topic(dds::descriptor(info.type), name);
  dds_qos_t* q = dds::make_qos(info.qos);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 200);
  const dds_entity_t r = dds_create_reader(pp.handle(), t, q, nullptr);
  dds_delete_qos(q);
  return dds::check(r, "DDS reader on '" + name + "'");
}

}  // namespace

struct DdsFeed::Impl {
  std::shared_ptr<dds::Participant> pp;
  dds_entity_t joints = 0, odom = 0, hydraulics = 0, status = 0, signals = 0, references = 0, description = 0;
  /// Names of the Signals_ values by layout id (from the description).
  std::map<std::uint32_t, std::vector<std::string>> layouts;
  std::uint64_t rejected = 0;

  void set_signals(ViewerModel& m, const Message<Topic::kSignals>& s, int stream) {
    auto it = layouts.find(s.layout_id);
    if (it == layouts.end() || it->second.size() != s.values._length) {
      ++rejected;  // before the description arrived, or from another run's layout
      return;
    }
    m.begin_sample(stamp_s(s.header.stamp), wall_s, stream);
    for (std::uint32_t i = 0; i < s.values._length; ++i) m.set(it->second[i], s.values._buffer[i]);
  }
  double wall_s = 0.0;
};

DdsFeed::DdsFeed(const dds::DomainOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.pp = dds::Participant::get(options);
  d.joints = make_deep_reader(*d.pp, Topic::kJointStates);
  d.odom = make_deep_reader(*d.pp, Topic::kOdom);
  d.hydraulics = make_deep_reader(*d.pp, Topic::kHydraulics);
  d.status = make_deep_reader(*d.pp, Topic::kStatus);
  d.signals = make_deep_reader(*d.pp, Topic::kSignals);
  d.references = make_deep_reader(*d.pp, Topic::kReferences);
  d.description = dds::make_reader(*d.pp, dds::topic(Topic::kDescription));
}

DdsFeed::~DdsFeed() {
  for (dds_entity_t r : {impl_->joints, impl_->odom, impl_->hydraulics, impl_->status, impl_->signals,
                         impl_->references, impl_->description})
    if (r > 0) dds_delete(r);
}

std::uint64_t DdsFeed::rejected() const noexcept { return impl_->rejected; }

int DdsFeed::poll(ViewerModel& m, Geometry& g, double wall_s) {
  Impl& d = *impl_;
  d.wall_s = wall_s;
  int n = 0;
  // The description first: a restarted simulator sends a new one before its first signals.
  n += take<Message<Topic::kDescription>>(d.description, [&](const Message<Topic::kDescription>& s) {
    for (std::uint32_t i = 0; i < s.parameters._length; ++i)
      g.set_parameter(s.parameters._buffer[i].name, s.parameters._buffer[i].value);
    auto names = [](const dds_sequence_string& seq) {
      std::vector<std::string> out;
      for (std::uint32_t i = 0; i < seq._length; ++i) out.emplace_back(seq._buffer[i]);
      return out;
    };
    d.layouts[s.signals_layout_id] = names(s.signal_names);
    d.layouts[s.references_layout_id] = names(s.reference_names);
    m.status().scenario = s.scenario;
  });
  n += take<Message<Topic::kOdom>>(d.odom, [&](const Message<Topic::kOdom>& s) {
    m.begin_sample(stamp_s(s.header.stamp), wall_s, kStreamOdom);
    const auto& p = s.pose.pose.position;
    const auto& q = s.pose.pose.orientation;
    m.set("chassis.x_W_m", p.x);
    m.set("chassis.y_W_m", p.y);
    m.set("chassis.z_W_m", p.z);
    // ZYX Euler angles of the quaternion (the plant's roll, pitch, yaw).
    m.set("chassis.roll_rad", std::atan2(2.0 * (q.w * q.x + q.y * q.z), 1.0 - 2.0 * (q.x * q.x + q.y * q.y)));
    m.set("chassis.pitch_rad", std::asin(std::clamp(2.0 * (q.w * q.y - q.z * q.x), -1.0, 1.0)));
    m.set("chassis.yaw_rad", std::atan2(2.0 * (q.w * q.z + q.x * q.y), 1.0 - 2.0 * (q.y * q.y + q.z * q.z)));
    m.set("chassis.vx_B_mps", s.twist.twist.linear.x);
  });
  n += take<Message<Topic::kJointStates>>(d.joints, [&](const Message<Topic::kJointStates>& s) {
    m.begin_sample(stamp_s(s.header.stamp), wall_s, kStreamJoints);
    for (std::uint32_t i = 0; i < s.name._length; ++i) {
      const std::string base = std::string("joint.") + s.name._buffer[i];
      if (i < s.position._length) m.set(base + ".position_rad", s.position._buffer[i]);
      if (i < s.velocity._length) m.set(base + ".velocity_radps", s.velocity._buffer[i]);
      if (i < s.effort._length) m.set(base + ".effort_Nm", s.effort._buffer[i]);
    }
  });
  n += take<Message<Topic::kHydraulics>>(d.hydraulics, [&](const Message<Topic::kHydraulics>& s) {
    m.begin_sample(stamp_s(s.header.stamp), wall_s, kStreamHydraulics);
    m.set("hyd.p_supply_pa", s.p_supply_pa);
    m.set("hyd.pump_flow_m3ps", s.pump_flow_m3ps);
    m.set("hyd.relief_flow_m3ps", s.relief_flow_m3ps);
    for (std::uint32_t i = 0; i < s.actuators._length; ++i) {
      const auto& a = s.actuators._buffer[i];
      const std::string base = std::string("hyd.") + a.name;
      m.set(base + ".p_a_pa", a.p_a_pa);
      m.set(base + ".p_b_pa", a.p_b_pa);
      m.set(base + ".q_a_m3ps", a.q_a_m3ps);
      m.set(base + ".q_b_m3ps", a.q_b_m3ps);
      m.set(base + ".valve", a.valve);
    }
  });
  n += take<Message<Topic::kStatus>>(d.status, [&](const Message<Topic::kStatus>& s) {
    m.begin_sample(stamp_s(s.header.stamp), wall_s, kStreamStatus);
    RunStatus& st = m.status();
    st.received = true;
    st.sim_time_s = s.sim_time_s;
    st.real_time_factor = s.real_time_factor;
    st.overruns = s.overruns;
    st.samples_dropped = s.samples_dropped;
    st.faults = s.faults;
    st.last_fault = s.last_fault ? s.last_fault : "";
    m.set("status.real_time_factor", s.real_time_factor);
    m.set("status.overruns", static_cast<double>(s.overruns));
  });
  n += take<Message<Topic::kSignals>>(
      d.signals, [&](const Message<Topic::kSignals>& s) { d.set_signals(m, s, kStreamSignals); });
  n += take<Message<Topic::kReferences>>(
      d.references, [&](const Message<Topic::kReferences>& s) { d.set_signals(m, s, kStreamReferences); });
  return n;
}

}  // namespace vmsim::viewer
