#!/usr/bin/env python3
"""Writes a folder of trials with every point raised by DZ metres: python3 scripts/raise-table.py SRC DST DZ.

The same trials in a world frame whose origin is DZ below the table (a floor, a SLAM map's origin); used to
check that the served forecast does not depend on the table's height (docs/eval/table-height)."""
import json
import os
import sys


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    src, dst, dz = sys.argv[1], sys.argv[2], float(sys.argv[3])
    os.makedirs(dst, exist_ok=True)
    for name in sorted(os.listdir(src)):
        if not name.endswith(".trial.json"):
            continue
        with open(os.path.join(src, name)) as f:
            trial = json.load(f)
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
        with open(os.path.join(dst, name), "w") as f:
            json.dump(trial, f)


if __name__ == "__main__":
    main()
