#include "hal/cli/devices_command.h"

#include <fcntl.h>
#include <libevdev/libevdev.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstring>
#include <exception>
#include <memory>
#include <thread>
#include <vector>

#include "hal/evdev/device_list.h"
#include "hal/evdev/evdev_source.h"
#include "hal/mapping.h"
#include "hal/rig/rig.h"

namespace vmsim::hal {

namespace {

constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

std::atomic<bool> g_interrupted{false};
void on_sigint(int) { g_interrupted.store(true); }

double monotonic_s() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

const char* channel_label(int c) {
  static const char* const names[kNumChannels] = {"steer[rad]", "throttle", "brake", "clutch",
                                                  "axis0",      "axis1",    "axis2", "axis3",
                                                  "axis4",      "axis5",    "axis6", "axis7"};
  return names[c];
}

int list(const DevicesOptions& o, std::FILE* out) {
  const auto devs = evdev::list_input_devices(o.input_dir);
  std::fprintf(out, "Input devices (%s): %zu\n", o.input_dir.c_str(), devs.size());
  for (const auto& d : devs) {
    if (!d.error.empty()) {
      std::fprintf(out, "\n%s: cannot open: %s\n", d.path.c_str(), d.error.c_str());
      continue;
    }
    std::fprintf(out, "\n%s: \"%s\"  vendor 0x%04x product 0x%04x bus 0x%02x%s\n", d.path.c_str(),
                 d.name.c_str(), d.vendor, d.product, d.bustype,
                 d.writable ? "" : "  (read-only: no force feedback)");
    for (const auto& a : d.axes) {
      std::fprintf(out, "  %-14s value %7d  range %7d..%-7d  flat %5d  fuzz %4d  resolution %d\n",
                   a.name.c_str(), a.value, a.minimum, a.maximum, a.flat, a.fuzz, a.resolution);
    }
    if (!d.keys.empty()) {
      std::fprintf(out, "  %zu buttons/keys:", d.keys.size());
      for (std::size_t i = 0; i < d.keys.size() && i < 24; ++i) std::fprintf(out, " %s", d.keys[i].c_str());
      std::fprintf(out, "%s\n", d.keys.size() > 24 ? " ..." : "");
    }
    if (d.ff.empty()) {
      std::fprintf(out, "  force feedback: none\n");
    } else {
      std::fprintf(out, "  force feedback (%d effects):", d.ff_effects_max);
      for (const auto& f : d.ff) std::fprintf(out, " %s", f.c_str());
      std::fprintf(out, "\n");
    }
  }
  const auto cans = evdev::list_can_interfaces();
  std::fprintf(out, "\nCAN interfaces: %zu\n", cans.size());
  for (const auto& c : cans) {
    std::fprintf(out, "  %-8s mtu %2d (%s)  %s\n", c.name.c_str(), c.mtu,
                 c.mtu >= 72 ? "CAN FD" : "classic CAN", c.operstate.c_str());
  }
  return 0;
}

int monitor_rig(const DevicesOptions& o, std::FILE* out) {
  const RigConfig cfg = load_rig_config(o.rig);
  auto rig = make_rig(cfg);
  rig->open();
  const ChannelSet set = rig->channels();
  const double t0 = monotonic_s();
  const double period = 1.0 / o.rate_hz;
  OperatorInputs in;
  while (!g_interrupted.load()) {
    const double now = monotonic_s();
    rig->poll(now, in);
    std::fprintf(out, "%8.2f s", now - t0);
    for (int c = 0; c < kNumChannels; ++c) {
      if (set.has(static_cast<Channel>(c))) {
        std::fprintf(out, "  %s %+.3f", channel_label(c), channel_ref(in, static_cast<Channel>(c)));
      }
    }
    if (set.buttons) std::fprintf(out, "  buttons 0x%08x", in.buttons);
    std::fprintf(out, "  %s", in.valid ? "valid" : "NOT VALID");
    for (std::size_t i = 0; i < rig->size(); ++i) {
      const SourceStatus& st = rig->source(i).status();
      std::fprintf(out, " | %.*s: %s", static_cast<int>(rig->source(i).name().size()),
                   rig->source(i).name().data(),
                   st.fault ? st.last_fault : (st.connected ? "ok" : "not connected"));
    }
    std::fprintf(out, "\n");
    std::fflush(out);
    if (o.duration_s > 0.0 && now - t0 >= o.duration_s) break;
    std::this_thread::sleep_for(std::chrono::duration<double>(period));
  }
  rig->close();
  const SourceStatus& st = rig->status();
  std::fprintf(
      out, "frames %llu, rejected %llu, timeouts %llu, reconnects %llu, error frames %llu, resyncs %llu\n",
      static_cast<unsigned long long>(st.frames), static_cast<unsigned long long>(st.rejected),
      static_cast<unsigned long long>(st.timeouts), static_cast<unsigned long long>(st.reconnects),
      static_cast<unsigned long long>(st.error_frames), static_cast<unsigned long long>(st.resyncs));
  return 0;
}

int monitor_device(const DevicesOptions& o, std::FILE* out, std::FILE* err) {
  const int fd = ::open(o.device.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
  libevdev* dev = nullptr;
  if (fd < 0 || libevdev_new_from_fd(fd, &dev) != 0) {
    std::fprintf(err, "vmsim devices monitor: cannot open %s as an input device\n", o.device.c_str());
    if (fd >= 0) ::close(fd);
    return kExitFailure;
  }
  struct Axis {
    unsigned code;
    int lo, hi;
    const input_absinfo* info;
  };
  std::vector<Axis> axes;
  for (unsigned c = 0; c <= ABS_MAX; ++c) {
    if (!libevdev_has_event_code(dev, EV_ABS, c)) continue;
    const int v = libevdev_get_event_value(dev, EV_ABS, c);
    axes.push_back({c, v, v, libevdev_get_abs_info(dev, c)});
  }
  std::fprintf(out, "%s: \"%s\" — move every axis to both end stops; Ctrl-C ends\n", o.device.c_str(),
               libevdev_get_name(dev));
  const double t0 = monotonic_s();
  int rc = 0;
  while (!g_interrupted.load()) {
    input_event ev;
    while ((rc = libevdev_next_event(dev, LIBEVDEV_READ_FLAG_NORMAL, &ev)) >= 0) {
      if (rc == LIBEVDEV_READ_STATUS_SYNC) {
        while (libevdev_next_event(dev, LIBEVDEV_READ_FLAG_SYNC, &ev) == LIBEVDEV_READ_STATUS_SYNC) {
        }
      }
    }
    if (rc != -EAGAIN) {
      std::fprintf(err, "\nvmsim devices monitor: the device went away (%s)\n", std::strerror(-rc));
      break;
    }
    const double now = monotonic_s();
    std::fprintf(out, "%8.2f s", now - t0);
    for (auto& a : axes) {
      const int v = libevdev_get_event_value(dev, EV_ABS, a.code);
      a.lo = std::min(a.lo, v);
      a.hi = std::max(a.hi, v);
      AxisMapping m;
      m.min = a.info->minimum;
      m.max = a.info->maximum;
      m.center = (m.min + m.max) / 2.0;
      std::fprintf(out, "  %s %d (%+.3f)", libevdev_event_code_get_name(EV_ABS, a.code), v, normalise(m, v));
    }
    for (unsigned c = BTN_MISC; c <= KEY_MAX; ++c) {
      if (libevdev_has_event_code(dev, EV_KEY, c) && libevdev_get_event_value(dev, EV_KEY, c))
        std::fprintf(out, "  %s", libevdev_event_code_get_name(EV_KEY, c));
    }
    std::fprintf(out, "\n");
    std::fflush(out);
    if (o.duration_s > 0.0 && now - t0 >= o.duration_s) break;
    std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / o.rate_hz));
  }
  std::fprintf(out, "\nObserved ranges, as rig-config calibration (check the centres by hand):\n");
  for (const auto& a : axes) {
    std::fprintf(out, "  - {code: %s, to: ?, min: %d, center: %g, max: %d}\n",
                 libevdev_event_code_get_name(EV_ABS, a.code), a.lo, (a.lo + a.hi) / 2.0, a.hi);
  }
  libevdev_free(dev);
  ::close(fd);
  return rc == -EAGAIN || g_interrupted.load() ? 0 : kExitFailure;
}

int ff_test(const DevicesOptions& o, std::FILE* out, std::FILE* err) {
  evdev::EvdevSourceConfig c;
  c.name = "ff-test";
  c.match.path = o.device;
  c.ff.enabled = true;
  evdev::EvdevSource src(c);
  if (!src.open()) {
    std::fprintf(err, "vmsim devices ff-test: %s: %s\n", o.device.c_str(), src.status().last_fault);
    return kExitFailure;
  }
  OperatorInputs in;
  OperatorFeedback fb;
  fb.steering_torque = o.torque;
  const double t0 = monotonic_s(), len = o.duration_s > 0.0 ? o.duration_s : 1.0;
  std::fprintf(out, "constant force %+.2f for %.1f s: the wheel should turn %s.\n", o.torque, len,
               o.torque >= 0 ? "LEFT" : "RIGHT");
  while (monotonic_s() - t0 < len && !g_interrupted.load()) {
    src.poll(monotonic_s(), in);
    src.apply_feedback(fb);
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  src.apply_feedback(OperatorFeedback{});
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  const char* e = src.ff_error();
  src.close();
  if (*e != '\0') {
    std::fprintf(err, "vmsim devices ff-test: %s\n", e);
    return kExitFailure;
  }
  std::fprintf(
      out, "%llu uploads. If it turned the other way, set force_feedback.invert: true in the rig config.\n",
      static_cast<unsigned long long>(src.ff_uploads()));
  return 0;
}

}  // namespace

int run_devices(const DevicesOptions& o, std::FILE* out, std::FILE* err) {
  g_interrupted.store(false);
  auto old = std::signal(SIGINT, on_sigint);
  int rc = 0;
  try {
    if (o.action == "list") {
      rc = list(o, out);
    } else if (o.action == "check") {
      const RigConfig cfg = load_rig_config(o.rig);
      auto rig = make_rig(cfg);  // also loads replay logs and checks channel ownership
      std::fprintf(out, "%s: %zu sources, valid\n", o.rig.c_str(), cfg.sources.size());
    } else if (o.action == "monitor") {
      rc = !o.rig.empty() ? monitor_rig(o, out) : monitor_device(o, out, err);
    } else if (o.action == "ff-test") {
      rc = ff_test(o, out, err);
    } else {
      std::fprintf(err, "vmsim devices: unknown action '%s'\n", o.action.c_str());
      rc = kExitUsage;
    }
  } catch (const std::exception& e) {
    std::fprintf(err, "vmsim devices %s: %s\n", o.action.c_str(), e.what());
    rc = kExitUsage;
  }
  std::signal(SIGINT, old);
  return rc;
}

void add_devices_command(CLI::App& app) {
  auto opts = std::make_shared<DevicesOptions>();
  auto* dev = app.add_subcommand(
      "devices", "operator input devices at the rig: list, check a rig config, monitor, ff-test");
  dev->require_subcommand(0, 1);
  const auto run = [opts](const std::string& action) {
    opts->action = action;
    const int rc = run_devices(*opts, stdout, stderr);
    if (rc != 0) throw CLI::RuntimeError(rc);
  };
  auto* lst =
      dev->add_subcommand("list", "input devices with axes, buttons and force feedback; CAN interfaces");
  lst->callback([run] { run("list"); });
  auto* chk = dev->add_subcommand("check", "validate a rig config");
  chk->add_option("rig", opts->rig, "rig config (YAML)")->required()->check(CLI::ExistingFile);
  chk->callback([run] { run("check"); });
  auto* mon = dev->add_subcommand("monitor",
                                  "live values: of a rig config's sources (--rig) or one device (--device)");
  auto* rig_opt = mon->add_option("--rig", opts->rig, "rig config (YAML)")->check(CLI::ExistingFile);
  auto* dev_opt =
      mon->add_option("--device", opts->device, "input device, /dev/input/eventN")->check(CLI::ExistingPath);
  rig_opt->excludes(dev_opt);
  mon->add_option("--duration", opts->duration_s, "seconds, 0: until Ctrl-C")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  mon->add_option("--rate", opts->rate_hz, "lines per second")
      ->check(CLI::Range(0.1, 1000.0))
      ->capture_default_str();
  mon->callback([run, opts] {
    if (opts->rig.empty() && opts->device.empty()) throw CLI::RequiredError("--rig or --device");
    run("monitor");
  });
  auto* ff = dev->add_subcommand("ff-test", "apply a short constant force to check the wheel's direction");
  ff->add_option("--device", opts->device, "input device, /dev/input/eventN")
      ->required()
      ->check(CLI::ExistingPath);
  ff->add_option("--torque", opts->torque, "normalised force, -1..1, + turns left")
      ->check(CLI::Range(-1.0, 1.0))
      ->capture_default_str();
  ff->add_option("--duration", opts->duration_s, "seconds (default 1)")->check(CLI::Range(0.0, 60.0));
  ff->callback([run] { run("ff-test"); });
  dev->add_option("--input-dir", opts->input_dir, "where the event devices are")->capture_default_str();
  dev->callback([dev, run] {
    if (dev->get_subcommands().empty()) run("list");
  });
}

}  // namespace vmsim::hal
