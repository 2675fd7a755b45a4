// Model file <-> Model (see model_file.hpp). Metadata values are strings (safetensors rule);
// structured fields are JSON strings.
#include "core/io/model_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/io/json.hpp"

namespace inbetween {

const char* library_version() { return INBETWEEN_VERSION; }

namespace {

std::string hex64(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

Json shape_json(const nn::ArtnShape& s) {
  Json j = Json::object();
  j.set("feature_dim", s.feature_dim);
  j.set("hidden", s.hidden);
  j.set("encoder", s.encoder);
  j.set("dec1", s.dec1);
  j.set("dec2", s.dec2);
  if (s.tta > 0) j.set("tta", s.tta);  // absent: the fixed-length network of older files
  return j;
}


// Metadata field readers: errors name the file and the field.
struct MetaReader {
  const TensorDict& d;
  const std::string& source;
  Result<std::string> str(const std::string& key) const {
    auto it = d.metadata.find(key);
    if (it == d.metadata.end()) return Error{source + ": metadata field \"" + key + "\" is missing"};
    return it->second;
  }
  Result<double> number(const std::string& key, double lo, double hi) const {
    auto s = str(key);
    if (!s) return s.error();
    char* end = nullptr;
    double v = std::strtod(s->c_str(), &end);
    if (s->empty() || *end != '\0' || !std::isfinite(v) || v < lo || v > hi)
      return Error{source + ": metadata field \"" + key + "\" = \"" + *s + "\" is not a number in range"};
    return v;
  }
  Result<Json> json(const std::string& key) const {
    auto s = str(key);
    if (!s) return s.error();
    auto j = parse_json(*s);
    if (!j) return Error{source + ": metadata field \"" + key + "\": " + j.message()};
    return j;
  }
};

Result<int> json_int(const Json& j, const char* key, const std::string& where) {
  const Json* v = j.find(key);
  if (!v || !v->is_number() || v->as_number() != std::floor(v->as_number()) || v->as_number() < 1 ||
      v->as_number() > 1e6)
    return Error{where + ": \"" + key + "\" must be a positive whole number"};
  return static_cast<int>(v->as_number());
}

}  // namespace

Json profile_json(const JointProfile& p) {
  Json names = Json::array(), parents = Json::array();
  for (const auto& n : p.joint_names) names.push_back(n);
  for (int q : p.parents) parents.push_back(q);
  Json j = Json::object();
  j.set("name", p.name);
  j.set("joints", names);
  j.set("parents", parents);
  return j;
}

Status validate(const ModelInfo& info, const nn::ArtnShape& shape, const std::string& source) {
  const JointProfile& p = info.profile;
  const int J = p.joint_count();
  if (J < 1) return Error{source + ": profile has no joints"};
  if (static_cast<int>(p.parents.size()) != J || p.rest_offsets_cm.rows() != J)
    return Error{source + ": profile " + p.name + " has inconsistent joint, parent and offset counts"};
  for (int k = 0; k < J; ++k)
    if ((k == 0 && p.parents[k] != -1) || (k > 0 && (p.parents[k] < 0 || p.parents[k] >= k)))
      return Error{source + ": profile joint " + p.joint_names[k] + " has an invalid parent"};
  if (shape.feature_dim != 3 * J)
    return Error{source + ": feature_dim " + std::to_string(shape.feature_dim) + " is not 3 × " + std::to_string(J) +
                 " joints"};
  if (info.normalizer.mean.size() != shape.feature_dim || info.normalizer.std.size() != shape.feature_dim)
    return Error{source + ": normalizer size differs from feature_dim"};
  if ((info.normalizer.std.array() <= 0).any() || !info.normalizer.mean.allFinite() || !info.normalizer.std.allFinite())
    return Error{source + ": normalizer has a non-positive or non-finite σ or μ"};
  if (info.frames < 3) return Error{source + ": frames must be at least 3"};
  if (!(info.fps > 0)) return Error{source + ": fps must be positive"};
  if (info.artn_plus_index != 0 && (info.artn_plus_index < info.frames / 2 || info.artn_plus_index > info.frames))
    return Error{source + ": artn_plus_index " + std::to_string(info.artn_plus_index) + " is outside [f/2, f]"};
  if (info.min_frames != 0 && (info.min_frames < 3 || info.min_frames > info.frames))
    return Error{source + ": min_frames " + std::to_string(info.min_frames) + " is outside [3, frames]"};
  if (info.min_frames != 0 && shape.tta < info.frames - 1)
    return Error{source + ": a variable-length model (min_frames " + std::to_string(info.min_frames) +
                 ") needs a time-to-arrival table of at least frames − 1 = " + std::to_string(info.frames - 1) + " rows"};
  int previous = 0;
  for (auto [f, index] : info.artn_plus_indices) {
    if (f <= previous || f < shortest_frames(info) || f > info.frames || index < f / 2 || index > f)
      return Error{source + ": artn_plus_indices entry (" + std::to_string(f) + ", " + std::to_string(index) +
                   ") is out of order, outside the model's lengths or outside [f/2, f]"};
    previous = f;
  }
  return Status::ok();
}

int artn_plus_index_for(const ModelInfo& i, int f) {
  const auto& table = i.artn_plus_indices;
  if (table.empty()) return f == i.frames || i.artn_plus_index == 0 ? i.artn_plus_index
                                                                     : std::clamp(static_cast<int>(std::lround(1 + (i.artn_plus_index - 1.0) * (f - 1) / (i.frames - 1.0))), f / 2, f);
  auto fraction = [](std::pair<int, int> e) { return (e.second - 1.0) / (e.first - 1.0); };
  double share = fraction(table.front());
  if (f >= table.back().first) share = fraction(table.back());
  for (size_t k = 0; k + 1 < table.size(); ++k)
    if (f >= table[k].first && f <= table[k + 1].first) {
      if (f == table[k].first) return table[k].second;
      if (f == table[k + 1].first) return table[k + 1].second;
      const double a = (f - table[k].first) / static_cast<double>(table[k + 1].first - table[k].first);
      share = (1 - a) * fraction(table[k]) + a * fraction(table[k + 1]);
    }
  if (table.size() == 1 && f == table.front().first) return table.front().second;
  return std::clamp(static_cast<int>(std::lround(1 + share * (f - 1))), f / 2, f);
}

Result<TensorDict> model_to_tensors(const Model& m, DType weights_dtype) {
  if (auto s = validate(m.info, m.net.shape(), "model"); !s) return Error{s.message()};
  TensorDict d;
  for (const auto& t : m.net.params().tensors()) {
    auto s = put_float_tensor(d, t.name, t.shape, std::span<const float>(m.net.params().data() + t.offset, t.numel),
                              weights_dtype);
    if (!s) return Error{s.message()};
  }
  const ModelInfo& i = m.info;
  const auto D = static_cast<std::int64_t>(m.net.shape().feature_dim);
  const auto J = static_cast<std::int64_t>(i.profile.joint_count());
  Status s = put_float_tensor(d, "norm.mean", {D}, std::span<const float>(i.normalizer.mean.data(), D));
  if (s) s = put_float_tensor(d, "norm.std", {D}, std::span<const float>(i.normalizer.std.data(), D));
  if (s) s = put_float_tensor(d, "profile.rest_offsets_cm", {J, 3}, std::span<const float>(i.profile.rest_offsets_cm.data(), 3 * J));
  if (!s) return Error{s.message()};
  auto& md = d.metadata;
  md["format"] = kModelFormat;
  md["style"] = i.style;
  md["frames"] = std::to_string(i.frames);
  md["fps"] = write_json(Json(i.fps));
  md["artn_plus_index"] = std::to_string(i.artn_plus_index);
  md["epochs"] = std::to_string(i.epochs);
  md["best_epoch"] = std::to_string(i.best_epoch);
  md["val_loss"] = write_json(Json(i.val_loss));
  md["optimizer"] = i.optimizer;
  md["training_command"] = i.training_command;
  md["training_config"] = i.training_config.empty() ? "{}" : i.training_config;
  md["recipe"] = write_json(recipe_json(i.recipe));
  md["data_fingerprint"] = hex64(i.data_fingerprint);
  md["code_version"] = i.code_version;
  md["shape"] = write_json(shape_json(m.net.shape()));
  md["profile"] = write_json(profile_json(i.profile));
  md["weights_dtype"] = std::string(dtype_name(weights_dtype));
  // Fields of the general model, written only when set so older files are unchanged.
  if (i.min_frames > 0) md["min_frames"] = std::to_string(i.min_frames);
  if (!i.artn_plus_indices.empty()) {
    Json table = Json::object();
    for (auto [f, index] : i.artn_plus_indices) table.set(std::to_string(f), index);
    md["artn_plus_indices"] = write_json(table);
  }
  if (i.artn_plus_blend > 0) md["artn_plus_blend"] = write_json(Json(i.artn_plus_blend));
  if (!i.training_data.empty()) md["training_data"] = i.training_data;
  if (!i.licence.empty()) md["licence"] = i.licence;
  return d;
}

Result<Model> model_from_tensors(const TensorDict& d, const std::string& source, ModelPart part) {
  MetaReader r{d, source};
  auto format = r.str("format");
  if (!format) return format.error();
  if (*format != kModelFormat)
    return Error{source + ": format \"" + *format + "\" is not " + kModelFormat};
  nn::ArtnShape net_shape;
  ModelInfo info;
  auto shape = r.json("shape");
  if (!shape) return shape.error();
  const std::string shape_where = source + ": metadata field \"shape\"";
  for (auto [key, field] : {std::pair{"feature_dim", &net_shape.feature_dim}, {"hidden", &net_shape.hidden},
                            {"encoder", &net_shape.encoder}, {"dec1", &net_shape.dec1}, {"dec2", &net_shape.dec2}}) {
    auto v = json_int(*shape, key, shape_where);
    if (!v) return v.error();
    *field = *v;
  }
  if (shape->find("tta")) {
    auto v = json_int(*shape, "tta", shape_where);
    if (!v) return v.error();
    net_shape.tta = *v;
  }
  auto profile = r.json("profile");
  if (!profile) return profile.error();
  const Json* names = profile->find("joints");
  const Json* parents = profile->find("parents");
  const Json* pname = profile->find("name");
  if (!names || !names->is_array() || !parents || !parents->is_array() || !pname || !pname->is_string() ||
      names->as_array().size() != parents->as_array().size())
    return Error{source + ": metadata field \"profile\" needs name, joints and parents of equal length"};
  ModelInfo& i = info;
  i.profile.name = pname->as_string();
  for (size_t k = 0; k < names->as_array().size(); ++k) {
    const Json& n = names->as_array()[k];
    const Json& q = parents->as_array()[k];
    if (!n.is_string() || !q.is_number())
      return Error{source + ": metadata field \"profile\": joint " + std::to_string(k) + " is malformed"};
    i.profile.joint_names.push_back(n.as_string());
    i.profile.parents.push_back(static_cast<int>(q.as_number()));
  }
  const auto J = static_cast<std::int64_t>(i.profile.joint_count());
  const auto D = static_cast<std::int64_t>(net_shape.feature_dim);
  auto offsets = get_float_tensor(d, "profile.rest_offsets_cm", {J, 3});
  if (!offsets) return Error{source + ": " + offsets.message()};
  i.profile.rest_offsets_cm = Eigen::Map<const Eigen::Matrix<float, Eigen::Dynamic, 3, Eigen::RowMajor>>(offsets->data(), J, 3);
  auto mean = get_float_tensor(d, "norm.mean", {D});
  if (!mean) return Error{source + ": " + mean.message()};
  auto std_dev = get_float_tensor(d, "norm.std", {D});
  if (!std_dev) return Error{source + ": " + std_dev.message()};
  i.normalizer.mean = Eigen::Map<const Eigen::RowVectorXf>(mean->data(), D);
  i.normalizer.std = Eigen::Map<const Eigen::RowVectorXf>(std_dev->data(), D);

  auto style = r.str("style");
  auto frames = r.number("frames", 3, 1e6);
  auto fps = r.number("fps", 1e-6, 1e6);
  auto index = r.number("artn_plus_index", 0, 1e6);
  auto epochs = r.number("epochs", 0, 1e9);
  auto best = r.number("best_epoch", 0, 1e9);
  auto val = r.number("val_loss", 0, 1e30);
  auto fp = r.str("data_fingerprint");
  for (const Status& s : {style.status(), frames.status(), fps.status(), index.status(), epochs.status(),
                          best.status(), val.status(), fp.status()})
    if (!s) return Error{s.message()};
  i.style = *style;
  i.frames = static_cast<int>(*frames);
  i.fps = *fps;
  i.artn_plus_index = static_cast<int>(*index);
  i.epochs = static_cast<int>(*epochs);
  i.best_epoch = static_cast<int>(*best);
  i.val_loss = *val;
  i.data_fingerprint = std::strtoull(fp->c_str(), nullptr, 16);
  i.optimizer = r.str("optimizer").is_ok() ? *r.str("optimizer") : "";
  i.training_command = r.str("training_command").is_ok() ? *r.str("training_command") : "";
  i.training_config = r.str("training_config").is_ok() ? *r.str("training_config") : "{}";
  i.code_version = r.str("code_version").is_ok() ? *r.str("code_version") : "";
  if (d.metadata.count("recipe")) {
    auto recipe_field = r.json("recipe");
    if (!recipe_field) return recipe_field.error();
    auto recipe = recipe_from_json(*recipe_field, source + ": metadata field \"recipe\"");
    if (!recipe) return recipe.error();
    i.recipe = *recipe;
  }
  if (d.metadata.count("min_frames")) {
    auto v = r.number("min_frames", 3, 1e6);
    if (!v) return v.error();
    i.min_frames = static_cast<int>(*v);
  }
  if (d.metadata.count("artn_plus_indices")) {
    auto table = r.json("artn_plus_indices");
    if (!table) return table.error();
    const std::string where = source + ": metadata field \"artn_plus_indices\"";
    if (!table->is_object()) return Error{where + " is not an object of length: index"};
    for (const auto& [key, value] : table->as_object()) {
      char* end = nullptr;
      const long f = std::strtol(key.c_str(), &end, 10);
      if (key.empty() || *end != '\0' || f < 3 || f > 1000000 || !value.is_number() ||
          value.as_number() != std::floor(value.as_number()))
        return Error{where + ": entry \"" + key + "\" is not a length with a whole index"};
      i.artn_plus_indices.emplace_back(static_cast<int>(f), static_cast<int>(value.as_number()));
    }
    std::sort(i.artn_plus_indices.begin(), i.artn_plus_indices.end());
  }
  if (d.metadata.count("artn_plus_blend")) {
    auto v = r.number("artn_plus_blend", 0, 1);
    if (!v) return v.error();
    i.artn_plus_blend = *v;
  }
  i.training_data = r.str("training_data").is_ok() ? *r.str("training_data") : "";
  i.licence = r.str("licence").is_ok() ? *r.str("licence") : "";
  if (auto s = validate(i, net_shape, source); !s) return Error{s.message()};

  if (part == ModelPart::kInfoOnly) return Model{std::move(info), nn::Artn<float>(nn::ArtnShape{net_shape.feature_dim, 1, 1, 1, 1, 0})};
  Model m{std::move(info), nn::Artn<float>(net_shape)};
  for (const auto& t : m.net.params().tensors()) {
    auto values = get_float_tensor(d, t.name, t.shape);
    if (!values) return Error{source + ": " + values.message()};
    for (float v : *values)
      if (!std::isfinite(v)) return Error{source + ": tensor \"" + t.name + "\" holds a non-finite weight"};
    std::copy(values->begin(), values->end(), m.net.params().data() + t.offset);
  }
  return m;
}

Status save_model(const std::filesystem::path& path, const Model& m, DType weights_dtype) {
  auto d = model_to_tensors(m, weights_dtype);
  if (!d) return Error{path.string() + ": " + d.message()};
  return write_safetensors(path, *d);
}

Result<Model> load_model(const std::filesystem::path& path, ModelPart part) {
  auto d = read_safetensors(path);
  if (!d) return d.error();
  return model_from_tensors(*d, path.string(), part);
}

}  // namespace inbetween
