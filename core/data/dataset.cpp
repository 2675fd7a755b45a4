// Windows, splits, augmentation and clip loading (see dataset.hpp).
#include "core/data/dataset.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numeric>

#include "core/motion/body_frame.hpp"
#include "core/motion/bvh.hpp"
#include "core/motion/rig_clip.hpp"
#include "core/data/recipe.hpp"
#include "core/random.hpp"

namespace inbetween {

namespace fs = std::filesystem;

Result<std::vector<fs::path>> list_bvh_files(const std::vector<fs::path>& paths) {
  std::vector<fs::path> files;
  for (const auto& p : paths) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<fs::path> found;
      for (const auto& e : fs::directory_iterator(p, ec)) {
        auto ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
        if (e.is_regular_file() && ext == ".bvh") found.push_back(e.path());
      }
      if (ec) return Error{p.string() + ": cannot list folder: " + ec.message()};
      if (found.empty()) return Error{p.string() + ": no .bvh files in this folder"};
      std::sort(found.begin(), found.end());
      files.insert(files.end(), found.begin(), found.end());
    } else if (fs::exists(p, ec)) {
      files.push_back(p);
    } else {
      return Error{p.string() + ": no such file or folder"};
    }
  }
  if (files.empty()) return Error{"no input files"};
  return files;
}

Result<JointProfile> profile_for_clips(const std::vector<fs::path>& paths, const JointProfile& names) {
  auto files = list_bvh_files(paths);
  if (!files) return files.error();
  auto clip = read_bvh(files->front());
  if (!clip) return clip.error();
  auto p = profile_from_skeleton(clip->skeleton, names.joint_names, names.name);
  if (!p) return Error{files->front().string() + ": " + p.message()};
  if (p->parents != names.parents)
    return Error{files->front().string() + ": skeleton does not fit profile " + names.name + " (parents differ)"};
  return p;
}

Result<std::vector<MotionClip>> load_clips(const std::vector<fs::path>& paths, const JointProfile& profile) {
  auto listed = list_bvh_files(paths);
  if (!listed) return listed.error();
  const std::vector<fs::path>& files = *listed;
  std::vector<MotionClip> clips;
  for (const auto& f : files) {
    auto rig = read_rig_clip(f, profile);
    if (!rig) return rig.error();
    MotionClip m;
    if (rig->mapping.by_name() && rig->mapping.usable()) {
      // The model's own rig: its joints of FK as read, as generate reads it (bit for bit what the
      // shipped models were trained on, whatever rest offsets `profile` has).
      m.positions = select_joints(rig->positions, ProfileMapping{rig->mapping.skeleton_joint});
    } else if (rig->retarget) {
      m = model_view(*rig, 0);
    } else {
      return Error{mapping_error(rig->mapping, profile, f.string()) +
                   " (inspect it with `inbetween info`, fix it with --mapping)"};
    }
    m.source = f.string();
    m.fps = rig->clip.fps();
    clips.push_back(std::move(m));
  }
  return clips;
}

MotionClip time_warped(const MotionClip& clip, double speed) {
  MotionClip out = resample(clip, clip.fps / speed);
  out.fps = clip.fps;
  char tag[32];
  std::snprintf(tag, sizeof tag, "@%gx", speed);
  out.source = clip.source + tag;
  return out;
}

std::string take_group(const std::string& source) {
  const fs::path p(source);
  const std::string stem = p.stem().string(), folder = p.parent_path().filename().string();
  const size_t underscore = stem.find_last_of('_');
  const bool numbered = underscore != std::string::npos && underscore > 0 && underscore + 1 < stem.size() &&
                        std::all_of(stem.begin() + static_cast<long>(underscore) + 1, stem.end(),
                                    [](char c) { return c >= '0' && c <= '9'; });
  return numbered ? folder + "/" + stem.substr(0, underscore) : folder;
}

std::vector<std::string> clip_name_list(const std::string& names) {
  std::vector<std::string> out;
  size_t from = 0;
  while (from < names.size()) {
    const size_t comma = std::min(names.find(',', from), names.size());
    if (comma > from) out.push_back(names.substr(from, comma - from));
    from = comma + 1;
  }
  return out;
}

