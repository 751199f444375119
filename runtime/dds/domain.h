#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/core/config_node.h"
#include "runtime/core/schema.h"
#include "runtime/dds/topics.h"

/// Cyclone DDS domains and participants for vmsim: configuration (domain id, interfaces, the
/// loopback-only test configuration), one shared participant per domain and process, and the QoS
/// profiles of the topic table (runtime/dds/topics.h).
namespace vmsim::dds {

/// Where and how to talk DDS.
struct DomainOptions {
  std::uint32_t domain_id = 0;  ///< DDS domain = ROS_DOMAIN_ID (default_domain_id() where not given)
  /// Unicast on 127.0.0.1 only, shared memory off (tests, one machine); overrides `interfaces`.
  bool loopback = false;
  /// Network interfaces by name or address (empty: Cyclone's choice, or the config file's).
  std::vector<std::string> interfaces;
  /// A Cyclone DDS XML configuration file (empty: none); applied before the options above.
  std::string config_file;

  /// The keys `domain`, `loopback`, `interfaces` and `config`, for the schemas of every block that
  /// talks DDS.
  static const Schema& schema();
  /// Reads those keys of a section bound to a schema that includes schema() (relative paths from
  /// `base_dir`); without `domain`, default_domain_id(). Throws ConfigError for bad values.
  static DomainOptions from_config(const ConfigNode& config, const std::string& base_dir);
  bool operator==(const DomainOptions&) const = default;
};

/// The domain id where none is given: ROS_DOMAIN_ID when it is set and not empty (as ROS 2 reads
/// it), else 0. Precedence everywhere: an explicit option or scenario key > ROS_DOMAIN_ID > 0.
/// Throws std::runtime_error naming the variable and its value when it is not an id in 0..232.
std::uint32_t default_domain_id();
/// Where default_domain_id() came from, for messages: "ROS_DOMAIN_ID=7" or "the default, ROS_DOMAIN_ID
/// unset".
std::string default_domain_origin();

/// The Cyclone XML configuration of these options ("" when Cyclone's defaults apply). Shared
/// memory (iceoryx) is always off: nothing may try to reach a RouDi daemon.
/// Indented, one element a line: `vmsim dds-config` prints it and docs/ros2/cyclonedds-loopback.xml
/// is its loopback form, for ROS 2 nodes (CYCLONEDDS_URI).
std::string domain_xml(const DomainOptions& options);

/// A DDS participant; deleting it deletes its topics, readers and writers.
class Participant {
 public:
  /// The process's participant of that domain, created with `options` on first use. Throws
  /// std::runtime_error when DDS fails or when the domain is already in use with other options.
  static std::shared_ptr<Participant> get(const DomainOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  dds_entity_t handle() const noexcept { return pp_; }
  const DomainOptions& options() const noexcept { return options_; }

  /// The topic of that name and type (created once, shared by readers and writers).
  dds_entity_t topic(const dds_topic_descriptor_t* type, const std::string& name);

 private:
  Participant(dds_entity_t domain, dds_entity_t pp, DomainOptions options)
      : domain_(domain), pp_(pp), options_(std::move(options)) {}
  dds_entity_t domain_, pp_;
  DomainOptions options_;
  std::vector<std::pair<std::string, dds_entity_t>> topics_;
};

/// A new QoS object for that profile (qos_profile(); dds_delete_qos it). Writers never block:
/// max_blocking_time 0; plain CDR (XCDR1), as rmw_cyclonedds.
dds_qos_t* make_qos(TopicQos kind);

/// A writer / reader on `topic` with the QoS of `kind`; throws std::runtime_error naming the topic.
dds_entity_t make_writer(Participant& pp, const dds_topic_descriptor_t* type, const std::string& topic,
                         TopicQos kind);
dds_entity_t make_reader(Participant& pp, const dds_topic_descriptor_t* type, const std::string& topic,
                         TopicQos kind);
/// A writer / reader on a topic of the table (its name, type and QoS).
dds_entity_t make_writer(Participant& pp, const TopicInfo& topic);
dds_entity_t make_reader(Participant& pp, const TopicInfo& topic);

/// Puts the calling (helper) thread into SCHED_BATCH: the loop thread it wakes or runs next to is
/// not preempted by it (CFS wake-up preemption); without effect under a SCHED_FIFO loop anyway.
void background_thread() noexcept;

/// Throws std::runtime_error("what: <DDS error text>") when rc < 0; returns rc.
dds_return_t check(dds_return_t rc, const std::string& what);

}  // namespace vmsim::dds
