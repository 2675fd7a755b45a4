// A small JSON value, a strict RFC 8259 parser and a deterministic writer, for file headers
// (safetensors) and small config/report files. Not for large documents or streaming: a parsed
// value holds the whole tree, and objects keep insertion order (linear key lookup).
#pragma once

#include <cassert>
#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <variant>
#include <vector>

#include "core/result.hpp"

namespace inbetween {

class Json {
 public:
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
  using Array = std::vector<Json>;
  using Member = std::pair<std::string, Json>;
  // Keys are unique; the writer emits members in this (insertion) order, so output is stable.
  using Object = std::vector<Member>;

  Json() = default;  // null
  Json(std::nullptr_t) {}                           // NOLINT: implicit by design
  Json(bool b) : value_(b) {}                       // NOLINT
  template <class T>
    requires(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>)
  Json(T number) : value_(static_cast<double>(number)) {}  // NOLINT
  Json(std::string s) : value_(std::move(s)) {}     // NOLINT
  Json(std::string_view s) : value_(std::string(s)) {}  // NOLINT
  Json(const char* s) : value_(std::string(s)) {}   // NOLINT
  Json(Array a) : value_(std::move(a)) {}           // NOLINT
  Json(Object o) : value_(std::move(o)) {}          // NOLINT
  static Json array() { return Json(Array{}); }
  static Json object() { return Json(Object{}); }

  Type type() const { return static_cast<Type>(value_.index()); }
  bool is_null() const { return type() == Type::kNull; }
  bool is_bool() const { return type() == Type::kBool; }
  bool is_number() const { return type() == Type::kNumber; }
  bool is_string() const { return type() == Type::kString; }
  bool is_array() const { return type() == Type::kArray; }
  bool is_object() const { return type() == Type::kObject; }

  // Typed access; the type must match: a mismatch is a programmer error (an assertion), never
  // an exception across core's boundary. Outside data is checked with type() or is_*() first.
  bool as_bool() const { return get<bool>(); }
  double as_number() const { return get<double>(); }
  const std::string& as_string() const { return get<std::string>(); }
  const Array& as_array() const { return get<Array>(); }
  Array& as_array() { return get<Array>(); }
  const Object& as_object() const { return get<Object>(); }
  Object& as_object() { return get<Object>(); }

  // The member named `key`, or nullptr when absent or when this is not an object.
  const Json* find(std::string_view key) const;
  // Object only: replaces the member named `key` in place, or appends it. Returns the value.
  Json& set(std::string key, Json value);
  // Array only: appends.
  void push_back(Json value) { as_array().push_back(std::move(value)); }

  friend bool operator==(const Json& a, const Json& b) { return a.value_ == b.value_; }

 private:
  template <class T>
  const T& get() const {
    const T* v = std::get_if<T>(&value_);
    assert(v && "Json: typed access to a value of another type");
    return *v;
  }
  template <class T>
  T& get() {
    T* v = std::get_if<T>(&value_);
    assert(v && "Json: typed access to a value of another type");
    return *v;
  }
  // Alternative order matches Type.
  std::variant<std::nullptr_t, bool, double, std::string, Array, Object> value_;
};

// "null", "bool", "number", "string", "array", "object".
const char* json_type_name(Json::Type type);

// Arrays and objects nested deeper than this are rejected (bounds the parser's recursion).
inline constexpr int kJsonMaxDepth = 128;

// Parses exactly one JSON value surrounded by optional whitespace. Strict: no comments, no
// trailing commas, no NaN, no duplicate object keys, strings must be valid UTF-8 without raw
// control characters; \uXXXX escapes (with surrogate pairs) become UTF-8. A number outside the
// range of a double is an error. Errors read "line L, column C (byte B): reason", where byte
// is the 0-based offset and column counts bytes from 1.
Result<Json> parse_json(std::string_view text, int max_depth = kJsonMaxDepth);

// Compact output, no whitespace. Numbers: integers with |x| < 2^53 are written without a
// fraction or exponent ("3", "-0"); others use the shortest text that reads back to the same
// double; NaN and infinities (which JSON cannot hold) are written as null. Strings escape
// '"', '\\' and control characters; other UTF-8 is written as is.
std::string write_json(const Json& value);
// Same values, one member or element per line, `indent` spaces per level, no final newline.
std::string write_json_pretty(const Json& value, int indent = 2);

}  // namespace inbetween
