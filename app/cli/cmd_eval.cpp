// `inbetween eval --model M DIR...`: Tables 2 and 3 of the paper for INTER, ARTN and ARTN+ on the
// model's test split (or every window with --all), in every named space, beside the paper's
// numbers; --report writes Markdown, CSV (one row per animation) and the figures.
#include <cstdio>
#include <fstream>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "app/cli/rig_input.hpp"
#include "app/cli/eval_report.hpp"
#include "app/cli/paper_numbers.hpp"
#include "core/data/evaluation.hpp"
#include "core/io/json.hpp"

namespace inbetween::cli {

namespace {

const char* kHelp =
    "usage: inbetween eval --model MODEL.safetensors DIR_OR_BVH... [--split window|file] [--seed S]\n"
    "                      [--on test|validation] [--all] [--length F] [--feet clean|default|none] [--report OUTDIR]\n"
    "                      [--json] [--key-velocity none|clip [--key-velocity-window S]]\n\n"
    "Evaluates INTER, HERMITE, ARTN and ARTN+ (the model's index) on the test windows of the\n"
    "model's own split: frames, split mode, seed and held-out clips come from the model's training\n"
    "configuration (and the stride, for a window split; a file split's held-out clips are measured\n"
    "at stride 15), so the numbers match the README; --split/--seed/--stride/--test-clip override\n"
    "them. --all uses every window of the given clips (for clips the model never saw). --on\n"
    "validation evaluates the model's validation clip instead of its test clip. Prints Table 2\n"
    "(average Eq. 1 error over whole transitions) and Table 3 (frames index … f, still divided by f as Eq. 1) in unnormalized\n"
    "features (cm, the headline), global positions (cm) and normalized features, with the paper's\n"
    "numbers beside. --report OUTDIR writes tables.md, table2.csv, table3.csv, animations.csv and,\n"
    "when built with render/, the figures boxplot.png and curves.png.\n"
    "--feet clean runs every method's motion through the foot-contact clean-up (docs/metrics.md\n"
    "\"Foot clean-up\", the full hold) before every error and motion-quality measure; --feet default\n"
    "with what the studio and export apply to each method by default (foot_cleanup_default); the\n"
    "default none measures the methods as they are (the paper's tables).\n"
    "--key-velocity clip gives every method the clip's velocity at both keys (its frames just outside\n"
    "each window; core/key_velocity.hpp) as the studio, generate and export do; the default none is\n"
    "the paper's keys. --key-velocity-window S: one correction window for every method, in seconds.\n"
    "--json prints {command, model, style, frames, index, split, feet, key_velocity, animations,\n"
    "table2: {<space>: {inter, hermite, artn, artnplus}}, table3: {...}, mpjpe_cm: {...}, paper: {...}}.";

}  // namespace

int cmd_eval(const Argv& argv) {
  FlagSet set("inbetween eval", kHelp);
  std::string model_path, on = "test", report;
  bool all = false, json = false;
  std::vector<std::string> inputs;
  set.text("--model", model_path, "M.safetensors", "the model to evaluate");
  const DatasetFlags dataset(set, DatasetOptions{});
  const RigFlags rig(set);
  const HandoverFlag handover(set);
  set.choice("--on", on, {"test", "validation"}, "which held-out clip of the model's split");
  set.toggle("--all", all, "every window of the given clips instead of the model's split");
  set.text("--report", report, "OUTDIR", "write tables.md, the CSVs and the figures there");
  set.toggle("--json", json, "print one JSON object");
  std::string feet = "none";
  set.choice("--feet", feet, {"clean", "default", "none"},
             "clean: the foot-contact clean-up on every method before measuring; default: each method's default one");
  int length = 0;
  set.whole("--length", length, 3, 100000,
            "a variable-length model: evaluate transitions of this many frames (any in its range)")
      ->default_str("the model's f (its longest)");
  EvaluationOptions eval_options;
  std::string key_velocity = "none";
  declare_key_velocity(set, key_velocity);
  set.real("--key-velocity-window", eval_options.key_velocity_window_s, 0.01, 100,
           "with --key-velocity clip: the correction's window for every method, seconds")
      ->default_str("0.25 (kKeyVelocityWindowS)");
  set.positionals("DIR_OR_BVH", inputs, "the clips (folders or .bvh files)");
  if (auto exit = parse_flags(set, argv, "eval")) return *exit;
  if (model_path.empty()) return usage_error("eval", "--model is required");
  eval_options.key_velocity = key_velocity == "clip";
  if (set.given("--key-velocity-window") && !eval_options.key_velocity)
    return usage_error("eval", "flag --key-velocity-window needs --key-velocity clip");
  auto model = load_model(model_path);
  if (!model) return fail("eval", model.message());
  handover.apply(*model);
  auto paths = input_paths(inputs);
  if (!paths) return usage_error("eval", paths.message());

  // The model's own dataset options, then overrides.
  auto options = dataset.of_model(model->info);
  if (!options) return usage_error("eval", options.message());
  if (set.given("--length")) {
    if (!covers_length(model->info, length))
      return usage_error("eval", "flag --length: " + std::to_string(length) + " frames is outside the lengths the model covers, [" +
                                     std::to_string(shortest_frames(model->info)) + ", " + std::to_string(model->info.frames) + "]");
    options->frames = length;
  }
  // Naming the clip to evaluate (--test-clip with --on test, --validation-clip with --on
  // validation) is the whole split the user wants: the model's other named clip need not be among
  // the inputs (a user's own clips with a model whose recipe names the training data's).
  if (on == "test" && set.given("--test-clip") && !set.given("--validation-clip"))
    options->validation_clip.clear(), options->validation_clips = 0;
  if (on == "validation" && set.given("--validation-clip") && !set.given("--test-clip")) options->test_clip.clear();
  const DatasetOptions o = *options;

  auto clips = read_rig_inputs(*paths, model->info.profile, rig);
  if (!clips) return fail("eval", clips.message());
  // --all uses every window of the clips given: the model's named held-out clips need not be among them.
  if (!all)
    if (auto s = check_named_clips(*clips, o); !s) return fail("eval", s.message());
  const Dataset d = make_dataset(std::move(*clips), o);
  if (on == "validation" && d.validation.empty())
    return fail("eval", "--on validation: the model's split has no validation clip (trained with --validation-clips 0)");
  const std::vector<Window> windows =
      all ? all_windows(d.clips, o.frames, o.stride) : on == "test" ? d.test : d.validation;
  if (windows.empty()) return fail("eval", "no " + on + " windows of " + std::to_string(o.frames) + " frames in these clips");
  eval_options.clean_feet = feet != "none";
  eval_options.feet_by_method = feet == "default";
  const Evaluation ev = evaluate(*model, d, windows, eval_options);
  std::string split = all ? "all" : split_name(o.split);
  if (!all && o.split == SplitMode::kFile) {
    split += ", " + on + " clip";
    for (const auto& n : clip_names(d, windows)) split += " " + n;
  }
  if (!all && o.split == SplitMode::kTake)
    split += ", " + on + " takes (" + std::to_string(clip_names(d, windows).size()) + " clips)";
  if (eval_options.key_velocity) split += "; every method given the clip's velocity at the keys";
  const PaperRow* paper = paper_row(model->info.style, model->info.frames);

  if (!report.empty()) {
    auto s = write_eval_report(report, *model, ev, split, paper);
    if (!s) return fail("eval", s.message());
  }
  if (json) {
    std::printf("%s\n", write_json(eval_json(model_path, *model, ev, split, paper)).c_str());
    return 0;
  }
  std::fputs(eval_markdown(*model, ev, split, paper).c_str(), stdout);
  if (!report.empty()) std::printf("\nreport written to %s\n", report.c_str());
  return 0;
}

}  // namespace inbetween::cli
