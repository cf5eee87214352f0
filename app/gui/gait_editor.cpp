#include "gui/gait_editor.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "gait/classify.h"
#include "gait/diagram.h"
#include "gait/patterns.h"
#include "render/scene_from_state.h"

namespace pronk::gui {

namespace {

ImU32 leg_color(int leg, float alpha = 1.0f, float gain = 1.0f) {
  const Eigen::Vector4f& c = render::leg_colors()[leg];
  auto ch = [&](float v) { return int(std::clamp(v * gain, 0.0f, 1.0f) * 255 + 0.5f); };
  return IM_COL32(ch(c.x()), ch(c.y()), ch(c.z()), int(alpha * 255 + 0.5f));
}

// Fills [a, a + length) of the axis (screen fractions) on one row, split where it passes 1.
void fill_span(ImDrawList* draw, const render::GaitDiagramLayout& l, double a, double length, float y0, float y1,
               ImU32 col, float rounding = 0.0f) {
  a = gait::wrap01(a);
  const double b = a + std::min(length, 1.0);
  auto fill = [&](double u0, double u1) {
    const float x0 = std::floor(l.column(u0) + 0.5f), x1 = std::floor(l.column(u1) + 0.5f);
    if (x1 > x0) draw->AddRectFilled(ImVec2(x0, y0), ImVec2(x1, y1), col, rounding);
  };
  if (b <= 1.0) {
    fill(a, b);
  } else {
    fill(a, 1.0);
    fill(0.0, b - 1.0);
  }
}

const char* part_name(DragPart p) {
  switch (p) {
    case DragPart::Body: return "touch-down";
    case DragPart::Start: return "touch-down (lift-off kept)";
    case DragPart::End: return "lift-off (duty factor)";
    case DragPart::CycleFore: return "fore cycle D_f";
    case DragPart::CycleHind: return "hind cycle D_h";
  }
  return "";
}

// A percentage field for a fraction in [lo, hi]; true if edited.
bool percent_field(const char* label, double& value, double lo, double hi) {
  double pct = value * 100.0;
  const double plo = lo * 100.0, phi = hi * 100.0;
  if (ImGui::DragScalar(label, ImGuiDataType_Double, &pct, 0.25f, &plo, &phi, "%.1f %%", ImGuiSliderFlags_AlwaysClamp)) {
    value = std::clamp(pct / 100.0, lo, hi);
    return true;
  }
  return false;
}

// Button labels short enough for a row of them.
std::string pattern_label(std::string_view name) {
  if (name == "static_walk_lateral") return "walk (LS)";
  if (name == "static_walk_diagonal") return "walk (DS)";
  if (name == "transverse_gallop") return "tr. gallop";
  if (name == "rotary_gallop") return "rot. gallop";
  std::string s(name);
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

}  // namespace

std::optional<ImVec2> GaitEditor::pattern_button(std::string_view name) const {
  for (const auto& [n, centre] : pattern_buttons_)
    if (n == name) return centre;
  return std::nullopt;
}

std::optional<DragTarget> GaitEditor::drag_target() const {
  if (!drag_) return std::nullopt;
  return drag_->target;
}

double GaitEditor::row_origin(const gait::ApsParams& aps, int leg) const {
  return gait::is_fore(leg) ? origin_ : origin_ * aps.cycle_fore_s / aps.cycle_hind_s;
}

float GaitEditor::screen_x(const gait::ApsParams& aps, int leg, double u) const {
  return layout_.column(gait::wrap01(u + row_origin(aps, leg)));
}

double GaitEditor::row_position(const gait::ApsParams& aps, int leg, float x) const {
  const double f = (x - layout_.axis_x0) / std::max(axis_width(), 1.0f);
  return gait::wrap01(f - row_origin(aps, leg));
}

float GaitEditor::cycle_handle_y(bool fore) const {
  const int a = fore ? gait::LF : gait::LH, b = fore ? gait::RF : gait::RH;
  return 0.5f * (layout_.planned_y0[a] + layout_.measured_y1[b]);
}

std::optional<DragTarget> GaitEditor::hit(const gait::ApsParams& aps, float x, float y) const {
  const float slack = 3.0f;
  if (x >= handle_x0_ - slack && x <= handle_x1_ + slack) {
    if (y >= layout_.planned_y0[gait::LF] && y <= layout_.measured_y1[gait::RF]) return DragTarget{gait::LF, DragPart::CycleFore};
    if (y >= layout_.planned_y0[gait::LH] && y <= layout_.measured_y1[gait::RH]) return DragTarget{gait::LH, DragPart::CycleHind};
    return std::nullopt;
  }
  if (x < layout_.axis_x0 - slack || x > layout_.axis_x1 + slack) return std::nullopt;
  const double edge = 0.45 * ImGui::GetFontSize() / std::max(axis_width(), 1.0f);
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    if (y < layout_.planned_y0[leg] - slack || y > layout_.measured_y1[leg] + slack) continue;
    const auto part = hit_bar(aps, leg, row_position(aps, leg, x), edge);
    if (part) return DragTarget{leg, *part};
  }
  return std::nullopt;
}

bool GaitEditor::draw(gait::ApsParams& aps, const gait::GaitState& now, const gait::ContactStrip* strip,
                      float height, const gait::ApsParams* running, double progress) {
  const float fs = ImGui::GetFontSize();
  const float avail = ImGui::GetContentRegionAvail().x;
  const float spacing = ImGui::GetStyle().ItemSpacing.x;
  const float fields_width = std::clamp(0.36f * avail, 15.0f * fs, 22.0f * fs);
  bool changed = false;
  ImGui::BeginGroup();
  changed |= draw_diagram(aps, now, strip, std::max(avail - fields_width - spacing, 10.0f * fs), height, running,
                          progress);
  ImGui::EndGroup();
  ImGui::SameLine();
  ImGui::BeginChild("##gait_fields", ImVec2(fields_width, height), false);
  changed |= draw_fields(aps);
  ImGui::EndChild();
  return changed;
}

bool GaitEditor::draw_diagram(gait::ApsParams& aps, const gait::GaitState& now, const gait::ContactStrip* strip,
                              float width, float height, const gait::ApsParams* running, double progress) {
  bool changed = false;
  const float fs = ImGui::GetFontSize();
  const float diagram_height = std::max(height, 8.0f * fs);
  const ImVec2 p0 = ImGui::GetCursorScreenPos();

  // Layout: a title line, four rows (planned bar, measured strip), axis labels; the leg
  // names on the left, the cycle handles on the right.
  render::GaitDiagramLayout& l = layout_;
  l.x = p0.x;
  l.y = p0.y;
  l.width = width;
  l.height = diagram_height;
  l.scale = fs / 15.0f;
  l.label_x = p0.x + 0.5f * fs;
  l.axis_x0 = std::floor(p0.x + 2.6f * fs);
  handle_x1_ = std::floor(p0.x + width - 0.4f * fs);
  handle_x0_ = handle_x1_ - 0.8f * fs;
  l.axis_x1 = std::floor(handle_x0_ - 0.6f * fs);
  const float top = p0.y + 1.6f * fs, bottom = p0.y + diagram_height - 1.3f * fs;
  const float row = (bottom - top) / gait::kNumLegs;
  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    const float r0 = top + leg * row;
    l.planned_y0[leg] = std::floor(r0 + 0.04f * row);
    l.planned_y1[leg] = std::floor(r0 + 0.52f * row);
    l.measured_y0[leg] = std::floor(r0 + 0.60f * row);
    l.measured_y1[leg] = std::floor(r0 + 0.84f * row);
  }

