#pragma once

#include <cstddef>
#include <vector>

#include "runtime/viewer/viewer_model.h"

/// A plot series from samples to screen points: at most a minimum and a maximum per pixel column,
/// then points that lie on a straight line (within a fraction of a pixel) dropped. What a frame
/// draws then grows with the plot's width and the signal's shape, not with the data rate; with a
/// software renderer each line segment costs triangle setup. No ImGui: unit-tested.
namespace vmsim::viewer {

struct ScreenPoint {
  float x = 0.0f, y = 0.0f;
};

/// Screen position of (t, value): x = x0 + x_per_s (t - t0), y = y0 + y_per_unit value.
struct ScreenMap {
  double t0_s = 0.0, x0 = 0.0, x_per_s = 1.0;
  double y0 = 0.0, y_per_unit = 1.0;
};

/// The polylines of the samples of `h` from t_from_s on, each value times `scale`: points
/// appended to `points`, and in `ends` the end index of each polyline (non-finite values split
/// them). Every sample lies within `tolerance_px` (vertically) of the polylines, or is the minimum
/// or maximum of its pixel column. Allocates only while the vectors grow (reuse them).
void series_polylines(const History& h, double t_from_s, double scale, const ScreenMap& map,
                      float tolerance_px, std::vector<ScreenPoint>& points, std::vector<std::size_t>& ends);

}  // namespace vmsim::viewer
