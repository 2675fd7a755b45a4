// Tests of the BVH reader and writer (core/motion/bvh.hpp): accepted variants, malformed input with
// the exact line each error names, round trips, and the real CMU acLSTM files.
// Fixtures are small synthetic strings written here; real data is only read from data_dir().
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "core/motion/bvh.hpp"
#include "test_support.hpp"

namespace inbetween {
namespace {

constexpr double kRoundTripRelTol = 1e-5;    // read -> write -> read, relative per channel value
constexpr double kFrameTime120Tol_s = 1e-7;  // "0.00833333" against 1/120 s

const std::string kSource = "tiny.bvh";

// 20 lines: hip (6 channels) -> spine (3 channels) -> End Site; 2 frames of 9 values.
// The last value is a single digit so that only the missing final newline is a valid cut.
const std::string kTiny = R"(HIERARCHY
ROOT hip
{
  OFFSET 0 0 0
  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
  JOINT spine
  {
    OFFSET 0 10 0
    CHANNELS 3 Zrotation Xrotation Yrotation
    End Site
    {
      OFFSET 0 5 0
    }
  }
}
MOTION
Frames: 2
Frame Time: 0.0083333
1 2 3 4 5 6 7 8 9
10 11 12 13 14 15 16 17 7
)";

std::vector<std::string> lines_of(const std::string& lf_text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start < lf_text.size()) {
    size_t end = lf_text.find('\n', start);
    if (end == std::string::npos) end = lf_text.size();
    lines.push_back(lf_text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

std::string joined(const std::vector<std::string>& lines, const std::string& eol = "\n") {
  std::string out;
  for (const auto& l : lines) out += l + eol;
  return out;
}

// `lf_text` with line `line` (1-based) replaced; the replacement may hold several lines.
std::string with_line(const std::string& lf_text, int line, const std::string& replacement) {
  auto lines = lines_of(lf_text);
  lines.at(static_cast<size_t>(line - 1)) = replacement;
  return joined(lines);
}

std::string replaced_all(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// The line an error at the end of `text` names: its last line, counting LF, CRLF and CR.
int last_line(const std::string& text) {
  int terminators = 0;
  for (size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') ++terminators;
    if (text[i] == '\r' && (i + 1 == text.size() || text[i + 1] != '\n')) ++terminators;
  }
  const bool ends_with_terminator = !text.empty() && (text.back() == '\n' || text.back() == '\r');
  return std::max(1, terminators + (ends_with_terminator ? 0 : 1));
}

::testing::AssertionResult fails_at(const Result<Clip>& r, const std::string& source, int line,
                                    const std::string& reason_part = "") {
  if (r.is_ok())
    return ::testing::AssertionFailure() << "parsed, expected an error at line " << line;
  const std::string prefix = source + ":" + std::to_string(line) + ": ";
  if (r.message().rfind(prefix, 0) != 0)
    return ::testing::AssertionFailure()
           << "message '" << r.message() << "' does not start with '" << prefix << "'";
  if (r.message().find(reason_part) == std::string::npos)
    return ::testing::AssertionFailure()
           << "message '" << r.message() << "' lacks '" << reason_part << "'";
  return ::testing::AssertionSuccess();
}

Clip parse_ok(const std::string& text, std::vector<std::string>* warnings = nullptr) {
  Result<Clip> r = parse_bvh(text, kSource, warnings);
  EXPECT_TRUE(r.is_ok()) << (r.is_ok() ? "" : r.message());
  return r.is_ok() ? std::move(r).value() : Clip{};
}

::testing::AssertionResult same_clip(const Clip& a, const Clip& b, double rel_tol) {
  const auto& ja = a.skeleton.joints;
  const auto& jb = b.skeleton.joints;
  if (ja.size() != jb.size())
    return ::testing::AssertionFailure() << ja.size() << " vs " << jb.size() << " joints";
  for (size_t i = 0; i < ja.size(); ++i) {
    if (ja[i].name != jb[i].name || ja[i].parent != jb[i].parent ||
        ja[i].channels != jb[i].channels || ja[i].end_site != jb[i].end_site ||
        ja[i].first_channel != jb[i].first_channel || ja[i].offset_cm != jb[i].offset_cm)
      return ::testing::AssertionFailure() << "joint " << i << " (" << ja[i].name << ") differs";
  }
  if (a.frame_time_s != b.frame_time_s)
    return ::testing::AssertionFailure()
           << "frame time " << a.frame_time_s << " vs " << b.frame_time_s;
  if (a.channels.rows() != b.channels.rows() || a.channels.cols() != b.channels.cols())
    return ::testing::AssertionFailure() << "channel matrix shapes differ";
  for (Eigen::Index f = 0; f < a.channels.rows(); ++f)
    for (Eigen::Index c = 0; c < a.channels.cols(); ++c) {
      const double x = a.channels(f, c), y = b.channels(f, c);
      if (std::abs(x - y) > rel_tol * std::max(std::abs(x), std::abs(y)))
        return ::testing::AssertionFailure()
               << "frame " << f << " column " << c << ": " << x << " vs " << y;
    }
  return ::testing::AssertionSuccess();
}

// ---------------------------------------------------------------- accepted variants

TEST(Bvh, ParsesTinyClip) {
  const Clip clip = parse_ok(kTiny);
  EXPECT_EQ(clip.source, kSource);
  const auto& j = clip.skeleton.joints;
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j[0].name, "hip");
  EXPECT_EQ(j[1].name, "spine");
  EXPECT_EQ(j[2].name, "spine_end");
  EXPECT_EQ(j[0].parent, -1);
  EXPECT_EQ(j[1].parent, 0);
  EXPECT_EQ(j[2].parent, 1);
  EXPECT_FALSE(j[0].end_site);
  EXPECT_FALSE(j[1].end_site);
  EXPECT_TRUE(j[2].end_site);
  EXPECT_EQ(j[1].offset_cm, Eigen::Vector3d(0, 10, 0));
  EXPECT_EQ(j[2].offset_cm, Eigen::Vector3d(0, 5, 0));
  EXPECT_EQ(j[0].channels,
            (std::vector<Channel>{Channel::Xposition, Channel::Yposition, Channel::Zposition,
                                  Channel::Zrotation, Channel::Yrotation, Channel::Xrotation}));
  EXPECT_EQ(j[1].channels,
            (std::vector<Channel>{Channel::Zrotation, Channel::Xrotation, Channel::Yrotation}));
  EXPECT_TRUE(j[2].channels.empty());
  EXPECT_EQ(j[0].first_channel, 0);
  EXPECT_EQ(j[1].first_channel, 6);
  EXPECT_DOUBLE_EQ(clip.frame_time_s, 0.0083333);
  ASSERT_EQ(clip.frame_count(), 2);
  ASSERT_EQ(clip.channels.cols(), 9);
  EXPECT_EQ(clip.channels(0, 0), 1);
  EXPECT_EQ(clip.channels(0, 8), 9);
  EXPECT_EQ(clip.channels(1, 0), 10);
  EXPECT_EQ(clip.channels(1, 8), 7);
}

TEST(Bvh, AnySubsetAndOrderOfChannelsOnAnyJoint) {
  const std::string text = R"(HIERARCHY
ROOT r
{
  OFFSET 1 2 3
  CHANNELS 3 Zrotation Xrotation Yrotation
  JOINT six
  {
    OFFSET 0 1 0
    CHANNELS 6 Yrotation Xposition Zrotation Zposition Xrotation Yposition
    JOINT none
    {
      OFFSET 0 1 0
      CHANNELS 0
      JOINT one
      {
        OFFSET 0 1 0
        CHANNELS 1 Zposition
        JOINT two
        {
          OFFSET 0 1 0
          CHANNELS 2 xrotation YPOSITION
        }
      }
    }
  }
}
MOTION
Frames: 1
Frame Time: 0.01
0 1 2 3 4 5 6 7 8 9 10 11
)";
  const Clip clip = parse_ok(text);
  const auto& j = clip.skeleton.joints;
  ASSERT_EQ(j.size(), 5u);
  EXPECT_EQ(j[1].channels,
            (std::vector<Channel>{Channel::Yrotation, Channel::Xposition, Channel::Zrotation,
                                  Channel::Zposition, Channel::Xrotation, Channel::Yposition}));
  EXPECT_TRUE(j[2].channels.empty());
  EXPECT_EQ(j[3].channels, std::vector<Channel>{Channel::Zposition});
  EXPECT_EQ(j[4].channels, (std::vector<Channel>{Channel::Xrotation, Channel::Yposition}));
  EXPECT_EQ(j[0].first_channel, 0);
  EXPECT_EQ(j[1].first_channel, 3);
  EXPECT_EQ(j[3].first_channel, 9);
  EXPECT_EQ(j[4].first_channel, 10);
  ASSERT_EQ(clip.frame_count(), 1);
  ASSERT_EQ(clip.channels.cols(), 12);
  EXPECT_EQ(clip.channels(0, j[3].first_channel), 9);
  EXPECT_EQ(clip.channels(0, j[4].first_channel + 1), 11);
}

TEST(Bvh, EveryRotationOrder) {
  const std::vector<std::vector<std::string>> orders = {{"X", "Y", "Z"}, {"X", "Z", "Y"},
                                                        {"Y", "X", "Z"}, {"Y", "Z", "X"},
                                                        {"Z", "X", "Y"}, {"Z", "Y", "X"}};
  for (const auto& order : orders) {
    const std::string text = "HIERARCHY\nROOT r\n{\n OFFSET 0 0 0\n CHANNELS 3 " + order[0] +
                             "rotation " + order[1] + "rotation " + order[2] +
                             "rotation\n}\nMOTION\nFrames: 1\nFrame Time: 0.01\n1 2 3\n";
    const Clip clip = parse_ok(text);
    ASSERT_EQ(clip.skeleton.joints.size(), 1u);
    const auto& channels = clip.skeleton.joints[0].channels;
    ASSERT_EQ(channels.size(), 3u);
    for (size_t a = 0; a < 3; ++a) {
      const Channel expected = order[a] == "X"   ? Channel::Xrotation
                               : order[a] == "Y" ? Channel::Yrotation
                                                 : Channel::Zrotation;
      EXPECT_EQ(channels[a], expected) << order[0] << order[1] << order[2] << " channel " << a;
    }
  }
}

TEST(Bvh, LeafJointWithoutEndSite) {
  std::string leaf = kTiny;  // lines 10-13 (the End Site block) blanked: spine is a leaf
  for (int line = 10; line <= 13; ++line) leaf = with_line(leaf, line, "");
  const Clip clip = parse_ok(leaf);
  ASSERT_EQ(clip.skeleton.joints.size(), 2u);
  EXPECT_EQ(clip.skeleton.joints[1].name, "spine");
  EXPECT_FALSE(clip.skeleton.joints[1].end_site);
  EXPECT_EQ(clip.frame_count(), 2);
}

TEST(Bvh, SeveralRootsAndNamesWithColonAndDot) {
  const std::string text = R"(HIERARCHY
ROOT mixamorig:Hips
{
  OFFSET 0 0 0
  CHANNELS 3 Xposition Yposition Zposition
  JOINT mixamorig:Spine.001
  {
    OFFSET 0 1 0
    CHANNELS 1 Zrotation
    End Site
    {
      OFFSET 0 1 0
    }
  }
}
ROOT prop.sword
{
  OFFSET 5 0 0
  CHANNELS 2 Yrotation Xposition
}
MOTION
Frames: 1
Frame Time: 0.01
1 2 3 4 5 6
)";
  const Clip clip = parse_ok(text);
  const auto& j = clip.skeleton.joints;
  ASSERT_EQ(j.size(), 4u);
  EXPECT_EQ(j[0].name, "mixamorig:Hips");
  EXPECT_EQ(j[1].name, "mixamorig:Spine.001");
  EXPECT_EQ(j[2].name, "mixamorig:Spine.001_end");
  EXPECT_EQ(j[3].name, "prop.sword");
  EXPECT_EQ(j[3].parent, -1);
  EXPECT_EQ(j[3].first_channel, 4);
  ASSERT_EQ(clip.frame_count(), 1);
  ASSERT_EQ(clip.channels.cols(), 6);
  EXPECT_EQ(clip.channels(0, 5), 6);
  EXPECT_EQ(clip.skeleton.find("prop.sword"), 3);
}

// 3ds Max Biped writes names with blanks ("Bip01 L Thigh"): the name is the rest of the line,
// inner blanks kept, trailing ones dropped, up to a '{' on the same line; it writes back as read.
TEST(Bvh, JointNamesWithBlanksAreTheRestOfTheLine) {
  const std::string text = "HIERARCHY\nROOT Bip01\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition Zposition\n"
                           "  JOINT Bip01 L  Thigh \t\r\n  {\n    OFFSET 0 -1 0\n    CHANNELS 1 Zrotation\n"
                           "    JOINT Bip01 L Calf{\n      OFFSET 0 -1 0\n      CHANNELS 1 Zrotation\n    }\n  }\n}\n"
                           "MOTION\nFrames: 1\nFrame Time: 0.01\n1 2 3 4 5\n";
  const Clip clip = parse_ok(text);
  const auto& j = clip.skeleton.joints;
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j[0].name, "Bip01");
  EXPECT_EQ(j[1].name, "Bip01 L  Thigh");
  EXPECT_EQ(j[2].name, "Bip01 L Calf");
  EXPECT_EQ(j[2].parent, 1);
  EXPECT_EQ(clip.channels(0, 4), 5);
  const Clip back = parse_ok(format_bvh(clip));
  ASSERT_EQ(back.skeleton.joints.size(), 3u);
  for (size_t i = 0; i < 3; ++i) EXPECT_EQ(back.skeleton.joints[i].name, j[i].name);
  const auto path = test::scratch_dir("bvh_blank_names") / "biped.bvh";
  EXPECT_TRUE(write_bvh(clip, path).is_ok());
  // What the reader could not give back is refused by the writer, naming the joint.
  for (const char* bad : {" Bip01 L Calf", "Bip01 L Calf ", "Bip01\nL Calf", "Bip01 {L} Calf"}) {
    Clip odd = clip;
    odd.skeleton.joints[2].name = bad;
    const Status st = write_bvh(odd, path);
    ASSERT_FALSE(st.is_ok()) << bad;
    EXPECT_NE(st.message().find("has a name BVH cannot hold"), std::string::npos) << st.message();
  }
}

