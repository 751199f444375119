// DDS's scenario kinds: the `dds` publishing task, the `external` automation mode and the `dds`
// operator-source kind, for every front end (the vmsim command, the Python module).
#include "runtime/dds/kinds.h"

#include <cmath>
#include <filesystem>
#include <memory>
#include <sstream>

#include "runtime/blocks/log_file.h"
#include "runtime/dds/commands.h"
#include "runtime/dds/domain.h"
#include "runtime/dds/publish_task.h"
#include "runtime/dds/record_task.h"
#include "runtime/dds/topic_types.h"
#include "runtime/scenario/kinds.h"

namespace vmsim::dds {

namespace {

std::vector<std::string> strings(const ConfigNode& c, std::string_view key,
                                 std::vector<std::string> fallback) {
  auto n = c.get(key);
  if (!n) return fallback;
  std::vector<std::string> out;
  if (n->is_scalar()) return {n->as_string()};
  for (const auto& i : n->items()) out.push_back(i.as_string());
  return out;
}

// The section's domain options; every section of a scenario that names a domain must configure
// it alike (the process has one participant per domain).
DomainOptions domain_of(const ConfigNode& c, const BuildContext& ctx) {
  DomainOptions o = DomainOptions::from_config(c, ctx.scenario_dir);
  const auto d = c.get("domain");
  ctx.claim("DDS domain " + std::to_string(o.domain_id), domain_xml(o) + "\n" + o.config_file, d ? *d : c);
  return o;
}

Schema command_schema(const char* topic, const char* what) {
  const CommandConfig d;
  Schema s;
  s.include(DomainOptions::schema());
  s.key("topic").string().def(topic).doc(std::string("the DDS topic of the ") + what);
  s.key("deadline_s")
      .number("s", Range::between(1e-3, 60))
      .def(d.deadline_s)
      .doc("a command older than this is stale");
  s.key("max_steering_wheel_angle_rad")
      .number("rad", Range::between(0, 100))
      .def(d.limits.max_steering_wheel_angle_rad)
      .doc(
          "commands beyond it are rejected and counted (an operator command also beyond the steering "
          "channel's range)");
  return s;
}

CommandConfig command_config(const ConfigNode& c, const BuildContext& ctx) {
  CommandConfig cc;
  cc.domain = domain_of(c, ctx);
  cc.topic = c.string("topic");
  cc.deadline_s = c.number("deadline_s");
  cc.limits.max_steering_wheel_angle_rad = c.number("max_steering_wheel_angle_rad");
  return cc;
}

/// The keys both the `dds` task and the `mcap` log read into a SampleConfig.
void sample_keys(Schema& s, const char* what) {
  const SampleConfig d;
  std::string keys;
  for (const auto& t : kTopics) {
    if (periodic_out(t)) keys += (keys.empty() ? "" : ", ") + std::string(t.key);
  }
  s.key("topics")
      .custom("a list of topic keys: " + keys)
      .doc(std::string("what to ") + what + " (default: every topic whose signals the bus has)");
  s.key("signals").custom("a signal name or glob, or a list of them").doc("the signals of rt/vmsim/signals");
  s.key("references")
      .custom("a signal name or glob, or a list of them")
      .def("ref.*")
      .doc("the signals of rt/vmsim/references");
  s.key("model")
      .choice({"plant", "vehicle"})
      .def(d.model)
      .doc("the generated model whose geometry the description and tf use");
}

void read_sample_keys(const ConfigNode& c, SampleConfig& sc) {
  sc.topics = strings(c, "topics", {});
  sc.signals = strings(c, "signals", {});
  sc.references = strings(c, "references", sc.references);
  sc.model = c.choice("model");
  sc.scenario = std::filesystem::path(c.file()).stem().string();
}

// The fastest the publisher is built for: it formats every sample on its thread.
constexpr double kMaxPublishRateHz = 500.0;

Schema publish_schema() {
  const PublishConfig d;
  Schema s("publishes the machine on DDS with ROS 2's topic and type names (docs/dds.md); an observer");
  s.include(DomainOptions::schema());
  sample_keys(s, "publish");
  s.key("ring_rows")
      .integer(Range::between(4, 1 << 20))
      .def(static_cast<long long>(d.ring_rows))
      .doc("rows the publisher thread may lag behind the loop; a full ring drops the row and counts it");
  s.key("poll_us")
      .number("us", Range::between(0, 5000))
      .def(200)
      .doc(
          "real time with the loop under SCHED_FIFO (--fifo): from this long before a row is due the "
          "publisher thread polls for it instead of sleeping, so the row leaves at once rather than after "
          "the thread's wake-up (CPU time: up to three times this per row); 0: it sleeps until woken, as "
          "it always does in SIL and beside a SCHED_OTHER loop, whose wake-ups a polling thread delays");
  add_rate_key(s, kPublishRateClass, "how often the machine is published (at most 500 Hz)");
  return s;
}

BuiltTask make_publish_task(const ConfigNode& c, const BuildContext& ctx) {
  PublishConfig pc;
  pc.domain = domain_of(c, ctx);
  const TaskSpec spec = ctx.rate();
  pc.rate_hz = ctx.base_rate_hz / spec.divisor;
  if (pc.rate_hz > kMaxPublishRateHz) {
    std::ostringstream os;
    os << pc.rate_hz << " Hz is above the publisher's " << kMaxPublishRateHz << " Hz";
    c.at("rate").fail(os.str());
  }
  read_sample_keys(c, pc);
  pc.ring_rows = static_cast<size_t>(c.integer("ring_rows"));
  // In SIL rows come as fast as the loop runs: latency means nothing and polling would take a core.
  pc.poll_lead_ns = ctx.mode == RunMode::kSil ? 0 : std::llround(1e3 * c.number("poll_us"));
  try {
    return {std::make_unique<PublishTask>(std::move(pc)), spec};
  } catch (const std::invalid_argument& e) {
    c.fail(e.what());
  }
}

Schema record_schema() {
  const RecordConfig d;
  Schema s(
      "an MCAP recording of the run as ROS 2 tools read it: the DDS topics' samples (ros2msg schemas, cdr "
      "messages, exactly the bytes DDS sends) on their ROS names, log time = simulated time; zstd or lz4 "
      "chunks, written to FILE.part, renamed at the end (docs/recording.md)");
  s.key("file").string().required().doc(std::string(kLogFileDoc) + " (FILE.mcap)");
  sample_keys(s, "record");
  s.key("compression").choice({"zstd", "lz4", "none"}).def("zstd").doc("how chunks are compressed");
  s.key("chunk_interval_s")
      .number("s", Range::between(0.01, 60))
      .def(d.chunk_interval_s)
      .doc("wall time at most between two chunks written to the file: what a crash can lose");
  s.key("ring_rows")
      .integer(Range::between(4, 1 << 20))
      .def(static_cast<long long>(d.ring_rows))
      .doc(
          "rows the writer thread may lag behind the loop; in real time a full ring drops the row and counts "
          "it, in SIL the loop waits");
  add_decimation_key(s);
  return s;
}

BuiltTask make_record(const ConfigNode& c, const BuildContext& ctx) {
  RecordConfig rc;
  read_sample_keys(c, rc);
  rc.path = log_output_path(c, ctx).string();
  const std::string comp = c.choice("compression");
  rc.compression = comp == "lz4"    ? McapWriter::Compression::kLz4
                   : comp == "none" ? McapWriter::Compression::kNone
                                    : McapWriter::Compression::kZstd;
  rc.chunk_interval_s = c.number("chunk_interval_s");
  rc.ring_rows = static_cast<size_t>(c.integer("ring_rows"));
  rc.lossless = ctx.mode == RunMode::kSil;
  const TaskSpec spec = log_rate(c, ctx);
  rc.rate_hz = ctx.base_rate_hz / spec.divisor;
  try {
    return {std::make_unique<RecordTask>(log_task_name(ctx), std::move(rc)), spec};
  } catch (const std::invalid_argument& e) {
    c.fail(e.what());
  }
}

Schema external_schema() {
  const CommandLimits d;
  Schema s = command_schema(topic(Topic::kAutomationCmd).name.data(), "automation commands");
  s.key("min_speed_mps")
      .number("m/s", Range::between(-100, 0))
      .def(d.min_speed_mps)
      .doc("slower commands are rejected");
  s.key("max_speed_mps")
      .number("m/s", Range::between(0, 100))
      .def(d.max_speed_mps)
      .doc("faster commands are rejected");
  s.key("fallback")
      .choice({"hold", "stop", "zero"})
      .def("stop")
      .doc("without a fresh command: hold the last one, stop (speed 0, steering held), or zero both");
  return s;
}

BuiltTask make_external_automation(const ConfigNode& c, const BuildContext& ctx) {
  CommandConfig cc = command_config(c, ctx);
  cc.limits.min_speed_mps = c.number("min_speed_mps");
  cc.limits.max_speed_mps = c.number("max_speed_mps");
  const std::string fb = c.choice("fallback");
  const Fallback f = fb == "hold" ? Fallback::kHold : fb == "zero" ? Fallback::kZero : Fallback::kStop;
  return {std::make_unique<ExternalAutomation>(std::move(cc), f), ctx.rate()};
}

std::unique_ptr<hal::OperatorSource> make_operator_source(const ConfigNode& c, const BuildContext& ctx) {
  return std::make_unique<DdsOperatorSource>(command_config(c, ctx));
}

}  // namespace

void add_dds_kinds(Registry& registry) {
  add_task_kind(registry, category::kTask, "dds", "publishes the simulation on DDS, ROS 2 compatible",
                kPublishRateClass, publish_schema(), make_publish_task);
  Schema ext = external_schema();
  add_task_kind(registry, category::kAutomation, "external",
                "steering and speed from " + std::string(topic(Topic::kAutomationCmd).name) + " over DDS",
                "automation", std::move(ext), make_external_automation);
  const std::string op_topic(topic(Topic::kOperatorCmd).name);
  Schema op("operator inputs from " + op_topic + " over DDS (an operator station, another program)");
  op.include(command_schema(op_topic.c_str(), "operator inputs"));
  add_source_kind(registry, "dds", "operator inputs from " + op_topic + " over DDS", std::move(op),
                  make_operator_source);
  add_task_kind(registry, category::kLog, "mcap", "an MCAP recording of the DDS topics (ROS 2 tools read it)",
                "log", record_schema(), make_record);
}

}  // namespace vmsim::dds
