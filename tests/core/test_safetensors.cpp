// Tests for core/safetensors and core/half: files built byte by byte, exact writer output,
// every malformed-input error, atomic writes, float helpers and exact fp16 conversions.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

#include "core/io/half.hpp"
#include "core/io/safetensors.hpp"
#include "test_support.hpp"

namespace inbetween {
namespace {

using Bytes = std::vector<std::uint8_t>;

// A file image: u64 little-endian header length, header text as given, then `data`.
Bytes file_image(std::string_view header, const Bytes& data) {
  Bytes out;
  for (int k = 0; k < 8; ++k) out.push_back(static_cast<std::uint8_t>(header.size() >> (8 * k)));
  out.insert(out.end(), header.begin(), header.end());
  out.insert(out.end(), data.begin(), data.end());
  return out;
}

std::string decode_error(const Bytes& file) {
  Result<TensorDict> r = decode_safetensors(file, "bad.safetensors");
  EXPECT_FALSE(r.is_ok()) << "decoded but should not";
  return r.is_ok() ? std::string() : r.message();
}

Bytes read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return Bytes(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Two tensors as the format's README draws them, built without our writer:
// "weight" F32 (2,) = [1.0, -2.0] at [0, 8) and "step" I64 scalar = 7 at [8, 16).
const char kHandHeader[] =
    R"({"__metadata__":{"format":"pt"},"weight":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},)"
    R"("step":{"dtype":"I64","shape":[],"data_offsets":[8,16]}})";
const Bytes kHandData = {0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0xC0,   // 1.0f, -2.0f
                         0x07, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00};  // 7 as i64

TEST(Safetensors, ReadsHandBuiltFile) {
  Result<TensorDict> r = decode_safetensors(file_image(kHandHeader, kHandData), "hand.safetensors");
  ASSERT_TRUE(r.is_ok()) << r.message();
  EXPECT_EQ(r->metadata.at("format"), "pt");
  ASSERT_EQ(r->tensors.size(), 2u);
  const Tensor& w = r->tensors.at("weight");
  EXPECT_EQ(w.dtype, DType::kF32);
  EXPECT_EQ(w.shape, std::vector<std::int64_t>{2});
  Result<std::vector<float>> values = get_float_tensor(*r, "weight", {2});
  ASSERT_TRUE(values.is_ok()) << values.message();
  EXPECT_EQ(*values, (std::vector<float>{1.0f, -2.0f}));
  const Tensor& step = r->tensors.at("step");
  EXPECT_EQ(step.dtype, DType::kI64);
  EXPECT_TRUE(step.shape.empty());
  EXPECT_EQ(step.element_count(), 1);
  std::int64_t s = 0;
  std::memcpy(&s, step.bytes.data(), 8);
  EXPECT_EQ(s, 7);
}

TEST(Safetensors, WritesExactLayout) {
  TensorDict d;
  d.metadata["format"] = "pt";
  ASSERT_TRUE(put_float_tensor(d, "weight", {2}, std::vector<float>{1.0f, -2.0f}));
  Tensor step{DType::kI64, {}, {0x07, 0, 0, 0, 0, 0, 0, 0}};
  d.tensors["step"] = step;
  Result<Bytes> bytes = encode_safetensors(d);
  ASSERT_TRUE(bytes.is_ok()) << bytes.message();
  // Tensors in name order ("step" < "weight"), metadata first, padded with spaces to 8 bytes.
  std::string header =
      R"({"__metadata__":{"format":"pt"},"step":{"dtype":"I64","shape":[],"data_offsets":[0,8]},)"
      R"("weight":{"dtype":"F32","shape":[2],"data_offsets":[8,16]}})";
  ASSERT_EQ(header.size(), 146u);
  header += "      ";  // 146 -> 152
  const Bytes data = {0x07, 0, 0, 0, 0, 0, 0, 0, 0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x00, 0xC0};
  EXPECT_EQ(*bytes, file_image(header, data));
  EXPECT_EQ(bytes->size() % 8, 0u);
}

TEST(Safetensors, RoundTripsEveryDtypeThroughAFile) {
  const auto dir = test::scratch_dir("safetensors_round_trip");
  TensorDict d;
  d.metadata["note"] = "ünïcode \"quoted\"";
  d.metadata["empty"] = "";
  ASSERT_TRUE(put_float_tensor(d, "f32", {2, 3}, std::vector<float>{1, 2, 3, 4, 5, 6.5f}));
  ASSERT_TRUE(put_float_tensor(d, "f16", {3}, std::vector<float>{1, -0.5f, 65504}, DType::kF16));
  ASSERT_TRUE(put_float_tensor(d, "f64", {1, 1}, std::vector<double>{1.0 / 3.0}));
  d.tensors["i32"] = Tensor{DType::kI32, {1}, {0xFF, 0xFF, 0xFF, 0xFF}};
  d.tensors["u8"] = Tensor{DType::kU8, {3}, {1, 2, 3}};
  d.tensors["zero_size"] = Tensor{DType::kF32, {0, 4}, {}};
  const auto path = dir / "all.safetensors";
  ASSERT_TRUE(write_safetensors(path, d));
  EXPECT_FALSE(std::filesystem::exists(dir / "all.safetensors.tmp"));
  Result<TensorDict> back = read_safetensors(path);
  ASSERT_TRUE(back.is_ok()) << back.message();
  EXPECT_EQ(back->metadata, d.metadata);
  ASSERT_EQ(back->tensors.size(), d.tensors.size());
  for (const auto& [name, t] : d.tensors) {
    SCOPED_TRACE(name);
    const Tensor& u = back->tensors.at(name);
    EXPECT_EQ(u.dtype, t.dtype);
    EXPECT_EQ(u.shape, t.shape);
    EXPECT_EQ(u.bytes, t.bytes);
  }
  EXPECT_EQ(*get_double_tensor(*back, "f64", {1, 1}), std::vector<double>{1.0 / 3.0});
  EXPECT_EQ(*get_float_tensor(*back, "f16", {3}), (std::vector<float>{1, -0.5f, 65504}));
}

TEST(Safetensors, RejectsMalformedFiles) {
  const auto with_header = [](std::string_view header, std::size_t data_bytes) {
    return file_image(header, Bytes(data_bytes, 0));
  };
  struct Case {
    const char* what;
    Bytes file;
    const char* message;  // must appear in the error
  };
  Bytes huge_length = {0, 0, 0, 0, 0, 1, 0, 0, '{', '}'};  // 2^40
  Bytes long_length = {100, 0, 0, 0, 0, 0, 0, 0, '{', '}'};
  const Case cases[] = {
      {"empty file", {}, "bad.safetensors: file is 0 bytes, shorter than the 8-byte header length"},
      {"7 bytes", Bytes(7, 0), "file is 7 bytes"},
      {"absurd header length", huge_length, "header length 1099511627776 is absurd"},
      {"header past the end", long_length, "header length 100 is larger than the 2 bytes"},
      {"not json", with_header("{\"a\":", 0), "bad.safetensors: header is not valid JSON: line 1, column 6"},
      {"not an object", with_header("[1]", 0), "header must be a JSON object, found array"},
      {"entry not an object", with_header(R"({"w":3})", 0), "tensor \"w\": expected an object"},
      {"missing dtype", with_header(R"({"w":{"shape":[1],"data_offsets":[0,4]}})", 4),
       "bad.safetensors: tensor \"w\": missing \"dtype\""},
      {"unknown dtype", with_header(R"({"w":{"dtype":"BF16","shape":[1],"data_offsets":[0,2]}})", 2),
       "tensor \"w\": unsupported dtype \"BF16\""},
      {"dtype not a string", with_header(R"({"w":{"dtype":4,"shape":[1],"data_offsets":[0,4]}})", 4),
       "\"dtype\" must be a string"},
      {"missing shape", with_header(R"({"w":{"dtype":"F32","data_offsets":[0,4]}})", 4),
       "tensor \"w\": missing \"shape\""},
      {"negative dim", with_header(R"({"w":{"dtype":"F32","shape":[-1],"data_offsets":[0,4]}})", 4),
       "non-negative integers"},
      {"fractional dim", with_header(R"({"w":{"dtype":"F32","shape":[1.5],"data_offsets":[0,4]}})", 4),
       "non-negative integers"},
      {"missing offsets", with_header(R"({"w":{"dtype":"F32","shape":[1]}})", 4), "missing \"data_offsets\""},
      {"three offsets", with_header(R"({"w":{"dtype":"F32","shape":[1],"data_offsets":[0,4,8]}})", 4),
       "must be an array [begin, end]"},
      {"unknown key", with_header(R"({"w":{"dtype":"F32","shape":[1],"data_offsets":[0,4],"x":1}})", 4),
       "tensor \"w\": unknown key \"x\""},
      {"size mismatch", with_header(R"({"w":{"dtype":"F32","shape":[2,3],"data_offsets":[0,20]}})", 20),
       "tensor \"w\": shape (2, 3) of F32 needs 24 bytes but data_offsets [0, 20] hold 20"},
      {"end past data", with_header(R"({"w":{"dtype":"F32","shape":[2],"data_offsets":[0,8]}})", 4),
       "tensor \"w\": data_offsets end 8 is past the 4 data bytes"},
      {"reversed offsets", with_header(R"({"w":{"dtype":"U8","shape":[0],"data_offsets":[4,0]}})", 4),
       "end before they begin"},
      {"overlap",
       with_header(R"({"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},)"
                   R"("b":{"dtype":"F32","shape":[1],"data_offsets":[4,8]}})",
                   8),
       "tensor \"b\" overlaps tensor \"a\""},
      {"gap",
       with_header(R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[0,4]},)"
                   R"("b":{"dtype":"F32","shape":[1],"data_offsets":[8,12]}})",
                   12),
       "gap of 4 bytes before tensor \"b\""},
      {"trailing bytes", with_header(R"({"a":{"dtype":"F32","shape":[1],"data_offsets":[0,4]}})", 6),
       "2 bytes after the last tensor are not covered"},
      {"duplicate name",
       with_header(R"({"a":{"dtype":"U8","shape":[1],"data_offsets":[0,1]},)"
                   R"("a":{"dtype":"U8","shape":[1],"data_offsets":[1,2]}})",
                   2),
       "duplicate object key \"a\""},
      {"metadata value not a string", with_header(R"({"__metadata__":{"epoch":3}})", 0),
       "__metadata__ \"epoch\" must be a string, found number"},
      {"metadata not an object", with_header(R"({"__metadata__":"x"})", 0),
       "\"__metadata__\" must be an object"},
      {"empty tensor name", with_header(R"({"":{"dtype":"U8","shape":[1],"data_offsets":[0,1]}})", 1),
       "empty tensor name"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    const std::string message = decode_error(c.file);
    EXPECT_NE(message.find(c.message), std::string::npos) << message;
  }
}

