#!/usr/bin/env python3
"""Writes a folder of trials with every point raised by DZ metres: python3 scripts/raise-table.py SRC DST DZ.

The same trials in a world frame whose origin is DZ below the table (a floor, a SLAM map's origin); used to
check that the served forecast does not depend on the table's height (docs/eval/table-height)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
from trial_folders import transform_folder  # noqa: E402


def raise_table(trial, dz):
    for o in trial["objects"]:
        for k in o["keypoints"]:
            k[2] += dz
    for frame in trial["frames"]:
        for hand in (0, 1):
            if frame["tracked"][hand]:
                for j in range(21):
                    frame["joints"][63 * hand + 3 * j + 2] += dz
        if frame["gaze_valid"]:
            frame["gaze"][2] += dz
    return trial


if __name__ == "__main__":
    transform_folder(__doc__, raise_table)
