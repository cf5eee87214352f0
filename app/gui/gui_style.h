#pragma once
// The GUI's look: a dark theme and a font sized for the window (15 px at 720 lines, 19 px
// at 1080), set on the current ImGui context before its first frame.
namespace pronk::gui {

// The font size for a window `height` pixels tall.
float font_size_for(int height);
// Loads the font (DejaVu Sans when installed, ImGui's own otherwise) and the theme.
void setup_style(float font_px);

}  // namespace pronk::gui