TEST(Bvh, LineEndingsLfCrlfCrAndMixed) {
  const Clip reference = parse_ok(kTiny);
  const auto lines = lines_of(kTiny);
  std::string mixed;
  const std::string eols[] = {"\n", "\r\n", "\r"};
  for (size_t i = 0; i < lines.size(); ++i) mixed += lines[i] + eols[i % 3];
  for (const std::string& text : {joined(lines, "\r\n"), joined(lines, "\r"), mixed}) {
    const Clip clip = parse_ok(text);
    EXPECT_TRUE(same_clip(clip, reference, 0.0));
  }
  // Line numbers count each ending once: the error on line 20 is reported as line 20.
  auto broken = lines;
  broken[19] = "10 11 12";
  for (const std::string& eol : eols)
    EXPECT_TRUE(fails_at(parse_bvh(joined(broken, eol), kSource), kSource, 20, "has 3 values"));
  std::string broken_mixed;
  for (size_t i = 0; i < broken.size(); ++i) broken_mixed += broken[i] + eols[i % 3];
  EXPECT_TRUE(fails_at(parse_bvh(broken_mixed, kSource), kSource, 20, "has 3 values"));
}

TEST(Bvh, TabsAndRunsOfSpaces) {
  const Clip reference = parse_ok(kTiny);
  for (const std::string sep : {"\t", "    ", " \t  \t"}) {
    std::string text = replaced_all(kTiny, " ", sep);
    text = replaced_all(text, "\n", sep + "\n" + sep);  // also leading and trailing blanks
    const Clip clip = parse_ok(text);
    EXPECT_TRUE(same_clip(clip, reference, 0.0)) << "separator of " << sep.size() << " chars";
  }
}

