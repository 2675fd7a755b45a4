// The `inbetween` subcommands. Each takes the arguments after its name, prints results on
// stdout and errors on stderr, and returns the process exit code (0 = success, 1 = a file or
// data error, 2 = a wrong or missing flag).
#pragma once

#include <string>
#include <vector>

namespace inbetween::cli {

using Argv = std::vector<std::string>;

int cmd_dataset(const Argv& args);   // Table-1 counts (cmd_dataset.cpp)
int cmd_baseline(const Argv& args);  // INTER's Eq. 1 error (cmd_baseline.cpp)
int cmd_demo(const Argv& args);      // quick-start demo (cmd_demo.cpp)
int cmd_render(const Argv& args);    // PNG output through OSMesa (cmd_render.cpp)
int cmd_train(const Argv& args);     // ARTN training (cmd_train.cpp)
// `dataset --export`: train's flags, the training data written out (cmd_train.cpp)
int cmd_dataset_export(const Argv& args);
int cmd_select(const Argv& args);    // ARTN+ Algorithm 1 (cmd_select.cpp)
int cmd_generate(const Argv& args);  // one transition to CSV (cmd_generate.cpp)
int cmd_eval(const Argv& args);      // Tables 2, 3 and figures (cmd_eval.cpp)
int cmd_convert(const Argv& args);   // fp16/fp32 model files with a drift check (cmd_convert.cpp)
int cmd_export(const Argv& args);    // a transition as BVH on the clip's skeleton (cmd_export.cpp)
int cmd_info(const Argv& args);      // what a BVH file holds and how it maps (cmd_info.cpp)

}  // namespace inbetween::cli
