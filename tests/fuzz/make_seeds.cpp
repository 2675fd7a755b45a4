// Writes the fuzzers' seed corpora at run time (nothing from ../shared is committed):
//   make_seeds OUT_DIR DATA_ROOT   (DATA_ROOT holds cmu-aclstm/ and bvh-zoo/; may be missing)
// OUT_DIR/bvh:          every real clip cut to its first frames (valid), and its raw first 4 KiB
// OUT_DIR/safetensors:  small models as the tests build them (fp32 and fp16), a small dictionary
// OUT_DIR/json:         the shipped aliases file, model metadata values, a project
// OUT_DIR/project:      studio projects (posed keys, keys from a clip)
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "app/studio/state/project_file.hpp"
#include "core/motion/bvh.hpp"
#include "core/motion/kinematics.hpp"
#include "core/io/model_file.hpp"
#include "core/motion/profile.hpp"
#include "core/motion/rig_names.hpp"
#include "core/io/safetensors.hpp"
#include "core/motion/synthetic.hpp"

namespace fs = std::filesystem;
using namespace inbetween;

namespace {

constexpr int kSeedFrames = 4;             // frames kept of each real clip
constexpr std::size_t kRawHeadBytes = 4096;

void write_bytes(const fs::path& p, const std::string& bytes) {
  std::ofstream(p, std::ios::binary) << bytes;
}

std::string file_head(const fs::path& p, std::size_t n) {
  std::ifstream in(p, std::ios::binary);
  std::string s(n, '\0');
  in.read(s.data(), static_cast<std::streamsize>(n));
  s.resize(static_cast<std::size_t>(in.gcount()));
  return s;
}

Model small_model(DType) {
  const Skeleton s = synthetic_skeleton();
  ModelInfo info;
  info.style = "seed";
  info.frames = 12;
  info.profile = *profile_from_skeleton(s, cmu_aclstm_22_names().joint_names, "cmu-aclstm-22");
  info.normalizer.mean = Eigen::RowVectorXf::Zero(66);
  info.normalizer.std = Eigen::RowVectorXf::Constant(66, 10.0f);
  info.artn_plus_index = 9;
  Model m{info, nn::Artn<float>(nn::ArtnShape{66, 8, 8, 8, 8})};
  m.net.init(7);
  return m;
}

int seed_bvh(const fs::path& out, const fs::path& data_root) {
  int n = 0;
  const Clip synthetic = [] {
    Clip c = synthetic_clip(kSeedFrames);
    return c;
  }();
  write_bytes(out / "synthetic.bvh", format_bvh(synthetic));
  ++n;
  std::error_code ec;
  for (const char* sub : {"cmu-aclstm/martial", "cmu-aclstm/indian", "bvh-zoo"}) {
    const fs::path dir = data_root / sub;
    if (!fs::is_directory(dir, ec)) continue;
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".bvh") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) {
      const std::string stem = std::string(sub == std::string("bvh-zoo") ? "zoo-" : "cmu-") + f.stem().string();
      write_bytes(out / (stem + ".head.bvh"), file_head(f, kRawHeadBytes));
      ++n;
      auto clip = read_bvh(f);
      if (!clip) continue;
      Clip cut = *clip;
      cut.channels = clip->channels.topRows(std::min<Eigen::Index>(kSeedFrames, clip->channels.rows()));
      write_bytes(out / (stem + ".cut.bvh"), format_bvh(cut));
      ++n;
    }
  }
  return n;
}

int seed_safetensors(const fs::path& out, std::vector<std::string>& metadata_values) {
  int n = 0;
  for (DType dtype : {DType::kF32, DType::kF16}) {
    auto dict = model_to_tensors(small_model(dtype), dtype);
    if (!dict) continue;
    for (const auto& [key, value] : dict->metadata) metadata_values.push_back(value);
    auto bytes = encode_safetensors(*dict);
    if (!bytes) continue;
    write_bytes(out / (std::string("model-") + std::string(dtype_name(dtype)) + ".safetensors"),
                std::string(bytes->begin(), bytes->end()));
    ++n;
  }
  TensorDict tiny;
  tiny.metadata["note"] = "seed";
  (void)put_float_tensor(tiny, "w", {2, 3}, std::vector<float>{1, 2, 3, 4, 5, 6});
  (void)put_float_tensor(tiny, "h", {3}, std::vector<float>{1, -0.5f, 65504}, DType::kF16);
  if (auto bytes = encode_safetensors(tiny)) {
    write_bytes(out / "tiny.safetensors", std::string(bytes->begin(), bytes->end()));
    ++n;
  }
  return n;
}

std::vector<std::string> projects() {
  studio::Project posed;
  posed.model = "assets/models/martial-30.safetensors";
  const Clip clip = synthetic_clip(40);
  const JointPositions p = forward_kinematics(clip);
  posed.keys.first = p.row(0).head(66);
  posed.keys.last = p.row(29).head(66);
  posed.keys.root_velocity = Eigen::Vector3f(0.1f, 0.0f, 0.2f);
  posed.keys.frames = 30;
  studio::Project from_clip = posed;
  from_clip.clips = {"../shared/data/cmu-aclstm/martial/03.bvh", "clip two.bvh"};
  from_clip.keys.clip = 1;
  from_clip.keys.start = 200;
  from_clip.keys.end = 229;
  from_clip.keys.edited = true;
  from_clip.view.layout = studio::Layout::kOverlay;
  from_clip.view.camera_set = true;
  return {write_json_pretty(studio::project_to_json(posed)), write_json(studio::project_to_json(from_clip))};
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: make_seeds OUT_DIR DATA_ROOT\n");
    return 2;
  }
  const fs::path out = argv[1], data_root = argv[2];
  for (const char* d : {"bvh", "safetensors", "json", "project"}) fs::create_directories(out / d);
  std::vector<std::string> metadata;
  const int bvh = seed_bvh(out / "bvh", data_root);
  const int st = seed_safetensors(out / "safetensors", metadata);
  const auto proj = projects();
  for (size_t i = 0; i < proj.size(); ++i) {
    write_bytes(out / "project" / ("project-" + std::to_string(i) + ".json"), proj[i]);
    write_bytes(out / "json" / ("project-" + std::to_string(i) + ".json"), proj[i]);
  }
  for (size_t i = 0; i < metadata.size(); ++i)
    write_bytes(out / "json" / ("metadata-" + std::to_string(i) + ".json"), metadata[i]);
  const fs::path aliases = fs::path(INBETWEEN_SOURCE_DIR) / "assets/profiles/cmu-aclstm-22.aliases.json";
  write_bytes(out / "json" / "aliases.json", file_head(aliases, 1 << 20));
  std::printf("seeds: %d bvh, %d safetensors, %zu json, %zu project in %s\n", bvh, st,
              metadata.size() + proj.size() + 1, proj.size(), out.c_str());
  return 0;
}
