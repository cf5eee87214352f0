// Writes the seed inputs that cannot simply be copied from the source tree: the checkpoint
// and history of a real (tiny) optimization of presets/start/pronk_start.json (one
// generation of 4 roll-outs of 0.3 s, the files `pronk optimize` writes), and the APS
// numbers of every shipped preset in fuzz_gait's raw-double encoding.
//   fuzz_make_seeds CORPUS_DIR
#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include "model/robot_model.h"
#include "optimize/gait_optimizer.h"
#include "optimize/history_csv.h"
#include "preset/preset.h"

namespace fs = std::filesystem;
using namespace pronk;

namespace {

void write(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary) << text;
  std::printf("wrote %s (%zu bytes)\n", path.c_str(), text.size());
}

std::string gait_bytes(const gait::ApsParams& a) {
  std::string out(1, '\0');   // mode 0: raw doubles
  a.visit([&](std::string_view, const double& v, const param::Range&) {
    char b[sizeof(double)];
    std::memcpy(b, &v, sizeof v);
    out.append(b, sizeof b);
  });
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_make_seeds CORPUS_DIR\n");
    return 2;
  }
  const fs::path out = argv[1];
  const fs::path source = PRONK_SOURCE_DIR;

  const model::RobotModel robot = model::RobotModel::load_default();
  const preset::Preset start = preset::load(source / "presets/start/pronk_start.json");
  optimize::OptimizationSettings settings = start.optimization;
  settings.evaluations = 8;
  settings.population = 4;
  settings.rollout_seconds = 0.3;
  optimize::GaitOptimizer opt(robot, start.setup(), settings, 1);
  opt.step();
  write(out / "checkpoint/pronk_start_1gen.json", opt.save().dump());
  std::string history = optimize::history_header(opt.space().free_names());
  for (const auto& r : opt.history()) history += optimize::history_row(r);
  write(out / "history/pronk_start_1gen.csv", history);

  for (const auto& entry : fs::directory_iterator(source / "presets")) {
    if (entry.path().extension() != ".json") continue;
    write(out / "gait" / (entry.path().stem().string() + ".bin"), gait_bytes(preset::load(entry.path()).gait));
  }
  return 0;
}
