// `inbetween demo`: the quick-start demo. On the real data (../shared/data/cmu-aclstm, or
// $INBETWEEN_DATA) it prints Table-1 counts and INTER's error per style for f = 30 and 60;
// without it, the same on a built-in synthetic clip.
#include <cstdio>
#include <filesystem>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "core/inter.hpp"
#include "core/data/metrics.hpp"
#include "core/motion/synthetic.hpp"

namespace inbetween::cli {

namespace {

// Counts and INTER error (unnormalized features, cm) of one set of clips at one f.
void report(const std::string& label, const std::vector<MotionClip>& clips, int f) {
  DatasetOptions o;
  o.frames = f;
  const Dataset d = make_dataset(clips, o);
  double err = 0, mpjpe = 0;
  for (const auto& w : d.test) {
    const JointPositions truth = window_positions(d, w);
    const JointPositions inter = interpolate_linear(truth.row(0), truth.row(f - 1), f);
    err += eq1_error(to_features(inter), to_features(truth));
    mpjpe += mpjpe_cm(inter, truth);
  }
  const double n = d.test.empty() ? 1.0 : static_cast<double>(d.test.size());
  std::printf("| %-22s | %3d | %6zu | %6zu | %5zu | %9.2f | %9.2f |\n", label.c_str(), f, d.train.size(),
              d.augmented.size(), d.test.size(), err / n, mpjpe / n);
}

}  // namespace

int cmd_demo(const Argv& argv) {
  FlagSet set("inbetween demo",
              "usage: inbetween demo [--data DIR] [--synthetic]\n\n"
              "Table-1 counts and INTER's Eq. 1 error on the test split (unnormalized features, cm)\n"
              "for martial arts and Indian dance at f = 30 and 60, read from DIR. Falls back to a\n"
              "built-in synthetic clip when the data is absent, or always with --synthetic.");
  std::string data = default_data_dir().string();
  bool synthetic = false;
  set.text("--data", data, "DIR", "the folder holding martial/ and indian/");
  set.toggle("--synthetic", synthetic, "use the built-in synthetic clip even when the data is there");
  if (auto exit = parse_flags(set, argv, "demo")) return *exit;
  const std::filesystem::path dir = data;
  const JointProfile profile = cmu_aclstm_22_names();
  std::printf("Inbetween demo: paper Table 1 counts and INTER error (Eq. 1, unnormalized features, cm)\n\n");
  std::printf("| %-22s | f   | train  | augm.  | test  | INTER Eq1 | MPJPE cm  |\n", "clips");
  std::printf("|------------------------|-----|--------|--------|-------|-----------|-----------|\n");
  const bool real = !synthetic && std::filesystem::is_directory(dir / "martial");
  if (real) {
    for (const char* style : {"martial", "indian"}) {
      auto clips = load_clips({dir / style}, profile);
      if (!clips) return fail("demo", clips.message());
      for (int f : {30, 60}) report(style, *clips, f);
    }
    std::printf("\nData: %s\n", dir.string().c_str());
  } else {
    const Clip clip = synthetic_clip(2400);
    auto mapping = map_profile(clip.skeleton, profile, clip.source);
    if (!mapping) return fail("demo", mapping.message());
    std::vector<MotionClip> clips(1);
    clips[0].source = "synthetic";
    clips[0].fps = clip.fps();
    clips[0].positions = select_joints(forward_kinematics(clip), *mapping);
    for (int f : {30, 60}) report("synthetic (built-in)", clips, f);
    std::printf("\nNo data at %s: used the built-in synthetic clip.\n", dir.string().c_str());
  }
  return 0;
}

}  // namespace inbetween::cli
