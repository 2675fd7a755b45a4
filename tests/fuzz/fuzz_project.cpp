// libFuzzer harness: the studio's project file. Text -> parse_json -> project_from_json; a project
// that validates is written back (project_to_json) and must validate again to the same JSON.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "app/studio/state/project_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto json = inbetween::parse_json(text);
  if (!json) return 0;
  auto project = inbetween::studio::project_from_json(*json, "fuzz.project.json");
  if (!project) {
    if (project.message().empty()) std::abort();
    return 0;
  }
  const inbetween::Json written = inbetween::studio::project_to_json(*project);
  auto again = inbetween::studio::project_from_json(written, "fuzz-roundtrip.project.json");
  if (!again) std::abort();  // what the studio writes it must read
  if (inbetween::write_json(inbetween::studio::project_to_json(*again)) != inbetween::write_json(written)) std::abort();
  return 0;
}