TEST(Bvh, NumberForms) {
  const std::string text = with_line(with_line(kTiny, 18, "Frame Time: .0083333"), 19,
                                     "1.9097e-14 -0 .5 1e-14 -1.5E+02 +2 -.25 3. 0.0");
  const Clip clip = parse_ok(text);
  ASSERT_EQ(clip.frame_count(), 2);
  ASSERT_EQ(clip.channels.cols(), 9);
  EXPECT_DOUBLE_EQ(clip.frame_time_s, 0.0083333);
  EXPECT_DOUBLE_EQ(clip.channels(0, 0), 1.9097e-14);
  EXPECT_EQ(clip.channels(0, 1), 0.0);
  EXPECT_TRUE(std::signbit(clip.channels(0, 1)));
  EXPECT_EQ(clip.channels(0, 2), 0.5);
  EXPECT_DOUBLE_EQ(clip.channels(0, 3), 1e-14);
  EXPECT_EQ(clip.channels(0, 4), -150.0);
  EXPECT_EQ(clip.channels(0, 5), 2.0);
  EXPECT_EQ(clip.channels(0, 6), -0.25);
  EXPECT_EQ(clip.channels(0, 7), 3.0);
  EXPECT_EQ(clip.channels(0, 8), 0.0);
}

TEST(Bvh, BlankLinesAnywhereAndNoFinalNewline) {
  const Clip reference = parse_ok(kTiny);
  std::string spaced = "\n  \n";
  for (const auto& l : lines_of(kTiny)) spaced += l + "\n\n \t \n";
  EXPECT_TRUE(same_clip(parse_ok(spaced), reference, 0.0));
  const std::string no_final_newline = kTiny.substr(0, kTiny.size() - 1);
  EXPECT_TRUE(same_clip(parse_ok(no_final_newline), reference, 0.0));
}

