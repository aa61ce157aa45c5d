#!/usr/bin/env python3
"""Writes a folder of trials whose gaze is off by DEG degrees: python3 scripts/offset-gaze.py SRC DST DEG.

Each trial gets one direction, drawn at random (seeded); every valid gaze point is turned DEG degrees that
way about an eye 0.45 m above the first tracked wrists, at its own distance from the eye: an eye tracker
calibrated worse than the 1-3 degrees training's augmentation covers. Used to check what the served forecast
does with worse gaze (docs/eval/sensor-noise)."""
import math
import os
import random
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
from trial_folders import transform_folder  # noqa: E402

EYE_HEIGHT_M = 0.45
rng = random.Random(1)


def first_eye(trial):
    for frame in trial["frames"]:
        wrists = [frame["joints"][63 * h: 63 * h + 3] for h in (0, 1) if frame["tracked"][h]]
        if wrists:
            eye = [sum(w[a] for w in wrists) / len(wrists) for a in range(3)]
            eye[2] += EYE_HEIGHT_M
            return eye
    return None


def unit(v):
    n = math.sqrt(sum(x * x for x in v))
    return [x / n for x in v]


def offset_gaze(trial, degrees):
    eye = first_eye(trial)
    if eye is None:
        return None
    turn = math.radians(degrees)
    way = unit([rng.gauss(0, 1) for _ in range(3)])
    for frame in trial["frames"]:
        if not frame["gaze_valid"]:
            continue
        ray = [g - e for g, e in zip(frame["gaze"], eye)]
        distance = math.sqrt(sum(x * x for x in ray))
        if distance < 1e-9:
            continue
        look = [x / distance for x in ray]
        along = sum(w * l for w, l in zip(way, look))
        if abs(along) > 1 - 1e-9:  # looking along the drawn way: any direction across it will do
            way = unit([look[1], -look[0], 0.0] if abs(look[2]) < 0.9 else [1.0, 0.0, 0.0])
            along = sum(w * l for w, l in zip(way, look))
        across = unit([w - along * l for w, l in zip(way, look)])
        frame["gaze"] = [e + distance * (math.cos(turn) * l + math.sin(turn) * c)
                         for e, l, c in zip(eye, look, across)]
    return trial


if __name__ == "__main__":
    transform_folder(__doc__, offset_gaze)
