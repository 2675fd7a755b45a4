#!/usr/bin/python3
"""PyTorch reference of ARTN (docs/artn.md), for parity tests against core/nn and for the training
speed reference; tools/torch_train.py trains it. Not a trainer and not a dependency of the C++ build: run it with /usr/bin/python3
(Debian's python3-torch, torch 1.13, numpy).

Subcommands
  parity --model M --batch B --expect E [--tol T]
      Loads the C++ weights, runs forward + backward in float64 and compares the C++ results
      (loss, predictions, every parameter gradient) tensor by tensor. Exit 0 = all within T.
  check --dump EXE --workdir DIR
      What ctest runs: EXE (tools/artn_parity_dump) writes fixtures for a small and the paper
      shape, in double and float, then `parity` checks each; two deliberately corrupted fixtures
      must FAIL parity. Exit 77 (skip) when torch is missing, unless CI=true (then exit 1).
  bench --frames F [--batch 32] --threads N [--steps K]
      Times training steps (forward + backward + Adam, lr 5e-4, float32) at D=66, H=512 and
      prints one JSON line {"samples_per_s", "threads", "frames", "step_s"}.
  infer --frames F [--threads N] [--repeats R]
      Times the inference of one transition (B = 1, float32); prints one JSON line with "ms".

Fixture layout (written by tools/artn_parity_dump.cpp; names and shapes are the contract)
  model.safetensors   every parameter of docs/artn.md under its name, F64 (double run) or F32.
  batch.safetensors   truth (f, B, D): truth[t, b] = frame t+1 of sequence b, normalized units
                      target (B, D): the conditioning target c of each sequence
                      teacher_mask (f, B) U8: row t <-> frame t+1; 1 = feed the ground truth at
                      that step, 0 = feed the model's own prediction; only rows 1 .. f-2 are read.
  expect.safetensors  loss (): the training loss under teacher_mask
                      grad.<name>: d loss / d <name> for every parameter, shape of the parameter
                      free_predictions (f-1, B, D): inference output î_2 .. î_f (all m_t = 0)
                      loss_free (): the loss of free_predictions
                      predictions (f-1, B, D), optional: î_2 .. î_f under teacher_mask
  The (f, B, D) layout is the C++ column-major (D, f*B) matrix read as row-major bytes.

Error measure (named constants below): per tensor, max |C++ - torch| divided by the tensor's
scale, where the scale of a gradient is max |torch gradient| and the scale of predictions and
losses is max(max |torch value|, 1 normalized feature unit).
"""

import argparse
import json
import os
import struct
import subprocess
import sys
import time


def _apply_threads_before_torch(argv):
    """OpenBLAS and OpenMP read their thread counts when they load, so `--threads N` has to be
    in the environment before `import torch`. OpenMP threads that spin after torch's element-wise
    loops steal the cores OpenBLAS's own threads need: with 2 threads on 2 cores a training step
    took 11.3 s with the default wait policy and 4.3 s with PASSIVE (loaded machine)."""
    os.environ.setdefault("OMP_WAIT_POLICY", "PASSIVE")
    if not argv or argv[0] not in ("bench", "infer"):
        return
    value = "1"  # the --threads default of bench and infer
    for k, arg in enumerate(argv):
        if arg == "--threads" and k + 1 < len(argv):
            value = argv[k + 1]
        elif arg.startswith("--threads="):
            value = arg.split("=", 1)[1]
    if value.isdigit() and int(value) >= 1:
        for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
            os.environ[var] = value


_apply_threads_before_torch(sys.argv[1:])

try:
    import numpy as np
    import torch
    import torch.nn as nn
    import torch.nn.functional as F

    TORCH_IMPORT_ERROR = None
except ImportError as error:  # reported by main(): every subcommand needs numpy and torch
    np = torch = None
    TORCH_IMPORT_ERROR = error

LEAKY_SLOPE = 0.01                 # docs/artn.md: act(x) = leaky_relu(x, 0.01)
LEARNING_RATE = 5e-4               # bench: Adam step size
TEACHER_FORCING_PROBABILITY = 0.2  # paper §5.2: P(m_t = 1)
DEFAULT_TOLERANCE = 1e-4           # parity: max error / scale
PREDICTION_SCALE_FLOOR = 1.0       # normalized feature units
GRADIENT_SCALE_FLOOR = 1e-30       # only guards a division by an all-zero gradient
EXIT_SKIP = 77                     # ctest SKIP_RETURN_CODE