Status validate(const DatasetOptions& o) {
  if (o.frames < 3) return Error{"--frames: " + std::to_string(o.frames) + " is below 3"};
  if (o.min_frames != 0 && (o.min_frames < 3 || o.min_frames > o.frames))
    return Error{"--min-frames: " + std::to_string(o.min_frames) + " is outside [3, --frames = " +
                 std::to_string(o.frames) + "]"};
  if (o.split != SplitMode::kTake &&
      (o.test_clip.find(',') != std::string::npos || o.validation_clip.find(',') != std::string::npos))
    return Error{"--test-clip/--validation-clip: a list of clips needs --split take"};
  if (o.stride < 1) return Error{"--stride: " + std::to_string(o.stride) + " is below 1"};
  if (o.fps < 0 || !std::isfinite(o.fps)) return Error{"--fps: must be positive (0 = native)"};
  if (!(o.test_fraction >= 0 && o.test_fraction < 1)) return Error{"test fraction must be in [0, 1)"};
  if (o.validation_clips < 0 || o.validation_clips > 1000) return Error{"--validation-clips must be in [0, 1000]"};
  if (o.validation_clips > 0 && o.split == SplitMode::kWindow)
    return Error{"--validation-clips needs --split file (whole clips are held out)"};
  for (double s : o.time_warps)
    if (!valid_time_warp(s)) return Error{"--time-warp: speed " + std::to_string(s) + " is not in [0.25, 4] or is 1"};
  return Status::ok();
}

bool clip_is_named(const MotionClip& clip, const std::string& name) {
  const std::string& s = clip.source;
  return s == name || (s.size() > name.size() && s.compare(s.size() - name.size(), name.size(), name) == 0 &&
                       s[s.size() - name.size() - 1] == '/');
}

Status check_named_clips(const std::vector<MotionClip>& clips, const DatasetOptions& o) {
  std::vector<std::string> wanted = clip_name_list(o.test_clip);
  const size_t n_test = wanted.size();
  for (const auto& n : clip_name_list(o.validation_clip)) wanted.push_back(n);
  std::vector<std::string> groups;
  for (size_t k = 0; k < wanted.size(); ++k) {
    const std::string* name = &wanted[k];
    if (o.split == SplitMode::kWindow) return Error{"--test-clip/--validation-clip need --split file or take"};
    int found = 0;
    std::string names;
    int listed = 0;
    for (const auto& c : clips) {
      found += clip_is_named(c, *name);
      if (++listed <= 10) names += (names.empty() ? "" : ", ") + fs::path(c.source).filename().string();
    }
    if (listed > 10) names += ", … " + std::to_string(listed - 10) + " more";
    if (found == 0) return Error{"clip " + *name + " is not among the inputs (" + names + ")"};
    if (found > 1) return Error{"clip name " + *name + " matches " + std::to_string(found) + " inputs; add its folder (e.g. indian/" + *name + ")"};
    for (size_t other = 0; other < k; ++other)
      if (wanted[other] == *name) return Error{"clip " + *name + " is named twice in --test-clip/--validation-clip"};
    if (o.split == SplitMode::kTake) {
      for (const auto& c : clips)
        if (clip_is_named(c, *name)) {
          const std::string g = take_group(c.source) + (k < n_test ? " (test)" : " (validation)");
          if (std::find(groups.begin(), groups.end(), g) != groups.end())
            return Error{"--" + std::string(k < n_test ? "test" : "validation") + "-clip: two clips of take group " +
                         take_group(c.source) + " are named; name at most one per group"};
          groups.push_back(g);
        }
    }
  }
  if (!o.test_clip.empty() && o.test_clip == o.validation_clip)
    return Error{"--test-clip and --validation-clip name the same clip " + o.test_clip};
  return Status::ok();
}

std::vector<Window> all_windows(const std::vector<MotionClip>& clips, int frames, int stride) {
  std::vector<Window> w;
  for (int c = 0; c < static_cast<int>(clips.size()); ++c)
    for (int s = 0; s + frames <= clips[c].frame_count(); s += stride) w.push_back({c, s, 0});
  return w;
}

namespace {

// Fisher–Yates with our own generator, so a seed gives the same split on every platform.
template <class T>
void seeded_shuffle(std::vector<T>& v, std::uint64_t seed) {
  SplitMix64 rng(seed);
  for (size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[rng.below(i)]);
}

}  // namespace

