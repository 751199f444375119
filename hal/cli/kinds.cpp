// The HAL's scenario kinds, for every front end (the vmsim command, the Python module): the `rig`
// operator-source kind and the rig file's schemas.
#include "hal/cli/kinds.h"

#include <memory>
#include <string>

#include "hal/rig/rig.h"
#include "runtime/scenario/kinds.h"

namespace {

vmsim::Schema rig_schema() {
  vmsim::Schema s(
      "the operator devices of a rig file (evdev wheel and joysticks, CAN joysticks, replay; docs/hal.md)");
  s.key("config").string().required().doc(
      "the rig file, relative to the scenario (`vmsim schema rig-file` lists its keys; hal/rig_example.yaml "
      "shows one)");
  return s;
}

std::unique_ptr<vmsim::hal::OperatorSource> make_rig_source(const vmsim::ConfigNode& config,
                                                            const vmsim::BuildContext& context) {
  try {
    return vmsim::hal::make_rig(
        vmsim::hal::load_rig_config(context.path(config.string("config"))));  // opened when the run starts
  } catch (const std::exception& e) {
    config.at("config").fail(std::string("rig config: ") + e.what());
  }
}

}  // namespace

void vmsim::hal::register_kinds(Registry& registry) {
  add_source_kind(registry, "rig", "the operator devices of a rig file", rig_schema(), make_rig_source);
  registry.add(category::kFile, "rig-file",
               "a rig file: the operator devices of a simulator set-up (`vmsim devices check` checks one)",
               rig_file_schema(), FileCheck([](const std::string& path) { (void)load_rig_config(path); }));
  // The keys of a rig file's sources[] items, by type; the factory reads a bound item.
  registry.add_category(
      {kRigSourceCategory, "rig-file source type", "sources[].type and, for can, protocol in a rig file"});
  for (const auto& t : rig_source_types())
    registry.add(kRigSourceCategory, t.name, t.description, t.schema, t.read);
}
