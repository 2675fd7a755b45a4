// safetensors encode/decode with full validation, atomic file writing, float helpers.
// The layout and error contract are in core/io/safetensors.hpp.
#include "core/io/safetensors.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <system_error>
#include <utility>

#include "core/io/half.hpp"
#include "core/io/json.hpp"
#include "core/io/text_file.hpp"

namespace inbetween {

// Tensor bytes are copied with memcpy, which is only right on a little-endian host.
static_assert(std::endian::native == std::endian::little, "safetensors I/O assumes little-endian");

std::string_view dtype_name(DType dtype) {
  switch (dtype) {
    case DType::kF16: return "F16";
    case DType::kF32: return "F32";
    case DType::kF64: return "F64";
    case DType::kI32: return "I32";
    case DType::kI64: return "I64";
    case DType::kU8: return "U8";
  }
  return "?";
}

std::optional<DType> dtype_from_name(std::string_view name) {
  for (DType d : {DType::kF16, DType::kF32, DType::kF64, DType::kI32, DType::kI64, DType::kU8})
    if (dtype_name(d) == name) return d;
  return std::nullopt;
}

std::size_t dtype_size(DType dtype) {
  switch (dtype) {
    case DType::kF16: return 2;
    case DType::kF32: return 4;
    case DType::kF64: return 8;
    case DType::kI32: return 4;
    case DType::kI64: return 8;
    case DType::kU8: return 1;
  }
  return 0;
}

std::int64_t Tensor::element_count() const {
  std::int64_t n = 1;
  for (std::int64_t d : shape) n *= d;
  return n;
}

std::string shape_to_string(const std::vector<std::int64_t>& shape) {
  std::string s = "(";
  for (std::size_t k = 0; k < shape.size(); ++k) {
    if (k > 0) s += ", ";
    s += std::to_string(shape[k]);
  }
  if (shape.size() == 1) s += ",";
  return s + ")";
}

namespace {

constexpr std::string_view kMetadataKey = "__metadata__";
constexpr std::size_t kLengthPrefixBytes = 8;
constexpr std::size_t kHeaderAlignment = 8;
// Integers in the header are JSON numbers (doubles): exact only below 2^53.
constexpr double kMaxExactInteger = 9007199254740992.0;

std::string in_quotes(std::string_view name) {
  std::string s(1, '"');
  s.append(name);
  s.push_back('"');
  return s;
}

// Product of dims times the element size, or nullopt on a negative dim or u64 overflow.
std::optional<std::uint64_t> byte_count(const std::vector<std::int64_t>& shape, DType dtype) {
  std::uint64_t n = dtype_size(dtype);
  for (std::int64_t d : shape) {
    if (d < 0) return std::nullopt;
    const auto ud = static_cast<std::uint64_t>(d);
    if (ud != 0 && n > std::numeric_limits<std::uint64_t>::max() / ud) return std::nullopt;
    n *= ud;
  }
  return n;
}

// A JSON number that is a non-negative integer exactly representable as a double.
std::optional<std::uint64_t> as_index(const Json& v) {
  if (!v.is_number()) return std::nullopt;
  const double x = v.as_number();
  if (!(x >= 0.0) || x >= kMaxExactInteger || x != std::floor(x)) return std::nullopt;
  return static_cast<std::uint64_t>(x);
}

struct Entry {  // one tensor's header entry, validated on its own
  std::string name;
  DType dtype;
  std::vector<std::int64_t> shape;
  std::uint64_t begin;
  std::uint64_t end;
};

// Validates one header entry; `where` is "file: tensor \"name\"".
Result<Entry> parse_entry(const std::string& name, const Json& info, std::uint64_t data_bytes,
                          const std::string& where) {
  if (!info.is_object())
    return Error{where + ": expected an object, found " + json_type_name(info.type())};
  for (const auto& [key, value] : info.as_object())
    if (key != "dtype" && key != "shape" && key != "data_offsets")
      return Error{where + ": unknown key " + in_quotes(key)};

  const Json* dtype = info.find("dtype");
  if (!dtype) return Error{where + ": missing \"dtype\""};
  if (!dtype->is_string()) return Error{where + ": \"dtype\" must be a string"};
  const std::optional<DType> parsed_dtype = dtype_from_name(dtype->as_string());
  if (!parsed_dtype)
    return Error{where + ": unsupported dtype " + in_quotes(dtype->as_string()) +
                 " (expected F16, F32, F64, I32, I64 or U8)"};

  const Json* shape = info.find("shape");
  if (!shape) return Error{where + ": missing \"shape\""};
  if (!shape->is_array()) return Error{where + ": \"shape\" must be an array"};
  std::vector<std::int64_t> dims;
  for (const Json& d : shape->as_array()) {
    const std::optional<std::uint64_t> dim = as_index(d);
    if (!dim) return Error{where + ": \"shape\" must hold non-negative integers"};
    dims.push_back(static_cast<std::int64_t>(*dim));
  }

  const Json* offsets = info.find("data_offsets");
  if (!offsets) return Error{where + ": missing \"data_offsets\""};
  if (!offsets->is_array() || offsets->as_array().size() != 2)
    return Error{where + ": \"data_offsets\" must be an array [begin, end]"};
  const std::optional<std::uint64_t> begin = as_index(offsets->as_array()[0]);
  const std::optional<std::uint64_t> end = as_index(offsets->as_array()[1]);
  if (!begin || !end) return Error{where + ": \"data_offsets\" must hold non-negative integers"};
  if (*begin > *end)
    return Error{where + ": data_offsets [" + std::to_string(*begin) + ", " + std::to_string(*end) +
                 "] end before they begin"};
  if (*end > data_bytes)
    return Error{where + ": data_offsets end " + std::to_string(*end) + " is past the " +
                 std::to_string(data_bytes) + " data bytes of the file"};

  const std::optional<std::uint64_t> expected = byte_count(dims, *parsed_dtype);
  if (!expected) return Error{where + ": shape " + shape_to_string(dims) + " is too large"};
  if (*expected != *end - *begin)
    return Error{where + ": shape " + shape_to_string(dims) + " of " + dtype->as_string() + " needs " +
                 std::to_string(*expected) + " bytes but data_offsets [" + std::to_string(*begin) +
                 ", " + std::to_string(*end) + "] hold " + std::to_string(*end - *begin)};
  return Entry{name, *parsed_dtype, std::move(dims), *begin, *end};
}

void append_u64_le(std::uint64_t v, std::vector<std::uint8_t>& out) {
  for (int k = 0; k < 8; ++k) out.push_back(static_cast<std::uint8_t>(v >> (8 * k)));
}

template <class T>
Status put_values(TensorDict& dict, const std::string& name, std::vector<std::int64_t> shape,
                  std::span<const T> values, DType stored) {
  if (stored != DType::kF16 && stored != DType::kF32 && stored != DType::kF64)
    return Error{"tensor " + in_quotes(name) + ": cannot store floats as " + std::string(dtype_name(stored))};
  Tensor t;
  t.dtype = stored;
  t.shape = std::move(shape);
  const std::optional<std::uint64_t> bytes = byte_count(t.shape, stored);
  if (!bytes || *bytes / dtype_size(stored) != values.size())
    return Error{"tensor " + in_quotes(name) + ": shape " + shape_to_string(t.shape) + " does not hold " +
                 std::to_string(values.size()) + " values"};
  t.bytes.resize(*bytes);
  std::uint8_t* out = t.bytes.data();
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (stored == DType::kF16) {
      const std::uint16_t h = float_to_half(static_cast<float>(values[k]));
      std::memcpy(out + 2 * k, &h, 2);
    } else if (stored == DType::kF32) {
      const auto f = static_cast<float>(values[k]);
      std::memcpy(out + 4 * k, &f, 4);
    } else {
      const auto d = static_cast<double>(values[k]);
      std::memcpy(out + 8 * k, &d, 8);
    }
  }
  dict.tensors[name] = std::move(t);
  return Status::ok();
}

template <class T>
Result<std::vector<T>> get_values(const TensorDict& dict, const std::string& name,
                                  const std::vector<std::int64_t>& expected_shape) {
  const auto it = dict.tensors.find(name);
  if (it == dict.tensors.end()) return Error{"tensor " + in_quotes(name) + " is missing"};
  const Tensor& t = it->second;
  if (t.dtype != DType::kF16 && t.dtype != DType::kF32 && t.dtype != DType::kF64)
    return Error{"tensor " + in_quotes(name) + ": expected a float dtype (F16, F32, F64), found " +
                 std::string(dtype_name(t.dtype))};
  if (t.shape != expected_shape)
    return Error{"tensor " + in_quotes(name) + ": expected shape " + shape_to_string(expected_shape) +
                 ", found " + shape_to_string(t.shape)};
  const std::size_t n = static_cast<std::size_t>(t.element_count());
  if (t.bytes.size() != n * dtype_size(t.dtype))
    return Error{"tensor " + in_quotes(name) + ": byte count does not match its shape"};
  std::vector<T> values(n);
  const std::uint8_t* in = t.bytes.data();
  for (std::size_t k = 0; k < n; ++k) {
    if (t.dtype == DType::kF16) {
      std::uint16_t h = 0;
      std::memcpy(&h, in + 2 * k, 2);
      values[k] = static_cast<T>(half_to_float(h));
    } else if (t.dtype == DType::kF32) {
      float f = 0;
      std::memcpy(&f, in + 4 * k, 4);
      values[k] = static_cast<T>(f);
    } else {
      double d = 0;
      std::memcpy(&d, in + 8 * k, 8);
      values[k] = static_cast<T>(d);
    }
  }
  return values;
}

}  // namespace

