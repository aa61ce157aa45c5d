#!/usr/bin/python3
"""The gazecast network in PyTorch, side by side with the C++ one.

Loads the shipped safetensors file, rebuilds both networks (causal VQ-VAE encoder, codebook, decoder; the
autoregressive transformer with its object token, token fusion and key/value cache), feeds them the C++
pipeline's features for the same forecasts (bench_peer_case writes them), and checks that the codes are
equal and every decoded frame is within 1e-4 m of the C++ one. Then it times both on one core in one run,
the same work on each side: the networks from the features to the decoded frames (the C++ side also reports
its whole forecast, input pipeline and world frames included).

  bench/pytorch_peer.py [--model FILE] [--frames 8,44] [--repeats N] [--rounds R] [--cpu K] [--json FILE]

With --rounds R the two sides take turns R times (C++, PyTorch, C++, …), each round timing `repeats`
forecasts per side; the ratio is then the median of the R rounds' ratios, printed with their range, as a
host whose speed drifts between runs moves both sides of a round together.

Needs Debian's python3-torch (the interpreter is /usr/bin/python3 on purpose) and a Release build
(build/release/bin/bench_peer_case).
"""
import argparse
import json
import os
import statistics
import struct
import subprocess
import sys
import tempfile
import time

import numpy as np
import torch
import torch.nn.functional as F

FRAMES_PER_CODE = 4
LAYER_NORM_EPS = 1e-5
ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def processor():
    """The CPU's name and family as /proc/cpuinfo gives them: hosts of one name differ (speeds vary by host)."""
    fields = {}
    with open("/proc/cpuinfo") as f:
        for line in f:
            key, _, value = line.partition(":")
            fields.setdefault(key.strip(), value.strip())
    return f"{fields.get('model name', '?')} (family {fields.get('cpu family', '?')}, model {fields.get('model', '?')})"