Dataset make_dataset(std::vector<MotionClip> clips, const DatasetOptions& o) {
  Dataset d;
  d.options = o;
  if (o.fps > 0)
    for (auto& c : clips) c = resample(c, o.fps);
  d.clips = std::move(clips);
  std::vector<Window> windows = all_windows(d.clips, o.frames, o.stride);
  if (o.split == SplitMode::kTake) {
    // Per take group: a seeded draw of one test and one validation take (a named clip of the
    // group replaces its draw); groups of fewer than three takes train only.
    enum Part { kTrain, kTest, kValidation };
    std::vector<Part> part(d.clips.size(), kTrain);
    std::vector<std::string> group_names;
    std::vector<std::vector<int>> groups;
    for (int c = 0; c < static_cast<int>(d.clips.size()); ++c) {
      const std::string g = take_group(d.clips[c].source);
      auto it = std::find(group_names.begin(), group_names.end(), g);
      if (it == group_names.end()) {
        group_names.push_back(g);
        groups.emplace_back();
        it = group_names.end() - 1;
      }
      groups[static_cast<size_t>(it - group_names.begin())].push_back(c);
    }
    const std::vector<std::string> test_names = clip_name_list(o.test_clip), val_names = clip_name_list(o.validation_clip);
    auto named_in = [&](const std::vector<int>& members, const std::vector<std::string>& names) {
      for (int c : members)
        for (const auto& n : names)
          if (clip_is_named(d.clips[c], n)) return c;
      return -1;
    };
    for (size_t g = 0; g < groups.size(); ++g) {
      std::vector<int> order = groups[g];
      std::uint64_t h = o.seed;
      for (char ch : group_names[g]) h = (h ^ static_cast<unsigned char>(ch)) * 1099511628211ull;
      seeded_shuffle(order, h);
      const int named_test = named_in(groups[g], test_names), named_val = named_in(groups[g], val_names);
      if (named_test >= 0) part[named_test] = kTest;
      if (named_val >= 0) part[named_val] = kValidation;
      if (groups[g].size() < 3) continue;
      bool has_test = named_test >= 0, has_val = named_val >= 0;
      for (int c : order) {
        if (part[c] != kTrain) continue;
        if (!has_test) {
          part[c] = kTest;
          has_test = true;
        } else if (!has_val) {
          part[c] = kValidation;
          has_val = true;
        }
      }
    }
    for (const auto& w : windows)
      (part[w.clip] == kTest ? d.test : part[w.clip] == kValidation ? d.validation : d.train).push_back(w);
  } else if (o.split == SplitMode::kWindow) {
    // Paper §6: the windows themselves are split 90/10 (overlapping windows may straddle).
    seeded_shuffle(windows, o.seed);
    const size_t n_test = static_cast<size_t>(std::floor(o.test_fraction * windows.size()));
    d.test.assign(windows.begin(), windows.begin() + n_test);
    d.train.assign(windows.begin() + n_test, windows.end());
  } else {
    // File level: whole clips go to the test set until it holds test_fraction of the windows,
    // so no frame is shared between training and test.
    std::vector<int> order(d.clips.size());
    std::iota(order.begin(), order.end(), 0);
    seeded_shuffle(order, o.seed);
    enum Part { kTrain, kTest, kValidation };
    std::vector<Part> part(d.clips.size(), kTrain);
    auto named = [&](const std::string& name) {
      for (size_t c = 0; c < d.clips.size(); ++c)
        if (clip_is_named(d.clips[c], name)) return static_cast<int>(c);
      return -1;
    };
    // Named clips (check_named_clips has checked they exist) leave the seeded order; the parts
    // that are not named are drawn from what is left, test first, then validation.
    const int named_test = o.test_clip.empty() ? -1 : named(o.test_clip);
    const int named_validation = o.validation_clip.empty() ? -1 : named(o.validation_clip);
    for (auto [c, p] : {std::pair{named_test, kTest}, {named_validation, kValidation}}) {
      if (c < 0 || part[c] != kTrain) continue;
      part[c] = p;
      order.erase(std::find(order.begin(), order.end(), c));
    }
    const int drawn_validation = o.validation_clip.empty() ? o.validation_clips : 0;
    size_t n_test = 0, next = 0;
    const double want = o.test_fraction * windows.size();
    for (; named_test < 0 && next < order.size(); ++next) {
      if (n_test >= want || order.size() < 2) break;
      part[order[next]] = kTest;
      n_test += std::count_if(windows.begin(), windows.end(), [&](const Window& w) { return w.clip == order[next]; });
    }
    // Validation clips follow the test clips in the same order; at least one clip stays for training.
    for (int k = 0; k < drawn_validation && next + 1 < order.size(); ++k, ++next) part[order[next]] = kValidation;
    for (const auto& w : windows)
      (part[w.clip] == kTest ? d.test : part[w.clip] == kValidation ? d.validation : d.train).push_back(w);
  }
  auto by_position = [](const Window& a, const Window& b) {
    return a.clip != b.clip ? a.clip < b.clip : a.start < b.start;
  };
  std::sort(d.train.begin(), d.train.end(), by_position);
  std::sort(d.test.begin(), d.test.end(), by_position);
  std::sort(d.validation.begin(), d.validation.end(), by_position);
  if (!o.time_warps.empty()) {
    // Warped copies of the clips that hold training windows; their windows are training only.
    std::vector<int> train_clips;
    for (const Window& w : d.train)
      if (train_clips.empty() || train_clips.back() != w.clip) train_clips.push_back(w.clip);
    for (double speed : o.time_warps)
      for (int c : train_clips) {
        d.clips.push_back(time_warped(d.clips[c], speed));
        const int warped = static_cast<int>(d.clips.size()) - 1;
        for (int s = 0; s + o.frames <= d.clips[warped].frame_count(); s += o.stride) d.train.push_back({warped, s});
      }
  }
  for (int m = 0; m < (o.mirror_map.empty() ? 1 : 2); ++m)
    for (int q = 0; q < (o.augment ? 4 : 1); ++q)
      for (Window w : d.train) {
        w.quarter_turns = q;
        w.mirrored = m == 1;
        d.augmented.push_back(w);
      }
  return d;
}

