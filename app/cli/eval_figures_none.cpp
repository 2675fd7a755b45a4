// write_eval_figures when the CLI is built without render/: the tables are still written.
#ifndef INBETWEEN_HAVE_RENDER
#include <cstdio>

#include "app/cli/eval_figures.hpp"

namespace inbetween::cli {

Status write_eval_figures(const std::filesystem::path& dir, const Model&, const Evaluation&) {
  std::fprintf(stderr, "inbetween eval: built without render/, no figures written to %s\n", dir.string().c_str());
  return Status::ok();
}

}  // namespace inbetween::cli
#endif