TEST(Safetensors, AcceptsEmptyFileAndPaddedHeader) {
  Result<TensorDict> r = decode_safetensors(file_image("{}      ", {}), "x");
  ASSERT_TRUE(r.is_ok()) << r.message();
  EXPECT_TRUE(r->tensors.empty());
}

TEST(Safetensors, WriterRejectsInconsistentTensors) {
  TensorDict d;
  d.tensors["w"] = Tensor{DType::kF32, {2}, Bytes(7, 0)};
  Result<Bytes> r = encode_safetensors(d);
  ASSERT_FALSE(r.is_ok());
  EXPECT_EQ(r.message(), "tensor \"w\": shape (2,) of F32 needs 8 bytes, holds 7");
  TensorDict meta_name;
  meta_name.tensors["__metadata__"] = Tensor{DType::kU8, {0}, {}};
  EXPECT_FALSE(encode_safetensors(meta_name).is_ok());
}

TEST(Safetensors, WriteIsAtomic) {
  const auto dir = test::scratch_dir("safetensors_atomic");
  const auto path = dir / "model.safetensors";
  TensorDict good;
  ASSERT_TRUE(put_float_tensor(good, "w", {1}, std::vector<float>{4.0f}));
  ASSERT_TRUE(write_safetensors(path, good));
  const Bytes before = read_bytes(path);

  // An invalid dict is rejected before anything is written: the old file stays.
  TensorDict bad;
  bad.tensors["w"] = Tensor{DType::kF32, {3}, Bytes(4, 0)};
  Status s = write_safetensors(path, bad);
  ASSERT_FALSE(s.is_ok());
  EXPECT_NE(s.message().find("model.safetensors"), std::string::npos) << s.message();
  EXPECT_EQ(read_bytes(path), before);
  EXPECT_FALSE(std::filesystem::exists(dir / "model.safetensors.tmp"));

  // A rename that fails (the target is a non-empty directory) leaves no temporary behind.
  const auto blocked = dir / "blocked";
  std::filesystem::create_directories(blocked / "inside");
  s = write_safetensors(blocked, good);
  ASSERT_FALSE(s.is_ok());
  EXPECT_NE(s.message().find("cannot rename"), std::string::npos) << s.message();
  EXPECT_FALSE(std::filesystem::exists(dir / "blocked.tmp"));

  // No such folder: an error naming the temporary file, nothing created.
  s = write_safetensors(dir / "missing" / "m.safetensors", good);
  ASSERT_FALSE(s.is_ok());
  EXPECT_NE(s.message().find("cannot open for writing"), std::string::npos) << s.message();

  Result<TensorDict> missing = read_safetensors(dir / "nope.safetensors");
  ASSERT_FALSE(missing.is_ok());
  EXPECT_NE(missing.message().find("nope.safetensors: cannot open"), std::string::npos);
  Result<TensorDict> folder = read_safetensors(dir);
  ASSERT_FALSE(folder.is_ok());
  EXPECT_NE(folder.message().find("cannot open"), std::string::npos) << folder.message();
}

