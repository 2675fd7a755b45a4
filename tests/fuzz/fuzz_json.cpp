// libFuzzer harness: text -> parse_json; a value that parses is written (compact and pretty) and
// parsed again, which must give the same value and the same text.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

#include "core/io/json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto value = inbetween::parse_json(text);
  if (!value) {
    if (value.message().empty()) std::abort();
    return 0;
  }
  const std::string compact = inbetween::write_json(*value);
  auto again = inbetween::parse_json(compact);
  if (!again) std::abort();                                  // what we write we must read
  if (inbetween::write_json(*again) != compact) std::abort();  // and write the same way
  auto pretty = inbetween::parse_json(inbetween::write_json_pretty(*value));
  if (!pretty || inbetween::write_json(*pretty) != compact) std::abort();
  return 0;
}
