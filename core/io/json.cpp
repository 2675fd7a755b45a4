// JSON parser (recursive descent over a string_view, depth-bounded) and writer.
// See core/io/json.hpp for the accepted grammar and the output format.
#include "core/io/json.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string>
#include <system_error>
#include <unordered_set>

namespace inbetween {

const Json* Json::find(std::string_view key) const {
  if (!is_object()) return nullptr;
  for (const Member& m : as_object())
    if (m.first == key) return &m.second;
  return nullptr;
}

Json& Json::set(std::string key, Json value) {
  Object& members = as_object();
  for (Member& m : members)
    if (m.first == key) return m.second = std::move(value);
  members.emplace_back(std::move(key), std::move(value));
  return members.back().second;
}

const char* json_type_name(Json::Type type) {
  switch (type) {
    case Json::Type::kNull: return "null";
    case Json::Type::kBool: return "bool";
    case Json::Type::kNumber: return "number";
    case Json::Type::kString: return "string";
    case Json::Type::kArray: return "array";
    case Json::Type::kObject: return "object";
  }
  return "?";
}

namespace {

// ---------------------------------------------------------------- parser

class Parser {
 public:
  Parser(std::string_view text, int max_depth) : text_(text), max_depth_(max_depth) {}

  Result<Json> parse_document() {
    skip_whitespace();
    Json value;
    if (!parse_value(value, 0)) return error();
    skip_whitespace();
    if (pos_ != text_.size()) {
      fail(pos_, "unexpected text after the JSON value");
      return error();
    }
    return value;
  }

 private:
  // Each parse_* returns false after recording the first error with fail().
  bool parse_value(Json& out, int depth) {
    if (pos_ >= text_.size()) return fail(pos_, "unexpected end of input, expected a value");
    const char c = text_[pos_];
    switch (c) {
      case '{': return parse_object(out, depth + 1);
      case '[': return parse_array(out, depth + 1);
      case '"': {
        std::string s;
        if (!parse_string(s)) return false;
        out = Json(std::move(s));
        return true;
      }
      case 't': return parse_literal("true", Json(true), out);
      case 'f': return parse_literal("false", Json(false), out);
      case 'n': return parse_literal("null", Json(nullptr), out);
      default:
        if (c == '-' || (c >= '0' && c <= '9')) return parse_number(out);
        return fail(pos_, std::string("unexpected character ") + describe(c) + ", expected a value");
    }
  }

  bool parse_literal(std::string_view word, Json value, Json& out) {
    if (text_.substr(pos_, word.size()) != word)
      return fail(pos_, "invalid literal, expected '" + std::string(word) + "'");
    pos_ += word.size();
    out = std::move(value);
    return true;
  }

  bool parse_object(Json& out, int depth) {
    if (depth > max_depth_)
      return fail(pos_, "nesting deeper than " + std::to_string(max_depth_) + " levels");
    ++pos_;  // '{'
    Json::Object members;
    std::unordered_set<std::string> keys;
    skip_whitespace();
    if (peek() == '}') {
      ++pos_;
      out = Json(std::move(members));
      return true;
    }
    while (true) {
      skip_whitespace();
      if (peek() != '"') return fail(pos_, "expected '\"' to start an object key");
      const std::size_t key_pos = pos_;
      std::string key;
      if (!parse_string(key)) return false;
      if (!keys.insert(key).second) return fail(key_pos, "duplicate object key \"" + key + "\"");
      skip_whitespace();
      if (peek() != ':') return fail(pos_, "expected ':' after object key");
      ++pos_;
      skip_whitespace();
      Json value;
      if (!parse_value(value, depth)) return false;
      members.emplace_back(std::move(key), std::move(value));
      skip_whitespace();
      if (pos_ >= text_.size()) return fail(pos_, "unexpected end of input in object");
      const char c = text_[pos_++];
      if (c == ',') continue;
      if (c == '}') break;
      return fail(pos_ - 1, "expected ',' or '}' in object");
    }
    out = Json(std::move(members));
    return true;
  }

