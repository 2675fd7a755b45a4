// What a model file says about where its weights came from, in words for the Inspector's model
// info and Help > About. Reads ModelInfo only (core/io/model_file.hpp). Not for: loading models.
#pragma once
#include <string>

#include "core/io/model_file.hpp"

namespace inbetween::studio {

// The file the training started from (training_config's "init_from"), "" when it started from
// random weights or the configuration does not say.
std::string fine_tuned_from(const ModelInfo& m);

// "50 epochs (weights of epoch 45)"; "fine-tuned from X.safetensors for 12 epochs (weights of
// epoch 9)"; "the weights of X.safetensors (fine-tuning kept its starting weights)" (a
// fine-tuned model whose start stayed best); "untrained (0 epochs)".
std::string weights_origin(const ModelInfo& m);

}  // namespace inbetween::studio
