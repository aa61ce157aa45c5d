#!/usr/bin/env python3
"""Writes a folder of trials with noisier hand tracking: python3 scripts/jitter-hands.py SRC DST MM.

Every coordinate of every tracked joint gets Gaussian noise of MM millimetres (standard deviation per axis),
drawn anew in every frame (seeded, so a run is repeatable): a tracker that jitters more than the generator's
1-2 mm per joint and 1.5-3 mm whole-hand wobble, as a worse camera view or another tracker gives. Used to
check what the served forecast does with noisier hands (docs/eval/sensor-noise)."""
import os
import random
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
from trial_folders import transform_folder  # noqa: E402

rng = random.Random(1)


def jitter_hands(trial, mm):
    sigma = mm / 1000.0
    for frame in trial["frames"]:
        for hand in (0, 1):
            if frame["tracked"][hand]:
                for i in range(63 * hand, 63 * hand + 63):
                    frame["joints"][i] += rng.gauss(0.0, sigma)
    return trial


if __name__ == "__main__":
    transform_folder(__doc__, jitter_hands)
