#!/usr/bin/env python3
"""Writes a folder of trials whose gaze arrives S seconds late: python3 scripts/delay-gaze.py SRC DST S.

Every frame carries the gaze (point and validity) of the frame S seconds before it, the nearest at the
trial's rate; the first frames hold the first gaze. An eye tracker whose samples are stamped later than the
hand tracker's, beyond the 0-150 ms training's augmentation covers. Used to check what the served forecast
does with late gaze (docs/eval/sensor-noise)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
from trial_folders import transform_folder  # noqa: E402


def delay_gaze(trial, seconds):
    frames = trial["frames"]
    delay = round(seconds * trial["frame_rate"])
    old = [(f["gaze"], f["gaze_valid"]) for f in frames]
    for i, frame in enumerate(frames):
        frame["gaze"], frame["gaze_valid"] = old[max(0, i - delay)]
    return trial


if __name__ == "__main__":
    transform_folder(__doc__, delay_gaze)
