#!/usr/bin/env python3
"""Can a classifier tell planned stepping from people's? Each development trial is replanned with
`holostep plan --like` by a model that never saw it (fitted on the other half of the design
entries), with variability 1 and one seed per trial; captured and planned trials are described by
the same features, and a cross-validated classifier (folds grouped by trial) scores how well it
separates them (AUC 0.5: not at all).

  tests/planner/indistinguishable.py --bin BUILD/bin/holostep (--takes DIR | --c3d DIR)
      [--trials trials.csv] [--variability 1] [--seed-base 1000] [--draws 1] [--exemplars]
      [--check [--max-auc 0.6]] [--keep DIR]

Features of a trial (captured or planned), from its foot moves only: the number of moves; per
move its length (the moving foot's displacement in body heights), the foot's |yaw change|, its
swing time (lift-off to touch-down) and the pause before it (the previous touch-down to its
lift-off, from the second move on); the mean, least and largest of each; the stepping time
(first lift-off to last touch-down); and the first move's length, yaw change and swing.
Classifiers (scikit-learn under /usr/bin/python3): gradient boosting (the issue's test) and
logistic regression on standardised features, 5 folds grouped by trial (a trial's captured and
planned samples in the same fold). The models are fitted --aggregate-only (as the built-in
model) unless --exemplars. One draw's AUC moves by about 0.04 with the seeds, so --draws N plans
every trial N times (seeds SEED_BASE + 1000 d + trial) and averages. --check exits 1 unless the
mean gradient-boosting AUC is at most --max-auc (the issue's aim: 0.6). Exits 77 when the takes
are absent.
"""
import argparse
import glob
import json
import math
import os
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import validate_planner as vp  # noqa: E402  (take reading, design halves)

FEATURES = (["moves"] + [f"{s}_{q}" for q in ("length_bh", "yaw_deg", "swing_s", "pause_s")
                         for s in ("mean", "min", "max")] +
            ["stepping_s", "first_length_bh", "first_yaw_deg", "first_swing_s"])


def features(first, moves, bh):
    """first: {foot: pose}; moves: [(foot, pose, lift_s, land_s)] in lift order."""
    feet = dict(first)
    length, yaw, swing, pause = [], [], [], []
    prev_land = None
    for foot, pose, lift, land in moves:
        a = feet[foot]
        length.append(math.hypot(pose[0] - a[0], pose[1] - a[1]) / bh)
        yaw.append(abs(math.degrees(vp.wrap(pose[2] - a[2]))))
        swing.append(land - lift)
        if prev_land is not None:
            pause.append(lift - prev_land)
        prev_land = land
        feet[foot] = pose
    out = [float(len(moves))]
    for v in (length, yaw, swing, pause):
        v = v or [0.0]
        out += [sum(v) / len(v), min(v), max(v)]
    out.append(max(m[3] for m in moves) - moves[0][2] if moves else 0.0)
    out += [length[0], yaw[0], swing[0]] if moves else [0.0, 0.0, 0.0]
    return out


def captured_moves(take):
    moves = [(f, p, a, b) for (f, p), (a, b) in zip(take["moves"], take["times"])]
    return sorted(moves, key=lambda m: m[2])


def planned_moves(plan):
    return [(fp["foot"], (fp["x_m"], fp["y_m"], math.radians(fp["heading_deg"])), fp["lift_s"],
             fp["land_s"]) for fp in plan["footprints"]]


