// Fuzzes the rig config as `vmsim devices check` reads it: YAML text -> the rig file's schema and
// each source type's -> the sources built (replay logs loaded, channel ownership checked), without
// opening a device. Relative replay paths are taken from scenarios/rig/, where the shipped rig
// files live.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "hal/rig/rig.h"
#include "runtime/core/config_node.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  vmsim::hal::RigConfig cfg;
  try {
    cfg = vmsim::hal::parse_rig_config(text, "rig.yaml", VMSIM_SOURCE_DIR "/scenarios/rig");
  } catch (const vmsim::ConfigError& e) {
    vmsim::fuzz::expect_clean("rig", e.what(), text);
    return 0;
  }
  try {
    // Documented: std::invalid_argument naming the source, std::runtime_error for a replay log
    // that does not load ("rig.yaml:L:C: sources[i].file: LOG:LINE: ...").
    const auto rig = vmsim::hal::make_rig(cfg);
    (void)rig->channels();
    (void)rig->observed_signals();
  } catch (const vmsim::ConfigError& e) {
    vmsim::fuzz::expect_clean("rig", e.what(), text);
  } catch (const std::invalid_argument& e) {
    vmsim::fuzz::expect_clean("rig", e.what(), text);
  } catch (const std::runtime_error& e) {
    vmsim::fuzz::expect_clean("rig", e.what(), text);
  }
  return 0;
}
