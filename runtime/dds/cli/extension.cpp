// DDS's part of the `vmsim` command: the `dds` task kind, the `external` automation mode, the `dds`
// operator-source kind, and the `echo`, `dds-send` and `dds-bench` subcommands.
#include <CLI/CLI.hpp>
#include <cmath>
#include <filesystem>
#include <memory>

#include "runtime/cli/extension.h"
#include "runtime/dds/cli/dds_commands.h"
#include "runtime/dds/commands.h"
#include "runtime/dds/publish_task.h"
#include "runtime/dds/tools.h"
#include "runtime/scenario/registry.h"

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

CommandConfig command_config(const ConfigNode& c, const BuildContext& ctx, const char* default_topic) {
  CommandConfig cc;
  cc.domain = DomainOptions::from_config(c, ctx.scenario_dir);
  cc.topic = c.string("topic", default_topic);
  cc.deadline_s = c.number("deadline_s", 1e-3, 60.0, "s", cc.deadline_s);
  cc.limits.max_steering_wheel_angle_rad =
      c.number("max_steering_wheel_angle_rad", 0.0, 100.0, "rad", cc.limits.max_steering_wheel_angle_rad);
  return cc;
}

BuiltTask make_publish_task(const ConfigNode& c, const BuildContext& ctx) {
  PublishConfig pc;
  pc.domain = DomainOptions::from_config(c, ctx.scenario_dir);
  TaskSpec spec = ctx.rate("publish");
  pc.rate_hz = ctx.base_rate_hz / spec.divisor;
  if (auto r = c.get("rate_hz")) {
    pc.rate_hz = r->as_number(1.0, 500.0, "Hz");
    const double d = ctx.base_rate_hz / pc.rate_hz;
    if (std::abs(d - std::round(d)) > 1e-9 * d) {
      r->fail("must divide the base rate " + std::to_string(ctx.base_rate_hz) +
              " Hz (e.g. 100, 200, 250, 500)");
    }
    spec.divisor = static_cast<int>(std::lround(d));
  }
  pc.topics = strings(c, "topics", {});
  pc.signals = strings(c, "signals", {});
  pc.references = strings(c, "references", pc.references);
  pc.model = c.choice("model", {"plant", "vehicle"}, pc.model);
  pc.ring_rows =
      static_cast<size_t>(c.integer("ring_rows", 4, 1 << 20, static_cast<long long>(pc.ring_rows)));
  pc.scenario = std::filesystem::path(c.file()).stem().string();
  try {
    return {std::make_unique<PublishTask>(std::move(pc)), spec};
  } catch (const std::invalid_argument& e) {
    c.fail(e.what());
  }
}

BuiltTask make_external_automation(const ConfigNode& c, const BuildContext& ctx) {
  CommandConfig cc = command_config(c, ctx, "rt/vmsim/automation_cmd");
  cc.limits.min_speed_mps = c.number("min_speed_mps", -100.0, 0.0, "m/s", cc.limits.min_speed_mps);
  cc.limits.max_speed_mps = c.number("max_speed_mps", 0.0, 100.0, "m/s", cc.limits.max_speed_mps);
  const std::string fb = c.choice("fallback", {"hold", "stop", "zero"}, "stop");
  const Fallback f = fb == "hold" ? Fallback::kHold : fb == "zero" ? Fallback::kZero : Fallback::kStop;
  return {std::make_unique<ExternalAutomation>(std::move(cc), f), ctx.rate("automation")};
}

std::unique_ptr<hal::OperatorSource> make_operator_source(const ConfigNode& c, const BuildContext& ctx) {
  return std::make_unique<DdsOperatorSource>(command_config(c, ctx, "rt/vmsim/operator_cmd"));
}

void domain_options(CLI::App* sub, DomainOptions& d, std::string& config) {
  sub->add_option("--domain", d.domain_id, "DDS domain id (ROS_DOMAIN_ID)")->check(CLI::Range(0, 232));
  sub->add_flag("--loopback", d.loopback, "unicast on 127.0.0.1 only, shared memory off");
  sub->add_option("--interface", d.interfaces, "network interface name or address (repeatable)");
  sub->add_option("--config", config, "Cyclone DDS XML configuration file")->check(CLI::ExistingFile);
}

}  // namespace