# ------------------------------------------------------------------------------- safetensors

_DTYPES = {"F16": "<f2", "F32": "<f4", "F64": "<f8", "I32": "<i4", "I64": "<i8", "U8": "u1"}
_MAX_HEADER_BYTES = 100_000_000


class FormatError(Exception):
    pass


def read_safetensors(path):
    """Returns ({name: np.ndarray}, {key: str}); raises FormatError naming the file and tensor."""
    with open(path, "rb") as f:
        data = f.read()
    if len(data) < 8:
        raise FormatError(f"{path}: {len(data)} bytes, shorter than the 8-byte header length")
    (n,) = struct.unpack("<Q", data[:8])
    if n > _MAX_HEADER_BYTES or n > len(data) - 8:
        raise FormatError(f"{path}: header length {n} does not fit the {len(data)}-byte file")
    try:
        header = json.loads(data[8:8 + n].decode("utf-8"),
                            object_pairs_hook=_reject_duplicate_keys)
    except (ValueError, UnicodeDecodeError) as e:
        raise FormatError(f"{path}: header is not JSON: {e}") from None
    if not isinstance(header, dict):
        raise FormatError(f"{path}: header is not a JSON object")
    body = data[8 + n:]
    metadata = header.pop("__metadata__", {})
    if not isinstance(metadata, dict) or not all(isinstance(v, str) for v in metadata.values()):
        raise FormatError(f"{path}: __metadata__ must map strings to strings")
    tensors, spans = {}, []
    for name, info in header.items():
        where = f"{path}: tensor {name!r}"
        try:
            dtype = np.dtype(_DTYPES[info["dtype"]])
            shape = [int(d) for d in info["shape"]]
            begin, end = (int(x) for x in info["data_offsets"])
        except (KeyError, TypeError, ValueError):
            raise FormatError(f"{where}: needs dtype (one of {sorted(_DTYPES)}), shape and "
                              f"data_offsets") from None
        count = int(np.prod(shape, dtype=np.int64))
        if min(shape, default=0) < 0 or not 0 <= begin <= end <= len(body) or \
                count * dtype.itemsize != end - begin:
            raise FormatError(f"{where}: shape {shape} of {info['dtype']} does not match "
                              f"data_offsets [{begin}, {end}] in {len(body)} data bytes")
        tensors[name] = np.frombuffer(body, dtype=dtype, count=count, offset=begin).reshape(shape)
        spans.append((begin, end, name))
    covered = 0
    for begin, end, name in sorted(spans):
        if begin != covered:
            raise FormatError(f"{path}: tensor {name!r} does not start where the previous ends")
        covered = end
    if covered != len(body):
        raise FormatError(f"{path}: {len(body) - covered} data bytes not covered by any tensor")
    return tensors, metadata


def _reject_duplicate_keys(pairs):
    keys = [k for k, _ in pairs]
    if len(keys) != len(set(keys)):
        raise ValueError(f"duplicate key among {keys}")
    return dict(pairs)


def write_safetensors(path, tensors, metadata=None):
    """Same layout as core/safetensors: names sorted, header padded with spaces to 8 bytes;
    written to path + '.tmp' and renamed."""
    names = {np.dtype(code).name: name for name, code in _DTYPES.items()}
    header, blobs, offset = {}, [], 0
    if metadata:
        header["__metadata__"] = {str(k): str(v) for k, v in metadata.items()}
    for name in sorted(tensors):
        a = np.ascontiguousarray(tensors[name])
        raw = a.astype(a.dtype.newbyteorder("<"), copy=False).tobytes()
        header[name] = {"dtype": names[a.dtype.name], "shape": list(a.shape),
                        "data_offsets": [offset, offset + len(raw)]}
        blobs.append(raw)
        offset += len(raw)
    text = json.dumps(header, separators=(",", ":")).encode("utf-8")
    text += b" " * (-len(text) % 8)
    tmp = str(path) + ".tmp"
    with open(tmp, "wb") as f:
        f.write(struct.pack("<Q", len(text)) + text + b"".join(blobs))
    os.replace(tmp, path)


# ------------------------------------------------------------------------------- the network

