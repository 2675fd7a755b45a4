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
#include "app/cli/rig_input.hpp"
#include "core/data/any_rig_clips.hpp"
#include "core/artn_plus.hpp"
#include "core/motion/body_frame.hpp"
#include "core/io/json.hpp"
#include "core/train/export.hpp"
#include "core/train/trainer.hpp"

namespace inbetween::cli {

namespace {

const char* kHelp =
    "usage: inbetween train DIR_OR_BVH... --out MODEL.safetensors [flags]\n\n"
    "Trains ARTN (paper §3, §5) on windows of F frames: minibatches of 32, lr 0.0005, scheduled\n"
    "sampling p = 0.2. By default with the generalizing recipe (README \"Generalization\"): a file\n"
    "split with one validation clip (--split file --validation-clips 1), width 128, residual on\n"
    "INTER, the Eq. 1 loss, canonical facing, mirrored training windows, weight decay 0.5, ARTN's\n"
    "root path pinned to x_f's root, early stop after 20 epochs without a better validation loss.\n"
    "--paper gives the paper's protocol\n"
    "instead: window split 90/10, ×4 rotations, width 512, normalized MSE, nothing else; each\n"
    "flag given still overrides it. Writes the model with the best validation loss to --out after\n"
    "every improving epoch, a CSV log and a checkpoint every --checkpoint-every epochs and on\n"
    "Ctrl-C. --resume continues exactly where it stopped. When training ends, Algorithm 1 chooses\n"
    "the ARTN+ index: on the training windows for the paper's recipe, else on the validation clip.\n"
    "Inputs of any rig are mapped and retargeted onto the 22-joint profile as `generate` does\n"
    "(--mapping, --units, --up). --min-frames M trains one model for every length M … F at --fps\n"
    "(a time-to-arrival input; Algorithm 1 then runs per length). The general model (README \"The\n"
    "general model\"): --fps 30 --frames 60 --min-frames 5 --split take, see tools/train_general.";

// "0.8,1.25" → {0.8, 1.25}; errors name the bad item.
Result<std::vector<double>> time_warps(const std::string& list) {
  std::vector<double> speeds;
  size_t from = 0;
  while (from <= list.size()) {
    const size_t comma = std::min(list.find(',', from), list.size());
    const std::string item = list.substr(from, comma - from);
    char* end = nullptr;
    const double speed = std::strtod(item.c_str(), &end);
    if (item.empty() || end != item.c_str() + item.size() || !valid_time_warp(speed))
      return Error{"'" + item + "' is not a speed factor in [0.25, 4] other than 1"};
    speeds.push_back(speed);
    from = comma + 1;
  }
  return speeds;
}

// What the inputs are and the licence that follows (model metadata "training_data", "licence"):
// the two datasets of ../shared are recognised by their folder names; anything else is "own data"
// under the user's terms unless --data / --licence say more.
std::pair<std::string, std::string> describe_inputs(const std::vector<std::filesystem::path>& paths) {
  bool bandai = false, cmu = false, other = false;
  for (const auto& p : paths) {
    const std::string s = std::filesystem::absolute(p).lexically_normal().string();
    if (s.find("bandai-namco") != std::string::npos) bandai = true;
    else if (s.find("cmu") != std::string::npos) cmu = true;
    else other = true;
  }
  std::string data, licence;
  if (cmu) data += "CMU Graphics Lab Motion Capture Database (mocap.cs.cmu.edu), acLSTM's clips";
  if (bandai) data += std::string(data.empty() ? "" : "; ") + "Bandai Namco Research Motion Dataset 2 (Bandai Namco Research Inc.)";
  if (other) data += std::string(data.empty() ? "" : "; ") + "the user's own clips";
  if (bandai) licence = "CC BY-NC 4.0: non-commercial use only (trained on Bandai Namco Research Motion Dataset 2)";
  else if (cmu && !other) licence = "CMU mocap terms: free for research and commercial use, cite mocap.cs.cmu.edu";
  else licence = "as the training clips' own licences";
  return {data, licence};
}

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

const char* kExportHelp =
    "usage: inbetween dataset DIR_OR_BVH... --export OUTDIR [every flag of `inbetween train`]\n"
    "                         [--shard-mb 256] [--export-epochs 10]\n\n"
    "Writes what `inbetween train` would train on with the same flags (rig mapping, --fps, --frames,\n"
    "--min-frames, --stride, --split, mirroring, time warps, canonical facing, --test-clip,\n"
    "--validation-clip, the recipe): the training and validation sequences in the network's\n"
    "normalized units, INTER's frames (residual recipe), the time-to-arrival row of each step\n"
    "(variable length), μ, σ and the loss weights, as safetensors shards of at most --shard-mb MB,\n"
    "plus manifest.json and the untrained model init.safetensors (the weights train() starts from).\n"
    "A variable-length run draws new cuts every epoch: --export-epochs of them are written, as the\n"
    "trainer draws them. tools/torch_train.py trains on the folder (README \"Training at scale\").";

// `inbetween train`, or with `exporting` `inbetween dataset --export`: the same flags build the
// same dataset and options; the export writes the data instead of training on it.
int train_or_export(const Argv& argv, bool exporting) {
  FlagSet set(exporting ? "inbetween dataset --export" : "inbetween train", exporting ? kExportHelp : kHelp);
  std::string export_dir;
  int shard_mb = 256, export_epochs = 10;
  if (exporting) {
    set.text("--export", export_dir, "OUTDIR", "the folder the shards, manifest.json and init.safetensors go to (required)");
    set.whole("--shard-mb", shard_mb, 1, 1 << 20, "at most this many MB (2^20 bytes) of tensors per shard");
    set.whole("--export-epochs", export_epochs, 1, 1000000, "variable length: epochs of the trainer's cuts to write");
  }
  const Recipe general = Recipe::generalizing(), paper_recipe = Recipe::paper();
  DatasetOptions dataset_default;  // the generalizing recipe's three-part file split
  dataset_default.split = SplitMode::kFile;
  dataset_default.validation_clips = 1;
  const DatasetFlags dataset(set, dataset_default);
  TrainOptions o;
  std::string out, checkpoint, log, style, init_from, loss = loss_space_name(general.loss), facing = "canonical",
                                                     time_warp;
  int hidden = 128, patience = 20;
  std::string rotations = "1";
  bool residual = general.residual, mirror = general.mirror, pin_root = general.pin_root, paper = false,
       no_select = false;
  double weight_decay = general.weight_decay;
  std::vector<std::string> inputs;
  std::string profile_from, data_note, licence;
  const RigFlags rig(set);
  set.text("--profile-from", profile_from, "M.safetensors|F.bvh",
           "the profile (joints, rest offsets) to train on: a model's, or a clip of the profile's own rig")
      ->default_str("the first input clip of the cmu-aclstm-22 rig, else the shipped models'");
  set.text("--data", data_note, "TEXT", "what the clips are, stored in the model")->default_str("recognised from the input folders");
  set.text("--licence", licence, "TEXT", "the licence that follows from the data, stored in the model")
      ->default_str("recognised from the input folders");
  set.text("--out", out, "MODEL.safetensors", "where the best model is written (required)");
  set.whole("--epochs", o.epochs, 1, 1000000, "epochs at most (the paper's 400)");
  set.whole("--batch", o.batch, 1, 4096, "minibatch size");
  set.real("--lr", o.learning_rate, 1e-12, 10, "learning rate");
  set.choice("--optimizer", o.optimizer, {"adam", "sgd"}, "Adam(W), or plain SGD");
  set.real("--momentum", o.momentum, 0, 0.999999, "SGD momentum");
  set.real("--clip", o.clip_norm, 0, 1e9, "gradient-norm clip, 0 = off");
  set.real("--teacher-p", o.teacher_probability, 0, 1, "scheduled-sampling probability of the ground truth");
  set.whole("--patience", patience, 0, 1000000, "stop after N epochs without a better validation loss, 0 = off")
      ->default_str("20; --paper: 0");
  set.real("--average", o.average_decay, 0, 0.999999,
           "validate and keep an exponential moving average of the weights with this decay per minibatch, 0 = off")
      ->default_str("0");
  set.whole("--threads", o.threads, 1, 256, "threads");
  set.whole("--checkpoint-every", o.checkpoint_every, 1, 1000000, "epochs between checkpoints");
  set.text("--checkpoint", checkpoint, "FILE", "the checkpoint")->default_str("OUT.ckpt");
  set.text("--log", log, "FILE", "the CSV log, one row per epoch")->default_str("OUT.csv");
  set.toggle("--resume", o.resume, "continue from the checkpoint exactly where it stopped");
  set.text("--style", style, "NAME", "stored in the model")->default_str("the first input folder's name");
  set.whole("--hidden", hidden, 1, 8192, "LSTM and encoder width")->default_str("128; --paper: 512, the paper's");
  set.toggle("--paper", paper, "the paper's protocol and recipe (each flag given still overrides it)");
  set.on_off("--residual", residual, "predict a residual on INTER's frames")->default_str("on; --paper: off");
  set.checked(
      "--loss", loss, "normalized|features|eq1",
      [](const std::string& t) { auto l = parse_loss_space(t); return l ? std::string() : l.message(); },
      "loss space: normalized MSE, MSE weighted to cm, or Eq. 1 in cm")
      ->default_str("eq1; --paper: normalized");
  set.choice("--facing", facing, {"canonical", "given"}, "turn each transition to face +Z")
      ->default_str("canonical; --paper: given");
  set.on_off("--mirror", mirror, "also train on left/right mirrored windows")->default_str("on; --paper: off");
  set.on_off("--pin-root", pin_root, "bend ARTN's root path to end at x_f's root (generation only, not in the loss)")
      ->default_str("on; --paper: off");
  set.choice("--rotations", rotations, {"1", "4"}, "×4 quarter-turn copies of training windows")
      ->default_str("1; --paper: 4");
  set.checked("--time-warp", time_warp, "S,S...",
              [](const std::string& t) { auto w = time_warps(t); return w ? std::string() : w.message(); },
              "also train on every training clip played S× as fast (e.g. 0.8,1.25; each in [0.25, 4])")
      ->default_str("off");
  set.real("--weight-decay", weight_decay, 0, 1000, "AdamW decoupled weight decay")->default_str("0.5; --paper: 0");
  set.text("--init-from", init_from, "M.safetensors", "start from this model's weights and normalization (same --hidden and recipe)");
  set.toggle("--no-select", no_select, "skip Algorithm 1");
  set.positionals("DIR_OR_BVH", inputs, "training, validation and test clips (folders or .bvh files)");
  const char* command = exporting ? "dataset" : "train";
  if (auto exit = parse_flags(set, argv, command)) return *exit;
  if (exporting) {
    if (export_dir.empty()) return usage_error(command, "--export OUTDIR is required");
    if (out.empty()) out = (std::filesystem::path(export_dir) / "init.safetensors").string();
  }

  // --paper changes the defaults of the flags not given.
  Recipe recipe = paper ? paper_recipe : general;
  if (set.given("--residual")) recipe.residual = residual;
  if (set.given("--mirror")) recipe.mirror = mirror;
  if (set.given("--pin-root")) recipe.pin_root = pin_root;
  if (set.given("--loss")) recipe.loss = *parse_loss_space(loss);
  if (set.given("--facing")) recipe.canonical_facing = facing == "canonical";
  if (set.given("--weight-decay")) recipe.weight_decay = weight_decay;
  if (set.given("--time-warp")) recipe.time_warp = *time_warps(time_warp);
  auto dopt = dataset.over(paper ? DatasetOptions{} : dataset_default);
  if (!dopt) return usage_error(command, dopt.message());
  dopt->time_warps = recipe.time_warp;
  dopt->augment = set.given("--rotations") ? rotations == "4" : paper;
  auto paths = input_paths(inputs);
  if (!paths) return usage_error(command, paths.message());
  if (out.empty()) return usage_error(command, "--out MODEL.safetensors is required");
  if (!set.given("--patience") && paper) patience = 0;
  if (!set.given("--hidden") && paper) hidden = 512;
  o.patience = patience;
  o.seed = dopt->seed;
  o.out = out;
  o.checkpoint = set.given("--checkpoint") ? checkpoint : o.out.string() + ".ckpt";
  o.log_csv = set.given("--log") ? log : o.out.string() + ".csv";
  o.shape.hidden = o.shape.encoder = hidden;
  o.style = set.given("--style") ? style : std::filesystem::path(paths->front()).filename().string();
  o.recipe = recipe;
  o.init_from = init_from;
  std::string exact_command = exporting ? "inbetween dataset" : "inbetween train";
  for (const auto& a : argv) exact_command += " " + a;
  for (size_t i = 0; i < argv.size(); ++i) o.command_line += (i ? " " : "inbetween train ") + argv[i];
  if (argv.empty()) o.command_line = "inbetween train";
  if (exporting) o.command_line = exact_command;
  if (auto s = validate(o); !s) return fail(command, s.message());
  if (o.resume && !std::filesystem::exists(o.checkpoint))
    return usage_error(command, "--resume: no checkpoint at " + o.checkpoint.string());

  Result<JointProfile> profile = Error{"no profile"};
  if (profile_from.empty()) {
    profile = profile_for_inputs(*paths, cmu_aclstm_22_names());
    if (!profile) {
      // No clip of the profile's own rig among the inputs (a folder of another rig): the shipped
      // models' profile, so a folder of any rig trains with one command.
      const auto shipped = shipped_model_path("martial", 30);
      if (auto m = load_model(shipped)) {
        std::printf("no input has the %s rig: the profile (joints, rest offsets) of %s\n",
                    cmu_aclstm_22_names().name.c_str(), shipped.string().c_str());
        profile = m->info.profile;
      }
    }
  } else if (std::filesystem::path(profile_from).extension() == ".safetensors") {
    auto m = load_model(profile_from);
    profile = m ? Result<JointProfile>(m->info.profile) : Result<JointProfile>(Error{"--profile-from: " + m.message()});
  } else {
    profile = profile_for_clips({profile_from}, cmu_aclstm_22_names());
    if (!profile) profile = Error{"--profile-from: " + profile.message()};
  }
  if (!profile) return fail(command, profile.message());
  auto clips = read_rig_inputs(*paths, *profile, rig);
  if (!clips) return fail(command, clips.message());
  {
    auto [d_note, l_note] = describe_inputs(*paths);
    // A fine-tune's weights carry what its start model saw: its data is added and a
    // non-commercial licence of the start model stays (the new clips cannot lift it).
    if (!init_from.empty()) {
      auto start = load_model(init_from);
      if (!start) return fail(command, "--init-from: " + start.message());
      const std::string& sd = start->info.training_data;
      const std::string& sl = start->info.licence;
      d_note += "; started from the weights of " + std::filesystem::path(init_from).filename().string() +
                (sd.empty() ? std::string(" (training data not recorded)") : " (" + sd + ")");
      if (sl.empty())
        l_note = "as the training clips' own licences and those of " + init_from + "'s data (not recorded)";
      else if (sl.find("NC") != std::string::npos || sl.find("non-commercial") != std::string::npos)
        l_note = sl + " (inherited from " + std::filesystem::path(init_from).filename().string() + ")";
      else if (sl != l_note)
        l_note += "; and of the start model: " + sl;
    }
    o.training_data = set.given("--data") ? data_note : d_note;
    o.licence = set.given("--licence") ? licence : l_note;
  }
  if (recipe.mirror) {
    auto map = mirror_map(*profile);
    if (!map) return fail(command, "--mirror on: " + map.message());
    dopt->mirror_map = *map;
  }
  if (auto s = check_named_clips(*clips, *dopt); !s) return fail(command, s.message());
  const Dataset d = make_dataset(std::move(*clips), *dopt);
  auto joined = [](const std::vector<std::string>& v) {
    std::string s;
    for (const auto& n : v) s += (s.empty() ? "" : ",") + n;
    return s.empty() ? std::string("-") : s;
  };
  if (d.options.min_frames > 0)
    std::printf("lengths %d–%d frames at %.6g fps (%.3g–%.3g s), one model with a time-to-arrival input\n", d.options.min_frames,
                d.options.frames, d.clips.empty() ? 0.0 : d.clips.front().fps,
                d.clips.empty() ? 0.0 : (d.options.min_frames - 1) / d.clips.front().fps,
                d.clips.empty() ? 0.0 : (d.options.frames - 1) / d.clips.front().fps);
  std::printf("training %s: %zu clips, f = %d, %zu training windows (augmented %zu), %zu validation windows (%s), "
              "%zu test windows (%s), recipe %s, %s, %d thread%s\n",
              o.style.c_str(), d.clips.size(), d.options.frames, d.train.size(), d.augmented.size(),
              d.validation_or_test().size(), joined(clip_names(d, d.validation_or_test())).c_str(), d.test.size(),
              joined(clip_names(d, d.test)).c_str(), write_json(recipe_json(recipe)).c_str(), o.optimizer.c_str(),
              o.threads, o.threads == 1 ? "" : "s");

  std::printf("training data: %s\nlicence: %s\n", o.training_data.c_str(), o.licence.c_str());

  if (exporting) {
    ExportOptions e;
    e.dir = export_dir;
    e.shard_bytes = static_cast<std::int64_t>(shard_mb) << 20;
    e.epochs = export_epochs;
    e.command = exact_command;
    auto written = export_training_data(d, *profile, o, e, [](const std::string& m) { std::printf("%s\n", m.c_str()); });
    if (!written) return fail(command, written.message());
    std::printf("exported %lld training and %lld validation sequences, %d shard%s, %.1f MB, to %s (manifest.json, "
                "init.safetensors)\n",
                static_cast<long long>(written->train_sequences), static_cast<long long>(written->validation_sequences),
                written->shards, written->shards == 1 ? "" : "s", static_cast<double>(written->bytes) / (1 << 20),
                export_dir.c_str());
    return 0;
  }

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
  if (!summary) return fail(command, summary.message());
  if (summary->outcome == TrainOutcome::kInterrupted) return 130;
  std::printf("best validation loss %.6f (%s) at epoch %d; model: %s\n", summary->best_val_loss,
              recipe.loss == LossSpace::kEq1 ? "Eq. 1, cm" : recipe.loss == LossSpace::kFeatures ? "weighted MSE" : "normalized MSE",
              summary->best_epoch, o.out.string().c_str());
  if (no_select) return 0;
  auto selected = select_and_store_index(o.out, d, o.threads, [](const std::string& m) { std::printf("%s\n", m.c_str()); });
  if (!selected) return fail(command, selected.message());
  return 0;
}

}  // namespace

int cmd_train(const Argv& argv) { return train_or_export(argv, false); }

int cmd_dataset_export(const Argv& argv) { return train_or_export(argv, true); }

}  // namespace inbetween::cli
