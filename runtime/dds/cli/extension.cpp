// DDS's part of the `vmsim` command: the `echo`, `play`, `dds-topics`, `dds-send`, `dds-bench` and
// `dds-config` subcommands (the scenario kinds are in runtime/dds/kinds.cpp).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <memory>

#include "runtime/cli/extension.h"
#include "runtime/dds/cli/dds_commands.h"
#include "runtime/dds/domain.h"
#include "runtime/dds/publish_task.h"
#include "runtime/dds/tools.h"
#include "runtime/dds/topic_types.h"
#include "runtime/scenario/kinds.h"

namespace vmsim::dds {

namespace {

void domain_options(CLI::App* sub, DomainOptions& d, std::string& config) {
  sub->add_option("--domain", d.domain_id, "DDS domain id (default: ROS_DOMAIN_ID, else 0)")
      ->check(CLI::Range(0, 232));
  sub->add_flag("--loopback", d.loopback, "unicast on 127.0.0.1 only, shared memory off");
  sub->add_option("--interface", d.interfaces, "network interface name or address (repeatable)");
  sub->add_option("--config", config, "Cyclone DDS XML configuration file")->check(CLI::ExistingFile);
}

/// Completes the parsed domain options: the config file, and without --domain the environment's
/// ROS_DOMAIN_ID (else 0). Returns where the domain id came from, or "" after printing an error.
std::string finish_domain(const CLI::App* sub, DomainOptions& d, const std::string& config) {
  d.config_file = config;
  if (sub->count("--domain") > 0) return "--domain";
  try {
    d.domain_id = default_domain_id();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vmsim %s: %s (or pass --domain N)\n", sub->get_name().c_str(), e.what());
    return "";
  }
  return default_domain_origin();
}

}  // namespace

void add_dds_commands(CLI::App& app, const std::string& prefix,
                      const std::function<void(CLI::App*, std::function<int()>)>& bind) {
  {
    auto o = std::make_shared<EchoOptions>();
    auto cfg = std::make_shared<std::string>();
    std::string topics;
    for (const auto& t : kTopics) topics += (topics.empty() ? "" : ", ") + std::string(t.key);
    CLI::App* sub = app.add_subcommand("echo", "print live samples of a vmsim DDS topic as JSON lines");
    sub->add_option("topic", o->topic, "topic key or name (" + topics + ")")->required();
    domain_options(sub, o->domain, *cfg);
    sub->add_option("--count", o->count, "stop after N samples (0: no limit)")->capture_default_str();
    sub->add_option("--timeout", o->timeout_s,
                    "[s] give up when no sample arrived for this long (0: wait forever)")
        ->capture_default_str();
    sub->add_option("--idle-exit", o->idle_exit_s,
                    "[s] after the first sample, stop when none came for this long (0: never)")
        ->capture_default_str();
    sub->add_flag("--summary", o->summary,
                  "a JSON summary on stderr: samples, missing stamps, latency p50/p99");
    sub->add_flag("--quiet", o->quiet, "no sample lines");
    bind(sub, [o, cfg, sub] {
      o->domain_origin = finish_domain(sub, o->domain, *cfg);
      if (o->domain_origin.empty()) return 2;
      return echo(*o, stdout);
    });
  }
  {
    auto markdown = std::make_shared<bool>(false);
    CLI::App* sub = app.add_subcommand(
        prefix + "topics", "list vmsim's DDS topics: key, name, type, direction, QoS (docs/dds.md)");
    sub->add_flag("--markdown", *markdown, "as the Markdown table of docs/dds.md, with rate and content");
    bind(sub, [markdown] {
      // The default rate of the periodic topics: the `dds` task's rate class.
      const RateTable rates(BuildContext{}.base_rate_hz);
      std::fputs(topics_text(*markdown, rates.find(kPublishRateClass)->hz).c_str(), stdout);
      return 0;
    });
  }
  {
    auto o = std::make_shared<SendOptions>();
    auto cfg = std::make_shared<std::string>();
    CLI::App* sub =
        app.add_subcommand(prefix + "send", "send automation or operator commands at a fixed rate");
    sub->add_option("kind", o->kind, "automation or operator")
        ->check(CLI::IsMember({"automation", "operator"}))
        ->capture_default_str();
    domain_options(sub, o->domain, *cfg);
    sub->add_option("--rate", o->rate_hz, "[Hz]")->check(CLI::Range(0.1, 2000.0))->capture_default_str();
    sub->add_option("--duration", o->duration_s, "[s]")->check(CLI::Range(0.0, 1e6))->capture_default_str();
    sub->add_option("--steering", o->steering_wheel_angle_rad, "[rad] steering-wheel angle")
        ->capture_default_str();
    sub->add_option("--speed", o->speed_mps, "[m/s] automation speed")->capture_default_str();
    sub->add_option("--throttle", o->throttle, "[1] operator throttle")->capture_default_str();
    sub->add_option("--brake", o->brake, "[1] operator brake")->capture_default_str();
    sub->add_option("--axes", o->axes, "[1] operator axes 0..7 (the rest 0)");
    sub->add_option("--invalid", o->invalid, "first send this many samples with a non-finite steering angle")
        ->capture_default_str();
    bind(sub, [o, cfg, sub] { return finish_domain(sub, o->domain, *cfg).empty() ? 2 : send(*o); });
  }
  {
    auto o = std::make_shared<BenchOptions>();
    auto cfg = std::make_shared<std::string>();
    CLI::App* sub =
        app.add_subcommand(prefix + "bench", "DDS round-trip latency, ping/pong (like ddsperf ping/pong)");
    sub->add_option("role", o->role, "ping (measures) or pong (echoes)")
        ->check(CLI::IsMember({"ping", "pong"}));
    domain_options(sub, o->domain, *cfg);
    sub->add_option("--samples", o->samples, "round trips")->capture_default_str();
    sub->add_option("--rate", o->rate_hz, "[Hz] ping rate")
        ->check(CLI::Range(0.1, 100000.0))
        ->capture_default_str();
    bind(sub, [o, cfg, sub] { return finish_domain(sub, o->domain, *cfg).empty() ? 2 : bench(*o, stdout); });
  }
  {
    auto o = std::make_shared<PlayOptions>();
    auto cfg = std::make_shared<std::string>();
    CLI::App* sub = app.add_subcommand(
        "play",
        "re-publish an MCAP recording on DDS at its recorded pace, with /clock: the viewer and ROS 2 tools "
        "show the past run as if it were live (docs/recording.md)");
    sub->add_option("file", o->file, "the recording (FILE.mcap, also a .part)")->required();
    sub->add_option("--speed", o->speed, "recorded seconds per wall second")
        ->check(CLI::Range(1e-3, 1e4))
        ->capture_default_str();
    sub->add_flag("--loop", o->loop, "start again at the end (until Ctrl-C)");
    sub->add_option(
           "--wait-for-reader", o->wait_for_reader_s,
           "[s] first wait up to this long until a reader of a recorded topic matches (exit 2 if none)")
        ->check(CLI::Range(0.0, 3600.0));
    domain_options(sub, o->domain, *cfg);
    bind(sub, [o, cfg, sub] { return finish_domain(sub, o->domain, *cfg).empty() ? 2 : play(*o, stdout); });
  }
  {
    auto o = std::make_shared<DomainOptions>();
    CLI::App* sub = app.add_subcommand(
        prefix + "config",
        "print the Cyclone DDS XML these options configure (with --loopback: what a ROS 2 node needs in "
        "CYCLONEDDS_URI to meet a run with `loopback: true`)");
    sub->add_flag("--loopback", o->loopback, "unicast on 127.0.0.1 only, shared memory off");
    sub->add_option("--interface", o->interfaces, "network interface name or address (repeatable)");
    bind(sub, [o] {
      std::fputs(domain_xml(*o).c_str(), stdout);
      return 0;
    });
  }
}

}  // namespace vmsim::dds

void vmsim_extension_dds(vmsim::Extension& ext) {
  vmsim::dds::add_dds_commands(ext.app, "dds-", ext.add_command);
}
