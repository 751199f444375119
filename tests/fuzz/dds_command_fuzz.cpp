// Fuzzes the checks of external-automation and remote-operator commands (runtime/dds/commands.h):
// the bytes are a stream of samples, each built into the IDL struct a DDS reader would hand over
// (AutomationCommand_ or OperatorInputs_), injected into a command reader as if it had arrived,
// with the freshness judged at an advancing time. No network. Besides crashes, a sample that is
// accepted with a value that is not finite or outside the limits (or channel range), counters that
// do not add up, or an age that runs backwards are findings.
//
// Input: byte 0 picks the kind (bit 0) and the limits; then samples: a time-step byte [ms], a
// 4-byte sequence number, then each double as a selector byte (multiple of 4: the next 8 raw
// bytes; otherwise a 2-byte signed value in thousandths) and, for operator inputs, the buttons
// (4 bytes) and valid (1 byte).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "runtime/dds/commands.h"
#include "runtime/dds/topic_types.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

using namespace vmsim::dds;
namespace hal = vmsim::hal;

bool in(double v, double lo, double hi) { return std::isfinite(v) && v >= lo && v <= hi; }

char kNoFrame[] = "";

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  vmsim::fuzz::Bytes r{data, size};
  const std::uint8_t head = r.byte();
  const CommandKind kind = (head & 1) ? CommandKind::kOperator : CommandKind::kAutomation;
  CommandConfig config;
  config.topic = "fuzz";
  config.deadline_s = 0.01 * (1 + (head >> 4));
  if (head & 2) config.limits = {1.0, 0.0, 2.5};  // tighter limits than the defaults
  const CommandLimits lim = config.limits;
  CommandReader reader(kind, config);  // never started: no DDS domain is joined
  Freshness fresh(config.deadline_s);
  CommandValues latest{};
  std::uint64_t known = 0, sent = 0;
  double now_s = 0.0;
  while (!r.empty() && sent < 4096) {
    now_s += 1e-3 * r.byte();
    const std::uint32_t seq = r.u32();
    if (kind == CommandKind::kAutomation) {
      Message<Topic::kAutomationCmd> m{};
      m.header.frame_id = kNoFrame;
      m.sequence_number = seq;
      m.steering_wheel_angle_rad = r.number();
      m.speed_mps = r.number();
      reader.inject(&m);
    } else {
      Message<Topic::kOperatorCmd> m{};
      m.header.frame_id = kNoFrame;
      m.sequence_number = seq;
      m.steering_wheel_angle_rad = r.number();
      m.throttle = r.number();
      m.brake = r.number();
      m.clutch = r.number();
      for (auto& a : m.axes) a = r.number();
      m.buttons = r.u32();
      m.valid = (r.byte() & 1) != 0;
      reader.inject(&m);
    }
    ++sent;
    if (reader.received() + reader.rejected() != sent)
      vmsim::fuzz::finding("dds_command", "a sample not counted");
    const std::uint64_t count = reader.latest(latest, known);
    if (count != reader.received())
      vmsim::fuzz::finding("dds_command", "the slot's count differs from received");
    if (count > known) {
      known = count;
      const double steer = latest[0];
      if (!in(steer, -lim.max_steering_wheel_angle_rad, lim.max_steering_wheel_angle_rad))
        vmsim::fuzz::finding("dds_command", "accepted a steering angle outside the limit");
      if (kind == CommandKind::kAutomation) {
        if (!in(latest[1], lim.min_speed_mps, lim.max_speed_mps))
          vmsim::fuzz::finding("dds_command", "accepted a speed outside the limits");
      } else {
        for (int i = 1; i < hal::kNumChannels; ++i) {
          const auto& c = hal::kOperatorChannels[static_cast<std::size_t>(i)];
          if (!in(latest[static_cast<std::size_t>(i)], c.lo, c.hi))
            vmsim::fuzz::finding("dds_command", "accepted a channel outside its range");
        }
      }
      if (latest[14] != static_cast<double>(seq))
        vmsim::fuzz::finding("dds_command", "the sequence number changed");
    }
    const bool is_fresh = fresh.update(count, now_s);
    if (is_fresh != fresh.fresh()) vmsim::fuzz::finding("dds_command", "update() and fresh() disagree");
    if (is_fresh && !(fresh.age_s() >= 0.0 && fresh.age_s() <= config.deadline_s))
      vmsim::fuzz::finding("dds_command", "fresh with an age outside [0, deadline_s]");
    if (count == 0 && fresh.age_s() != -1.0) vmsim::fuzz::finding("dds_command", "an age before any command");
  }
  return 0;
}
