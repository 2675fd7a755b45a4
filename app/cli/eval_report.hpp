// Formatting an Evaluation (INTER, HERMITE, ARTN, ARTN+): Markdown tables beside the paper's
// numbers, JSON, CSV files and (with render/) the figures. Not for: computing errors
// (core/data/evaluation.hpp).
#pragma once

#include <filesystem>
#include <string>

#include "app/cli/paper_numbers.hpp"
#include "core/data/evaluation.hpp"
#include "core/io/json.hpp"

namespace inbetween::cli {

std::string eval_markdown(const Model& m, const Evaluation& ev, const std::string& split, const PaperRow* paper);
Json eval_json(const std::string& model_path, const Model& m, const Evaluation& ev, const std::string& split,
               const PaperRow* paper);
// OUTDIR/tables.md, table2.csv, table3.csv, animations.csv (+ figures when render/ is built).
Status write_eval_report(const std::filesystem::path& dir, const Model& m, const Evaluation& ev,
                         const std::string& split, const PaperRow* paper);

}  // namespace inbetween::cli
