// Recipe names, defaults and JSON (see recipe.hpp).
#include "core/data/recipe.hpp"

#include <cmath>

namespace inbetween {

const char* loss_space_name(LossSpace s) {
  switch (s) {
    case LossSpace::kNormalized: return "normalized";
    case LossSpace::kFeatures: return "features";
    case LossSpace::kEq1: return "eq1";
  }
  return "?";
}

Result<LossSpace> parse_loss_space(const std::string& name) {
  for (LossSpace s : {LossSpace::kNormalized, LossSpace::kFeatures, LossSpace::kEq1})
    if (name == loss_space_name(s)) return s;
  return Error{"loss \"" + name + "\" is not one of normalized, features, eq1"};
}

Recipe Recipe::paper() { return Recipe{}; }

bool valid_time_warp(double speed) {
  return std::isfinite(speed) && speed >= 0.25 && speed <= 4 && std::abs(speed - 1) > 1e-9;
}

Recipe Recipe::generalizing() {
  Recipe r;
  r.residual = true;
  r.loss = LossSpace::kEq1;
  r.canonical_facing = true;
  r.mirror = true;
  r.weight_decay = 0.5;
  r.pin_root = true;
  return r;
}

Recipe weights_meaning(Recipe r) {
  r.time_warp.clear();
  r.pin_root = false;
  return r;
}

Json recipe_json(const Recipe& r) {
  Json j = Json::object();
  j.set("residual", r.residual);
  j.set("loss", loss_space_name(r.loss));
  j.set("canonical_facing", r.canonical_facing);
  j.set("mirror", r.mirror);
  j.set("weight_decay", r.weight_decay);
  // Only when set, so the files of models trained without it read as before.
  if (!r.time_warp.empty()) {
    Json speeds = Json::array();
    for (double s : r.time_warp) speeds.push_back(s);
    j.set("time_warp", speeds);
  }
  if (r.pin_root) j.set("pin_root", true);
  return j;
}

Result<Recipe> recipe_from_json(const Json& j, const std::string& where) {
  if (!j.is_object()) return Error{where + ": must be a JSON object"};
  Recipe r = Recipe::paper();
  for (auto [key, field] : {std::pair{"residual", &r.residual}, {"canonical_facing", &r.canonical_facing},
                            {"mirror", &r.mirror},
                            {"pin_root", &r.pin_root}}) {
    if (const Json* v = j.find(key)) {
      if (!v->is_bool()) return Error{where + ": \"" + key + "\" must be true or false"};
      *field = v->as_bool();
    }
  }
  if (const Json* v = j.find("loss")) {
    if (!v->is_string()) return Error{where + ": \"loss\" must be a string"};
    auto s = parse_loss_space(v->as_string());
    if (!s) return Error{where + ": " + s.message()};
    r.loss = *s;
  }
  if (const Json* v = j.find("weight_decay")) {
    if (!v->is_number() || !std::isfinite(v->as_number()) || v->as_number() < 0 || v->as_number() > 1e3)
      return Error{where + ": \"weight_decay\" must be a number in [0, 1000]"};
    r.weight_decay = v->as_number();
  }
  if (const Json* v = j.find("time_warp")) {
    if (!v->is_array()) return Error{where + ": \"time_warp\" must be an array of speed factors"};
    for (const Json& s : v->as_array()) {
      if (!s.is_number() || !valid_time_warp(s.as_number()))
        return Error{where + ": \"time_warp\" entries must be numbers in [0.25, 4], not 1"};
      r.time_warp.push_back(s.as_number());
    }
  }
  return r;
}

}  // namespace inbetween
