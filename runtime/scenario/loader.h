#pragma once

#include <memory>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "runtime/core/config_node.h"
#include "runtime/core/registry.h"
#include "runtime/core/schema.h"
#include "runtime/scenario/kinds.h"

namespace vmsim {

class Simulation;
struct ExternalTask;

/// The scenario's own keys (name, duration, seed, mode, rates, sections), the real-time options
/// and the outputs section: for the loader, `vmsim schema` and the docs.
const Schema& scenario_schema();
const Schema& realtime_schema();
const Schema& outputs_schema();

/// The most logs (outputs.logs) one run writes: each has its file, buffer and (in real time) ring.
inline constexpr int kMaxLogs = 64;

/// Builds a Simulation from a scenario document: reads the scenario's own keys and hands every
/// section to the registry's kind for it (models, operator, references, controllers, automation,
/// tasks, logs), then connects the rate table. Internal to Simulation::load.
struct ScenarioLoader {
  ScenarioLoader(Simulation& sim, const Registry& registry);
  void load(const ConfigNode& document, std::span<const ExternalTask> tasks = {});

 private:
  void settings(const ConfigNode& root);
  void blocks(const ConfigNode& root);
  void external(const ConfigNode& root, std::span<const ExternalTask> tasks);
  void connect(const ConfigNode& root);
  void build_kind(const BlockKind& kind, const ConfigNode& section, int index = 0);
  void add(BuiltTask built, const ConfigNode& node);

  Simulation& sim_;
  const Registry& reg_;
  BuildContext ctx_;
  std::unique_ptr<RateTable> rates_;
  std::vector<std::pair<std::string, ConfigNode>> task_nodes_;  // task name -> its section, for errors
};

}  // namespace vmsim
