#include "hal/evdev/evdev_source.h"

#include <dirent.h>
#include <fcntl.h>
#include <libevdev/libevdev.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <stdexcept>

#include "hal/feedback.h"

namespace vmsim::hal::evdev {

namespace {

constexpr int kMaxEventsPerPoll = 4096;  // bounds one poll under an event flood

std::mutex g_path_mutex;  // guards Device paths shown by device_path() (non-RT only)

bool write_event(int fd, std::uint16_t type, std::uint16_t code, std::int32_t value) noexcept {
  input_event ev{};
  ev.type = type;
  ev.code = code;
  ev.value = value;
  return ::write(fd, &ev, sizeof ev) == static_cast<ssize_t>(sizeof ev);
}

}  // namespace

struct EvdevSource::Device {
  int fd = -1;
  libevdev* dev = nullptr;
  std::string path;
  std::vector<std::array<double, 4>> calibration;  // per mapped axis: min, center, max, dead zone
  bool ff_ok = false;
  bool has_gain = false;
  bool has_autocenter = false;
  bool has_rumble = false;
  int ff_id = -1;
  int rumble_id = -1;
  std::int32_t last_level = INT_MIN;
  std::uint32_t last_centring = UINT_MAX;
  std::uint32_t last_rumble = 0;
  bool playing = false;
};

int event_code_from_name(int type, const std::string& name) {
  if (name.empty()) return -1;
  const int c = libevdev_event_code_from_name(static_cast<unsigned>(type), name.c_str());
  if (c >= 0) return c;
  char* end = nullptr;
  const long v = std::strtol(name.c_str(), &end, 0);
  if (end == name.c_str() || *end != '\0' || v < 0) return -1;
  const int max = libevdev_event_type_get_max(static_cast<unsigned>(type));
  return v <= max ? static_cast<int>(v) : -1;
}

const char* event_code_name(int type, int code) noexcept {
  const char* n = libevdev_event_code_get_name(static_cast<unsigned>(type), static_cast<unsigned>(code));
  return n != nullptr ? n : "?";
}

namespace {
std::vector<int> codes_of_axes(const SourceMapping& m) {
  std::vector<int> v;
  for (const auto& a : m.axes) v.push_back(a.source);
  return v;
}
std::vector<int> codes_of_buttons(const SourceMapping& m) {
  std::vector<int> v;
  for (const auto& b : m.buttons) v.push_back(b.source);
  return v;
}
}  // namespace

EvdevSource::EvdevSource(EvdevSourceConfig config)
    : config_(std::move(config)),
      mapper_(config_.mapping),
      state_(codes_of_axes(config_.mapping), codes_of_buttons(config_.mapping)) {
  const auto fail = [&](const std::string& what) {
    throw std::invalid_argument("evdev source '" + config_.name + "': " + what);
  };
  const auto& m = config_.match;
  if (m.path.empty() && m.name.empty() && m.vendor < 0 && m.product < 0)
    fail("no device given (path, name, vendor or product)");
  if (!(config_.reopen_interval_s > 0.0)) fail("reopen_interval_s must be > 0");
  if (config_.timeout_s < 0.0) fail("timeout_s must be >= 0");
  if (config_.ff.enabled && !(config_.ff.update_hz > 0.0 && config_.ff.update_hz <= 2000.0))
    fail("force_feedback update_hz must be in (0, 2000]");
  const auto a = codes_of_axes(config_.mapping), b = codes_of_buttons(config_.mapping);
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = i + 1; j < a.size(); ++j)
      if (a[i] == a[j]) fail(std::string("axis ") + event_code_name(EV_ABS, a[i]) + " is mapped twice");
  for (std::size_t i = 0; i < b.size(); ++i)
    for (std::size_t j = i + 1; j < b.size(); ++j)
      if (b[i] == b[j]) fail(std::string("button ") + event_code_name(EV_KEY, b[i]) + " is mapped twice");
}

EvdevSource::~EvdevSource() { close(); }

