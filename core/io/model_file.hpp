// The model file: one safetensors file per trained model, readable by PyTorch and other tools
// without our code. Holds the ARTN weights by their docs/artn.md names, μ and σ, the joint
// profile (names, parents, rest offsets), f, fps, the ARTN+ index, training configuration and
// recipe, epochs, data fingerprint and code version. Not for: checkpoints' optimizer state
// (core/train/checkpoint.hpp adds that on top).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "core/data/features.hpp"
#include "core/nn/artn.hpp"
#include "core/motion/profile.hpp"
#include "core/data/recipe.hpp"
#include "core/result.hpp"
#include "core/io/json.hpp"
#include "core/io/safetensors.hpp"

namespace inbetween {

inline constexpr const char* kModelFormat = "inbetween-artn/1";

// The version of the library that runs (INBETWEEN_VERSION when it was built), so a program that
// includes this header needs none of the library's compile definitions.
const char* library_version();

struct ModelInfo {
  std::string style;             // "martial", "indian", or what the trainer was told
  int frames = 30;               // f the model was trained for; a variable-length model: the longest
  // A variable-length model (time-to-arrival, ArtnShape::tta > 0): the shortest transition it was
  // trained on, in frames at `fps`; it generates every length in [min_frames, frames]. 0 = one
  // length, `frames` (metadata "min_frames", written only when set).
  int min_frames = 0;
  // Algorithm 1 per length for a variable-length model: (f, index) pairs sorted by f, each index
  // in [f/2, f] (metadata "artn_plus_indices"); artn_plus_index_for() reads it.
  std::vector<std::pair<int, int>> artn_plus_indices;
  // ARTN+'s hand-over from the network to the interpolation (transition.hpp artn_plus_from_artn):
  // the fraction of the frames after the index over which it blends in (smoothstep), chosen on the
  // validation windows by select_and_store_index; 0 = the paper's hard switch (metadata
  // "artn_plus_blend"; absent in older files, which keep the hard switch).
  double artn_plus_blend = 0;
  // What the weights were trained on and the licence that follows from it (metadata
  // "training_data", "licence"; empty = not recorded, e.g. older files).
  std::string training_data, licence;
  double fps = 120.0;            // frame rate of the training windows
  int artn_plus_index = 0;       // Algorithm 1's index, 1-based frame in [f/2, f]; 0 = not selected
  int epochs = 0;                // epochs trained so far
  int best_epoch = 0;            // epoch whose weights these are (best validation loss)
  double val_loss = 0;           // validation loss (normalized MSE) of these weights
  std::string optimizer;         // "adam" or "sgd"
  std::string training_command;  // the exact command line
  std::string training_config;   // JSON of every training option
  Recipe recipe;                 // how inputs are prepared and outputs read (metadata "recipe";
                                 // files without it are the paper's recipe)
  std::uint64_t data_fingerprint = 0;
  std::string code_version = library_version();
  JointProfile profile;
  Normalizer normalizer;
};

// The lengths a model generates without stretching time: [min_frames, frames], or frames alone.
inline int shortest_frames(const ModelInfo& i) { return i.min_frames > 0 ? i.min_frames : i.frames; }
inline bool covers_length(const ModelInfo& i, int f) { return f >= shortest_frames(i) && f <= i.frames; }
// ARTN+'s switch index for an f-frame transition: the fixed model's index; for a variable-length
// model the stored index of f, else the switch fraction (index − 1)/(f − 1) interpolated
// linearly between the nearest stored lengths (clamped at the ends) and rounded into [f/2, f].
// 0 when nothing was selected.
int artn_plus_index_for(const ModelInfo& i, int f);

struct Model {
  ModelInfo info;
  nn::Artn<float> net;  // shape and weights
};

// Checks the pieces agree (D = 3J, μ/σ sizes, index range, parents) before saving or after loading.
Status validate(const ModelInfo& info, const nn::ArtnShape& shape, const std::string& source);

// Everything of the model as a TensorDict (weights as `weights_dtype`: F32 or F16).
Result<TensorDict> model_to_tensors(const Model& m, DType weights_dtype = DType::kF32);
// What a reader needs: the whole model, or its ModelInfo alone (profile, rate, lengths, metadata;
// its weights neither read nor checked, the network a placeholder of width 1 that must not be
// run), for what runs without the network (INTER, HERMITE and SLERP on a clip: the profile maps
// the rig).
enum class ModelPart { kAll, kInfoOnly };
// {"name", "joints", "parents"} of a profile (its rest offsets are tensors of the model file).
Json profile_json(const JointProfile& p);

Result<Model> model_from_tensors(const TensorDict& d, const std::string& source, ModelPart part = ModelPart::kAll);

// Atomic write (temporary file, then rename); reading validates every tensor and field and names
// the file and the field in errors.
Status save_model(const std::filesystem::path& path, const Model& m, DType weights_dtype = DType::kF32);
Result<Model> load_model(const std::filesystem::path& path, ModelPart part = ModelPart::kAll);

}  // namespace inbetween