  bool parse_array(Json& out, int depth) {
    if (depth > max_depth_)
      return fail(pos_, "nesting deeper than " + std::to_string(max_depth_) + " levels");
    ++pos_;  // '['
    Json::Array elements;
    skip_whitespace();
    if (peek() == ']') {
      ++pos_;
      out = Json(std::move(elements));
      return true;
    }
    while (true) {
      skip_whitespace();
      Json value;
      if (!parse_value(value, depth)) return false;
      elements.push_back(std::move(value));
      skip_whitespace();
      if (pos_ >= text_.size()) return fail(pos_, "unexpected end of input in array");
      const char c = text_[pos_++];
      if (c == ',') continue;
      if (c == ']') break;
      return fail(pos_ - 1, "expected ',' or ']' in array");
    }
    out = Json(std::move(elements));
    return true;
  }

  // RFC 8259 number: -?(0|[1-9][0-9]*)(\.[0-9]+)?([eE][+-]?[0-9]+)?
  bool parse_number(Json& out) {
    const std::size_t start = pos_;
    if (peek() == '-') ++pos_;
    if (peek() == '0') {
      ++pos_;
      if (is_digit(peek())) return fail(pos_, "leading zeros are not allowed in numbers");
    } else if (is_digit(peek())) {
      while (is_digit(peek())) ++pos_;
    } else {
      return fail(pos_, "expected a digit in number");
    }
    if (peek() == '.') {
      ++pos_;
      if (!is_digit(peek())) return fail(pos_, "expected a digit after '.' in number");
      while (is_digit(peek())) ++pos_;
    }
    if (peek() == 'e' || peek() == 'E') {
      ++pos_;
      if (peek() == '+' || peek() == '-') ++pos_;
      if (!is_digit(peek())) return fail(pos_, "expected a digit in number exponent");
      while (is_digit(peek())) ++pos_;
    }
    const char* first = text_.data() + start;
    const char* last = text_.data() + pos_;
    double value = 0.0;
    const auto [ptr, ec] = std::from_chars(first, last, value);
    if (ec == std::errc::result_out_of_range) {
      // from_chars reports underflow as out of range too; a tiny number is (signed) zero.
      if (!is_magnitude_tiny(std::string_view(first, last - first)))
        return fail(start, "number is out of the range of a double");
      value = (*first == '-') ? -0.0 : 0.0;
    } else if (ec != std::errc() || ptr != last) {
      return fail(start, "invalid number");
    }
    out = Json(value);
    return true;
  }

  // True when a grammatically valid number has a negative decimal exponent large enough that
  // from_chars' out-of-range means underflow rather than overflow.
  static bool is_magnitude_tiny(std::string_view number) {
    const std::size_t e = number.find_first_of("eE");
    return e != std::string_view::npos && e + 1 < number.size() && number[e + 1] == '-';
  }

  bool parse_string(std::string& out) {
    ++pos_;  // opening quote
    while (true) {
      if (pos_ >= text_.size()) return fail(pos_, "unterminated string");
      const unsigned char c = static_cast<unsigned char>(text_[pos_]);
      if (c == '"') {
        ++pos_;
        return true;
      }
      if (c < 0x20) return fail(pos_, "raw control character " + describe(static_cast<char>(c)) +
                                          " in string (must be escaped)");
      if (c == '\\') {
        if (!parse_escape(out)) return false;
        continue;
      }
      if (c < 0x80) {
        out.push_back(static_cast<char>(c));
        ++pos_;
        continue;
      }
      if (!copy_utf8_sequence(out)) return false;
    }
  }

  bool parse_escape(std::string& out) {
    const std::size_t escape_pos = pos_;
    ++pos_;  // backslash
    if (pos_ >= text_.size()) return fail(pos_, "unterminated string");
    const char c = text_[pos_++];
    switch (c) {
      case '"': out.push_back('"'); return true;
      case '\\': out.push_back('\\'); return true;
      case '/': out.push_back('/'); return true;
      case 'b': out.push_back('\b'); return true;
      case 'f': out.push_back('\f'); return true;
      case 'n': out.push_back('\n'); return true;
      case 'r': out.push_back('\r'); return true;
      case 't': out.push_back('\t'); return true;
      case 'u': break;
      default: return fail(escape_pos, std::string("invalid escape '\\") + describe_plain(c) + "'");
    }
    std::uint32_t code = 0;
    if (!parse_hex4(code)) return false;
    if (code >= 0xDC00 && code <= 0xDFFF)
      return fail(escape_pos, "unpaired low surrogate in \\u escape");
    if (code >= 0xD800 && code <= 0xDBFF) {
      if (text_.substr(pos_, 2) != "\\u")
        return fail(escape_pos, "high surrogate not followed by a \\u low surrogate");
      pos_ += 2;
      std::uint32_t low = 0;
      if (!parse_hex4(low)) return false;
      if (low < 0xDC00 || low > 0xDFFF)
        return fail(escape_pos, "high surrogate not followed by a low surrogate");
      code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
    }
    append_utf8(code, out);
    return true;
  }