  // Interaction: the whole diagram is one ImGui item, so a drag owns the mouse (no window
  // moves under it) and the GUI knows an edit is under way.
  ImGui::InvisibleButton("##gait_diagram", ImVec2(width, diagram_height));
  const ImGuiIO& io = ImGui::GetIO();
  if (ImGui::IsItemActivated()) {
    if (auto t = hit(aps, io.MousePos.x, io.MousePos.y)) drag_ = Drag{*t, aps, io.MousePos.x, origin_};
  }
  if (drag_ && ImGui::IsItemActive()) {
    const double du = (io.MousePos.x - drag_->mouse_x0) / std::max(axis_width(), 1.0f);
    double shift = 0.0;
    const gait::ApsParams a = drag_gait(drag_->start, drag_->target, du, !io.KeyShift, lock_cycles_, &shift);
    if (drag_->target.leg == gait::LF && (drag_->target.part == DragPart::Body || drag_->target.part == DragPart::Start))
      origin_ = gait::wrap01(drag_->origin0 + shift);
    if (!(a == aps)) {
      aps = a;
      changed = true;
    }
  }
  if (ImGui::IsItemDeactivated()) drag_.reset();
  std::optional<DragTarget> hover;
  if (drag_) hover = drag_->target;
  else if (ImGui::IsItemHovered()) hover = hit(aps, io.MousePos.x, io.MousePos.y);
  if (hover) {
    const bool resize = hover->part != DragPart::Body;
    ImGui::SetMouseCursor(resize ? ImGuiMouseCursor_ResizeEW : ImGuiMouseCursor_Hand);
  }

