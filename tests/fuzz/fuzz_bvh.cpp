// libFuzzer harness: BVH text -> parse_bvh; a clip that parses is put through forward kinematics,
// written back (format_bvh) and read again, which must give the same joints and frame count.
// Bad input must come back as an error value, never a crash, leak, hang or huge allocation.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "core/motion/bvh.hpp"
#include "core/motion/kinematics.hpp"

namespace {
// Forward kinematics cost is frames × joints; bounded so one input stays well under a second.
constexpr long long kMaxKinematicsWork = 2'000'000;
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> warnings;
  auto clip = inbetween::parse_bvh(text, "fuzz.bvh", &warnings);
  if (!clip) {
    if (clip.message().empty()) std::abort();  // every error names the file and reason
    return 0;
  }
  const long long work = static_cast<long long>(clip->frame_count()) * static_cast<long long>(clip->skeleton.joints.size());
  if (work <= kMaxKinematicsWork) {
    const inbetween::JointPositions p = inbetween::forward_kinematics(*clip);
    if (p.rows() != clip->frame_count()) std::abort();
  }
  if (clip->channels.allFinite() && clip->frame_time_s > 0 && work <= kMaxKinematicsWork) {
    auto again = inbetween::parse_bvh(inbetween::format_bvh(*clip), "fuzz-roundtrip.bvh");
    if (!again || again->frame_count() != clip->frame_count() ||
        again->skeleton.joints.size() != clip->skeleton.joints.size())
      std::abort();  // what we write we must read back
  }
  return 0;
}
