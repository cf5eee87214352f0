#include "render_job.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>

#include "command/error.h"
#include "gait/classify.h"
#include "command/engine.h"
#include "command/robot.h"
#include "model/robot_model.h"
#include "render/atomic_file.h"
#include "render/camera.h"
#include "render/contact_sheet.h"
#include "render/offscreen_context.h"
#include "render/overlay_renderer.h"
#include "render/scene_from_state.h"
#include "render/scene_renderer.h"
#include "render/video_writer.h"
#include "preset/preset.h"
#include "frame_workers.h"
#include "render_source.h"

namespace pronk::app {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

// CPU time of every thread of the process (llvmpipe's and x264's included) [s]; the
// drawing processes' is FrameWorkers::drawing_process_cpu_s().
double process_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

[[noreturn]] void fail(const std::string& message) { throw command::CommandError(message); }

// A preset file, or the name of one in presets/ of the source tree ("trot").
std::optional<preset::Preset> load_preset(const std::string& arg, std::string& error) {
  fs::path path(arg);
  std::error_code ec;
  if (!fs::exists(path, ec) && path.extension().empty() && !path.has_parent_path())
    path = fs::path(PRONK_SOURCE_DIR) / "presets" / (arg + ".json");
  if (!fs::is_regular_file(path, ec)) {
    error = "unknown preset " + arg + ": no file " + path.string();
    return std::nullopt;
  }
  try {
    preset::Preset p = preset::load(path);
    if (p.name.empty()) p.name = path.stem().string();
    return p;
  } catch (const preset::PresetError& e) {
    error = e.what();
  } catch (const std::exception& e) {
    error = "cannot read preset " + path.string() + ": " + e.what();
  }
  return std::nullopt;
}

bool parse_size(const std::string& text, int& w, int& h) {
  char x = 0;
  char rest = 0;
  return std::sscanf(text.c_str(), "%d%c%d%c", &w, &x, &h, &rest) == 3 && (x == 'x' || x == 'X');
}

bool has_extension(const std::string& path, const char* ext) {
  std::string e = fs::path(path).extension().string();
  for (char& c : e) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e == ext;
}

// Fore-aft extent of a robot seen from a camera: hip to hip plus a leg.
double robot_size_m(const model::RobotModel& m) {
  return m.leg(0).hip.x() - m.leg(2).hip.x() + m.max_reach(0) + m.leg(0).segment_lengths_m[0];
}

}  // namespace

