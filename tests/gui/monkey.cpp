#include "monkey.h"

#include <imgui.h>

#include <cctype>
#include <cmath>
#include <sstream>

#include "gait/legs.h"
#include "gui/gait_drag.h"
#include "gui/keys.h"

namespace pronk::test {

namespace {

namespace keys = gui::keys;

// "nan" or "inf" as a word of `text` (any case): how printf shows a NaN or an infinity.
bool shows_non_finite(const std::string& text) {
  std::string low(text);
  for (char& c : low) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* word : {"nan", "inf"}) {
    for (std::size_t at = low.find(word); at != std::string::npos; at = low.find(word, at + 1)) {
      const bool starts = at == 0 || !std::isalpha(static_cast<unsigned char>(low[at - 1]));
      const std::size_t end = at + 3;
      const bool ends = end == low.size() || !std::isalpha(static_cast<unsigned char>(low[end])) ||
                        low.compare(end, 5, "inity") == 0;
      if (starts && ends) return true;
    }
  }
  return false;
}

// What a user may type into a number field: ordinary, huge, tiny, negative, not a number.
const char* const kTyped[] = {"0", "1", "-1", "0.5", "2.75", "100", "-37.5", "1e9", "-1e9", "1e308", "1e999",
                              "1e-300", "nan", "inf", "-inf", "abc", "", "999999999999", "0.0001", "-0"};

}  // namespace

void GuiMonkey::move(ImVec2 p) {
  gui_.move_mouse(p);
  ++events_;
}
void GuiMonkey::button(bool down) {
  gui_.mouse_button(0, down);
  ++events_;
}
void GuiMonkey::key(int glfw_key, bool down) {
  gui_.key(glfw_key, down);
  ++events_;
}
void GuiMonkey::tap(int glfw_key, bool ctrl, bool shift) {
  gui_.tap(glfw_key, ctrl, shift);
  events_ += 2 + 2 * (ctrl + shift);
}
void GuiMonkey::type(const std::string& text) {
  gui_.type(text);
  events_ += 3 * static_cast<long>(text.size());
}

void GuiMonkey::frames(int n) {
  for (int i = 0; i < n && failure_.empty(); ++i) {
    // Wall-clock frame times of a fast and of a struggling machine.
    gui_.frame(uniform(1.0f / 144.0f, 1.0f / 12.0f));
    ++frames_;
    check("frame " + std::to_string(frames_));
  }
}

ImVec2 GuiMonkey::anywhere() {
  return ImVec2(uniform(0.0f, float(gui_.width() - 1)), uniform(0.0f, float(gui_.height() - 1)));
}

void GuiMonkey::log(std::string action) {
  recent_.push_back(std::to_string(actions_) + ": " + std::move(action));
  if (recent_.size() > 12) recent_.pop_front();
}

void GuiMonkey::click_anywhere() {
  const ImVec2 p = anywhere();
  const bool twice = pick(4) == 0;  // a double click opens presets and edits drag fields
  log("click at " + std::to_string(int(p.x)) + "," + std::to_string(int(p.y)) + (twice ? " twice" : ""));
  move(p);
  frames(1);
  for (int i = 0; i < (twice ? 2 : 1); ++i) {
    button(true);
    frames(1);
    button(false);
    frames(1);
  }
}

void GuiMonkey::drag(ImVec2 from, ImVec2 to, int steps) {
  move(from);
  frames(1);
  button(true);
  frames(1);
  for (int i = 1; i <= steps; ++i) {
    const float s = float(i) / float(steps);
    move(ImVec2(from.x + s * (to.x - from.x), from.y + s * (to.y - from.y)));
    frames(1);
  }
  button(false);
  frames(1);
}

void GuiMonkey::drag_gait_diagram() {
  const auto& app = gui_.app();
  const auto& aps = app.setup().gait;
  const auto& ed = app.gait_editor();
  const int leg = pick(gait::kNumLegs);
  const double duty = gait::is_fore(leg) ? aps.duty_fore : aps.duty_hind;
  const double touchdown = gui::touchdown_position(aps, leg);
  ImVec2 from;
  std::string what;
  switch (pick(4)) {
    case 0:
      from = ImVec2(ed.screen_x(aps, leg, touchdown + 0.5 * duty), ed.bar_y(leg));
      what = "bar";
      break;
    case 1:
      from = ImVec2(ed.screen_x(aps, leg, touchdown + duty) - 2.0f, ed.bar_y(leg));
      what = "bar end";
      break;
    case 2:
      from = ImVec2(ed.screen_x(aps, leg, touchdown) + 2.0f, ed.bar_y(leg));
      what = "bar start";
      break;
    default:
      from = ImVec2(ed.cycle_handle_x(), ed.cycle_handle_y(gait::is_fore(leg)));
      what = "cycle handle";
  }
  // Anywhere along the diagram and past both of its ends, and off the row.
  const float w = float(ed.axis_width());
  const ImVec2 to(from.x + uniform(-0.8f * w, 0.8f * w), from.y + uniform(-40.0f, 40.0f));
  log("drag " + what + " of leg " + std::to_string(leg) + " by " + std::to_string(int(to.x - from.x)) + " px");
  drag(from, to, 2 + pick(10));
}