Result<std::vector<std::uint8_t>> encode_safetensors(const TensorDict& dict) {
  Json header = Json::object();
  if (!dict.metadata.empty()) {
    Json meta = Json::object();
    for (const auto& [key, value] : dict.metadata) meta.set(key, value);
    header.set(std::string(kMetadataKey), std::move(meta));
  }
  std::uint64_t offset = 0;
  for (const auto& [name, t] : dict.tensors) {
    if (name.empty() || name == kMetadataKey)
      return Error{"tensor name " + in_quotes(name) + " is not allowed"};
    const std::optional<std::uint64_t> bytes = byte_count(t.shape, t.dtype);
    if (!bytes) return Error{"tensor " + in_quotes(name) + ": invalid shape " + shape_to_string(t.shape)};
    if (*bytes != t.bytes.size())
      return Error{"tensor " + in_quotes(name) + ": shape " + shape_to_string(t.shape) + " of " +
                   std::string(dtype_name(t.dtype)) + " needs " + std::to_string(*bytes) +
                   " bytes, holds " + std::to_string(t.bytes.size())};
    Json::Array shape;
    for (std::int64_t d : t.shape) shape.emplace_back(static_cast<double>(d));
    Json info = Json::object();
    info.set("dtype", dtype_name(t.dtype));
    info.set("shape", std::move(shape));
    info.set("data_offsets", Json(Json::Array{Json(offset), Json(offset + *bytes)}));
    header.set(name, std::move(info));
    offset += *bytes;
  }
  if (static_cast<double>(offset) >= kMaxExactInteger) return Error{"tensor data is too large"};
  std::string text = write_json(header);
  text.append((kHeaderAlignment - text.size() % kHeaderAlignment) % kHeaderAlignment, ' ');

  std::vector<std::uint8_t> out;
  out.reserve(kLengthPrefixBytes + text.size() + offset);
  append_u64_le(text.size(), out);
  out.insert(out.end(), text.begin(), text.end());
  for (const auto& [name, t] : dict.tensors) out.insert(out.end(), t.bytes.begin(), t.bytes.end());
  return out;
}

