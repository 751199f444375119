#pragma once

#include "runtime/control/arm_game.h"
#include "runtime/core/config_node.h"
#include "runtime/core/schema.h"

namespace vmsim::shared {

/// The linear game of one `game:` section (docs/shared-control.md), which the simulated human and
/// the automation share: the model, the human's nominal weights and both automation designs [R].
struct Game {
  control::ArmGameModel model;
  control::HumanWeights human;
  control::AutomationWeights non_cooperative, cooperative;
};

/// The keys of a `game:` section (`vmsim schema human`, game.*).
Schema game_schema();
/// Reads a `game:` section bound to game_schema().
Game read_game(const ConfigNode& game);

}  // namespace vmsim::shared
