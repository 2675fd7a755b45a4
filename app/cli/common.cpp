// Shared helpers of the `inbetween` subcommands (see common.hpp).
#include "app/cli/common.hpp"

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

Result<DatasetOptions> dataset_options(const Args& a, const DatasetOptions& base) {
  DatasetOptions o = base;
  auto frames = a.get_int("--frames", base.frames, 3, 100000);
  if (!frames) return frames.error();
  auto stride = a.get_int("--stride", base.stride, 1, 100000);
  if (!stride) return stride.error();
  auto fps = a.get_real("--fps", base.fps, 0, 10000);
  if (!fps) return fps.error();
  auto seed = a.get_int("--seed", static_cast<long>(base.seed), 0, 1L << 62);
  if (!seed) return seed.error();
  auto validation_clips = a.get_int("--validation-clips", base.validation_clips, 0, 1000);
  if (!validation_clips) return validation_clips.error();
  const std::string split = a.get_or("--split", base.split == SplitMode::kFile ? "file" : "window");
  if (split == "window")
    o.split = SplitMode::kWindow;
  else if (split == "file")
    o.split = SplitMode::kFile;
  else
    return Error{"flag --split: '" + split + "' is not one of window, file"};
  o.frames = static_cast<int>(*frames);
  o.stride = static_cast<int>(*stride);
  o.fps = *fps;
  o.seed = static_cast<std::uint64_t>(*seed);
  o.validation_clips = static_cast<int>(*validation_clips);
  o.test_clip = a.get_or("--test-clip", base.test_clip);
  o.validation_clip = a.get_or("--validation-clip", base.validation_clip);
  if (auto s = validate(o); !s) return Error{s.message()};
  return o;
}

Result<DatasetOptions> model_dataset_options(const ModelInfo& info, const Args& a) {
  if (a.has("--frames")) return Error{"flag --frames: f comes from the model; do not pass it"};
  DatasetOptions base;
  base.frames = info.frames;
  if (auto cfg = parse_json(info.training_config); cfg && cfg->is_object()) {
    // The window split depends on the stride, so a window-split model is evaluated at its own.
    // A file split holds out whole clips: the training stride only thinned or thickened the
    // training windows, and held-out clips are measured at the paper's Δ = 15 like every table.
    const Json* split = cfg->find("split");
    const bool file_split = split && split->is_string() && split->as_string() == "file";
    if (const Json* v = cfg->find("stride"); v && v->is_number() && !file_split) base.stride = static_cast<int>(v->as_number());
    if (const Json* v = cfg->find("split_seed"); v && v->is_number()) base.seed = static_cast<std::uint64_t>(v->as_number());
    if (const Json* v = cfg->find("split"); v && v->is_string()) base.split = v->as_string() == "file" ? SplitMode::kFile : SplitMode::kWindow;
    if (const Json* v = cfg->find("fps"); v && v->is_number()) base.fps = v->as_number();
    if (const Json* v = cfg->find("validation_clips"); v && v->is_number())
      base.validation_clips = static_cast<int>(v->as_number());
    if (const Json* v = cfg->find("test_clip"); v && v->is_string()) base.test_clip = v->as_string();
    if (const Json* v = cfg->find("validation_clip"); v && v->is_string()) base.validation_clip = v->as_string();
  }
  return dataset_options(a, base);
}

Result<std::vector<std::filesystem::path>> input_paths(const Args& a) {
  if (a.positionals().empty()) return Error{"no input: give one or more folders or .bvh files"};
  return std::vector<std::filesystem::path>(a.positionals().begin(), a.positionals().end());
}

int fail(const char* command, const std::string& message) {
  std::fprintf(stderr, "inbetween %s: %s\n", command, message.c_str());
  return 1;
}

const char* split_name(SplitMode s) { return s == SplitMode::kWindow ? "window" : "file"; }

Result<Method> method_flag(const Args& a, const char* flag, Method fallback) {
  const std::optional<std::string> text = a.get(flag);
  if (!text) return fallback;
  const std::optional<Method> m = parse_method(*text);
  if (!m || *m == Method::kGroundTruth)
    return Error{std::string("flag ") + flag + ": '" + *text + "' is not one of " + method_choices(false)};
  return *m;
}

}  // namespace inbetween::cli