if torch is not None:

    def encode(layers, x):
        """E1/E2/E3: leaky_relu after both layers."""
        for layer in layers:
            x = F.leaky_relu(layer(x), LEAKY_SLOPE)
        return x

    class LSTMCell(nn.Module):
        """PyTorch's LSTM cell with one bias: gate rows [i f g o]."""

        def __init__(self, input_size, hidden):
            super().__init__()
            self.hidden = hidden
            self.weight_ih = nn.Parameter(torch.empty(4 * hidden, input_size))  # (4H, 3E)
            self.weight_hh = nn.Parameter(torch.empty(4 * hidden, hidden))      # (4H, H)
            self.bias = nn.Parameter(torch.empty(4 * hidden))                    # (4H)

        def forward(self, x, h, c, tta=None):
            g = F.linear(x, self.weight_ih, self.bias) + F.linear(h, self.weight_hh)  # (B, 4H)
            if tta is not None:
                g = g + tta  # (4H): the step's time-to-arrival row
            i, f, gg, o = g.chunk(4, dim=1)
            c = torch.sigmoid(f) * c + torch.sigmoid(i) * torch.tanh(gg)
            h = torch.sigmoid(o) * torch.tanh(c)
            return h, c

    class ARTN(nn.Module):
        """docs/artn.md, parameter for parameter (state_dict keys = safetensors names)."""

        def __init__(self, D=66, H=512, E=512, dec1=256, dec2=128, tta=0):
            super().__init__()
            self.D, self.H, self.T = D, H, tta
            self.init = nn.Linear(D, 2 * H)
            self.e1 = nn.ModuleList([nn.Linear(D, E), nn.Linear(E, E)])
            self.e2 = nn.ModuleList([nn.Linear(D, E), nn.Linear(E, E)])
            self.e3 = nn.ModuleList([nn.Linear(D, E), nn.Linear(E, E)])
            self.lstm = LSTMCell(3 * E, H)
            self.d1 = nn.ModuleList([nn.Linear(H, dec1), nn.Linear(dec1, dec2), nn.Linear(dec2, D)])
            if tta > 0:  # docs/artn.md "Time to arrival": (T, 4H), row k added to the gates
                self.lstm.tta = nn.Parameter(torch.zeros(tta, 4 * H))

        @staticmethod
        def shape_from_state(state):
            """(D, H, E, dec1, dec2) read off the parameter shapes."""
            D = state["init.weight"].shape[1]
            H = state["lstm.weight_hh"].shape[1]
            E = state["e1.0.weight"].shape[0]
            T = state["lstm.tta"].shape[0] if "lstm.tta" in state else 0
            return D, H, E, state["d1.0.weight"].shape[0], state["d1.1.weight"].shape[0], T

        def reset_parameters(self, seed):
            """docs/artn.md "Initialisation" (torch's RNG, so not the C++ values)."""
            g = torch.Generator().manual_seed(seed)

            def uniform_(t, bound):
                with torch.no_grad():
                    t.copy_(torch.rand(t.shape, generator=g, dtype=t.dtype) * (2 * bound) - bound)

            for layers in (self.e1, self.e2, self.e3, self.d1[:2]):
                for layer in layers:
                    uniform_(layer.weight, (6.0 / layer.weight.shape[1]) ** 0.5)
            for layer in (self.d1[2], self.init):
                uniform_(layer.weight, (6.0 / sum(layer.weight.shape)) ** 0.5)
            for t in (self.lstm.weight_ih, self.lstm.weight_hh, self.lstm.bias):
                uniform_(t, 1.0 / self.H ** 0.5)
            with torch.no_grad():
                for layers in (self.e1, self.e2, self.e3, self.d1, [self.init]):
                    for layer in layers:
                        layer.bias.zero_()
                self.lstm.bias[self.H:2 * self.H] = 1.0

        def forward(self, truth, target, mask=None, base=None):
            """truth (f, B, D): i_1 .. i_f (only i_1 is read when mask is None); target (B, D);
            mask (f, B) bool, row t <-> frame t+1, or None for free running; base (f, B, D):
            INTER's normalized frames (residual mode: î_{t+1} = base_{t+1} + D1(h_t)), or None.
            With a time-to-arrival table the step t adds row min(f - t - 1, T - 1) to its gates.
            Returns î_2 .. î_f, (f-1, B, D). Fed-back predictions are NOT detached."""
            H = self.H
            frames = truth.shape[0]
            z = self.init(truth[0])
            h, c = torch.tanh(z[:, :H]), z[:, H:]
            e2 = encode(self.e2, target)
            x = truth[0]
            predictions = []
            for t in range(1, truth.shape[0]):  # step t feeds x_t, predicts î_{t+1}
                if t >= 2:
                    x = predictions[-1]
                    if mask is not None:
                        x = torch.where(mask[t - 1].unsqueeze(1), truth[t - 1], x)
                e1 = encode(self.e1, x)
                e3 = encode(self.e3, x - target)
                tta = self.lstm.tta[min(frames - t - 1, self.T - 1)] if self.T > 0 else None
                h, c = self.lstm(torch.cat([e1, e2, e3], dim=1), h, c, tta)
                d = h
                for k, layer in enumerate(self.d1):
                    d = layer(d)
                    if k < 2:
                        d = F.leaky_relu(d, LEAKY_SLOPE)
                predictions.append((x if base is None else base[t]) + d)
            return torch.stack(predictions)

    def sequence_loss(predictions, truth):
        """Mean over t = 2 .. f, batch and D of (î_t - i_t)²."""
        return ((predictions - truth[1:]) ** 2).mean()


