#include "runtime/viewer/plots.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "runtime/viewer/series.h"

namespace vmsim::viewer {

namespace {

constexpr ImU32 kColours[] = {IM_COL32(80, 170, 255, 255), IM_COL32(255, 140, 40, 255),
                              IM_COL32(90, 220, 90, 255),  IM_COL32(240, 80, 200, 255),
                              IM_COL32(250, 230, 60, 255), IM_COL32(160, 120, 255, 255),
                              IM_COL32(60, 220, 220, 255), IM_COL32(255, 90, 90, 255)};

/// Nice tick step for a span: 1, 2 or 5 times a power of ten, about 4 ticks.
double tick_step(double span) {
  const double raw = span / 4.0;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (raw <= m * p) return m * p;
  return 10.0 * p;
}

/// A dashed series (desired value) takes the colour of the solid series before it.
ImU32 series_colour(const PlotSpec& spec, std::size_t k) {
  std::size_t solid = 0;
  for (std::size_t i = 0; i <= k; ++i)
    if (!spec.series[i].dashed || i == 0) ++solid;
  return kColours[(solid - 1) % std::size(kColours)];
}

/// One series (series.h: a minimum and maximum per pixel column, straight runs merged). Dashed:
/// 8 px on, 8 px off along the line. Integer thicknesses: Dear ImGui then draws anti-aliased lines
/// from its texture, two triangles a segment.
void draw_series(ImDrawList* dl, const History& h, const SeriesSpec& s, double t_from, const ScreenMap& map,
                 ImU32 colour) {
  static thread_local std::vector<ScreenPoint> pts;  // reused: no allocation per frame once grown
  static thread_local std::vector<std::size_t> ends;
  static thread_local std::vector<ImVec2> dash;
  pts.clear();
  ends.clear();
  series_polylines(h, t_from, s.scale, map, 0.3f, pts, ends);
  std::size_t begin = 0;
  for (const std::size_t end : ends) {
    const auto* first = reinterpret_cast<const ImVec2*>(&pts[begin]);
    const int n = static_cast<int>(end - begin);
    if (n >= 2 && !s.dashed) dl->AddPolyline(first, n, colour, ImDrawFlags_None, 2.0f);
    if (n >= 2 && s.dashed) {
      constexpr float kDash = 8.0f;
      float along = 0.0f;  // within the current dash or gap
      bool on = true;
      dash.clear();
      dash.push_back(first[0]);
      for (int i = 1; i < n; ++i) {
        ImVec2 a = first[i - 1];
        const ImVec2 b = first[i];
        float left = std::sqrt((b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y));
        while (left > 0.0f) {
          const float step = std::min(left, kDash - along);
          const float k = step / left;
          a = ImVec2(a.x + k * (b.x - a.x), a.y + k * (b.y - a.y));
          left -= step;
          along += step;
          if (on) dash.push_back(a);
          if (along >= kDash) {
            if (on && dash.size() >= 2)
              dl->AddPolyline(dash.data(), static_cast<int>(dash.size()), colour, ImDrawFlags_None, 1.0f);
            dash.clear();
            on = !on;
            along = 0.0f;
            if (on) dash.push_back(a);
          }
        }
      }
      if (on && dash.size() >= 2)
        dl->AddPolyline(dash.data(), static_cast<int>(dash.size()), colour, ImDrawFlags_None, 1.0f);
    }
    begin = end;
  }
}

}  // namespace

void draw_plot(const PlotSpec& spec, const ViewerModel& model, double window_s, float width, float height,
               std::vector<FillRect>& fills) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(width, height));
  const float title_h = ImGui::GetTextLineHeight() + 2.0f;
  const float left = 48.0f, bottom = 16.0f, right = 8.0f;
  const ImVec2 p0(origin.x + left, origin.y + title_h);
  const ImVec2 p1(origin.x + width - right, origin.y + height - bottom);
  fills.push_back({p0.x, p0.y, p1.x, p1.y, 20 / 255.0f, 22 / 255.0f, 28 / 255.0f});
  dl->AddRect(p0, p1, IM_COL32(90, 90, 100, 255));
  dl->AddText(origin, IM_COL32(230, 230, 230, 255),
              (spec.title + (spec.unit.empty() ? "" : " [" + spec.unit + "]")).c_str());

  const double t1 = model.time_s(), t0 = t1 - window_s;
  // Y range over the visible samples.
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const SeriesSpec& s : spec.series) {
    const Channel* c = model.channel(s.signal);
    if (!c) continue;
    for (std::size_t i = c->history.lower_bound(t0); i < c->history.size(); ++i) {
      const double v = s.scale * c->history.v(i);
      if (!std::isfinite(v)) continue;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!(lo <= hi)) lo = -1.0, hi = 1.0;
  const double pad = std::max(0.05 * (hi - lo), 1e-3 * std::max(1.0, std::abs(hi)));
  lo -= pad;
  hi += pad;
  if (hi - lo < 1e-9) lo -= 1.0, hi += 1.0;
  auto X = [&](double t) { return p0.x + static_cast<float>((t - t0) / window_s) * (p1.x - p0.x); };
  auto Y = [&](double v) { return p1.y - static_cast<float>((v - lo) / (hi - lo)) * (p1.y - p0.y); };
  ScreenMap map;  // X and Y, for the series
  map.t0_s = t0;
  map.x0 = static_cast<double>(p0.x);
  map.x_per_s = static_cast<double>(p1.x - p0.x) / window_s;
  map.y_per_unit = -static_cast<double>(p1.y - p0.y) / (hi - lo);
  map.y0 = static_cast<double>(p1.y) - map.y_per_unit * lo;

  // Grid and ticks.
  const double ys = tick_step(hi - lo);
  char buf[32];
  for (double v = std::ceil(lo / ys) * ys; v <= hi; v += ys) {
    const float y = Y(v);
    dl->AddLine(ImVec2(p0.x, y), ImVec2(p1.x, y), IM_COL32(55, 58, 66, 255));
    std::snprintf(buf, sizeof buf, "%.4g", std::abs(v) < ys * 1e-6 ? 0.0 : v);
    dl->AddText(ImVec2(origin.x + 2.0f, y - 7.0f), IM_COL32(170, 170, 170, 255), buf);
  }
  const double xs = tick_step(window_s);
  for (double t = std::ceil(t0 / xs) * xs; t <= t1; t += xs) {
    const float x = X(t);
    dl->AddLine(ImVec2(x, p0.y), ImVec2(x, p1.y), IM_COL32(55, 58, 66, 255));
    std::snprintf(buf, sizeof buf, "%.0f s", t);
    dl->AddText(ImVec2(x - 10.0f, p1.y + 1.0f), IM_COL32(170, 170, 170, 255), buf);
  }

  // Lines, then the legend (missing signals in grey with "(none)").
  dl->PushClipRect(p0, p1, true);
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const SeriesSpec& s = spec.series[k];
    const Channel* c = model.channel(s.signal);
    if (!c) continue;
    const ImU32 colour = series_colour(spec, k);
    draw_series(dl, c->history, s, t0 - 1.0, map, colour);
  }
  dl->PopClipRect();
  float lx = p0.x + 4.0f, ly = p0.y + 2.0f;
  for (std::size_t k = 0; k < spec.series.size(); ++k) {
    const SeriesSpec& s = spec.series[k];
    const bool present = model.has(s.signal);
    const ImU32 colour = series_colour(spec, k);
    const std::string label = present ? s.label : s.label + " (none)";
    const float w = ImGui::CalcTextSize(label.c_str()).x + 22.0f;
    if (lx + w > p1.x) {
      lx = p0.x + 4.0f;
      ly += ImGui::GetTextLineHeight();
    }
    dl->AddLine(ImVec2(lx, ly + 7.0f), ImVec2(lx + 14.0f, ly + 7.0f),
                present ? colour : IM_COL32(110, 110, 110, 255), s.dashed ? 1.0f : 3.0f);
    dl->AddText(ImVec2(lx + 17.0f, ly), present ? IM_COL32(220, 220, 220, 255) : IM_COL32(120, 120, 120, 255),
                label.c_str());
    lx += w + 6.0f;
  }
}

}  // namespace vmsim::viewer
