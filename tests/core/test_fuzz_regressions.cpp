// Inputs the fuzzers (tests/fuzz) found crashing, reduced to a few bytes of our own: each must
// now give an error value naming the file and line. Under the asan preset these also prove the
// memory is never touched out of bounds (the original failures were silent in release builds).
#include <gtest/gtest.h>

#include <string>

#include "core/motion/bvh.hpp"

namespace inbetween {
namespace {

// fuzz_bvh, heap-buffer-overflow: a frame with more values than channels stored the second and
// later extra values past the end of the motion matrix (only the first extra one was skipped).
TEST(FuzzRegression, BvhFrameWithManyExtraValuesIsAnErrorNotAWrite) {
  const std::string text =
      "HIERARCHY\nROOT hip\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xposition Yposition Zposition\n"
      "  End Site\n  {\n    OFFSET 0 1 0\n  }\n}\nMOTION\nFrames: 2\nFrame Time: 0.01\n"
      "0 0 0\n1 2 3 4 5 6 7 8 9 10 11 12\n";
  auto clip = parse_bvh(text, "extra.bvh");
  ASSERT_FALSE(clip);
  EXPECT_EQ(clip.message(), "extra.bvh:15: frame 2 has 12 values, expected 3 (one per channel)");
}

}  // namespace
}  // namespace inbetween