# ------------------------------------------------------------------------------- parity

def _error(cxx, ref, floor):
    cxx = np.asarray(cxx, dtype=np.float64)
    ref = np.asarray(ref, dtype=np.float64)
    max_abs = float(np.max(np.abs(cxx - ref))) if ref.size else 0.0
    scale = max(float(np.max(np.abs(ref))) if ref.size else 0.0, floor)
    return max_abs, scale, max_abs / scale


def run_parity(model_path, batch_path, expect_path, tol, out=sys.stdout):
    """Prints the comparison table; returns True when every tensor is within tol."""
    torch.set_default_dtype(torch.float64)
    weights, _ = read_safetensors(model_path)
    batch, _ = read_safetensors(batch_path)
    expect, expect_meta = read_safetensors(expect_path)

    model = ARTN(*ARTN.shape_from_state(weights)).double()
    names = [n for n, _ in model.named_parameters()]
    missing = sorted(set(names) - set(weights))
    extra = sorted(set(weights) - set(names))
    if missing or extra:
        print(f"{model_path}: missing parameters {missing}, unknown tensors {extra}", file=out)
        return False
    model.load_state_dict({n: torch.from_numpy(np.array(weights[n], dtype=np.float64))
                           for n in names}, strict=True)

    truth = torch.from_numpy(np.array(batch["truth"], dtype=np.float64))         # (f, B, D)
    target = torch.from_numpy(np.array(batch["target"], dtype=np.float64))       # (B, D)
    mask = torch.from_numpy(np.array(batch["teacher_mask"], dtype=np.uint8) != 0)  # (f, B)
    f, B, D = truth.shape
    if target.shape != (B, D) or mask.shape != (f, B) or D != model.D:
        print(f"{batch_path}: truth {tuple(truth.shape)}, target {tuple(target.shape)}, "
              f"teacher_mask {tuple(mask.shape)} do not fit D = {model.D}", file=out)
        return False

    predictions = model(truth, target, mask)
    loss = sequence_loss(predictions, truth)
    loss.backward()
    with torch.no_grad():
        free = model(truth, target, None)
        loss_free = sequence_loss(free, truth)

    reference = {"loss": (loss.detach(), PREDICTION_SCALE_FLOOR),
                 "loss_free": (loss_free, PREDICTION_SCALE_FLOOR),
                 "free_predictions": (free, PREDICTION_SCALE_FLOOR),
                 "predictions": (predictions.detach(), PREDICTION_SCALE_FLOOR)}
    for name, p in model.named_parameters():
        reference["grad." + name] = (p.grad, GRADIENT_SCALE_FLOOR)
    optional = {"predictions"}

    ok = True
    label = expect_meta.get("config", expect_path)
    print(f"parity {label}: D={D} H={model.H} f={f} B={B}, teacher-forced steps "
          f"{int(mask[1:f - 1].sum())}/{(f - 2) * B}, tolerance {tol:g}", file=out)
    print(f"  {'tensor':<26} {'shape':<16} {'max abs diff':>13} {'scale':>11} {'rel':>10}",
          file=out)
    for name in sorted(set(reference) | set(expect)):
        if name not in reference:
            print(f"  {name:<26} unknown tensor in {expect_path}", file=out)
            ok = False
            continue
        if name not in expect:
            if name not in optional:
                print(f"  {name:<26} MISSING from {expect_path}", file=out)
                ok = False
            continue
        ref, floor = reference[name]
        ref = ref.numpy()
        got = expect[name]
        if tuple(got.shape) != tuple(ref.shape):
            print(f"  {name:<26} shape {tuple(got.shape)} but torch has {tuple(ref.shape)}",
                  file=out)
            ok = False
            continue
        max_abs, scale, rel = _error(got, ref, floor)
        bad = not rel <= tol  # NaN fails too
        ok &= not bad
        print(f"  {name:<26} {str(tuple(ref.shape)):<16} {max_abs:13.3e} {scale:11.3e} "
              f"{rel:10.2e}{'  FAIL' if bad else ''}", file=out)
    print(f"  => {'ok' if ok else 'FAILED'}", file=out)
    return ok