def load_safetensors(path):
    with open(path, "rb") as f:
        data = f.read()
    header_size = struct.unpack("<Q", data[:8])[0]
    header = json.loads(data[8 : 8 + header_size])
    metadata = header.pop("__metadata__", {})
    tensors = {}
    for name, entry in header.items():
        if entry["dtype"] != "F32":
            raise ValueError(f"{path}: tensor {name} is {entry['dtype']}, expected F32")
        begin, end = entry["data_offsets"]
        values = np.frombuffer(data, dtype="<f4", count=(end - begin) // 4, offset=8 + header_size + begin)
        tensors[name] = torch.from_numpy(values.copy()).reshape(entry["shape"])
    return tensors, metadata


class Conv1d:
    """gazecast's convolution: weight stored (out, kernel, in), padding on each side given apart."""

    def __init__(self, p, name, stride=1, dilation=1, left=1, right=1):
        self.weight = p[name + ".weight"].permute(0, 2, 1).contiguous()
        self.bias = p[name + ".bias"]
        self.stride, self.dilation, self.left, self.right = stride, dilation, left, right

    def __call__(self, x):  # x: (1, channels, time)
        x = F.pad(x, (self.left, self.right))
        return F.conv1d(x, self.weight, self.bias, stride=self.stride, dilation=self.dilation)


def res_stack(p, name, depth, growth, causal):
    blocks = []
    for index in range(depth):
        dilation = growth ** (depth - 1 - index)
        left, right = (2 * dilation, 0) if causal else (dilation, dilation)
        dilated = Conv1d(p, f"{name}.{index}.conv1", dilation=dilation, left=left, right=right)
        pointwise = Conv1d(p, f"{name}.{index}.conv2", left=0, right=0)
        blocks.append((dilated, pointwise))
    return blocks


def run_res_stack(blocks, x):
    for dilated, pointwise in blocks:
        x = x + pointwise(F.relu(dilated(F.relu(x))))
    return x


class VqVae:
    def __init__(self, p, config):
        causal = config.get("causal_encoder", False)
        k3 = (2, 0) if causal else (1, 1)
        depth, growth = config["res_depth"], config["dilation_growth"]
        self.enc_in = Conv1d(p, "vq.enc.in", left=k3[0], right=k3[1])
        self.enc_down = [
            (
                Conv1d(p, f"vq.enc.down{level}.conv", stride=2, left=k3[0], right=k3[1]),
                res_stack(p, f"vq.enc.down{level}.res", depth, growth, causal),
            )
            for level in range(2)
        ]
        self.enc_out = Conv1d(p, "vq.enc.out", left=k3[0], right=k3[1])
        self.codebook = p["vq.quantizer.codebook"]
        self.codebook_sq = (self.codebook * self.codebook).sum(dim=1)
        self.dec_in = Conv1d(p, "vq.dec.in")
        self.dec_up = [
            (res_stack(p, f"vq.dec.up{level}.res", depth, growth, False), Conv1d(p, f"vq.dec.up{level}.conv"))
            for level in range(2)
        ]
        self.dec_post = Conv1d(p, "vq.dec.post")
        self.dec_out = Conv1d(p, "vq.dec.out")

    def encode(self, pose_features):  # (frames, 128) -> codes
        h = F.relu(self.enc_in(pose_features.t().unsqueeze(0)))
        for down, blocks in self.enc_down:
            h = run_res_stack(blocks, down(h))
        encoded = self.enc_out(h)[0].t()  # (codes, code_dim)
        return torch.argmin(self.codebook_sq - 2 * encoded @ self.codebook.t(), dim=1)

    def decode(self, codes):  # (n,) -> (4n, 126), normalised
        h = F.relu(self.dec_in(self.codebook[codes].t().unsqueeze(0)))
        for blocks, conv in self.dec_up:
            h = conv(torch.repeat_interleave(run_res_stack(blocks, h), 2, dim=2))
        return self.dec_out(F.relu(self.dec_post(h)))[0].t()


class Generator:
    def __init__(self, p, config, codes):
        self.dim, self.heads, self.layers = config["dim"], config["heads"], config["layers"]
        self.max_tokens, self.fusion, self.end_token = config["max_tokens"], config["fusion"], codes
        self.p = p

    def linear(self, name, x):
        return F.linear(x, self.p[name + ".weight"], self.p.get(name + ".bias"))

    def layer_norm(self, name, x):
        return F.layer_norm(x, (self.dim,), self.p[name + ".weight"], self.p[name + ".bias"], LAYER_NORM_EPS)

    def object_token(self, objects):  # (objects, 12) -> (1, dim)
        if objects.shape[0] == 0:
            pooled = torch.zeros(1, self.dim)
        else:
            pooled = F.relu(self.linear("gen.objects.embed", objects)).max(dim=0, keepdim=True).values
        return self.linear("gen.objects.out", pooled)

    def code_tokens(self, codes, gaze):  # (n,), (n, 16) -> (n, dim)
        e = self.p["gen.fusion.code.weight"][codes]
        if self.fusion == "none":
            return e
        g = self.linear("gen.fusion.gaze", gaze)
        if self.fusion == "sum":
            return e + g
        if self.fusion == "conv":
            k = self.p["gen.fusion.conv"]
            return k[0] * e + k[1] * g + k[2]
        return F.relu(self.linear("gen.fusion.mix", torch.cat([e, g], dim=1)))

    def begin(self):
        head_dim = self.dim // self.heads
        return {
            "position": 0,
            "k": [torch.zeros(self.heads, self.max_tokens, head_dim) for _ in range(self.layers)],
            "v": [torch.zeros(self.heads, self.max_tokens, head_dim) for _ in range(self.layers)],
        }

    def attention(self, name, x, state, layer):
        rows, start = x.shape[0], state["position"]
        seen, head_dim = start + rows, self.dim // self.heads
        q, k, v = self.linear(name + ".qkv", x).split(self.dim, dim=1)
        state["k"][layer][:, start:seen] = k.reshape(rows, self.heads, head_dim).transpose(0, 1)
        state["v"][layer][:, start:seen] = v.reshape(rows, self.heads, head_dim).transpose(0, 1)
        q = q.reshape(rows, self.heads, head_dim).transpose(0, 1)
        scores = q @ state["k"][layer][:, :seen].transpose(1, 2) / head_dim**0.5
        future = torch.arange(seen).unsqueeze(0) > (start + torch.arange(rows)).unsqueeze(1)
        scores = scores.masked_fill(future, float("-inf"))
        y = torch.softmax(scores, dim=-1) @ state["v"][layer][:, :seen]
        return self.linear(name + ".proj", y.transpose(0, 1).reshape(rows, self.dim))

    def head(self, tokens, state):  # tokens (rows, dim) -> logits of the last row
        rows, start = tokens.shape[0], state["position"]
        x = tokens + self.p["gen.position.weight"][start : start + rows]
        for layer in range(self.layers):
            block = f"gen.block{layer}"
            x = x + self.attention(block + ".attn", self.layer_norm(block + ".ln1", x), state, layer)
            hidden = F.gelu(self.linear(block + ".mlp.fc", self.layer_norm(block + ".ln2", x)), approximate="tanh")
            x = x + self.linear(block + ".mlp.proj", hidden)
        state["position"] += rows
        return self.linear("gen.head", self.layer_norm("gen.final_norm", x[-1:]))


class PeerModel:
    def __init__(self, path):
        tensors, metadata = load_safetensors(path)
        architecture = json.loads(metadata["architecture"])
        normalisation = json.loads(metadata["normalisation"])
        self.vqvae = VqVae(tensors, architecture["vqvae"])
        codes = architecture["vqvae"]["codes"]
        self.generator = Generator(tensors, architecture["generator"], codes)
        self.horizon_codes = -(-architecture["max_horizon_frames"] // FRAMES_PER_CODE)
        self.pose_mean = np.array(normalisation["pose_mean"])
        self.pose_std = np.array(normalisation["pose_std"])

    def forecast(self, pose_features, gaze_features, object_features):
        """Codes in, codes predicted (greedy, until End or the horizon), every frame decoded (normalised)."""
        gen = self.generator
        input_codes = self.vqvae.encode(pose_features)
        state = gen.begin()
        prefix = torch.cat([gen.object_token(object_features), gen.code_tokens(input_codes, gaze_features)])
        logits = gen.head(prefix, state)  # the object token and the observed codes in one pass, as the C++ side
        held_gaze = gaze_features[-1:, -4:].repeat(1, FRAMES_PER_CODE)  # future tokens hold the last gaze
        predicted = []
        for k in range(self.horizon_codes):
            best = int(torch.argmax(logits[0]))
            if best == gen.end_token:
                break
            predicted.append(best)
            if k + 1 < self.horizon_codes:
                logits = gen.head(gen.code_tokens(torch.tensor([best]), held_gaze), state)
        all_codes = torch.cat([input_codes, torch.tensor(predicted, dtype=torch.long)])
        return input_codes.tolist(), predicted, self.vqvae.decode(all_codes)

    def denormalise(self, decoded):
        return decoded.double().numpy() * self.pose_std + self.pose_mean


def time_forecasts(model, inputs, repeats):
    ms = []
    for _ in range(repeats):
        start = time.perf_counter()
        model.forecast(*inputs)
        ms.append((time.perf_counter() - start) * 1e3)
    return statistics.median(ms), min(ms)


def cpp_cases(args):
    """The C++ side's features, codes, frames and timings for each input length (bench_peer_case)."""
    with tempfile.TemporaryDirectory() as tmp:
        case_file = os.path.join(tmp, "cases.json")
        subprocess.run(
            ["taskset", "-c", str(args.cpu), args.bin, "--model", args.model, "--frames", args.frames,
             "--repeats", str(args.repeats), "--out", case_file],
            check=True,
        )
        with open(case_file) as f:
            return json.load(f)["cases"]


def compare(model, case, inputs):
    """Whether the PyTorch forecast of one case has the C++ codes and frames."""
    input_codes, predicted, decoded = model.forecast(*inputs)
    codes_equal = input_codes == case["input_codes"] and predicted == case["predicted_codes"]
    cpp_frames = np.array(case["decoded_canonical_m"]).reshape(-1, 42, 3)
    peer_frames = model.denormalise(decoded).reshape(-1, 42, 3)
    if peer_frames.shape == cpp_frames.shape:
        max_joint_m = float(np.linalg.norm(peer_frames - cpp_frames, axis=2).max())
    else:
        max_joint_m = float("inf")
    return {"frames": case["frames"], "input_codes": len(input_codes), "predicted_codes": len(predicted),
            "codes_equal": codes_equal, "max_joint_difference_m": max_joint_m, "rounds": []}


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--model", default=os.path.join(ROOT, "models", "gazecast-default.safetensors"))
    parser.add_argument("--frames", default="8,44", help="input lengths, comma separated")
    parser.add_argument("--repeats", type=int, default=200, help="timed forecasts per input length and side")
    parser.add_argument("--cpu", type=int, default=min(os.sched_getaffinity(0)), help="the one core both use")
    parser.add_argument("--bin", default=os.path.join(ROOT, "build", "release", "bin", "bench_peer_case"))
    parser.add_argument("--rounds", type=int, default=1, help="turns of C++ then PyTorch timing")
    parser.add_argument("--json", help="also write the results to FILE")
    args = parser.parse_args()
    if args.rounds < 1:
        parser.error("--rounds must be at least 1")

    torch.set_num_threads(1)
    os.sched_setaffinity(0, {args.cpu})
    model = PeerModel(args.model)
    rows, agree = [], True
    with torch.inference_mode():
        for round_index in range(args.rounds):
            cases = cpp_cases(args)
            for i, case in enumerate(cases):
                inputs = tuple(
                    torch.tensor(case[key], dtype=torch.float32).reshape(-1, width)
                    for key, width in (("pose_features", 128), ("gaze_features", 16), ("object_features", 12))
                )
                if round_index == 0:
                    rows.append(compare(model, case, inputs))
                    agree &= rows[-1]["codes_equal"] and rows[-1]["max_joint_difference_m"] <= 1e-4
                peer_median, peer_min = time_forecasts(model, inputs, args.repeats)
                rows[i]["rounds"].append({
                    "cpp_networks_median_ms": case["cpp_networks_median_ms"],
                    "cpp_forecast_median_ms": case["cpp_forecast_median_ms"],
                    "pytorch_median_ms": peer_median, "pytorch_min_ms": peer_min,
                    "speedup": peer_median / case["cpp_networks_median_ms"],
                    "speedup_whole_forecast": peer_median / case["cpp_forecast_median_ms"],
                })
    for r in rows:
        for key in ("cpp_networks_median_ms", "cpp_forecast_median_ms", "pytorch_median_ms", "speedup",
                    "speedup_whole_forecast"):
            r[key] = statistics.median(x[key] for x in r["rounds"])
        r["pytorch_min_ms"] = min(x["pytorch_min_ms"] for x in r["rounds"])
        r["speedup_range"] = [min(x["speedup"] for x in r["rounds"]), max(x["speedup"] for x in r["rounds"])]

    print(f"PyTorch {torch.__version__}, 1 thread, core {args.cpu} of {processor()}, {args.repeats} forecasts per side"
          f" and round, {args.rounds} round(s); medians over rounds")
    print("frames  codes in+out  codes equal  max joint diff  C++ networks (forecast) ms  PyTorch ms  C++ speed-up"
          "  (whole forecast)  rounds' range")
    for r in rows:
        low, high = r["speedup_range"]
        print(f"{r['frames']:6d}  {r['input_codes']:5d}+{r['predicted_codes']:<6d}  {str(r['codes_equal']):>11s}"
              f"  {r['max_joint_difference_m']:11.2e} m  {r['cpp_networks_median_ms']:12.3f} ({r['cpp_forecast_median_ms']:.3f})"
              f"  {r['pytorch_median_ms']:10.3f}  {r['speedup']:7.1f}x ({r['speedup_whole_forecast']:.1f}x)"
              f"  {low:.1f}-{high:.1f}x")
    if args.json:
        with open(args.json, "w") as f:
            json.dump({"torch": torch.__version__, "threads": 1, "cpu": args.cpu, "processor": processor(),
                       "repeats": args.repeats, "rounds": args.rounds, "rows": rows}, f, indent=2)
            f.write("\n")
    if not agree:
        print("pytorch_peer: the PyTorch forecast differs from the C++ one", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
