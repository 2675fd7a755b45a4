// Named tensors in the safetensors format (model weights, parity fixtures): the layout, an
// atomic writer and a reader that validates everything. Not a tensor library: a Tensor is a
// dtype, a shape and little-endian bytes; the float helpers convert to and from std::vector.
//
// Layout: u64 little-endian N, then N bytes of JSON header
//   {"__metadata__": {str: str}, "name": {"dtype": "F32", "shape": [2, 3],
//    "data_offsets": [begin, end]}, ...}
// padded with spaces to a multiple of 8, then the tensor bytes; offsets are relative to the end
// of the header, and the tensors tile the data exactly (no gaps, no overlap, nothing after).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/result.hpp"

namespace inbetween {

enum class DType { kF16, kF32, kF64, kI32, kI64, kU8 };

std::string_view dtype_name(DType dtype);                    // "F16", "F32", ...
std::optional<DType> dtype_from_name(std::string_view name);  // nullopt for unknown names
std::size_t dtype_size(DType dtype);                          // bytes per element

struct Tensor {
  DType dtype = DType::kF32;
  std::vector<std::int64_t> shape;  // row-major; {} is a scalar (one element)
  std::vector<std::uint8_t> bytes;  // element_count() * dtype_size(dtype) little-endian bytes
  // Product of the shape (1 for a scalar).
  std::int64_t element_count() const;
};

struct TensorDict {
  std::map<std::string, Tensor> tensors;  // sorted by name: the file layout is deterministic
  std::map<std::string, std::string> metadata;
};

// Headers longer than this are rejected as corrupt (the reference implementation's limit).
inline constexpr std::uint64_t kMaxSafetensorsHeaderBytes = 100'000'000;

// Serializes `dict`: tensors in name order, data contiguous in the same order, header padded
// with spaces to 8 bytes. Errors when a tensor's byte count does not match its shape and dtype
// (the message names the tensor), a dimension is negative, or a name is empty or "__metadata__".
Result<std::vector<std::uint8_t>> encode_safetensors(const TensorDict& dict);
// Parses and validates a whole file image. `source` (a file name) starts every error message:
// "model.safetensors: tensor \"e1.0.weight\": ...".
Result<TensorDict> decode_safetensors(std::span<const std::uint8_t> file, std::string_view source);

// Writes `path` atomically: the bytes go to path + ".tmp", which is then renamed over `path`.
// On any error the .tmp file is removed and `path` is left as it was.
Status write_safetensors(const std::filesystem::path& path, const TensorDict& dict);
Result<TensorDict> read_safetensors(const std::filesystem::path& path);

// Stores float or double values (row-major, product(shape) of them) as `stored`, which must be
// F16, F32 or F64; replaces a tensor of the same name. Errors on a size mismatch.
Status put_float_tensor(TensorDict& dict, const std::string& name, std::vector<std::int64_t> shape,
                        std::span<const float> values, DType stored = DType::kF32);
Status put_float_tensor(TensorDict& dict, const std::string& name, std::vector<std::int64_t> shape,
                        std::span<const double> values, DType stored = DType::kF64);

// Reads a F16/F32/F64 tensor whose shape must equal `expected_shape`, converted to float or
// double. Errors name the tensor and say what was missing, which dtype or shape was found.
Result<std::vector<float>> get_float_tensor(const TensorDict& dict, const std::string& name,
                                            const std::vector<std::int64_t>& expected_shape);
Result<std::vector<double>> get_double_tensor(const TensorDict& dict, const std::string& name,
                                              const std::vector<std::int64_t>& expected_shape);

// "(2, 3)", for messages.
std::string shape_to_string(const std::vector<std::int64_t>& shape);

}  // namespace inbetween