Result<TensorDict> decode_safetensors(std::span<const std::uint8_t> file, std::string_view source) {
  const std::string src(source);
  if (file.size() < kLengthPrefixBytes)
    return Error{src + ": file is " + std::to_string(file.size()) +
                 " bytes, shorter than the 8-byte header length"};
  std::uint64_t header_bytes = 0;
  for (int k = 7; k >= 0; --k) header_bytes = (header_bytes << 8) | file[static_cast<std::size_t>(k)];
  if (header_bytes > kMaxSafetensorsHeaderBytes)
    return Error{src + ": header length " + std::to_string(header_bytes) + " is absurd (limit " +
                 std::to_string(kMaxSafetensorsHeaderBytes) + "); not a safetensors file?"};
  if (header_bytes > file.size() - kLengthPrefixBytes)
    return Error{src + ": header length " + std::to_string(header_bytes) + " is larger than the " +
                 std::to_string(file.size() - kLengthPrefixBytes) + " bytes after the length"};
  const std::string_view text(reinterpret_cast<const char*>(file.data() + kLengthPrefixBytes),
                              static_cast<std::size_t>(header_bytes));
  Result<Json> header = parse_json(text);
  if (!header) return Error{src + ": header is not valid JSON: " + header.message()};
  if (!header->is_object())
    return Error{src + ": header must be a JSON object, found " + json_type_name(header->type())};

  const std::size_t data_start = kLengthPrefixBytes + static_cast<std::size_t>(header_bytes);
  const std::uint64_t data_bytes = file.size() - data_start;
  TensorDict dict;
  std::vector<Entry> entries;
  for (const auto& [name, value] : header->as_object()) {
    if (name == kMetadataKey) {
      if (!value.is_object()) return Error{src + ": \"__metadata__\" must be an object"};
      for (const auto& [key, text_value] : value.as_object()) {
        if (!text_value.is_string())
          return Error{src + ": __metadata__ " + in_quotes(key) + " must be a string, found " +
                       json_type_name(text_value.type())};
        dict.metadata[key] = text_value.as_string();
      }
      continue;
    }
    const std::string where = src + ": tensor " + in_quotes(name);
    if (name.empty()) return Error{where + ": empty tensor name"};
    Result<Entry> entry = parse_entry(name, value, data_bytes, where);
    if (!entry) return entry.error();
    entries.push_back(std::move(entry).value());
  }

  // The tensors must tile [0, data_bytes): sorted by offset, each begins where the last ended.
  std::vector<const Entry*> by_offset;
  for (const Entry& e : entries) by_offset.push_back(&e);
  std::sort(by_offset.begin(), by_offset.end(), [](const Entry* a, const Entry* b) {
    return std::pair(a->begin, a->end) < std::pair(b->begin, b->end);
  });
  std::uint64_t covered = 0;
  const Entry* previous = nullptr;
  for (const Entry* e : by_offset) {
    if (e->begin < covered)
      return Error{src + ": tensor " + in_quotes(e->name) + " overlaps tensor " + in_quotes(previous->name)};
    if (e->begin > covered)
      return Error{src + ": tensor data has a gap of " + std::to_string(e->begin - covered) +
                   " bytes before tensor " + in_quotes(e->name)};
    covered = e->end;
    previous = e;
  }
  if (covered != data_bytes)
    return Error{src + ": " + std::to_string(data_bytes - covered) +
                 " bytes after the last tensor are not covered by any data_offsets"};

  for (Entry& e : entries) {
    Tensor t;
    t.dtype = e.dtype;
    t.shape = std::move(e.shape);
    const auto first = file.begin() + static_cast<std::ptrdiff_t>(data_start + e.begin);
    t.bytes.assign(first, first + static_cast<std::ptrdiff_t>(e.end - e.begin));
    dict.tensors.emplace(e.name, std::move(t));
  }
  return dict;
}

