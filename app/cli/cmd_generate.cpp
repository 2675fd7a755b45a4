// `inbetween generate [--model M | --style S --frames F] --clip F.bvh --start N`: one transition from a clip's keys
// (x_N, the root velocity x_{N+1} − x_N, x_{N+f−1}) by INTER, HERMITE, ARTN or ARTN+, written as
// CSV of global joint positions (cm).
#include <cmath>
#include <cstdio>
#include <optional>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "app/cli/rig_input.hpp"
#include "core/clip_export.hpp"
#include "core/clip_keys.hpp"
#include "core/clip_transition.hpp"
#include "core/hermite.hpp"
#include "core/transition.hpp"

namespace inbetween::cli {

namespace {

const char* kHelp =
    "usage: inbetween generate [--model MODEL.safetensors | --style martial|indian --frames 30|60]\n"
    "                          --clip FILE.bvh --start N [--method inter|hermite|artn|artnplus]\n"
    "                          [--out out.csv] [--index K] [--key-velocity clip|none] [--feet default|none]\n\n"
    "Without --model it uses the shipped model assets/models/<style>-<f>.safetensors (default\n"
    "style martial, f = 30).\n"
    "Takes the keys of Definition 3 from the clip: x_1 = frame N (0-based), g_2 = root of frame\n"
    "N+1 minus root of frame N, x_f = frame N+f−1 (f from the model), and writes the generated\n"
    "frames 1 … f as CSV: a header `frame,<joint>_x,<joint>_y,<joint>_z,...` then one row per frame,\n"
    "global positions in cm, Y up. Methods: inter = linear interpolation of global positions,\n"
    "hermite = cubic Hermite curve per coordinate, starting with the root velocity g_2 and ending\n"
    "with the shipped end tangent (core/hermite.hpp kHermiteEnd), artn = the network, artnplus =\n"
    "ARTN then linear interpolation from the model's index. Default method artnplus; default\n"
    "output stdout. --index overrides the model's ARTN+ index (1-based, in [2, f]). Every method leaves\n"
    "x_1 and arrives at x_f with the clip's velocity (its frames N−1 and after x_f; --key-velocity none:\n"
    "the paper's keys only). Planted feet are held by the foot clean-up where it helps the method\n"
    "(--feet none: as generated).\n\n"
    "Any BVH rig: a clip of another rig (or --skeleton clip) gets the transition on its own\n"
    "skeleton: keys at clip frames N and --end E (default: N + the model's duration in the\n"
    "clip's frames, e.g. N + 7 for f = 30 on a 30 fps clip), INTER and HERMITE on every joint,\n"
    "ARTN and ARTN+ retargeted to the model's profile and fitted back as rotations of the clip's\n"
    "joints (docs/retargeting.md); the CSV then has every joint of the clip (End Sites included)\n"
    "in the file's own units and axes, one row per clip frame N … E, numbered as in the clip.";

// The command's flags, declared once in cmd_generate().
struct GenerateFlags {
  std::string model, style = "martial", clip, method = "artnplus", out, skeleton;
  int frames = 30, start = 0, end = 0, index = 0;
};

// --index given: within [2, f]; absent (0): the model's index.
Status check_index(const FlagSet& set, int index, int f) {
  return set.given("--index") ? check_range("--index", index, 2, f) : Status::ok();
}

// The transition on the clip's own skeleton: every joint, file units and axes, clip frame numbers.
int generate_on_clip(const RigInput& rig, const Model& model, Method method, const FlagSet& set, const GenerateFlags& g,
                     const KeyVelocityFlag& key_velocity, const FeetFlag& feet) {
  const Clip& clip = rig.clip;
  const int span = default_span_frames(model.info, clip.fps()) - 1;
  const int n = clip.frame_count();
  if (Status s = check_range("--start", g.start, 0, std::max(0, n - 3)); !s)
    return usage_error("generate", s.message() + " (the clip has " + std::to_string(n) + " frames)");
  const int end = set.given("--end") ? g.end : g.start + span;
  if (Status s = check_range("--end", end, g.start + 2, n - 1); !s)
    return usage_error("generate", s.message() + " (the clip has " + std::to_string(n) + " frames; the model's duration is " +
                                       std::to_string(span) + " of them)");
  const bool learned = method == Method::kArtn || method == Method::kArtnPlus;
  if (learned && !rig.mapping.usable())
    return fail("generate", mapping_error(rig.mapping, model.info.profile, clip.source) +
                                " (--method inter or hermite still work on this skeleton; or give --mapping)");
  std::optional<Retarget> retarget;
  std::optional<TransitionGenerator> gen;
  if (learned) {
    auto r = make_retarget(clip, model.info.profile, rig.mapping, rig.space);
    if (!r) return fail("generate", r.message());
    retarget = std::move(*r);
    gen.emplace(model);
  }
  if (Status s = check_index(set, g.index, model.info.frames); !s) return usage_error("generate", s.message());
  ClipTransitionOptions made;
  made.index = g.index;
  made.key_velocity = key_velocity.clip();
  made.clean_feet = feet.clean();
  auto t = clip_transition(clip, rig.positions, retarget ? &*retarget : nullptr, gen ? &*gen : nullptr, &model.info,
                           g.start, end, made);
  if (!t) return fail("generate", t.message());
  const JointPositions& out = method == Method::kInter     ? t->inter
                              : method == Method::kHermite ? t->hermite
                              : method == Method::kSlerp   ? t->slerp
                              : method == Method::kArtn    ? t->artn
                                                           : t->artn_plus;
  const std::string csv = joint_positions_csv(clip.skeleton, out, t->start);
  if (g.out.empty()) {
    std::fputs(csv.c_str(), stdout);
    return 0;
  }
  if (Status s = write_text_file_atomic(g.out, csv); !s) return fail("generate", s.message());
  std::fprintf(stderr, "wrote %s: %s on the clip's %zu joints, frames %d..%d%s\n", g.out.c_str(), method_key(method),
                 clip.skeleton.joints.size(), t->start, t->end,
                 learned ? (", fit " + std::to_string(method == Method::kArtn ? t->artn_fit_cm : t->artn_plus_fit_cm) + " cm").c_str() : "");
  return 0;
}

}  // namespace

int cmd_generate(const Argv& argv) {
  FlagSet set("inbetween generate", kHelp);
  GenerateFlags g;
  set.text("--model", g.model, "M.safetensors", "the model of ARTN and ARTN+")->default_str("the shipped <style>-<f>");
  set.choice("--style", g.style, {"martial", "indian"}, "without --model: the shipped model's style");
  set.whole("--frames", g.frames, 3, 100000, "without --model: the shipped model's f");
  set.text("--clip", g.clip, "FILE.bvh", "the clip whose frames are the keys (required)");
  set.whole("--start", g.start, 0, 1 << 30, "clip frame of x_1 (0-based)");
  set.whole("--end", g.end, 0, 1 << 30, "clip frame of the last key, E ≥ N + 2 (on the clip's skeleton)")
      ->default_str("N + the model's duration");
  method_flag(set, "--method", g.method, "the method whose frames are written");
  set.text("--out", g.out, "OUT.csv", "where to write the CSV")->default_str("stdout");
  set.whole("--index", g.index, 0, 1 << 30, "ARTN+ index, 1-based in [2, f]")->default_str("the model's");
  set.choice("--skeleton", g.skeleton, {"profile", "clip"},
             "profile: the model's 22 joints; clip: the clip's own skeleton")
      ->default_str("profile for the model's own rig, else clip");
  const RigFlags rig_flags(set);
  const HandoverFlag handover(set);
  const KeyVelocityFlag key_velocity(set);
  const FeetFlag feet(set);
  if (auto exit = parse_flags(set, argv, "generate")) return *exit;
  if (set.given("--model") && (set.given("--style") || set.given("--frames")))
    return usage_error("generate", "give either --model or --style/--frames (the model fixes both)");
  const std::string model_path = set.given("--model") ? g.model : shipped_model_path(g.style, g.frames).string();
  if (g.clip.empty()) return usage_error("generate", "--clip is required");
  const Method method = method_named(g.method);
  auto model = load_model(model_path);
  if (!model) return fail("generate", model.message());
  handover.apply(*model);
  auto rig = read_rig_input(g.clip, model->info.profile, rig_flags);
  if (!rig) return fail("generate", rig.message());
  const std::string skeleton = set.given("--skeleton") ? g.skeleton : rig->mapping.by_name() ? "profile" : "clip";
  // A clip at another rate than the model's (a 120 fps acLSTM clip and the 30 fps general model)
  // goes the clip's way too, where the key span becomes the model's length at its own rate.
  const bool other_rate = std::abs(rig->clip.fps() - model->info.fps) > 1e-3 * model->info.fps;
  if (skeleton == "clip" || set.given("--end") || other_rate) return generate_on_clip(*rig, *model, method, set, g, key_velocity, feet);
  if (!rig->mapping.by_name())
    return usage_error("generate", "flag --skeleton profile: " + g.clip +
                                       " is another rig; its transition comes on its own skeleton (--skeleton clip)");
  const MotionClip clip = profile_clip(*rig);
  const int f = default_span_frames(model->info, clip.fps);
  if (Status s = check_range("--start", g.start, 0, std::max(0, clip.frame_count() - f)); !s)
    return usage_error("generate", s.message() + " (the clip has " + std::to_string(clip.frame_count()) + " frames and f = " +
                                       std::to_string(f) + ")");
  if (clip.frame_count() < f)
    return fail("generate", g.clip + " has " + std::to_string(clip.frame_count()) + " frames, fewer than f = " +
                                std::to_string(f));
  if (Status s = check_index(set, g.index, f); !s) return usage_error("generate", s.message());
  // The keys of the one route (core/clip_keys.hpp); at the model's own rate x_f = frame N + f − 1.
  auto ck = clip_keys(*rig, model->info, g.start, g.start + f - 1);
  if (!ck) return fail("generate", ck.message());
  TransitionKeys keys = ck->keys;
  key_velocity.apply(keys);
  TransitionGenerator gen(*model);
  const Transition t = gen.generate(keys, g.index, feet.clean());
  const JointPositions& out = method == Method::kInter     ? t.inter
                              : method == Method::kHermite ? t.hermite
                              : method == Method::kSlerp   ? t.slerp
                              : method == Method::kArtn    ? t.artn
                                                    : t.artn_plus;

  std::string csv = "frame";
  for (const auto& n : model->info.profile.joint_names) csv += "," + n + "_x," + n + "_y," + n + "_z";
  csv += "\n";
  char buf[32];
  for (int r = 0; r < out.rows(); ++r) {
    csv += std::to_string(r + 1);
    for (int c = 0; c < out.cols(); ++c) {
      std::snprintf(buf, sizeof buf, ",%.4f", out(r, c));
      csv += buf;
    }
    csv += "\n";
  }
  if (g.out.empty()) {
    std::fputs(csv.c_str(), stdout);
    return 0;
  }
  const std::string& path = g.out;
  if (Status st = write_text_file_atomic(path, csv); !st) return fail("generate", st.message());
  std::fprintf(stderr, "wrote %s: %s, %d frames (ARTN+ index %d)\n", path.c_str(), method_key(method), f, t.index);
  return 0;
}

}  // namespace inbetween::cli
