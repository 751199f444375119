#include "uinput_device.h"

#include <dirent.h>
#include <fcntl.h>
#include <poll.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace vmsim::test {

namespace {
void check(int rc, const char* what) {
  if (rc < 0) throw std::runtime_error(std::string("uinput: ") + what + ": " + std::strerror(errno));
}
}  // namespace

UinputDevice::UinputDevice(std::string name, std::vector<AbsAxis> axes, std::vector<int> keys,
                           bool force_feedback, int vendor, int product)
    : name_(std::move(name)),
      axes_(std::move(axes)),
      keys_(std::move(keys)),
      ff_(force_feedback),
      vendor_(vendor),
      product_(product) {
  create();
}

UinputDevice::~UinputDevice() { destroy(); }

void UinputDevice::create() {
  if (fd_ >= 0) return;
  fd_ = ::open("/dev/uinput", O_RDWR | O_NONBLOCK | O_CLOEXEC);
  check(fd_, "open /dev/uinput");
  if (!axes_.empty()) check(::ioctl(fd_, UI_SET_EVBIT, EV_ABS), "UI_SET_EVBIT EV_ABS");
  for (const auto& a : axes_) {
    check(::ioctl(fd_, UI_SET_ABSBIT, a.code), "UI_SET_ABSBIT");
    uinput_abs_setup s{};
    s.code = static_cast<__u16>(a.code);
    s.absinfo.minimum = a.minimum;
    s.absinfo.maximum = a.maximum;
    s.absinfo.flat = a.flat;
    s.absinfo.value = a.value;
    check(::ioctl(fd_, UI_ABS_SETUP, &s), "UI_ABS_SETUP");
  }
  if (!keys_.empty()) check(::ioctl(fd_, UI_SET_EVBIT, EV_KEY), "UI_SET_EVBIT EV_KEY");
  for (int k : keys_) check(::ioctl(fd_, UI_SET_KEYBIT, k), "UI_SET_KEYBIT");
  if (ff_) {
    check(::ioctl(fd_, UI_SET_EVBIT, EV_FF), "UI_SET_EVBIT EV_FF");
    for (int f : {FF_CONSTANT, FF_GAIN, FF_AUTOCENTER}) check(::ioctl(fd_, UI_SET_FFBIT, f), "UI_SET_FFBIT");
  }
  uinput_setup setup{};
  setup.id.bustype = BUS_USB;
  setup.id.vendor = static_cast<__u16>(vendor_);
  setup.id.product = static_cast<__u16>(product_);
  std::strncpy(setup.name, name_.c_str(), UINPUT_MAX_NAME_SIZE - 1);
  setup.ff_effects_max = ff_ ? 16 : 0;  // the kernel refuses EV_FF with 0
  check(::ioctl(fd_, UI_DEV_SETUP, &setup), "UI_DEV_SETUP");
  check(::ioctl(fd_, UI_DEV_CREATE), "UI_DEV_CREATE");
  if (ff_) {
    stop_ = false;
    thread_ = std::thread([this] { service(); });
  }
}

void UinputDevice::destroy() {
  if (fd_ < 0) return;
  stop_ = true;
  if (thread_.joinable()) thread_.join();
  ::ioctl(fd_, UI_DEV_DESTROY);
  ::close(fd_);
  fd_ = -1;
}

void UinputDevice::emit(int type, int code, int value) {
  input_event ev{};
  ev.type = static_cast<__u16>(type);
  ev.code = static_cast<__u16>(code);
  ev.value = value;
  if (::write(fd_, &ev, sizeof ev) != static_cast<ssize_t>(sizeof ev))
    throw std::runtime_error(std::string("uinput: write: ") + std::strerror(errno));
}

std::string UinputDevice::event_path() const {
  char sys[64] = {};
  if (::ioctl(fd_, UI_GET_SYSNAME(sizeof sys), sys) < 0) return "";
  const std::string dir = std::string("/sys/devices/virtual/input/") + sys;
  DIR* d = ::opendir(dir.c_str());
  std::string path;
  if (d == nullptr) return path;
  while (const dirent* e = ::readdir(d)) {
    if (std::strncmp(e->d_name, "event", 5) == 0) path = std::string("/dev/input/") + e->d_name;
  }
  ::closedir(d);
  return path;
}

std::vector<UinputDevice::Upload> UinputDevice::uploads() {
  std::lock_guard<std::mutex> lock(mutex_);
  return uploads_;
}

std::vector<UinputDevice::FfEvent> UinputDevice::ff_events() {
  std::lock_guard<std::mutex> lock(mutex_);
  return ff_events_;
}

void UinputDevice::service() {
  while (!stop_) {
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, 10) <= 0) continue;
    input_event ev;
    while (::read(fd_, &ev, sizeof ev) == static_cast<ssize_t>(sizeof ev)) {
      if (ev.type == EV_UINPUT && ev.code == UI_FF_UPLOAD) {
        uinput_ff_upload up{};
        up.request_id = static_cast<__u32>(ev.value);
        if (::ioctl(fd_, UI_BEGIN_FF_UPLOAD, &up) == 0) {
          {
            std::lock_guard<std::mutex> lock(mutex_);
            uploads_.push_back({up.effect});
          }
          up.retval = 0;
          ::ioctl(fd_, UI_END_FF_UPLOAD, &up);
        }
      } else if (ev.type == EV_UINPUT && ev.code == UI_FF_ERASE) {
        uinput_ff_erase er{};
        er.request_id = static_cast<__u32>(ev.value);
        if (::ioctl(fd_, UI_BEGIN_FF_ERASE, &er) == 0) {
          ++erases_;
          er.retval = 0;
          ::ioctl(fd_, UI_END_FF_ERASE, &er);
        }
      } else if (ev.type == EV_FF) {
        std::lock_guard<std::mutex> lock(mutex_);
        ff_events_.push_back({ev.code, ev.value});
      }
    }
  }
}

}  // namespace vmsim::test