Status write_safetensors(const std::filesystem::path& path, const TensorDict& dict) {
  Result<std::vector<std::uint8_t>> bytes = encode_safetensors(dict);
  if (!bytes) return Error{path.string() + ": " + bytes.message()};
  return write_file_atomic(path, std::span<const std::uint8_t>(*bytes));
}

Result<TensorDict> read_safetensors(const std::filesystem::path& path) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(path, ec);  // fails for folders too
  if (ec) return Error{path.string() + ": cannot open: " + ec.message()};
  std::ifstream in(path, std::ios::binary);
  if (!in) return Error{path.string() + ": cannot open for reading"};
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(size));
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(size));
  if (!in || in.gcount() != static_cast<std::streamsize>(size))
    return Error{path.string() + ": read failed after " + std::to_string(in.gcount()) + " of " +
                 std::to_string(size) + " bytes"};
  return decode_safetensors(bytes, path.string());
}

Status put_float_tensor(TensorDict& dict, const std::string& name, std::vector<std::int64_t> shape,
                        std::span<const float> values, DType stored) {
  return put_values<float>(dict, name, std::move(shape), values, stored);
}

Status put_float_tensor(TensorDict& dict, const std::string& name, std::vector<std::int64_t> shape,
                        std::span<const double> values, DType stored) {
  return put_values<double>(dict, name, std::move(shape), values, stored);
}

Result<std::vector<float>> get_float_tensor(const TensorDict& dict, const std::string& name,
                                            const std::vector<std::int64_t>& expected_shape) {
  return get_values<float>(dict, name, expected_shape);
}

Result<std::vector<double>> get_double_tensor(const TensorDict& dict, const std::string& name,
                                              const std::vector<std::int64_t>& expected_shape) {
  return get_values<double>(dict, name, expected_shape);
}

}  // namespace inbetween
