// The one atomic writer (core/text_file) and the writers built on it (models, checkpoints, BVH):
// a failed write or rename leaves the old file as it was and no temporary behind; a writer that
// fails after creating its temporary (an image library, ffmpeg) has it removed.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/motion/bvh.hpp"
#include "core/motion/synthetic.hpp"
#include "core/io/text_file.hpp"
#include "test_support.hpp"

namespace inbetween {
namespace {

namespace fs = std::filesystem;

std::string bytes_of(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

size_t files_in(const fs::path& dir) {
  size_t n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir)) n += e.is_regular_file();
  return n;
}

TEST(AtomicWrite, ReplacesWholeOrKeepsTheOldFile) {
  const fs::path dir = test::scratch_dir("atomic-write");
  const fs::path path = dir / "a.json";
  ASSERT_TRUE(write_text_file_atomic(path, "old"));
  ASSERT_TRUE(write_text_file_atomic(path, "new text"));
  EXPECT_EQ(bytes_of(path), "new text");
  const std::string binary("\x00\x01\xff", 3);
  ASSERT_TRUE(write_file_atomic(path, std::string_view(binary)));
  EXPECT_EQ(bytes_of(path), binary);
  EXPECT_EQ(files_in(dir), 1u);

  // The rename fails (the target is a non-empty folder): error names the file, no temporary.
  fs::create_directories(dir / "blocked" / "inside");
  const Status s = write_text_file_atomic(dir / "blocked", "x");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("blocked"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("cannot rename"), std::string::npos) << s.message();
  EXPECT_FALSE(fs::exists(dir / "blocked.tmp"));
  // No such folder.
  EXPECT_FALSE(write_text_file_atomic(dir / "no" / "f.txt", "x"));
  EXPECT_EQ(files_in(dir), 1u);
  EXPECT_EQ(bytes_of(path), binary);
}

TEST(AtomicWrite, WriterCallbackFailureRemovesItsTemporary) {
  const fs::path dir = test::scratch_dir("atomic-with");
  const fs::path path = dir / "out.mp4";
  EXPECT_EQ(atomic_temporary(path, true), dir / "out.mp4.tmp.mp4");
  EXPECT_EQ(atomic_temporary(path), dir / "out.mp4.tmp");
  ASSERT_TRUE(write_text_file_atomic(path, "old"));
  // The writer made half a file, then failed.
  const Status failed = write_file_atomic_with(path, [](const fs::path& tmp) -> Status {
    std::ofstream(tmp) << "half";
    return Error{"encoder stopped"};
  }, true);
  ASSERT_FALSE(failed);
  EXPECT_EQ(failed.message(), "encoder stopped");
  EXPECT_EQ(bytes_of(path), "old");
  EXPECT_EQ(files_in(dir), 1u);
  // The writer claimed success but made no file.
  EXPECT_FALSE(write_file_atomic_with(path, [](const fs::path&) { return Status::ok(); }, true));
  EXPECT_EQ(bytes_of(path), "old");
  // A good writer.
  ASSERT_TRUE(write_file_atomic_with(path, [](const fs::path& tmp) -> Status {
    std::ofstream(tmp) << "movie";
    return Status::ok();
  }, true));
  EXPECT_EQ(bytes_of(path), "movie");
  EXPECT_EQ(files_in(dir), 1u);
}

TEST(AtomicWrite, BvhWriterLeavesNoTemporaryOnFailure) {
  const fs::path dir = test::scratch_dir("atomic-bvh");
  fs::create_directories(dir / "blocked.bvh" / "inside");
  const Status s = write_bvh(synthetic_clip(3), dir / "blocked.bvh");
  ASSERT_FALSE(s);
  EXPECT_NE(s.message().find("blocked.bvh"), std::string::npos) << s.message();
  EXPECT_FALSE(fs::exists(dir / "blocked.bvh.tmp"));
  ASSERT_TRUE(write_bvh(synthetic_clip(3), dir / "ok.bvh"));
  EXPECT_TRUE(read_bvh(dir / "ok.bvh"));
}

}  // namespace
}  // namespace inbetween
