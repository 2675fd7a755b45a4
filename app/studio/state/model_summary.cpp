// Where a model's weights came from (see model_summary.hpp).
#include "app/studio/state/model_summary.hpp"

#include "core/io/json.hpp"

namespace inbetween::studio {

std::string fine_tuned_from(const ModelInfo& m) {
  if (m.training_config.empty()) return {};
  auto config = parse_json(m.training_config);
  if (!config || !config->is_object()) return {};
  const Json* from = config->find("init_from");
  return from && from->is_string() ? from->as_string() : std::string();
}

std::string weights_origin(const ModelInfo& m) {
  const std::string from = fine_tuned_from(m);
  const std::string epochs = std::to_string(m.epochs) + (m.epochs == 1 ? " epoch" : " epochs");
  const std::string best = " (weights of epoch " + std::to_string(m.best_epoch) + ")";
  if (!from.empty()) {
    // Epoch 0 is the starting point: the file it was fine-tuned from.
    if (m.epochs == 0) return "the weights of " + from + " (fine-tuning kept its starting weights)";
    if (m.best_epoch == 0)
      return "the weights of " + from + " (fine-tuning kept its starting weights: none of " + epochs +
             " improved the validation loss)";
    return "fine-tuned from " + from + " for " + epochs + best;
  }
  if (m.epochs == 0) return "untrained (0 epochs)";
  return epochs + best;
}

}  // namespace inbetween::studio