def cmd_parity(args):
    try:
        return 0 if run_parity(args.model, args.batch, args.expect, args.tol) else 1
    except (FormatError, KeyError, OSError) as e:
        print(f"parity: {e}", file=sys.stderr)
        return 1


# Fixtures `check` asks the dump for: (name, dump flags, tolerance). Measured maxima (rel):
# double 6e-16 (small), 1.3e-15 (paper); float 2.8e-7 (small), 8.3e-7 (paper, B = 8): the
# tolerances leave more than 100x headroom. Paper float runs at B = 8 (packed AVX-512 kernels)
# and B = 3 (row-major kernels), see ArtnWorkspace::kPackedMinBatch.
DOUBLE_TOLERANCE = 1e-12
FLOAT_TOLERANCE = 1e-4
CHECK_CONFIGS = [
    ("small-double", ["--shape", "small", "--scalar", "double"], DOUBLE_TOLERANCE),
    ("small-float", ["--shape", "small", "--scalar", "float"], FLOAT_TOLERANCE),
    ("paper-double", ["--shape", "paper", "--scalar", "double"], DOUBLE_TOLERANCE),
    ("paper-float", ["--shape", "paper", "--scalar", "float"], FLOAT_TOLERANCE),
    ("paper-float-b3", ["--shape", "paper", "--scalar", "float", "--batch", "3"], FLOAT_TOLERANCE),
]
# Negative controls: parity must reject these (one gradient element's sign, one weight).
CHECK_CORRUPTED = [
    ("small-double-grad-sign", ["--shape", "small", "--scalar", "double",
                                "--corrupt", "grad-sign"], FLOAT_TOLERANCE),
    ("small-double-weight", ["--shape", "small", "--scalar", "double",
                             "--corrupt", "weight"], FLOAT_TOLERANCE),
]


def cmd_check(args):
    os.makedirs(args.workdir, exist_ok=True)
    failures = []
    for name, flags, tol, must_pass in ([c + (True,) for c in CHECK_CONFIGS] +
                                        [c + (False,) for c in CHECK_CORRUPTED]):
        folder = os.path.join(args.workdir, name)
        os.makedirs(folder, exist_ok=True)
        dump = subprocess.run([args.dump, "--out", folder, "--config", name] + flags,
                              capture_output=True, text=True)
        if dump.returncode != 0:
            print(f"{name}: {args.dump} failed:\n{dump.stdout}{dump.stderr}")
            failures.append(name)
            continue
        sys.stdout.write(dump.stdout)
        ok = run_parity(os.path.join(folder, "model.safetensors"),
                        os.path.join(folder, "batch.safetensors"),
                        os.path.join(folder, "expect.safetensors"), tol)
        if ok != must_pass:
            print(f"{name}: parity {'failed' if must_pass else 'PASSED a corrupted fixture'}")
            failures.append(name)
        elif not must_pass:
            print(f"{name}: corrupted fixture rejected, as it must be")
    print("torch_parity:", "FAILED " + ", ".join(failures) if failures else "all ok")
    return 1 if failures else 0


# ------------------------------------------------------------------------------- timing

def _paper_model(seed, hidden=512):
    model = ARTN(H=hidden, E=hidden)  # D = 66; the paper's H = E = 512
    model.reset_parameters(seed)
    return model