TEST(Bvh, ExtraLinesAfterFramesAreIgnoredWithAWarning) {
  const Clip reference = parse_ok(kTiny);
  const std::string text = kTiny + "\n20 21 22 23 24 25 26 27 28\n1 2\n";
  std::vector<std::string> warnings;
  const Clip clip = parse_ok(text, &warnings);
  EXPECT_TRUE(same_clip(clip, reference, 0.0));
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_EQ(warnings[0].rfind(kSource + ":22: ", 0), 0u) << warnings[0];
  EXPECT_NE(warnings[0].find("2 extra line"), std::string::npos) << warnings[0];
  EXPECT_TRUE(parse_bvh(text, kSource, nullptr).is_ok());  // no warning sink is fine too
  std::vector<std::string> none;
  parse_ok(kTiny + "\n \n", &none);
  EXPECT_TRUE(none.empty());
}

TEST(Bvh, ZeroFrames) {
  const auto lines = lines_of(kTiny);
  const std::string text =
      joined({lines.begin(), lines.begin() + 16}) + "Frames: 0\nFrame Time: 0.01\n";
  const Clip clip = parse_ok(text);
  EXPECT_EQ(clip.frame_count(), 0);
  EXPECT_EQ(clip.channels.cols(), 9);
}

TEST(Bvh, ReadsAFileAndNamesItInErrors) {
  const auto dir = test::scratch_dir("bvh_read");
  const auto good = dir / "good.bvh";
  const auto bad = dir / "bad.bvh";
  std::ofstream(good, std::ios::binary) << kTiny;
  std::ofstream(bad, std::ios::binary) << with_line(kTiny, 20, "10 11");
  Result<Clip> ok = read_bvh(good);
  ASSERT_TRUE(ok.is_ok()) << ok.message();
  EXPECT_EQ(ok->source, good.string());
  EXPECT_EQ(ok->frame_count(), 2);
  EXPECT_TRUE(fails_at(read_bvh(bad), bad.string(), 20, "has 2 values"));

  const Result<Clip> missing = read_bvh(dir / "missing.bvh");
  ASSERT_FALSE(missing.is_ok());
  EXPECT_EQ(missing.message().rfind((dir / "missing.bvh").string() + ": ", 0), 0u)
      << missing.message();
  EXPECT_NE(missing.message().find("not found"), std::string::npos);
  const Result<Clip> directory = read_bvh(dir);
  ASSERT_FALSE(directory.is_ok());
  EXPECT_EQ(directory.message().rfind(dir.string() + ": ", 0), 0u) << directory.message();
}

