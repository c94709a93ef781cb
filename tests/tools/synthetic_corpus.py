#!/usr/bin/python3
"""A synthetic stepping corpus in the layout of the seed's design, made with HoloStep itself.

Targets on rings around the start (and the start itself) x the eight re-orientation bins, each
stepped by `holostep synth --target` with a starting foot drawn from the documented prior
(logit P(left) = -20 dx_bh + sin(gamma), docs/model-format.md) and a move count from a simple
rule (the drawn foot is kept unless no gait or count lets the generator step with it), then
analysed by `holostep analyze --dump-criteria`. Everything is seeded: the same
arguments give the same takes. Redistributable (HoloStep's own data), so docs/figures.md shows
figures of it.

  synthetic_corpus.py --holostep build/bin/holostep --out DIR [--size full|small] [--seed N]

writes DIR/c3d/*.c3d, DIR/takes/*.take.json + *.criteria.csv and DIR/design.csv (what each take
was asked to do). Exit 0, or 1 when synth or analyze failed.
"""
import argparse
import csv
import math
import os
import random
import subprocess
import sys

BODY_HEIGHT_M = 1.8  # the synthetic body's (analysis/synth/step_script.h)
GAMMAS = [0, 45, 90, 135, 180, -135, -90, -45]
SIZES = {
    # ring radii (m) and bearings per ring
    "full": ([0.2, 0.35, 0.5, 0.65], 8),
    "small": ([0.2, 0.45], 8),
}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--holostep", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--size", choices=sorted(SIZES), default="full")
    ap.add_argument("--seed", type=int, default=12)
    ap.add_argument("--rate", type=float, default=120.0)
    ap.add_argument("--noise-mm", type=float, default=0.5)
    args = ap.parse_args()
    rng = random.Random(args.seed)
    c3d_dir = os.path.join(args.out, "c3d")
    take_dir = os.path.join(args.out, "takes")
    os.makedirs(c3d_dir, exist_ok=True)
    os.makedirs(take_dir, exist_ok=True)

    radii, bearings = SIZES[args.size]
    positions = [(0.0, 0.0)]
    for r in radii:
        for k in range(bearings):
            b = 2 * math.pi * k / bearings
            # bearing measured from straight ahead, counter-clockwise: x = -r sin b, y = r cos b
            positions.append((-r * math.sin(b), r * math.cos(b)))
    rows = []
    failed = 0
    index = 0
    for (px, py) in positions:
        for g in GAMMAS:
            if px == 0.0 and py == 0.0 and g == 0:
                continue  # nothing to do
            index += 1
            dx = px + rng.uniform(-0.02, 0.02)
            dy = py + rng.uniform(-0.02, 0.02)
            gamma = g + rng.uniform(-8.0, 8.0)
            if g == 180:
                gamma = 180.0 - abs(rng.uniform(-8.0, 8.0))  # stays in (-180, 180]
            dx_bh = dx / BODY_HEIGHT_M
            logit = -20.0 * dx_bh + math.sin(math.radians(gamma))
            first = "left" if rng.random() < 1.0 / (1.0 + math.exp(-logit)) else "right"
            dist = math.hypot(dx, dy)
            moves = 2 + int(dist / 0.35) + (abs(gamma) >= 90) + (abs(gamma) >= 160)
            moves += 1 if rng.random() < 0.3 else 0
            name = "syn%03d" % index
            path = os.path.join(c3d_dir, name + ".c3d")
            # The drawn foot and count first; then more moves, the other gait, and only then the
            # other foot (a crossing first step the generator cannot make): design.csv says which.
            used = None
            tries = [(first, gait, m) for gait in ("walk", "pairs") for m in range(moves, moves + 4)]
            other = "right" if first == "left" else "left"
            tries += [(other, gait, m) for (_, gait, m) in tries]
            for (foot, gait, m) in tries:
                if gait == "pairs" and m % 2 == 1:
                    continue
                cmd = [args.holostep, "synth", "--out", path, "--target",
                       "%.4f,%.4f,%.3f" % (dx, dy, gamma), "--first-foot", foot, "--moves",
                       str(m), "--gait", gait, "--rate", str(args.rate), "--noise-mm",
                       str(args.noise_mm), "--seed", str(index)]
                if subprocess.run(cmd, capture_output=True).returncode == 0:
                    used = (foot, gait, m)
                    break
            status = "no feasible script"
            if used is not None:
                status = "ok" if used[0] == first else "ok, other foot"
            rows.append({"take": name, "dx_m": "%.4f" % dx, "dy_m": "%.4f" % dy,
                         "gamma_deg": "%.3f" % gamma, "drawn_foot": first,
                         "first_foot": used[0] if used else "", "gait": used[1] if used else "",
                         "moves": used[2] if used else "", "status": status})
            failed += used is None
    with open(os.path.join(args.out, "design.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    c3ds = sorted(os.path.join(c3d_dir, r["take"] + ".c3d") for r in rows
                  if r["status"].startswith("ok"))
    flipped = sum(r["status"] == "ok, other foot" for r in rows)
    res = subprocess.run([args.holostep, "analyze", *c3ds, "--out", take_dir, "--dump-criteria",
                          "--quiet"], capture_output=True, text=True)
    if res.returncode != 0:
        sys.stderr.write(res.stderr)
    print("synthetic_corpus: %d takes asked, %d synthesised (%d with the other foot, %d without a "
          "feasible script), analyze exit %d -> %s"
          % (len(rows), len(c3ds), flipped, failed, res.returncode, take_dir))
    return 0 if res.returncode == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
