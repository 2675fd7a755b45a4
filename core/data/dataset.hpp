// Datasets of the paper (§5, §6, Table 1): clips -> windows of f frames at stride Δ, a seeded
// 90/10 split (window level as in the paper, or file level), ×4 rotation augmentation.
// Not for: features (features.hpp) or batching for training (core/train).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "core/motion/kinematics.hpp"
#include "core/motion/motion_clip.hpp"
#include "core/motion/profile.hpp"
#include "core/result.hpp"

namespace inbetween {


// A window: `frames` consecutive frames of clip `clip` from `start`, rotated `quarter_turns`
// × 90° about the vertical (Y) axis (augmentation, §5), then mirrored left/right when
// `mirrored` (augmentation of the generalizing recipe, body_frame.hpp).
struct Window {
  int clip = 0;
  int start = 0;
  int quarter_turns = 0;
  bool mirrored = false;
};

// kWindow: the paper's 90/10 split of windows; kFile: whole clips held out (a seeded draw or
// named clips); kTake: per take group (take_group: e.g. one content × style of Bandai Namco, or one
// acLSTM folder), one whole take for test and one for validation, the rest for training.
enum class SplitMode { kWindow, kFile, kTake };

struct DatasetOptions {
  int frames = 30;             // f ≥ 3; with min_frames, the longest transition (windows are this long)
  // Variable length (the general model): > 0 trains on transitions of every length in
  // [min_frames, frames], cut from the windows (core/train/sampled_sequences.hpp); 0 = f only.
  int min_frames = 0;
  int stride = 15;             // Δ
  double fps = 0;              // 0 = native; otherwise resample clips to this rate
  SplitMode split = SplitMode::kWindow;
  std::uint64_t seed = 1;
  double test_fraction = 0.1;  // 90/10
  bool augment = true;         // ×4 training windows (0°, 90°, 180°, 270°)
  // Non-empty: every training window is also used mirrored; joint j ↔ mirror_map[j]
  // (body_frame.hpp mirror_map). Only training windows are mirrored.
  std::vector<int> mirror_map;
  // Speed factors s (valid_time_warp): every clip holding training windows is also added played
  // s× as fast (time_warped), and its windows join the training windows. Empty = off.
  std::vector<double> time_warps;
  // File split only: after the test clips, this many whole clips (in the same seeded order) hold
  // the validation windows (early stopping and every choice of setting). 0 = validate on test
  // (the paper's protocol).
  int validation_clips = 0;
  // File split only: name the test clip and the validation clip (e.g. "08.bvh", "indian/04.bvh")
  // instead of drawing them; empty = drawn as above. For leave-one-clip-out tables.
  // Take split: comma-separated lists, at most one name per take group; a group with a named clip
  // uses it instead of its draw.
  std::string test_clip, validation_clip;
};

struct Dataset {
  DatasetOptions options;
  std::vector<MotionClip> clips;
  std::vector<Window> train;      // original training windows (quarter_turns = 0)
  std::vector<Window> augmented;  // train × 4 rotations (or = train without augmentation), × 2 mirrored
  std::vector<Window> validation; // windows of the validation clips (empty: validate on test)
  std::vector<Window> test;
  // The windows early stopping and model selection look at: validation, or test when it is empty.
  const std::vector<Window>& validation_or_test() const { return validation.empty() ? test : validation; }
  int window_count() const { return static_cast<int>(train.size() + test.size()); }
};

// Every .bvh in each folder (sorted by name) or each file given, read and mapped as `generate`
// reads a clip (rig_clip.hpp read_rig_clip): the model's own rig (every joint by name) reduced to
// the profile's joints of its FK, any other rig retargeted onto the profile's bones (model_view,
// at the file's rate). Errors name the file (and line, from the reader) or why the model cannot
// use its rig.
Result<std::vector<MotionClip>> load_clips(const std::vector<std::filesystem::path>& paths,
                                           const JointProfile& profile);

// The .bvh files named by `paths`: folders expand to their .bvh files sorted by name.
Result<std::vector<std::filesystem::path>> list_bvh_files(const std::vector<std::filesystem::path>& paths);

// The profile `names` (joint names and parents) with rest offsets from the skeleton of the
// first clip in `paths`, so a model file can pose the skeleton without any BVH.
Result<JointProfile> profile_for_clips(const std::vector<std::filesystem::path>& paths, const JointProfile& names);

// The clip played `speed`× as fast at its own rate: frame k is the source at frame k · speed
// (linear between frames), floor((n − 1) / speed) + 1 frames; source "<source>@<speed>x".
MotionClip time_warped(const MotionClip& clip, double speed);

Status validate(const DatasetOptions& o);
// The take group of a clip (take split): "<folder>/<name>" for a file named <name>_<digits>.bvh
// (Bandai Namco's dataset-2_walk_active_001.bvh → "…/dataset-2_walk_active"), else its folder
// ("martial/08.bvh" → "martial").
std::string take_group(const std::string& source);
// "a,b" → {"a", "b"}; "" → {}.
std::vector<std::string> clip_name_list(const std::string& names);
// A clip is named `name` when its path is `name` or ends with "/" + name ("08.bvh", "martial/08.bvh").
bool clip_is_named(const MotionClip& clip, const std::string& name);
// The named clips of `o` exist among `clips`, each exactly once, and differ; errors name the clip.
Status check_named_clips(const std::vector<MotionClip>& clips, const DatasetOptions& o);

// Windows, split and augmentation; clips are resampled first when options.fps > 0.
Dataset make_dataset(std::vector<MotionClip> clips, const DatasetOptions& options);

// Every window of every clip, no split (for --all evaluation and the INTER baseline).
std::vector<Window> all_windows(const std::vector<MotionClip>& clips, int frames, int stride);

// The window's global positions (frames, 3J), rotated (and mirrored) as the window says.
JointPositions window_positions(const Dataset& d, const Window& w);
JointPositions window_positions(const std::vector<MotionClip>& clips, const Window& w, int frames,
                                const std::vector<int>& mirror_map = {});
// Names of the clips holding the windows (file names, sorted, each once).
std::vector<std::string> clip_names(const Dataset& d, const std::vector<Window>& windows);

// Rotation of global positions by quarter_turns × 90° about the Y axis through the origin.
JointPositions rotate_about_vertical(const JointPositions& p, int quarter_turns);

// A stable 64-bit fingerprint of the clips' sources, frame counts and positions (FNV-1a),
// stored in model files to tell which data a model was trained on.
std::uint64_t fingerprint(const std::vector<MotionClip>& clips, const DatasetOptions& options);

}  // namespace inbetween
