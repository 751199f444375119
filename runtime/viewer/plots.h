#pragma once

#include <vector>

#include "runtime/viewer/config.h"
#include "runtime/viewer/viewer_model.h"

/// Live strip charts drawn with Dear ImGui's draw lists (no plotting library in Debian 12 fits).
namespace vmsim::viewer {

/// A solid rectangle (screen pixels, origin top left; colour 0-1) that the caller paints before the
/// UI is drawn, e.g. with a scissored glClear: with a software renderer a filled Dear ImGui
/// rectangle costs several milliseconds (every pixel is textured and blended), a clear does not.
struct FillRect {
  float x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float r = 0, g = 0, b = 0;
};

/// Draws one plot panel of the given size at the cursor: the last window_s seconds up to the
/// model's time, y range from the visible data, a legend; missing signals are named as missing.
/// Its background is appended to `fills`.
void draw_plot(const PlotSpec& spec, const ViewerModel& model, double window_s, float width, float height,
               std::vector<FillRect>& fills);

}  // namespace vmsim::viewer