def auc_scores(x, y, groups, folds=5):
    import numpy as np
    from sklearn.ensemble import GradientBoostingClassifier
    from sklearn.linear_model import LogisticRegression
    from sklearn.metrics import roc_auc_score
    from sklearn.model_selection import GroupKFold
    from sklearn.pipeline import make_pipeline
    from sklearn.preprocessing import StandardScaler
    x, y, groups = np.asarray(x), np.asarray(y), np.asarray(groups)
    out = {}
    for name, make in (("gradient_boosting", lambda: GradientBoostingClassifier(random_state=0)),
                       ("logistic_regression", lambda: make_pipeline(
                           StandardScaler(), LogisticRegression(max_iter=2000)))):
        p = np.zeros(len(y))
        for train, test in GroupKFold(n_splits=folds).split(x, y, groups):
            m = make().fit(x[train], y[train])
            p[test] = m.predict_proba(x[test])[:, 1]
        out[name] = float(roc_auc_score(y, p))
        if name == "gradient_boosting":
            m = make().fit(x, y)
            out["importance"] = sorted(zip(m.feature_importances_, FEATURES), reverse=True)[:5]
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", required=True)
    ap.add_argument("--takes", default=None)
    ap.add_argument("--c3d", default=None)
    ap.add_argument("--trials", default=None)
    ap.add_argument("--variability", type=float, default=1.0)
    ap.add_argument("--exemplars", action="store_true", help="fit with exemplars")
    ap.add_argument("--parts", type=int, default=2,
                    help="design parts: each planned by a model fitted on the others (2: halves)")
    ap.add_argument("--seed-base", type=int, default=1000,
                    help="trial i is planned with seed SEED_BASE + i (draw d: + 1000 d)")
    ap.add_argument("--draws", type=int, default=1,
                    help="independent draws of the plans (one seed per trial each); the AUC is "
                         "their mean")
    ap.add_argument("--max-auc", type=float, default=0.6,
                    help="--check: the largest mean gradient-boosting AUC that passes")
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--keep", default=None)
    args = ap.parse_args(argv)
    required = os.environ.get("HOLOSTEP_REQUIRE_SHARED_DATA") == "1"
    work = args.keep or tempfile.mkdtemp(prefix="holostep-indist-")
    os.makedirs(work, exist_ok=True)
    if args.c3d is not None:
        captures = sorted(p for p in glob.glob(os.path.join(args.c3d, "*.c3d"))
                          if os.path.basename(p) not in ("Body.c3d", "Left.c3d", "Right.c3d"))
        if not captures:
            print(f"no captures in {args.c3d}", file=sys.stderr)
            return 1 if required else 77
        args.trials = args.trials or os.path.join(args.c3d, "trials.csv")
        args.takes = os.path.join(work, "takes")
        rc, _, err = vp.run([args.bin, "analyze", "--quiet", "--out", args.takes] + captures)
        if rc != 0:
            print(f"analyze failed:\n{err[-2000:]}", file=sys.stderr)
            return 1
    if args.takes is None:
        ap.error("give --takes or --c3d")
    paths = sorted(glob.glob(os.path.join(args.takes, "*.take.json")))
    if not paths:
        print(f"no *.take.json in {args.takes}", file=sys.stderr)
        return 1 if required else 77
    takes = [vp.load_take(p) for p in paths]
    usable = [t for t in takes if t["rest"] and t["foot"] in ("left", "right") and t["count"] >= 1]
    half = vp.design_halves(takes, args.trials, args.parts)
    fit_extra = [] if args.exemplars else ["--aggregate-only"]
    models = []
    for k in range(args.parts):
        model = os.path.join(work, f"part{k}.model.json")
        train = [t["path"] for t in takes if half[t["name"]] != k]
        rc, _, err = vp.run([args.bin, "fit", "--quiet", "--max-reach", "0.6", "--out", model] +
                            fit_extra + train)
        if rc != 0:
            print(f"fit failed:\n{err}", file=sys.stderr)
            return 1
        models.append(model)
    model_kind = "with exemplars" if args.exemplars else "aggregate-only"
    gb, lr = [], []
    for d in range(args.draws):
        base = args.seed_base + 1000 * d
        x, y, groups = [], [], []
        for k in range(args.parts):
            held = [(i, t) for i, t in enumerate(usable) if half[t["name"]] == k]
            plans = vp.plan_like(args.bin, models[k], [t for _, t in held], work,
                                 [{"seed": base + i, "variability": args.variability}
                                  for i, _ in held])
            for (i, t), plan in zip(held, plans):
                if plan.get("schema") != "holostep.plan/1":
                    print(f"plan of {t['name']} failed: {plan}", file=sys.stderr)
                    return 1
                x.append(features(t["first"], captured_moves(t), t["bh"]))
                y.append(0)
                groups.append(i)
                x.append(features(t["first"], planned_moves(plan), t["bh"]))
                y.append(1)
                groups.append(i)
        s = auc_scores(x, y, groups)
        gb.append(s["gradient_boosting"])
        lr.append(s["logistic_regression"])
        print(f"draw {d} (seeds {base} + trial): AUC gradient boosting "
              f"{s['gradient_boosting']:.3f}, logistic regression {s['logistic_regression']:.3f}; "
              f"most informative: " + ", ".join(f"{n} {v:.2f}" for v, n in s["importance"]))
    mean_gb, mean_lr = sum(gb) / len(gb), sum(lr) / len(lr)
    fitted_on = "the other half" if args.parts == 2 else f"the other {args.parts - 1} of {args.parts} parts"
    print(f"{len(usable)} trials, models {model_kind} fitted on {fitted_on}, variability "
          f"{args.variability:g}, {args.draws} draw(s): AUC gradient boosting {mean_gb:.3f} "
          f"(range {min(gb):.3f}-{max(gb):.3f}), logistic regression {mean_lr:.3f}")
    if args.check:
        ok = mean_gb <= args.max_auc
        print(("met" if ok else "NOT met") + f": mean gradient-boosting AUC <= {args.max_auc:g}"
              + ("" if args.max_auc <= 0.6 else "; the issue's aim, 0.6, is " +
                 ("met" if mean_gb <= 0.6 else "not met")))
        return 0 if ok else 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
