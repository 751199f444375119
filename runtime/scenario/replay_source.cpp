#include "runtime/scenario/replay_source.h"

#include <filesystem>
#include <stdexcept>

#include "hal/replay/replay_source.h"

namespace vmsim {

std::unique_ptr<hal::OperatorSource> make_replay_source(const ConfigNode& config,
                                                        const BuildContext& context) {
  const ConfigNode file = config.at("file");
  std::filesystem::path p = file.as_string();
  if (p.is_relative() && !context.scenario_dir.empty()) p = std::filesystem::path(context.scenario_dir) / p;
  hal::replay::ReplayConfig rc;
  rc.path = p.string();
  rc.start_at_s = config.number("offset_s", -1e9, 1e9, "s", 0.0);
  rc.interpolate = false;  // a replayed run sees exactly the recorded values
  rc.hold_at_end = true;
  rc.column_prefix = "operator.";
  try {
    return std::make_unique<hal::replay::ReplaySource>(rc);
  } catch (const std::runtime_error& e) {
    file.fail(e.what());
  }
}

}  // namespace vmsim
