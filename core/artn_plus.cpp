// Algorithm 1 (see artn_plus.hpp).
#include "core/artn_plus.hpp"

#include <chrono>
#include <cstdio>

#include "core/inter.hpp"
#include "core/nn/threads.hpp"
#include "core/transition.hpp"

namespace inbetween {
namespace {

int best_blend(const std::array<double, kBlendCount>& error) {
  int best = 0;
  for (int b = 1; b < kBlendCount; ++b)
    if (error[b] < error[best]) best = b;
  return best;
}

std::string handover_text(double blend) {
  if (blend <= 0) return "hard (the paper's switch)";
  char buf[96];
  std::snprintf(buf, sizeof buf, "blended over %.0f %% of the frames after the index", 100 * blend);
  return buf;
}

}  // namespace

FrameSelection select_frame_index(const Model& m, const Dataset& d, const std::vector<Window>& windows,
                                  ErrorSpace space) {
  const auto t0 = std::chrono::steady_clock::now();
  const int f = d.options.frames, lo = f / 2;
  FrameSelection sel;
  sel.space = space;
  sel.average_error.assign(f - lo + 1, 0.0);
  sel.blend_error.assign(f - lo + 1, std::array<double, kBlendCount>{});
  // One ARTN pass per animation (line 3 for every trans at once); the tails are cheap.
  for_each_artn_window(m, d, windows, [&](size_t, const JointPositions& truth_pos, const TransitionKeys& keys,
                                          const JointPositions& artn) {
    const FeatureMatrix truth = in_space(truth_pos, space, &m.info.normalizer);
    for (int trans = lo; trans <= f; ++trans) {  // lines 1, 4, 5
      const JointPositions plus = artn_plus_from_artn(artn, keys.last, trans);
      sel.average_error[trans - lo] += eq1_error(in_space(plus, space, &m.info.normalizer), truth);
      for (int b = 0; b < kBlendCount; ++b) {
        const JointPositions blended = artn_plus_from_artn(artn, keys.last, trans, kBlendCandidates[b]);
        sel.blend_error[trans - lo][b] += eq1_error(in_space(blended, space, &m.info.normalizer), truth);
      }
    }
  });
  sel.animations = static_cast<int>(windows.size());
  for (double& e : sel.average_error) e /= std::max<size_t>(1, windows.size());  // line 8
  for (auto& row : sel.blend_error)
    for (double& e : row) e /= std::max<size_t>(1, windows.size());
  int best = 0;
  for (int k = 1; k < static_cast<int>(sel.average_error.size()); ++k)
    if (sel.average_error[k] < sel.average_error[best]) best = k;  // line 12
  sel.index = lo + best;
  sel.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sel;
}

std::vector<int> selection_lengths(int shortest, int longest) {
  std::vector<int> lengths = {shortest};
  for (int f : {10, 15, 20, 25, 30, 40, 45, 50, 60, 75, 90, 120})
    if (f > shortest && f < longest) lengths.push_back(f);
  if (longest > shortest) lengths.push_back(longest);
  return lengths;
}

Result<FrameSelection> select_and_store_index(const std::filesystem::path& model_path, const Dataset& d, int threads,
                                              const std::function<void(const std::string&)>& say,
                                              std::optional<bool> pin_root) {
  auto m = load_model(model_path);
  if (!m) return m.error();
  if (pin_root) m->info.recipe.pin_root = *pin_root;
  if (m->info.frames != d.options.frames)
    return Error{model_path.string() + ": model is for f = " + std::to_string(m->info.frames) + ", data windows have " +
                 std::to_string(d.options.frames)};
  // The paper runs Algorithm 1 on the training windows in normalized features. The generalizing
  // recipe chooses the index like every other setting, on the validation clip, in the space of
  // the reported metric (unnormalized features, cm).
  // A paper model with root pinning (or time warps) still selects as the paper.
  const bool paper = weights_meaning(m->info.recipe) == Recipe::paper();
  const std::vector<Window>& windows = paper || d.validation.empty() ? d.train : d.validation;
  const char* on = paper || d.validation.empty() ? "training" : "validation";
  if (windows.empty()) return Error{"Algorithm 1 needs training windows; none were given"};
  nn::set_threads(threads);
  const ErrorSpace space = paper ? ErrorSpace::kNormalized : ErrorSpace::kFeatures;
  if (m->info.min_frames > 0) {
    // A variable-length model: Algorithm 1 at each length of selection_lengths (the first L
    // frames of every window), stored per length; the model's own index is that of its longest.
    m->info.artn_plus_indices.clear();
    FrameSelection last;
    double seconds = 0;
    std::string table;
    Dataset dl = d;
    std::array<double, kBlendCount> blend_sum{};
    for (int f : selection_lengths(m->info.min_frames, m->info.frames)) {
      dl.options.frames = f;
      last = select_frame_index(*m, dl, windows, space);
      seconds += last.seconds;
      m->info.artn_plus_indices.emplace_back(f, last.index);
      for (int b = 0; b < kBlendCount; ++b) blend_sum[b] += last.blend_error[last.index - f / 2][b];
      table += (table.empty() ? "" : ", ") + std::to_string(f) + ": " + std::to_string(last.index);
    }
    m->info.artn_plus_index = last.index;
    m->info.artn_plus_blend = paper ? 0.0 : kBlendCandidates[best_blend(blend_sum)];
    last.seconds = seconds;
    if (auto s = save_model(model_path, *m); !s) return Error{s.message()};
    if (say)
      say("ARTN+ index per length (f: index) " + table + " (Algorithm 1 over " + std::to_string(last.animations) + " " + on +
          " animations each, " + space_name(space) + ", " + std::to_string(seconds).substr(0, 5) + " s); hand-over " +
          handover_text(m->info.artn_plus_blend));
    return last;
  }
  const FrameSelection sel = select_frame_index(*m, d, windows, space);
  m->info.artn_plus_index = sel.index;
  m->info.artn_plus_blend = paper ? 0.0 : kBlendCandidates[best_blend(sel.blend_error[sel.index - d.options.frames / 2])];
  if (auto s = save_model(model_path, *m); !s) return Error{s.message()};
  char buf[256];
  std::snprintf(buf, sizeof buf, "ARTN+ index %d of f = %d (Algorithm 1 over %d %s animations, %s, %.2f s)",
                sel.index, d.options.frames, sel.animations, on, space_name(sel.space), sel.seconds);
  if (say) say(buf + std::string("; hand-over ") + handover_text(m->info.artn_plus_blend));
  return sel;
}

}  // namespace inbetween