EvdevSource::Device* EvdevSource::find_and_open(const char** why) {
  std::vector<std::string> candidates;
  if (!config_.match.path.empty()) {
    candidates.push_back(config_.match.path);
  } else if (DIR* dir = ::opendir("/dev/input")) {
    while (const dirent* e = ::readdir(dir)) {
      if (std::strncmp(e->d_name, "event", 5) == 0)
        candidates.push_back(std::string("/dev/input/") + e->d_name);
    }
    ::closedir(dir);
    std::sort(candidates.begin(), candidates.end());
  }
  *why = "no matching input device";
  for (const auto& path : candidates) {
    bool writable = true;
    int fd = ::open(path.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0 && errno == EACCES) {
      writable = false;
      fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    }
    if (fd < 0) {
      if (errno == EACCES) *why = "permission denied on /dev/input/event* (see docs/hal.md, rig set-up)";
      continue;
    }
    libevdev* dev = nullptr;
    if (libevdev_new_from_fd(fd, &dev) != 0) {
      ::close(fd);
      continue;
    }
    const auto& m = config_.match;
    const char* name = libevdev_get_name(dev);
    const bool match = (m.name.empty() || (name != nullptr && m.name == name)) &&
                       (m.vendor < 0 || libevdev_get_id_vendor(dev) == m.vendor) &&
                       (m.product < 0 || libevdev_get_id_product(dev) == m.product);
    const auto reject = [&](const char* reason) {
      *why = reason;
      libevdev_free(dev);
      ::close(fd);
    };
    if (!match) {
      reject(config_.match.path.empty() ? "no matching input device"
                                        : "the device at path does not match name/vendor/product");
      continue;
    }
    bool codes_ok = true;
    for (const auto& a : config_.mapping.axes)
      codes_ok = codes_ok && libevdev_has_event_code(dev, EV_ABS, static_cast<unsigned>(a.source));
    for (const auto& b : config_.mapping.buttons)
      codes_ok = codes_ok && libevdev_has_event_code(dev, EV_KEY, static_cast<unsigned>(b.source));
    if (!codes_ok) {
      reject("the matching device lacks an axis or button that the mapping uses");
      continue;
    }
    libevdev_set_clock_id(dev, CLOCK_MONOTONIC);
    if (config_.grab && libevdev_grab(dev, LIBEVDEV_GRAB) != 0) {
      reject("cannot grab the device (another program holds it exclusively)");
      continue;
    }
    auto* d = new Device;
    d->fd = fd;
    d->dev = dev;
    d->path = path;
    for (const auto& a : config_.mapping.axes) {
      const input_absinfo* ai = libevdev_get_abs_info(dev, static_cast<unsigned>(a.source));
      d->calibration.push_back(axis_calibration(a.map, *ai));
    }
    if (config_.ff.enabled) {
      if (!libevdev_has_event_code(dev, EV_FF, FF_CONSTANT)) {
        ff_error_.store("the device has no FF_CONSTANT force feedback");
      } else if (!writable) {
        ff_error_.store("opened read-only (permissions): no force feedback");
      } else {
        d->ff_ok = true;
        d->has_gain = libevdev_has_event_code(dev, EV_FF, FF_GAIN);
        d->has_autocenter = libevdev_has_event_code(dev, EV_FF, FF_AUTOCENTER);
        d->has_rumble = libevdev_has_event_code(dev, EV_FF, FF_RUMBLE);
        if (d->has_gain)
          write_event(fd, EV_FF, FF_GAIN, static_cast<std::int32_t>(ff_magnitude(config_.ff.gain)));
      }
    }
    *why = "";
    return d;
  }
  return nullptr;
}

void EvdevSource::destroy(Device* d) noexcept {
  if (d == nullptr) return;
  if (d->ff_id >= 0) ::ioctl(d->fd, EVIOCRMFF, d->ff_id);  // stops the force; ENODEV when unplugged
  if (d->rumble_id >= 0) ::ioctl(d->fd, EVIOCRMFF, d->rumble_id);
  libevdev_free(d->dev);
  ::close(d->fd);
  delete d;
}

