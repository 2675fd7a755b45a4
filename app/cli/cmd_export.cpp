// `inbetween export --clip F.bvh --start N [--end E | --frames F] --out out.bvh [--splice]`: a
// transition as BVH motion on the clip's own skeleton (rotations fitted to the generated
// positions, core/motion/retarget.hpp), alone or spliced into the whole clip, with a CSV of positions.
#include <algorithm>
#include <cstdio>
#include <optional>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "app/cli/rig_input.hpp"
#include "core/motion/bvh.hpp"
#include "core/clip_export.hpp"
#include "core/clip_transition.hpp"

namespace inbetween::cli {

namespace {

const char* kHelp =
    "usage: inbetween export --clip FILE.bvh --start N [--end E | --frames F] --out OUT.bvh\n"
    "                        [--method inter|hermite|artn|artnplus] [--model M.safetensors]\n"
    "                        [--splice] [--key-velocity clip|none] [--feet default|none] [--csv OUT.csv] [--mapping M.json] [--units U] [--up A]\n\n"
    "Writes the transition between clip frames N and E (0-based keys; default E = N + the model's\n"
    "duration in the clip's frames, or --frames F = E − N + 1) as BVH motion on the clip's own\n"
    "skeleton: the same joints, OFFSETs, channel orders and frame time, the keys N and E bit for\n"
    "bit. ARTN and ARTN+ (default artnplus, --model default: the shipped general model, every length\n"
    "0.13–1.97 s at any clip rate, default span 1 s; CC BY-NC, README \"The general model\") are generated\n"
    "on the model's profile and fitted back as rotations; INTER and HERMITE are fitted to their\n"
    "positions on every mapped joint (without a usable mapping: rotations slerped between the keys).\n"
    "Joints outside the profile (fingers, eyes) slerp their rotations between the keys.\n"
    "--splice writes the whole clip with frames N+1 … E−1 replaced (every other frame unchanged);\n"
    "without it the file holds frames N … E only. Every method leaves N and arrives at E with the clip's\n"
    "velocity there (its frames N−1 and E+1; --key-velocity none: the paper's keys only), so the spliced\n"
    "clip plays without a jump; the keys stay bit for bit. Planted feet are held by the foot clean-up\n"
    "where it helps the method (--feet none: as generated). --csv also writes FK of the transition's frames\n"
    "(every joint, the file's units and axes), numbered as in the written file. Files are written atomically (name.tmp, rename).\n"
    "It prints how far the exported motion's mapped joints are from the generated directions laid\n"
    "out with the clip's bone lengths, and how far the generated positions were from a rigid\n"
    "skeleton (mean bone-length deviation), both in cm.";

}  // namespace

int cmd_export(const Argv& argv) {
  FlagSet set("inbetween export", kHelp);
  std::string clip_path, out, csv, model_path = shipped_general_model_path().string(), method_text = "artnplus";
  int start = 0, end = 0, frames = 0;
  bool splice = false, match_velocity = false;
  set.text("--clip", clip_path, "FILE.bvh", "the clip whose frames are the keys (required)");
  set.whole("--start", start, 0, 1 << 30, "clip frame of the start key x_1 (0-based)");
  set.whole("--end", end, 0, 1 << 30, "clip frame of the end key x_f")->default_str("start + the model's duration");
  set.whole("--frames", frames, 3, 1 << 30, "or the transition's length in clip frames, E − N + 1");
  set.text("--out", out, "OUT.bvh", "the BVH file to write (required)");
  method_flag(set, "--method", method_text, "the method whose frames are exported");
  set.text("--model", model_path, "M.safetensors", "the model of ARTN and ARTN+")->default_str("the shipped general model");
  set.toggle("--splice", splice, "write the whole clip with the transition in place");
  set.toggle("--match-velocity", match_velocity, "the clip's velocity at the keys (the default; kept for older scripts)");
  const KeyVelocityFlag key_velocity(set);
  const FeetFlag feet(set);
  set.text("--csv", csv, "OUT.csv", "also write FK of the transition's frames");
  const RigFlags rig_flags(set);
  const HandoverFlag handover(set);
  if (auto exit = parse_flags(set, argv, "export")) return *exit;
  if (clip_path.empty()) return usage_error("export", "--clip is required (a .bvh file)");
  if (out.empty()) return usage_error("export", "--out OUT.bvh is required");
  if (set.given("--end") && set.given("--frames")) return usage_error("export", "give --end or --frames, not both");
  if (match_velocity && !key_velocity.clip())
    return usage_error("export", "--match-velocity and --key-velocity none contradict each other: give one");
  // INTER, HERMITE and SLERP need the model's profile (the mapping) and default span, not its
  // network: their export does not read the weights (a model whose weights are damaged still serves).
  const Method m = method_named(method_text);
  const bool learned = m == Method::kArtn || m == Method::kArtnPlus;
  auto model = load_model(model_path, learned ? ModelPart::kAll : ModelPart::kInfoOnly);
  if (!model) return fail("export", model.message());
  handover.apply(*model);
  auto rig = read_rig_input(clip_path, model->info.profile, rig_flags);
  if (!rig) return fail("export", rig.message());
  const Clip& clip = rig->clip;
  const int n = clip.frame_count();
  if (n < 3) return fail("export", clip.source + " has " + std::to_string(n) + " frames; a transition needs 3");
  if (Status s = check_range("--start", start, 0, n - 3); !s)
    return usage_error("export", s.message() + " (the clip has " + std::to_string(n) + " frames)");
  if (!set.given("--end")) {
    // The span: --frames, else the model's default (default_span_frames), kept inside the clip
    // when --frames is not given.
    if (!set.given("--frames")) frames = std::min(default_span_frames(model->info, clip.fps()), n - start);
    if (Status s = check_range("--frames", frames, 3, n - start); !s) {
      const std::string why = set.given("--frames") ? "" : " (the model's default span at the clip's " + fps_text(clip.fps()) + " fps)";
      return usage_error("export", s.message() + why + ": frames " + std::to_string(start) + " … " + std::to_string(n - 1) +
                                       " are left; choose the span with --end E (the end key's frame) or --frames F = E − N + 1, F ≥ 3");
    }
    end = start + frames - 1;
  }
  if (Status s = check_range("--end", end, start + 2, n - 1); !s)
    return usage_error("export", s.message() + " (the clip has " + std::to_string(n) + " frames)");
  if (learned && !rig->retarget)
    return fail("export", mapping_error(rig->mapping, model->info.profile, clip.source) +
                              " (--method inter or hermite still export on this skeleton; or give --mapping)");
  std::optional<TransitionGenerator> gen;
  if (learned) gen.emplace(*model);
  ClipTransitionOptions made;
  made.key_velocity = key_velocity.clip();
  made.clean_feet = feet.clean();
  auto t = clip_transition(clip, rig->positions, rig->retarget ? &*rig->retarget : nullptr, gen ? &*gen : nullptr,
                           &model->info, start, end, made);
  if (!t) return fail("export", t.message());
  ExportOptions options;
  options.splice = splice;
  auto e = export_clip(*rig, *t, m, options);
  if (!e) return fail("export", e.message());
  if (Status s = write_clip_export(*e, out, csv); !s) return fail("export", s.message());
  std::fputs(export_summary(*e, out).c_str(), stdout);
  return 0;
}

}  // namespace inbetween::cli