TEST(Safetensors, FloatHelpersCheckShapeAndDtype) {
  TensorDict d;
  ASSERT_TRUE(put_float_tensor(d, "x", {2, 2}, std::vector<double>{1, 2, 3, 4}));
  EXPECT_EQ(d.tensors.at("x").dtype, DType::kF64);
  const Status wrong_count = put_float_tensor(d, "y", {3}, std::vector<float>{1, 2});
  ASSERT_FALSE(wrong_count.is_ok());
  EXPECT_EQ(wrong_count.message(), "tensor \"y\": shape (3,) does not hold 2 values");
  EXPECT_FALSE(put_float_tensor(d, "z", {1}, std::vector<float>{1}, DType::kI32).is_ok());

  Result<std::vector<float>> as_float = get_float_tensor(d, "x", {2, 2});
  ASSERT_TRUE(as_float.is_ok());
  EXPECT_EQ(*as_float, (std::vector<float>{1, 2, 3, 4}));
  Result<std::vector<float>> wrong_shape = get_float_tensor(d, "x", {4});
  ASSERT_FALSE(wrong_shape.is_ok());
  EXPECT_EQ(wrong_shape.message(), "tensor \"x\": expected shape (4,), found (2, 2)");
  Result<std::vector<double>> missing = get_double_tensor(d, "nope", {1});
  ASSERT_FALSE(missing.is_ok());
  EXPECT_EQ(missing.message(), "tensor \"nope\" is missing");
  d.tensors["ints"] = Tensor{DType::kI32, {1}, Bytes(4, 0)};
  Result<std::vector<float>> ints = get_float_tensor(d, "ints", {1});
  ASSERT_FALSE(ints.is_ok());
  EXPECT_NE(ints.message().find("found I32"), std::string::npos);

  // F16 storage rounds to the nearest half: 1/3 -> 0x3555 = 0.333251953125.
  ASSERT_TRUE(put_float_tensor(d, "h", {1}, std::vector<double>{1.0 / 3.0}, DType::kF16));
  EXPECT_EQ(d.tensors.at("h").bytes, (Bytes{0x55, 0x35}));
  EXPECT_EQ(get_double_tensor(d, "h", {1})->at(0), 0.333251953125);
}