// ---------------------------------------------------------------- malformed input

struct Malformed {
  const char* what;
  std::string text;
  int line;            // line the error must name
  const char* reason;  // part of the message after "<source>:<line>: "
};

std::vector<Malformed> malformed_cases() {
  const std::string& t = kTiny;
  const auto lines = lines_of(t);
  const std::string deep = [] {
    std::string s = "HIERARCHY\nROOT r {\nOFFSET 0 0 0\n";  // lines 1-3
    for (int k = 1; k <= 2000; ++k) s += "JOINT j" + std::to_string(k) + " {\nOFFSET 0 1 0\n";
    return s;
  }();
  return {
      {"empty file", "", 1, "empty file"},
      {"only blanks", "\n \n\t\n", 3, "expected 'HIERARCHY'"},
      {"no HIERARCHY", t.substr(10), 1, "expected 'HIERARCHY'"},
      {"too few values", with_line(t, 20, "10 11 12"), 20, "frame 2 has 3 values, expected 9"},
      {"too many values", with_line(t, 19, "1 2 3 4 5 6 7 8 9 10"), 19, "frame 1 has 10 values"},
      {"non-number value", with_line(t, 20, "10 11 x 13 14 15 16 17 7"), 20,
       "value 3 is not a number: 'x'"},
      {"number with suffix", with_line(t, 19, "1 2 3 4 5 6 7 8 9abc"), 19,
       "value 9 is not a number: '9abc'"},
      {"lone minus", with_line(t, 19, "1 2 - 4 5 6 7 8 9"), 19, "is not a number: '-'"},
      {"hex value", with_line(t, 19, "0x1 2 3 4 5 6 7 8 9"), 19, "is not a number"},
      {"NaN value", with_line(t, 19, "1 2 3 nan 5 6 7 8 9"), 19, "value 4 is not finite: 'nan'"},
      {"Inf value", with_line(t, 20, "10 11 12 13 14 15 16 -inf 7"), 20, "value 8 is not finite"},
      {"huge value", with_line(t, 20, "10 11 12 13 1e999 15 16 17 7"), 20, "out of range"},
      {"non-number OFFSET", with_line(t, 8, "OFFSET 0 ten 0"), 8,
       "OFFSET value of joint 'spine' is not a number"},
      {"NaN OFFSET", with_line(t, 12, "OFFSET 0 NaN 0"), 12, "not finite"},
      {"short OFFSET", with_line(t, 8, "OFFSET 0 10"), 9, "is not a number: 'CHANNELS'"},
      {"missing '}'", with_line(t, 15, ""), 16, "found 'MOTION'"},
      {"extra '}'", with_line(t, 15, "}\n}"), 16, "expected 'ROOT' or 'MOTION', found '}'"},
      {"missing '{'", with_line(t, 7, ""), 8, "expected '{' after joint 'spine', found 'OFFSET'"},
      {"stray '{'", with_line(t, 8, "{"), 8, "found '{'"},
      {"unknown channel", with_line(t, 9, "CHANNELS 3 Zrotation Wrotation Yrotation"), 9,
       "unknown channel name 'Wrotation'"},
      {"repeated channel", with_line(t, 9, "CHANNELS 3 Zrotation Xrotation Zrotation"), 9,
       "repeated"},
      {"CHANNELS 7",
       with_line(
           t, 5,
           "CHANNELS 7 Xposition Yposition Zposition Zrotation Yrotation Xrotation Xrotation"),
       5, "CHANNELS count 7 of joint 'hip' is not in 0..6"},
      {"CHANNELS -1", with_line(t, 9, "CHANNELS -1"), 9, "not in 0..6"},
      {"CHANNELS x", with_line(t, 9, "CHANNELS x Zrotation"), 9,
       "CHANNELS count is not an integer: 'x'"},
      {"second CHANNELS", with_line(t, 9, "CHANNELS 0\nCHANNELS 0"), 10, "second CHANNELS"},
      {"second OFFSET", with_line(t, 12, "OFFSET 0 5 0 OFFSET 0 5 0"), 12, "second OFFSET"},
      {"CHANNELS after child", with_line(with_line(t, 9, ""), 14, "CHANNELS 0 }"), 14,
       "after its child joints"},
      {"absurd frame count", with_line(t, 17, "Frames: 999999999999"), 17,
       "frame count 999999999999 is not in 0..10000000"},
      {"frame count beyond int64", with_line(t, 17, "Frames: 99999999999999999999999"), 17,
       "not an integer"},
      {"negative frame count", with_line(t, 17, "Frames: -1"), 17, "is not in 0.."},
      {"fractional frame count", with_line(t, 17, "Frames: 2.5"), 17,
       "frame count is not an integer: '2.5'"},
      {"more frames than text", with_line(t, 17, "Frames: 5000000"), 20,
       "file ends after 2 of 5000000 frames"},
      {"missing Frames", with_line(t, 17, "Framez: 2"), 17, "expected 'Frames:', found 'Framez:'"},
      {"missing Frame Time", with_line(t, 18, "FrameTime: 0.01"), 18, "expected 'Frame Time:'"},
      {"zero frame time", with_line(t, 18, "Frame Time: 0"), 18, "frame time '0' must be > 0"},
      {"negative frame time", with_line(t, 18, "Frame Time: -0.0083"), 18, "must be > 0"},
      {"infinite frame time", with_line(t, 18, "Frame Time: inf"), 18, "frame time is not finite"},
      {"NaN frame time", with_line(t, 18, "Frame Time: nan"), 18, "frame time is not finite"},
      {"text after frame time", with_line(t, 18, "Frame Time: 0.01 1 2 3"), 18,
       "unexpected '1' after the frame time"},
      {"missing MOTION", joined({lines.begin(), lines.begin() + 15}), 15,
       "expected 'ROOT' or 'MOTION', found end of file"},
      {"zero joints", "HIERARCHY\n\nMOTION\nFrames: 0\nFrame Time: 0.01\n", 3, "no joints"},
      {"missing OFFSET", with_line(t, 8, ""), 6, "joint 'spine' has no OFFSET"},
      {"unknown keyword", with_line(t, 8, "OFSET 0 10 0"), 8, "found 'OFSET'"},
      {"missing joint name", with_line(t, 6, "JOINT {"), 6,
       "expected a joint name after 'JOINT', found '{'"},
      {"End without Site", with_line(t, 10, "End Sight"), 10,
       "expected 'Site' after 'End', found 'Sight'"},
      {"CHANNELS in End Site", with_line(t, 12, "OFFSET 0 5 0 CHANNELS 0"), 12,
       "an End Site has no CHANNELS"},
      {"JOINT in End Site", with_line(t, 12, "OFFSET 0 5 0 JOINT x"), 12,
       "an End Site has no children"},
      {"ROOT inside a joint", with_line(t, 10, "ROOT x"), 10, "found 'ROOT'"},
      {"nesting too deep", deep, 2002, "nested deeper than 1000"},
  };
}

