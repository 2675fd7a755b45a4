#!/usr/bin/python3
"""Trains ARTN with PyTorch on the data `inbetween dataset --export` wrote, in one process or
under torchrun with DistributedDataParallel (gloo on CPU, NCCL on GPU), and writes a model file
that `inbetween eval`, `select`, `export` and the studio load unchanged. The recipe is
core/train/trainer.cpp's: its loss, scheduled sampling, AdamW, gradient clip, weight average,
validation loss, early stopping and resumable checkpoints. Not for: preparing data (the C++
export does that, so features, augmentation and the split stay single-sourced) or evaluation
(`inbetween eval`, `select`).

Subcommands
  train EXPORT --out M.safetensors [--epochs N] [--patience P] [--average D] [--batch B]
        [--resume] [--max-steps K] [--amp] [--device cpu|cuda|auto] [--threads N]
      Every flag left out takes the export's value (manifest.json "train": the flags of
      `inbetween train` it was made with). Writes M (the best validation loss so far), M.ckpt.pt
      (the resumable state, every epoch, at --max-steps and on SIGTERM/SIGINT) and M.csv.
      Under torchrun every rank reads only its own rows of each global minibatch (B = the
      global batch, split evenly); rank 0 writes the files.
  predict EXPORT --model M --out P.safetensors
      Free-running predictions î_2 .. î_L of M on every validation group of the export
      (<group>.predictions (n, L-1, D), normalized units) and the validation loss; for the
      C++ runtime's parity check (tools/artn_export_predict).
  selftest parity|ddp|resume|cxx --inbetween EXE --predict EXE --data DIR --workdir DIR
      The ctest checks (tests/torch): exit 0 pass, 1 fail, 77 skip (torch or the data missing
      and CI not true).
  bench EXPORT --steps K
      Samples/s of training steps (one line of JSON), for tools/bench_torch_train.

Export layout: core/train/export.hpp. Within the exported epochs the run follows train()'s own
schedule (its batches, order and teacher masks, from the export); later epochs draw from torch
generators seeded by (seed, epoch, batch). Checkpoints are torch.save files (weights, AdamW
moments, weight average, loop position), so a resumed run equals an uninterrupted one.
"""

import argparse
import csv
import json
import math
import os
import re
import signal
import socket
import struct
import subprocess
import sys
import time

os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")  # see artn_torch.py
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import artn_torch  # noqa: E402  (the network, safetensors reader and writer)

torch = artn_torch.torch
np = artn_torch.np
EXIT_SKIP = artn_torch.EXIT_SKIP
EXPORT_FORMAT = "inbetween-training-export/1"
MASK_SEED_SALT = 0x7EAC4E5         # teacher masks: one generator per (seed, epoch, batch)
ORDER_SEED_SALT = 0x0DE5           # fixed-length shuffles: one generator per (seed, epoch)
AVERAGE_WARMUP = 10.0              # trainer.cpp update_average: d = min(decay, (1 + t)/(10 + t))


class ExportError(Exception):
    pass


# ------------------------------------------------------------------------------- the export