  bool parse_hex4(std::uint32_t& out) {
    if (pos_ + 4 > text_.size()) return fail(pos_, "expected 4 hex digits after \\u");
    std::uint32_t v = 0;
    for (int k = 0; k < 4; ++k) {
      const char c = text_[pos_ + k];
      int digit = -1;
      if (c >= '0' && c <= '9') digit = c - '0';
      if (c >= 'a' && c <= 'f') digit = c - 'a' + 10;
      if (c >= 'A' && c <= 'F') digit = c - 'A' + 10;
      if (digit < 0) return fail(pos_ + k, "expected 4 hex digits after \\u");
      v = v * 16 + static_cast<std::uint32_t>(digit);
    }
    pos_ += 4;
    out = v;
    return true;
  }

  // Validates one multi-byte UTF-8 sequence at pos_ (no overlongs, no surrogates, <= U+10FFFF)
  // and appends it unchanged.
  bool copy_utf8_sequence(std::string& out) {
    const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text_[pos_ + k]); };
    const unsigned char lead = byte(0);
    int length = 0;
    std::uint32_t code = 0;
    if (lead >= 0xC2 && lead <= 0xDF) {
      length = 2;
      code = lead & 0x1Fu;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
      length = 3;
      code = lead & 0x0Fu;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
      length = 4;
      code = lead & 0x07u;
    } else {
      return fail(pos_, "invalid UTF-8 lead byte in string");
    }
    if (pos_ + length > text_.size()) return fail(pos_, "truncated UTF-8 sequence in string");
    for (int k = 1; k < length; ++k) {
      if ((byte(k) & 0xC0u) != 0x80u) return fail(pos_, "invalid UTF-8 continuation byte in string");
      code = (code << 6) | (byte(k) & 0x3Fu);
    }
    const bool overlong = (length == 3 && code < 0x800) || (length == 4 && code < 0x10000);
    if (overlong || (code >= 0xD800 && code <= 0xDFFF) || code > 0x10FFFF)
      return fail(pos_, "invalid UTF-8 sequence in string");
    out.append(text_.substr(pos_, length));
    pos_ += length;
    return true;
  }

