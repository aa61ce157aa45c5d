#!/usr/bin/env python3
"""Writes a folder of trials whose gaze arrives S seconds late: python3 scripts/delay-gaze.py SRC DST S.

Every frame carries the gaze (point and validity) of the last frame at least S seconds before it (by its
time stamp); the first frames hold the first gaze. An eye tracker whose samples are stamped later than the
hand tracker's, beyond the 0-150 ms training's augmentation covers. Used to check what the served forecast
does with late gaze (docs/eval/sensor-noise)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
from trial_folders import transform_folder  # noqa: E402


def delay_gaze(trial, seconds):
    if seconds < 0:
        sys.exit("delay-gaze: S must be at least 0")
    frames = trial["frames"]
    old = [(f["gaze"], f["gaze_valid"]) for f in frames]
    source = 0
    for frame in frames:
        while source + 1 < len(frames) and frames[source + 1]["t"] <= frame["t"] - seconds + 1e-9:
            source += 1
        frame["gaze"], frame["gaze_valid"] = old[source]
    return trial


if __name__ == "__main__":
    transform_folder(__doc__, delay_gaze)
