// Fuzzes the scenario reader as `vmsim validate` runs it: YAML text -> schema checks -> every
// section built by its kind, without running. Lines "#set KEY=VALUE" at the start of the input are
// --set overrides. The input is named as a file in scenarios/, so the shipped recordings and rig
// files it may name are found (and read, never written).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "runtime/blocks/builtin.h"
#include "runtime/cli/library_kinds.h"
#include "runtime/core/config_node.h"
#include "runtime/scenario/simulation.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

const vmsim::Registry& registry() {
  static const vmsim::Registry& r = []() -> const vmsim::Registry& {
    vmsim::register_library_kinds(vmsim::default_registry());
    return vmsim::default_registry();
  }();
  return r;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> overrides;
  std::size_t at = 0;
  while (text.compare(at, 5, "#set ") == 0) {
    const auto end = text.find('\n', at);
    overrides.push_back(text.substr(at + 5, end == std::string::npos ? std::string::npos : end - at - 5));
    if (end == std::string::npos) break;
    at = end + 1;
  }
  try {
    const auto root =
        vmsim::ConfigNode::parse_string(text, VMSIM_SOURCE_DIR "/scenarios/fuzz_input.yaml", overrides);
    const auto sim = vmsim::Simulation::load(root, registry());
    (void)sim->describe();  // `vmsim validate --verbose`
  } catch (const vmsim::ConfigError& e) {
    vmsim::fuzz::expect_clean("scenario", e.what(), text);
  }
  return 0;
}