void EvdevSource::service_ff(Device& d) {
  const std::int32_t level = want_level_.load(std::memory_order_relaxed);
  if (level != d.last_level) {
    ff_effect e{};
    e.type = FF_CONSTANT;
    e.id = static_cast<std::int16_t>(d.ff_id);
    e.direction = constant_force(0.0, config_.ff.invert).direction;
    e.u.constant.level = static_cast<std::int16_t>(level);
    e.replay.length = 0;  // infinite: updated in place with the same id
    if (::ioctl(d.fd, EVIOCSFF, &e) < 0) {
      ff_error_.store("EVIOCSFF (upload of the constant force) failed");
    } else {
      d.ff_id = e.id;
      d.last_level = level;
      ff_uploads_.fetch_add(1, std::memory_order_relaxed);
      if (!d.playing && write_event(d.fd, EV_FF, static_cast<std::uint16_t>(d.ff_id), 1)) d.playing = true;
    }
  }
  const std::uint32_t centring = want_centring_.load(std::memory_order_relaxed);
  if (d.has_autocenter && centring != d.last_centring) {
    if (write_event(d.fd, EV_FF, FF_AUTOCENTER, static_cast<std::int32_t>(centring)))
      d.last_centring = centring;
  }
  const std::uint32_t rumble = want_rumble_.load(std::memory_order_relaxed);
  if (d.has_rumble && rumble != d.last_rumble) {
    ff_effect e{};
    e.type = FF_RUMBLE;
    e.id = static_cast<std::int16_t>(d.rumble_id);
    e.u.rumble.strong_magnitude = static_cast<std::uint16_t>(rumble);
    e.u.rumble.weak_magnitude = static_cast<std::uint16_t>(rumble);
    if (::ioctl(d.fd, EVIOCSFF, &e) == 0) {
      const bool start = d.rumble_id < 0;
      d.rumble_id = e.id;
      d.last_rumble = rumble;
      if (start) write_event(d.fd, EV_FF, static_cast<std::uint16_t>(d.rumble_id), 1);
    }
  }
}

void EvdevSource::helper_loop() {
  using clock = std::chrono::steady_clock;
  const auto period = std::chrono::duration<double>(config_.ff.enabled ? 1.0 / config_.ff.update_hz : 0.02);
  auto next_scan = clock::now();
  while (!stop_.load(std::memory_order_acquire)) {
    if (Device* d = dead_.exchange(nullptr, std::memory_order_acq_rel)) {
      {
        std::lock_guard<std::mutex> lock(g_path_mutex);
        if (d == current_) current_ = nullptr;
        destroy(d);
      }
      next_scan = clock::now() + std::chrono::duration_cast<clock::duration>(
                                     std::chrono::duration<double>(config_.reopen_interval_s));
    }
    if (current_ == nullptr && clock::now() >= next_scan) {
      const char* why = "";
      Device* d = find_and_open(&why);
      if (d != nullptr) {
        {
          std::lock_guard<std::mutex> lock(g_path_mutex);
          current_ = d;
        }
        fresh_.store(d, std::memory_order_release);
      } else {
        open_error_.store(why);
        next_scan = clock::now() + std::chrono::duration_cast<clock::duration>(
                                       std::chrono::duration<double>(config_.reopen_interval_s));
      }
    }
    if (current_ != nullptr && current_->ff_ok) service_ff(*current_);
    std::this_thread::sleep_for(period);
  }
}

bool EvdevSource::open() {
  if (helper_.joinable()) return active_ != nullptr || fresh_.load() != nullptr;
  const char* why = "";
  Device* d = find_and_open(&why);
  if (d != nullptr) {
    current_ = d;
    fresh_.store(d, std::memory_order_release);
  } else {
    status_.fault = true;
    status_.last_fault = why;
  }
  stop_.store(false);
  helper_ = std::thread([this] { helper_loop(); });
  return d != nullptr;
}

void EvdevSource::close() noexcept {
  stop_.store(true, std::memory_order_release);
  if (helper_.joinable()) helper_.join();
  Device* fresh = fresh_.exchange(nullptr);
  Device* dead = dead_.exchange(nullptr);
  // current_ is one of active_, fresh or already dead; destroy each device exactly once.
  Device* all[4] = {active_, fresh, dead, current_};
  for (int i = 0; i < 4; ++i) {
    bool dup = false;
    for (int j = 0; j < i; ++j) dup = dup || all[j] == all[i];
    if (!dup) destroy(all[i]);
  }
  active_ = current_ = nullptr;
  state_.reset();
  status_.connected = false;
}

std::string EvdevSource::device_path() const {
  std::lock_guard<std::mutex> lock(g_path_mutex);
  return current_ != nullptr ? current_->path : std::string();
}