class Export:
    """manifest.json and the shards of an export folder. Tensors are memory-mapped, so a rank
    reads only the rows it asks for."""

    def __init__(self, folder):
        self.folder = folder
        path = os.path.join(folder, "manifest.json")
        try:
            with open(path) as f:
                self.manifest = json.load(f)
        except (OSError, ValueError) as e:
            raise ExportError(f"{path}: {e}") from None
        if self.manifest.get("format") != EXPORT_FORMAT:
            raise ExportError(f"{path}: format {self.manifest.get('format')!r} is not {EXPORT_FORMAT}")
        m = self.manifest
        self.D, self.frames, self.variable = m["feature_dim"], m["frames"], m["variable"]
        self.residual, self.loss_kind, self.eps = m["residual"], m["loss"], m["loss_epsilon"]
        self.train_groups = m["parts"]["train"]["groups"]
        self.val_groups = m["parts"]["validation"]["groups"]
        self._headers = {}
        common, _ = artn_torch.read_safetensors(os.path.join(folder, m["common"]))
        self.loss_weight = torch.from_numpy(np.array(common["loss.weight"], dtype=np.float32))
        if self.variable:
            self.epochs = m["parts"]["train"]["epochs"]
            self.by_epoch = [[] for _ in range(self.epochs)]
            for g in self.train_groups:
                self.by_epoch[g["epoch"]].append(g)
        else:
            self.train_size = m["parts"]["train"]["sequences"]
            self.first_rows = [g["first"] for g in self.train_groups]
            self.schedule = {}  # epoch -> {"order": entry, "teacher_mask": entry}
            for entry in m["parts"]["train"].get("schedule", []):
                self.schedule.setdefault(entry["epoch"], {})[entry["name"].rsplit(".", 1)[1]] = entry

    def tensor(self, entry):
        """The tensor a manifest entry (name, shard) names, memory-mapped."""
        return self._tensor(entry["shard"], entry["name"])

    def _tensor(self, shard, name):
        """np.memmap of tensor `name` in `shard` (header parsed once per shard)."""
        if shard not in self._headers:
            path = os.path.join(self.folder, shard)
            with open(path, "rb") as f:
                (n,) = struct.unpack("<Q", f.read(8))
                header = json.loads(f.read(n))
            self._headers[shard] = (path, 8 + n, header, {})
        path, start, header, cache = self._headers[shard]
        if name not in cache:
            if name not in header:
                raise ExportError(f"{path}: tensor {name!r} is missing")
            info = header[name]
            dtype = {"F32": np.float32, "I32": np.int32, "U8": np.uint8}[info["dtype"]]
            begin = info["data_offsets"][0]
            cache[name] = np.memmap(path, dtype=dtype, mode="r", offset=start + begin,
                                    shape=tuple(info["shape"]))
        return cache[name]

    def group_rows(self, group, rows):
        """(truth (L, n, D), target (n, D), base (L, n, D) or None) of `rows` of a group."""
        shard, name = group["shard"], group["name"]
        rows = np.asarray(rows)
        truth = np.array(self._tensor(shard, name + ".truth")[rows], dtype=np.float32)
        target = np.array(self._tensor(shard, name + ".target")[rows], dtype=np.float32)
        base = np.array(self._tensor(shard, name + ".base")[rows], dtype=np.float32) if self.residual else None
        to = lambda a: torch.from_numpy(a).permute(1, 0, 2).contiguous()  # (n, L, D) -> (L, n, D)
        return to(truth), torch.from_numpy(target), (to(base) if base is not None else None)

    def group_mask(self, group):
        """train()'s teacher mask of a variable-length training group, (n, L) U8."""
        return self._tensor(group["shard"], group["name"] + ".teacher_mask")

    def fixed_rows(self, rows):
        """Sequences `rows` (indices into the whole training set) of a fixed-length export, in
        that order: (truth (L, n, D), target (n, D), base (L, n, D) or None)."""
        rows = np.asarray(rows)
        where = np.searchsorted(self.first_rows, rows, side="right") - 1
        pieces, order = [], []
        for g in np.unique(where):
            picked = np.nonzero(where == g)[0]
            order.append(picked)
            pieces.append(self.group_rows(self.train_groups[g], rows[picked] - self.first_rows[g]))
        inverse = torch.from_numpy(np.argsort(np.concatenate(order)))
        truth = torch.cat([p[0] for p in pieces], dim=1)[:, inverse]
        target = torch.cat([p[1] for p in pieces], dim=0)[inverse]
        base = torch.cat([p[2] for p in pieces], dim=1)[:, inverse] if self.residual else None
        return truth, target, base


# ------------------------------------------------------------------------------- the recipe

def sequence_loss(export, predictions, truth):
    """docs/artn.md "Loss" over t = 2 .. f, as core/nn: squared = mean over t, b, d of w_d e_d²;
    frame_norm = mean over t, b of sqrt(sum_d w_d e_d² + eps). predictions (f-1, B, D)."""
    e2 = (predictions - truth[1:]) ** 2 * export.loss_weight.to(predictions.device, predictions.dtype)
    if export.loss_kind == "squared":
        return e2.mean()
    return torch.sqrt(e2.sum(dim=2) + export.eps).mean()


def mix(*values):
    """A 63-bit seed from integers (SplitMix64 finaliser over their combination)."""
    z = 0x9E3779B97F4A7C15
    for v in values:
        z = (z ^ (int(v) & 0xFFFFFFFFFFFFFFFF)) * 0xBF58476D1CE4E5B9 & 0xFFFFFFFFFFFFFFFF
        z = (z ^ (z >> 27)) * 0x94D049BB133111EB & 0xFFFFFFFFFFFFFFFF
        z ^= z >> 31
    return z & 0x7FFFFFFFFFFFFFFF


def teacher_mask(seed, epoch, batch, frames, size, p):
    """(f, B) bool for the whole global batch: rows 1 .. f-2 true with probability p (paper
    §5.2), rows 0 and f-1 false; the same on every rank, each takes its columns."""
    g = torch.Generator().manual_seed(mix(seed, MASK_SEED_SALT, epoch, batch))
    mask = torch.rand(frames, size, generator=g) < p
    mask[0] = False
    mask[frames - 1] = False
    return mask


