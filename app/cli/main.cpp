// `inbetween`: the command-line tool (no window system). Dispatches to one subcommand.
// Not for: what each command does (cmd_*.cpp).
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "app/cli/commands.hpp"

namespace {

struct Command {
  const char* name;
  int (*run)(const inbetween::cli::Argv&);
  const char* summary;
};

const Command kCommands[] = {
    {"demo", inbetween::cli::cmd_demo, "quick-start demo: dataset counts and INTER error on the real data"},
    {"dataset", inbetween::cli::cmd_dataset, "Table-1 counts: windows, split, augmentation"},
    {"baseline", inbetween::cli::cmd_baseline, "INTER's average Eq. 1 error over all windows, in every space"},
    {"train", inbetween::cli::cmd_train, "train an ARTN model (checkpoints, --resume, CSV log)"},
    {"select", inbetween::cli::cmd_select, "ARTN+ Algorithm 1: choose the switch index on the training set"},
    {"eval", inbetween::cli::cmd_eval, "Tables 2 and 3 (INTER, ARTN, ARTN+) beside the paper's, reports and figures"},
    {"convert", inbetween::cli::cmd_convert, "rewrite a model with fp16/fp32 weights after measuring the fp16 drift"},
    {"info", inbetween::cli::cmd_info, "what a BVH file holds: joints, channels, rate, units, up axis, mapping"},
    {"export", inbetween::cli::cmd_export, "a transition as BVH motion on the clip's own skeleton, alone or spliced"},
    {"generate", inbetween::cli::cmd_generate, "one transition (INTER, ARTN or ARTN+) from a clip to CSV"},
#ifdef INBETWEEN_HAVE_RENDER
    {"render", inbetween::cli::cmd_render, "write PNGs offscreen: pose, film strip, side-by-side panel, MP4"},
#endif
};

void print_usage(std::FILE* to) {
  std::fprintf(to,
               "inbetween %s: short-term inbetweening of 3D human motion (INTER, ARTN, ARTN+)\n\n"
               "usage: inbetween <command> [options]   (inbetween <command> --help for its options)\n\n"
               "commands:\n",
               INBETWEEN_VERSION);
  for (const auto& c : kCommands) std::fprintf(to, "  %-10s %s\n", c.name, c.summary);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(stderr);
    return 2;
  }
  const std::string name = argv[1];
  if (name == "--help" || name == "-h" || name == "help") {
    print_usage(stdout);
    return 0;
  }
  if (name == "--version") {
    std::printf("inbetween %s\n", INBETWEEN_VERSION);
    return 0;
  }
  inbetween::cli::Argv args(argv + 2, argv + argc);
  for (const auto& c : kCommands)
    if (name == c.name) return c.run(args);
  std::fprintf(stderr, "inbetween: unknown command '%s'\n\n", name.c_str());
  print_usage(stderr);
  return 2;
}
