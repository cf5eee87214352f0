#pragma once
// The keys the GUI's shortcuts read from ImGuiIO::KeysDown (Dear ImGui 1.86 indexes it by
// the platform's key codes). The values are GLFW's, which the GLFW backend writes; the
// headless tests press the same indices. gui_window.cpp checks them against glfw3.h.
namespace pronk::gui::keys {

inline constexpr int kSpace = 32;
inline constexpr int kR = 82;
inline constexpr int kS = 83;
inline constexpr int kY = 89;
inline constexpr int kZ = 90;
inline constexpr int kLeftShift = 340;
inline constexpr int kLeftControl = 341;

}  // namespace pronk::gui::keys