def epoch_batches(export, seed, epoch, batch):
    """The epoch's global minibatches: [(group or None, rows, mask)], mask the (f, B) bool
    teacher mask of the whole global batch or None (then teacher_mask() draws one). Within the
    exported epochs everything is train()'s own: variable length, its batches with their masks;
    fixed length, its epoch_order and masks (the remainder dropped, as trainer.cpp does) when the
    global batch is the export's. Later epochs: variable length reuses the batches of epoch
    (epoch mod exported epochs) with fresh masks; fixed length shuffles with a seeded generator."""
    if export.variable:
        groups = export.by_epoch[epoch % export.epochs]
        own = epoch < export.epochs
        return [(g, np.arange(g["count"]),
                 torch.from_numpy(np.array(export.group_mask(g))).t() != 0 if own else None) for g in groups]
    planned = export.schedule.get(epoch)
    if planned is not None and batch == export.manifest["train"]["batch"]:
        order = np.array(export.tensor(planned["order"]), dtype=np.int64)
        masks = export.tensor(planned["teacher_mask"])  # (batches, B, f)
        return [(None, order[k * batch:(k + 1) * batch], torch.from_numpy(np.array(masks[k])).t() != 0)
                for k in range(export.train_size // batch)]
    g = torch.Generator().manual_seed(mix(seed, ORDER_SEED_SALT, epoch))
    order = torch.randperm(export.train_size, generator=g).numpy()
    return [(None, order[k * batch:(k + 1) * batch], None) for k in range(export.train_size // batch)]


def clip_grad_norm(params, max_norm):
    """optimizer.cpp clip_grad_norm: scale by max_norm / norm when norm > max_norm (no 1e-6)."""
    grads = [p.grad for p in params if p.grad is not None]
    norm = math.sqrt(sum(float(g.double().pow(2).sum()) for g in grads))
    if norm > max_norm and norm > 0:
        for g in grads:
            g.mul_(max_norm / norm)
    return norm


# ------------------------------------------------------------------------------- model files

def load_model(path):
    """(ARTN float32, metadata) from a model file."""
    tensors, meta = artn_torch.read_safetensors(path)
    model = artn_torch.ARTN(*artn_torch.ARTN.shape_from_state(tensors))
    names = [n for n, _ in model.named_parameters()]
    missing = sorted(set(names) - set(tensors))
    if missing:
        raise ExportError(f"{path}: missing parameters {missing}")
    model.load_state_dict({n: torch.from_numpy(np.array(tensors[n], dtype=np.float32)) for n in names})
    return model, tensors, meta


def save_model(path, template_tensors, template_meta, state, info):
    """The model file of core/io/model_file.cpp: the template's tensors (norm.*, profile.*) and
    metadata, the weights replaced by `state` (float32) and epochs, best_epoch, val_loss and
    training_command by `info`."""
    tensors = dict(template_tensors)
    for name, value in state.items():
        tensors[name] = value.detach().cpu().float().numpy()
    meta = dict(template_meta)
    meta.update({k: str(v) for k, v in info.items()})
    meta["weights_dtype"] = "F32"
    artn_torch.write_safetensors(path, tensors, meta)


def json_number(x):
    """A double as core/io/json.cpp writes it (integers without a fraction; else repr)."""
    return str(int(x)) if float(x).is_integer() and abs(x) < 2 ** 53 else repr(float(x))


# ------------------------------------------------------------------------------- training

class Distributed:
    def __init__(self, device_flag):
        self.world = int(os.environ.get("WORLD_SIZE", "1"))
        self.rank = int(os.environ.get("RANK", "0"))
        local = int(os.environ.get("LOCAL_RANK", "0"))
        cuda = torch.cuda.is_available() and device_flag in ("auto", "cuda")
        if device_flag == "cuda" and not cuda:
            raise ExportError("--device cuda: no CUDA device")
        self.device = torch.device(f"cuda:{local}" if cuda else "cpu")
        if cuda:
            torch.cuda.set_device(self.device)
        if self.world > 1:
            torch.distributed.init_process_group("nccl" if cuda else "gloo")

    def all_sum(self, values):
        t = torch.tensor(values, dtype=torch.float64, device=self.device)
        if self.world > 1:
            torch.distributed.all_reduce(t)
        return t.tolist()

    def barrier(self):
        if self.world > 1:
            torch.distributed.barrier()


def validation_loss(export, net, dist):
    """Free-running loss over every validation sequence (trainer.cpp validation_loss): group g
    on rank g mod world, sums all-reduced."""
    total, count = 0.0, 0.0
    with torch.no_grad():
        for k, g in enumerate(export.val_groups):
            if k % dist.world != dist.rank:
                continue
            truth, target, base = export.group_rows(g, np.arange(g["count"]))
            truth, target = truth.to(dist.device), target.to(dist.device)
            base = base.to(dist.device) if base is not None else None
            loss = sequence_loss(export, net(truth, target, None, base), truth)
            total += float(loss) * g["count"]
            count += g["count"]
    total, count = dist.all_sum([total, count])
    return total / count


def cmd_train(args):
    export = Export(args.export)
    plan = export.manifest["train"]
    get = lambda name, key: getattr(args, name) if getattr(args, name) is not None else plan[key]
    epochs, batch, patience = get("epochs", "epochs"), get("batch", "batch"), get("patience", "patience")
    decay, lr = get("average", "average_decay"), get("lr", "learning_rate")
    seed, p_truth, clip = int(plan["seed"]), plan["teacher_probability"], plan["clip_norm"]
    if plan["optimizer"] != "adam":
        raise ExportError(f"{args.export}: optimizer {plan['optimizer']!r}: torch_train.py trains with AdamW only")
    dist = Distributed(args.device)
    if batch % dist.world:
        raise ExportError(f"--batch {batch} is not divisible by the {dist.world} processes")
    if export.variable and batch != plan["batch"]:
        raise ExportError(f"--batch {batch}: a variable-length export holds minibatches of {plan['batch']}")
    local = batch // dist.world
    mine = slice(dist.rank * local, (dist.rank + 1) * local)
    torch.set_num_threads(args.threads)

    init_path = os.path.join(args.export, export.manifest["init_model"])
    net, template_tensors, template_meta = load_model(init_path)
    net.to(dist.device)
    params = list(net.parameters())
    names = [n for n, _ in net.named_parameters()]
    optimizer = torch.optim.AdamW(params, lr=lr, betas=(plan["adam_beta1"], plan["adam_beta2"]),
                                  eps=plan["adam_epsilon"], weight_decay=plan["weight_decay"])
    model = net
    if dist.world > 1:
        model = torch.nn.parallel.DistributedDataParallel(
            net, device_ids=[dist.device.index] if dist.device.type == "cuda" else None)
    amp = args.amp and dist.device.type == "cuda"
    scaler = torch.cuda.amp.GradScaler() if amp else None

    ckpt_path = args.out + ".ckpt.pt"
    state = {"epochs_done": 0, "next_batch": 0, "loss_sum": 0.0, "best_val": math.inf, "best_epoch": 0,
             "since_best": 0, "steps": 0}
    average = [p.detach().clone() for p in params] if decay > 0 else None
    command = "tools/torch_train.py " + " ".join(sys.argv[1:]) + \
        (f" (torchrun, {dist.world} processes)" if dist.world > 1 else "") + "; data: " + export.manifest["command"]

    def swap_average():
        if average is not None:
            with torch.no_grad():
                for p, a in zip(params, average):
                    tmp = p.detach().clone()
                    p.copy_(a)
                    a.copy_(tmp)

    def write_best(val, epoch):
        if dist.rank == 0:
            save_model(args.out, template_tensors, template_meta, dict(zip(names, params)),
                       {"epochs": epoch, "best_epoch": epoch, "val_loss": json_number(val),
                        "training_command": command})

    def save_checkpoint():
        if dist.rank != 0:
            return
        blob = {"state": state, "names": names, "weights": [p.detach().cpu() for p in params],
                "average": [a.cpu() for a in average] if average is not None else None,
                "optimizer": optimizer.state_dict(), "scaler": scaler.state_dict() if scaler else None,
                "export": export.manifest["command"], "batch": batch, "average_decay": decay, "lr": lr}
        torch.save(blob, ckpt_path + ".tmp")
        os.replace(ckpt_path + ".tmp", ckpt_path)

    log_rows = []
    if args.resume:
        if not os.path.exists(ckpt_path):
            raise ExportError(f"--resume: no checkpoint at {ckpt_path}")
        blob = torch.load(ckpt_path, map_location=dist.device)
        for key, now in (("export", export.manifest["command"]), ("batch", batch), ("average_decay", decay),
                         ("lr", lr)):
            if blob[key] != now:
                raise ExportError(f"{ckpt_path}: {key} {blob[key]!r} differs from this run's {now!r}")
        state = blob["state"]
        with torch.no_grad():
            for p, w in zip(params, blob["weights"]):
                p.copy_(w)
            if average is not None:
                for a, w in zip(average, blob["average"]):
                    a.copy_(w)
        optimizer.load_state_dict(blob["optimizer"])
        if scaler and blob["scaler"]:
            scaler.load_state_dict(blob["scaler"])
        if os.path.exists(args.out + ".csv"):
            with open(args.out + ".csv") as f:
                log_rows = [r for r in list(csv.reader(f))[1:] if r and int(r[0]) <= state["epochs_done"]]
        if dist.rank == 0:
            print(f"resumed from {ckpt_path} at epoch {state['epochs_done'] + 1}, batch {state['next_batch'] + 1}")
    elif plan["epoch_zero"]:
        val0 = validation_loss(export, net, dist)
        state["best_val"] = val0
        write_best(val0, 0)
        if dist.rank == 0:
            print(f"epoch 0 (the untrained residual network): val {val0:.6f}")

    def write_log():
        if dist.rank == 0:
            with open(args.out + ".csv.tmp", "w") as f:
                f.write("epoch,train_loss,val_loss,best_val_loss,samples_per_s,elapsed_s\n")
                for r in log_rows:
                    f.write(",".join(str(x) for x in r) + "\n")
            os.replace(args.out + ".csv.tmp", args.out + ".csv")

    stop = {"now": False}
    for s in (signal.SIGTERM, signal.SIGINT):
        signal.signal(s, lambda *_: stop.update(now=True))
    t_run = time.perf_counter()
    steps_run = 0
    for epoch in range(state["epochs_done"], epochs):
        t_epoch = time.perf_counter()
        plan_batches = epoch_batches(export, seed, epoch, batch)
        first = state["next_batch"]
        for b in range(first, len(plan_batches)):
            group, rows, mask = plan_batches[b]
            rows = rows[mine]
            truth, target, base = export.group_rows(group, rows) if group is not None else export.fixed_rows(rows)
            frames = truth.shape[0]
            if mask is None:
                mask = teacher_mask(seed, epoch, b, frames, batch, p_truth)
            mask = mask[:, mine]
            truth, target, mask = truth.to(dist.device), target.to(dist.device), mask.to(dist.device)
            base = base.to(dist.device) if base is not None else None
            optimizer.zero_grad(set_to_none=False)
            with torch.autocast("cuda", dtype=torch.float16, enabled=amp):
                predictions = model(truth, target, mask, base)
            loss = sequence_loss(export, predictions.float(), truth)
            if not math.isfinite(float(loss)):
                raise ExportError(f"training diverged: loss {float(loss)} at epoch {epoch + 1}, batch {b + 1}; "
                                  f"the last checkpoint ({ckpt_path}) and model ({args.out}) are kept")
            if scaler:
                scaler.scale(loss).backward()
                scaler.unscale_(optimizer)
            else:
                loss.backward()
            if clip > 0:
                clip_grad_norm(params, clip)
            if scaler:
                scaler.step(optimizer)
                scaler.update()
            else:
                optimizer.step()
            state["steps"] += 1
            if average is not None:
                d = min(decay, (1.0 + state["steps"]) / (AVERAGE_WARMUP + state["steps"]))
                with torch.no_grad():
                    for a, p in zip(average, params):
                        a.add_(p.detach() - a, alpha=1 - d)
            # The global batch's loss: the mean of the ranks' (equal sizes).
            state["loss_sum"] += dist.all_sum([float(loss)])[0] / dist.world if dist.world > 1 else float(loss)
            state["next_batch"] = b + 1
            steps_run += 1
            if stop["now"] or (args.max_steps and steps_run >= args.max_steps):
                save_checkpoint()
                if dist.rank == 0:
                    print(f"stopped: checkpoint written to {ckpt_path} (epoch {epoch + 1}, batch {b + 1}); "
                          f"continue with --resume")
                dist.barrier()
                return 130 if stop["now"] else 0
        samples_per_s = (len(plan_batches) - first) * batch / max(1e-9, time.perf_counter() - t_epoch)
        train_loss = state["loss_sum"] / max(1, len(plan_batches))
        swap_average()
        val = validation_loss(export, net, dist)
        state.update(epochs_done=epoch + 1, next_batch=0, loss_sum=0.0)
        if not math.isfinite(val):
            raise ExportError(f"validation loss is not finite at epoch {epoch + 1}")
        if val < state["best_val"]:
            state.update(best_val=val, best_epoch=epoch + 1, since_best=0)
            write_best(val, epoch + 1)
        else:
            state["since_best"] += 1
        swap_average()
        elapsed = time.perf_counter() - t_run
        log_rows.append([epoch + 1, train_loss, val, state["best_val"], samples_per_s, elapsed])
        write_log()
        if dist.rank == 0:
            print(f"epoch {epoch + 1}/{epochs}  loss {train_loss:.5f}  val {val:.5f}  best {state['best_val']:.5f} "
                  f"(epoch {state['best_epoch']})  {samples_per_s:.0f} samples/s ({dist.world} process"
                  f"{'es' if dist.world > 1 else ''})", flush=True)
        save_checkpoint()
        if patience > 0 and state["since_best"] >= patience:
            if dist.rank == 0:
                print(f"early stop: no better validation loss for {patience} epochs (best {state['best_val']:.6f} "
                      f"at epoch {state['best_epoch']})")
            break
    if dist.rank == 0:
        print(f"best validation loss {state['best_val']:.6f} at epoch {state['best_epoch']}; model: {args.out}")
    dist.barrier()
    return 0


# ------------------------------------------------------------------------------- predict, bench

def cmd_predict(args):
    export = Export(args.export)
    net, _, _ = load_model(args.model)
    out, total, count = {}, 0.0, 0
    with torch.no_grad():
        for g in export.val_groups:
            truth, target, base = export.group_rows(g, np.arange(g["count"]))
            predictions = net(truth, target, None, base)  # (L-1, n, D)
            total += float(sequence_loss(export, predictions, truth)) * g["count"]
            count += g["count"]
            out[g["name"] + ".predictions"] = predictions.permute(1, 0, 2).contiguous().numpy()
    artn_torch.write_safetensors(args.out, out, {"val_loss": repr(total / count)})
    print(json.dumps({"val_loss": total / count, "groups": len(export.val_groups), "sequences": count}))
    return 0


def cmd_bench(args):
    """Samples/s of args.steps training steps after one warm-up (this process's share of the
    global batch under torchrun; rank 0 prints the global rate)."""
    export = Export(args.export)
    dist = Distributed("cpu")
    torch.set_num_threads(args.threads)
    net, _, _ = load_model(os.path.join(args.export, export.manifest["init_model"]))
    model = torch.nn.parallel.DistributedDataParallel(net) if dist.world > 1 else net
    batch = export.manifest["train"]["batch"]
    local = batch // dist.world
    mine = slice(dist.rank * local, (dist.rank + 1) * local)
    optimizer = torch.optim.AdamW(net.parameters(), lr=5e-4)
    batches = epoch_batches(export, 1, 0, batch)

    def step(b):
        group, rows, _ = batches[b % len(batches)]
        rows = rows[mine]
        truth, target, base = export.group_rows(group, rows) if group is not None else export.fixed_rows(rows)
        mask = teacher_mask(1, 0, b, truth.shape[0], batch, 0.2)[:, mine]
        optimizer.zero_grad()
        sequence_loss(export, model(truth, target, mask, base), truth).backward()
        clip_grad_norm(list(net.parameters()), 5.0)
        optimizer.step()

    step(0)
    dist.barrier()
    start = time.perf_counter()
    frames = 0
    for b in range(1, args.steps + 1):
        step(b)
        frames += batches[b % len(batches)][0]["frames"] if export.variable else export.frames
    dist.barrier()
    elapsed = time.perf_counter() - start
    if dist.rank == 0:
        print(json.dumps({"samples_per_s": args.steps * batch / elapsed, "processes": dist.world,
                          "steps": args.steps, "mean_frames": frames / args.steps, "step_s": elapsed / args.steps}))
    return 0


# ------------------------------------------------------------------------------- self-tests

PARITY_TOLERANCE = 1e-4      # normalized units: max |C++ - torch| over every predicted value
DDP_TOLERANCE = 1e-5         # max |w_2proc - w_1proc| relative to max |w|, after a few steps
TEST_HIDDEN = 16             # small network: the tests run in seconds
CXX_TOLERANCE = 1e-3         # max |w_torch - w_C++| over the largest weight move of the epoch
# The small run of the checks: what `inbetween train` takes (CXX_FLAGS) and the export's own.
CXX_FLAGS = ["--fps", "30", "--frames", "12", "--min-frames", "5", "--stride", "10",
             "--hidden", str(TEST_HIDDEN), "--test-clip", "08.bvh", "--validation-clip", "09.bvh",
             "--average", "0.99", "--lr", "0.003"]
TEST_EXPORT_FLAGS = CXX_FLAGS + ["--epochs", "3", "--export-epochs", "2"]


def run(cmd, env=None):
    r = subprocess.run(cmd, capture_output=True, text=True, env=env)
    if r.returncode != 0:
        raise ExportError(f"{' '.join(cmd)} exited {r.returncode}:\n{r.stdout}{r.stderr}")
    return r.stdout


def weights_of(path):
    tensors, _ = artn_torch.read_safetensors(path)
    return {k: np.array(v, dtype=np.float64) for k, v in tensors.items()}


def test_export(args, name, *extra):
    """The checks' export; `extra` flags replace TEST_EXPORT_FLAGS' --epochs/--export-epochs."""
    folder = os.path.join(args.workdir, name)
    flags = CXX_FLAGS + list(extra) if extra else TEST_EXPORT_FLAGS
    run([args.inbetween, "dataset", os.path.join(args.data, "martial"), "--export", folder] + flags)
    return folder


# Debian's torch 1.13 under Python 3.11: torchrun's default --redirects 0 / --tee 0 do not parse
# (Python 3.11's IntFlag no longer lists the zero member), so the launcher fails before starting
# any process; 1 (stdout) parses.
TORCHRUN_OUTPUT_FLAGS = ["--redirects", "1", "--tee", "1"]


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def torchrun(nproc, argv):
    """torchrun with N processes on this machine (as python3 -m torch.distributed.run), on a free
    port rather than --standalone's fixed 29400, so that runs at the same time do not meet."""
    env = dict(os.environ, OMP_NUM_THREADS="1")
    return run([sys.executable, "-m", "torch.distributed.run", "--nnodes=1", f"--nproc_per_node={nproc}",
                "--master_addr=127.0.0.1", f"--master_port={free_port()}"] + TORCHRUN_OUTPUT_FLAGS + argv, env)


def selftest_parity(args):
    folder = test_export(args, "export-parity")
    model = os.path.join(args.workdir, "parity.safetensors")
    run([sys.executable, __file__, "train", folder, "--out", model, "--epochs", "2"])
    ours = os.path.join(args.workdir, "torch-predictions.safetensors")
    theirs = os.path.join(args.workdir, "cxx-predictions.safetensors")
    print(run([sys.executable, __file__, "predict", folder, "--model", model, "--out", ours]).strip())
    print(run([args.predict, "--model", model, "--export", folder, "--out", theirs]).strip())
    a, _ = artn_torch.read_safetensors(ours)
    b, _ = artn_torch.read_safetensors(theirs)
    if sorted(a) != sorted(b):
        print(f"groups differ: torch {sorted(a)[:3]}..., C++ {sorted(b)[:3]}...")
        return 1
    worst = max(float(np.max(np.abs(np.asarray(a[k], np.float64) - np.asarray(b[k], np.float64)))) for k in a)
    trained = weights_of(model)["d1.2.weight"]
    print(f"runtime parity: {len(a)} validation groups, max |C++ - torch| = {worst:.3e} normalized units "
          f"(tolerance {PARITY_TOLERANCE:g}); d1.2 max |w| {np.max(np.abs(trained)):.3e}")
    return 0 if worst <= PARITY_TOLERANCE and np.max(np.abs(trained)) > 0 else 1


def selftest_ddp(args):
    folder = test_export(args, "export-ddp")
    one = os.path.join(args.workdir, "one.safetensors")
    two = os.path.join(args.workdir, "two.safetensors")
    steps = ["--max-steps", "4"]
    run([sys.executable, __file__, "train", folder, "--out", one] + steps)
    torchrun(2, [__file__, "train", folder, "--out", two] + steps)
    w1 = torch.load(one + ".ckpt.pt")["weights"]
    w2 = torch.load(two + ".ckpt.pt")["weights"]
    w0, _, _ = load_model(os.path.join(folder, "init.safetensors"))
    moved = max(float((a - b).abs().max()) for a, b in zip(w1, w0.parameters()))
    scale = max(float(a.abs().max()) for a in w1)
    worst = max(float((a - b).abs().max()) for a, b in zip(w1, w2))
    print(f"DDP: 2 processes × 16 against 1 × 32, 4 steps: max |w2 - w1| / max |w| = {worst / scale:.3e} "
          f"(tolerance {DDP_TOLERANCE:g}); the weights moved by {moved:.3e}")
    return 0 if worst / scale <= DDP_TOLERANCE and moved > 100 * worst else 1


def selftest_resume(args):
    folder = test_export(args, "export-resume")
    straight = os.path.join(args.workdir, "straight.safetensors")
    resumed = os.path.join(args.workdir, "resumed.safetensors")
    run([sys.executable, __file__, "train", folder, "--out", straight, "--epochs", "2"])
    run([sys.executable, __file__, "train", folder, "--out", resumed, "--epochs", "2", "--max-steps", "3"])
    run([sys.executable, __file__, "train", folder, "--out", resumed, "--epochs", "2", "--resume"])
    a, b = torch.load(straight + ".ckpt.pt"), torch.load(resumed + ".ckpt.pt")
    worst = max(float((x - y).abs().max()) for x, y in zip(a["weights"], b["weights"]))
    worst_avg = max(float((x - y).abs().max()) for x, y in zip(a["average"], b["average"]))
    same_model = all(np.array_equal(v, weights_of(resumed)[k]) for k, v in weights_of(straight).items())
    print(f"resume: stopped after 3 steps and resumed: max |Δw| = {worst:.3e}, max |Δw̄| = {worst_avg:.3e}, "
          f"best model files equal: {same_model}, states {a['state']} / {b['state']}")
    trained = a["state"]["best_epoch"] > 0  # else the best model files are both INTER's
    return 0 if worst == 0 and worst_avg == 0 and same_model and trained and a["state"] == b["state"] else 1


def selftest_cxx(args):
    """torch_train.py and `inbetween train` on the same flags for one epoch: the same schedule
    (train()'s batches and masks, exported), so the same weights up to float rounding."""
    folder = test_export(args, "export-cxx", "--epochs", "1", "--export-epochs", "1")
    model = os.path.join(args.workdir, "cxx.safetensors")
    cxx_out = run([args.inbetween, "train", os.path.join(args.data, "martial")] + CXX_FLAGS +
                  ["--epochs", "1", "--no-select", "--out", model])
    ours = os.path.join(args.workdir, "torch.safetensors")
    torch_out = run([sys.executable, __file__, "train", folder, "--out", ours])
    c, _ = artn_torch.read_safetensors(model + ".ckpt")
    t = torch.load(ours + ".ckpt.pt")
    init, _ = artn_torch.read_safetensors(os.path.join(folder, "init.safetensors"))
    worst = max(float(np.max(np.abs(np.asarray(c[n], np.float64) - w.numpy()))) for n, w in zip(t["names"], t["weights"]))
    moved = max(float(np.max(np.abs(np.asarray(c[n], np.float64) - init[n]))) for n in t["names"])
    val_cxx = float(re.search(r"epoch 1/1 .*? val ([0-9.]+)", cxx_out).group(1))
    val_torch = float(re.search(r"epoch 1/1 .*? val ([0-9.]+)", torch_out).group(1))
    print(f"C++ trainer against torch_train.py, one epoch ({t['state']['steps']} steps): max |w_torch - w_C++| = "
          f"{worst:.3e}, {worst / moved:.2e} of the largest move {moved:.3e} (tolerance {CXX_TOLERANCE:g}); "
          f"validation loss {val_cxx} and {val_torch}")
    return 0 if worst <= CXX_TOLERANCE * moved and abs(val_cxx - val_torch) <= 1e-5 * val_cxx else 1


def skip_or_fail(message):
    """What a selftest without its prerequisites returns: a skip (ctest's 77), a failure under CI=true."""
    if os.environ.get("CI") != "true":
        print(f"SKIP: {message} (set CI=true to make this a failure)")
        return EXIT_SKIP
    print(message)
    return 1


def cmd_selftest(args):
    if torch is None:
        return skip_or_fail(f"{sys.executable} cannot import numpy and torch: {artn_torch.TORCH_IMPORT_ERROR}")
    if not os.path.isdir(os.path.join(args.data, "martial")):
        return skip_or_fail(f"{args.data}/martial: the shared data is missing")
    os.makedirs(args.workdir, exist_ok=True)
    code = {"parity": selftest_parity, "ddp": selftest_ddp, "resume": selftest_resume,
            "cxx": selftest_cxx}[args.which](args)
    print(f"torch_train {args.which}: {'ok' if code == 0 else 'FAILED'}")
    return code


# ------------------------------------------------------------------------------- main

def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("train", help="train on an export (one process or under torchrun)")
    p.add_argument("export")
    p.add_argument("--out", required=True)
    p.add_argument("--epochs", type=int)
    p.add_argument("--batch", type=int, help="the global minibatch (default: the export's)")
    p.add_argument("--lr", type=float)
    p.add_argument("--patience", type=int)
    p.add_argument("--average", type=float)
    p.add_argument("--resume", action="store_true")
    p.add_argument("--max-steps", type=int, default=0, help="checkpoint and stop after this many steps")
    p.add_argument("--amp", action="store_true", help="float16 autocast on CUDA (weights stay float32)")
    p.add_argument("--device", choices=["auto", "cpu", "cuda"], default="auto")
    p.add_argument("--threads", type=int, default=1)
    p = sub.add_parser("predict")
    p.add_argument("export")
    p.add_argument("--model", required=True)
    p.add_argument("--out", required=True)
    p = sub.add_parser("bench")
    p.add_argument("export")
    p.add_argument("--steps", type=int, default=5)
    p.add_argument("--threads", type=int, default=1)
    p = sub.add_parser("selftest")
    p.add_argument("which", choices=["parity", "ddp", "resume", "cxx"])
    p.add_argument("--inbetween", required=True)
    p.add_argument("--predict", required=True)
    p.add_argument("--data", required=True)
    p.add_argument("--workdir", required=True)
    args = parser.parse_args(argv)
    for name in ("epochs", "batch", "patience", "threads", "steps", "max_steps"):
        if getattr(args, name, None) is not None and getattr(args, name) < (0 if name in ("patience", "max_steps") else 1):
            parser.error(f"--{name.replace('_', '-')} must be at least {0 if name in ('patience', 'max_steps') else 1}")
    if getattr(args, "average", None) is not None and not 0 <= args.average < 1:
        parser.error("--average must be in [0, 1)")
    if args.command == "selftest":
        return cmd_selftest(args)
    if torch is None:
        print(f"{sys.executable} cannot import numpy and torch: {artn_torch.TORCH_IMPORT_ERROR}", file=sys.stderr)
        return 1
    try:
        return {"train": cmd_train, "predict": cmd_predict, "bench": cmd_bench}[args.command](args)
    except (ExportError, artn_torch.FormatError, OSError, KeyError) as e:
        print(f"torch_train {args.command}: {e}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
