// `inbetween render`: PNG (and MP4) figures of a transition through OSMesa, no window system:
// a pose, a film strip, the side-by-side method panel, a PNG sequence or an MP4 via ffmpeg.
// Not for: drawing (render/) or generating motions (core/transition.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <optional>
#include <sstream>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "app/cli/rig_input.hpp"
#include "core/clip_transition.hpp"
#include "core/hermite.hpp"
#include "core/inter.hpp"
#include "core/slerp.hpp"
#include "core/io/text_file.hpp"
#include "core/transition.hpp"
#include "render/figures.hpp"
#include "render/methods.hpp"
#include "render/offscreen/osmesa_context.hpp"

namespace inbetween::cli {

namespace {

namespace fs = std::filesystem;
using render::Figure;
using render::FigureInput;

const char* kHelp =
    "usage: inbetween render --clip FILE.bvh [--start N] [--frames F] [--mode MODE] [--out PATH]\n"
    "                        [--methods gt,inter,...] [--model M.safetensors] [--at N,N,...]\n"
    "                        [--every K] [--width W] [--height H] [--columns C] [--yaw DEG]\n"
    "                        [--pitch DEG] [--fps FPS] [--no-onion]\n"
    "                        [--skeleton profile|clip] [--mapping M.json] [--units U] [--up A]\n\n"
    "Draws the transition of clip frames N .. N+F-1 (0-based; x_1 = frame N, x_f = frame N+F-1)\n"
    "offscreen (OSMesa). Any BVH rig: the model's own (acLSTM) rig is drawn with the 22-joint\n"
    "profile by default, any other rig on its own skeleton, every joint (--skeleton clip; fingers\n"
    "included, in cm with Y up whatever the file's units and axes), with ARTN and ARTN+ retargeted\n"
    "through the model's profile and back (docs/retargeting.md); --skeleton profile shows what the\n"
    "model sees instead. N and F count the clip's own frames on every rig; with --model F defaults\n"
    "to the model's duration (f = 30 at 120 fps spans 8 frames of a 30 fps clip) and the profile\n"
    "shows the model's f frames over the span, with the keys every command and the studio give the\n"
    "network (core/clip_keys.hpp). It writes:\n"
    "  --mode panel     (default) one column per method: an onion-skin row (every K-th frame,\n"
    "                   keys highlighted) and one row per --at frame (default: the middle one)\n"
    "  --mode pose      every method overlaid at frame --at (default N)\n"
    "  --mode strip     a film strip: one row per method, a tile every K-th frame (and x_f),\n"
    "                   wrapping after --columns tiles (default 10)\n"
    "  --mode sequence  one PNG per frame into the folder --out (frame_0000.png, ...)\n"
    "  --mode mp4       the same frames as an H.264 MP4 through the ffmpeg program\n"
    "Methods (colours of the paper's figures): gt = ground truth (grey), inter = INTER (red),\n"
    "hermite = HERMITE (amber; cubic Hermite from x_1, g_2 and x_f, see core/hermite.hpp);\n"
    "with --model also artn = ARTN (green) and artnplus = ARTN+ (blue; also spelt artn+),\n"
    "generated from the clip's keys. Default methods: gt,inter, or\n"
    "gt,inter,artn,artnplus with --model (name hermite in --methods to add it).";

// The command's flags, declared once in cmd_render(); 0 = not given where the default depends
// on the clip or the layout.
struct RenderFlags {
  std::string clip, mode = "panel", out, methods, model, at, skeleton, key_velocity = "clip", feet = "default";
  int start = 0, frames = 0, every = 5, width = 0, height = 0, columns = 10;
  double yaw = 0, pitch = 12, fps = 0;
  bool no_onion = false;
  // --mode pose without --frames: the span is at most the clip's frames left from --start (a
  // pose needs one frame; a short file or a clip's last frames still draw). 0 = no limit.
  int pose_frames = 0;
};

// What every method column is made from.
struct MethodInputs {
  const JointPositions& window;       // ground truth (F, 3J)
  const Transition* generated;        // every method from the model's generator, or nullptr
  const JointProfile* profile;        // the window's skeleton with rest offsets (SLERP)
};

// The methods as data: which one (names in core/method.hpp, colours in render/methods.hpp),
// whether it needs --model, its frames.
struct MethodSource {
  Method method;
  bool needs_model;
  std::function<JointPositions(const MethodInputs&)> frames;
};

const MethodSource kMethodSources[] = {
    {Method::kGroundTruth, false, [](const MethodInputs& in) { return in.window; }},
    {Method::kInter, false,
     [](const MethodInputs& in) {
       if (in.generated) return in.generated->inter;  // with the keys' velocities, when known
       return interpolate_linear(in.window.row(0), in.window.row(in.window.rows() - 1),
                                 static_cast<int>(in.window.rows()));
     }},
    {Method::kHermite, false,
     [](const MethodInputs& in) { return in.generated ? in.generated->hermite : interpolate_hermite(keys_of(in.window)); }},
    {Method::kSlerp, false,
     [](const MethodInputs& in) {
       if (in.generated) return in.generated->slerp;
       return slerp_profile_positions(*in.profile, in.window.row(0), in.window.row(in.window.rows() - 1),
                                      static_cast<int>(in.window.rows()));
     }},
    {Method::kArtn, true, [](const MethodInputs& in) { return in.generated->artn; }},
    {Method::kArtnPlus, true, [](const MethodInputs& in) { return in.generated->artn_plus; }},
};

const MethodSource& source_of(Method method) {
  for (const auto& m : kMethodSources)
    if (m.method == method) return m;
  return kMethodSources[0];  // unreachable: every Method has a row
}

// --methods: a comma-separated list of method keys (or their aliases).
Result<std::vector<Method>> method_list(const std::string& text) {
  std::vector<Method> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    if (item.empty()) continue;
    const std::optional<Method> m = parse_method(item);
    if (!m) return Error{"flag --methods: unknown method '" + item + "' (" + method_choices() + ")"};
    out.push_back(*m);
  }
  if (out.empty()) return Error{"flag --methods: no method named"};
  return out;
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream in(text);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

// --at: clip frame numbers inside [first, last] (the keys' frames), as indices of the `rows` rows
// drawn over that span (the model's f on the profile of a clip at another rate: the nearest row).
Result<std::vector<int>> parse_at(const std::string& at, int first, int last, int rows, int fallback) {
  if (at.empty()) return std::vector<int>{fallback};
  std::vector<int> out;
  for (const std::string& item : split_list(at)) {
    char* end = nullptr;
    const long n = std::strtol(item.c_str(), &end, 10);
    if (*end != '\0') return Error{"flag --at: '" + item + "' is not a frame number"};
    if (n < first || n > last)
      return Error{"flag --at: frame " + item + " is outside the transition " + std::to_string(first) + ".." +
                   std::to_string(last)};
    const double row = last > first ? static_cast<double>(n - first) * (rows - 1) / (last - first) : 0;
    out.push_back(static_cast<int>(std::lround(row)));
  }
  if (out.empty()) return Error{"flag --at: no frame numbers given"};
  return out;
}

// Yaw that looks at the body's front from 35 degrees to its left (three-quarter view), from the
// hips of frame 0; 30 degrees when the profile has no hips.
float facing_yaw_deg(const JointProfile& profile, const JointPositions& window) {
  auto find = [&](const char* name) {
    auto it = std::find(profile.joint_names.begin(), profile.joint_names.end(), name);
    return it == profile.joint_names.end() ? -1 : static_cast<int>(it - profile.joint_names.begin());
  };
  const int left = find("lButtock"), right = find("rButtock");
  if (left < 0 || right < 0) return 30.0f;
  const Eigen::Vector3f across = (window.row(0).segment<3>(3 * left) - window.row(0).segment<3>(3 * right)).transpose();
  const Eigen::Vector3f forward = across.cross(Eigen::Vector3f::UnitY());  // left x up = front
  if (forward.norm() < 1e-3f) return 30.0f;
  return static_cast<float>(std::atan2(forward.x(), forward.z()) * 180.0 / 3.14159265358979) + 35.0f;
}

// The transition drawn from a clip of any rig: on its own skeleton (every joint, cm, Y up for the
// camera) or, for a foreign rig, on the model's profile after retargeting.
struct DrawnClip {
  FigureInput input;
  int frames = 0;          // rows drawn: the clip's n frames, or the model's f on the profile
  int last_frame = 0;      // clip frame of x_f (input.first_frame is x_1's)
  int network_frames = 0;  // f when the network ran on the profile, else 0
  double fps = 0;
};

Result<DrawnClip> clip_render_tracks(const RigInput& rig, const Model* model, bool own_skeleton,
                                     const std::vector<Method>& ids, const FlagSet& set, const RenderFlags& r) {
  const Clip& clip = rig.clip;
  bool needs_model = false;
  for (Method id : ids) needs_model = needs_model || source_of(id).needs_model;
  if (needs_model && !model) return Error{"flag --methods: artn and artnplus need --model M.safetensors"};
  if (!own_skeleton && !model) return Error{"flag --skeleton profile: a foreign rig is retargeted to a model's profile; give --model"};
  if ((needs_model || !own_skeleton) && !rig.mapping.usable())
    return Error{mapping_error(rig.mapping, model->info.profile, clip.source) +
                 " (INTER and HERMITE still draw on the clip's skeleton: --methods gt,inter,hermite; or give --mapping)"};
  const int span = model ? default_span_frames(model->info, clip.fps()) : 30;
  // Ground truth alone draws any clip, even a single pose (a T-pose file); a transition needs 3 frames.
  const bool truth_only = ids.size() == 1 && ids[0] == Method::kGroundTruth;
  int n = set.given("--frames") ? r.frames : std::min(span, truth_only ? clip.frame_count() : span);
  if (!set.given("--frames") && r.pose_frames > 0) n = std::min(n, r.pose_frames);
  if (Status s = check_range("--frames", n, truth_only ? 1 : 3, 100000); !s) return Error{s.message()};
  if (clip.frame_count() < n)
    return Error{clip.source + " has " + std::to_string(clip.frame_count()) + " frames, fewer than --frames " + std::to_string(n)};
  if (Status s = check_range("--start", r.start, 0, clip.frame_count() - n); !s)
    return Error{s.message() + " (" + clip.source + " has " + std::to_string(clip.frame_count()) + " frames, --frames " +
                 std::to_string(n) + ")"};
  const int first = r.start, last = first + n - 1;
  std::optional<Retarget> retarget;
  if (model && rig.mapping.usable()) {
    auto r = make_retarget(clip, model->info.profile, rig.mapping, rig.space);
    if (!r) return r.error();
    retarget = std::move(*r);
  }
  DrawnClip out;
  out.input.first_frame = first;
  out.input.last_frame = last;  // labels: the clip's frames also under the model's f rows
  out.last_frame = last;
  if (own_skeleton) {
    std::optional<TransitionGenerator> gen;
    if (retarget && needs_model) gen.emplace(*model);
    Result<ClipTransition> t = ClipTransition{};
    ClipTransitionOptions made;
    made.key_velocity = r.key_velocity != "none";
    made.clean_feet = r.feet != "none";
    if (truth_only)
      t->truth = rig.positions.middleRows(first, last - first + 1);
    else
      t = clip_transition(clip, rig.positions, retarget ? &*retarget : nullptr, gen ? &*gen : nullptr,
                          model ? &model->info : nullptr, first, last, made);
    if (!t) return t.error();
    // Drawn in cm with Y up, whatever the file's unit and axes.
    const Eigen::Matrix3f to_draw = static_cast<float>(rig.space.unit.cm) * to_y_up(rig.space.up);
    auto draw = [&](const JointPositions& p) {
      JointPositions d(p.rows(), p.cols());
      for (Eigen::Index r = 0; r < p.rows(); ++r)
        for (Eigen::Index j = 0; 3 * j < p.cols(); ++j)
          d.block<1, 3>(r, 3 * j) = (to_draw * p.block<1, 3>(r, 3 * j).transpose()).transpose();
      return d;
    };
    out.input.parents = drawn_parents(clip.skeleton, rig.positions, rig.space.unit.cm);
    const JointPositions truth = draw(t->truth);
    out.input.keys.resize(2, truth.cols());
    out.input.keys.row(0) = truth.row(0);
    out.input.keys.row(1) = truth.row(truth.rows() - 1);
    for (Method id : ids) {
      const JointPositions& p = id == Method::kGroundTruth ? t->truth
                              : id == Method::kInter       ? t->inter
                              : id == Method::kHermite     ? t->hermite
                              : id == Method::kSlerp       ? t->slerp
                              : id == Method::kArtn        ? t->artn
                                                           : t->artn_plus;
      out.input.tracks.push_back({method_name(id), render::method_colour(id), draw(p)});
    }
    // Facing from the mapped thighs, as facing_yaw_deg does with the buttocks.
    out.frames = n;
    out.fps = clip.fps();
    const auto& names = cmu_aclstm_22_names().joint_names;
    const int lt = static_cast<int>(std::find(names.begin(), names.end(), "lThigh") - names.begin());
    const int rt = static_cast<int>(std::find(names.begin(), names.end(), "rThigh") - names.begin());
    const int jl = rig.mapping.skeleton_joint[lt], jr = rig.mapping.skeleton_joint[rt];
    if (jl >= 0 && jr >= 0) {
      const Eigen::Vector3f across = (truth.block<1, 3>(0, 3 * jl) - truth.block<1, 3>(0, 3 * jr)).transpose();
      const Eigen::Vector3f forward = across.cross(Eigen::Vector3f::UnitY());
      if (forward.norm() > 1e-3f)
        out.input.yaw_deg = static_cast<float>(std::atan2(forward.x(), forward.z()) * 180.0 / 3.14159265358979) + 35.0f;
    }
    return out;
  }
  // The profile, retargeted: the clip at the model's f frame times over the key span and its keys,
  // from the one route (core/clip_keys.hpp) that generate, export and the studio take too.
  auto keys = clip_keys(clip, rig.positions, *retarget, model->info, first, last);
  if (!keys) return keys.error();
  const JointPositions& window = keys->window;
  const int f = keys->length.frames;
  TransitionKeys network_keys = keys->keys;
  if (r.key_velocity == "none") network_keys.velocities = {};
  const Transition generated = TransitionGenerator(*model).generate(network_keys, 0, r.feet != "none");
  out.input.parents = model->info.profile.parents;
  out.input.keys.resize(2, window.cols());
  out.input.keys.row(0) = window.row(0);
  out.input.keys.row(1) = window.row(f - 1);
  out.input.yaw_deg = facing_yaw_deg(model->info.profile, window);
  const MethodInputs method_inputs{window, &generated, &model->info.profile};
  for (Method id : ids) out.input.tracks.push_back({method_name(id), render::method_colour(id), source_of(id).frames(method_inputs)});
  out.frames = f;
  out.network_frames = f;
  out.fps = clip.fps() * (f - 1) / std::max(1, last - first);
  return out;
}

bool ffmpeg_available() { return std::system("ffmpeg -version > /dev/null 2>&1") == 0; }

// Renders figures to images through one offscreen context, resized as needed.
class OffscreenPainter {
 public:
  static Result<OffscreenPainter> create(int width, int height) {
    auto context = render::OffscreenContext::create(width, height);
    if (!context) return context.error();
    auto renderer = render::Renderer::create();
    if (!renderer) return renderer.error();
    return OffscreenPainter(std::move(*context), std::move(*renderer));
  }
  Result<render::Image> paint(const Figure& figure) {
    if (figure.width != context_.width() || figure.height != context_.height())
      if (Status s = context_.resize(figure.width, figure.height); !s) return Error{s.message()};
    if (Status s = render::draw_figure(renderer_, figure, 0); !s) return Error{s.message()};
    return context_.read_pixels();
  }

