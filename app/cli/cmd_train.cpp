// `inbetween train DIR...`: trains an ARTN model (the generalizing recipe, or the paper's with
// --paper), draws a progress bar, writes the best model, a CSV log and resumable checkpoints;
// Ctrl-C checkpoints and exits; then runs ARTN+'s Algorithm 1 (select_and_store_index) unless
// --no-select.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstdlib>

#include "app/cli/commands.hpp"
#include "app/cli/common.hpp"
#include "core/artn_plus.hpp"
#include "core/motion/body_frame.hpp"
#include "core/io/json.hpp"
#include "core/train/trainer.hpp"

namespace inbetween::cli {

namespace {

const char* kHelp =
    "usage: inbetween train DIR_OR_BVH... --out MODEL.safetensors [options]\n\n"
    "Trains ARTN (paper §3, §5) on windows of F frames: minibatches of 32, lr 0.0005, scheduled\n"
    "sampling p = 0.2. By default with the generalizing recipe (README \"Generalization\"): a file\n"
    "split with one validation clip (--split file --validation-clips 1), width 128, residual on\n"
    "INTER, the Eq. 1 loss, canonical facing, mirrored training windows, weight decay 0.5, early\n"
    "stop after 20 epochs without a better validation loss. --paper gives the paper's protocol\n"
    "instead: window split 90/10, ×4 rotations, width 512, normalized MSE, nothing else.\n"
    "Writes the model with the best validation loss to --out after every improving epoch, a CSV\n"
    "log (--log, default OUT.csv) and a checkpoint (--checkpoint, default OUT.ckpt) every\n"
    "--checkpoint-every epochs and on Ctrl-C. --resume continues exactly where it stopped.\n"
    "When training ends, Algorithm 1 chooses the ARTN+ index on the training windows.\n\n"
    "  --frames F            transition length f (default 30)\n"
    "  --stride N, --fps N, --split window|file, --seed S   dataset options as in `dataset`\n"
    "  --epochs N            (default 400, the paper's)\n"
    "  --batch N             (default 32)\n"
    "  --lr X                (default 0.0005)\n"
    "  --optimizer adam|sgd  (default adam)\n"
    "  --momentum X          SGD momentum (default 0)\n"
    "  --clip X              gradient-norm clip, 0 = off (default 5)\n"
    "  --teacher-p X         scheduled-sampling probability of the ground truth (default 0.2)\n"
    "  --patience N          stop after N epochs without a better validation loss (default 0 = off)\n"
    "  --threads N           (default 1)\n"
    "  --checkpoint-every N  (default 1)\n"
    "  --style NAME          stored in the model (default: the first input folder's name)\n"
    "  --hidden N            LSTM/encoder width (default 128; --paper: 512, the paper's)\n"
    "  --paper               the paper's protocol and recipe (each flag below still overrides)\n"
    "  --residual on|off     predict a residual on INTER's frames (default on)\n"
    "  --loss normalized|features|eq1   loss space (default eq1: Eq. 1 in cm)\n"
    "  --facing canonical|given         turn each transition to face +Z (default canonical)\n"
    "  --mirror on|off       also train on left/right mirrored windows (default on)\n"
    "  --rotations 1|4       ×4 quarter-turn copies of training windows (default 1; --paper 4)\n"
    "  --time-warp S,S...    also train on every training clip played S× as fast (e.g. 0.8,1.25;\n"
    "                        each in [0.25, 4]; default off)\n"
    "  --weight-decay X      AdamW decoupled weight decay (default 0.5; --paper 0)\n"
    "  --validation-clips N  file split: clips held out for validation (default 1; --paper 0)\n"
    "  --test-clip NAME, --validation-clip NAME   file split: name the held-out clips (e.g. 08.bvh)\n"
    "  --init-from M         start from model M's weights and normalization (same --hidden and recipe)\n"
    "  --no-select           skip Algorithm 1\n";

std::atomic<bool> g_stop{false};

void on_sigint(int) { g_stop.store(true); }

std::string duration(double s) {
  char buf[32];
  const long t = static_cast<long>(s);
  if (t >= 3600)
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else
    std::snprintf(buf, sizeof buf, "%ldm%02lds", t / 60, t % 60);
  return buf;
}

}  // namespace

int cmd_train(const Argv& argv) {
  std::set<std::string> flags = kDatasetFlags;
  for (const char* f : {"--out", "--epochs", "--batch", "--lr", "--optimizer", "--momentum", "--clip", "--teacher-p",
                        "--patience", "--threads", "--checkpoint-every", "--checkpoint", "--log", "--style", "--hidden",
                        "--residual", "--loss", "--facing", "--mirror", "--rotations", "--weight-decay", "--time-warp",
                        "--init-from"})
    flags.insert(f);
  auto parsed = Args::parse(argv, flags, {"--resume", "--no-select", "--help", "--paper"});
  if (!parsed) return fail("train", parsed.message());
  const Args& a = *parsed;
  if (a.has("--help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  const bool paper = a.has("--paper");
  Recipe recipe = paper ? Recipe::paper() : Recipe::generalizing();
  DatasetOptions dataset_base;
  if (!paper) {
    dataset_base.split = SplitMode::kFile;
    dataset_base.validation_clips = 1;
  }
  auto dopt = dataset_options(a, dataset_base);
  if (!dopt) return fail("train", dopt.message());
  auto on_off = [&](const char* flag, bool& field) -> Status {
    if (!a.get(flag)) return Status::ok();
    const std::string v = *a.get(flag);
    if (v != "on" && v != "off") return Error{std::string("flag ") + flag + ": '" + v + "' is not one of on, off"};
    field = v == "on";
    return Status::ok();
  };
  for (const Status& s : {on_off("--residual", recipe.residual), on_off("--mirror", recipe.mirror)})
    if (!s) return fail("train", s.message());
  if (a.get("--loss")) {
    auto loss = parse_loss_space(*a.get("--loss"));
    if (!loss) return fail("train", "flag --loss: " + loss.message());
    recipe.loss = *loss;
  }
  if (a.get("--facing")) {
    const std::string v = *a.get("--facing");
    if (v != "canonical" && v != "given") return fail("train", "flag --facing: '" + v + "' is not one of canonical, given");
    recipe.canonical_facing = v == "canonical";
  }
  auto weight_decay = a.get_real("--weight-decay", recipe.weight_decay, 0, 1000);
  if (!weight_decay) return fail("train", weight_decay.message());
  recipe.weight_decay = *weight_decay;
  if (a.get("--time-warp")) {
    // Comma-separated speed factors, e.g. 0.8,1.25.
    const std::string list = *a.get("--time-warp");
    size_t from = 0;
    while (from <= list.size()) {
      const size_t comma = std::min(list.find(',', from), list.size());
      const std::string item = list.substr(from, comma - from);
      char* end = nullptr;
      const double speed = std::strtod(item.c_str(), &end);
      if (item.empty() || end != item.c_str() + item.size() || !valid_time_warp(speed))
        return fail("train", "flag --time-warp: '" + item + "' is not a speed factor in [0.25, 4] other than 1");
      recipe.time_warp.push_back(speed);
      from = comma + 1;
    }
  }
  dopt->time_warps = recipe.time_warp;
  auto rotations = a.get_int("--rotations", paper ? 4 : 1, 1, 4);
  if (!rotations) return fail("train", rotations.message());
  if (*rotations != 1 && *rotations != 4) return fail("train", "flag --rotations: must be 1 or 4");
  dopt->augment = *rotations == 4;
  auto paths = input_paths(a);
  if (!paths) return fail("train", paths.message());
  TrainOptions o;
  auto epochs = a.get_int("--epochs", o.epochs, 1, 1000000);
  auto batch = a.get_int("--batch", o.batch, 1, 4096);
  auto lr = a.get_real("--lr", o.learning_rate, 1e-12, 10);
  auto momentum = a.get_real("--momentum", o.momentum, 0, 0.999999);
  auto clip = a.get_real("--clip", o.clip_norm, 0, 1e9);
  auto tp = a.get_real("--teacher-p", o.teacher_probability, 0, 1);
  auto patience = a.get_int("--patience", paper ? o.patience : 20, 0, 1000000);
  auto threads = a.get_int("--threads", o.threads, 1, 256);
  auto every = a.get_int("--checkpoint-every", o.checkpoint_every, 1, 1000000);
  auto hidden = a.get_int("--hidden", paper ? 512 : 128, 1, 8192);
  for (const Status& s : {epochs.status(), batch.status(), lr.status(), momentum.status(), clip.status(), tp.status(),
                          patience.status(), threads.status(), every.status(), hidden.status()})
    if (!s) return fail("train", s.message());
  if (!a.get("--out")) return fail("train", "--out MODEL.safetensors is required");
  o.epochs = static_cast<int>(*epochs);
  o.batch = static_cast<int>(*batch);
  o.learning_rate = *lr;
  o.optimizer = a.get_or("--optimizer", "adam");
  o.momentum = *momentum;
  o.clip_norm = *clip;
  o.teacher_probability = *tp;
  o.patience = static_cast<int>(*patience);
  o.threads = static_cast<int>(*threads);
  o.checkpoint_every = static_cast<int>(*every);
  o.seed = dopt->seed;
  o.out = *a.get("--out");
  o.checkpoint = a.get_or("--checkpoint", o.out.string() + ".ckpt");
  o.log_csv = a.get_or("--log", o.out.string() + ".csv");
  o.resume = a.has("--resume");
  o.shape.hidden = o.shape.encoder = static_cast<int>(*hidden);
  o.style = a.get_or("--style", std::filesystem::path(paths->front()).filename().string());
  o.recipe = recipe;
  o.init_from = a.get_or("--init-from", "");
  for (size_t i = 0; i < argv.size(); ++i) o.command_line += (i ? " " : "inbetween train ") + argv[i];
  if (argv.empty()) o.command_line = "inbetween train";
  if (auto s = validate(o); !s) return fail("train", s.message());
  if (o.resume && !std::filesystem::exists(o.checkpoint))
    return fail("train", "--resume: no checkpoint at " + o.checkpoint.string());

  auto clips = load_clips(*paths, cmu_aclstm_22_names());
  if (!clips) return fail("train", clips.message());
  auto profile = profile_for_clips(*paths, cmu_aclstm_22_names());
  if (!profile) return fail("train", profile.message());
  if (recipe.mirror) {
    auto map = mirror_map(*profile);
    if (!map) return fail("train", "--mirror on: " + map.message());
    dopt->mirror_map = *map;
  }
  if (auto s = check_named_clips(*clips, *dopt); !s) return fail("train", s.message());
  const Dataset d = make_dataset(std::move(*clips), *dopt);
  auto joined = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& n : v) s += (s.empty() ? "" : ",") + n;
    return s.empty() ? std::string("-") : s;
  };
  std::printf("training %s: %zu clips, f = %d, %zu training windows (augmented %zu), %zu validation windows (%s), "
              "%zu test windows (%s), recipe %s, %s, %d thread%s\n",
              o.style.c_str(), d.clips.size(), d.options.frames, d.train.size(), d.augmented.size(),
              d.validation_or_test().size(), joined(clip_names(d, d.validation_or_test())).c_str(), d.test.size(),
              joined(clip_names(d, d.test)).c_str(), write_json(recipe_json(recipe)).c_str(), o.optimizer.c_str(),
              o.threads, o.threads == 1 ? "" : "s");

  const bool tty = isatty(fileno(stdout));
  TrainCallbacks cb;
  cb.on_message = [](const std::string& m) { std::printf("%s\n", m.c_str()); };
  cb.on_batch = [&](const BatchReport& r) {
    if (!tty) return;
    const int width = 24, done = r.batch * width / std::max(1, r.batches);
    std::printf("\repoch %d/%d [%.*s%.*s] %d/%d  %.0f samples/s  loss %.5f   ", r.epoch, r.epochs, done,
                "########################", width - done, "........................", r.batch, r.batches,
                r.samples_per_s, r.loss);
    std::fflush(stdout);
  };
  cb.on_epoch = [&](const EpochReport& r) {
    std::printf("%sepoch %d/%d  loss %.5f  val %.5f  best %.5f (epoch %d)  %.0f samples/s  elapsed %s  ETA %s\n",
                tty ? "\r" : "", r.epoch, r.epochs, r.train_loss, r.val_loss, r.best_val_loss, r.best_epoch,
                r.samples_per_s, duration(r.elapsed_s).c_str(), duration(r.eta_s).c_str());
    std::fflush(stdout);
  };
  g_stop = false;
  auto previous = std::signal(SIGINT, on_sigint);
  std::signal(SIGTERM, on_sigint);
  auto summary = train(d, *profile, o, cb, &g_stop);
  std::signal(SIGINT, previous);
  if (!summary) return fail("train", summary.message());
  if (summary->outcome == TrainOutcome::kInterrupted) return 130;
  std::printf("best validation loss %.6f (%s) at epoch %d; model: %s\n", summary->best_val_loss,
              recipe.loss == LossSpace::kEq1 ? "Eq. 1, cm" : recipe.loss == LossSpace::kFeatures ? "weighted MSE" : "normalized MSE",
              summary->best_epoch, o.out.string().c_str());
  if (a.has("--no-select")) return 0;
  auto selected = select_and_store_index(o.out, d, o.threads, [](const std::string& m) { std::printf("%s\n", m.c_str()); });
  if (!selected) return fail("train", selected.message());
  return 0;
}

}  // namespace inbetween::cli
