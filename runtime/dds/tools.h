#pragma once

#include <cstdio>
#include <string>
#include <vector>

#include "runtime/dds/domain.h"

/// Tools for people and tests: print live samples of a vmsim topic, send commands, measure latency.
namespace vmsim::dds {

struct EchoOptions {
  DomainOptions domain;
  std::string topic;         ///< a key or name of kTopics (find_topic)
  long count = 0;            ///< stop after this many samples (0: no limit)
  double timeout_s = 0.0;    ///< [s] give up when nothing arrived for this long (0: wait forever)
  double idle_exit_s = 0.0;  ///< [s] after the first sample, stop when nothing came for this long (0: never)
  bool summary = false;      ///< a summary line on stderr at the end (samples, stamp gaps, latency p50/p99)
  bool quiet = false;        ///< no sample lines (with summary: only the figures)
  /// Where domain.domain_id came from ("--domain", "ROS_DOMAIN_ID=7" ...), for the waiting line on
  /// stderr ("" prints none).
  std::string domain_origin;
};
/// Says on stderr what it waits for (topic, type, domain and its origin, transport, how to change
/// them), and again after 5 s without a sample. Prints every sample as one JSON line on `out`
/// until a limit is reached or SIGINT. Returns 0
/// when at least one sample arrived, 1 when none did, 2 on a DDS error (message on stderr).
int echo(const EchoOptions& options, std::FILE* out);

struct SendOptions {
  DomainOptions domain;
  std::string kind =
      "automation";         ///< "automation" (rt/vmsim/automation_cmd) or "operator" (rt/vmsim/operator_cmd)
  double rate_hz = 50.0;    ///< [Hz]
  double duration_s = 5.0;  ///< [s]
  double steering_wheel_angle_rad = 0.0;
  double speed_mps = 0.0;
  double throttle = 0.0, brake = 0.0;
  std::vector<double> axes;     ///< operator axes 0.. (rest 0)
  bool wait_for_reader = true;  ///< wait (up to 10 s) until a reader matches before sending
  long invalid = 0;             ///< send this many non-finite samples first (tests the rejection)
};
/// Sends commands at a fixed rate. Returns 0, or 2 on a DDS error / no reader matched.
int send(const SendOptions& options);

struct BenchOptions {
  DomainOptions domain;
  std::string role = "ping";  ///< "ping" (measures) or "pong" (echoes back)
  long samples = 2000;
  double rate_hz = 100.0;  ///< [Hz] ping rate
  double timeout_s = 30.0;
};
/// Round-trip latency of a JointState sample (the size vmsim publishes) ping -> pong -> ping, as
/// ddsperf's ping/pong measures it; ping prints p50/p99/max of the round trip and of its half
/// over the whole run, and the round trip's p50/p99 as ddsperf reports them: each whole second's
/// (`rtt_p50_per_s_us`, `rtt_p99_per_s_us`: `rate` round trips each; a run shorter than a second
/// counts as one), and their median over the seconds (ddsperf prints half the round trip as its
/// latency). Pong ends 3 s after the last ping.
int bench(const BenchOptions& options, std::FILE* out);

struct PlayOptions {
  DomainOptions domain;
  std::string file;                ///< an MCAP recording (`mcap` log, `vmsim run --record`), also a `.part`
  double speed = 1.0;              ///< recorded (simulated) seconds per wall second
  bool loop = false;               ///< start again at the end
  double wait_for_reader_s = 0.0;  ///< [s] first wait (at most this long) until a reader matches a topic
};
/// Re-publishes a recording's vmsim topics on DDS at the recorded pace (log time = simulated
/// time; /clock included when recorded), so the viewer and ROS 2 tools show a past run as live.
/// Channels of other topics, encodings or schemas are skipped (named on stderr); a malformed
/// message is rejected and counted; a cut file plays up to its last complete chunk. Prints a JSON
/// summary on `out`. Returns 0 when it played messages, 1 when none (or the file is unreadable),
/// 2 on a DDS error.
int play(const PlayOptions& options, std::FILE* out);

}  // namespace vmsim::dds
