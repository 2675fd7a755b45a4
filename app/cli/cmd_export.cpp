// `inbetween export --clip F.bvh --start N [--end E | --frames F] --out out.bvh [--splice]`: a
// transition as BVH motion on the clip's own skeleton (rotations fitted to the generated
// positions, core/retarget.hpp), alone or spliced into the whole clip, with a CSV of positions.
#include <cstdio>
#include <optional>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "app/cli/rig_input.hpp"
#include "core/bvh.hpp"
#include "core/clip_transition.hpp"

namespace inbetween::cli {

namespace {

const char* kHelp =
    "usage: inbetween export --clip FILE.bvh --start N [--end E | --frames F] --out OUT.bvh\n"
    "                        [--method inter|hermite|artn|artnplus] [--model M.safetensors]\n"
    "                        [--splice] [--csv OUT.csv] [--mapping M.json] [--units U] [--up A]\n\n"
    "Writes the transition between clip frames N and E (0-based keys; default E = N + the model's\n"
    "duration in the clip's frames, or --frames F = E − N + 1) as BVH motion on the clip's own\n"
    "skeleton: the same joints, OFFSETs, channel orders and frame time, the keys N and E bit for\n"
    "bit. ARTN and ARTN+ (default artnplus, --model default: the shipped martial-30) are generated\n"
    "on the model's profile and fitted back as rotations; INTER and HERMITE are fitted to their\n"
    "positions on every mapped joint (without a usable mapping: rotations slerped between the keys).\n"
    "Joints outside the profile (fingers, eyes) slerp their rotations between the keys.\n"
    "--splice writes the whole clip with frames N+1 … E−1 replaced (every other frame unchanged);\n"
    "without it the file holds frames N … E only. --csv also writes FK of the transition's frames\n"
    "(every joint, the file's units and axes), numbered as in the written file. Files are written atomically (name.tmp, rename).\n"
    "It prints how far the exported motion's mapped joints are from the generated directions laid\n"
    "out with the clip's bone lengths, and how far the generated positions were from a rigid\n"
    "skeleton (mean bone-length deviation), both in cm.\n";

}  // namespace

int cmd_export(const Argv& argv) {
  std::set<std::string> flags = {"--clip", "--start", "--end", "--frames", "--method", "--model", "--out", "--csv"};
  flags.insert(kRigFlags.begin(), kRigFlags.end());
  auto parsed = Args::parse(argv, flags, {"--help", "--splice"});
  if (!parsed) return fail("export", parsed.message());
  const Args& a = *parsed;
  if (a.has("--help")) {
    std::fputs(kHelp, stdout);
    std::fputs(kRigFlagsHelp, stdout);
    return 0;
  }
  if (!a.positionals().empty()) return fail("export", "unexpected argument '" + a.positionals().front() + "' (see --help)");
  if (!a.get("--clip")) return fail("export", "--clip is required (a .bvh file)");
  if (!a.get("--out")) return fail("export", "--out OUT.bvh is required");
  if (a.has("--end") && a.has("--frames")) return fail("export", "give --end or --frames, not both");
  const std::string method = a.get_or("--method", "artnplus");
  if (method != "inter" && method != "hermite" && method != "artn" && method != "artnplus")
    return fail("export", "flag --method: '" + method + "' is not one of inter, hermite, artn, artnplus");
  auto model = load_model(a.get_or("--model", shipped_model_path("martial", 30).string()));
  if (!model) return fail("export", model.message());
  auto rig = read_rig_input(*a.get("--clip"), model->info.profile, a);
  if (!rig) return fail("export", rig.message());
  const Clip& clip = rig->clip;
  if (clip.frame_count() < 3) return fail("export", clip.source + " has " + std::to_string(clip.frame_count()) + " frames; a transition needs 3");
  auto start = a.get_int("--start", 0, 0, clip.frame_count() - 3);
  if (!start) return fail("export", start.message() + " (the clip has " + std::to_string(clip.frame_count()) + " frames)");
  const int span = model_span_frames(clip.fps(), model->info);
  auto frames = a.get_int("--frames", span + 1, 3, clip.frame_count() - *start);
  if (!frames) return fail("export", frames.message() + " (frames " + std::to_string(*start) + " … " +
                                         std::to_string(clip.frame_count() - 1) + " are left)");
  auto end = a.get_int("--end", *start + *frames - 1, *start + 2, clip.frame_count() - 1);
  if (!end) return fail("export", end.message() + " (the clip has " + std::to_string(clip.frame_count()) + " frames)");
  const bool learned = method == "artn" || method == "artnplus";
  if (learned && !rig->mapping.usable())
    return fail("export", mapping_error(rig->mapping, model->info.profile, clip.source) +
                              " (--method inter or hermite still export on this skeleton; or give --mapping)");
  std::optional<Retarget> retarget;
  if (rig->mapping.usable()) {
    auto r = make_retarget(clip, model->info.profile, rig->mapping, rig->space);
    if (!r) return fail("export", r.message());
    retarget = std::move(*r);
  }
  std::optional<TransitionGenerator> gen;
  if (learned) gen.emplace(*model);
  auto t = clip_transition(clip, rig->positions, retarget ? &*retarget : nullptr, gen ? &*gen : nullptr, &model->info,
                           static_cast<int>(*start), static_cast<int>(*end));
  if (!t) return fail("export", t.message());

  const double cm = rig->space.unit.cm;
  ChannelMatrix channels;
  double fit_cm = 0, rigid_cm = 0;
  if (learned) {
    channels = method == "artn" ? t->artn_channels : t->artn_plus_channels;
    fit_cm = method == "artn" ? t->artn_fit_cm : t->artn_plus_fit_cm;
    rigid_cm = method == "artn" ? t->artn_bone_deviation_cm : t->artn_plus_bone_deviation_cm;
  } else {
    const JointPositions& p = method == "inter" ? t->inter : t->hermite;
    channels = channels_for_positions(clip, retarget ? &*retarget : nullptr, t->start, t->end, p, &fit_cm);
    fit_cm *= cm;
    rigid_cm = rigid_deviation(clip.skeleton, p) * cm;
  }
  Clip out = clip;
  if (a.has("--splice")) {
    out.channels.middleRows(t->start, channels.rows()) = channels;
  } else {
    out.channels = channels;
  }
  if (Status s = write_bvh(out, *a.get("--out")); !s) return fail("export", s.message());
  double at_keys = 0, elsewhere = 0;
  if (a.has("--splice") && t->start >= 1 && t->end + 1 < clip.frame_count()) {
    const JointPositions played = forward_kinematics(out);
    at_keys = std::max(velocity_change(played, t->start), velocity_change(played, t->end));
    elsewhere = max_velocity_change(played, t->start, t->end);
  }
  if (auto csv_path = a.get("--csv")) {
    Clip exported;
    exported.skeleton = clip.skeleton;
    exported.channels = channels;
    const JointPositions p = forward_kinematics(exported);
    if (Status s = write_text_file_atomic(*csv_path, joint_positions_csv(clip.skeleton, p, a.has("--splice") ? t->start : 0)); !s)
      return fail("export", s.message());
  }
  std::printf("wrote %s: %s, frames %d..%d of %s%s (%d frames, %zu joints)\n", a.get("--out")->c_str(), method.c_str(), t->start,
              t->end, clip.source.c_str(), a.has("--splice") ? " spliced into the whole clip" : "",
              static_cast<int>(out.channels.rows()), clip.skeleton.joints.size());
  std::printf("exported motion vs the generated directions on the clip's bone lengths: %.3f cm mean over frames and mapped joints\n",
              fit_cm);
  std::printf("generated positions vs a rigid skeleton: %.3f cm mean bone-length deviation (%s)\n", rigid_cm,
              learned ? "the model's profile bones" : "the clip's bones");
  if (elsewhere > 0)
    std::printf("jump at the keys: largest per-joint velocity change %.3f cm/frame at the keys, %.3f cm/frame elsewhere in the clip "
                "(outside the transition)%s\n",
                at_keys * cm, elsewhere * cm, at_keys <= elsewhere ? "" : "  [larger at the keys]");
  if (learned && std::abs(t->time_stretch - 1) > 0.2)
    std::printf("note: the keys span %.2f× the model's duration; the model's frames were stretched to fit\n", t->time_stretch);
  return 0;
}

}  // namespace inbetween::cli
