#pragma once

#include "runtime/viewer/config.h"
#include "runtime/viewer/viewer_model.h"

/// Live strip charts drawn with Dear ImGui's draw lists (no plotting library in Debian 12 fits).
namespace vmsim::viewer {

/// Draws one plot panel of the given size at the cursor: the last window_s seconds up to the
/// model's time, y range from the visible data, a legend; missing signals are named as missing.
void draw_plot(const PlotSpec& spec, const ViewerModel& model, double window_s, float width, float height);

}  // namespace vmsim::viewer
