#include "runtime/dds/commands.h"

#include <nlohmann/json.hpp>

#include <cmath>

#include "hal/operator.h"
#include "runtime/dds/operator_msg.h"
#include "runtime/dds/topic_types.h"

namespace vmsim::dds {

CommandTotals& command_totals() noexcept {
  static CommandTotals totals;
  return totals;
}

// ---- LatestSlot: a seqlock over atomics (no data race, no lock)
//
// Without fences (which ThreadSanitizer cannot follow): the writer marks the slot odd, then stores
// the values with release; a reader that loads any value of a newer write with acquire therefore
// sees that write's odd sequence number when it loads the sequence again, and retries. On x86 the
// release stores and acquire loads are the plain moves that relaxed ones are.

void LatestSlot::store(const CommandValues& v) noexcept {
  const std::uint64_t s = seq_.load(std::memory_order_relaxed);
  seq_.store(s + 1, std::memory_order_relaxed);
  for (size_t i = 0; i < kCommandWidth; ++i) v_[i].store(v[i], std::memory_order_release);
  count_.store(count_.load(std::memory_order_relaxed) + 1, std::memory_order_release);
  seq_.store(s + 2, std::memory_order_release);
}

std::uint64_t LatestSlot::load(CommandValues& out, std::uint64_t known_count) const noexcept {
  for (int attempt = 0; attempt < 4; ++attempt) {
    const std::uint64_t s0 = seq_.load(std::memory_order_acquire);
    if (s0 & 1u) continue;
    const std::uint64_t count = count_.load(std::memory_order_acquire);
    if (count == known_count) return count;  // nothing new: no copy
    CommandValues tmp;
    for (size_t i = 0; i < kCommandWidth; ++i) tmp[i] = v_[i].load(std::memory_order_acquire);
    if (seq_.load(std::memory_order_relaxed) == s0) {
      out = tmp;
      return count;
    }
  }
  return known_count;  // the writer kept writing: keep the value we have, try again next period
}

// ---- checks

namespace {

bool finite_in(double v, double lo, double hi) noexcept { return std::isfinite(v) && v >= lo && v <= hi; }

}  // namespace

bool accept_command(CommandKind kind, const void* sample, const CommandLimits& limits,
                    CommandValues& out) noexcept {
  out.fill(0.0);
  const double steer_max = limits.max_steering_wheel_angle_rad;
  if (kind == CommandKind::kAutomation) {
    const auto& m = *static_cast<const Message<Topic::kAutomationCmd>*>(sample);
    if (!finite_in(m.steering_wheel_angle_rad, -steer_max, steer_max) ||
        !finite_in(m.speed_mps, limits.min_speed_mps, limits.max_speed_mps)) {
      return false;
    }
    out[0] = m.steering_wheel_angle_rad;
    out[1] = m.speed_mps;
    out[14] = m.sequence_number;
    return true;
  }
  const auto& m = *static_cast<const Message<Topic::kOperatorCmd>*>(sample);
  const hal::OperatorInputs in = from_msg(m);
  // Every analog channel inside the channel table's range, the steering wheel also inside the
  // configured limit.
  for (int i = 0; i < hal::kNumChannels; ++i) {
    const auto& c = hal::kOperatorChannels[static_cast<size_t>(i)];
    const double v = hal::operator_channel(in, i);
    if (!finite_in(v, c.lo, c.hi)) return false;
  }
  if (!finite_in(m.steering_wheel_angle_rad, -steer_max, steer_max)) return false;
  for (int i = 0; i < static_cast<int>(hal::kOperatorChannels.size()); ++i)
    out[static_cast<size_t>(i)] = hal::operator_channel(in, i);
  out[14] = m.sequence_number;
  return true;
}

// ---- CommandReader

CommandReader::CommandReader(CommandKind kind, CommandConfig config)
    : kind_(kind), config_(std::move(config)) {}

CommandReader::~CommandReader() { stop(); }

void CommandReader::start() {
  if (thread_.joinable()) return;
  pp_ = Participant::get(config_.domain);
  // The type and QoS of the table's command topic; the name is the configuration's.
  const TopicInfo& t = topic(kind_ == CommandKind::kAutomation ? Topic::kAutomationCmd : Topic::kOperatorCmd);
  reader_ = make_reader(*pp_, descriptor(t.type), config_.topic, t.qos);
  waitset_ = check(dds_create_waitset(pp_->handle()), "DDS waitset");
  guard_ = check(dds_create_guardcondition(pp_->handle()), "DDS guard condition");
  const dds_entity_t rc = check(dds_create_readcondition(reader_, DDS_ANY_STATE), "DDS read condition");
  check(dds_waitset_attach(waitset_, rc, reader_), "DDS waitset attach");
  check(dds_waitset_attach(waitset_, guard_, 0), "DDS waitset attach");
  stop_.store(false);
  thread_ = std::thread([this] {
    background_thread();
    run();
  });
}

void CommandReader::stop() noexcept {
  if (thread_.joinable()) {
    stop_.store(true);
    dds_set_guardcondition(guard_, true);
    thread_.join();
  }
  if (reader_ > 0) {
    dds_delete(waitset_);
    dds_delete(guard_);
    dds_delete(reader_);
    reader_ = waitset_ = guard_ = 0;
  }
  pp_.reset();
}

void CommandReader::inject(const void* sample) noexcept {
  CommandValues v;
  if (accept_command(kind_, sample, config_.limits, v)) {
    slot_.store(v);
    received_.fetch_add(1, std::memory_order_relaxed);
    command_totals().received.fetch_add(1, std::memory_order_relaxed);
  } else {
    rejected_.fetch_add(1, std::memory_order_relaxed);
    command_totals().rejected.fetch_add(1, std::memory_order_relaxed);
  }
}

void CommandReader::run() noexcept {
  while (!stop_.load()) {
    dds_waitset_wait(waitset_, nullptr, 0, DDS_SECS(1));
    void* samples[1] = {nullptr};
    dds_sample_info_t info[1];
    while (!stop_.load() && dds_take(reader_, samples, info, 1, 1) > 0) {
      if (info[0].valid_data) inject(samples[0]);
      dds_return_loan(reader_, samples, 1);
    }
  }
}

// ---- Freshness

bool Freshness::update(std::uint64_t count, double now_s) noexcept {
  if (count != last_count_) {
    last_count_ = count;
    last_rx_s_ = now_s;
  }
  age_s_ = now_s - last_rx_s_;
  const bool fresh = count > 0 && age_s_ <= deadline_s_;
  // stale_now counts streams that were fresh once and are stale now (one that never started is no fault)
  if (fresh && stale_) {
    if (ever_fresh_) command_totals().stale_now.fetch_sub(1, std::memory_order_relaxed);
    ever_fresh_ = true;
  } else if (!fresh && !stale_) {
    ++transitions_;
    command_totals().stale.fetch_add(1, std::memory_order_relaxed);
    command_totals().stale_now.fetch_add(1, std::memory_order_relaxed);
  }
  stale_ = !fresh;
  return fresh;
}

// ---- ExternalAutomation

void ExternalAutomation::summarize(nlohmann::json& summary) const {
  summary["automation_commands"] = {{"topic", reader_.config().topic},
                                    {"accepted", reader_.received()},
                                    {"rejected", reader_.rejected()},
                                    {"stale_transitions", fresh_.stale_transitions()},
                                    {"fresh_at_end", fresh_.fresh()}};
}

ExternalAutomation::ExternalAutomation(CommandConfig config, Fallback fallback)
    : reader_(CommandKind::kAutomation, config), fallback_(fallback), fresh_(config.deadline_s) {}

void ExternalAutomation::declare(SignalBus& bus) {
  steer_id_ = bus.add("automation.steering_wheel_angle_rad", "rad", "automation");
  speed_id_ = bus.add("automation.speed_mps", "m/s", "automation");
  fresh_id_ = bus.add("automation.command_fresh", "1", "automation");
  age_id_ = bus.add("automation.command_age_s", "s", "automation", -1.0);
}

void ExternalAutomation::step(TaskIo& io) noexcept {
  count_ = reader_.latest(cmd_, count_);
  const bool fresh = fresh_.update(count_, io.t_s());
  if (fresh) {
    steer_ = cmd_[0];
    speed_ = cmd_[1];
    io.write(steer_id_, steer_);
    io.write(speed_id_, speed_);
  } else {
    io.write(steer_id_, fallback_ == Fallback::kZero ? 0.0 : steer_);
    io.write(speed_id_, fallback_ == Fallback::kHold ? speed_ : 0.0);
  }
  io.write(fresh_id_, fresh ? 1.0 : 0.0);
  io.write(age_id_, fresh_.age_s());
}

// ---- DdsOperatorSource

DdsOperatorSource::DdsOperatorSource(CommandConfig config, std::string name)
    : name_(std::move(name)), reader_(CommandKind::kOperator, config), fresh_(config.deadline_s) {}

bool DdsOperatorSource::open() {
  try {
    reader_.start();
  } catch (const std::exception&) {
    status_.last_fault = "DDS reader could not be created";
    status_.fault = true;
    return false;
  }
  return true;
}

const hal::SourceStatus& DdsOperatorSource::poll(double now_s, hal::OperatorInputs& out) noexcept {
  count_ = reader_.latest(cmd_, count_);
  const bool fresh = fresh_.update(count_, now_s);
  status_.frames = reader_.received();
  status_.rejected = reader_.rejected();
  status_.timeouts = fresh_.stale_transitions();
  status_.connected = fresh;
  if (fresh) {
    for (int i = 0; i < static_cast<int>(hal::kOperatorChannels.size()); ++i)
      hal::set_operator_channel(out, i, cmd_[static_cast<size_t>(i)]);
    status_.fault = false;
  } else {
    out = hal::OperatorInputs{};  // neutral, valid false
    if (count_ > 0) {
      status_.fault = true;
      status_.last_fault = "operator command stale (older than deadline_s)";
    }
  }
  return status_;
}

}  // namespace vmsim::dds
