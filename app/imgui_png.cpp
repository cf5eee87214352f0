#include "imgui_png.h"

#include <glad/gl.h>
#include <imgui.h>
#include <imgui_impl_opengl3.h>

#include <cmath>
#include <cstdio>

#include "render/offscreen_context.h"

namespace pronk::app {

render::Image draw_imgui_image(int w, int h, const std::function<void()>& draw) {
  render::OffscreenContext context(w, h);
  ImGuiContext* imgui = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;
  io.DisplaySize = ImVec2(float(w), float(h));
  const float scale = float(h) / 800.0f;
  ImFontConfig font;
  font.SizePixels = std::round(15.0f * scale);
  if (FILE* f = std::fopen("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "rb")) {
    std::fclose(f);
    io.Fonts->AddFontFromFileTTF("/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", font.SizePixels);
  } else {
    io.Fonts->AddFontDefault(&font);
  }
  ImGui::StyleColorsDark();
  ImGui_ImplOpenGL3_Init("#version 330 core");
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  ImGui::SetNextWindowPos(ImVec2(0, 0));
  ImGui::SetNextWindowSize(io.DisplaySize);
  ImGui::Begin("plot", nullptr, ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoBackground);
  draw();
  ImGui::End();
  ImGui::Render();
  glViewport(0, 0, w, h);
  glClearColor(0.09f, 0.10f, 0.12f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  render::Image image = context.read_pixels();
  ImGui_ImplOpenGL3_Shutdown();
  ImGui::DestroyContext(imgui);
  return image;
}

}  // namespace pronk::app
