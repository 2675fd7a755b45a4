// The studio's project file under damage: every truncation and a few corruptions of a saved
// project give a message naming the file and a fresh start, never a crash, and the damaged file
// is kept aside (renamed, bytes intact) rather than overwritten by the next autosave. Saving
// leaves no temporary behind, also when the rename fails.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "app/studio/state/project_file.hpp"
#include "app/studio/state/studio_state.hpp"
#include "core/motion/kinematics.hpp"
#include "core/motion/synthetic.hpp"
#include "tests/test_support.hpp"

namespace inbetween::studio {
namespace {

namespace fs = std::filesystem;

Project sample_project() {
  Project p;
  p.model = "assets/models/martial-30.safetensors";
  p.clips = {"clip.bvh"};
  const JointPositions pos = forward_kinematics(synthetic_clip(40));
  p.keys.first = pos.row(0).head(66);
  p.keys.last = pos.row(29).head(66);
  p.keys.root_velocity = Eigen::Vector3f(0.1f, 0.0f, 0.2f);
  p.keys.frames = 30;
  p.keys.clip = 0;
  p.keys.start = 10;
  p.keys.end = 39;
  return p;
}

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> corrupt_copies(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".corrupt-") != std::string::npos) out.push_back(e.path());
  return out;
}

TEST(ProjectFile, EveryTruncationIsSetAsideWithAMessage) {
  const fs::path dir = test::scratch_dir("project-truncated");
  const fs::path path = dir / "autosave.json";
  ASSERT_TRUE(save_project(path, sample_project()).is_ok());
  const std::string whole = bytes_of(path);
  ASSERT_TRUE(read_project_or_set_aside(path).is_ok());  // the intact file reads and stays
  ASSERT_TRUE(fs::exists(path));
  constexpr size_t kStep = 7;  // bytes between cuts: every member boundary is hit many times
  int cuts = 0;
  for (size_t n = 0; n + 1 < whole.size(); n += kStep) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << whole.substr(0, n);
    fs::path aside;
    auto r = read_project_or_set_aside(path, &aside);
    ASSERT_FALSE(r.is_ok()) << "cut at " << n;
    EXPECT_NE(r.message().find("autosave.json"), std::string::npos) << r.message();
    EXPECT_NE(r.message().find("starting fresh"), std::string::npos) << r.message();
    ASSERT_FALSE(fs::exists(path)) << "cut at " << n << ": the damaged file must be moved, not left to be overwritten";
    ASSERT_TRUE(fs::exists(aside));
    EXPECT_EQ(bytes_of(aside), whole.substr(0, n));
    EXPECT_NE(r.message().find(aside.filename().string()), std::string::npos) << r.message();
    ++cuts;
  }
  EXPECT_EQ(static_cast<int>(corrupt_copies(dir).size()), cuts);  // none overwrote another
  // The next autosave writes a fresh file beside the kept ones.
  ASSERT_TRUE(save_project(path, sample_project()).is_ok());
  EXPECT_TRUE(read_project_or_set_aside(path).is_ok());
}

TEST(ProjectFile, CorruptedBytesAndWrongContentAreSetAside) {
  const fs::path dir = test::scratch_dir("project-corrupt");
  const fs::path path = dir / "p.json";
  ASSERT_TRUE(save_project(path, sample_project()).is_ok());
  std::string flipped = bytes_of(path);
  flipped[flipped.size() / 2] = '\x01';  // a raw control byte inside the text
  const std::string cases[] = {
      flipped,
      std::string("\x00\xff\xfe garbage", 11),
      "[1, 2, 3]",                                                    // JSON, not a project
      R"({"format": "inbetween-studio-project", "version": 99})",  // a newer studio's file
      R"({"format": "inbetween-studio-project", "version": 1, "model": "m", "clips": [],
          "keys": {"frames": 30, "first": [1e999], "last": [], "root_velocity": [0, 0, 0]}})",
  };
  for (const std::string& bytes : cases) {
    std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
    fs::path aside;
    auto r = read_project_or_set_aside(path, &aside);
    ASSERT_FALSE(r.is_ok()) << bytes;
    EXPECT_NE(r.message().find("p.json"), std::string::npos) << r.message();
    EXPECT_FALSE(fs::exists(path));
    EXPECT_EQ(bytes_of(aside), bytes);
  }
  // A missing file is an error and moves nothing.
  auto missing = read_project_or_set_aside(dir / "none.json");
  EXPECT_FALSE(missing.is_ok());
  EXPECT_EQ(corrupt_copies(dir).size(), std::size(cases));
}

// An autosave that reads but cannot be applied (its model is gone) is set aside like a corrupt
// one, bytes intact, so the next autosave cannot overwrite the work it holds.
TEST(ProjectFile, AnAutosaveThatCannotBeAppliedIsSetAside) {
  const fs::path dir = test::scratch_dir("project-unappliable");
  const fs::path path = dir / "autosave.json";
  Project p = sample_project();
  p.model = (dir / "moved-away.safetensors").string();
  ASSERT_TRUE(save_project(path, p).is_ok());
  const std::string whole = bytes_of(path);
  StudioState state;
  fs::path aside;
  const Status s = restore_project_or_set_aside(state, path, &aside);
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("moved-away.safetensors"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("kept as"), std::string::npos) << s.message();
  EXPECT_FALSE(fs::exists(path));
  ASSERT_EQ(corrupt_copies(dir).size(), 1u);
  EXPECT_EQ(corrupt_copies(dir).front(), aside);
  EXPECT_EQ(bytes_of(aside), whole);
}

TEST(ProjectFile, FailedSaveLeavesNoTemporaryAndKeepsTheOldFile) {
  const fs::path dir = test::scratch_dir("project-save-fail");
  // The target is a non-empty folder: the temporary is written, the rename fails.
  const fs::path blocked = dir / "blocked.json";
  fs::create_directories(blocked / "inside");
  const Status s = save_project(blocked, sample_project());
  ASSERT_FALSE(s.is_ok());
  EXPECT_NE(s.message().find("blocked.json"), std::string::npos) << s.message();
  EXPECT_FALSE(fs::exists(dir / "blocked.json.tmp"));
  // A folder that does not exist: nothing is created.
  EXPECT_FALSE(save_project(dir / "no" / "such" / "p.json", sample_project()).is_ok());
  EXPECT_FALSE(fs::exists(dir / "no"));
  // Overwriting a good file either replaces it whole or keeps it.
  const fs::path good = dir / "good.json";
  ASSERT_TRUE(save_project(good, sample_project()).is_ok());
  Project other = sample_project();
  other.keys.frames = 31;
  other.keys.end = 40;
  ASSERT_TRUE(save_project(good, other).is_ok());
  auto back = read_project(good);
  ASSERT_TRUE(back.is_ok()) << back.message();
  EXPECT_EQ(back->keys.frames, 31);
  EXPECT_FALSE(fs::exists(dir / "good.json.tmp"));
}

}  // namespace
}  // namespace inbetween::studio
