#include "runtime/blocks/log_file.h"

#include <string>
#include <system_error>

namespace vmsim {

std::filesystem::path log_output_path(const ConfigNode& node, const BuildContext& ctx) {
  const ConfigNode key = node.at("file");
  const std::string file = key.as_string();
  if (file.empty() || file.find('/') != std::string::npos) key.fail(kLogFileDoc);
  if (file == "." || file == "..") key.fail("'" + file + "' is a folder, not a file name");
  if (file == "summary.json" || file == "checkpoint.vmsimckp")
    key.fail("'" + file + "' is a file the run writes itself; give the log another name");
  if (file.size() > 5 && file.ends_with(".part"))
    key.fail("a name ending in .part is how an unfinished log is kept; give the log another name");
  const auto out_path = std::filesystem::path(ctx.out_dir) / file;
  if (std::error_code ec; std::filesystem::is_directory(out_path, ec))
    key.fail("'" + out_path.string() + "' is a folder; a log needs a file of that name");
  return out_path;
}

}  // namespace vmsim
