#include "runtime/dds/publish_task.h"

#include <pthread.h>
#include <sched.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <span>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "runtime/dds/poll_window.h"
#include "runtime/dds/topic_types.h"

namespace vmsim::dds {

/// One writer per topic of the table (0: not written).
struct PublishTask::Writers {
  std::array<dds_entity_t, kNumTopics> of{};
  dds_entity_t operator[](Topic t) const noexcept { return of[static_cast<size_t>(t)]; }
};

PublishTask::PublishTask(PublishConfig config) : config_(std::move(config)), samples_(config_) {
  sem_init(&wake_, 0, 0);
}

PublishTask::~PublishTask() {
  finish();
  sem_destroy(&wake_);
}

void PublishTask::connect(const SignalBus& bus) {
  samples_.connect(bus);
  row_.assign(samples_.row_size(), 0.0);
}

void PublishTask::start() {
  ring_ = std::make_unique<SpscRing>(config_.ring_rows, row_.size());
  writers_ = std::make_unique<Writers>();
  samples_.start_clocks();
  samples_.prepare();
  sink_ = [this](Topic t, const void* sample) {
    const dds_entity_t wr = (*writers_)[t];
    if (wr <= 0) return;
    if (dds_write_ts(wr, sample, source_ts_ns_) < 0) {
      write_errors_.fetch_add(1, std::memory_order_relaxed);
    } else {
      written_.fetch_add(1, std::memory_order_relaxed);
    }
  };
  if (!dry_run_) {
    pp_ = Participant::get(config_.domain);
    Participant& pp = *pp_;
    Writers& w = *writers_;
    // A writer for every topic enabled, and the description.
    for (const TopicInfo& t : kTopics) {
      if (samples_.enabled(t.id) || t.id == Topic::kDescription) {
        w.of[static_cast<size_t>(t.id)] = make_writer(pp, t);
      }
    }
    // The static description, once: the transient-local writer keeps it for late joiners.
    samples_.describe([&](Topic t, const void* d) {
      check(dds_write(w[t], d), "DDS write of " + std::string(topic(t).name));
    });
  }
  stop_.store(false);
  thread_ = std::thread([this] {
    background_thread();
    run();
  });
}

void PublishTask::step(TaskIo& io) noexcept {
  if (!loop_thread_known_.load(std::memory_order_relaxed)) {
    loop_thread_ = pthread_self();
    loop_thread_known_.store(true, std::memory_order_release);
  }
  samples_.capture(io, row_);
  if (ring_->push(row_)) {
    queued_.fetch_add(1, std::memory_order_relaxed);
    sem_post(&wake_);  // a futex wake when the thread sleeps: never blocks
  } else {
    dropped_.fetch_add(1, std::memory_order_relaxed);
  }
}

namespace {

std::int64_t monotonic_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

inline void cpu_relax() noexcept {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// The longest the thread sleeps before it looks at stop_ again.
constexpr std::int64_t kStopCheckNs = 100000000;

}  // namespace

void PublishTask::wait_until(std::int64_t mono_ns) noexcept {
  const timespec until{static_cast<time_t>(mono_ns / 1000000000), static_cast<long>(mono_ns % 1000000000)};
  while (sem_clockwait(&wake_, CLOCK_MONOTONIC, &until) != 0 && errno == EINTR) {
  }
}

bool PublishTask::loop_preempts() const noexcept {
  if (!loop_thread_known_.load(std::memory_order_acquire)) return false;
  int policy = SCHED_OTHER;
  sched_param sp{};
  if (pthread_getschedparam(loop_thread_, &policy, &sp) != 0) return false;
  return policy == SCHED_FIFO || policy == SCHED_RR;
}

void PublishTask::run() noexcept {
  // Polling only beside a loop that preempts this thread at once (SCHED_FIFO): beside a
  // SCHED_OTHER loop a polling thread delays the loop's own wake-ups.
  PollWindow window(0);
  bool policy_checked = false;
  const std::int64_t mono0 = samples_.mono0_ns();
  while (true) {
    if (paused_.load() && !stop_.load()) {
      wait_until(monotonic_ns() + kStopCheckNs);
      continue;
    }
    bool polled = false;
    if (ring_->front().empty() && !stop_.load()) {
      const std::int64_t now = monotonic_ns();
      const PollWindow::Window w = window.next();
      if (!w.empty() && now < mono0 + w.begin_ns) {
        // Asleep until the window opens; a row that comes early wakes the thread.
        wait_until(std::min(mono0 + w.begin_ns, now + kStopCheckNs));
        continue;
      }
      if (!w.empty() && now < mono0 + w.end_ns) {
        while (ring_->front().empty() && !stop_.load(std::memory_order_relaxed) &&
               monotonic_ns() < mono0 + w.end_ns) {
          cpu_relax();
        }
        polled = !ring_->front().empty();
      }
      if (ring_->front().empty()) wait_until(now + kStopCheckNs);
    }
    // Every wake-up posted so far is for a row drained below (or drained already).
    while (sem_trywait(&wake_) == 0) {
    }
    if (!policy_checked && loop_thread_known_.load(std::memory_order_acquire)) {
      policy_checked = true;
      polling_ = config_.poll_lead_ns > 0 && loop_preempts();
      if (polling_) window = PollWindow(config_.poll_lead_ns);
    }
    bool first = true;
    for (auto row = ring_->front(); !row.empty() && !paused_.load(); row = ring_->front()) {
      const auto captured_ns = static_cast<std::int64_t>(row[3]);
      handover_.record(monotonic_ns() - mono0 - captured_ns);
      if (first) ++(polled ? rows_polled_ : rows_woken_);
      first = false;
      window.arrived(row[1], captured_ns);
      publish(row);
      ring_->pop();
    }
    if (stop_.load()) break;
  }
}

void PublishTask::publish(std::span<const double> r) noexcept {
  if (dry_run_) {
    written_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  source_ts_ns_ = samples_.realtime0_ns() + static_cast<dds_time_t>(r[2]);
  samples_.build(r, {dropped()}, sink_);
}

void PublishTask::finish() noexcept {
  if (thread_.joinable()) {
    stop_.store(true);
    sem_post(&wake_);
    thread_.join();
  }
  if (writers_) {
    for (dds_entity_t e : writers_->of) {
      if (e > 0) dds_delete(e);
    }
    writers_.reset();
  }
  pp_.reset();
}

void PublishTask::summarize(nlohmann::json& summary) const {
  auto us = [](std::int64_t ns) { return 1e-3 * static_cast<double>(ns); };
  summary["dds"] = {{"rows", queued()},
                    {"dropped_rows", dropped()},
                    {"samples_written", written()},
                    {"write_errors", write_errors()},
                    {"poll_us", us(config_.poll_lead_ns)},
                    {"polling", polling_},
                    {"batches_polled", rows_polled_},
                    {"batches_woken", rows_woken_},
                    {"handover_us",
                     {{"p50", us(handover_.quantile_ns(0.5))},
                      {"p99", us(handover_.quantile_ns(0.99))},
                      {"max", us(handover_.max_ns())}}}};
}

}  // namespace vmsim::dds