TEST(Bvh, MalformedInputNamesSourceLineAndReason) {
  for (const Malformed& m : malformed_cases()) {
    EXPECT_TRUE(fails_at(parse_bvh(m.text, kSource), kSource, m.line, m.reason)) << m.what;
  }
}

// Every cut of a valid file fails at the last line of what is left, with any line ending;
// only dropping the final newline still parses.
TEST(Bvh, TruncationAnywhereFailsAtTheLastLine) {
  for (const std::string eol : {"\n", "\r\n", "\r"}) {
    const std::string text = joined(lines_of(kTiny), eol);
    for (size_t cut = 0; cut < text.size(); ++cut) {
      const std::string prefix = text.substr(0, cut);
      const Result<Clip> r = parse_bvh(prefix, kSource);
      const std::string rest = text.substr(cut);  // a proper suffix of the final eol may go
      const bool only_final_eol_missing =
          rest.size() <= eol.size() &&
          eol.compare(eol.size() - rest.size(), rest.size(), rest) == 0;
      if (only_final_eol_missing) {
        EXPECT_TRUE(r.is_ok()) << "cut at " << cut;
      } else {
        EXPECT_TRUE(fails_at(r, kSource, last_line(prefix)))
            << "cut at " << cut << " of " << text.size();
      }
    }
  }
}

// Random byte edits of a valid file: every outcome is a clip or an error naming the source.
TEST(Bvh, RandomEditsNeverCrash) {
  std::mt19937 rng(12345);
  const std::string alphabet = "0123456789.-+eE{} \t\r\nXYZrotationpsiCHANNELSOFFSETJOINTEnd:";
  for (int trial = 0; trial < 3000; ++trial) {
    std::string text = kTiny;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      const size_t at = rng() % text.size();
      switch (rng() % 3) {
        case 0:
          text[at] = alphabet[rng() % alphabet.size()];
          break;
        case 1:
          text.erase(at, 1 + rng() % 8);
          break;
        default:
          text.insert(at, 1, static_cast<char>(rng() % 256));
          break;
      }
    }
    const Result<Clip> r = parse_bvh(text, kSource);
    if (!r.is_ok()) {
      EXPECT_EQ(r.message().rfind(kSource + ":", 0), 0u) << r.message();
    } else {
      EXPECT_EQ(r->channels.cols(), r->skeleton.channel_count());
    }
  }
}

