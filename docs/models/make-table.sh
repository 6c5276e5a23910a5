#!/bin/sh
# The model x data table of docs/models/README.md and the README: every model (the paper's Table 1 first, each
# with its defaults) and the shipped presets, scored by `lgmd evaluate` with the 1.5 s warning window on four
# data sets:
#   synthetic       data/synthetic (6 clips of the LGMD+ paper's looming/receding/translating stimuli)
#   vehicle-crash   data/vehicle-crash (4 dash-camera collisions with contact frames, 2 normal drives)
#   realistic       `lgmd stimulus-set --count 40 --seed 2` (photographic backdrops, ego-motion, noise)
#   sim camera      docs/tuning/make-sim-stimuli.sh (the simulator's camera: 20 approaches, 20 negatives)
# Usage: docs/models/make-table.sh LGMD WORK_DIR   (about 5 minutes on one core)
set -eu
LGMD=$1
WORK=$2
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
mkdir -p "$WORK"
[ -f "$WORK/realistic/set.json" ] || "$LGMD" stimulus-set "$WORK/realistic" --count 40 --seed 2 -q
[ -f "$WORK/sim/approach-1.y4m" ] || "$ROOT/docs/tuning/make-sim-stimuli.sh" "$LGMD" "$WORK/sim" >/dev/null
row() {  # NAME then evaluate options
  name=$1
  shift
  line="| $name |"
  for set in synthetic vehicle-crash realistic sim; do
    case $set in
      synthetic) in="$ROOT/docs/models/synthetic.csv --resize 99x72" ;;
      vehicle-crash) in="$ROOT/docs/tuning/vehicle-crash.csv --resize 99x72" ;;
      realistic) in="$WORK/realistic" ;;
      sim) in="$WORK/sim" ;;
    esac
    # shellcheck disable=SC2086
    "$LGMD" evaluate $in "$@" -q -j 1 -o "$WORK/eval" >/dev/null
    line="$line $(python3 -c '
import json, sys
s = json.load(open(sys.argv[1]))["summary"]
lead = "%.2f" % s["median_lead_s"] if s.get("median_lead_s") is not None else "-"
print("%d/%d, %d, %d/%d, %s |" % (s["hits"], s["scored_collision_clips"], s["early_alarms"], s["false_alarms"],
                                   s["non_collision_clips"], lead))' "$WORK/eval/evaluation.json")"
  done
  echo "$line"
}
echo "| detector | synthetic | vehicle-crash | realistic (generated) | sim camera |"
echo "|---|---|---|---|---|"
row "paper, Table 1"
for m in onoff adaptive dlgmd horn lplc2; do row "$m (defaults)" --set model=$m; done
for p in "$ROOT"/presets/*.toml; do row "preset $(basename "$p" .toml)" --params "$p"; done
echo
echo "Each cell: hits/collision clips, early alarms, false alarms/clips without collision, median lead (s)."