void GuiMonkey::click_named_control() {
  const auto ids = gui_.app().item_ids();
  if (ids.empty()) return click_anywhere();
  const std::string& id = ids[pick(int(ids.size()))];
  log("click " + id);
  click(id);
}

// A parameter's slider dragged, or Ctrl+clicked and typed into; or any number field
// under a random point Ctrl+clicked and typed into.
void GuiMonkey::use_slider() {
  std::vector<std::string> sliders;
  for (const auto& id : gui_.app().item_ids())
    if (id.rfind("param.", 0) == 0) sliders.push_back(id);
  const bool any_field = sliders.empty() || pick(3) == 0;
  const std::string id = any_field ? "" : sliders[pick(int(sliders.size()))];
  const ImVec2 at = any_field ? anywhere() : *gui_.app().item_centre(id);
  if (!any_field && pick(2) == 0) {
    const ImVec2 to(at.x + uniform(-300.0f, 300.0f), at.y + uniform(-5.0f, 5.0f));
    log("drag slider " + id + " by " + std::to_string(int(to.x - at.x)) + " px");
    return drag(at, to, 1 + pick(6));
  }
  const std::string text = kTyped[pick(int(std::size(kTyped)))];
  const bool enter = pick(5) != 0;
  log("ctrl+click " + (any_field ? "at " + std::to_string(int(at.x)) + "," + std::to_string(int(at.y)) : id) +
      ", type '" + text + "'" + (enter ? " Enter" : " Escape"));
  move(at);
  frames(1);
  gui_.modifiers(true, false);
  events_ += 1;
  button(true);
  frames(1);
  button(false);
  gui_.modifiers(false, false);
  events_ += 1;
  frames(1);
  for (int i = 0; i < 12; ++i) tap(keys::kBackspace);
  type(text);
  frames(1);
  tap(enter ? keys::kEnter : keys::kEscape);
  frames(1 + pick(2));
}

void GuiMonkey::undo_redo_storm() {
  const int n = 5 + pick(30);
  log("undo/redo storm of " + std::to_string(n));
  for (int i = 0; i < n; ++i) {
    switch (pick(3)) {
      case 0: tap(keys::kZ, true); break;
      case 1: tap(keys::kZ, true, true); break;
      default: tap(keys::kY, true);
    }
    if (pick(3) == 0) frames(1);
  }
  frames(1);
}

void GuiMonkey::shortcuts() {
  static const int kKeys[] = {keys::kSpace, keys::kR, keys::kEscape, keys::kEnter, keys::kTab, 'A', 'Q', 'W', keys::kS};
  const int k = kKeys[pick(int(std::size(kKeys)))];
  const bool ctrl = pick(3) == 0, shift = pick(4) == 0;
  log("key " + std::to_string(k) + (ctrl ? " ctrl" : "") + (shift ? " shift" : ""));
  tap(k, ctrl, shift);
  frames(1 + pick(2));
}

void GuiMonkey::open_preset() {
  std::vector<std::string> presets;
  for (const auto& id : gui_.app().item_ids())
    if (id.rfind("preset.", 0) == 0) presets.push_back(id);
  const auto tab = gui_.app().item_centre("tab.presets");
  if (!tab) return click_anywhere();
  log("Presets tab");
  click("tab.presets");
  if (presets.empty()) return;
  const std::string id = presets[pick(int(presets.size()))];
  log("double-click " + id);
  move(*gui_.app().item_centre(id));
  frames(1);
  for (int i = 0; i < 2; ++i) {
    button(true);
    gui_.frame(1.0 / 60.0);
    button(false);
    gui_.frame(1.0 / 60.0);
  }
  frames(2);
}

void GuiMonkey::answer_dialog() {
  std::vector<std::string> answers;
  for (const auto& id : gui_.app().item_ids())
    for (const char* dialog : {"close.", "open.", "save_error.", "save_as."})
      if (id.rfind(dialog, 0) == 0) answers.push_back(id);
  if (answers.empty()) return click_anywhere();
  const std::string id = answers[pick(int(answers.size()))];
  log("answer " + id);
  click(id);
}

void GuiMonkey::click(const std::string& id) {
  const auto at = gui_.app().item_centre(id);
  if (!at) return;
  move(*at);
  frames(1);
  button(true);
  frames(1);
  button(false);
  frames(1 + pick(3));
}

// The Optimizer tab, then Start, Pause or Stop: the optimizer thread runs under the
// other actions, and is stopped at random moments.
void GuiMonkey::use_optimizer() {
  static const char* kButtons[] = {"optimizer.start", "optimizer.start", "optimizer.pause", "optimizer.stop",
                                   "optimizer.preview", "optimizer.apply"};
  const std::string id = kButtons[pick(int(std::size(kButtons)))];
  log("Optimizer tab, " + id);
  click("tab.optimizer");
  click(id);
}

