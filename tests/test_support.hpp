// Shared helpers for tests: where the real data lives and how a missing folder is handled.
// Real-data tests skip with a message when ../shared/data is absent, except under CI=true,
// where a missing folder is a failure (CI must never pass by skipping the real data).
#pragma once
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace inbetween::test {

// The CMU acLSTM folder (martial/, indian/), from $INBETWEEN_DATA or the build-time default.
inline std::filesystem::path data_dir() {
  if (const char* env = std::getenv("INBETWEEN_DATA")) return env;
  return INBETWEEN_TEST_DATA_DIR;
}

// Real BVH files of other exporters and rigs (../shared/data/bvh-zoo), beside the acLSTM folder.
inline std::filesystem::path zoo_dir() { return (data_dir() / ".." / "bvh-zoo").lexically_normal(); }

// The unpacked Bandai Namco takes (tools/unpack_bandai): $INBETWEEN_BANDAI_DIR, else the tool's
// default folder under $XDG_CACHE_HOME (or ~/.cache).
inline std::filesystem::path bandai_dir() {
  if (const char* env = std::getenv("INBETWEEN_BANDAI_DIR")) return env;
  if (const char* cache = std::getenv("XDG_CACHE_HOME")) return std::filesystem::path(cache) / "inbetween/data/bandai-namco-2";
  const char* home = std::getenv("HOME");
  return std::filesystem::path(home ? home : "/tmp") / ".cache/inbetween/data/bandai-namco-2";
}

inline bool running_in_ci() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

// A fresh, empty scratch folder under the build tree for fixtures a test writes.
inline std::filesystem::path scratch_dir(const std::string& name) {
  auto dir = std::filesystem::path(INBETWEEN_BINARY_DIR) / "test-scratch" / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace inbetween::test

// Use at the top of a real-data test: skips (or fails under CI=true) when the data is missing.
#define INBETWEEN_REQUIRE_DATA()                                                       \
  do {                                                                                 \
    if (!std::filesystem::is_directory(::inbetween::test::data_dir() / "martial")) {   \
      if (::inbetween::test::running_in_ci())                                          \
        FAIL() << "CI=true but the real data is missing: "                             \
               << ::inbetween::test::data_dir();                                      \
      GTEST_SKIP() << "real data not found at " << ::inbetween::test::data_dir();      \
    }                                                                                  \
  } while (0)

// Use at the top of a test of other exporters' files: skips (or fails under CI=true) without them.
#define INBETWEEN_REQUIRE_ZOO()                                                        \
  do {                                                                                 \
    if (!std::filesystem::is_directory(::inbetween::test::zoo_dir())) {                \
      if (::inbetween::test::running_in_ci())                                          \
        FAIL() << "CI=true but the BVH zoo is missing: " << ::inbetween::test::zoo_dir(); \
      GTEST_SKIP() << "BVH zoo not found at " << ::inbetween::test::zoo_dir();         \
    }                                                                                  \
  } while (0)
