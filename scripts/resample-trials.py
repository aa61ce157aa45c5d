#!/usr/bin/env python3
"""Writes a folder of trials at another frame rate: python3 scripts/resample-trials.py SRC DST RATE.

Each frame at k / RATE s is interpolated linearly between the two frames around it, per hand where both
track it and for the gaze where both have it valid (otherwise the hand is untracked, the gaze invalid);
the contact frame is moved to the same time. Used to check the served forecast on streams at other rates
(docs/eval/frame-rate)."""
import math
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
from trial_folders import transform_folder  # noqa: E402

HAND = 63


def resample(trial, rate):
    frames, old = trial["frames"], trial["frame_rate"]
    if len(frames) < 2:
        return None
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


if __name__ == "__main__":
    transform_folder(__doc__, resample)