// ---------------------------------------------------------------- writer and round trips

// A clip with several roots, channel subsets, a leaf without End Site, and values of many
// magnitudes (1e-14 .. 1e5, negative zero).
Clip synthetic_clip() {
  const std::string text = R"(HIERARCHY
ROOT mixamorig:Hips
{
  OFFSET 0.125 -3.5e-3 1e2
  CHANNELS 6 Zposition Xposition Yposition Yrotation Xrotation Zrotation
  JOINT a.1
  {
    OFFSET 1 2 3
    CHANNELS 3 Xrotation Zrotation Yrotation
    End Site
    {
      OFFSET 0 1.000001 0
    }
  }
  JOINT leaf
  {
    OFFSET -1 0 0
    CHANNELS 2 Yposition Zrotation
  }
}
ROOT second
{
  OFFSET 0 0 0
  CHANNELS 1 Xrotation
}
MOTION
Frames: 0
Frame Time: 0.0083333
)";
  Clip clip = parse_ok(text);
  if (clip.skeleton.channel_count() != 12) return Clip{};  // parse_ok has reported why
  clip.channels.resize(7, clip.skeleton.channel_count());
  for (Eigen::Index f = 0; f < clip.channels.rows(); ++f)
    for (Eigen::Index c = 0; c < clip.channels.cols(); ++c) {
      const Eigen::Index k = f * clip.channels.cols() + c;
      clip.channels(f, c) = static_cast<double>(k % 23 - 11) * 1.2345678901234 *
                            std::pow(10.0, static_cast<double>(k % 20) - 14.0);
    }
  clip.channels(0, 0) = -0.0;
  clip.channels(1, 1) = 359.99999999;
  return clip;
}

TEST(Bvh, FormatThenParseReproducesEveryChannel) {
  const Clip clip = synthetic_clip();
  ASSERT_EQ(clip.skeleton.joints.size(), 5u);
  Result<Clip> again = parse_bvh(format_bvh(clip), kSource);
  ASSERT_TRUE(again.is_ok()) << again.message();
  EXPECT_TRUE(same_clip(clip, *again, kRoundTripRelTol));
  EXPECT_EQ(format_bvh(*again), format_bvh(clip));
}

// Joints in an order that is parent-before-child but not depth-first: the writer still emits
// each frame's values in the order of the hierarchy it writes.
TEST(Bvh, FormatFollowsTheWrittenHierarchyNotTheJointOrder) {
  Clip clip;
  auto joint = [](const char* name, int parent, Eigen::Vector3d offset) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.offset_cm = offset;
    j.channels = {Channel::Zrotation, Channel::Xrotation};
    return j;
  };
  clip.skeleton.joints = {joint("root", -1, {0, 0, 0}), joint("a", 0, {1, 0, 0}),
                          joint("b", 0, {0, 1, 0}), joint("a_child", 1, {0, 0, 1})};
  for (size_t i = 0; i < 4; ++i) clip.skeleton.joints[i].first_channel = static_cast<int>(2 * i);
  clip.channels.resize(2, 8);
  for (Eigen::Index c = 0; c < 8; ++c) {
    clip.channels(0, c) = static_cast<double>(c);
    clip.channels(1, c) = static_cast<double>(10 * c);
  }
  Result<Clip> again = parse_bvh(format_bvh(clip), kSource);
  ASSERT_TRUE(again.is_ok()) << again.message();
  ASSERT_EQ(again->skeleton.joints.size(), 4u);
  for (const Joint& j : clip.skeleton.joints) {
    const int k = again->skeleton.find(j.name);
    ASSERT_GE(k, 0) << j.name;
    const Joint& read = again->skeleton.joints[static_cast<size_t>(k)];
    if (j.parent < 0) {
      EXPECT_EQ(read.parent, -1) << j.name;
    } else {
      ASSERT_GE(read.parent, 0) << j.name;
      EXPECT_EQ(again->skeleton.joints[static_cast<size_t>(read.parent)].name,
                clip.skeleton.joints[static_cast<size_t>(j.parent)].name);
    }
    for (Eigen::Index f = 0; f < 2; ++f)
      for (int c = 0; c < 2; ++c)
        EXPECT_EQ(again->channels(f, read.first_channel + c), clip.channels(f, j.first_channel + c))
            << j.name << " frame " << f << " channel " << c;
  }
}

