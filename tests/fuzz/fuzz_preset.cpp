// libFuzzer target: preset::parse on arbitrary text. It either returns a valid preset
// that survives a save/parse round trip unchanged, or throws PresetError whose every
// message is one readable line naming the file; anything else (another exception, a
// crash, a sanitizer report, a hang) is a bug.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_check.h"
#include "preset/preset.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace pronk;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::string source = "fuzz.json";
  preset::Preset p;
  try {
    p = preset::parse(text, source);
  } catch (const preset::PresetError& e) {
    fuzz::check(!e.errors().empty(), "PresetError without a field error");
    for (const auto& f : e.errors()) fuzz::check_message(source + ": " + f.message, source);
    return 0;
  }
  fuzz::check(p.validate().empty(), "parse returned a preset that does not validate");
  const std::string again = preset::to_json_text(p);
  try {
    fuzz::check(preset::parse(again, source) == p, "save/parse round trip changed the preset", again);
  } catch (const preset::PresetError& e) {
    fuzz::fail("the saved preset does not parse", e.what());
  }
  return 0;
}
