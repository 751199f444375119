// Cost of the HAL's real-time path per poll (Google Benchmark). The evdev fd path needs a kernel
// with uinput and is only exercised functionally, in the qemu test bed (timing under TCG means
// nothing).
#include <benchmark/benchmark.h>
#include <linux/can.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "hal/can/can_source.h"
#include "hal/evdev/event_state.h"
#include "hal/mapping.h"
#include "hal/replay/replay_source.h"

namespace {

using namespace vmsim::hal;

void BM_MapperWrite4Axes8Buttons(benchmark::State& state) {
  SourceMapping m;
  for (int i = 0; i < 4; ++i) {
    AxisMapping a;
    a.target = static_cast<Channel>(static_cast<int>(Channel::axis0) + i);
    a.min = -1000;
    a.max = 1000;
    a.dead_zone = 0.05;
    a.filter_tau_s = 0.01;
    m.axes.push_back({i, a});
  }
  for (int i = 0; i < 8; ++i) m.buttons.push_back({i, {i, false}});
  Mapper mapper(m);
  OperatorInputs in;
  double t = 0.0, raw = 0.0;
  for (auto _ : state) {
    raw = raw > 900 ? -900 : raw + 1.0;
    mapper.write(
        in, t += 0.0005, [&](std::size_t) { return raw; }, [](std::size_t i) { return i & 1; });
    benchmark::DoNotOptimize(in);
  }
}
BENCHMARK(BM_MapperWrite4Axes8Buttons);

void BM_EventStateFrame(benchmark::State& state) {
  evdev::EventState s({ABS_X, ABS_Y, ABS_Z, ABS_RZ}, {BTN_TRIGGER, BTN_THUMB});
  s.finish_resync();
  input_event ax{}, rep{};
  ax.type = EV_ABS;
  ax.code = ABS_X;
  rep.type = EV_SYN;
  rep.code = SYN_REPORT;
  for (auto _ : state) {
    ax.value++;
    s.on_event(ax);
    benchmark::DoNotOptimize(s.on_event(rep));
  }
}
BENCHMARK(BM_EventStateFrame);

// One BJM frame pending per poll, through a socketpair (the kernel's vcan path is similar: one recv).
void BM_CanSourcePollOneBjmFrame(benchmark::State& state) {
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_NONBLOCK, 0, sv) != 0) {
    state.SkipWithError("socketpair failed");
    return;
  }
  can::CanSourceConfig c;
  c.source_address = 0x33;
  AxisMapping x;
  x.target = Channel::axis0;
  c.mapping.axes = {{0, x}};
  bool opened = false;
  can::CanSource src(c, [&](const char**) {
    if (opened) return -1;
    opened = true;
    return sv[0];
  });
  src.open();
  can_frame f{};
  f.can_id = CAN_EFF_FLAG | can::j1939_id(can::kPgnBjm1, 0x33);
  f.len = 8;
  const auto d = can::encode_bjm(0.5, 0.0, 0);
  std::copy(d.begin(), d.end(), f.data);
  OperatorInputs in;
  double t = 0.0;
  for (auto _ : state) {
    if (::write(sv[1], &f, sizeof f) != static_cast<ssize_t>(sizeof f)) state.SkipWithError("write failed");
    benchmark::DoNotOptimize(src.poll(t += 0.0005, in));
  }
  ::close(sv[1]);
}
BENCHMARK(BM_CanSourcePollOneBjmFrame);

void BM_CanSourcePollNothingPending(benchmark::State& state) {
  int sv[2];
  if (::socketpair(AF_UNIX, SOCK_SEQPACKET | SOCK_NONBLOCK, 0, sv) != 0) return;
  can::CanSourceConfig c;
  AxisMapping x;
  x.target = Channel::axis0;
  c.mapping.axes = {{0, x}};
  can::CanSource src(c, [&](const char**) { return sv[0]; });
  src.open();
  OperatorInputs in;
  double t = 0.0;
  for (auto _ : state) benchmark::DoNotOptimize(src.poll(t += 0.0005, in));
  ::close(sv[1]);
}
BENCHMARK(BM_CanSourcePollNothingPending);

void BM_ReplayPoll(benchmark::State& state) {
  const std::string path = "/tmp/vmsim_hal_bench_" + std::to_string(::getpid()) + ".csv";
  {
    std::ofstream f(path);
    f << "t [s],steering_wheel_angle_rad [rad],axis0 [1],axis1 [1],buttons [1]\n";
    for (int i = 0; i < 20000; ++i)
      f << i * 0.01 << "," << (i % 100) * 0.01 << ",0.1,0.2," << (i % 4) << "\n";
  }
  replay::ReplaySource src({.name = "r", .path = path, .loop = true});
  std::remove(path.c_str());
  src.open();
  OperatorInputs in;
  double t = 0.0;
  for (auto _ : state) benchmark::DoNotOptimize(src.poll(t += 0.0005, in));
}
BENCHMARK(BM_ReplayPoll);

}  // namespace

BENCHMARK_MAIN();
