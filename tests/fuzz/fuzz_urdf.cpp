// libFuzzer target: RobotModel::parse (urdfdom plus pronk's checks) on arbitrary text.
// It returns a four-legged model whose every number is finite and physically possible, or
// throws ModelError with one readable line naming the file.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "model/robot_model.h"

namespace {

using namespace pronk;

void check_finite(const Eigen::MatrixXd& m, const char* what) { fuzz::check(m.allFinite(), what); }

void check_model(const model::RobotModel& m) {
  fuzz::check(std::isfinite(m.total_mass()) && m.total_mass() > 0, "total mass not finite and > 0");
  check_finite(m.base().com, "base CoM not finite");
  check_finite(m.base().inertia, "base inertia not finite");
  for (const auto& leg : m.legs()) {
    for (const auto& j : leg.joints) {
      fuzz::check(std::isfinite(j.lower_rad) && std::isfinite(j.upper_rad) && j.lower_rad < j.upper_rad, "joint range");
      fuzz::check(std::isfinite(j.effort_nm) && j.effort_nm > 0 && std::isfinite(j.velocity_radps) && j.velocity_radps > 0,
                  "joint effort or velocity limit");
      check_finite(j.origin, "joint origin not finite");
    }
    for (const auto& l : leg.links) {
      fuzz::check(std::isfinite(l.mass_kg) && l.mass_kg >= 0, "link mass");
      check_finite(l.com, "link CoM not finite");
      check_finite(l.inertia, "link inertia not finite");
    }
    // HAA to HFE may be 0 down the leg when the HFE sits beside the HAA (the A1).
    const auto& len = leg.segment_lengths_m;
    fuzz::check(std::isfinite(len[0]) && len[0] >= 0 && std::isfinite(leg.lateral_offset_m), "hip offsets");
    fuzz::check(len[0] > 0 || leg.lateral_offset_m != 0, "HFE on the HAA joint");
    for (int k = 1; k < 3; ++k) fuzz::check(std::isfinite(len[k]) && len[k] > 0, "segment length not finite and > 0");
    fuzz::check(std::isfinite(leg.foot_radius_m) && leg.foot_radius_m > 0, "foot radius");
  }
  for (const auto& g : m.geometry())
    for (const auto* shapes : {&g.visuals, &g.collisions})
      for (const auto& s : *shapes) {
        fuzz::check(s.size.allFinite() && (s.size.array() > 0).all(), "shape size not finite and > 0");
        fuzz::check(s.origin.matrix().allFinite(), "shape origin not finite");
      }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz.urdf";
  try {
    check_model(model::RobotModel::parse(text, source));
  } catch (const model::ModelError& e) {
    fuzz::check_message(e.what(), source);
  }
  return 0;
}