// ---------------------------------------------------------------- fp16

// bf16 keeps a float's top 16 bits, rounded to nearest with ties to even.
TEST(Half, Bf16RoundsToNearestEven) {
  EXPECT_EQ(round_to_bf16(1.0f), 1.0f);
  EXPECT_EQ(round_to_bf16(std::bit_cast<float>(0x3F808000u)), 1.0f);                       // tie: down to even
  EXPECT_EQ(round_to_bf16(std::bit_cast<float>(0x3F818000u)), std::bit_cast<float>(0x3F820000u));  // tie: up to even
  EXPECT_EQ(round_to_bf16(std::bit_cast<float>(0x3F808001u)), std::bit_cast<float>(0x3F810000u));  // above the tie
  EXPECT_EQ(round_to_bf16(std::bit_cast<float>(0x3F807FFFu)), 1.0f);                       // below the tie
  EXPECT_EQ(round_to_bf16(-3.0f), -3.0f);
  EXPECT_EQ(round_to_bf16(std::numeric_limits<float>::infinity()), std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::isnan(round_to_bf16(std::numeric_limits<float>::quiet_NaN())));
}

TEST(Half, ConvertsExactValues) {
  EXPECT_EQ(float_to_half(1.0f), 0x3C00);
  EXPECT_EQ(float_to_half(-2.0f), 0xC000);
  EXPECT_EQ(float_to_half(0.0f), 0x0000);
  EXPECT_EQ(float_to_half(-0.0f), 0x8000);
  EXPECT_EQ(float_to_half(65504.0f), 0x7BFF);                 // largest half
  EXPECT_EQ(float_to_half(std::ldexp(1.0f, -14)), 0x0400);    // smallest normal
  EXPECT_EQ(float_to_half(std::ldexp(1.0f, -24)), 0x0001);    // smallest subnormal
  EXPECT_EQ(float_to_half(std::ldexp(1023.0f, -24)), 0x03FF); // largest subnormal
  EXPECT_EQ(float_to_half(std::numeric_limits<float>::infinity()), 0x7C00);
  EXPECT_EQ(float_to_half(-std::numeric_limits<float>::infinity()), 0xFC00);
  const std::uint16_t nan = float_to_half(std::numeric_limits<float>::quiet_NaN());
  EXPECT_EQ(nan & 0x7C00, 0x7C00);
  EXPECT_NE(nan & 0x03FF, 0);
  // A signalling NaN whose payload lives only in the low bits must stay a NaN.
  EXPECT_NE(float_to_half(std::bit_cast<float>(0x7F800001u)) & 0x03FF, 0);

  EXPECT_EQ(half_to_float(0x3C00), 1.0f);
  EXPECT_EQ(half_to_float(0x7BFF), 65504.0f);
  EXPECT_EQ(half_to_float(0x0001), std::ldexp(1.0f, -24));
  EXPECT_EQ(half_to_float(0x03FF), std::ldexp(1023.0f, -24));
  EXPECT_EQ(half_to_float(0xFC00), -std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::signbit(half_to_float(0x8000)));
  EXPECT_TRUE(std::isnan(half_to_float(0x7E00)));
}

