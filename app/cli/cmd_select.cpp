// `inbetween select --model M DIR...`: ARTN+ Algorithm 1 on the model's training windows
// (same split options as training), writing the index into the model file.
#include <cstdio>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "app/cli/rig_input.hpp"
#include "core/artn_plus.hpp"

namespace inbetween::cli {

int cmd_select(const Argv& argv) {
  FlagSet set("inbetween select",
              "usage: inbetween select --model MODEL.safetensors DIR_OR_BVH... [--split window|file] [--seed S]\n"
              "                        [--stride N] [--threads N] [--pin-root on|off]\n\n"
              "Runs ARTN+'s Algorithm 1 (paper §4): for every trans in [f/2, f] combines ARTN's frames\n"
              "1 … trans with linear interpolation to x_f, averages Eq. 1 (normalized features) over the\n"
              "training windows, and stores the best trans as the model's ARTN+ index. f, and unless\n"
              "given the split, its seed, stride and fps, come from the model's training config.\n"
              "--pin-root first sets whether ARTN's root path is bent to end at x_f's root (recipe\n"
              "field pin_root), so the index is chosen for the motion the model will generate.");
  std::string model;
  int threads = 1;
  bool pin_root = false;
  std::vector<std::string> inputs;
  set.text("--model", model, "M.safetensors", "the model whose index is chosen (rewritten in place)");
  set.whole("--threads", threads, 1, 256, "threads for ARTN over the training windows");
  set.on_off("--pin-root", pin_root, "bend ARTN's root path to end at x_f's root")->default_str("the model's");
  const DatasetFlags dataset(set, DatasetOptions{});
  const RigFlags rig(set);
  set.positionals("DIR_OR_BVH", inputs, "the model's training clips (folders or .bvh files)");
  if (auto exit = parse_flags(set, argv, "select")) return *exit;
  if (model.empty()) return usage_error("select", "--model is required");
  auto m = load_model(model);
  if (!m) return fail("select", m.message());
  // The model's training split and stride unless overridden: the windows `train` chose the index on.
  auto o = dataset.of_model(m->info, /*as_trained=*/true);
  if (!o) return usage_error("select", o.message());
  auto paths = input_paths(inputs);
  if (!paths) return usage_error("select", paths.message());
  auto clips = read_rig_inputs(*paths, m->info.profile, rig);
  if (!clips) return fail("select", clips.message());
  const Dataset d = make_dataset(std::move(*clips), *o);
  auto sel = select_and_store_index(model, d, threads,
                                    [](const std::string& s) { std::printf("%s\n", s.c_str()); },
                                    set.given("--pin-root") ? std::optional<bool>(pin_root) : std::nullopt);
  if (!sel) return fail("select", sel.message());
  return 0;
}

}  // namespace inbetween::cli