TEST(Bvh, WriteIsAtomicAndRoundTrips) {
  const auto dir = test::scratch_dir("bvh_write");
  const auto path = dir / "out.bvh";
  std::ofstream(path) << "old content";
  const Clip clip = synthetic_clip();
  ASSERT_EQ(clip.skeleton.joints.size(), 5u);
  ASSERT_TRUE(write_bvh(clip, path).is_ok());
  EXPECT_FALSE(std::filesystem::exists(dir / "out.bvh.tmp"));
  Result<Clip> again = read_bvh(path);
  ASSERT_TRUE(again.is_ok()) << again.message();
  EXPECT_TRUE(same_clip(clip, *again, kRoundTripRelTol));

  const auto nowhere = dir / "no" / "such" / "dir.bvh";
  const Status missing_dir = write_bvh(clip, nowhere);
  ASSERT_FALSE(missing_dir.is_ok());
  EXPECT_EQ(missing_dir.message().rfind(nowhere.string() + ": ", 0), 0u) << missing_dir.message();

  Clip bad = clip;
  bad.channels(3, 2) = std::nan("");
  const Status non_finite = write_bvh(bad, path);
  ASSERT_FALSE(non_finite.is_ok());
  EXPECT_NE(non_finite.message().find("non-finite"), std::string::npos);
  bad = clip;
  bad.skeleton.joints[1].name = "line\nbreak";  // (inner blanks are fine: JointNamesWithBlanks...)
  EXPECT_FALSE(write_bvh(bad, path).is_ok());
  bad = clip;
  bad.skeleton.joints[3].first_channel = 1000;  // "leaf", 2 channels
  EXPECT_FALSE(write_bvh(bad, path).is_ok());
  EXPECT_FALSE(std::filesystem::exists(dir / "out.bvh.tmp"));
  Result<Clip> unchanged = read_bvh(path);  // failed writes leave the last good file alone
  ASSERT_TRUE(unchanged.is_ok());
  EXPECT_TRUE(same_clip(clip, *unchanged, kRoundTripRelTol));
}

// ---------------------------------------------------------------- real data

struct RealFile {
  const char* path;  // under data_dir()
  int frames;        // from the data README
};

constexpr RealFile kRealFiles[] = {
    {"martial/03.bvh", 2750}, {"martial/04.bvh", 1317}, {"martial/05.bvh", 2461},
    {"martial/06.bvh", 3262}, {"martial/07.bvh", 1473}, {"martial/08.bvh", 2151},
    {"martial/09.bvh", 2002}, {"indian/04.bvh", 3144},  {"indian/06.bvh", 2515},
    {"indian/07.bvh", 2314},  {"indian/08.bvh", 2750},  {"indian/13.bvh", 1996},
    {"indian/14.bvh", 2996}};
constexpr int kRealJoints = 57;  // incl. 14 End Sites
constexpr int kRealEndSites = 14;
constexpr int kRealChannels = 6 + 42 * 3;

TEST(Bvh, RealDataEveryFileReads) {
  INBETWEEN_REQUIRE_DATA();
  std::map<std::string, int> expected;
  for (const RealFile& f : kRealFiles) expected[f.path] = f.frames;
  int seen = 0;
  for (const char* folder : {"martial", "indian"}) {
    for (const auto& entry : std::filesystem::directory_iterator(test::data_dir() / folder)) {
      if (entry.path().extension() != ".bvh") continue;
      const std::string key = std::string(folder) + "/" + entry.path().filename().string();
      ASSERT_TRUE(expected.count(key)) << key << " is not in the data README";
      std::vector<std::string> warnings;
      Result<Clip> clip = read_bvh(entry.path(), &warnings);
      ASSERT_TRUE(clip.is_ok()) << clip.message();
      EXPECT_EQ(clip->frame_count(), expected[key]) << key;
      EXPECT_EQ(clip->skeleton.joints.size(), static_cast<size_t>(kRealJoints)) << key;
      int end_sites = 0;
      for (const Joint& j : clip->skeleton.joints) end_sites += j.end_site ? 1 : 0;
      EXPECT_EQ(end_sites, kRealEndSites) << key;
      EXPECT_EQ(clip->channels.cols(), kRealChannels) << key;
      EXPECT_EQ(clip->skeleton.joints[0].name, "hip") << key;
      EXPECT_NEAR(clip->frame_time_s, 1.0 / 120.0, kFrameTime120Tol_s) << key;
      EXPECT_TRUE(warnings.empty()) << key << ": " << (warnings.empty() ? "" : warnings[0]);
      ++seen;
    }
  }
  EXPECT_EQ(seen, static_cast<int>(std::size(kRealFiles)));
}

TEST(Bvh, RealDataRoundTrip) {
  INBETWEEN_REQUIRE_DATA();
  Result<Clip> clip = read_bvh(test::data_dir() / "martial" / "04.bvh");
  ASSERT_TRUE(clip.is_ok()) << clip.message();
  const auto path = test::scratch_dir("bvh_real_round_trip") / "04.bvh";
  ASSERT_TRUE(write_bvh(*clip, path).is_ok());
  Result<Clip> again = read_bvh(path);
  ASSERT_TRUE(again.is_ok()) << again.message();
  EXPECT_TRUE(same_clip(*clip, *again, kRoundTripRelTol));
}

}  // namespace
}  // namespace inbetween
