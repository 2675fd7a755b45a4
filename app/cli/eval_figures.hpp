// The paper's figures for an evaluation, written as PNG through render/ (OSMesa): box plots of
// the per-animation error (Figures 2, 3) and per-frame curves of 4 sampled animations with the
// ARTN+ index dashed (Figures 5, 6). Without render/ it writes nothing and says so.
#pragma once

#include <filesystem>

#include "core/data/evaluation.hpp"
#include "core/result.hpp"

namespace inbetween::cli {

Status write_eval_figures(const std::filesystem::path& dir, const Model& m, const Evaluation& ev);

}  // namespace inbetween::cli
