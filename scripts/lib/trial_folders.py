"""One data-set transform's command line: SCRIPT SRC DST VALUE writes every SRC/*.trial.json, changed by
`change(trial, value)`, to DST; `change` returns None for a trial it cannot change (left out, named)."""
import json
import os
import sys


def transform_folder(doc, change):
    if len(sys.argv) != 4:
        sys.exit(doc)
    src, dst, value = sys.argv[1], sys.argv[2], float(sys.argv[3])
    os.makedirs(dst, exist_ok=True)
    for name in sorted(os.listdir(src)):
        if not name.endswith(".trial.json"):
            continue
        with open(os.path.join(src, name)) as f:
            trial = change(json.load(f), value)
        if trial is None:
            print("left out " + name, file=sys.stderr)
            continue
        with open(os.path.join(dst, name), "w") as f:
            json.dump(trial, f)