  ImDrawList* draw = ImGui::GetWindowDrawList();
  draw->AddRectFilled(p0, ImVec2(p0.x + width, p0.y + diagram_height), IM_COL32(22, 25, 31, 255));
  // Title: the live class and flight fraction.
  const gait::GaitFigures figures = gait::gait_figures(aps);
  char title[160];
  char blending[64] = "";
  if (running) std::snprintf(blending, sizeof blending, "   blending in: %.0f %%", 100.0 * progress);
  std::snprintf(title, sizeof title, "%s   flight %.1f %%%s%s", std::string(gait::class_label(gait::classify(aps))).c_str(),
                100.0 * figures.flight_fraction, aps.steady() ? "" : "   (D_h != D_f)", blending);
  draw->AddText(ImVec2(l.label_x, p0.y + 0.25f * fs), IM_COL32(240, 242, 246, 255), title);
  const char* hint = "drag bars: touch-down | ends: duty | right: cycle | Shift: no snap";
  const float hint_w = ImGui::CalcTextSize(hint).x;
  if (hint_w < width - ImGui::CalcTextSize(title).x - 3 * fs)
    draw->AddText(ImVec2(p0.x + width - hint_w - 0.5f * fs, p0.y + 0.25f * fs), IM_COL32(140, 146, 156, 255), hint);

  // Grid every 10 %, labelled every 25 % (fore rows' cycle fractions).
  for (int i = 0; i <= 10; ++i) {
    const float x = std::floor(l.column(i / 10.0) + 0.5f);
    draw->AddLine(ImVec2(x, top), ImVec2(x, bottom), i % 5 == 0 ? IM_COL32(78, 84, 96, 255) : IM_COL32(48, 52, 60, 255));
  }
  for (int i = 0; i <= 4; ++i) {
    char lab[16];
    double v = gait::wrap01(i / 4.0 - origin_) * 100.0;
    if (i == 4 && v < 1e-6) v = 100.0;
    std::snprintf(lab, sizeof lab, "%.0f%%", v);
    const float w = ImGui::CalcTextSize(lab).x;
    const float x = std::clamp(l.column(i / 4.0) - 0.5f * w, l.axis_x0 - 0.5f * w, l.axis_x1 - w + 0.5f * w);
    draw->AddText(ImVec2(x, bottom + 0.1f * fs), IM_COL32(150, 156, 166, 255), lab);
  }

