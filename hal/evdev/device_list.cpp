#include "hal/evdev/device_list.h"

#include <dirent.h>
#include <fcntl.h>
#include <libevdev/libevdev.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>

namespace vmsim::hal::evdev {

namespace {
std::string read_line(const std::string& path) {
  std::ifstream in(path);
  std::string s;
  std::getline(in, s);
  return s;
}
}  // namespace

std::vector<InputDeviceInfo> list_input_devices(const std::string& dir) {
  std::vector<InputDeviceInfo> out;
  DIR* d = ::opendir(dir.c_str());
  if (d == nullptr) return out;
  std::vector<std::string> paths;
  while (const dirent* e = ::readdir(d)) {
    if (std::strncmp(e->d_name, "event", 5) == 0) paths.push_back(dir + "/" + e->d_name);
  }
  ::closedir(d);
  std::sort(paths.begin(), paths.end(), [](const std::string& a, const std::string& b) {
    return a.size() != b.size() ? a.size() < b.size() : a < b;  // event2 before event10
  });
  for (const auto& path : paths) {
    InputDeviceInfo info;
    info.path = path;
    int fd = ::open(path.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
    info.writable = fd >= 0;
    if (fd < 0) fd = ::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0) {
      info.error = std::strerror(errno);
      out.push_back(info);
      continue;
    }
    libevdev* dev = nullptr;
    if (libevdev_new_from_fd(fd, &dev) != 0) {
      info.error = "not an evdev device";
      ::close(fd);
      out.push_back(info);
      continue;
    }
    info.name = libevdev_get_name(dev) ? libevdev_get_name(dev) : "";
    info.vendor = libevdev_get_id_vendor(dev);
    info.product = libevdev_get_id_product(dev);
    info.bustype = libevdev_get_id_bustype(dev);
    for (unsigned c = 0; c <= ABS_MAX; ++c) {
      if (!libevdev_has_event_code(dev, EV_ABS, c)) continue;
      const input_absinfo* a = libevdev_get_abs_info(dev, c);
      const char* n = libevdev_event_code_get_name(EV_ABS, c);
      info.axes.push_back({static_cast<int>(c), n ? n : std::to_string(c), a->value, a->minimum, a->maximum,
                           a->fuzz, a->flat, a->resolution});
    }
    for (unsigned c = 0; c <= KEY_MAX; ++c) {
      if (!libevdev_has_event_code(dev, EV_KEY, c)) continue;
      const char* n = libevdev_event_code_get_name(EV_KEY, c);
      info.keys.push_back(n ? n : std::to_string(c));
    }
    for (unsigned c = 0; c <= FF_MAX; ++c) {
      if (!libevdev_has_event_code(dev, EV_FF, c)) continue;
      const char* n = libevdev_event_code_get_name(EV_FF, c);
      info.ff.push_back(n ? n : std::to_string(c));
    }
    if (!info.ff.empty()) ::ioctl(fd, EVIOCGEFFECTS, &info.ff_effects_max);
    libevdev_free(dev);
    ::close(fd);
    out.push_back(info);
  }
  return out;
}

std::vector<CanInterfaceInfo> list_can_interfaces(const std::string& sys_class_net) {
  std::vector<CanInterfaceInfo> out;
  DIR* d = ::opendir(sys_class_net.c_str());
  if (d == nullptr) return out;
  while (const dirent* e = ::readdir(d)) {
    if (e->d_name[0] == '.') continue;
    const std::string base = sys_class_net + "/" + e->d_name;
    if (read_line(base + "/type") != "280") continue;  // ARPHRD_CAN
    CanInterfaceInfo c;
    c.name = e->d_name;
    c.mtu = std::atoi(read_line(base + "/mtu").c_str());
    c.operstate = read_line(base + "/operstate");
    out.push_back(c);
  }
  ::closedir(d);
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return out;
}

}  // namespace vmsim::hal::evdev
