#!/usr/bin/python3
"""Real-data validation tables for docs/validation.md.

Runs `holostep analyze` on the shared data (EPFL seed trials, gait files with force plates, BVH
skeleton takes) and prints markdown tables: per EPFL trial the design entry and what the analysis
found, with summary counts; per gait file the seed-stance vs plate-contact errors against
groundtruth-dev.json; per BVH take the stances, step count and starting foot.

Usage: /usr/bin/python3 bench/validation_report.py [--bin build/bin/holostep] [--data ../shared/data]
"""

import argparse
import csv
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile

GAIT_FILES = [
    ("FunctionalWalk", "btkdata-c3d/FunctionalWalk.c3d"),
    ("PiG_Motion-FlatFoot-Full", "btkdata-c3d/PiG_Motion-FlatFoot-Full.c3d"),
    ("sub_labels", "btkdata-c3d/sub_labels.c3d"),
    ("walking2", "opensim-core-gait/walking2.c3d"),
]
BVH_FILES = [
    "cmu-stepping/131_02.bvh",
    "100style-transitions/Neutral_TR1.bvh",
    "bandai-namco-motion-nc/dataset-1_walk-back_normal_001.bvh",
    "bandai-namco-motion-nc/dataset-1_walk-left_normal_001.bvh",
    "bandai-namco-motion-nc/dataset-1_walk-right_normal_001.bvh",
    "bandai-namco-motion-nc/dataset-1_walk_normal_001.bvh",
    "bandai-namco-motion-nc/dataset-2_walk-turn-left_normal_001.bvh",
    "bandai-namco-motion-nc/dataset-2_walk-turn-right_normal_001.bvh",
]
CONTAIN_SLACK_S = 0.020  # a seed stance lies inside a plate contact, 20 ms slack at both ends


def analyze(binary, files, out):
    """Runs holostep analyze on `files`; returns {take name: take json}."""
    proc = subprocess.run([binary, "analyze", *files, "--out", out, "--quiet"],
                          capture_output=True, text=True)
    if proc.returncode != 0:
        sys.stderr.write(proc.stderr)
    takes = {}
    for f in files:
        name = os.path.splitext(os.path.basename(f))[0]
        path = os.path.join(out, name + ".take.json")
        if os.path.exists(path):
            with open(path) as fh:
                takes[name] = json.load(fh)
    return takes


def wrap_deg(d):
    return (d + 180.0) % 360.0 - 180.0


def footprint_turn_deg(take):
    """Sum of wrapped heading changes between consecutive stances of each foot, feet averaged."""
    turns = []
    for foot in ("left", "right"):
        h = [s["heading_deg"] for s in take["stances"] if s["foot"] == foot]
        if h:
            turns.append(sum(wrap_deg(b - a) for a, b in zip(h, h[1:])))
    return sum(turns) / len(turns) if turns else 0.0


def fmt(x, digits=3):
    return "-" if x is None else f"{x:.{digits}f}"


