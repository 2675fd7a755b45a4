// libFuzzer harness: bytes -> decode_safetensors (the container), and a dictionary that decodes
// -> model_from_tensors (the model reader: metadata JSON, shapes, profile, normalizer, weights).
// Bad input must come back as an error value, never a crash, leak, hang or huge allocation.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "core/io/model_file.hpp"
#include "core/io/safetensors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto dict = inbetween::decode_safetensors(std::span<const std::uint8_t>(data, size), "fuzz.safetensors");
  if (!dict) {
    if (dict.message().empty()) std::abort();
    return 0;
  }
  // What decodes re-encodes (sizes were checked on the way in).
  if (auto bytes = inbetween::encode_safetensors(*dict); bytes) {
    auto again = inbetween::decode_safetensors(*bytes, "fuzz-roundtrip.safetensors");
    if (!again || again->tensors.size() != dict->tensors.size()) std::abort();
  }
  auto model = inbetween::model_from_tensors(*dict, "fuzz.safetensors");
  if (!model && model.message().empty()) std::abort();
  return 0;
}