void GuiMonkey::drag_anywhere() {
  log("drag anywhere");
  drag(anywhere(), anywhere(), 2 + pick(8));
}

void GuiMonkey::wheel_anywhere() {
  const ImVec2 p = anywhere();
  log("wheel at " + std::to_string(int(p.x)) + "," + std::to_string(int(p.y)));
  move(p);
  gui_.wheel(uniform(-6.0f, 6.0f));
  ++events_;
  frames(1);
}

void GuiMonkey::settle(int limit) {
  for (int i = 0; i < limit && gui_.pending_input() > 0 && failure_.empty(); ++i) frames(1);
}

bool GuiMonkey::step() {
  if (!failure_.empty()) return false;
  ++actions_;
  // A modal dialog takes all input until answered: half the time, answer it.
  if (ImGui::IsPopupOpen("", ImGuiPopupFlags_AnyPopupId | ImGuiPopupFlags_AnyPopupLevel) && pick(2) == 0) {
    ++kinds_["dialog answer"];
    answer_dialog();
    settle(400);
    return failure_.empty();
  }
  // Each kind of action with its share of the rolls (out of 100).
  struct Kind {
    int share;
    const char* name;
    void (GuiMonkey::*act)();
  };
  static const Kind kKinds[] = {
      {14, "click", &GuiMonkey::click_anywhere},    {7, "drag", &GuiMonkey::drag_anywhere},
      {19, "gait drag", &GuiMonkey::drag_gait_diagram}, {18, "named control", &GuiMonkey::click_named_control},
      {16, "slider", &GuiMonkey::use_slider},        {7, "undo/redo storm", &GuiMonkey::undo_redo_storm},
      {7, "shortcut", &GuiMonkey::shortcuts},        {5, "optimizer", &GuiMonkey::use_optimizer},
      {4, "wheel", &GuiMonkey::wheel_anywhere},      {3, "open preset", &GuiMonkey::open_preset},
  };
  int roll = pick(100);
  const Kind* kind = &kKinds[0];
  for (const Kind& k : kKinds) {
    kind = &k;
    if ((roll -= k.share) < 0) break;
  }
  (this->*kind->act)();
  const char* name = kind->name;
  ++kinds_[name];
  // The UI takes a key or button change a frame (InputQueue): let it catch up, so the
  // next action aims at what is on the screen, not at what will be in a hundred frames.
  settle(400);
  return failure_.empty();
}

void GuiMonkey::check(const std::string& when) {
  std::ostringstream bad;
  gui::GuiApp& app = gui_.app();
  rollout::Setup setup = app.setup();
  setup.visit([&](std::string_view name, const double& v, const param::Range& r) {
    if (!r.contains(v)) bad << "parameter " << name << " = " << v << " outside its range; ";
  });
  const auto& s = app.live().sim().state();
  if (!s.base_pose.matrix().allFinite() || !s.base_linear_velocity.allFinite() || !s.base_angular_velocity.allFinite() ||
      !s.q.allFinite() || !s.dq.allFinite() || !s.tau.allFinite())
    bad << "the live simulation's state is not finite; ";
  const auto& opt = app.optimizer_snapshot();
  if (opt.state == gui::RunState::Running) saw_optimizer_running_ = true;
  for (double c : opt.costs)
    if (!std::isfinite(c)) bad << "an optimizer roll-out's cost is " << c << "; ";
  for (double c : opt.best_so_far)
    if (!std::isfinite(c)) bad << "the optimizer's best so far is " << c << "; ";
  const auto& r = opt.report;
  if (!std::isfinite(r.best_cost) || !std::isfinite(r.median_cost) || !std::isfinite(r.sigma))
    bad << "the optimizer's report is not finite; ";
  for (const auto& id : app.item_ids())
    if (const auto text = app.item_text(id); text && shows_non_finite(*text)) bad << id << " shows '" << *text << "'; ";
  if (shows_non_finite(app.status())) bad << "the status shows '" << app.status() << "'; ";
  if (frames_ % 15 == 0 && shows_non_finite(app.live().signals().csv())) bad << "the plots' signals hold NaN or inf; ";
  if (const ImDrawData* d = ImGui::GetDrawData()) {
    for (int l = 0; l < d->CmdListsCount; ++l)
      for (const ImDrawVert& v : d->CmdLists[l]->VtxBuffer)
        if (!std::isfinite(v.pos.x) || !std::isfinite(v.pos.y)) {
          bad << "ImGui drew a vertex at NaN; ";
          l = d->CmdListsCount - 1;
          break;
        }
  }
  if (bad.str().empty()) return;
  std::ostringstream out;
  out << "after action " << actions_ << " (" << when << ", " << events_ << " events): " << bad.str() << "\nlast actions:\n";
  for (const auto& a : recent_) out << "  " << a << "\n";
  failure_ = out.str();
}

}  // namespace pronk::test
