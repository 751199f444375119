#pragma once

#include <memory>

#include "hal/operator.h"
#include "runtime/scenario/registry.h"

namespace vmsim {

/// The `replay` operator-source kind: a recorded run's `operator.*` signals played back by time
/// (hal::replay::ReplaySource, sample and hold, the last row held after the end). Keys: `file`
/// (relative to the scenario's folder) and `offset_s` (log time at t = 0).
std::unique_ptr<hal::OperatorSource> make_replay_source(const ConfigNode& config,
                                                        const BuildContext& context);

}  // namespace vmsim
