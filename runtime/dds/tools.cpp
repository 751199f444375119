#include "runtime/dds/tools.h"

#include <time.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <csignal>
#include <memory>
#include <thread>
#include <utility>

#include <cstring>
#include <map>

#include "runtime/dds/cdr.h"
#include "runtime/dds/ros2msg_schemas.h"
#include "runtime/dds/samples.h"
#include "runtime/dds/topic_types.h"
#include "runtime/log/mcap_reader.h"

namespace vmsim::dds {

namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void on_sigint(int) { g_interrupted.store(true); }

std::int64_t realtime_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

// ---- JSON printing of the samples

struct Json {
  std::FILE* f;
  bool first = true;
  void key(const char* k) {
    std::fprintf(f, "%s\"%s\":", first ? "" : ",", k);
    first = false;
  }
  void num(const char* k, double v) {
    key(k);
    if (std::isfinite(v)) {
      std::fprintf(f, "%.17g", v);
    } else {
      std::fputs("null", f);
    }
  }
  void integer(const char* k, unsigned long long v) {
    key(k);
    std::fprintf(f, "%llu", v);
  }
  void text(const char* k, const char* v) {
    key(k);
    std::fputc('"', f);
    for (const char* c = v ? v : ""; *c; ++c) {
      if (*c == '"' || *c == '\\') std::fputc('\\', f);
      std::fputc(*c, f);
    }
    std::fputc('"', f);
  }
  void numbers(const char* k, const double* v, size_t n) {
    key(k);
    std::fputc('[', f);
    for (size_t i = 0; i < n; ++i) {
      if (std::isfinite(v[i])) {
        std::fprintf(f, "%s%.17g", i ? "," : "", v[i]);
      } else {
        std::fprintf(f, "%snull", i ? "," : "");
      }
    }
    std::fputc(']', f);
  }
  void texts(const char* k, char* const* v, size_t n) {
    key(k);
    std::fputc('[', f);
    for (size_t i = 0; i < n; ++i) std::fprintf(f, "%s\"%s\"", i ? "," : "", v[i]);
    std::fputc(']', f);
  }
  void open(const char* k) {
    key(k);
    std::fputc('{', f);
    first = true;
  }
  void close() {
    std::fputc('}', f);
    first = false;
  }
  void header(const std_msgs_msg_dds__Header_& h) {
    num("stamp", to_seconds(h.stamp));
    text("frame_id", h.frame_id);
  }
  void vec3(const char* k, double x, double y, double z) {
    const double v[3] = {x, y, z};
    numbers(k, v, 3);
  }
  /// An array of n objects; each(i) prints the fields of object i.
  template <typename F>
  void objects(const char* k, std::uint32_t n, F each) {
    key(k);
    std::fputc('[', f);
    for (std::uint32_t i = 0; i < n; ++i) {
      std::fputs(i ? ",{" : "{", f);
      first = true;
      each(i);
      std::fputc('}', f);
    }
    std::fputc(']', f);
    first = false;
  }
  void quat(const char* k, const geometry_msgs_msg_dds__Quaternion_& q) {
    const double v[4] = {q.x, q.y, q.z, q.w};
    numbers(k, v, 4);
  }
};

using Printer = void (*)(Json& j, const void* sample);
/// Simulated time of a sample for gap counting (NaN: none).
using Stamper = double (*)(const void* sample);

template <typename T>
const T& as(const void* p) {
  return *static_cast<const T*>(p);
}

void print(Json& j, const sensor_msgs_msg_dds__JointState_& m) {
  j.header(m.header);
  j.texts("name", m.name._buffer, m.name._length);
  j.numbers("position", m.position._buffer, m.position._length);
  j.numbers("velocity", m.velocity._buffer, m.velocity._length);
  j.numbers("effort", m.effort._buffer, m.effort._length);
}
void print(Json& j, const nav_msgs_msg_dds__Odometry_& m) {
  j.header(m.header);
  j.text("child_frame_id", m.child_frame_id);
  const auto& ps = m.pose.pose;
  j.vec3("position", ps.position.x, ps.position.y, ps.position.z);
  j.quat("orientation", ps.orientation);
  const auto& t = m.twist.twist;
  j.vec3("linear", t.linear.x, t.linear.y, t.linear.z);
  j.vec3("angular", t.angular.x, t.angular.y, t.angular.z);
}
void print(Json& j, const tf2_msgs_msg_dds__TFMessage_& m) {
  j.objects("transforms", m.transforms._length, [&](std::uint32_t i) {
    const auto& t = m.transforms._buffer[i];
    j.header(t.header);
    j.text("child_frame_id", t.child_frame_id);
    const auto& tr = t.transform.translation;
    j.vec3("translation", tr.x, tr.y, tr.z);
    j.quat("rotation", t.transform.rotation);
  });
}
void print(Json& j, const rosgraph_msgs_msg_dds__Clock_& m) { j.num("clock", to_seconds(m.clock)); }
void print(Json& j, const vmsim_msg_dds__Hydraulics_& m) {
  j.header(m.header);
  j.num("p_supply_pa", m.p_supply_pa);
  j.num("pump_flow_m3ps", m.pump_flow_m3ps);
  j.num("relief_flow_m3ps", m.relief_flow_m3ps);
  j.num("pump_motor_speed_radps", m.pump_motor_speed_radps);
  j.objects("actuators", m.actuators._length, [&](std::uint32_t i) {
    const auto& a = m.actuators._buffer[i];
    j.text("name", a.name);
    j.num("p_a_pa", a.p_a_pa);
    j.num("p_b_pa", a.p_b_pa);
    j.num("q_a_m3ps", a.q_a_m3ps);
    j.num("q_b_m3ps", a.q_b_m3ps);
    j.num("valve", a.valve);
    j.num("valve_cmd", a.valve_cmd);
    j.num("power_w", a.power_w);
  });
}
void print(Json& j, const vmsim_msg_dds__OperatorInputs_& m) {
  j.header(m.header);
  j.integer("sequence_number", m.sequence_number);
  j.num("steering_wheel_angle_rad", m.steering_wheel_angle_rad);
  j.num("throttle", m.throttle);
  j.num("brake", m.brake);
  j.num("clutch", m.clutch);
  j.numbers("axes", m.axes, 8);
  j.integer("buttons", m.buttons);
  j.integer("valid", m.valid ? 1 : 0);
}
void print(Json& j, const vmsim_msg_dds__AutomationCommand_& m) {
  j.header(m.header);
  j.integer("sequence_number", m.sequence_number);
  j.num("steering_wheel_angle_rad", m.steering_wheel_angle_rad);
  j.num("speed_mps", m.speed_mps);
}
void print(Json& j, const vmsim_msg_dds__Signals_& m) {
  j.header(m.header);
  j.integer("layout_id", m.layout_id);
  j.numbers("values", m.values._buffer, m.values._length);
}
void print(Json& j, const vmsim_msg_dds__RunStatus_& m) {
  j.header(m.header);
  j.num("sim_time_s", m.sim_time_s);
  j.num("wall_time_s", m.wall_time_s);
  j.num("real_time_factor", m.real_time_factor);
  j.integer("ticks", m.ticks);
  j.integer("overruns", m.overruns);
  j.integer("samples_dropped", m.samples_dropped);
  j.integer("commands_received", m.commands_received);
  j.integer("commands_rejected", m.commands_rejected);
  j.integer("commands_stale", m.commands_stale);
  j.integer("faults", m.faults);
  j.text("last_fault", m.last_fault);
}
void print(Json& j, const vmsim_msg_dds__MachineDescription_& m) {
  j.header(m.header);
  j.text("scenario", m.scenario);
  j.text("model", m.model);
  j.num("publish_rate_hz", m.publish_rate_hz);
  j.text("world_frame", m.world_frame);
  j.text("base_frame", m.base_frame);
  j.objects("joints", m.joints._length, [&](std::uint32_t i) {
    const auto& a = m.joints._buffer[i];
    j.text("name", a.name);
    j.text("type", a.type);
    j.text("parent_frame", a.parent_frame);
    j.text("child_frame", a.child_frame);
    j.vec3("origin_m", a.origin_m.x, a.origin_m.y, a.origin_m.z);
    j.vec3("axis", a.axis.x, a.axis.y, a.axis.z);
    j.num("min_position_rad", a.min_position_rad);
    j.num("max_position_rad", a.max_position_rad);
  });
  j.key("parameters");
  std::fputc('{', j.f);
  j.first = true;
  for (uint32_t i = 0; i < m.parameters._length; ++i)
    j.num(m.parameters._buffer[i].name, m.parameters._buffer[i].value);
  std::fputc('}', j.f);
  j.first = false;
  j.texts("actuators", m.actuators._buffer, m.actuators._length);
  j.integer("signals_layout_id", m.signals_layout_id);
  j.texts("signal_names", m.signal_names._buffer, m.signal_names._length);
  j.integer("references_layout_id", m.references_layout_id);
  j.texts("reference_names", m.reference_names._buffer, m.reference_names._length);
}

/// A sample's simulated time for gap counting (NaN: none): its header's stamp, but not the
/// description's (written once, at its start); the clock and tf carry theirs elsewhere.
template <typename T>
double stamp(const T& m) {
  return to_seconds(m.header.stamp);
}
double stamp(const vmsim_msg_dds__MachineDescription_&) { return std::nan(""); }
double stamp(const rosgraph_msgs_msg_dds__Clock_& m) { return to_seconds(m.clock); }
double stamp(const tf2_msgs_msg_dds__TFMessage_& m) {
  return m.transforms._length > 0 ? to_seconds(m.transforms._buffer[0].header.stamp) : std::nan("");
}

/// How echo prints a sample of a type and finds its simulated time: print() and stamp() of the
/// tag's IDL type.
struct TypeView {
  Printer print;
  Stamper stamp;
};
template <std::size_t... I>
constexpr std::array<TypeView, sizeof...(I)> type_views(std::index_sequence<I...>) {
  return {TypeView{
      [](Json& j, const void* p) { print(j, as<typename std::tuple_element_t<I, IdlTypes>::type>(p)); },
      [](const void* p) { return stamp(as<typename std::tuple_element_t<I, IdlTypes>::type>(p)); }}...};
}
constexpr auto kTypeViews = type_views(std::make_index_sequence<kNumTopicTypes>{});

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(
      std::min<double>(static_cast<double>(v.size()) - 1, q * static_cast<double>(v.size())))];
}

