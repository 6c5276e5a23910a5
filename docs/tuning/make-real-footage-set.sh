#!/bin/sh
# Writes the labelled set that presets/real-footage.toml is fitted and judged on: the 6 dash-camera clips of
# data/vehicle-crash (4 collisions with their contact frames, 2 normal drives) and 120 generated realistic clips
# (`lgmd stimulus-set --count 120 --seed 11`: 60 approaches, 60 negatives), in one manifest.
# Usage: docs/tuning/make-real-footage-set.sh LGMD OUT_DIR   (about 40 s on 2 cores)
# Then: lgmd tune OUT_DIR/manifest.csv --resize 99x72 --folds 6 ... (docs/tuning/README.md)
set -eu
LGMD=$1
OUT=$2
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$OUT"
[ -f "$OUT/generated/set.json" ] || "$LGMD" stimulus-set "$OUT/generated" --count 120 --seed 11 -q
# The clips are named as in data/manifest.csv, through a link to the repository's folder.
[ -e "$OUT/vehicle-crash" ] || ln -s "$ROOT/data/vehicle-crash" "$OUT/vehicle-crash"
python3 - "$ROOT/data/manifest.csv" "$OUT" <<'PY'
import json, os, sys
shared, out = sys.argv[1], sys.argv[2]
rows = ["path,kind,collision,contact_frame,note"]
# The dash-camera clips with the contact frames of data/manifest.csv.
with open(shared) as f:
    next(f)
    for line in f:
        path, kind, collision, contact, _ = line.rstrip("\n").split(",", 4)
        if path.startswith("vehicle-crash/"):
            rows.append(f"{path},{kind},{collision},{contact},dash camera")
for clip in json.load(open(os.path.join(out, "generated", "set.json")))["clips"]:
    c = clip["contact_frame"]
    rows.append(f"generated/{clip['name']},{clip['scenario']},{1 if c >= 0 else 0},{c},generated")
with open(os.path.join(out, "manifest.csv"), "w") as f:
    f.write("\n".join(rows) + "\n")
PY
echo "$OUT/manifest.csv: 6 dash-camera clips and 120 generated ones"
