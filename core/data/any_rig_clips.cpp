// Clips of any rig for datasets (see any_rig_clips.hpp).
#include "core/data/any_rig_clips.hpp"

#include "core/data/dataset.hpp"
#include "core/motion/bvh.hpp"

namespace inbetween {

namespace fs = std::filesystem;

Result<std::vector<MotionClip>> load_any_rig_clips(const std::vector<fs::path>& paths, const JointProfile& profile,
                                                   const RigClipOptions& options,
                                                   const std::function<void(size_t, size_t)>& progress) {
  auto files = list_bvh_files(paths);
  if (!files) return files.error();
  std::vector<MotionClip> clips;
  clips.reserve(files->size());
  for (size_t k = 0; k < files->size(); ++k) {
    const fs::path& f = (*files)[k];
    auto rig = read_rig_clip(f, profile, options);
    if (!rig) return rig.error();
    if (!rig->retarget) {
      std::string why;
      for (const auto& p : rig->mapping.problems) why += (why.empty() ? "" : "; ") + p;
      return Error{f.string() + ": the model's profile " + profile.name + " cannot use this rig: " + why +
                   " (inspect it with `inbetween info`, fix it with --mapping)"};
    }
    clips.push_back(model_view(*rig, 0));
    clips.back().source = f.string();
    if (progress && (k % 64 == 63 || k + 1 == files->size())) progress(k + 1, files->size());
  }
  return clips;
}

Result<JointProfile> profile_for_inputs(const std::vector<fs::path>& paths, const JointProfile& names) {
  auto files = list_bvh_files(paths);
  if (!files) return files.error();
  for (const fs::path& f : *files) {
    auto clip = read_bvh(f);
    if (!clip) return clip.error();
    auto p = profile_from_skeleton(clip->skeleton, names.joint_names, names.name);
    if (p && p->parents == names.parents) return p;
  }
  return Error{"no input has the skeleton of profile " + names.name +
               " (its joints and rest offsets are the model's); add one such clip (e.g. "
               "../shared/data/cmu-aclstm/standard.bvh) or pass --profile-from MODEL.safetensors"};
}

}  // namespace inbetween
