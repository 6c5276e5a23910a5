#!/usr/bin/env python3
"""Closed-loop tuning evidence: detection distance on `arena` against false avoids on `arena-empty`.

  flight_sweep.py --lgmd build/bin/lgmd --out docs/flight/sweep --runs 40 --jobs 2 \\
      --config "shipped:" --config "n_sp5:n_sp=5" --config "table1:T_de=500,C1=150,n_sp=5" ...

Each --config is LABEL:KEY=VALUE,KEY=VALUE (the values go to `lgmd trials --set`; an empty list is the
scenario file as it is; mark the shipped one with a leading '*'). For each config it runs
`lgmd trials arena` and `lgmd trials arena-empty` with the same --runs and --seed, then writes
OUT/tuning.md (a table), OUT/tuning.json and OUT/tuning.png (lgmd_plot.py flight-tuning; needs matplotlib).
Only the standard library is used here; the figure is drawn by lgmd_plot.py.
"""
import argparse
import json
import os
import subprocess
import sys


def trials(lgmd, scenario, sets, runs, seed, jobs, out):
    cmd = [lgmd, "trials", scenario, "--runs", str(runs), "--seed", str(seed), "--jobs", str(jobs), "-q", "-o", out]
    for s in sets:
        cmd += ["--set", s]
    subprocess.run(cmd, check=True)
    with open(os.path.join(out, "summary.json")) as handle:
        return json.load(handle)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--lgmd", required=True)
    parser.add_argument("--out", required=True)
    parser.add_argument("--runs", type=int, default=40)
    parser.add_argument("--seed", type=int, default=1000)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--python", default="/usr/bin/python3", help="a Python with matplotlib, for the figure")
    parser.add_argument("--config", action="append", required=True)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for config in args.config:
        label, _, sets = config.partition(":")
        shipped = label.startswith("*")
        label = label.lstrip("*")
        sets = [s for s in sets.split(",") if s]
        arena = trials(args.lgmd, "arena", sets, args.runs, args.seed, args.jobs, os.path.join(args.out, label, "arena"))
        empty = trials(args.lgmd, "arena-empty", sets, args.runs, args.seed, args.jobs,
                       os.path.join(args.out, label, "arena-empty"))
        row = {"label": label, "sets": sets, "shipped": shipped, "runs": args.runs, "seed": args.seed,
               "success_rate": arena["success_rate"], "collision_rate": arena["collision_rate"],
               "arena_false_avoid_rate": arena["false_avoid_rate"],
               "false_avoid_rate": empty["false_avoid_rate"],
               "detections": arena["detections"], "mean_avoids": arena["mean_avoids"],
               "detection_median_m": arena["detection_distance_m"]["median"],
               "detection_p10_m": arena["detection_distance_m"]["p10"],
               "ttc_median_s": arena["ttc_at_detection_s"]["median"],
               "min_clearance_m": arena["min_clearance_m"]["min"]}
        rows.append(row)
        sys.stderr.write("flight_sweep: %s: success %.0f%%, empty false avoids %.0f%%, detection %.2f m\n"
                         % (label, 100 * row["success_rate"], 100 * row["false_avoid_rate"], row["detection_median_m"]))
    with open(os.path.join(args.out, "tuning.json"), "w") as handle:
        json.dump(rows, handle, indent=1)
    with open(os.path.join(args.out, "tuning.md"), "w") as handle:
        handle.write("Closed-loop sweep: %d randomised runs per scenario, base seed %d (`lgmd trials --seed %d`).\n\n"
                     % (args.runs, args.seed, args.seed))
        handle.write("| config | --set | arena success | arena collisions | arena false avoids | "
                     "arena-empty false avoids | runs with a detection | detection median (p10), m | ttc median, s | "
                     "min clearance, m | avoids per run |\n")
        handle.write("|---|---|---|---|---|---|---|---|---|---|---|\n")
        for r in rows:
            handle.write("| %s%s | %s | %.1f%% | %.1f%% | %.1f%% | %.1f%% | %d | %.2f (%.2f) | %.2f | %.2f | %.2f |\n" % (
                r["label"], " (shipped)" if r["shipped"] else "", " ".join(r["sets"]) or "(scenario file)",
                100 * r["success_rate"], 100 * r["collision_rate"], 100 * r["arena_false_avoid_rate"],
                100 * r["false_avoid_rate"], r["detections"], r["detection_median_m"], r["detection_p10_m"],
                r["ttc_median_s"], r["min_clearance_m"], r["mean_avoids"]))
    spec = {"title": "Detector and scheduler settings in closed loop (%d runs each)" % args.runs, "dpi": 110,
            "outputs": [os.path.join(args.out, "tuning.png")], "points": rows}
    spec_path = os.path.join(args.out, "tuning_spec.json")
    with open(spec_path, "w") as handle:
        json.dump(spec, handle)
    script = os.path.join(os.path.dirname(os.path.abspath(__file__)), "lgmd_plot.py")
    if subprocess.run([args.python, script, "flight-tuning", spec_path]).returncode == 0:
        os.remove(spec_path)
    return 0


if __name__ == "__main__":
    sys.exit(main())
