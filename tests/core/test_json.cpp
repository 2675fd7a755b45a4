// Tests for core/json: values, strict parsing with located errors, escapes, depth limit, and the
// exact bytes of compact and pretty output. Hand-written inputs only.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "core/io/json.hpp"

namespace inbetween {
namespace {

Json parse_ok(std::string_view text) {
  Result<Json> r = parse_json(text);
  EXPECT_TRUE(r.is_ok()) << text << " -> " << (r.is_ok() ? "" : r.message());
  return r.is_ok() ? std::move(r).value() : Json();
}

// The error message for text that must not parse.
std::string parse_error(std::string_view text, int max_depth = kJsonMaxDepth) {
  Result<Json> r = parse_json(text, max_depth);
  EXPECT_FALSE(r.is_ok()) << "parsed but should not: " << text;
  return r.is_ok() ? std::string() : r.message();
}

TEST(Json, ParsesScalars) {
  EXPECT_TRUE(parse_ok("null").is_null());
  EXPECT_EQ(parse_ok("true").as_bool(), true);
  EXPECT_EQ(parse_ok(" false ").as_bool(), false);
  EXPECT_EQ(parse_ok("0").as_number(), 0.0);
  EXPECT_EQ(parse_ok("-12.25e-2").as_number(), -0.1225);
  EXPECT_EQ(parse_ok("1.5E3").as_number(), 1500.0);
  EXPECT_EQ(parse_ok("9007199254740993").as_number(), 9007199254740992.0);  // nearest double
  EXPECT_TRUE(std::signbit(parse_ok("-0").as_number()));
  EXPECT_EQ(parse_ok("\"abc\"").as_string(), "abc");
  EXPECT_EQ(parse_ok("\t\r\n 7 \n").as_number(), 7.0);
}

TEST(Json, ParsesNestedValuesInOrder) {
  const Json v = parse_ok(R"({"b": [1, {"c": null}], "a": true, "": "empty key"})");
  ASSERT_TRUE(v.is_object());
  const Json::Object& o = v.as_object();
  ASSERT_EQ(o.size(), 3u);
  EXPECT_EQ(o[0].first, "b");
  EXPECT_EQ(o[1].first, "a");
  EXPECT_EQ(o[2].first, "");
  ASSERT_NE(v.find("b"), nullptr);
  EXPECT_EQ(v.find("b")->as_array()[0].as_number(), 1.0);
  EXPECT_TRUE(v.find("b")->as_array()[1].find("c")->is_null());
  EXPECT_EQ(v.find("missing"), nullptr);
  EXPECT_EQ(parse_ok("[]").as_array().size(), 0u);
  EXPECT_EQ(parse_ok("{ }").as_object().size(), 0u);
}

TEST(Json, DecodesEscapes) {
  EXPECT_EQ(parse_ok(R"("\"\\\/\b\f\n\r\t")").as_string(), "\"\\/\b\f\n\r\t");
  EXPECT_EQ(parse_ok(R"("\u0041\u00e9\u20AC")").as_string(), "A\xC3\xA9\xE2\x82\xAC");
  EXPECT_EQ(parse_ok(R"("\u0000")").as_string(), std::string(1, '\0'));
  // U+1F600 as a surrogate pair, and raw in UTF-8.
  EXPECT_EQ(parse_ok(R"("\ud83d\ude00")").as_string(), "\xF0\x9F\x98\x80");
  EXPECT_EQ(parse_ok("\"\xF0\x9F\x98\x80\"").as_string(), "\xF0\x9F\x98\x80");
}

TEST(Json, RejectsBadStrings) {
  EXPECT_NE(parse_error(R"("\ud83d")").find("high surrogate"), std::string::npos);
  EXPECT_NE(parse_error(R"("\ud83d\u0041")").find("low surrogate"), std::string::npos);
  EXPECT_NE(parse_error(R"("\ude00")").find("unpaired low surrogate"), std::string::npos);
  EXPECT_NE(parse_error(R"("\u12G4")").find("hex digits"), std::string::npos);
  EXPECT_NE(parse_error(R"("\x")").find("invalid escape"), std::string::npos);
  EXPECT_NE(parse_error("\"a\nb\"").find("control character"), std::string::npos);
  EXPECT_NE(parse_error("\"abc").find("unterminated string"), std::string::npos);
  EXPECT_NE(parse_error("\"\xFF\"").find("UTF-8"), std::string::npos);
  EXPECT_NE(parse_error("\"\xC0\x80\"").find("UTF-8"), std::string::npos);          // overlong
  EXPECT_NE(parse_error("\"\xED\xA0\x80\"").find("UTF-8"), std::string::npos);      // surrogate
  EXPECT_NE(parse_error("\"\xE0\x80\x80\"").find("UTF-8"), std::string::npos);      // overlong 3
  EXPECT_NE(parse_error("\"\xF0\x80\x80\x80\"").find("UTF-8"), std::string::npos);  // overlong 4
  EXPECT_NE(parse_error("\"\xF4\x90\x80\x80\"").find("UTF-8"), std::string::npos);  // > U+10FFFF
  EXPECT_NE(parse_error("\"\xE2\x82\"").find("UTF-8"), std::string::npos);          // truncated
}

TEST(Json, ErrorsNameLineColumnAndByte) {
  EXPECT_EQ(parse_error("{\n  \"a\" 1}"), "line 2, column 7 (byte 8): expected ':' after object key");
  EXPECT_EQ(parse_error("[1,]"), "line 1, column 4 (byte 3): unexpected character ']', expected a value");
  EXPECT_EQ(parse_error(""), "line 1, column 1 (byte 0): unexpected end of input, expected a value");
  EXPECT_EQ(parse_error("{\"a\":1,\"a\":2}"), "line 1, column 8 (byte 7): duplicate object key \"a\"");
}

TEST(Json, RejectsNonJson) {
  for (const char* text : {"[1 2]", "{\"a\":1,}", "{a:1}", "01", "1.", ".5", "-", "1e", "+1", "NaN",
                           "Infinity", "tru", "nul", "[1", "{\"a\":1", "1 2", "// c\n1", "'a'"}) {
    SCOPED_TRACE(text);
    parse_error(text);
  }
  EXPECT_NE(parse_error("[01]").find("leading zeros"), std::string::npos);
  EXPECT_NE(parse_error("1e400").find("out of the range"), std::string::npos);
  EXPECT_EQ(parse_ok("1e-400").as_number(), 0.0);  // underflow is zero, not an error
}

TEST(Json, BoundsNestingDepth) {
  const auto nested = [](int depth) { return std::string(depth, '[') + std::string(depth, ']'); };
  EXPECT_TRUE(parse_json(nested(kJsonMaxDepth)).is_ok());
  EXPECT_NE(parse_error(nested(kJsonMaxDepth + 1)).find("nesting deeper than 128"), std::string::npos);
  EXPECT_TRUE(parse_json("{\"a\":{\"b\":1}}", 2).is_ok());
  EXPECT_NE(parse_error("{\"a\":{\"b\":[]}}", 2).find("nesting"), std::string::npos);
  EXPECT_NE(parse_error("{\"a\":{\"b\":{}}}", 2).find("nesting"), std::string::npos);
  // Far past the limit must still fail cleanly rather than overflow the stack.
  parse_error(std::string(1'000'000, '['));
  std::string deep_objects;
  for (int k = 0; k < 100'000; ++k) deep_objects += "{\"a\":";
  parse_error(deep_objects);
}

TEST(Json, WritesCompactExactly) {
  Json v = Json::object();
  v.set("name", "e1.0.weight");
  v.set("shape", Json(Json::Array{512, 66}));
  v.set("ok", true);
  v.set("none", nullptr);
  v.set("empty", Json::array());
  v.set("obj", Json::object());
  EXPECT_EQ(write_json(v),
            R"({"name":"e1.0.weight","shape":[512,66],"ok":true,"none":null,"empty":[],"obj":{}})");
  v.set("shape", "replaced in place");
  EXPECT_EQ(v.as_object()[1].first, "shape");
  EXPECT_EQ(*v.find("shape"), Json("replaced in place"));
}

TEST(Json, WritesPrettyExactly) {
  const Json v = parse_ok(R"({"a":[1,2],"b":{"c":"d"},"e":[],"f":{}})");
  EXPECT_EQ(write_json_pretty(v),
            "{\n"
            "  \"a\": [\n"
            "    1,\n"
            "    2\n"
            "  ],\n"
            "  \"b\": {\n"
            "    \"c\": \"d\"\n"
            "  },\n"
            "  \"e\": [],\n"
            "  \"f\": {}\n"
            "}");
}

TEST(Json, WritesNumbersDeterministically) {
  EXPECT_EQ(write_json(3), "3");
  EXPECT_EQ(write_json(-17), "-17");
  EXPECT_EQ(write_json(-0.0), "-0");
  EXPECT_EQ(write_json(100000000), "100000000");  // not "1e+08": readers want integers
  EXPECT_EQ(write_json(9007199254740991.0), "9007199254740991");
  EXPECT_EQ(write_json(0.1), "0.1");
  EXPECT_EQ(write_json(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(write_json(1e20), "1e+20");
  EXPECT_EQ(write_json(1.5e-7), "1.5e-07");
  EXPECT_EQ(write_json(std::numeric_limits<double>::quiet_NaN()), "null");
  EXPECT_EQ(write_json(std::numeric_limits<double>::infinity()), "null");
  for (double x : {0.1, 1.0 / 3.0, 6.02214076e23, 5e-324, 1.7976931348623157e308, -2.5}) {
    EXPECT_EQ(parse_ok(write_json(x)).as_number(), x) << write_json(x);
  }
}

TEST(Json, WritesEscapes) {
  EXPECT_EQ(write_json(std::string("q\"b\\n\n\t\x01\x1f\x7f\xC3\xA9/")),
            "\"q\\\"b\\\\n\\n\\t\\u0001\\u001f\\u007f\xC3\xA9/\"");
  EXPECT_EQ(write_json(std::string("\b\f\r")), "\"\\b\\f\\r\"");
}

TEST(Json, RoundTrips) {
  const std::string canonical =
      R"({"__metadata__":{"format":"pt"},"x":{"dtype":"F32","shape":[2,3],"data_offsets":[0,24]},)"
      R"("s":"\u0000\"é😀","n":[-1.5,0,1e+300,true,false,null,[[]]]})";
  const Json v = parse_ok(canonical);
  EXPECT_EQ(write_json(v), canonical);
  EXPECT_EQ(parse_ok(write_json_pretty(v)), v);
  EXPECT_EQ(parse_ok(write_json_pretty(v, 0)), v);
}

}  // namespace
}  // namespace inbetween
