#include "support.h"

#include <unistd.h>

#include <fstream>
#include <sstream>

namespace vmsim::test {

std::filesystem::path temp_dir(const std::string& name) {
  auto d = std::filesystem::temp_directory_path() / ("vmsim_rt_" + std::to_string(::getpid())) / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

std::string write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream f(path);
  f << text;
  return path.string();
}

std::string slurp(const std::filesystem::path& path) {
  std::ifstream f(path);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

std::string scenario_path(const std::string& file) {
  return std::string(VMSIM_SOURCE_DIR) + "/scenarios/" + file;
}

}  // namespace vmsim::test
