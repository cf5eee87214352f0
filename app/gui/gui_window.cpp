#include "gui/gui_window.h"

#include "command/robot.h"

#include <glad/gl.h>
// glad first: GLFW must not include a GL header of its own.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "gui/draw_data_merge.h"
#include "gui/glfw_input.h"
#include "gui/gui_app.h"
#include "gui/gui_style.h"
#include "gui/imgui_input.h"
#include "gui/input_queue.h"
#include "gui/window_frame.h"
#include "model/robot_model.h"
#include "preset/preset.h"
#include "render/gl_loader.h"
#include "render/image.h"

namespace pronk::gui {

namespace {

using Clock = std::chrono::steady_clock;

double process_cpu_s() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

double load_average() {
  double l[1] = {0};
  return getloadavg(l, 1) == 1 ? l[0] : -1.0;
}

std::string g_glfw_error;
void on_glfw_error(int, const char* description) { g_glfw_error = description ? description : ""; }

render::Image read_window(int width, int height) {
  render::Image img(width, height);
  std::vector<unsigned char> rgba(std::size_t(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_BACK);
  glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      const unsigned char* s = &rgba[(std::size_t(height - 1 - y) * width + x) * 4];
      std::uint8_t* d = img.pixel(x, y);
      d[0] = s[0];
      d[1] = s[1];
      d[2] = s[2];
    }
  return img;
}

struct FrameStats {
  std::vector<double> frame_s;
  // Where the measured frames went [s]: simulation and UI, the 3-D view, ImGui's drawing,
  // the buffer swap (GL work is finished before each clock reading when measuring).
  double ui_s = 0, scene_s = 0, imgui_s = 0, advance_s = 0, swap_s = 0;
  double cpu_start_s = 0, cpu_end_s = 0;  // of the whole process (llvmpipe's and the optimizer's threads too)
  double sim_start_s = 0, sim_end_s = 0;
  int evals_start = 0, evals_end = 0;
};

void print_benchmark(const FrameStats& st, const GuiApp& app, int width, int height, bool optimizing, int threads) {
  std::vector<double> f = st.frame_s;
  double total = 0;
  for (double x : f) total += x;
  std::sort(f.begin(), f.end());
  const double median = f[f.size() / 2], p95 = f[std::min(f.size() - 1, f.size() * 95 / 100)];
  std::printf("pronk gui benchmark: %dx%d, %zu frames in %.2f s: %.1f fps (mean frame %.2f ms, median %.2f ms, 95th percentile %.2f ms)\n",
              width, height, f.size(), total, f.size() / total, 1000.0 * total / f.size(), 1000.0 * median, 1000.0 * p95);
  std::printf("  simulation: %.2f s simulated in %.2f s of frames (real-time factor %.2f at speed x%.2f)%s\n",
              st.sim_end_s - st.sim_start_s, total, (st.sim_end_s - st.sim_start_s) / total, app.live().speed(),
              app.live().fell() ? ", the robot has fallen" : "");
  if (optimizing)
    std::printf("  optimizer: %d roll-outs during the measurement on %d worker thread%s (%s)\n",
                st.evals_end - st.evals_start, threads, threads == 1 ? "" : "s",
                run_state_name(app.optimizer_snapshot().state));
  const double n = double(f.size());
  if (st.ui_s > 0)
    std::printf("  per frame (GL finished after each phase): UI %.2f ms, 3-D view %.2f ms, ImGui drawing %.2f ms, simulation %.2f ms, swap %.2f ms\n",
                1000 * st.ui_s / n, 1000 * st.scene_s / n, 1000 * st.imgui_s / n, 1000 * st.advance_s / n,
                1000 * st.swap_s / n);
  std::printf("  CPU: %.1f ms per frame over all threads of the process; load average %.2f at the end\n",
              1000 * (st.cpu_end_s - st.cpu_start_s) / n, load_average());
  std::printf("  GL: %s, %s\n", render::gl_version_string().c_str(), render::gl_renderer_string().c_str());
}

}  // namespace

int run_gui_window(const GuiWindowOptions& opt) {
  preset::Preset preset;
  try {
    preset = preset::load(opt.preset);
    if (preset.name.empty()) preset.name = opt.preset.stem().string();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pronk gui: %s\n", e.what());
    return 1;
  }
  model::RobotModel robot;
  try {
    robot = pronk::command::load_robot_for(opt.robot, preset, opt.preset);
  } catch (const pronk::command::CommandError& e) {
    std::fprintf(stderr, "pronk gui: %s\n", e.what());
    return 1;
  }

  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) {
    std::fprintf(stderr, "pronk gui: cannot open a window (%s); without a display use 'pronk render', or run under Xvfb (xvfb-run pronk)\n",
                 g_glfw_error.empty() ? "GLFW did not start" : g_glfw_error.c_str());
    return 1;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(opt.width, opt.height, "pronk", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "pronk gui: cannot open a %dx%d OpenGL 3.3 window (%s)\n", opt.width, opt.height, g_glfw_error.c_str());
    glfwTerminate();
    return 1;
  }
  glfwMakeContextCurrent(window);
  // Unthrottled when measuring; otherwise at the display's rate.
  const bool automated = opt.frames > 0 || opt.benchmark_frames > 0;
  glfwSwapInterval(automated ? 0 : 1);
  int status = 0;
  InputQueue input;  // outlives the callbacks (an exception leaves them until the window goes)
  try {
    render::load_gl(reinterpret_cast<render::GetProcAddress>(glfwGetProcAddress));
    IMGUI_CHECKVERSION();
    ImGui::CreateContext();
    setup_style(font_size_for(opt.height));
    // The backend's callbacks would write key and button states straight into ImGuiIO,
    // where a tap shorter than a frame is lost; the queue hands them out frame by frame.
    ImGui_ImplGlfw_InitForOpenGL(window, false);
    install_input_callbacks(window, input);
    ImGui_ImplOpenGL3_Init("#version 330 core");
    {
      GuiApp app(robot, preset, opt.preset, opt.presets_dir);
      DrawDataMerger merger;
      app.set_optimizer_threads(opt.optimizer_threads);
      app.set_shadows(opt.shadows);
      if (opt.optimizer_budget > 0) app.optimization_settings().evaluations = opt.optimizer_budget;
      if (opt.optimize) {
        app.start_optimizer();
        if (!app.optimizer_error().empty()) throw std::runtime_error("the optimizer did not start: " + app.optimizer_error());
      }
      const int warmup = opt.benchmark_frames > 0 ? 60 : 0;
      const int total_frames = opt.benchmark_frames > 0 ? warmup + opt.benchmark_frames : opt.frames;
      FrameStats stats;
      std::string title;
      auto last = Clock::now();
      for (long frame = 0;; ++frame) {
        glfwPollEvents();
        if (glfwWindowShouldClose(window)) {
          if (automated || app.request_close()) break;
          glfwSetWindowShouldClose(window, GLFW_FALSE);
        }
        if (app.should_close()) break;
        const auto now = Clock::now();
        double dt = std::chrono::duration<double>(now - last).count();
        last = now;
        if (frame == 0 || dt <= 0) dt = 1.0 / 60.0;
        if (frame == warmup && opt.benchmark_frames > 0) {
          stats.sim_start_s = app.live().time_s();
          stats.cpu_start_s = process_cpu_s();
          stats.evals_start = app.optimizer_snapshot().report.evaluations;
        }
        if (frame > warmup && opt.benchmark_frames > 0) stats.frame_s.push_back(dt);

        const bool measuring = opt.benchmark_phases && opt.benchmark_frames > 0 && frame >= warmup;
        auto lap = [&, t0 = Clock::now()](double& acc) mutable {
          if (!measuring) return;
          glFinish();
          const auto t1 = Clock::now();
          acc += std::chrono::duration<double>(t1 - t0).count();
          t0 = t1;
        };
        ImGui_ImplOpenGL3_NewFrame();
        if (frame == 0) use_nearest_font_filter();
        ImGui_ImplGlfw_NewFrame();
        feed_imgui(input.drain(), ImGui::GetIO());
        ImGui::NewFrame();
        app.frame(dt);
        lap(stats.ui_s);
        app.render_scene();
        lap(stats.scene_s);
        ImGui::Render();
        int fw = 0, fh = 0;
        glfwGetFramebufferSize(window, &fw, &fh);
        glViewport(0, 0, fw, fh);
        const ImVec4 bg = clear_color();
        glClearColor(bg.x, bg.y, bg.z, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        app.present_scene(fh);
        ImGui_ImplOpenGL3_RenderDrawData(merger.merge(ImGui::GetDrawData()));
        lap(stats.imgui_s);
        // llvmpipe rasterizes the flushed frame on its threads while this one steps the
        // physics for the next frame; the swap then waits for the pixels.
        glFlush();
        app.advance(dt);
        lap(stats.advance_s);
        const bool last_frame = total_frames > 0 && frame + 1 >= total_frames;
        if (last_frame && !opt.screenshot.empty()) {
          render::write_png(read_window(fw, fh), opt.screenshot);
          std::printf("pronk gui: wrote %s (%dx%d, frame %ld)\n", opt.screenshot.string().c_str(), fw, fh, frame + 1);
        }
        glfwSwapBuffers(window);
        lap(stats.swap_s);
        if (app.title() != title) {
          title = app.title();
          glfwSetWindowTitle(window, title.c_str());
        }
        if (last_frame) {
          if (opt.benchmark_frames > 0) {
            // The last frame's time is taken when it ends.
            stats.frame_s.push_back(std::chrono::duration<double>(Clock::now() - last).count());
            stats.sim_end_s = app.live().time_s();
            stats.cpu_end_s = process_cpu_s();
            stats.evals_end = app.optimizer().snapshot().report.evaluations;
            print_benchmark(stats, app, fw, fh, opt.optimize, opt.optimizer_threads);
          }
          break;
        }
      }
    }
    remove_input_callbacks(window);
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pronk gui: %s\n", e.what());
    status = 1;
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return status;
}

}  // namespace pronk::gui