  for (int leg = 0; leg < gait::kNumLegs; ++leg) {
    const float py0 = l.planned_y0[leg], py1 = l.planned_y1[leg];
    draw->AddText(ImVec2(l.label_x, 0.5f * (py0 + l.measured_y1[leg]) - 0.5f * fs), leg_color(leg, 1.0f, 1.15f),
                  gait::kLegNames[leg]);
    const double ro = row_origin(aps, leg);
    const double duty = gait::is_fore(leg) ? aps.duty_fore : aps.duty_hind;
    const double start = touchdown_position(aps, leg) + ro;
    const bool active = hover && hover->leg == leg &&
                        (hover->part == DragPart::Body || hover->part == DragPart::Start || hover->part == DragPart::End);
    fill_span(draw, l, start, duty, py0, py1, leg_color(leg, 1.0f, active ? 1.25f : 1.0f), 2.0f);
    if (running) {
      // Where this leg's stance is in the pattern the robot runs now, on the same axis
      // (LF's touch-down at the origin): a light band over the upper half of the bar.
      const double run_duty = gait::is_fore(leg) ? running->duty_fore : running->duty_hind;
      fill_span(draw, l, touchdown_position(*running, leg) + ro, run_duty, py0, py0 + 0.45f * (py1 - py0),
                IM_COL32(255, 255, 255, 110));
    }
    // Grips at both ends: where to grab for the duty factor.
    const float grip = std::max(2.0f, 0.18f * fs);
    const float xs = l.column(gait::wrap01(start)), xe = l.column(gait::wrap01(start + duty));
    const ImU32 grip_col = IM_COL32(255, 255, 255, active ? 230 : 120);
    if (duty < 1.0) {
      draw->AddRectFilled(ImVec2(xs, py0 + 2), ImVec2(xs + grip, py1 - 2), grip_col);
      draw->AddRectFilled(ImVec2(xe - grip, py0 + 2), ImVec2(xe, py1 - 2), grip_col);
    }
    if (strip) {
      const float my0 = l.measured_y0[leg], my1 = l.measured_y1[leg];
      draw->AddRectFilled(ImVec2(l.axis_x0, my0), ImVec2(l.axis_x1, my1), IM_COL32(40, 44, 52, 255));
      const auto& samples = strip->samples(leg);
      // One span per stretch of contact (a sample's contact lasts until the next sample).
      for (std::size_t i = 0; i + 1 < samples.size();) {
        if (!samples[i].contact) {
          ++i;
          continue;
        }
        double length = 0.0;
        std::size_t j = i;
        while (j + 1 < samples.size() && samples[j].contact) length += samples[++j].advance;
        fill_span(draw, l, samples[i].position + ro, length, my0, my1, leg_color(leg, 0.75f, 0.8f));
        i = j;
      }
    }
    const float cx = std::floor(l.column(gait::wrap01(gait::diagram_position(aps, now, leg) + ro)) + 0.5f);
    draw->AddRectFilled(ImVec2(cx - 1, py0 - 2), ImVec2(cx + 1, l.measured_y1[leg] + 2), IM_COL32(255, 255, 255, 220));
  }
  // Cycle handles: grab and drag right to lengthen the cycle.
  for (bool fore : {true, false}) {
    const int a = fore ? gait::LF : gait::LH, b = fore ? gait::RF : gait::RH;
    const bool on = hover && hover->part == (fore ? DragPart::CycleFore : DragPart::CycleHind);
    draw->AddRectFilled(ImVec2(handle_x0_, l.planned_y0[a]), ImVec2(handle_x1_, l.measured_y1[b]),
                        on ? IM_COL32(235, 200, 90, 255) : IM_COL32(120, 126, 138, 255), 3.0f);
    const char* tag = fore ? "f" : "h";
    draw->AddText(ImVec2(handle_x0_ + 0.5f * (handle_x1_ - handle_x0_ - ImGui::CalcTextSize(tag).x),
                         cycle_handle_y(fore) - 0.5f * fs),
                  IM_COL32(20, 22, 26, 255), tag);
  }
  if (hover && (drag_ || ImGui::IsItemHovered())) {
    if (hover->part == DragPart::CycleFore || hover->part == DragPart::CycleHind)
      ImGui::SetTooltip("%s: D_f %.2f s, D_h %.2f s", part_name(hover->part), aps.cycle_fore_s, aps.cycle_hind_s);
    else
      ImGui::SetTooltip("%s %s: FL %.0f %%  PL %.0f %%  HL %.0f %%  DF_f %.0f %%  DF_h %.0f %%", gait::kLegNames[hover->leg],
                        part_name(hover->part), 100 * aps.lag_fore, 100 * aps.lag_pair, 100 * aps.lag_hind,
                        100 * aps.duty_fore, 100 * aps.duty_hind);
  }

  return changed;
}