void EvdevSource::take_up(Device* d, double now_s) noexcept {
  active_ = d;
  for (std::size_t i = 0; i < d->calibration.size(); ++i) {
    const auto& c = d->calibration[i];
    mapper_.set_calibration(i, c[0], c[1], c[2], c[3]);
  }
  state_.reset();
  for (const auto& a : config_.mapping.axes)
    state_.set_abs(a.source, libevdev_get_event_value(d->dev, EV_ABS, static_cast<unsigned>(a.source)));
  for (const auto& b : config_.mapping.buttons)
    state_.set_key(b.source, libevdev_get_event_value(d->dev, EV_KEY, static_cast<unsigned>(b.source)) != 0);
  state_.finish_resync();
  if (ever_connected_) ++status_.reconnects;
  ever_connected_ = true;
  status_.connected = true;
  status_.fault = false;
  last_event_s_ = now_s;
  timed_out_ = false;
}

void EvdevSource::lose(const char* why) noexcept {
  dead_.store(active_, std::memory_order_release);
  active_ = nullptr;
  state_.reset();
  status_.connected = false;
  status_.fault = true;
  status_.last_fault = why;
}

const SourceStatus& EvdevSource::poll(double now_s, OperatorInputs& out) noexcept {
  if (Device* d = fresh_.exchange(nullptr, std::memory_order_acq_rel)) take_up(d, now_s);
  if (active_ != nullptr) {
    for (int i = 0; i < kMaxEventsPerPoll; ++i) {
      input_event ev;
      int rc = libevdev_next_event(active_->dev, LIBEVDEV_READ_FLAG_NORMAL, &ev);
      if (rc == LIBEVDEV_READ_STATUS_SUCCESS) {
        if (state_.on_event(ev) == EventState::Result::frame) {
          ++status_.frames;
          last_event_s_ = now_s;
        }
        continue;
      }
      if (rc == LIBEVDEV_READ_STATUS_SYNC) {
        // Events were lost: libevdev has re-read the device; take its full state, not the deltas.
        ++status_.resyncs;
        state_.on_event(ev);
        while (libevdev_next_event(active_->dev, LIBEVDEV_READ_FLAG_SYNC, &ev) == LIBEVDEV_READ_STATUS_SYNC) {
        }
        for (const auto& a : config_.mapping.axes)
          state_.set_abs(a.source,
                         libevdev_get_event_value(active_->dev, EV_ABS, static_cast<unsigned>(a.source)));
        for (const auto& b : config_.mapping.buttons)
          state_.set_key(
              b.source, libevdev_get_event_value(active_->dev, EV_KEY, static_cast<unsigned>(b.source)) != 0);
        state_.finish_resync();
        last_event_s_ = now_s;
        continue;
      }
      if (rc == -EAGAIN) break;
      lose(rc == -ENODEV ? "input device unplugged (ENODEV)" : "evdev read error");
      break;
    }
  } else if (!ever_connected_ && !status_.fault) {
    status_.fault = true;
    status_.last_fault = open_error_.load(std::memory_order_relaxed);
  }

  if (active_ != nullptr && config_.timeout_s > 0.0 && now_s - last_event_s_ > config_.timeout_s) {
    if (!timed_out_) {
      ++status_.timeouts;
      timed_out_ = true;
      status_.fault = true;
      status_.last_fault = "evdev timeout: no events within timeout_s";
    }
  } else if (active_ != nullptr && timed_out_) {
    timed_out_ = false;
    status_.fault = false;
  }

  if (active_ != nullptr && state_.has_state() && !timed_out_) {
    mapper_.write(
        out, now_s, [this](std::size_t i) { return static_cast<double>(state_.abs_value(i)); },
        [this](std::size_t i) { return state_.key_pressed(i); });
    out.valid = true;
  } else {
    mapper_.neutral(out);
    out.valid = false;
  }
  return status_;
}

void EvdevSource::apply_feedback(const OperatorFeedback& fb) noexcept {
  want_level_.store(constant_force(fb.steering_torque, false).level, std::memory_order_relaxed);
  want_centring_.store(ff_magnitude(fb.centring_gain), std::memory_order_relaxed);
  want_rumble_.store(ff_magnitude(fb.rumble), std::memory_order_relaxed);
}

}  // namespace vmsim::hal::evdev
