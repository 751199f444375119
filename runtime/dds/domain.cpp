#include "runtime/dds/domain.h"

#include <pthread.h>
#include <sched.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <stdexcept>

#include "runtime/core/config_node.h"
#include "runtime/dds/topic_types.h"

namespace vmsim::dds {

namespace {
// Cyclone maps domain ids to UDP ports; 0..232 is the range that fits (RTPS port formula).
constexpr long long kMaxDomainId = 232;

/// ROS_DOMAIN_ID's text, or nullptr when unset or empty (ROS 2 then uses 0 too).
const char* ros_domain_env() {
  const char* v = std::getenv("ROS_DOMAIN_ID");
  return (v != nullptr && *v != '\0') ? v : nullptr;
}
}  // namespace

std::uint32_t default_domain_id() {
  const char* v = ros_domain_env();
  if (v == nullptr) return 0;
  const std::string text(v);
  std::size_t used = 0;
  long long id = -1;
  try {
    id = std::stoll(text, &used, 10);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || id < 0 || id > kMaxDomainId) {
    throw std::runtime_error("environment variable ROS_DOMAIN_ID='" + text +
                             "' is not a DDS domain id (an integer in 0..232)");
  }
  return static_cast<std::uint32_t>(id);
}

std::string default_domain_origin() {
  const char* v = ros_domain_env();
  return v != nullptr ? "ROS_DOMAIN_ID=" + std::string(v) : "the default, ROS_DOMAIN_ID unset";
}

const Schema& DomainOptions::schema() {
  static const Schema s = [] {
    Schema k("where and how to talk DDS");
    // No schema default: absent means ROS_DOMAIN_ID, else 0 (default_domain_id()).
    k.key("domain")
        .integer(Range::between(0, 232))
        .doc("DDS domain id; absent: the environment's ROS_DOMAIN_ID, else 0");
    k.key("loopback")
        .boolean()
        .def(false)
        .doc("unicast on 127.0.0.1 only, shared memory off (one machine, tests)");
    k.key("interfaces")
        .custom("a list of interface names or addresses")
        .doc("network interfaces to use (default: Cyclone's choice)");
    k.key("config").string().doc("a Cyclone DDS XML configuration file, applied before the keys above");
    return k;
  }();
  return s;
}

DomainOptions DomainOptions::from_config(const ConfigNode& config, const std::string& base_dir) {
  DomainOptions o;
  if (auto d = config.get("domain")) {
    o.domain_id = static_cast<std::uint32_t>(d->as_integer(0, kMaxDomainId));
  } else {
    try {
      o.domain_id = default_domain_id();
    } catch (const std::runtime_error& e) {
      config.fail(std::string(e.what()) + " (or set the key `domain`)");
    }
  }
  o.loopback = config.boolean("loopback");
  if (auto i = config.get("interfaces")) {
    for (const auto& item : i->items()) o.interfaces.push_back(item.as_string());
  }
  if (auto c = config.get("config")) {
    std::filesystem::path p = c->as_string();
    if (p.is_relative() && !base_dir.empty()) p = std::filesystem::path(base_dir) / p;
    if (!std::filesystem::is_regular_file(p)) c->fail("no Cyclone DDS config file '" + p.string() + "'");
    o.config_file = p.string();
  }
  return o;
}

std::string domain_xml(const DomainOptions& options) {
  std::ostringstream x;
  x << "<CycloneDDS xmlns=\"https://cdds.io/config\">\n"
       "  <Domain Id=\"any\">\n";
  if (options.loopback) {
    // Unicast discovery on 127.0.0.1: works without a multicast-capable interface (sandboxes,
    // network namespaces, CI). Each process on the host takes its own participant index.
    x << "    <General>\n"
         "      <Interfaces><NetworkInterface address=\"127.0.0.1\"/></Interfaces>\n"
         "      <AllowMulticast>false</AllowMulticast>\n"
         "    </General>\n"
         "    <Discovery>\n"
         "      <ParticipantIndex>auto</ParticipantIndex>\n"
         "      <MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>\n"
         "      <Peers><Peer Address=\"127.0.0.1\"/></Peers>\n"
         "    </Discovery>\n";
  } else if (!options.interfaces.empty()) {
    x << "    <General>\n"
         "      <Interfaces>\n";
    for (const auto& i : options.interfaces) {
      const bool address = !i.empty() && (std::isdigit(static_cast<unsigned char>(i[0])) != 0);
      x << "        <NetworkInterface " << (address ? "address" : "name") << "=\"" << i << "\"/>\n";
    }
    x << "      </Interfaces>\n"
         "    </General>\n";
  }
  x << "    <SharedMemory><Enable>false</Enable></SharedMemory>\n"
       "    <Tracing><Verbosity>warning</Verbosity><OutputFile>stderr</OutputFile></Tracing>\n"
       "  </Domain>\n"
       "</CycloneDDS>\n";
  return x.str();
}

void background_thread() noexcept {
  sched_param sp{};
  sp.sched_priority = 0;
  pthread_setschedparam(pthread_self(), SCHED_BATCH, &sp);
}

dds_return_t check(dds_return_t rc, const std::string& what) {
  if (rc < 0) throw std::runtime_error(what + ": " + dds_strretcode(rc));
  return rc;
}

namespace {

std::mutex g_mutex;
std::map<std::uint32_t, std::weak_ptr<Participant>>& participants() {
  static std::map<std::uint32_t, std::weak_ptr<Participant>> m;
  return m;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read Cyclone DDS config file '" + path + "'");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::shared_ptr<Participant> Participant::get(const DomainOptions& options) {
  std::lock_guard lock(g_mutex);
  auto& slot = participants()[options.domain_id];
  if (auto p = slot.lock()) {
    if (!(p->options() == options)) {
      throw std::runtime_error("DDS domain " + std::to_string(options.domain_id) +
                               " is already in use in this process with another configuration");
    }
    return p;
  }
  // The config file first, then our settings (later configurations override earlier ones).
  std::string config;
  if (!options.config_file.empty()) config = read_file(options.config_file);
  config += domain_xml(options);
  const dds_entity_t domain = dds_create_domain(options.domain_id, config.c_str());
  check(domain, "DDS domain " + std::to_string(options.domain_id));
  const dds_entity_t pp = dds_create_participant(options.domain_id, nullptr, nullptr);
  if (pp < 0) {
    dds_delete(domain);
    check(pp, "DDS participant on domain " + std::to_string(options.domain_id));
  }
  std::shared_ptr<Participant> p(new Participant(domain, pp, options));
  slot = p;
  return p;
}

Participant::~Participant() {
  dds_delete(pp_);
  dds_delete(domain_);
}

dds_entity_t Participant::topic(const dds_topic_descriptor_t* type, const std::string& name) {
  std::lock_guard lock(g_mutex);
  for (const auto& [n, t] : topics_) {
    if (n == name) return t;
  }
  const dds_entity_t t = dds_create_topic(pp_, type, name.c_str(), nullptr, nullptr);
  check(t, "DDS topic '" + name + "' (" + type->m_typename + ")");
  topics_.emplace_back(name, t);
  return t;
}

dds_qos_t* make_qos(TopicQos kind) {
  const QosProfile p = qos_profile(kind);
  dds_qos_t* q = dds_create_qos();
  dds_qset_durability(q, p.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  // max_blocking_time 0: a full writer history returns DDS_RETCODE_TIMEOUT at once.
  dds_qset_reliability(q, p.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, p.history_depth);
  // Plain CDR (XCDR1), as rmw_cyclonedds.
  const dds_data_representation_id_t xcdr1 = DDS_DATA_REPRESENTATION_XCDR1;
  dds_qset_data_representation(q, 1, &xcdr1);
  return q;
}

namespace {

dds_entity_t make_endpoint(bool writer, Participant& pp, const dds_topic_descriptor_t* type,
                           const std::string& topic, TopicQos kind) {
  const dds_entity_t t = pp.topic(type, topic);
  dds_qos_t* q = make_qos(kind);
  const dds_entity_t e =
      writer ? dds_create_writer(pp.handle(), t, q, nullptr) : dds_create_reader(pp.handle(), t, q, nullptr);
  dds_delete_qos(q);
  return check(e, std::string(writer ? "DDS writer" : "DDS reader") + " on '" + topic + "'");
}

}  // namespace

dds_entity_t make_writer(Participant& pp, const dds_topic_descriptor_t* type, const std::string& topic,
                         TopicQos kind) {
  return make_endpoint(true, pp, type, topic, kind);
}

dds_entity_t make_reader(Participant& pp, const dds_topic_descriptor_t* type, const std::string& topic,
                         TopicQos kind) {
  return make_endpoint(false, pp, type, topic, kind);
}

dds_entity_t make_writer(Participant& pp, const TopicInfo& topic) {
  return make_endpoint(true, pp, descriptor(topic.type), std::string(topic.name), topic.qos);
}

dds_entity_t make_reader(Participant& pp, const TopicInfo& topic) {
  return make_endpoint(false, pp, descriptor(topic.type), std::string(topic.name), topic.qos);
}

}  // namespace vmsim::dds