TEST(Half, RoundsToNearestEven) {
  // Ties between two halves go to the one with an even mantissa.
  EXPECT_EQ(float_to_half(1.0f + std::ldexp(1.0f, -11)), 0x3C00);      // 1 + half ulp -> 1
  EXPECT_EQ(float_to_half(1.0f + 3 * std::ldexp(1.0f, -11)), 0x3C02);  // 1 + 1.5 ulp -> 1 + 2 ulp
  EXPECT_EQ(float_to_half(2049.0f), 0x6800);                            // -> 2048
  EXPECT_EQ(float_to_half(2051.0f), 0x6802);                            // -> 2052
  EXPECT_EQ(float_to_half(std::nextafter(2049.0f, 3000.0f)), 0x6801);   // above the tie -> 2050
  // Subnormal ties: 2^-25 is halfway between 0 and 2^-24; 3 * 2^-25 between 1 and 2 (x 2^-24).
  EXPECT_EQ(float_to_half(std::ldexp(1.0f, -25)), 0x0000);
  EXPECT_EQ(float_to_half(std::nextafter(std::ldexp(1.0f, -25), 1.0f)), 0x0001);
  EXPECT_EQ(float_to_half(std::ldexp(3.0f, -25)), 0x0002);
  EXPECT_EQ(float_to_half(std::ldexp(1.0f, -26)), 0x0000);
  EXPECT_EQ(float_to_half(-std::ldexp(1.0f, -26)), 0x8000);
  // Rounding up out of the subnormals gives the smallest normal; out of the top gives inf.
  EXPECT_EQ(float_to_half(std::ldexp(2047.0f, -25)), 0x0400);
  EXPECT_EQ(float_to_half(65519.0f), 0x7BFF);
  EXPECT_EQ(float_to_half(65520.0f), 0x7C00);  // the tie with 2^16 goes to "even" = inf
  EXPECT_EQ(float_to_half(1e10f), 0x7C00);
  EXPECT_EQ(float_to_half(std::numeric_limits<float>::denorm_min()), 0x0000);
}

TEST(Half, EveryHalfRoundTripsAndMidpointsRoundToEven) {
  for (std::uint32_t h = 0; h < 0x10000; ++h) {
    const auto half = static_cast<std::uint16_t>(h);
    const float f = half_to_float(half);
    if (std::isnan(f)) {
      EXPECT_TRUE(std::isnan(half_to_float(float_to_half(f)))) << h;
      continue;
    }
    ASSERT_EQ(float_to_half(f), half) << "half 0x" << std::hex << h;
    // The midpoint to the next half up (same sign) rounds to whichever of the two is even.
    if ((h & 0x7FFF) >= 0x7BFF) continue;
    const float next = half_to_float(static_cast<std::uint16_t>(h + 1));
    const float midpoint = static_cast<float>((static_cast<double>(f) + next) / 2);  // exact
    const auto even = static_cast<std::uint16_t>((h & 1) ? h + 1 : h);
    ASSERT_EQ(float_to_half(midpoint), even) << "midpoint above half 0x" << std::hex << h;
  }
}

}  // namespace
}  // namespace inbetween
