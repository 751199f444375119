#include "runtime/log/part_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace vmsim {

std::string part_path(const std::string& path) { return path + ".part"; }

std::string folder_of(const std::string& path) {
  const auto dir = std::filesystem::path(path).parent_path();
  return dir.empty() ? std::string(".") : dir.string();
}

std::string part_create_error(const std::string& path, const std::string& cause) {
  return "cannot create " + part_path(path) + " (folder " + folder_of(path) + "): " + cause;
}

std::string part_write_error(const std::string& path, const std::string& cause, const char* what) {
  return "write error on " + part_path(path) + " (folder " + folder_of(path) + "): " + cause +
         "; the incomplete " + what + " is kept under that name";
}

void rename_part(const std::string& path, const char* what) {
  const std::string part = part_path(path);
  if (std::rename(part.c_str(), path.c_str()) != 0) {
    throw std::runtime_error("cannot rename " + part + " to " + path + " (folder " + folder_of(path) + "): " +
                             std::strerror(errno) + "; the " + what + " is kept under the first name");
  }
}

}  // namespace vmsim
