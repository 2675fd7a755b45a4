// `inbetween select --model M DIR...`: ARTN+ Algorithm 1 on the model's training windows
// (same split options as training), writing the index into the model file.
#include <cstdio>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "core/artn_plus.hpp"

namespace inbetween::cli {

int cmd_select(const Argv& argv) {
  std::set<std::string> flags = kDatasetFlags;
  flags.insert({"--model", "--threads"});
  auto parsed = Args::parse(argv, flags, {"--help"});
  if (!parsed) return fail("select", parsed.message());
  const Args& a = *parsed;
  if (a.has("--help")) {
    std::puts("usage: inbetween select --model MODEL.safetensors DIR_OR_BVH... [--split window|file] [--seed S]\n"
              "                        [--stride N] [--threads N]\n\n"
              "Runs ARTN+'s Algorithm 1 (paper §4): for every trans in [f/2, f] combines ARTN's frames\n"
              "1 … trans with linear interpolation to x_f, averages Eq. 1 (normalized features) over the\n"
              "training windows, and stores the best trans as the model's ARTN+ index. f, and unless\n"
              "given the split, its seed, stride and fps, come from the model's training config.");
    return 0;
  }
  if (!a.get("--model")) return fail("select", "--model is required");
  auto m = load_model(*a.get("--model"));
  if (!m) return fail("select", m.message());
  auto o = model_dataset_options(m->info, a);  // the model's training split unless overridden
  if (!o) return fail("select", o.message());
  auto threads = a.get_int("--threads", 1, 1, 256);
  if (!threads) return fail("select", threads.message());
  auto paths = input_paths(a);
  if (!paths) return fail("select", paths.message());
  auto clips = load_clips(*paths, m->info.profile);
  if (!clips) return fail("select", clips.message());
  const Dataset d = make_dataset(std::move(*clips), *o);
  auto sel = select_and_store_index(*a.get("--model"), d, static_cast<int>(*threads),
                                    [](const std::string& s) { std::printf("%s\n", s.c_str()); });
  if (!sel) return fail("select", sel.message());
  return 0;
}

}  // namespace inbetween::cli