def epfl_tables(binary, data, out):
    folder = os.path.join(data, "epfl-stepping-subject12")
    with open(os.path.join(folder, "trials.csv")) as fh:
        rows = list(csv.DictReader(fh))
    takes = analyze(binary, [os.path.join(folder, r["file"]) for r in rows], out)
    print("### Per trial\n")
    print("| file | entry | target x, y cm, θ° | attempt | starting foot | steps | dx_bh | dy_bh "
          "| γ° | γ − design ° | footprint turn − γ ° | strategy | rest-to-rest |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    failed, rest, within, design_ok, strategies = 0, 0, 0, 0, {}
    by_entry = {}
    for r in rows:
        name = os.path.splitext(r["file"])[0]
        t = takes.get(name)
        design = f'{r["target_x_cm"]}, {r["target_y_cm"]}, {r["target_theta_deg"]}'
        if t is None:
            failed += 1
            print(f'| {r["file"]} | {r["target_index"]} | {design} | {r["attempt"]} | '
                  "analysis failed | | | | | | | | |")
            continue
        at_rest = t["starts_at_rest"] and t["ends_at_rest"]
        rest += at_rest
        err = wrap_deg(footprint_turn_deg(t) - t["gamma_deg"])
        within += abs(err) <= 15.0
        # Trials start facing theta (lab heading, 0 = +X) and end facing +Y (SOURCE.md).
        gerr = wrap_deg(t["gamma_deg"] - (90.0 - float(r["target_theta_deg"])))
        design_ok += abs(gerr) <= 15.0
        strategies[t["strategy"]] = strategies.get(t["strategy"], 0) + 1
        by_entry.setdefault(r["target_index"], {})[r["attempt"]] = t
        print(f'| {r["file"]} | {r["target_index"]} | {design} | {r["attempt"]} | '
              f'{t["starting_foot"] or "-"} | {t["step_count"]} | {t["target"]["dx_bh"]:.3f} | '
              f'{t["target"]["dy_bh"]:.3f} | {t["gamma_deg"]:.1f} | {gerr:.1f} | {err:.1f} | {t["strategy"]} | '
              f'{"yes" if at_rest else "no"} |')
    pairs = [(e["1"], e["2"]) for e in by_entry.values() if "1" in e and "2" in e]
    same_foot = sum(a["starting_foot"] is not None and a["starting_foot"] == b["starting_foot"]
                    for a, b in pairs)
    same_steps = sum(a["step_count"] == b["step_count"] for a, b in pairs)
    n = len(rows)
    print("\n### Summary\n")
    print("| measure | count |")
    print("|---|---|")
    print(f"| trials | {n} |")
    print(f"| analysis failed | {failed} |")
    print(f"| starts and ends at rest (both feet in stance) | {rest} / {n - failed} |")
    print(f"| footprint heading changes within 15° of γ | {within} / {n - failed} |")
    print(f"| γ within 15° of the design (90° − θ) | {design_ok} / {n - failed} |")
    for s in sorted(strategies):
        print(f"| strategy {s} | {strategies[s]} |")
    print(f"| repeated pairs (attempt 2 vs 1, same entry) | {len(pairs)} |")
    print(f"| ... same starting foot | {same_foot} / {len(pairs)} |")
    print(f"| ... same step count | {same_steps} / {len(pairs)} |")
    print()


def gait_tables(binary, data, out):
    with open(os.path.join(data, "groundtruth-dev.json")) as fh:
        truth = json.load(fh)["files"]
    takes = analyze(binary, [os.path.join(data, p) for _, p in GAIT_FILES], out)
    print("Reference: the complete `plate` contacts of groundtruth-dev.json. For each, the seed "
          "stances of the same foot inside it (20 ms slack); for the one found, its contact "
          "interval's start and end error against the plate, in ms.\n")
    print("| file | plate contact foot, s | seed stances inside | seed stance s | "
          "contact start err ms | contact end err ms |")
    print("|---|---|---|---|---|---|")
    summary = []
    for name, _ in GAIT_FILES:
        t = takes.get(name)
        if t is None:
            print(f"| {name} | analysis failed | | | | |")
            continue
        starts, ends, contained = [], [], 0
        plates = [c for c in truth[name]["stances"] if c["source"] == "plate" and c["complete"]]
        for c in plates:
            inside = [s for s in t["stances"] if s["foot"] == c["foot"] and
                      s["start_s"] >= c["start_s"] - CONTAIN_SLACK_S and
                      s["end_s"] <= c["end_s"] + CONTAIN_SLACK_S]
            row = f'| {name} | {c["foot"]} {c["start_s"]:.3f}–{c["end_s"]:.3f} | {len(inside)} |'
            if len(inside) == 1:
                s = inside[0]
                ds = 1e3 * (s["contact_start_s"] - c["start_s"])
                de = 1e3 * (s["contact_end_s"] - c["end_s"])
                starts.append(abs(ds))
                ends.append(abs(de))
                contained += 1
                row += f' {s["start_s"]:.3f}–{s["end_s"]:.3f} | {ds:+.1f} | {de:+.1f} |'
            else:
                row += " | | |"
            print(row)
        summary.append((name, len(plates), contained, starts, ends))
    print("\n| file | plate contacts | with one seed stance | start err median ms | "
          "start err max ms | end err median ms | end err max ms |")
    print("|---|---|---|---|---|---|---|")
    for name, n, k, s, e in summary:
        med = lambda v: fmt(statistics.median(v), 1) if v else "-"
        mx = lambda v: fmt(max(v), 1) if v else "-"
        print(f"| {name} | {n} | {k} | {med(s)} | {mx(s)} | {med(e)} | {mx(e)} |")
    print()


def bvh_tables(binary, data, out):
    takes = analyze(binary, [os.path.join(data, p) for p in BVH_FILES], out)
    print("| take | rate Hz | frames | stances | steps | starting foot | γ° | "
          "footprint turn − γ ° | rest-to-rest |")
    print("|---|---|---|---|---|---|---|---|---|")
    for p in BVH_FILES:
        name = os.path.splitext(os.path.basename(p))[0]
        t = takes.get(name)
        if t is None:
            print(f"| {name} | analysis failed | | | | | | | |")
            continue
        err = wrap_deg(footprint_turn_deg(t) - t["gamma_deg"])
        print(f'| {name} | {t["rate_hz"]:.0f} | {t["frames"]} | {len(t["stances"])} | '
              f'{t["step_count"]} | {t["starting_foot"] or "-"} | {t["gamma_deg"]:.1f} | '
              f'{err:.1f} | {"yes" if t["starts_at_rest"] and t["ends_at_rest"] else "no"} |')
    print()


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.dirname(here)
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", default=os.path.join(root, "build", "bin", "holostep"))
    ap.add_argument("--data", default=os.path.join(os.path.dirname(root), "shared", "data"))
    ap.add_argument("--only", choices=["epfl", "gait", "bvh"], help="one section only")
    args = ap.parse_args()
    if not os.path.exists(args.bin):
        sys.exit(f"validation_report.py: no holostep binary at {args.bin} (use --bin)")
    with tempfile.TemporaryDirectory(prefix="holostep_validation_") as out:
        if args.only in (None, "epfl"):
            print("## Seed stepping trials (epfl-stepping-subject12)\n")
            epfl_tables(args.bin, args.data, os.path.join(out, "epfl"))
        if args.only in (None, "gait"):
            print("## Gait files against force plates\n")
            gait_tables(args.bin, args.data, os.path.join(out, "gait"))
        if args.only in (None, "bvh"):
            print("## Skeleton captures (BVH)\n")
            bvh_tables(args.bin, args.data, os.path.join(out, "bvh"))


if __name__ == "__main__":
    main()
