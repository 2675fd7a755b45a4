// `inbetween export --clip F.bvh --start N [--end E | --frames F] --out out.bvh [--splice]`: a
// transition as BVH motion on the clip's own skeleton (rotations fitted to the generated
// positions, core/motion/retarget.hpp), alone or spliced into the whole clip, with a CSV of positions.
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
    "                        [--splice [--match-velocity]] [--csv OUT.csv] [--mapping M.json] [--units U] [--up A]\n\n"
    "Writes the transition between clip frames N and E (0-based keys; default E = N + the model's\n"
    "duration in the clip's frames, or --frames F = E − N + 1) as BVH motion on the clip's own\n"
    "skeleton: the same joints, OFFSETs, channel orders and frame time, the keys N and E bit for\n"
    "bit. ARTN and ARTN+ (default artnplus, --model default: the shipped martial-30) are generated\n"
    "on the model's profile and fitted back as rotations; INTER and HERMITE are fitted to their\n"
    "positions on every mapped joint (without a usable mapping: rotations slerped between the keys).\n"
    "Joints outside the profile (fingers, eyes) slerp their rotations between the keys.\n"
    "--splice writes the whole clip with frames N+1 … E−1 replaced (every other frame unchanged);\n"
    "without it the file holds frames N … E only. --match-velocity offsets every joint's path by a cubic\n"
    "that is zero at both keys and makes the velocity continuous there (the clip's frames N−1 and E+1),\n"
    "so the spliced clip plays without a jump; the keys stay bit for bit. --csv also writes FK of the transition's frames\n"
    "(every joint, the file's units and axes), numbered as in the written file. Files are written atomically (name.tmp, rename).\n"
    "It prints how far the exported motion's mapped joints are from the generated directions laid\n"
    "out with the clip's bone lengths, and how far the generated positions were from a rigid\n"
    "skeleton (mean bone-length deviation), both in cm.\n";

}  // namespace

int cmd_export(const Argv& argv) {
  std::set<std::string> flags = {"--clip", "--start", "--end", "--frames", "--method", "--model", "--out", "--csv"};
  flags.insert(kRigFlags.begin(), kRigFlags.end());
  auto parsed = Args::parse(argv, flags, {"--help", "--splice", "--match-velocity"});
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
  auto method = method_flag(a, "--method", Method::kArtnPlus);
  if (!method) return fail("export", method.message());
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
  const Method m = *method;
  const bool learned = m == Method::kArtn || m == Method::kArtnPlus;
  if (learned && !rig->retarget)
    return fail("export", mapping_error(rig->mapping, model->info.profile, clip.source) +
                              " (--method inter or hermite still export on this skeleton; or give --mapping)");
  std::optional<TransitionGenerator> gen;
  if (learned) gen.emplace(*model);
  auto t = clip_transition(clip, rig->positions, rig->retarget ? &*rig->retarget : nullptr, gen ? &*gen : nullptr,
                           &model->info, static_cast<int>(*start), static_cast<int>(*end));
  if (!t) return fail("export", t.message());
  ExportOptions options;
  options.splice = a.has("--splice");
  options.match_velocity = a.has("--match-velocity");
  auto e = export_clip(*rig, *t, m, options);
  if (!e) return fail("export", e.message());
  if (Status s = write_clip_export(*e, *a.get("--out"), a.get_or("--csv", "")); !s) return fail("export", s.message());
  std::fputs(export_summary(*e, *a.get("--out")).c_str(), stdout);
  return 0;
}

}  // namespace inbetween::cli