JointPositions rotate_about_vertical(const JointPositions& p, int quarter_turns) {
  const int q = ((quarter_turns % 4) + 4) % 4;
  if (q == 0) return p;
  JointPositions r(p.rows(), p.cols());
  for (Eigen::Index j = 0; j < p.cols(); j += 3) {
    auto x = p.col(j), z = p.col(j + 2);
    r.col(j + 1) = p.col(j + 1);
    // Exact quarter turns about +Y (right-handed): (x, z) -> (z, −x) per turn.
    switch (q) {
      case 1: r.col(j) = z; r.col(j + 2) = -x; break;
      case 2: r.col(j) = -x; r.col(j + 2) = -z; break;
      case 3: r.col(j) = -z; r.col(j + 2) = x; break;
    }
  }
  return r;
}

JointPositions window_positions(const std::vector<MotionClip>& clips, const Window& w, int frames,
                                const std::vector<int>& mirror_map) {
  JointPositions p = rotate_about_vertical(clips[w.clip].positions.middleRows(w.start, frames), w.quarter_turns);
  assert(!w.mirrored || !mirror_map.empty());
  return w.mirrored ? mirror_positions(p, mirror_map) : p;
}

JointPositions window_positions(const Dataset& d, const Window& w) {
  return window_positions(d.clips, w, d.options.frames, d.options.mirror_map);
}

std::vector<std::string> clip_names(const Dataset& d, const std::vector<Window>& windows) {
  std::vector<std::string> names;
  for (const Window& w : windows) names.push_back(fs::path(d.clips[w.clip].source).filename().string());
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

std::uint64_t fingerprint(const std::vector<MotionClip>& clips, const DatasetOptions& o) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* data, size_t n) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  };
  for (const auto& c : clips) {
    const std::string name = fs::path(c.source).filename().string();
    mix(name.data(), name.size());
    mix(c.positions.data(), sizeof(float) * c.positions.size());
  }
  const int fields[] = {o.frames, o.stride, static_cast<int>(o.split), o.augment ? 1 : 0};
  mix(fields, sizeof fields);
  // Added fields mix in only when set, so the paper protocol's fingerprints stay as they were.
  if (!o.mirror_map.empty()) mix(o.mirror_map.data(), sizeof(int) * o.mirror_map.size());
  if (o.validation_clips != 0) mix(&o.validation_clips, sizeof o.validation_clips);
  if (!o.time_warps.empty()) mix(o.time_warps.data(), sizeof(double) * o.time_warps.size());
  if (o.min_frames != 0) mix(&o.min_frames, sizeof o.min_frames);
  for (const std::string* n : {&o.test_clip, &o.validation_clip}) mix(n->data(), n->size());
  mix(&o.seed, sizeof o.seed);
  mix(&o.fps, sizeof o.fps);
  return h;
}

}  // namespace inbetween
