#!/usr/bin/env python3
"""Writes a folder of trials at another frame rate: python3 scripts/resample-trials.py SRC DST RATE.

Each frame at k / RATE s is interpolated linearly between the two frames around it, per hand where both
track it and for the gaze where both have it valid (otherwise the hand is untracked, the gaze invalid);
the contact frame is moved to the same time. Used to check the served forecast on streams at other rates
(docs/eval/frame-rate)."""
import json
import math
import os
import sys

HAND = 63


def resample(trial, rate):
    frames, old = trial["frames"], trial["frame_rate"]
    count = int(math.floor(frames[-1]["t"] * rate + 1e-9)) + 1
    out = []
    for k in range(count):
        x = k / rate * old
        i = min(int(math.floor(x)), len(frames) - 2)
        a = x - i
        before, after = frames[i], frames[i + 1]
        tracked = [before["tracked"][h] and after["tracked"][h] for h in (0, 1)]
        joints = []
        for h in (0, 1):
            for j in range(h * HAND, (h + 1) * HAND):
                joints.append((1 - a) * before["joints"][j] + a * after["joints"][j] if tracked[h] else 0.0)
        valid = before["gaze_valid"] and after["gaze_valid"]
        gaze = [(1 - a) * before["gaze"][c] + a * after["gaze"][c] if valid else 0.0 for c in range(3)]
        out.append({"t": k / rate, "joints": joints, "tracked": tracked, "gaze": gaze, "gaze_valid": valid})
    trial["contact_frame"] = min(count - 1, round(trial["contact_frame"] / old * rate))
    trial["frames"], trial["frame_rate"] = out, rate
    return trial


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    src, dst, rate = sys.argv[1], sys.argv[2], float(sys.argv[3])
    os.makedirs(dst, exist_ok=True)
    for name in sorted(os.listdir(src)):
        if name.endswith(".trial.json"):
            with open(os.path.join(src, name)) as f:
                trial = json.load(f)
            if len(trial["frames"]) < 2:
                print("skipped " + name + ": fewer than 2 frames", file=sys.stderr)
                continue
            trial = resample(trial, rate)
            with open(os.path.join(dst, name), "w") as f:
                json.dump(trial, f)


if __name__ == "__main__":
    main()
