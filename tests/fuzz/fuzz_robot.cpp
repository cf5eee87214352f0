// libFuzzer target: model::parse_description (a robot folder's robot.json) on arbitrary
// text. It returns a description whose URDF is named, whose twelve joint names are set and
// whose figures are finite and inside the ranges robot_description.cpp documents, or throws
// ModelError with one readable line naming the file.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "model/robot_description.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pronk;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz/robot.json";
  model::RobotDescription d;
  try {
    d = model::parse_description(text, "fuzz", source);
  } catch (const model::ModelError& e) {
    fuzz::check_message(e.what(), source);
    return 0;
  }
  fuzz::check(!d.urdf.empty() && !d.name.empty(), "a description without its URDF or name");
  for (const auto& j : d.naming.joints) fuzz::check(!j.empty(), "an empty joint name");
  const auto& f = d.figures;
  fuzz::check(f.controller_clamp_nm > 0 && f.controller_clamp_nm <= 1e4, "controller clamp");
  fuzz::check(f.power_limit_w > 0 && f.power_limit_w <= 1e6 && f.power_penalty_from_w >= 0, "power figures");
  fuzz::check(f.speed_penalty_from_radps >= 0 && std::isfinite(f.speed_penalty_from_radps), "speed penalty");
  fuzz::check(f.fall_height_m >= 0 && f.fall_height_m <= 10, "fall height");
  fuzz::check(f.push_force_n >= 0 && f.step_height_m >= 0 && f.payload_kg >= 0, "stress sizes");
  fuzz::check(f.payload_offset_m.allFinite() && f.payload_offset_m.cwiseAbs().maxCoeff() <= 5, "payload offset");
  return 0;
}
