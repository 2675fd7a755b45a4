// The flag parser shared by `inbetween` and `inbetween-studio` (app/flags/flag_set.hpp): values,
// defaults, ranges, choices, switches, positionals, and errors that name the flag.
#include <gtest/gtest.h>

#include "app/flags/flag_set.hpp"

namespace inbetween::flags {
namespace {

// A command with one flag of each kind, as the commands declare them.
struct Example {
  int frames = 30;
  double lr = 0.0005;
  std::string split = "window", out;
  bool mirror = true, json = false;
  std::vector<std::string> clips, inputs;
  FlagSet set{"inbetween example", "usage: inbetween example DIR... [flags]\n\nAn example."};
  Example() {
    set.whole("--frames", frames, 3, 100000, "transition length f");
    set.real("--lr", lr, 1e-12, 10, "learning rate");
    set.choice("--split", split, {"window", "file"}, "how test windows are held out");
    set.text("--out", out, "FILE", "where to write");
    set.on_off("--mirror", mirror, "mirrored copies");
    set.toggle("--json", json, "print JSON");
    set.repeated("--clip", clips, "FILE", "a clip (repeatable)");
    set.positionals("inputs", inputs, "folders or .bvh files");
  }
  std::string error(const std::vector<std::string>& argv) {
    auto r = set.parse(argv);
    return r ? std::string("(parsed)") : r.message();
  }
};

TEST(FlagSet, DefaultsStayWhenAFlagIsAbsent) {
  Example e;
  ASSERT_TRUE(e.set.parse({}).is_ok());
  EXPECT_EQ(e.frames, 30);
  EXPECT_DOUBLE_EQ(e.lr, 0.0005);
  EXPECT_EQ(e.split, "window");
  EXPECT_TRUE(e.mirror);
  EXPECT_FALSE(e.json);
  EXPECT_FALSE(e.set.given("--frames"));
}

TEST(FlagSet, ReadsEveryKindInAnyOrder) {
  Example e;
  auto r = e.set.parse({"a", "--frames", "60", "--lr=1e-4", "--split", "file", "b", "--mirror", "off", "--json",
                        "--clip", "x.bvh", "--clip", "y.bvh", "--out", "m.safetensors"});
  ASSERT_TRUE(r.is_ok()) << r.message();
  EXPECT_EQ(*r, Parsed::kRun);
  EXPECT_EQ(e.frames, 60);
  EXPECT_DOUBLE_EQ(e.lr, 1e-4);
  EXPECT_EQ(e.split, "file");
  EXPECT_FALSE(e.mirror);
  EXPECT_TRUE(e.json);
  EXPECT_EQ(e.out, "m.safetensors");
  EXPECT_EQ(e.clips, (std::vector<std::string>{"x.bvh", "y.bvh"}));
  EXPECT_EQ(e.inputs, (std::vector<std::string>{"a", "b"}));
  EXPECT_TRUE(e.set.given("--frames"));
  EXPECT_FALSE(e.set.given("--clip") && e.clips.empty());
}

TEST(FlagSet, TheLastOfARepeatedValueFlagWins) {
  Example e;
  ASSERT_TRUE(e.set.parse({"--frames", "40", "--frames", "50"}).is_ok());
  EXPECT_EQ(e.frames, 50);
}

TEST(FlagSet, NegativeNumbersAreValuesNotFlags) {
  int offset = 0;
  FlagSet set{"inbetween example", "x"};
  set.whole("--offset", offset, -100, 100, "an offset");
  ASSERT_TRUE(set.parse({"--offset", "-7"}).is_ok());
  EXPECT_EQ(offset, -7);
}

TEST(FlagSet, ErrorsNameTheFlagAndTheReason) {
  Example e;
  EXPECT_EQ(e.error({"--frames", "abc"}), "flag --frames: 'abc' is not a whole number");
  EXPECT_EQ(e.error({"--frames", "2"}), "flag --frames: 2 is out of range [3, 100000]");
  EXPECT_EQ(e.error({"--lr", "1e-4x"}), "flag --lr: '1e-4x' is not a number");
  EXPECT_EQ(e.error({"--lr", "20"}), "flag --lr: 20 is out of range [1e-12, 10]");
  EXPECT_EQ(e.error({"--split", "half"}), "flag --split: 'half' is not one of window, file");
  EXPECT_EQ(e.error({"--mirror", "yes"}), "flag --mirror: 'yes' is not one of on, off");
  EXPECT_EQ(e.error({"x", "--split"}), "flag --split needs a value");
  EXPECT_EQ(e.error({"--bogus", "x"}), "unknown flag --bogus (see --help)");
  EXPECT_EQ(e.error({"--bogus=3"}), "unknown flag --bogus (see --help)");
  EXPECT_EQ(e.error({"--json=yes"}), "flag --json takes no value");
}

TEST(FlagSet, AnArgumentWhereNoneIsExpectedIsAnError) {
  bool json = false;
  FlagSet set{"inbetween example", "x"};
  set.toggle("--json", json, "print JSON");
  auto r = set.parse({"stray"});
  ASSERT_FALSE(r.is_ok());
  EXPECT_EQ(r.message(), "unexpected argument 'stray' (see --help)");
}

TEST(FlagSet, HelpIsAskedForAndListsEveryFlagWithItsDefault) {
  Example e;
  auto r = e.set.parse({"--help", "--frames", "60"});
  ASSERT_TRUE(r.is_ok());
  EXPECT_EQ(*r, Parsed::kHelp);
  const std::string help = e.set.help();
  EXPECT_NE(help.find("usage: inbetween example DIR... [flags]"), std::string::npos) << help;
  EXPECT_NE(help.find("--frames N"), std::string::npos) << help;
  EXPECT_NE(help.find("transition length f (default 30)"), std::string::npos) << help;
  EXPECT_NE(help.find("--split window|file"), std::string::npos) << help;
  EXPECT_NE(help.find("--mirror on|off"), std::string::npos) << help;
  EXPECT_NE(help.find("mirrored copies (default on)"), std::string::npos) << help;
  EXPECT_NE(help.find("--json"), std::string::npos) << help;
  EXPECT_EQ(help.find("(default )"), std::string::npos) << help;
}

}  // namespace
}  // namespace inbetween::flags