/// "sensor_msgs/msg/JointState" for "sensor_msgs::msg::dds_::JointState_": the name ROS 2 users know.
std::string ros_type_name(TopicType type) {
  std::string t = type_name(type);
  const std::string dds = "::msg::dds_::";
  if (auto i = t.find(dds); i != std::string::npos) t.replace(i, dds.size(), "/msg/");
  if (!t.empty() && t.back() == '_') t.pop_back();
  return t;
}

/// How the participant of these options reaches others, in words.
std::string transport_text(const DomainOptions& d) {
  std::string t;
  if (d.loopback) {
    t = "unicast on 127.0.0.1 only (--loopback)";
  } else if (!d.interfaces.empty()) {
    for (const auto& i : d.interfaces) t += (t.empty() ? "interfaces " : ", ") + i;
  } else if (!d.config_file.empty()) {
    return "as the configuration " + d.config_file + " says";
  } else {
    t = "Cyclone's default network interface, multicast discovery";
  }
  if (!d.config_file.empty()) t += " (and the configuration " + d.config_file + ")";
  return t;
}

}  // namespace

int echo(const EchoOptions& o, std::FILE* out) {
  const TopicInfo* topic = find_topic(o.topic);
  if (topic == nullptr) {
    std::string known;
    for (const auto& t : kTopics) known += (known.empty() ? "" : ", ") + std::string(t.key);
    std::fprintf(stderr, "vmsim echo: unknown topic '%s' (topics: %s)\n", o.topic.c_str(), known.c_str());
    return 2;
  }
  g_interrupted.store(false);
  auto old = std::signal(SIGINT, on_sigint);
  long n = 0, gaps = 0, missing = 0;
  std::vector<double> latency_us;
  double last_stamp = std::nan(""), period = std::nan("");
  double first_stamp = std::nan("");
  try {
    auto pp = Participant::get(o.domain);
    // Best effort for the periodic topics would match every writer; reliable gets us every sample
    // from vmsim's reliable writers and still matches them (RxO).
    const dds_entity_t rd = make_reader(*pp, *topic);
    const TypeView& type = kTypeViews[static_cast<size_t>(topic->type)];
    const dds_entity_t ws = dds_create_waitset(pp->handle());
    dds_waitset_attach(ws, dds_create_readcondition(rd, DDS_ANY_STATE), 0);
    if (!o.domain_origin.empty()) {
      std::fprintf(
          stderr,
          "vmsim echo: waiting for %s (%s) on DDS domain %u (%s), %s. Another domain: --domain N or "
          "ROS_DOMAIN_ID; a run with `loopback: true` needs --loopback; --timeout S gives up, Ctrl-C "
          "stops.\n",
          topic->name.data(), ros_type_name(topic->type).c_str(), o.domain.domain_id, o.domain_origin.c_str(),
          transport_text(o.domain).c_str());
    }
    const auto start = std::chrono::steady_clock::now();
    auto last_rx = start;
    bool reminded = o.domain_origin.empty();
    while (!g_interrupted.load() && (o.count == 0 || n < o.count)) {
      dds_waitset_wait(ws, nullptr, 0, DDS_MSECS(100));
      void* samples[1] = {nullptr};
      dds_sample_info_t info[1];
      while ((o.count == 0 || n < o.count) && dds_take(rd, samples, info, 1, 1) > 0) {
        if (info[0].valid_data) {
          const std::int64_t now = realtime_ns();
          latency_us.push_back(1e-3 * static_cast<double>(now - info[0].source_timestamp));
          ++n;
          last_rx = std::chrono::steady_clock::now();
          const double s = type.stamp(samples[0]);
          if (std::isfinite(s)) {
            if (std::isfinite(last_stamp) && s > last_stamp) {
              const double d = s - last_stamp;
              if (!std::isfinite(period) || d < period) period = d;
            }
            if (!std::isfinite(first_stamp)) first_stamp = s;
            last_stamp = s;
          }
          if (!o.quiet) {
            Json j{out};
            std::fputc('{', out);
            j.text("topic", topic->name.data());
            j.num("latency_us", latency_us.back());
            type.print(j, samples[0]);
            std::fputs("}\n", out);
            std::fflush(out);
          }
        }
        dds_return_loan(rd, samples, 1);
      }
      const double idle = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_rx).count();
      if (n == 0 && o.timeout_s > 0 && idle > o.timeout_s) break;
      if (n == 0 && !reminded && idle > 5.0) {
        reminded = true;
        std::fprintf(
            stderr,
            "vmsim echo: nothing on %s after 5 s: is a simulator publishing it (a `dds` task with this "
            "topic) on domain %u, with the same `loopback` setting? `vmsim dds-topics` lists the "
            "topics.\n",
            topic->name.data(), o.domain.domain_id);
      }
      if (n > 0 && o.idle_exit_s > 0 && idle > o.idle_exit_s) break;
    }
  } catch (const std::exception& e) {
    std::signal(SIGINT, old);
    std::fprintf(stderr, "vmsim echo: %s\n", e.what());
    return 2;
  }
  std::signal(SIGINT, old);
  if (o.summary) {
    // Samples expected from the stamps at the smallest stamp step seen (the publish period).
    long expected = n;
    if (std::isfinite(period) && period > 0 && std::isfinite(first_stamp)) {
      expected = std::lround((last_stamp - first_stamp) / period) + 1;
      missing = std::max(0L, expected - n);
      gaps = missing;
    }
    std::fprintf(stderr,
                 "{\"topic\":\"%s\",\"samples\":%ld,\"expected\":%ld,\"missing\":%ld,\"period_s\":%.9g,"
                 "\"latency_p50_us\":%.1f,\"latency_p99_us\":%.1f,\"latency_max_us\":%.1f}\n",
                 topic->name.data(), n, expected, gaps, std::isfinite(period) ? period : 0.0,
                 percentile(latency_us, 0.5), percentile(latency_us, 0.99), percentile(latency_us, 1.0));
  }
  if (n == 0) std::fprintf(stderr, "vmsim echo: no sample on %s\n", topic->name.data());
  return n > 0 ? 0 : 1;
}