RenderSummary run_render(const RenderOptions& opt, const std::atomic<bool>& stop, const preset::Preset* loaded) {
  // Everything the user typed is checked before the first frame, so mistakes cost nothing.
  std::string error;
  std::optional<preset::Preset> preset;
  if (loaded) {
    preset = *loaded;
  } else {
    preset = load_preset(opt.preset, error);
    if (!preset) fail(error);
  }
  try {
    command::apply_engine(opt.engine, *preset);
  } catch (const command::CommandError& e) {
    fail(e.what());
  }
  int width = 0, height = 0;
  constexpr int kMinSize = 32;
  if (!parse_size(opt.size, width, height))
    fail("--size " + opt.size + " is not WIDTHxHEIGHT in pixels, e.g. 1280x720");
  if (width < kMinSize || height < kMinSize || width > render::OffscreenContext::kMaxSize ||
      height > render::OffscreenContext::kMaxSize)
    fail("--size " + opt.size + " is outside " + std::to_string(kMinSize) + ".." +
                std::to_string(render::OffscreenContext::kMaxSize) + " pixels per side");
  if (!opt.out.empty() && (width % 2 || height % 2))
    fail("--size " + opt.size + " must be even in both directions for an H.264 (yuv420p) video");
  if (!(opt.seconds > 0 && opt.seconds <= 3600)) fail("--seconds must be in (0, 3600]");
  if (opt.fps < 1 || opt.fps > 240) fail("--fps must be in 1..240");
  const auto view = render::parse_camera_view(opt.camera);
  if (!view)
    fail("--camera " + opt.camera +
                " is neither a view (three-quarter, side, front, top) nor DIST,AZ,EL with distance 0.3..50 m and "
                "elevation 0..89 degrees");
  if (opt.out.empty() && opt.snapshot.empty() && opt.contact_sheet.empty())
    fail("nothing to write: give --out F.mp4, --snapshot F.png or --contact-sheet F.png");
  if (!opt.out.empty() && !has_extension(opt.out, ".mp4")) fail("--out " + opt.out + " must end in .mp4");
  if (!opt.snapshot.empty() && !has_extension(opt.snapshot, ".png"))
    fail("--snapshot " + opt.snapshot + " must end in .png");
  if (!opt.contact_sheet.empty() && !has_extension(opt.contact_sheet, ".png"))
    fail("--contact-sheet " + opt.contact_sheet + " must end in .png");
  std::error_code ec;
  for (const auto& [a, b] : {std::pair{&opt.out, &opt.snapshot}, {&opt.out, &opt.contact_sheet},
                             {&opt.snapshot, &opt.contact_sheet}})
    if (!a->empty() && !b->empty() && fs::weakly_canonical(*a, ec) == fs::weakly_canonical(*b, ec))
      fail("two outputs name the same file " + *a);
  for (const std::string* p : {&opt.out, &opt.snapshot, &opt.contact_sheet}) {
    if (p->empty()) continue;
    try {
      render::check_writable(*p);
    } catch (const render::RenderError& e) {
      fail(e.what());
    }
  }
  const int frames = std::max(1, static_cast<int>(std::lround(opt.seconds * opt.fps)));
  int snapshot_frame = frames - 1;
  if (opt.snapshot_time_s) {
    if (!(*opt.snapshot_time_s >= 0 && *opt.snapshot_time_s <= opt.seconds))
      fail("--snapshot-time must be within 0.." + std::to_string(opt.seconds) + " s of the run");
    snapshot_frame = std::min(frames - 1, static_cast<int>(std::lround(*opt.snapshot_time_s * opt.fps)));
  }
  if (opt.sheet_frames < 1 || opt.sheet_frames > 100) fail("--sheet-frames must be in 1..100");
  if (opt.sheet_columns < 1 || opt.sheet_columns > 20) fail("--sheet-columns must be in 1..20");
  if (opt.msaa < 0 || opt.msaa > 16) fail("--msaa must be in 0..16");
  if (opt.snapshot_msaa < 0 || opt.snapshot_msaa > 16) fail("--snapshot-msaa must be in 0..16");
  if (opt.crf < 0 || opt.crf > 51) fail("--crf must be in 0..51");
  if (opt.threads < 0 || opt.threads > 64) fail("--threads must be in 0..64 (0: one per core)");
  static const char* const kX264Presets[] = {"ultrafast", "superfast", "veryfast", "faster", "fast",
                                             "medium",    "slow",      "slower",   "veryslow"};
  if (!opt.x264_preset.empty() &&
      std::find(std::begin(kX264Presets), std::end(kX264Presets), opt.x264_preset) == std::end(kX264Presets))
    fail("--x264 " + opt.x264_preset + " is not an x264 preset (ultrafast, superfast, veryfast, ..., veryslow)");

  model::RobotModel robot;
  try {
    robot = command::load_robot_for(opt.robot, *preset, opt.preset);
  } catch (const command::CommandError& e) {
    fail(e.what());
  }


  const int threads = opt.threads > 0 ? opt.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  // Each drawer rasterizes its own frames (FrameWorkers), so llvmpipe needs no threads of
  // its own: they would only take turns with the drawers for the cores. More than one
  // drawer draws in child processes, which rasterize at the same time where threads of one
  // process would take turns (frame_process.h).
  if (!std::getenv("LP_NUM_THREADS")) setenv("LP_NUM_THREADS", "0", 0);
  RenderSummary summary;
  summary.frames = frames;
  summary.width = width;
  summary.height = height;
  summary.snapshot_frame = opt.snapshot.empty() ? -1 : snapshot_frame;
  try {
    render::RenderSettings settings;
    settings.shadows = !opt.no_shadows;
    settings.msaa_samples = opt.msaa;
    FrameWorkers workers(threads, width, height, settings, !opt.no_overlay,
                         threads > 1 ? FrameWorkers::DrawIn::Processes : FrameWorkers::DrawIn::Threads, &robot);
    std::unique_ptr<render::VideoWriter> video;
    if (!opt.out.empty()) {
      render::VideoSettings vs;
      vs.width = width;
      vs.height = height;
      vs.fps = opt.fps;
      vs.crf = opt.crf;
      vs.preset = opt.x264_preset.empty() ? "veryfast" : opt.x264_preset;
      if (opt.x264_preset.empty()) vs.x264_params = "subme=1";
      video = std::make_unique<render::VideoWriter>(opt.out, vs);
    }
    std::unique_ptr<StateSource> source = make_state_source(robot, *preset, opt.standing);
    const gait::ApsParams& aps = preset->gait;
    const std::string gait_label(gait::class_label(gait::classify(aps)));
    // "static_walk · static walk (lateral sequence)"; just "trot" where the two agree.
    std::string plain_name = preset->name;
    std::replace(plain_name.begin(), plain_name.end(), '_', ' ');
    std::string title = plain_name == gait_label ? preset->name : preset->name + "  \u00b7  " + gait_label;
    // Another robot than StarlETH says which.
    if (!robot.source_dir().empty() && robot.source_dir() != model::RobotModel::default_urdf_path().parent_path())
      title = robot.name() + "  \u00b7  " + title;
    if (!opt.quiet)
      std::fprintf(stderr, "pronk render: %s (%s), %s; %d frames of %dx%d at %d fps on %s, %s\n",
                   preset->name.c_str(), gait_label.c_str(), source->description().c_str(), frames, width, height,
                   opt.fps, workers.renderer_name().c_str(),
                   threads == 1 ? "drawn on one thread" : (std::to_string(threads) + " drawing processes").c_str());

    // The named views frame StarlETH; another robot is framed at its own size (a ratio of
    // exactly 1 for StarlETH, whose pictures stay as they were).
    render::CameraView framed = *view;
    double target_height = 0.3;
    if (opt.camera.find(',') == std::string::npos) {
      const double k = robot_size_m(robot) / robot_size_m(model::RobotModel::load_default());
      framed.distance_m *= k;
      target_height *= k;
    }
    render::FollowCamera camera(framed, target_height);
    render::SceneOptions scene_options;
    scene_options.force_arrows = opt.forces;
    scene_options.foot_trails = opt.trails;
    render::FootTrails trails(scene_options.trail_seconds);
    gait::ContactStrip strip;
    const std::vector<int> picks =
        opt.contact_sheet.empty() ? std::vector<int>{} : render::contact_sheet_picks(frames, opt.sheet_frames);
    std::vector<render::Image> sheet_tiles;
    render::Image snapshot;
    DrawnFrame drawn;
    double sim_s = 0;
    const auto start = Clock::now();
    const double cpu_start = process_cpu_s() + workers.drawing_process_cpu_s();
    auto last_report = start;
    std::size_t next_pick = 0;
    // The oldest frame in flight goes to the video, snapshot and sheet, in frame order.
    auto take_one = [&] {
      workers.take(drawn);
      if (!drawn.snapshot.empty()) std::swap(snapshot, drawn.snapshot);
      if (video) video->swap_in_frame(drawn.yuv);
      if (next_pick < picks.size() && picks[next_pick] == drawn.index) {
        sheet_tiles.push_back(render::downscale(drawn.image, opt.sheet_tile_width));
        ++next_pick;
      }
      const auto now = Clock::now();
      if (!opt.quiet && (std::chrono::duration<double>(now - last_report).count() > 1.0 || drawn.index + 1 == frames)) {
        last_report = now;
        const double wall = std::chrono::duration<double>(now - start).count();
        std::fprintf(stderr, "pronk render: frame %d/%d (%3.0f%%), %.1f frames/s\n", drawn.index + 1, frames,
                     100.0 * (drawn.index + 1) / frames, (drawn.index + 1) / wall);
      }
    };
    for (int i = 0; i < frames; ++i) {
      if (stop) throw render::RenderError("interrupted; no output was written");
      const double t = double(i) / opt.fps;
      const auto t0 = Clock::now();
      const SourceFrame f = source->advance_to(t);
      const sim::RobotState& state = *f.state;
      trails.add(state);
      std::array<bool, gait::kNumLegs> contact{};
      for (int leg = 0; leg < gait::kNumLegs; ++leg) contact[leg] = state.feet[leg].contact;
      strip.add(f.aps, f.gait, contact);
      sim_s += std::chrono::duration<double>(Clock::now() - t0).count();

      FrameJob job;
      job.index = i;
      job.scene = render::scene_from_state(robot, state, source->terrain(), scene_options, &trails);
      job.camera = camera.update(state.base_pose.translation(), 1.0 / opt.fps);
      render::OverlayInfo& info = job.info;
      // An automatic gait names the class it runs, frame by frame.
      info.title = preset->family.empty()
                       ? title
                       : preset->name + "  \u00b7  " + std::string(gait::class_label(gait::classify(f.pattern)));
      info.subtitle = source->description();
      if (f.fell) info.subtitle += "; fell";
      info.time_s = t;
      // Rounded to the centimetre per second shown, so that a standing robot reads 0.00.
      info.speed_mps = std::round(state.base_linear_velocity.x() * 100.0) / 100.0 + 0.0;
      info.aps = f.aps;
      info.gait = f.gait;
      job.strip = strip;
      // The snapshot is one picture, not a stream: it gets its own multisampled render.
      if (i == snapshot_frame && !opt.snapshot.empty()) job.snapshot_msaa = opt.snapshot_msaa;
      job.want_yuv = video != nullptr;
      job.want_rgb = std::find(picks.begin(), picks.end(), i) != picks.end();
      if (workers.in_flight() == workers.capacity()) take_one();
      workers.submit(std::move(job));
    }
    while (workers.in_flight() > 0) {
      if (stop) throw render::RenderError("interrupted; no output was written");
      take_one();
    }
    if (video) video->finish();
    if (!opt.snapshot.empty()) render::write_png(snapshot, opt.snapshot);
    if (!opt.contact_sheet.empty())
      render::write_png(render::contact_sheet(sheet_tiles, opt.sheet_columns, opt.sheet_tile_width), opt.contact_sheet);
    const double wall = std::chrono::duration<double>(Clock::now() - start).count();
    summary.wall_s = wall;
    summary.simulation_s = sim_s;
    if (!opt.quiet) {
      if (video) std::printf("wrote %s: %d frames %dx%d at %d fps\n", opt.out.c_str(), frames, width, height, opt.fps);
      if (!opt.snapshot.empty()) std::printf("wrote %s: frame %d (t = %.2f s)\n", opt.snapshot.c_str(), snapshot_frame,
                                             double(snapshot_frame) / opt.fps);
      if (!opt.contact_sheet.empty())
        std::printf("wrote %s: %zu frames\n", opt.contact_sheet.c_str(), sheet_tiles.size());
      // Encoding overlaps rendering on its own thread, so the throughput of the two is the
      // wall time without the simulation's share.
      const double cpu_ms = (process_cpu_s() + workers.drawing_process_cpu_s() - cpu_start) * 1e3 / frames;
      std::printf("%d frames in %.2f s (%.1f frames/s); render%s %.1f frames/s without the simulation's %.2f s; "
                  "CPU %.1f ms per frame\n",
                  frames, wall, frames / wall, video ? " + encode" : "", frames / std::max(wall - sim_s, 1e-9), sim_s,
                  cpu_ms);
    }
  } catch (const render::RenderError& e) {
    fail(e.what());
  } catch (const std::exception& e) {
    fail(e.what());
  }
  return summary;
}

}  // namespace pronk::app
