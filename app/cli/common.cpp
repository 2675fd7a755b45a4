// Shared helpers of the `inbetween` subcommands (see common.hpp).
#include "app/cli/common.hpp"

#include <cstdio>
#include <cstdlib>

#include "core/io/json.hpp"

namespace inbetween::cli {

std::filesystem::path default_data_dir() {
  if (const char* env = std::getenv("INBETWEEN_DATA")) return env;
  return INBETWEEN_DEFAULT_DATA_DIR;
}

std::filesystem::path shipped_model_path(const std::string& style, int frames) {
  const char* env = std::getenv("INBETWEEN_MODELS");
  const std::filesystem::path dir = env ? env : INBETWEEN_MODELS_DIR;
  return dir / (style + "-" + std::to_string(frames) + ".safetensors");
}

std::filesystem::path shipped_general_model_path() {
  const char* env = std::getenv("INBETWEEN_MODELS");
  const std::filesystem::path dir = env ? env : INBETWEEN_MODELS_DIR;
  return dir / "general.safetensors";
}

std::string fps_text(double fps) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", fps);
  return buf;
}

std::optional<int> parse_flags(FlagSet& set, const Argv& argv, const char* command) {
  auto parsed = set.parse(argv);
  if (!parsed) return usage_error(command, parsed.message());
  if (*parsed == flags::Parsed::kHelp) {
    std::fputs(set.help().c_str(), stdout);
    return 0;
  }
  return std::nullopt;
}

int fail(const char* command, const std::string& message) {
  std::fprintf(stderr, "inbetween %s: %s\n", command, message.c_str());
  return 1;
}

int usage_error(const char* command, const std::string& message) {
  std::fprintf(stderr, "inbetween %s: %s\n", command, message.c_str());
  return 2;
}

Status check_range(const char* flag, long value, long min, long max) {
  if (value >= min && value <= max) return Status::ok();
  return Error{std::string("flag ") + flag + ": " + std::to_string(value) + " is out of range [" + std::to_string(min) +
               ", " + std::to_string(max) + "]"};
}

DatasetFlags::DatasetFlags(FlagSet& set, const DatasetOptions& d, bool seed_and_split)
    : set_(set),
      seed_and_split_(seed_and_split),
      frames_(d.frames),
      min_frames_(d.min_frames),
      stride_(d.stride),
      validation_clips_(d.validation_clips),
      fps_(d.fps),
      seed_(static_cast<long>(d.seed)),
      split_(split_name(d.split)),
      test_clip_(d.test_clip),
      validation_clip_(d.validation_clip) {
  set.whole("--frames", frames_, 3, 100000, "transition length f, frames x_1 … x_f (with --min-frames: the longest)");
  set.whole("--min-frames", min_frames_, 0, 100000,
            "train one model for every length from this to --frames (time-to-arrival), 0 = --frames only");
  set.whole("--stride", stride_, 1, 100000, "frames between the starts of two windows (the paper's Δ)");
  set.real("--fps", fps_, 0, 10000, "resample every clip to this rate (0 = each clip's own)");
  set.whole("--seed", seed_, 0, 1L << 62, "seed of the split (and of training)");
  set.choice("--split", split_, {"window", "file", "take"},
             "window: the paper's 90/10 split of windows; file: whole clips held out, no frame shared; take: "
             "per take group (NAME_<take>.bvh, or a folder) one test and one validation take");
  set.whole("--validation-clips", validation_clips_, 0, 1000, "file split: clips held out for validation");
  set.text("--test-clip", test_clip_, "NAME[,NAME]", "file split: the test clip by name (e.g. 08.bvh); take split: a list, one per group");
  set.text("--validation-clip", validation_clip_, "NAME[,NAME]", "file split: the validation clip by name; take split: a list");
}

Result<DatasetOptions> DatasetFlags::over(DatasetOptions o) const {
  if (!seed_and_split_ && (given("--split") || given("--seed")))
    return Error{"--split and --seed do not apply: every window is used"};
  if (given("--frames")) o.frames = frames_;
  if (given("--min-frames")) o.min_frames = min_frames_;
  if (given("--stride")) o.stride = stride_;
  if (given("--fps")) o.fps = fps_;
  if (given("--seed")) o.seed = static_cast<std::uint64_t>(seed_);
  if (given("--split")) o.split = split_ == "file" ? SplitMode::kFile : split_ == "take" ? SplitMode::kTake : SplitMode::kWindow;
  if (given("--validation-clips")) o.validation_clips = validation_clips_;
  if (given("--test-clip")) o.test_clip = test_clip_;
  if (given("--validation-clip")) o.validation_clip = validation_clip_;
  if (auto s = validate(o); !s) return Error{s.message()};
  return o;
}