  static void append_utf8(std::uint32_t code, std::string& out) {
    if (code < 0x80) {
      out.push_back(static_cast<char>(code));
    } else if (code < 0x800) {
      out.push_back(static_cast<char>(0xC0 | (code >> 6)));
      out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
    } else if (code < 0x10000) {
      out.push_back(static_cast<char>(0xE0 | (code >> 12)));
      out.push_back(static_cast<char>(0x80 | ((code >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
    } else {
      out.push_back(static_cast<char>(0xF0 | (code >> 18)));
      out.push_back(static_cast<char>(0x80 | ((code >> 12) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | ((code >> 6) & 0x3F)));
      out.push_back(static_cast<char>(0x80 | (code & 0x3F)));
    }
  }

  void skip_whitespace() {
    while (pos_ < text_.size()) {
      const char c = text_[pos_];
      if (c != ' ' && c != '\t' && c != '\n' && c != '\r') break;
      ++pos_;
    }
  }
  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  static bool is_digit(char c) { return c >= '0' && c <= '9'; }

  static std::string describe_plain(char c) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7F) return std::string(1, c);
    static constexpr char kHex[] = "0123456789abcdef";
    return std::string("\\x") + kHex[u >> 4] + kHex[u & 0xF];
  }
  static std::string describe(char c) {
    std::string s(1, '\'');
    s += describe_plain(c);
    s.push_back('\'');
    return s;
  }

  // Records the first error at byte `at` and returns false.
  bool fail(std::size_t at, std::string reason) {
    if (error_at_ != std::string::npos) return false;
    error_at_ = at;
    reason_ = std::move(reason);
    return false;
  }

  Error error() const {
    std::size_t line = 1;
    std::size_t line_start = 0;
    const std::size_t at = std::min(error_at_, text_.size());
    for (std::size_t k = 0; k < at; ++k) {
      if (text_[k] == '\n') {
        ++line;
        line_start = k + 1;
      }
    }
    return Error{"line " + std::to_string(line) + ", column " + std::to_string(at - line_start + 1) +
                 " (byte " + std::to_string(at) + "): " + reason_};
  }

  std::string_view text_;
  int max_depth_;
  std::size_t pos_ = 0;
  std::size_t error_at_ = std::string::npos;
  std::string reason_;
};

// ---------------------------------------------------------------- writer

void write_number(double x, std::string& out) {
  if (!std::isfinite(x)) {
    out += "null";
    return;
  }
  std::array<char, 32> buf{};
  constexpr double kExactIntegerLimit = 9007199254740992.0;  // 2^53
  if (x == std::trunc(x) && std::fabs(x) < kExactIntegerLimit) {
    if (x == 0.0 && std::signbit(x)) {
      out += "-0";
      return;
    }
    const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), static_cast<long long>(x));
    out.append(buf.data(), r.ptr);
    return;
  }
  const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), x);  // shortest round trip
  out.append(buf.data(), r.ptr);
}

void write_string(const std::string& s, std::string& out) {
  static constexpr char kHex[] = "0123456789abcdef";
  out.push_back('"');
  for (const char ch : s) {
    const auto c = static_cast<unsigned char>(ch);
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\b': out += "\\b"; break;
      case '\f': out += "\\f"; break;
      case '\n': out += "\\n"; break;
      case '\r': out += "\\r"; break;
      case '\t': out += "\\t"; break;
      default:
        if (c < 0x20 || c == 0x7F) {
          out += "\\u00";
          out.push_back(kHex[c >> 4]);
          out.push_back(kHex[c & 0xF]);
        } else {
          out.push_back(ch);
        }
    }
  }
  out.push_back('"');
}

// indent < 0: compact.
void write_value(const Json& v, int indent, int level, std::string& out) {
  const auto newline = [&](int at_level) {
    if (indent < 0) return;
    out.push_back('\n');
    out.append(static_cast<std::size_t>(indent) * static_cast<std::size_t>(at_level), ' ');
  };
  switch (v.type()) {
    case Json::Type::kNull: out += "null"; return;
    case Json::Type::kBool: out += v.as_bool() ? "true" : "false"; return;
    case Json::Type::kNumber: write_number(v.as_number(), out); return;
    case Json::Type::kString: write_string(v.as_string(), out); return;
    case Json::Type::kArray: {
      const Json::Array& a = v.as_array();
      out.push_back('[');
      for (std::size_t k = 0; k < a.size(); ++k) {
        if (k > 0) out.push_back(',');
        newline(level + 1);
        write_value(a[k], indent, level + 1, out);
      }
      if (!a.empty()) newline(level);
      out.push_back(']');
      return;
    }
    case Json::Type::kObject: {
      const Json::Object& o = v.as_object();
      out.push_back('{');
      for (std::size_t k = 0; k < o.size(); ++k) {
        if (k > 0) out.push_back(',');
        newline(level + 1);
        write_string(o[k].first, out);
        out += indent < 0 ? ":" : ": ";
        write_value(o[k].second, indent, level + 1, out);
      }
      if (!o.empty()) newline(level);
      out.push_back('}');
      return;
    }
  }
}

}  // namespace

Result<Json> parse_json(std::string_view text, int max_depth) {
  return Parser(text, max_depth).parse_document();
}

std::string write_json(const Json& value) {
  std::string out;
  write_value(value, -1, 0, out);
  return out;
}

std::string write_json_pretty(const Json& value, int indent) {
  std::string out;
  write_value(value, indent < 0 ? 0 : indent, 0, out);
  return out;
}

}  // namespace inbetween
