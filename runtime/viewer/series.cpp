#include "runtime/viewer/series.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vmsim::viewer {

namespace {

/// Streams points into a polyline, dropping those that lie within tol of the line from the last
/// kept point to the newest: the slopes from that anchor that pass within tol of every skipped
/// point form an interval, which narrows with each point ("sleeve" simplification, O(n)).
class Simplifier {
 public:
  Simplifier(std::vector<ScreenPoint>& out, float tol) : out_(out), tol_(static_cast<double>(tol)) {}
  void add(ScreenPoint p) {
    if (!have_anchor_) {
      out_.push_back(p);
      anchor_ = p;
      have_anchor_ = true;
      have_last_ = false;
      return;
    }
    const double dx = static_cast<double>(p.x) - static_cast<double>(anchor_.x);
    if (dx > 1e-6 && have_last_) {
      const double slope = (static_cast<double>(p.y) - static_cast<double>(anchor_.y)) / dx;
      if (slope >= lo_ && slope <= hi_) {  // the line anchor-p passes every skipped point
        narrow(p, dx);
        last_ = p;
        return;
      }
    }
    if (have_last_) {  // keep the last point; it anchors the next stretch
      out_.push_back(last_);
      anchor_ = last_;
    }
    const double dx2 = static_cast<double>(p.x) - static_cast<double>(anchor_.x);
    if (dx2 > 1e-6) {
      lo_ = -std::numeric_limits<double>::infinity();
      hi_ = std::numeric_limits<double>::infinity();
      narrow(p, dx2);
      last_ = p;
      have_last_ = true;
    } else {  // straight up or down (a column's minimum and maximum): keep it
      out_.push_back(p);
      anchor_ = p;
      have_last_ = false;
    }
  }
  void finish() {
    if (have_last_) out_.push_back(last_);
    have_anchor_ = have_last_ = false;
  }

 private:
  void narrow(ScreenPoint p, double dx) {
    lo_ = std::max(lo_, (static_cast<double>(p.y) - tol_ - static_cast<double>(anchor_.y)) / dx);
    hi_ = std::min(hi_, (static_cast<double>(p.y) + tol_ - static_cast<double>(anchor_.y)) / dx);
  }
  std::vector<ScreenPoint>& out_;
  double tol_;
  ScreenPoint anchor_, last_;
  bool have_anchor_ = false, have_last_ = false;
  double lo_ = 0.0, hi_ = 0.0;
};

}  // namespace

void series_polylines(const History& h, double t_from_s, double scale, const ScreenMap& map,
                      float tolerance_px, std::vector<ScreenPoint>& points, std::vector<std::size_t>& ends) {
  Simplifier line(points, tolerance_px);
  auto end_line = [&] {
    line.finish();
    if (points.size() > (ends.empty() ? 0 : ends.back())) ends.push_back(points.size());
  };
  // Per pixel column: its minimum and maximum, the newer extreme last (so the line goes on from it).
  float column = 0.0f, vmin = 0.0f, vmax = 0.0f;
  bool in_column = false, min_first = true;
  auto emit_column = [&] {
    if (!in_column) return;
    line.add({column, min_first ? vmin : vmax});
    if (vmin != vmax) line.add({column, min_first ? vmax : vmin});
    in_column = false;
  };
  for (std::size_t i = h.lower_bound(t_from_s); i < h.size(); ++i) {
    const double v = scale * h.v(i);
    if (!std::isfinite(v)) {
      emit_column();
      end_line();
      continue;
    }
    const auto x = static_cast<float>(std::floor(map.x0 + map.x_per_s * (h.t(i) - map.t0_s)));
    const auto y = static_cast<float>(map.y0 + map.y_per_unit * v);
    if (!in_column || x != column) {
      emit_column();
      column = x;
      vmin = vmax = y;
      min_first = true;
      in_column = true;
    } else {
      if (y < vmin) {
        vmin = y;
        min_first = false;
      }
      if (y > vmax) {
        vmax = y;
        min_first = true;
      }
    }
  }
  emit_column();
  end_line();
}

}  // namespace vmsim::viewer
