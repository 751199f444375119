// ------------------------------------------------------------------------------------------------
// GENERATED FILE: do NOT modify by hand.
// Generator: vmsimgen 0.1.0 (codegen_in/generate.py)
// Regenerate with: cmake --build <build dir> --target regenerate  (see codegen_in/README.md)
// ------------------------------------------------------------------------------------------------

#pragma once

#include "arm_controller/arm_controller.h"
#include "plant/plant.h"
#include "vehicle/vehicle.h"

namespace vmsim::gen {

/// Number of generated models linked into vmsim_generated.
inline constexpr int kNumModels = 3;

/// Signal tables and entry points of generated model i (0 <= i < kNumModels).
inline const ModelInfo& model_info(int i) noexcept {
  switch (i) {
    case 0: return arm_controller::info();
    case 1: return plant::info();
    default: return vehicle::info();
  }
}

}  // namespace vmsim::gen