Result<DatasetOptions> DatasetFlags::of_model(const ModelInfo& info, bool as_trained) const {
  if (given("--frames")) return Error{"flag --frames: f comes from the model; do not pass it"};
  if (given("--min-frames")) return Error{"flag --min-frames: the lengths come from the model; do not pass it"};
  DatasetOptions base;
  base.frames = info.frames;
  base.min_frames = info.min_frames;
  if (auto cfg = parse_json(info.training_config); cfg && cfg->is_object()) {
    // The window split depends on the stride, so a window-split model is evaluated at its own.
    // A file split holds out whole clips: the training stride only thinned or thickened the
    // training windows, and held-out clips are measured at the paper's Δ = 15 like every table
    // (as_trained: at the training stride, as training built them).
    const Json* split = cfg->find("split");
    const bool file_split = split && split->is_string() && (split->as_string() == "file" || split->as_string() == "take");
    if (const Json* v = cfg->find("stride"); v && v->is_number() && (as_trained || !file_split)) base.stride = static_cast<int>(v->as_number());
    if (const Json* v = cfg->find("split_seed"); v && v->is_number()) base.seed = static_cast<std::uint64_t>(v->as_number());
    if (file_split) base.split = split->as_string() == "take" ? SplitMode::kTake : SplitMode::kFile;
    if (const Json* v = cfg->find("fps"); v && v->is_number()) base.fps = v->as_number();
    if (const Json* v = cfg->find("validation_clips"); v && v->is_number())
      base.validation_clips = static_cast<int>(v->as_number());
    if (const Json* v = cfg->find("test_clip"); v && v->is_string()) base.test_clip = v->as_string();
    if (const Json* v = cfg->find("validation_clip"); v && v->is_string()) base.validation_clip = v->as_string();
  }
  return over(base);
}

CLI::Option* method_flag(FlagSet& set, const char* flag, std::string& text, const std::string& help) {
  return set.checked(
      flag, text, "inter|hermite|artn|artnplus",
      [](const std::string& t) {
        const std::optional<Method> m = parse_method(t);
        return m && *m != Method::kGroundTruth ? std::string() : "'" + t + "' is not one of " + method_choices(false);
      },
      help);
}

Method method_named(const std::string& text) {
  const std::optional<Method> m = parse_method(text);
  assert(m && "method_named() on a text method_flag() did not check");
  return *m;
}

HandoverFlag::HandoverFlag(FlagSet& set) {
  set.choice("--handover", mode, {"hard", "blend"},
             "ARTN+'s switch to the interpolation: hard (the paper's) or blend (smooth, the model's window)")
      ->default_str("the model's");
}

void HandoverFlag::apply(Model& m) const {
  if (mode == "hard") m.info.artn_plus_blend = 0;
  if (mode == "blend" && m.info.artn_plus_blend <= 0) m.info.artn_plus_blend = kDefaultBlend;
}

void declare_key_velocity(FlagSet& set, std::string& mode) {
  set.choice("--key-velocity", mode, {"clip", "none"},
             "clip: every method leaves and arrives with the clip's velocity at the keys (no jump); none: the paper's keys");
}

void declare_feet(FlagSet& set, std::string& mode) {
  set.choice("--feet", mode, {"default", "none"},
             "default: planted feet held by the foot clean-up where it helps each method; none: as generated");
}

void KeyVelocityFlag::apply(TransitionKeys& keys) const {
  if (!clip()) keys.velocities = {};
}

Result<std::vector<std::filesystem::path>> input_paths(const std::vector<std::string>& inputs) {
  if (inputs.empty()) return Error{"no input: give one or more folders or .bvh files"};
  return std::vector<std::filesystem::path>(inputs.begin(), inputs.end());
}

const char* split_name(SplitMode s) {
  return s == SplitMode::kWindow ? "window" : s == SplitMode::kFile ? "file" : "take";
}

}  // namespace inbetween::cli
