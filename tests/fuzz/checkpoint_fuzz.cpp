// Fuzzes restoring a checkpoint (Simulation::restore, what `vmsim run --resume` and the Python
// module's restore() read from a file): a scenario with a model, scripted and noisy operator
// channels, references and a drive controller, checkpointed after a second. The fuzzer's
// bytes replace the part after the header (format version, build, scenario and fingerprint, which
// the harness writes as this build does, so the task states are what gets fuzzed); an input that
// starts with "VMSIMCKP" is a whole checkpoint instead. Findings: a crash or sanitizer report, an
// exception other than CheckpointError leaving restore(), a message in a library's words, and a
// restored simulation that crashes in the ticks after it (a value restored out of its range may
// fail the run, cleanly).

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "runtime/blocks/builtin.h"
#include "runtime/cli/library_kinds.h"
#include "runtime/core/config_node.h"
#include "runtime/core/state_io.h"
#include "runtime/scenario/simulation.h"
#include "tests/fuzz/fuzz_support.h"

namespace {

constexpr const char* kScenario = R"(scenario: fuzz_checkpoint
duration_s: 2
seed: 7
model: {name: vehicle, solver: rk4}
operator:
  channels:
    steering_wheel_angle_rad: {script: [[0, 0], [1, 0.5]], noise_std: 0.01}
    throttle: {script: [[0, 0.2], [0.5, 0.4]], interpolate: hold}
    brake: {script: [[0, 0], [1.5, 0.3]]}
references: {speed_mps: {script: [[0, 0], [1, 2]], unit: m/s}}
controller: {drive: {mode: speed}}
)";

const vmsim::Registry& registry() {
  static const vmsim::Registry& r = []() -> const vmsim::Registry& {
    vmsim::register_library_kinds(vmsim::default_registry());
    return vmsim::default_registry();
  }();
  return r;
}

std::unique_ptr<vmsim::Simulation> load() {
  const auto root =
      vmsim::ConfigNode::parse_string(kScenario, VMSIM_SOURCE_DIR "/scenarios/fuzz_checkpoint.yaml");
  return vmsim::Simulation::load(root, registry());
}

/// A valid checkpoint after a second, split after its header (which ends with the fingerprint).
struct Valid {
  std::vector<std::uint8_t> header, body;
};
const Valid& valid() {
  static const Valid v = [] {
    auto sim = load();
    sim->step(1000);
    const std::vector<std::uint8_t> blob = sim->checkpoint();
    const std::string fp = sim->fingerprint();
    const auto at = std::search(blob.begin(), blob.end(), fp.begin(), fp.end());
    if (at == blob.end()) vmsim::fuzz::finding("checkpoint", "the fingerprint is not in the checkpoint");
    const auto end = at + static_cast<std::ptrdiff_t>(fp.size());
    return Valid{{blob.begin(), end}, {end, blob.end()}};
  }();
  return v;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const Valid& v = valid();
  std::vector<std::uint8_t> blob;
  if (size >= 8 && std::equal(data, data + 8, "VMSIMCKP")) {
    blob.assign(data, data + size);
  } else {
    blob = v.header;
    blob.insert(blob.end(), data, data + size);
  }
  auto sim = load();
  try {
    sim->restore(blob);
  } catch (const vmsim::CheckpointError& e) {
    vmsim::fuzz::expect_clean("checkpoint", e.what(), std::string(blob.begin(), blob.end()));
    return 0;
  }
  // restored: the run goes on (or fails cleanly on a value it cannot use)
  (void)sim->step(20);
  return 0;
}

// The seed that matters, a valid checkpoint's body, depends on this build's models and tasks, so it
// is made here and written into the corpus folder libFuzzer is given (run_fuzzer.sh's temporary
// copy); the committed seeds are only a few damaged ones.
extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  const Valid& v = valid();
  for (int i = 1; i < *argc; ++i) {
    const std::filesystem::path dir((*argv)[i]);
    std::error_code ec;
    if ((*argv)[i][0] == '-' || !std::filesystem::is_directory(dir, ec)) continue;
    std::ofstream out(dir / "valid_body", std::ios::binary);
    out.write(reinterpret_cast<const char*>(v.body.data()), static_cast<std::streamsize>(v.body.size()));
  }
  return 0;
}