int send(const SendOptions& o) {
  try {
    auto pp = Participant::get(o.domain);
    const bool automation = o.kind == "automation";
    const dds_entity_t wr = make_writer(*pp, topic(automation ? Topic::kAutomationCmd : Topic::kOperatorCmd));
    if (o.wait_for_reader) {
      dds_publication_matched_status_t st{};
      for (int i = 0; i < 1000 && st.current_count == 0; ++i) {
        dds_get_publication_matched_status(wr, &st);
        if (st.current_count == 0) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      if (st.current_count == 0) {
        std::fprintf(stderr, "vmsim send: no reader on the command topic within 10 s\n");
        return 2;
      }
      // discovery is not symmetric: give the reader's side time to match this writer too
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    const auto period = std::chrono::duration<double>(1.0 / o.rate_hz);
    auto next = std::chrono::steady_clock::now();
    const long total = std::lround(o.duration_s * o.rate_hz);
    for (long i = 0; i < total + o.invalid; ++i) {
      const bool bad = i < o.invalid;
      const double nan = std::nan("");
      const Time stamp = to_time(1e-9 * static_cast<double>(realtime_ns()));
      if (automation) {
        Message<Topic::kAutomationCmd> m{};
        m.header.stamp = stamp;
        m.header.frame_id = const_cast<char*>("");
        m.sequence_number = static_cast<std::uint32_t>(i);
        m.steering_wheel_angle_rad = bad ? nan : o.steering_wheel_angle_rad;
        m.speed_mps = o.speed_mps;
        check(dds_write(wr, &m), "DDS write");
      } else {
        Message<Topic::kOperatorCmd> m{};
        m.header.stamp = stamp;
        m.header.frame_id = const_cast<char*>("");
        m.sequence_number = static_cast<std::uint32_t>(i);
        m.steering_wheel_angle_rad = bad ? nan : o.steering_wheel_angle_rad;
        m.throttle = o.throttle;
        m.brake = o.brake;
        for (size_t k = 0; k < 8 && k < o.axes.size(); ++k) m.axes[k] = o.axes[k];
        m.valid = true;
        check(dds_write(wr, &m), "DDS write");
      }
      next += std::chrono::duration_cast<std::chrono::steady_clock::duration>(period);
      std::this_thread::sleep_until(next);
    }
    // Let reliable delivery finish before the participant goes.
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vmsim send: %s\n", e.what());
    return 2;
  }
  return 0;
}

int bench(const BenchOptions& o, std::FILE* out) {
  try {
    auto pp = Participant::get(o.domain);
    const bool ping = o.role == "ping";
    // rt/joint_states' type and QoS on topics of the bench's own
    const TopicInfo& joints = topic(Topic::kJointStates);
    const dds_entity_t wr = make_writer(*pp, descriptor(joints.type),
                                        ping ? "rt/vmsim_bench/ping" : "rt/vmsim_bench/pong", joints.qos);
    const dds_entity_t rd = make_reader(*pp, descriptor(joints.type),
                                        ping ? "rt/vmsim_bench/pong" : "rt/vmsim_bench/ping", joints.qos);
    const dds_entity_t ws = dds_create_waitset(pp->handle());
    dds_waitset_attach(ws, dds_create_readcondition(rd, DDS_ANY_STATE), 0);
    // a JointState as vmsim publishes it: 4 joints
    char* names[4] = {const_cast<char*>(kJoints[0]), const_cast<char*>(kJoints[1]),
                      const_cast<char*>(kJoints[2]), const_cast<char*>(kJoints[3])};
    double pos[4] = {0.1, 0.2, 0.3, 0.4}, vel[4] = {0, 0, 0, 0}, eff[4] = {1, 2, 3, 4};
    Message<Topic::kJointStates> m{};
    m.header.frame_id = const_cast<char*>("base_link");
    m.name = {4, 4, names, false};
    m.position = {4, 4, pos, false};
    m.velocity = {4, 4, vel, false};
    m.effort = {4, 4, eff, false};
    // wait for the peer
    dds_publication_matched_status_t st{};
    const auto t0 = std::chrono::steady_clock::now();
    while (st.current_count == 0) {
      dds_get_publication_matched_status(wr, &st);
      if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > o.timeout_s) {
        std::fprintf(stderr, "vmsim bench: no %s peer within %.0f s\n", ping ? "pong" : "ping", o.timeout_s);
        return 2;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::vector<double> rtt_us;
    void* samples[1] = {nullptr};
    dds_sample_info_t info[1];
    if (!ping) {
      auto last = std::chrono::steady_clock::now();
      while (std::chrono::duration<double>(std::chrono::steady_clock::now() - last).count() < 3.0) {
        dds_waitset_wait(ws, nullptr, 0, DDS_MSECS(100));
        while (dds_take(rd, samples, info, 1, 1) > 0) {
          if (info[0].valid_data) {
            dds_write_ts(wr, samples[0], info[0].source_timestamp);
            last = std::chrono::steady_clock::now();
          }
          dds_return_loan(rd, samples, 1);
        }
      }
      return 0;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let discovery settle
    // ddsperf's statistic too: each second's percentiles, and their median over the seconds.
    const auto per_window = std::max<long>(1, std::lround(o.rate_hz));
    std::vector<double> window_us, p50_per_s, p99_per_s;
    auto close_window = [&] {
      if (window_us.empty()) return;
      p50_per_s.push_back(percentile(window_us, 0.5));
      p99_per_s.push_back(percentile(window_us, 0.99));
      window_us.clear();
    };
    auto next = std::chrono::steady_clock::now();
    const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(1.0 / o.rate_hz));
    for (long i = 0; i < o.samples; ++i) {
      m.header.stamp = to_time(static_cast<double>(i));
      const std::int64_t sent = realtime_ns();
      dds_write_ts(wr, &m, sent);
      bool got = false;
      while (!got) {
        if (dds_waitset_wait(ws, nullptr, 0, DDS_SECS(1)) <= 0) break;
        while (dds_take(rd, samples, info, 1, 1) > 0) {
          if (info[0].valid_data && info[0].source_timestamp == sent) {
            rtt_us.push_back(1e-3 * static_cast<double>(realtime_ns() - sent));
            window_us.push_back(rtt_us.back());
            got = true;
          }
          dds_return_loan(rd, samples, 1);
        }
      }
      if ((i + 1) % per_window == 0) close_window();
      next += period;
      std::this_thread::sleep_until(next);
    }
    // whole seconds only (a last partial one would be a few samples' percentiles), unless the run
    // was shorter than one
    if (p50_per_s.empty()) close_window();
    std::fprintf(
        out,
        "{\"samples\":%zu,\"lost\":%ld,\"rtt_p50_us\":%.1f,\"rtt_p99_us\":%.1f,\"rtt_max_us\":%.1f,"
        "\"one_way_p50_us\":%.1f,\"one_way_p99_us\":%.1f,\"rtt_p50_1s_us\":%.1f,\"rtt_p99_1s_us\":%.1f,"
        "\"seconds\":%zu",
        rtt_us.size(), o.samples - static_cast<long>(rtt_us.size()), percentile(rtt_us, 0.5),
        percentile(rtt_us, 0.99), percentile(rtt_us, 1.0), 0.5 * percentile(rtt_us, 0.5),
        0.5 * percentile(rtt_us, 0.99), percentile(p50_per_s, 0.5), percentile(p99_per_s, 0.5),
        p50_per_s.size());
    // each second's percentiles too, for pooling the seconds of several runs
    for (const auto& [key, v] :
         {std::pair{"rtt_p50_per_s_us", &p50_per_s}, std::pair{"rtt_p99_per_s_us", &p99_per_s}}) {
      std::fprintf(out, ",\"%s\":[", key);
      for (std::size_t k = 0; k < v->size(); ++k) std::fprintf(out, "%s%.1f", k ? "," : "", (*v)[k]);
      std::fprintf(out, "]");
    }
    std::fprintf(out, "}\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vmsim bench: %s\n", e.what());
    return 2;
  }
  return 0;
}

namespace {

/// A recorded channel as playback sees it: its topic of kTopics and writer, or why it is skipped.
struct PlayChannel {
  const TopicInfo* topic = nullptr;
  dds_entity_t writer = 0;
  std::string skipped;  // non-empty: why this channel is not played
  long played = 0, rejected = 0;
};

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000LL + ts.tv_nsec;
}

}  // namespace

int play(const PlayOptions& o, std::FILE* out) {
  std::unique_ptr<McapReader> reader;
  try {
    reader = std::make_unique<McapReader>(o.file);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vmsim play: %s\n", e.what());
    return 1;
  }
  g_interrupted.store(false);
  auto old = std::signal(SIGINT, on_sigint);
  std::map<std::uint16_t, PlayChannel> channels;
  long messages = 0, passes = 0;
  McapReader::End end;
  try {
    auto pp = Participant::get(o.domain);
    auto channel = [&](std::uint16_t id) -> PlayChannel& {
      auto [it, fresh] = channels.try_emplace(id);
      PlayChannel& c = it->second;
      if (!fresh) return c;
      const auto ch = reader->channels().find(id);
      if (ch == reader->channels().end()) {
        c.skipped = "a message before its channel record";
        return c;
      }
      c.topic = find_topic(ch->second.topic);
      const auto schema = reader->schemas().find(ch->second.schema_id);
      if (c.topic == nullptr || c.topic->direction != Direction::kOut) {
        c.skipped = "not a topic vmsim publishes";
      } else if (ch->second.message_encoding != "cdr") {
        c.skipped = "message encoding '" + ch->second.message_encoding + "', not cdr";
      } else if (schema == reader->schemas().end() || schema->second.name != ros_type_name(c.topic->type)) {
        c.skipped = "schema " +
                    (schema == reader->schemas().end() ? std::string("missing") : schema->second.name) +
                    ", not " + ros_type_name(c.topic->type);
      } else {
        c.writer = make_writer(*pp, *c.topic);
      }
      if (!c.skipped.empty())
        std::fprintf(stderr, "vmsim play: channel %s skipped: %s\n", ch->second.topic.c_str(),
                     c.skipped.c_str());
      return c;
    };
    std::fprintf(stderr, "vmsim play: %s on DDS domain %u (%s) at %g x recorded speed%s; Ctrl-C stops.\n",
                 o.file.c_str(), o.domain.domain_id, transport_text(o.domain).c_str(), o.speed,
                 o.loop ? ", looping" : "");
    // The channels at the head of the file (all of them in vmsim's recordings): writers first, so
    // that readers can match them before the first message.
    reader->read([](const McapReader::Message&) { return false; });
    for (const auto& [id, ch] : reader->channels()) channel(id);
    reader->rewind();
    if (o.wait_for_reader_s > 0) {
      const auto until =
          std::chrono::steady_clock::now() + std::chrono::duration<double>(o.wait_for_reader_s);
      bool matched = false;
      while (!matched && !g_interrupted.load() && std::chrono::steady_clock::now() < until) {
        for (const auto& [id, c] : channels) {
          dds_publication_matched_status_t st{};
          if (c.writer > 0 && dds_get_publication_matched_status(c.writer, &st) == 0 && st.current_count > 0)
            matched = true;
        }
        if (!matched) std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
      if (!matched) {
        std::signal(SIGINT, old);
        std::fprintf(stderr, "vmsim play: no reader of the recorded topics within %g s\n",
                     o.wait_for_reader_s);
        return 2;
      }
      // discovery is not symmetric: give the reader's side time to match the writers too
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    std::vector<char> body;
    do {
      if (passes > 0) reader->rewind();
      bool first = true;
      std::uint64_t t0_ns = 0;
      std::int64_t wall0_ns = 0;
      end = reader->read([&](const McapReader::Message& m) {
        if (g_interrupted.load()) return false;
        PlayChannel& c = channel(m.channel_id);
        if (c.writer <= 0) return true;
        if (first) {
          first = false;
          t0_ns = m.log_time_ns;
          wall0_ns = monotonic_ns();
        }
        // at the recorded pace: the message's log time (simulated time) divided by the speed
        const double ahead_ns = static_cast<double>(m.log_time_ns - std::min(m.log_time_ns, t0_ns)) / o.speed;
        const std::int64_t due = wall0_ns + static_cast<std::int64_t>(ahead_ns);
        timespec ts{static_cast<time_t>(due / 1000000000LL), static_cast<long>(due % 1000000000LL)};
        while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR &&
               !g_interrupted.load()) {
        }
        void* sample = decode_sample(c.topic->type, m.data, body);
        if (sample == nullptr) {
          ++c.rejected;
          return true;
        }
        if (dds_write(c.writer, sample) >= 0) ++c.played;
        dds_sample_free(sample, descriptor(c.topic->type), DDS_FREE_ALL);
        ++messages;
        return true;
      });
      ++passes;
    } while (o.loop && !g_interrupted.load() && end.why != "stopped" && messages > 0);
  } catch (const std::exception& e) {
    std::signal(SIGINT, old);
    std::fprintf(stderr, "vmsim play: %s\n", e.what());
    return 2;
  }
  std::signal(SIGINT, old);
  // the summary: what was played per topic, and how the file ended
  std::fprintf(out, "{\"file\": \"%s\", \"passes\": %ld, \"messages\": %ld, \"complete\": %s, \"topics\": {",
               o.file.c_str(), passes, messages, end.complete ? "true" : "false");
  bool comma = false;
  for (const auto& [id, c] : channels) {
    const auto ch = reader->channels().find(id);
    const std::string name = ch == reader->channels().end() ? std::to_string(id) : ch->second.topic;
    std::fprintf(out, "%s\"%s\": {\"played\": %ld, \"rejected\": %ld%s%s%s}", comma ? ", " : "", name.c_str(),
                 c.played, c.rejected, c.skipped.empty() ? "" : ", \"skipped\": \"", c.skipped.c_str(),
                 c.skipped.empty() ? "" : "\"");
    comma = true;
  }
  std::fprintf(out, "}}\n");
  if (!end.complete && end.why != "stopped")
    std::fprintf(stderr, "vmsim play: %s: %s (everything before it was played)\n", o.file.c_str(),
                 end.why.c_str());
  return messages > 0 ? 0 : 1;
}

}  // namespace vmsim::dds
