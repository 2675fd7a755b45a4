// The one route from a clip's key frames to the network's keys (see clip_keys.hpp).
#include "core/clip_keys.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace inbetween {

int model_span_frames(double clip_fps, const ModelInfo& model) {
  return std::max(1, static_cast<int>(std::lround((model.frames - 1) * clip_fps / model.fps)));
}

ModelLength model_length_for_span(const ModelInfo& model, double clip_fps, int n) {
  ModelLength l;
  const double seconds = (n - 1) / clip_fps;
  const int wanted = static_cast<int>(std::lround(seconds * model.fps)) + 1;
  l.frames = std::clamp(wanted, shortest_frames(model), model.frames);
  // Key span over the clip frames the model's f frames span (rounded, so a model of 120.00004 fps
  // on a 120 fps clip plays at 1×).
  l.time_stretch = (n - 1) / std::max(1.0, std::round((l.frames - 1) * clip_fps / model.fps));
  return l;
}

int default_span_frames(const ModelInfo& model, double clip_fps) {
  if (model.min_frames == 0) return model_span_frames(clip_fps, model) + 1;
  const double lo = (shortest_frames(model) - 1) / model.fps, hi = (model.frames - 1) / model.fps;
  return static_cast<int>(std::lround(std::clamp(1.0, lo, hi) * clip_fps)) + 1;
}

Result<ClipKeys> clip_keys(const Clip& clip, const JointPositions& positions, const Retarget& retarget,
                           const ModelInfo& model, int start, int end) {
  const int frames = static_cast<int>(positions.rows());
  if (start < 0 || end >= frames || end < start + 2)
    return Error{clip.source + ": keys at frames " + std::to_string(start) + " and " + std::to_string(end) +
                 " do not fit: the clip has frames 0 … " + std::to_string(frames - 1) +
                 " and a transition needs end ≥ start + 2"};
  ClipKeys out;
  const int n = end - start + 1;
  out.length = model_length_for_span(model, clip.fps(), n);
  const int f = out.length.frames;
  // Row k at clip row start + k · step (step: clip frames per model frame), linear between the
  // two clip frames around it; on a clip frame (a model at the clip's rate) the clip's row itself.
  const double step = static_cast<double>(n - 1) / (f - 1);
  JointPositions sampled(f, positions.cols());
  for (int k = 0; k < f; ++k) {
    const double row = start + k * step;
    const int lo = std::clamp(static_cast<int>(std::floor(row)), start, end);
    const int hi = std::min(lo + 1, end);
    const float w = static_cast<float>(row - lo);
    if (w == 0)
      sampled.row(k) = positions.row(lo);
    else
      sampled.row(k) = (1 - w) * positions.row(lo) + w * positions.row(hi);
  }
  sampled.row(0) = positions.row(start);
  sampled.row(f - 1) = positions.row(end);
  out.window = to_model(retarget, sampled);
  out.keys = keys_of(out.window);
  // The key velocities (key_velocity.hpp) per model frame: the clip's one-frame steps into x_1 and
  // out of x_f on the profile, times the clip frames one model frame spans.
  auto model_step = [&](int from, int to) {
    JointPositions two(2, positions.cols());
    two << positions.row(from), positions.row(to);
    const JointPositions m = to_model(retarget, two);
    return Eigen::RowVectorXf((m.row(1) - m.row(0)) * static_cast<float>(step));
  };
  if (start >= 1) out.keys.velocities.start = model_step(start - 1, start);
  if (end + 1 < frames) out.keys.velocities.end = model_step(end, end + 1);
  return out;
}

Result<ClipKeys> clip_keys(const RigClip& rig, const ModelInfo& model, int start, int end) {
  if (!rig.retarget)
    return Error{rig.clip.source + ": the model cannot use this rig, so it has no keys for the network" +
                 (rig.mapping.problems.empty() ? std::string() : " (" + rig.mapping.problems.front() + ")")};
  return clip_keys(rig.clip, rig.positions, *rig.retarget, model, start, end);
}

}  // namespace inbetween