 private:
  OffscreenPainter(render::OffscreenContext c, render::Renderer r) : context_(std::move(c)), renderer_(std::move(r)) {}
  render::OffscreenContext context_;
  render::Renderer renderer_;
};

// One row of panes (one per method) at transition frame t, with a camera shared by all frames.
Figure sequence_frame(const FigureInput& input, int t, int width, int height, const render::OrbitCamera& camera) {
  render::PanelOptions options;
  options.onion_row = false;
  options.camera = camera;
  const int cols = static_cast<int>(input.tracks.size());
  options.pane_width = (width - (cols - 1) * render::kFigureGapPx) / cols;
  options.pane_height = height - render::kFigureHeaderPx;
  Figure f = render::panel_figure(input, {t}, options);
  f.width = std::max(f.width, width);
  f.height = std::max(f.height, height);
  return f;
}

int write_mp4(OffscreenPainter& painter, const FigureInput& input, int frames, int width, int height,
              const render::OrbitCamera& camera, double fps, const std::string& out) {
  if (out.find('\'') != std::string::npos) return fail("render", "--out: a path with a ' cannot be passed to ffmpeg");
  if (!ffmpeg_available())
    return fail("render", "--mode mp4 needs the ffmpeg program on PATH (not found); use --mode sequence for PNGs");
  const fs::path target(out);
  if (target.has_parent_path() && !fs::is_directory(target.parent_path()))
    return fail("render", out + ": folder " + target.parent_path().string() + " does not exist");
  // ffmpeg writes the temporary (named with .mp4 so it picks the container); the helper renames
  // it into place or removes it.
  const Status written = write_file_atomic_with(target, [&](const fs::path& temporary) -> Status {
    char command[1024];
    std::snprintf(command, sizeof command,
                  "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgba -s %dx%d -r %.6g -i - "
                  "-c:v libx264 -pix_fmt yuv420p -movflags +faststart '%s'",
                  width, height, fps, temporary.c_str());
    std::FILE* pipe = popen(command, "w");
    if (!pipe) return Error{"cannot start ffmpeg"};
    for (int t = 0; t < frames; ++t) {
      auto image = painter.paint(sequence_frame(input, t, width, height, camera));
      if (!image || std::fwrite(image->rgba.data(), 1, image->rgba.size(), pipe) != image->rgba.size()) {
        pclose(pipe);
        return Error{image ? std::string("ffmpeg stopped reading frames") : image.message()};
      }
    }
    if (pclose(pipe) != 0) return Error{"ffmpeg failed writing " + out};
    return Status::ok();
  }, /*keep_extension=*/true);
  if (!written) return fail("render", written.message());
  std::printf("wrote %s: %d frames, %dx%d, %.6g fps\n", out.c_str(), frames, width, height, fps);
  return 0;
}

}  // namespace

int cmd_render(const Argv& argv) {
  FlagSet set("inbetween render", kHelp);
  RenderFlags r;
  set.text("--clip", r.clip, "FILE.bvh", "the clip whose frames are drawn (required)");
  set.whole("--start", r.start, 0, 1 << 30, "clip frame of x_1 (0-based)");
  set.whole("--frames", r.frames, 1, 100000, "frames drawn, x_1 … x_F")->default_str("the model's f, or 30");
  set.choice("--mode", r.mode, {"panel", "pose", "strip", "sequence", "mp4"}, "what is written (see above)");
  set.text("--out", r.out, "PATH", "the file or folder written")->default_str("render-<mode>.png, render-frames/, render.mp4");
  set.checked(
      "--methods", r.methods, "gt,inter,...",
      [](const std::string& t) {
        auto m = method_list(t);
        return m ? std::string() : m.message().substr(m.message().find(": ") + 2);
      },
      "the methods drawn, one column each")
      ->default_str("gt,inter; with --model gt,inter,artn,artnplus");
  set.text("--model", r.model, "M.safetensors", "the model of ARTN and ARTN+ (fixes the profile, f and rate)");
  set.text("--at", r.at, "N,N,...", "clip frames of the pose rows (panel) or the pose (pose)")
      ->default_str("the middle frame; pose: N");
  set.whole("--every", r.every, 1, 100000, "onion-skin and strip step K, in frames");
  set.whole("--width", r.width, 16, 16384, "the whole image's width in px")->default_str("from the layout");
  set.whole("--height", r.height, 16, 16384, "the whole image's height in px")->default_str("from the layout");
  set.whole("--columns", r.columns, 1, 1000, "strip: tiles per row at most");
  set.real("--yaw", r.yaw, -3600, 3600, "camera yaw in degrees")->default_str("a three-quarter view of the body's front");
  set.real("--pitch", r.pitch, -89, 89, "camera pitch in degrees");
  set.real("--fps", r.fps, 1, 1000, "the MP4's frame rate")->default_str("the clip's");
  set.toggle("--no-onion", r.no_onion, "panel: no onion-skin row");
  set.choice("--skeleton", r.skeleton, {"profile", "clip"}, "profile: the model's joints; clip: the clip's own skeleton")
      ->default_str("profile for the model's own rig, else clip");
  const RigFlags rig_flags(set);
  const HandoverFlag handover(set);
  declare_key_velocity(set, r.key_velocity);
  declare_feet(set, r.feet);
  if (auto exit = parse_flags(set, argv, "render")) return *exit;
  if (r.clip.empty()) return usage_error("render", "--clip is required (a .bvh file; see --help)");
  const std::string& mode = r.mode;

  // The model (optional) fixes the profile, f and the frame rate.
  std::optional<Model> model;
  if (!r.model.empty()) {
    auto loaded = load_model(r.model);
    if (!loaded) return fail("render", loaded.message());
    handover.apply(*loaded);
    model.emplace(std::move(*loaded));
  }
  // Without a model, the profile's rest offsets come from the clip when it has the profile's rig
  // (SLERP runs on them); a rig of its own is drawn on its own skeleton.
  JointProfile profile = model ? model->info.profile : cmu_aclstm_22_names();
  if (!model)
    if (auto own = profile_for_clips({r.clip}, cmu_aclstm_22_names())) profile = *own;
  auto rig = read_rig_input(r.clip, profile, rig_flags);
  if (!rig) return fail("render", rig.message());
  const bool native = rig->mapping.by_name();
  const std::string skeleton = set.given("--skeleton") ? r.skeleton : native ? "profile" : "clip";
  // A pose needs one frame: without --frames, pose mode draws the frames the clip has from --start
  // on; with fewer than the 3 a transition needs, the ground truth alone (unless --methods asks
  // for more, which is refused with the reason).
  const int frames_left = rig->clip.frame_count() - r.start;
  const bool short_pose = mode == "pose" && !set.given("--frames") && frames_left >= 1 && frames_left < 3;
  if (mode == "pose" && !set.given("--frames") && frames_left >= 1) r.pose_frames = frames_left;
  auto ids_or = method_list(set.given("--methods") ? r.methods
                            : short_pose           ? "gt"
                            : model                ? "gt,inter,artn,artnplus"
                                                   : "gt,inter");
  if (!ids_or) return usage_error("render", ids_or.message());
  const std::vector<Method>& ids = *ids_or;
  if (short_pose && !(ids.size() == 1 && ids[0] == Method::kGroundTruth))
    return usage_error("render", "flag --methods: " + r.clip + " has " + std::to_string(frames_left) +
                                     (frames_left == 1 ? " frame" : " frames") + " from --start " + std::to_string(r.start) +
                                     ", too few for a transition (3); --mode pose draws it with --methods gt");

  FigureInput input;
  int frames = 0;
  double clip_fps = rig->clip.fps();
  std::string source_name = rig->clip.source;
  int last_frame = 0, network_frames = 0;
  if (skeleton == "clip" || !native || model) {
    // The clip's own skeleton (every joint), or the profile as the model sees it (any rig).
    auto drawn = clip_render_tracks(*rig, model ? &*model : nullptr, skeleton == "clip", ids, set, r);
    if (!drawn) return fail("render", drawn.message());
    frames = drawn->frames;
    last_frame = drawn->last_frame;
    network_frames = drawn->network_frames;
    clip_fps = drawn->fps;
    input = std::move(drawn->input);
  } else {
    // The model's own rig without a model: the profile's joints of clip frames N … N + F − 1.
    const MotionClip clip = profile_clip(*rig);
    frames = set.given("--frames") ? r.frames : 30;
    if (!set.given("--frames") && r.pose_frames > 0) frames = std::min(frames, r.pose_frames);
    const bool truth_only = ids.size() == 1 && ids[0] == Method::kGroundTruth;
    if (Status s = check_range("--frames", frames, truth_only ? 1 : 2, 100000); !s) return usage_error("render", s.message());
    if (clip.frame_count() < frames)
      return fail("render", r.clip + " has " + std::to_string(clip.frame_count()) + " frames, fewer than --frames " +
                                std::to_string(frames));
    if (Status s = check_range("--start", r.start, 0, clip.frame_count() - frames); !s)
      return usage_error("render", s.message() + " (" + r.clip + " has " + std::to_string(clip.frame_count()) + " frames, --frames " +
                                       std::to_string(frames) + ")");
    last_frame = r.start + frames - 1;
    const JointPositions window = clip.positions.middleRows(r.start, frames);
    input.parents = profile.parents;
    input.keys.resize(2, window.cols());  // x_1 and x_f, highlighted in every column
    input.keys.row(0) = window.row(0);
    input.keys.row(1) = window.row(frames - 1);
    input.first_frame = r.start;
    input.yaw_deg = facing_yaw_deg(profile, window);
    const MethodInputs method_inputs{window, nullptr, &profile};
    for (Method id : ids) {
      const MethodSource& source = source_of(id);
      if (source.needs_model) return usage_error("render", std::string("flag --methods: ") + method_key(id) + " needs --model M.safetensors");
      input.tracks.push_back({method_name(id), render::method_colour(id), source.frames(method_inputs)});
    }
  }
  input.pitch_deg = static_cast<float>(r.pitch);
  if (set.given("--yaw")) input.yaw_deg = static_cast<float>(r.yaw);
  const double fps = set.given("--fps") ? r.fps : clip_fps;

  auto at = parse_at(r.at, input.first_frame, last_frame, frames, mode == "pose" ? 0 : frames / 2);
  if (!at) return usage_error("render", at.message());
  const int* width = set.given("--width") ? &r.width : nullptr;
  const int* height = set.given("--height") ? &r.height : nullptr;
  const int cols = static_cast<int>(input.tracks.size());
  const std::string default_out = mode == "sequence" ? "render-frames" : mode == "mp4" ? "render.mp4" : "render-" + mode + ".png";
  const std::string out = set.given("--out") ? r.out : default_out;

  render::OnionSkinStyle onion;
  onion.every = r.every;
  Figure figure;
  if (mode == "pose") {
    figure = render::pose_figure(input, at->front(), width ? *width : 720,
                                 height ? *height : 720);
  } else if (mode == "strip") {
    const std::vector<int> tiles = render::onion_skin_frames(frames, onion);
    const int n = static_cast<int>(tiles.size());
    const int blocks = (n + r.columns - 1) / r.columns;
    const int c = (n + blocks - 1) / blocks;  // as strip_figure balances the rows
    const int tile_w = width ? *width / c : 180;
    const int tile_h = height ? *height / (blocks * cols) : 240;
    if (tile_w < 16 || tile_h < 16) return fail("render", "--width/--height leave tiles smaller than 16 px");
    figure = render::strip_figure(input, tiles, c, tile_w, tile_h);
  } else if (mode == "panel") {
    render::PanelOptions options;
    options.onion = onion;
    options.onion_row = !r.no_onion;
    const int rows = static_cast<int>(at->size()) + (options.onion_row ? 1 : 0);
    if (width) options.pane_width = (*width - (cols - 1) * render::kFigureGapPx) / cols;
    if (height)
      options.pane_height =
          (*height - render::kFigureHeaderPx - (rows - 1) * render::kFigureGapPx) / rows;
    if (options.pane_width < 16 || options.pane_height < 16)
      return fail("render", "--width/--height leave panes smaller than 16 px");
    figure = render::panel_figure(input, *at, options);
  } else {  // sequence, mp4: one row of panes per frame; only the size is needed here
    const render::PanelOptions defaults;
    figure.width = width ? *width : cols * defaults.pane_width + (cols - 1) * render::kFigureGapPx;
    figure.height = height ? *height : render::kFigureHeaderPx + defaults.pane_height;
    const int pane_w = (figure.width - (cols - 1) * render::kFigureGapPx) / cols;
    const int pane_h = figure.height - render::kFigureHeaderPx;
    if (pane_w < 16 || pane_h < 16) return fail("render", "--width/--height leave panes smaller than 16 px");
    figure.panes.push_back({});
    figure.panes.back().viewport = {0, render::kFigureHeaderPx, pane_w, pane_h};
  }
  if (width) figure.width = std::max(figure.width, *width);
  if (height) figure.height = std::max(figure.height, *height);
  if (mode == "mp4") {  // yuv420p needs even sides
    figure.width += figure.width % 2;
    figure.height += figure.height % 2;
  }

  auto painter = OffscreenPainter::create(figure.width, figure.height);
  if (!painter) return fail("render", painter.message());
  const float aspect = static_cast<float>(figure.panes.front().viewport.width) /
                       static_cast<float>(figure.panes.front().viewport.height);
  if (mode == "sequence" || mode == "mp4") {
    const render::OrbitCamera camera = render::frame_tracks(input, aspect);
    if (mode == "mp4") return write_mp4(*painter, input, frames, figure.width, figure.height, camera, fps, out);
    std::error_code ec;
    fs::create_directories(out, ec);
    if (ec || !fs::is_directory(out)) return fail("render", out + ": cannot create the folder (" + ec.message() + ")");
    for (int t = 0; t < frames; ++t) {
      auto image = painter->paint(sequence_frame(input, t, figure.width, figure.height, camera));
      if (!image) return fail("render", image.message());
      char name[32];
      std::snprintf(name, sizeof name, "frame_%04d.png", t);
      if (Status s = render::write_png(*image, (fs::path(out) / name).string()); !s) return fail("render", s.message());
    }
    std::printf("wrote %s/frame_0000.png .. frame_%04d.png: %dx%d\n", out.c_str(), frames - 1, figure.width,
                figure.height);
    return 0;
  }
  auto image = painter->paint(figure);
  if (!image) return fail("render", image.message());
  if (Status s = render::write_png(*image, out); !s) return fail("render", s.message());
  std::string keys;
  for (Method id : ids) keys += (keys.empty() ? "" : ",") + std::string(method_key(id));
  std::string network;
  if (network_frames > 0) network = ", the network's f = " + std::to_string(network_frames);
  std::printf("wrote %s: %s, %dx%d, frames %d..%d of %s, methods %s%s\n", out.c_str(), mode.c_str(), image->width,
              image->height, input.first_frame, last_frame, source_name.c_str(), keys.c_str(), network.c_str());
  return 0;
}

}  // namespace inbetween::cli
