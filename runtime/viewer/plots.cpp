#include "runtime/viewer/plots.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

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

/// One series as a polyline, decimated to the minimum and maximum per pixel column (so that
/// oscillations stay visible and a frame costs O(width), not O(samples)). Dashed: every other
/// 8 px of it.
template <typename FX, typename FY>
void draw_series(ImDrawList* dl, const History& h, const SeriesSpec& s, double t_from, FX X, FY Y,
                 ImU32 colour) {
  static thread_local std::vector<ImVec2> pts;  // reused: no allocation per frame once grown
  pts.clear();
  const float thickness = s.dashed ? 1.5f : 2.0f;
  auto flush = [&] {
    if (pts.size() < 2) {
      pts.clear();
      return;
    }
    if (!s.dashed) {
      dl->AddPolyline(pts.data(), static_cast<int>(pts.size()), colour, ImDrawFlags_None, thickness);
    } else {
      float along = 0.0f;
      for (std::size_t i = 1; i < pts.size(); ++i) {
        const float dx = pts[i].x - pts[i - 1].x, dy = pts[i].y - pts[i - 1].y;
        if (static_cast<int>(along / 8.0f) % 2 == 0) dl->AddLine(pts[i - 1], pts[i], colour, thickness);
        along += std::sqrt(dx * dx + dy * dy);
      }
    }
    pts.clear();
  };
  float column = -1e9f, vmin = 0.0f, vmax = 0.0f;
  bool min_first = true;
  auto emit_column = [&] {
    if (column < -1e8f) return;
    pts.emplace_back(column, min_first ? vmin : vmax);
    if (vmin != vmax) pts.emplace_back(column, min_first ? vmax : vmin);
  };
  for (std::size_t i = h.lower_bound(t_from); i < h.size(); ++i) {
    const double v = s.scale * h.v(i);
    if (!std::isfinite(v)) {
      emit_column();
      column = -1e9f;
      flush();
      continue;
    }
    const float x = std::floor(X(h.t(i))), y = Y(v);
    if (x != column) {
      emit_column();
      column = x;
      vmin = vmax = y;
      min_first = true;
    } else {
      if (y < vmin) {
        vmin = y;
        min_first = false;  // in screen y, the newest extreme goes last
      }
      if (y > vmax) {
        vmax = y;
        min_first = true;
      }
    }
  }
  emit_column();
  flush();
}

}  // namespace

void draw_plot(const PlotSpec& spec, const ViewerModel& model, double window_s, float width, float height) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(width, height));
  const float title_h = ImGui::GetTextLineHeight() + 2.0f;
  const float left = 48.0f, bottom = 16.0f, right = 8.0f;
  const ImVec2 p0(origin.x + left, origin.y + title_h);
  const ImVec2 p1(origin.x + width - right, origin.y + height - bottom);
  dl->AddRectFilled(p0, p1, IM_COL32(20, 22, 28, 255));
  dl->AddRect(p0, p1, IM_COL32(90, 90, 100, 255));
  dl->AddText(origin, IM_COL32(230, 230, 230, 255),
              (spec.title + (spec.unit.empty() ? "" : " [" + spec.unit + "]")).c_str());

  const double t1 = model.time_s(), t0 = t1 - window_s;
  // Y range over the visible samples.
  double lo = INFINITY, hi = -INFINITY;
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
    draw_series(dl, c->history, s, t0 - 1.0, X, Y, colour);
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