void add_dds_commands(CLI::App& app, const std::string& prefix,
                      const std::function<void(CLI::App*, std::function<int()>)>& bind) {
  {
    auto o = std::make_shared<EchoOptions>();
    auto cfg = std::make_shared<std::string>();
    std::string topics;
    for (const auto& t : echo_topics()) topics += std::string(topics.empty() ? "" : ", ") + t.key;
    CLI::App* sub = app.add_subcommand("echo", "print live samples of a vmsim DDS topic as JSON lines");
    sub->add_option("topic", o->topic, "topic key or name (" + topics + ")")->required();
    domain_options(sub, o->domain, *cfg);
    sub->add_option("--count", o->count, "stop after N samples");
    sub->add_option("--timeout", o->timeout_s, "[s] give up when no sample arrived for this long");
    sub->add_option("--idle-exit", o->idle_exit_s,
                    "[s] after the first sample, stop when none came for this long");
    sub->add_flag("--summary", o->summary,
                  "a JSON summary on stderr: samples, missing stamps, latency p50/p99");
    sub->add_flag("--quiet", o->quiet, "no sample lines");
    bind(sub, [o, cfg] {
      o->domain.config_file = *cfg;
      return echo(*o, stdout);
    });
  }
  {
    auto o = std::make_shared<SendOptions>();
    auto cfg = std::make_shared<std::string>();
    CLI::App* sub =
        app.add_subcommand(prefix + "send", "send automation or operator commands at a fixed rate");
    sub->add_option("kind", o->kind, "automation or operator")
        ->check(CLI::IsMember({"automation", "operator"}));
    domain_options(sub, o->domain, *cfg);
    sub->add_option("--rate", o->rate_hz, "[Hz]")->check(CLI::Range(0.1, 2000.0));
    sub->add_option("--duration", o->duration_s, "[s]")->check(CLI::Range(0.0, 1e6));
    sub->add_option("--steering", o->steering_wheel_angle_rad, "[rad] steering-wheel angle");
    sub->add_option("--speed", o->speed_mps, "[m/s] automation speed");
    sub->add_option("--throttle", o->throttle, "[1] operator throttle");
    sub->add_option("--brake", o->brake, "[1] operator brake");
    sub->add_option("--axes", o->axes, "[1] operator axes 0..7");
    sub->add_option("--invalid", o->invalid, "first send this many samples with a non-finite steering angle");
    bind(sub, [o, cfg] {
      o->domain.config_file = *cfg;
      return send(*o);
    });
  }
  {
    auto o = std::make_shared<BenchOptions>();
    auto cfg = std::make_shared<std::string>();
    CLI::App* sub =
        app.add_subcommand(prefix + "bench", "DDS round-trip latency, ping/pong (like ddsperf ping/pong)");
    sub->add_option("role", o->role, "ping (measures) or pong (echoes)")
        ->check(CLI::IsMember({"ping", "pong"}));
    domain_options(sub, o->domain, *cfg);
    sub->add_option("--samples", o->samples, "round trips");
    sub->add_option("--rate", o->rate_hz, "[Hz] ping rate")->check(CLI::Range(0.1, 100000.0));
    bind(sub, [o, cfg] {
      o->domain.config_file = *cfg;
      return bench(*o, stdout);
    });
  }
}

void add_dds_kinds(Registry& registry) {
  registry.add_task_kind(
      "dds",
      "publish the simulation on DDS, ROS 2 compatible (keys: domain, loopback, interfaces, "
      "config, rate_hz, topics, signals, references, model, ring_rows; docs/dds.md)",
      make_publish_task);
  registry.add_automation("external",
                          "steering and speed from rt/vmsim/automation_cmd over DDS (keys: domain, loopback, "
                          "interfaces, config, topic, deadline_s, fallback, max_steering_wheel_angle_rad, "
                          "min_speed_mps, max_speed_mps)",
                          make_external_automation);
  registry.add_source_kind("dds",
                           "operator inputs from rt/vmsim/operator_cmd over DDS (keys: domain, loopback, "
                           "interfaces, config, topic, deadline_s, max_steering_wheel_angle_rad)",
                           make_operator_source);
}

}  // namespace vmsim::dds

void vmsim_extension_dds(vmsim::Extension& ext) {
  vmsim::dds::add_dds_commands(ext.app, "dds-", ext.add_command);
  vmsim::dds::add_dds_kinds(ext.registry);
}
