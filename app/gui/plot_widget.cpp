#include "gui/plot_widget.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

namespace pronk::gui {

namespace {

enum class Scale { Linear, Log, SymLog };

float to_axis(float v, Scale s) {
  switch (s) {
    case Scale::Log: return std::log10(v);
    case Scale::SymLog: return std::copysign(std::log10(1.0f + std::abs(v)), v);
    default: return v;
  }
}

// Whether v can be drawn on the scale.
bool drawable(float v, Scale s) { return std::isfinite(v) && (s != Scale::Log || v > 0); }

// A tick step of 1, 2 or 5 times a power of ten, about `count` ticks over `range`.
float tick_step(float range, int count) {
  const float raw = range / std::max(count, 1);
  const float p = std::pow(10.0f, std::floor(std::log10(raw)));
  for (float m : {1.0f, 2.0f, 5.0f})
    if (raw <= m * p) return m * p;
  return 10.0f * p;
}

}  // namespace

void line_plot(const char* title, ImVec2 size, std::span<const PlotSeries> series, std::span<const PlotLine> lines,
               const PlotOptions& o) {
  if (size.x <= 0) size.x = ImGui::GetContentRegionAvail().x;
  const Scale scale = o.log_y ? Scale::Log : o.symlog_y ? Scale::SymLog : Scale::Linear;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::Dummy(size);
  ImDrawList* draw = ImGui::GetWindowDrawList();
  const float fs = ImGui::GetFontSize();
  const ImVec2 p1(p0.x + size.x, p0.y + size.y);
  draw->AddRectFilled(p0, p1, IM_COL32(24, 27, 33, 255));

  // The y range: data and limit lines, padded by 5 %.
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  if (o.auto_y) {
    for (const auto& s : series)
      for (std::size_t i = 0; i < s.y.size(); ++i) {
        if (s.x[i] < o.x_min || s.x[i] > o.x_max) continue;
        const float v = s.y[i];
        if (!drawable(v, scale)) continue;
        lo = std::min(lo, to_axis(v, scale));
        hi = std::max(hi, to_axis(v, scale));
      }
    for (const auto& l : lines)
      if (drawable(l.y, scale)) {
        lo = std::min(lo, to_axis(l.y, scale));
        hi = std::max(hi, to_axis(l.y, scale));
      }
    if (!std::isfinite(lo)) lo = 0, hi = 1;
    if (hi - lo < 1e-6f) lo -= 0.5f, hi += 0.5f;
    const float pad = 0.05f * (hi - lo);
    lo -= pad;
    hi += pad;
  } else {
    lo = to_axis(o.y_min, scale);
    hi = to_axis(o.y_max, scale);
  }

  const float left = p0.x + 3.6f * fs, right = p1.x - 0.4f * fs;
  const float top = p0.y + 1.3f * fs, bottom = p1.y - (o.x_ticks ? 1.5f : 0.4f) * fs;
  auto X = [&](float x) { return left + (x - o.x_min) / std::max(o.x_max - o.x_min, 1e-9f) * (right - left); };
  auto Y = [&](float a) { return bottom - (a - lo) / (hi - lo) * (bottom - top); };

  draw->AddText(ImVec2(p0.x + 0.4f * fs, p0.y + 0.1f * fs), IM_COL32(225, 228, 235, 255), title);
  // Legend on the title line, right-aligned.
  float lx = p1.x - 0.4f * fs;
  for (auto it = series.rbegin(); it != series.rend(); ++it) {
    if (!*it->label) continue;
    const float w = ImGui::CalcTextSize(it->label).x;
    lx -= w;
    draw->AddText(ImVec2(lx, p0.y + 0.1f * fs), it->color, it->label);
    lx -= 0.8f * fs;
  }

  // Grid and tick labels.
  draw->PushClipRect(p0, p1, true);
  // Grid lines with labels; a label too close to the one below it is left out.
  std::vector<std::pair<float, std::string>> ticks;
  char buf[32];
  if (scale == Scale::Linear) {
    const float step = tick_step(hi - lo, 4);
    for (float t = std::ceil(lo / step) * step; t <= hi; t += step) {
      std::snprintf(buf, sizeof buf, "%g", std::abs(t) < step * 1e-3f ? 0.0f : t);
      ticks.emplace_back(t, buf);
    }
  } else if (scale == Scale::Log) {
    // Powers of ten; over less than about two decades also their doubles and fives.
    const bool fine = hi - lo < 2.5f;
    for (float k = std::floor(lo); k <= hi; k += 1.0f)
      for (double m : {1.0, 2.0, 5.0}) {
        if (m > 1.0 && !fine) continue;
        const float t = float(std::log10(m)) + k;
        if (t < lo || t > hi) continue;
        std::snprintf(buf, sizeof buf, "%g", m * std::pow(10.0, double(std::lround(k))));   // 0.2, 1, 50, 1e+06
        ticks.emplace_back(t, buf);
      }
    std::sort(ticks.begin(), ticks.end());
  } else {
    // 0 and the powers of ten on either side, at their places on the scale.
    for (int k = -1; k <= 12; ++k)
      for (float sign : {1.0f, -1.0f}) {
        if (k < 0 && sign < 0) continue;
        const float v = k < 0 ? 0.0f : sign * std::pow(10.0f, float(k));
        if (k < 0) std::snprintf(buf, sizeof buf, "0");
        else if (k <= 2) std::snprintf(buf, sizeof buf, "%g", v);
        else std::snprintf(buf, sizeof buf, "%se%d", sign < 0 ? "-1" : "1", k);
        ticks.emplace_back(to_axis(v, scale), buf);
      }
    std::sort(ticks.begin(), ticks.end());
  }
  if (o.x_ticks) {
    const float step = tick_step(o.x_max - o.x_min, 8);
    float last_label_x = -1e30f;
    for (float t = std::ceil(o.x_min / step) * step; t <= o.x_max + 1e-6f * step; t += step) {
      const float x = X(t);
      draw->AddLine(ImVec2(x, top), ImVec2(x, bottom), IM_COL32(48, 52, 60, 255));
      std::snprintf(buf, sizeof buf, "%g", std::abs(t) < step * 1e-3f ? 0.0f : t);
      const float w = ImGui::CalcTextSize(buf).x;
      if (x - 0.5f * w < last_label_x + 0.5f * fs) continue;
      draw->AddText(ImVec2(x - 0.5f * w, bottom + 0.2f * fs), IM_COL32(160, 165, 175, 255), buf);
      last_label_x = x + 0.5f * w;
    }
  }
  float last_label_y = 1e30f;
  for (const auto& [t, label] : ticks) {
    if (t < lo || t > hi) continue;
    const float y = Y(t);
    draw->AddLine(ImVec2(left, y), ImVec2(right, y), IM_COL32(60, 64, 72, 255));
    if (last_label_y - y < 1.05f * fs) continue;
    draw->AddText(ImVec2(p0.x + 0.3f * fs, y - 0.5f * fs), IM_COL32(160, 165, 175, 255), label.c_str());
    last_label_y = y;
  }
  draw->PopClipRect();

  draw->PushClipRect(ImVec2(left, top), ImVec2(right, bottom), true);
  for (const auto& l : lines) {
    if (!drawable(l.y, scale)) continue;
    const float y = Y(to_axis(l.y, scale));
    draw->AddLine(ImVec2(left, y), ImVec2(right, y), l.color, 1.0f);
    if (*l.label) draw->AddText(ImVec2(left + 0.3f * fs, y - fs), l.color, l.label);
  }
  std::vector<ImVec2> pts;
  for (const auto& s : series) {
    pts.clear();
    if (s.points) {
      // Small squares: two triangles each (llvmpipe pays per triangle); a thicker series
      // has bigger ones.
      const float half = 1.5f * std::max(1.0f, s.thickness);
      for (std::size_t i = 0; i < s.y.size(); ++i) {
        if (!drawable(s.y[i], scale)) continue;
        const ImVec2 p(X(s.x[i]), Y(to_axis(s.y[i], scale)));
        draw->AddRectFilled(ImVec2(p.x - half, p.y - half), ImVec2(p.x + half, p.y + half), s.color);
      }
      continue;
    }
    // Lines: at most the extremes of each two-pixel column (in the order they occurred), so
    // a 1000-sample signal costs a few hundred segments (llvmpipe pays per triangle) and
    // no peak is lost.
    float col = -1e30f, lo_y = 0, hi_y = 0;
    bool lo_first = true;
    auto flush = [&]() {
      if (col < -1e29f) return;
      if (lo_y == hi_y) {
        pts.emplace_back(col, lo_y);
      } else {
        pts.emplace_back(col, lo_first ? lo_y : hi_y);
        pts.emplace_back(col, lo_first ? hi_y : lo_y);
      }
    };
    for (std::size_t i = 0; i < s.y.size(); ++i) {
      if (!drawable(s.y[i], scale)) continue;
      const float px = 2.0f * std::floor(0.5f * X(s.x[i])), py = Y(to_axis(s.y[i], scale));
      if (px != col) {
        flush();
        col = px;
        lo_y = hi_y = py;
        lo_first = true;
      } else if (py < lo_y) {
        lo_y = py;
        lo_first = false;  // the new minimum (screen y) came after the maximum
      } else if (py > hi_y) {
        hi_y = py;
        lo_first = true;
      }
    }
    flush();
    if (pts.size() >= 2) draw->AddPolyline(pts.data(), int(pts.size()), s.color, 0, s.thickness);
  }
  draw->PopClipRect();
}

}  // namespace pronk::gui
