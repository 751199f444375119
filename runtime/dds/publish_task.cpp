#include "runtime/dds/publish_task.h"

#include <time.h>

#include <algorithm>
#include <cerrno>
#include <span>
#include <stdexcept>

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
  samples_.capture(io, row_);
  if (ring_->push(row_)) {
    queued_.fetch_add(1, std::memory_order_relaxed);
    sem_post(&wake_);  // a futex wake when the thread sleeps: never blocks
  } else {
    dropped_.fetch_add(1, std::memory_order_relaxed);
  }
}

void PublishTask::run() noexcept {
  while (true) {
    timespec until{};
    clock_gettime(CLOCK_REALTIME, &until);
    until.tv_nsec += 100000000;  // 100 ms: notice stop_ without a wake-up
    if (until.tv_nsec >= 1000000000) {
      until.tv_sec += 1;
      until.tv_nsec -= 1000000000;
    }
    while (sem_timedwait(&wake_, &until) != 0 && errno == EINTR) {
    }
    for (auto row = ring_->front(); !row.empty() && !paused_.load(); row = ring_->front()) {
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

}  // namespace vmsim::dds
