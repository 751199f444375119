#pragma once

#include <unistd.h>

#include <climits>
#include <string>

namespace vmsim::cli {

/// The running binary's path, empty when /proc/self/exe cannot be read.
inline std::string self_path() {
  char self[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  return n > 0 ? std::string(self, static_cast<std::size_t>(n)) : std::string();
}

/// vmsim's shared files (tools, FMU binaries and sources, scenarios): <prefix>/share/vmsim next to
/// <prefix>/bin/vmsim once installed, build/<preset>/share/vmsim in the build tree (the binary is
/// build/<preset>/runtime/vmsim). Found relative to the running binary, never through the source
/// tree, so an installed or copied tree works. Empty when the binary's path cannot be read.
inline std::string share_dir() {
  std::string dir = self_path();
  if (dir.empty()) return dir;
  dir.erase(dir.rfind('/'));
  return dir + "/../share/vmsim";
}

}  // namespace vmsim::cli