bool GaitEditor::draw_fields(gait::ApsParams& aps) {
  bool changed = false;
  const float fs = ImGui::GetFontSize();
  const ImGuiStyle& style = ImGui::GetStyle();
  // Two fields a line, each with a short label: D_f D_h, DF_f DF_h, FL PL, HL.
  const float label_w = 2.6f * fs;
  const float field_w = 0.5f * (ImGui::GetContentRegionAvail().x - style.ItemSpacing.x) - label_w - style.ItemInnerSpacing.x;
  auto pair_start = [&](int i) {
    if (i % 2) ImGui::SameLine();
    ImGui::SetNextItemWidth(std::max(field_w, 3.0f * fs));
  };
  const double cmin = kMinCycle_s, cmax = kMaxCycle_s;
  double df = aps.cycle_fore_s, dh = aps.cycle_hind_s;
  pair_start(0);
  if (ImGui::DragScalar("D_f", ImGuiDataType_Double, &df, 0.005f, &cmin, &cmax, "%.2f s", ImGuiSliderFlags_AlwaysClamp)) {
    aps.cycle_fore_s = df;
    if (lock_cycles_) aps.cycle_hind_s = df;
    changed = true;
  }
  pair_start(1);
  if (ImGui::DragScalar("D_h", ImGuiDataType_Double, &dh, 0.005f, &cmin, &cmax, "%.2f s", ImGuiSliderFlags_AlwaysClamp)) {
    aps.cycle_hind_s = dh;
    if (lock_cycles_) aps.cycle_fore_s = dh;
    changed = true;
  }
  pair_start(0);
  changed |= percent_field("DF_f", aps.duty_fore, kMinDuty, 1.0);
  pair_start(1);
  changed |= percent_field("DF_h", aps.duty_hind, kMinDuty, 1.0);
  pair_start(0);
  changed |= percent_field("FL", aps.lag_fore, 0.0, 1.0);
  pair_start(1);
  changed |= percent_field("PL", aps.lag_pair, 0.0, 1.0);
  pair_start(0);
  changed |= percent_field("HL", aps.lag_hind, 0.0, 1.0);
  ImGui::SameLine();
  if (ImGui::Checkbox("D_h = D_f", &lock_cycles_) && lock_cycles_ && !aps.steady()) {
    aps.cycle_hind_s = aps.cycle_fore_s;
    changed = true;
  }
  ImGui::TextDisabled("%s%s", gait::is_symmetrical(aps) ? "symmetrical" : "asymmetrical", origin_ != 0.0 ? "   " : "");
  if (origin_ != 0.0) {
    ImGui::SameLine();
    if (ImGui::SmallButton("LF at 0")) origin_ = 0.0;
  }
  // Gait transitions: a changed pattern reaches the robot over this many strides.
  ImGui::SameLine();
  ImGui::SetNextItemWidth(std::max(ImGui::GetContentRegionAvail().x - ImGui::CalcTextSize("blend").x - style.ItemInnerSpacing.x,
                                   3.0f * fs));
  const double bmin = 0.0, bmax = 8.0;
  ImGui::DragScalar("blend", ImGuiDataType_Double, &blend_strides_, 0.05f, &bmin, &bmax,
                    blend_strides_ == 0.0 ? "at once" : "%.1f strides", ImGuiSliderFlags_AlwaysClamp);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("a new pattern, a diagram edit or a preset opened while walking blends in over this many\n"
                      "strides from the next LF touch-down (the hind pair re-phases on its own cycle); 0: at once");
  ImGui::Checkbox("spread", &spread_);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("re-phase in a blend with the least movement of all four legs (both clocks drift; the hind\n"
                      "pair only catches up unless the new gait walks); unticked, LF keeps its rhythm");

  // Built-in patterns, one click away.
  ImGui::Spacing();
  float used = 0;
  const float width = ImGui::GetContentRegionAvail().x;
  pattern_buttons_.clear();
  for (const gait::Pattern& p : gait::builtin_patterns()) {
    const std::string name = pattern_label(p.name);
    const float w = ImGui::CalcTextSize(name.c_str()).x + 2 * style.FramePadding.x;
    if (used > 0 && used + style.ItemSpacing.x + w <= width) {
      ImGui::SameLine();
      used += style.ItemSpacing.x;
    } else {
      used = 0;
    }
    if (ImGui::SmallButton(name.c_str())) {
      aps = p.aps;
      changed = true;
    }
    const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
    pattern_buttons_.emplace_back(std::string(p.name), ImVec2(0.5f * (a.x + b.x), 0.5f * (a.y + b.y)));
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s: %s", std::string(p.name).c_str(), std::string(p.description).c_str());
    used += w;
  }
  return changed;
}

}  // namespace pronk::gui
