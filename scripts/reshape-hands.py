#!/usr/bin/env python3
"""Writes a folder of trials whose hands have fingers F times as long: python3 scripts/reshape-hands.py SRC DST F.

Every bone after the first of each finger and of the thumb (wrist to knuckle and to the thumb's base stay as
they are) is scaled by F about its parent joint, in every frame: the same motion of the wrist and the palm,
made by a hand of other proportions, as another tracker's skeleton or another population gives. Used to check
what the served forecast does with hands unlike the generator's (docs/eval/hand-shape)."""
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "lib"))
from trial_folders import transform_folder  # noqa: E402

CHAINS = [[0, 1, 2, 3, 4], [0, 5, 6, 7, 8], [0, 9, 10, 11, 12], [0, 13, 14, 15, 16], [0, 17, 18, 19, 20]]


def reshape_hand(joints, hand, factor):
    def point(j):
        return joints[63 * hand + 3 * j: 63 * hand + 3 * j + 3]

    old = [point(j) for j in range(21)]
    new = [list(p) for p in old]
    for chain in CHAINS:
        for parent, child in zip(chain[1:-1], chain[2:]):
            new[child] = [new[parent][a] + factor * (old[child][a] - old[parent][a]) for a in range(3)]
    for j in range(21):
        joints[63 * hand + 3 * j: 63 * hand + 3 * j + 3] = new[j]


def reshape_hands(trial, factor):
    for frame in trial["frames"]:
        for hand in (0, 1):
            if frame["tracked"][hand]:
                reshape_hand(frame["joints"], hand, factor)
    return trial


if __name__ == "__main__":
    transform_folder(__doc__, reshape_hands)