def bench_lengths(frames, min_frames, steps):
    """The lengths of the timed steps: f every step, or (--min-frames) steps spread evenly over
    min_frames … frames, as bench/bench_train.cpp spreads them."""
    if min_frames <= 0 or steps == 1:
        return [frames] * steps
    return [min_frames + round((frames - min_frames) * s / (steps - 1)) for s in range(steps)]


def cmd_bench(args):
    torch.set_num_threads(args.threads)
    torch.manual_seed(args.seed)
    model = _paper_model(args.seed, args.hidden)
    optimizer = torch.optim.Adam(model.parameters(), lr=LEARNING_RATE)
    truth_all = torch.randn(args.frames, args.batch, model.D)
    target = torch.randn(args.batch, model.D)
    mask_all = torch.rand(args.frames, args.batch) < TEACHER_FORCING_PROBABILITY

    def step(f):
        truth, mask = truth_all[:f], mask_all[:f]
        optimizer.zero_grad(set_to_none=False)
        loss = sequence_loss(model(truth, target, mask), truth)
        loss.backward()
        optimizer.step()

    lengths = bench_lengths(args.frames, args.min_frames, args.steps)
    for _ in range(args.warmup):
        step(args.frames)
    start = time.perf_counter()
    for f in lengths:
        step(f)
    elapsed = time.perf_counter() - start
    step_s = elapsed / args.steps
    print(json.dumps({"samples_per_s": args.batch / step_s, "threads": args.threads,
                      "frames": args.frames, "min_frames": args.min_frames, "hidden": args.hidden,
                      "step_s": step_s}))
    return 0


def cmd_infer(args):
    torch.set_num_threads(args.threads)
    torch.manual_seed(args.seed)
    model = _paper_model(args.seed)
    first = torch.randn(args.frames, 1, model.D)  # only frame 0 (i_1) is read
    target = torch.randn(1, model.D)
    times_ms = []
    with torch.no_grad():
        for k in range(args.repeats + 1):
            start = time.perf_counter()
            model(first, target, None)
            if k > 0:  # the first run warms up
                times_ms.append((time.perf_counter() - start) * 1e3)
    print(json.dumps({"ms": float(np.median(times_ms)), "frames": args.frames,
                      "threads": args.threads, "batch": 1}))
    return 0


# ------------------------------------------------------------------------------- main

def main(argv):
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    sub = parser.add_subparsers(dest="command", required=True)
    p = sub.add_parser("parity", help="compare C++ outputs and gradients with torch (float64)")
    p.add_argument("--model", required=True)
    p.add_argument("--batch", required=True)
    p.add_argument("--expect", required=True)
    p.add_argument("--tol", type=float, default=DEFAULT_TOLERANCE)
    p = sub.add_parser("check", help="dump fixtures with the C++ program and check them all")
    p.add_argument("--dump", required=True, help="path of the artn_parity_dump executable")
    p.add_argument("--workdir", required=True)
    for name in ("bench", "infer"):
        p = sub.add_parser(name)
        p.add_argument("--frames", type=int, required=True)
        p.add_argument("--threads", type=int, default=1)
        p.add_argument("--seed", type=int, default=1)
        if name == "bench":
            p.add_argument("--batch", type=int, default=32)
            p.add_argument("--steps", type=int, default=5)
            p.add_argument("--warmup", type=int, default=1)
            p.add_argument("--hidden", type=int, default=512, help="H = E (the shipped general model: 256)")
            p.add_argument("--min-frames", type=int, default=0,
                           help="spread the timed steps' lengths over min … frames (0: frames only)")
        else:
            p.add_argument("--repeats", type=int, default=20)
    args = parser.parse_args(argv)
    if getattr(args, "frames", 2) < 2 or getattr(args, "threads", 1) < 1 or \
            getattr(args, "steps", 1) < 1 or getattr(args, "repeats", 1) < 1:
        parser.error("need --frames >= 2, --threads >= 1, --steps >= 1, --repeats >= 1")

    if torch is None:
        message = f"{sys.executable} cannot import numpy and torch: {TORCH_IMPORT_ERROR}"
        if args.command == "check" and os.environ.get("CI") != "true":
            print(f"SKIP: {message} (set CI=true to make this a failure)")
            return EXIT_SKIP
        print(message, file=sys.stderr)
        return 1
    return {"parity": cmd_parity, "check": cmd_check, "bench": cmd_bench,
            "infer": cmd_infer}[args.command](args)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
