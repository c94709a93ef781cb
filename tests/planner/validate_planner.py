#!/usr/bin/env python3
"""The planner against people: replan every analysed trial with `holostep plan --like`, each with a
model fitted on the other folds, and compare the plans with the captured footprints.

  tests/planner/validate_planner.py --bin BUILD/bin/holostep (--takes DIR | --c3d DIR)
      [--folds 10 | --split half [--trials trials.csv]] [--aggregate-only] [--markdown OUT.md]
      [--check] [--check-aims] [--keep DIR]

--takes DIR holds `holostep analyze` output (*.take.json) of the development trials; --c3d DIR
analyses the captures of DIR first (../shared/data/epfl-stepping-subject12). For each fold the
script fits a model on the other folds (`holostep fit --max-reach 0.6`) and plans the fold's
trials that start and end at rest, in these variants:

  planner       the planner as shipped (auto choices, exemplars where near, else rules)
  planner-rule  the model's choices, rule-based placement only (--placement rule)
  rule-only     no model at all (--no-model): rule choices, fixed step length
and, with the captured starting foot and step count forced (--foot, --steps), the footprint
error of each placement on every trial:
  forced-planner, forced-rule
beside the issue's rule baseline, computed here: each foot's final footprint where that foot
stood relative to the pelvis at the start, carried to the goal pelvis, the foot's moves spread
evenly on the straight line from its start to there (with the captured foot and count).

--aggregate-only fits the models as the built-in default model is fitted (no exemplars: the
planner places feet with the model's aggregate placement, else the rules). --split half replaces
the folds by two halves of the design entries (trials.csv: a trial and its repeat stay in one
half): each half is planned with a model fitted on the other only, a split the fit never saw.

Metrics: starting-foot agreement, step count exact and within one, and for equal counts the mean
distance / heading error of the i-th footprints (per trial, then median and mean over trials),
the mean error of the final two footprints, and the stepping duration (first lift-off to last
touch-down) against the person's (median of |planned - captured| over all trials). Every plan
whose step count a limit raised is listed with that limit and with whether the person's own
footprints break a limit of the model that planned it (or, where they keep every limit, whether
their way into the plan's own end stance does: the plan ends in the start relation carried to the
goal, the person does not). --check exits 1 unless the issue's targets hold (count within one >=
95 %, median footprint distance below the rule baseline's, final footprints no farther than the
baseline's, and no count raised beyond the person's, with the person's starting foot, where
neither the person's footprints nor their way into the plan's end stance break a limit); --check-aims also requires issue 18's aims for
the aggregate model (footprints <= 4.5 cm, duration <= 0.15 s, count within one >= 97 %). Exits
77 when DIR has no takes (shared data absent).
"""
import csv
import argparse
import glob
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile


def wrap(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


def compose(frame, local):
    x, y, h = frame
    lx, ly, lh = local
    c, s = math.cos(h), math.sin(h)
    return (x + c * lx - s * ly, y + s * lx + c * ly, wrap(h + lh))


def relative(frame, world):
    x, y, h = frame
    dx, dy = world[0] - x, world[1] - y
    c, s = math.cos(h), math.sin(h)
    return (c * dx + s * dy, -s * dx + c * dy, wrap(world[2] - h))


def load_take(path):
    d = json.load(open(path))
    stances = sorted(d["stances"], key=lambda s: s["start_s"])
    first, moves, times, prev = {}, [], [], {}
    for s in stances:
        pose = (s["x_m"], s["y_m"], math.radians(s["heading_deg"]))
        if s["foot"] in first:
            moves.append((s["foot"], pose))
            times.append((prev[s["foot"]]["end_s"], s["start_s"]))
        else:
            first[s["foot"]] = pose
        prev[s["foot"]] = s
    p = lambda q: (q["x_m"], q["y_m"], math.radians(q["heading_deg"]))
    return {"name": d["take"], "path": path, "rest": d["starts_at_rest"] and d["ends_at_rest"],
            "foot": d["starting_foot"], "count": d["step_count"], "first": first, "moves": moves,
            "times": times, "bh": d["body_height_m"],
            "pelvis0": p(d["initial_pelvis"]), "pelvis1": p(d["final_pelvis"])}


def baseline(take):
    """The issue's rule baseline with the captured starting foot and step count."""
    p0, p1 = take["pelvis0"], take["pelvis1"]
    final = {f: compose(p1, relative(p0, take["first"][f])) for f in ("left", "right")}
    n, first = take["count"], take["foot"]
    other = "right" if first == "left" else "left"
    order = [first if j % 2 == 0 else other for j in range(n)]
    total = {f: order.count(f) for f in ("left", "right")}
    seen = {"left": 0, "right": 0}
    out = []
    for f in order:
        seen[f] += 1
        t = seen[f] / total[f]
        a, b = take["first"][f], final[f]
        out.append((f, (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]),
                        wrap(a[2] + t * wrap(b[2] - a[2])))))
    return out


def capsule_gap(a, b, length, width):
    """Clearance between two foot outlines (capsules), by dense sampling of both axes."""
    half = 0.5 * max(length - width, 0.0)
    pts = lambda p: [(p[0] - math.sin(p[2]) * t, p[1] + math.cos(p[2]) * t)
                     for t in [-half + 2 * half * i / 40 for i in range(41)]]
    pa, pb = pts(a), pts(b)
    return min(math.hypot(x[0] - y[0], x[1] - y[1]) for x in pa for y in pb) - width


# The priors of runtime/planner/human_limits.h (no model, or a model without a limits section).
PRIOR_LIMITS = {"max_step_bh": 0.530, "max_step_length_bh": 0.530, "max_back_step_length_bh": 0.530,
                "max_step_width_bh": 0.530, "max_step_turn_deg": 180.0, "min_feet_gap_bh": 0.0,
                "max_feet_distance_bh": 0.530, "max_feet_yaw_deg": 90.0,
                "max_feet_toe_in_deg": 90.0, "max_feet_crossing_bh": 0.0,
                "foot_length_bh": 0.152, "foot_width_bh": 0.055}


def model_limits(model_path):
    """The limits a model gives the planner (its population's `limits`, else the priors)."""
    if model_path is None:
        return dict(PRIOR_LIMITS)
    d = json.load(open(model_path))
    return dict(d["population"].get("limits", PRIOR_LIMITS))


def limits_people_break(take, bh, lim=PRIOR_LIMITS):
    """The limits of `lim` (human_limits.h names) this captured trial itself breaks, measured here
    independently of the planner's code: every move in the frame of both feet before its lift,
    every support pose after it (the start's own relation admitted, as the planner does)."""
    feet = dict(take["first"])
    length, width = lim["foot_length_bh"] * bh, lim["foot_width_bh"] * bh

    def lateral(l, r):
        mean = math.atan2(math.sin(l[2]) + math.sin(r[2]), math.cos(l[2]) + math.cos(r[2]))
        return (r[0] - l[0]) * math.cos(mean) + (r[1] - l[1]) * math.sin(mean)

    gap0 = capsule_gap(feet["left"], feet["right"], length, width)
    yaw0 = wrap(feet["left"][2] - feet["right"][2])
    dist0 = math.hypot(feet["right"][0] - feet["left"][0], feet["right"][1] - feet["left"][1])
    lat0 = lateral(feet["left"], feet["right"])
    broken = set()
    for i, (f, p) in enumerate(take["moves"]):
        if i > 0 and take["moves"][i - 1][0] == f:
            broken.add("alternation")
        o = "right" if f == "left" else "left"
        a, b = feet[f], feet[o]
        h = math.atan2(math.sin(a[2]) + math.sin(b[2]), math.cos(a[2]) + math.cos(b[2]))
        dx, dy = p[0] - a[0], p[1] - a[1]
        across = math.cos(h) * dx + math.sin(h) * dy
        along = -math.sin(h) * dx + math.cos(h) * dy
        if math.hypot(dx, dy) > lim["max_step_bh"] * bh:
            broken.add("max_step_bh")
        if along > lim["max_step_length_bh"] * bh:
            broken.add("max_step_length_bh")
        if -along > lim["max_back_step_length_bh"] * bh:
            broken.add("max_back_step_length_bh")
        if abs(across) > lim["max_step_width_bh"] * bh:
            broken.add("max_step_width_bh")
        if abs(math.degrees(wrap(p[2] - a[2]))) > lim["max_step_turn_deg"]:
            broken.add("max_step_turn_deg")
        feet[f] = p
        l, r = feet["left"], feet["right"]
        yaw = wrap(l[2] - r[2])
        if yaw > max(math.radians(lim["max_feet_yaw_deg"]), yaw0):
            broken.add("max_feet_yaw_deg")
        if -yaw > max(math.radians(lim["max_feet_toe_in_deg"]), -yaw0):
            broken.add("max_feet_toe_in_deg")
        if math.hypot(r[0] - l[0], r[1] - l[1]) > max(lim["max_feet_distance_bh"] * bh, dist0):
            broken.add("max_feet_distance_bh")
        if lateral(l, r) < min(-lim["max_feet_crossing_bh"] * bh, lat0):
            broken.add("max_feet_crossing_bh")
        if capsule_gap(l, r, length, width) < min(lim["min_feet_gap_bh"] * bh, gap0):
            broken.add("min_feet_gap_bh")
    return broken


def into_planned_end(take, plan):
    """The person's moves with each foot's last one replaced by the plan's final footprint of
    that foot: the person's way into the end stance the plan keeps (the start relation carried
    to the goal, as issue 12 asks), as a take for limits_people_break."""
    final = {f: (plan["final"][f]["x_m"], plan["final"][f]["y_m"],
                 math.radians(plan["final"][f]["heading_deg"])) for f in ("left", "right")}
    last = {}
    for i, (f, _) in enumerate(take["moves"]):
        last[f] = i
    moves = [(f, final[f] if last[f] == i else p) for i, (f, p) in enumerate(take["moves"])]
    return dict(take, moves=moves)


def stepping_time(moves):
    """First lift-off to last touch-down of (lift, land) pairs."""
    return max(b for _, b in moves) - min(a for a, _ in moves) if moves else 0.0


def timing_medians(paths):
    """Medians of first lift, swing, double support and settle over the takes (the planner's
    priors without a model, planner_settings.h)."""
    first, swing, double, settle = [], [], [], []
    for path in paths:
        d = json.load(open(path))
        if not (d["starts_at_rest"] and d["ends_at_rest"]):
            continue
        prev, moves = {}, []
        for s in sorted(d["stances"], key=lambda s: s["start_s"]):
            if s["foot"] in prev:
                moves.append((prev[s["foot"]]["end_s"], s["start_s"]))
            prev[s["foot"]] = s
        if not moves:
            continue
        moves.sort(key=lambda m: m[1])
        first.append(moves[0][0])
        swing += [b - a for a, b in moves]
        double += [max(moves[i + 1][0] - moves[i][1], 0.0) for i in range(len(moves) - 1)]
        settle.append(d["duration_s"] - moves[-1][1])
    m = statistics.median
    return m(first), m(swing), m(double), m(settle)


def plan_moves(plan):
    return [(fp["foot"], (fp["x_m"], fp["y_m"], math.radians(fp["heading_deg"])))
            for fp in plan["footprints"]]


def footprint_error(planned, captured):
    d = [math.hypot(p[1][0] - c[1][0], p[1][1] - c[1][1]) for p, c in zip(planned, captured)]
    h = [abs(math.degrees(wrap(p[1][2] - c[1][2]))) for p, c in zip(planned, captured)]
    return sum(d) / len(d), sum(h) / len(h)


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def plan_like(binary, model, takes, work, options=None, extra=()):
    """Plans of `takes` as `holostep plan --like` replans them (start: the first stance of each
    foot and the initial pelvis; goal: the final pelvis), all in one `--requests` call; options
    per take: {"foot", "steps", "seed", "variability"}; `extra` may hold "--placement X" (a
    column of the CSV: the command line's applies to single requests only) and "--no-model".
    Returns the plans (dicts) in order."""
    extra = list(extra)
    placement = "auto"
    if "--placement" in extra:
        i = extra.index("--placement")
        placement = extra[i + 1]
        del extra[i:i + 2]
    path = os.path.join(work, "like-requests.csv")
    cols = ["id", "dx_m", "dy_m", "gamma_deg", "body_height_m", "foot", "steps", "seed",
            "variability", "placement"] + [f"from_{p}_{c}" for p in ("pelvis", "left", "right")
                                           for c in ("x_m", "y_m", "heading_deg")]
    with open(path, "w") as f:
        f.write(",".join(cols) + "\n")
        for i, t in enumerate(takes):
            o = (options or [{}] * len(takes))[i]
            to = relative(t["pelvis0"], t["pelvis1"])
            cells = [t["name"], repr(to[0]), repr(to[1]), repr(math.degrees(to[2])), repr(t["bh"]),
                     o.get("foot", "auto"), str(o.get("steps", "auto")), str(o.get("seed", 0)),
                     repr(o.get("variability", 0.0)), placement]
            for p in (t["pelvis0"], t["first"]["left"], t["first"]["right"]):
                cells += [repr(p[0]), repr(p[1]), repr(math.degrees(p[2]))]
            f.write(",".join(cells) + "\n")
    out = os.path.join(work, "like-plans.jsonl")
    m = [] if model is None else ["--model", model]
    rc, _, err = run([binary, "plan"] + m + list(extra) + ["--requests", path, "--out", out])
    if rc not in (0, 1) or not os.path.exists(out):
        raise RuntimeError(f"plan --requests failed: {err[-2000:]}")
    return [json.loads(line) for line in open(out)]


def design_halves(takes, trials_csv, parts=2):
    """Part 0 .. parts-1 of each take, by design entry (trials.csv): within each design
    orientation the entries, in order of their position, take the parts in turn, so that every
    part holds every orientation and positions all round, and a trial and its repeat share a
    part. By name order when there is no trials.csv."""
    entry = {}
    if trials_csv and os.path.exists(trials_csv):
        for row in csv.DictReader(open(trials_csv)):
            entry[row["file"].rsplit(".", 1)[0]] = (float(row["target_theta_deg"]),
                                                    float(row["target_x_cm"]),
                                                    float(row["target_y_cm"]),
                                                    int(row["target_index"]))
    if not all(t["name"] in entry for t in takes):
        return {t["name"]: i % parts for i, t in enumerate(takes)}
    half_of = {}
    start = 0
    for theta in sorted(set(e[0] for e in entry.values())):
        same = sorted(set(e for e in entry.values() if e[0] == theta), key=lambda e: e[1:])
        for i, e in enumerate(same):
            half_of[e] = (start + i) % parts
        start += len(same)
    return {t["name"]: half_of[entry[t["name"]]] for t in takes}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", required=True)
    ap.add_argument("--takes", default=None)
    ap.add_argument("--c3d", default=None, help="folder of captures to analyse first")
    ap.add_argument("--folds", type=int, default=10)
    ap.add_argument("--split", choices=("cv", "half"), default="cv")
    ap.add_argument("--trials", default=None, help="trials.csv (default: beside the captures)")
    ap.add_argument("--aggregate-only", action="store_true",
                    help="fit as the built-in model is fitted (no exemplars)")
    ap.add_argument("--markdown", default=None)
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--check-aims", action="store_true")
    ap.add_argument("--keep", default=None, help="folder for the fold models and plans")
    args = ap.parse_args(argv)

    work = args.keep or tempfile.mkdtemp(prefix="holostep-planval-")
    os.makedirs(work, exist_ok=True)
    required = os.environ.get("HOLOSTEP_REQUIRE_SHARED_DATA") == "1"
    if args.c3d is not None:
        captures = sorted(p for p in glob.glob(os.path.join(args.c3d, "*.c3d"))
                          if os.path.basename(p) not in ("Body.c3d", "Left.c3d", "Right.c3d"))
        if not captures:
            print(f"no captures in {args.c3d}", file=sys.stderr)
            return 1 if required else 77
        if args.trials is None:
            args.trials = os.path.join(args.c3d, "trials.csv")
        args.takes = os.path.join(work, "takes")
        rc, _, err = run([args.bin, "analyze", "--quiet", "--out", args.takes] + captures)
        if rc != 0:
            print(f"analyze failed:\n{err[-2000:]}", file=sys.stderr)
            return 1
    if args.takes is None:
        ap.error("give --takes or --c3d")
    paths = sorted(glob.glob(os.path.join(args.takes, "*.take.json")))
    if not paths:
        print(f"no *.take.json in {args.takes}", file=sys.stderr)
        return 1 if required else 77
    takes = [load_take(p) for p in paths]
    usable = [t for t in takes if t["rest"] and t["foot"] in ("left", "right") and t["count"] >= 1]
    if args.split == "half":
        half = design_halves(takes, args.trials)
        fold_of = {t["name"]: half[t["name"]] for t in takes}
        folds = 2
    else:
        fold_of = {t["name"]: i % args.folds for i, t in enumerate(takes)}
        folds = args.folds

    variants = {"planner": [], "planner-rule": ["--placement", "rule"], "rule-only": ["--no-model"]}
    results = {v: {} for v in list(variants) + ["forced-planner", "forced-rule"]}
    limits_of = {}  # trial -> the limits of the model that planned it
    fit_extra = ["--aggregate-only"] if args.aggregate_only else []
    for k in range(folds):
        held = [t for t in takes if fold_of[t["name"]] == k]
        train = [t["path"] for t in takes if fold_of[t["name"]] != k]
        model = os.path.join(work, f"fold{k}.model.json")
        rc, _, err = run([args.bin, "fit", "--quiet", "--max-reach", "0.6", "--out", model] +
                         fit_extra + train)
        if rc != 0:
            print(f"fit of fold {k} failed:\n{err}", file=sys.stderr)
            return 1
        held = [t for t in held if t in usable]
        if not held:
            continue
        lim = model_limits(model)
        for t in held:
            limits_of[t["name"]] = lim
        for v, extra in variants.items():
            plans = plan_like(args.bin, None if v == "rule-only" else model, held, work,
                              extra=extra)
            for t, p in zip(held, plans):
                results[v][t["name"]] = p
        # Forced captured foot and count.
        forced = [{"foot": t["foot"], "steps": t["count"]} for t in held]
        for v, extra in (("forced-planner", []), ("forced-rule", ["--placement", "rule"])):
            plans = plan_like(args.bin, model, held, work, forced, extra=extra)
            for t, p in zip(held, plans):
                results[v][t["name"]] = p

    for v, plans in results.items():
        with open(os.path.join(work, f"{v}.json"), "w") as f:
            json.dump(plans, f)

    def summary(name, get_moves):
        foot = count = within = equal = 0
        dist, head, fin_d, fin_h, used_exemplar, used_aggregate = [], [], [], [], 0, 0
        duration = []
        errors = 0
        for t in usable:
            planned = get_moves(t)
            if planned is None:
                errors += 1
                continue
            plan_foot, plan_count, moves, placement, times = planned
            foot += plan_foot == t["foot"]
            count += plan_count == t["count"]
            within += abs(plan_count - t["count"]) <= 1
            used_exemplar += placement == "exemplar"
            used_aggregate += placement == "aggregate"
            if times is not None:
                duration.append(abs(stepping_time(times) - stepping_time(t["times"])))
            if plan_count == t["count"] and plan_count > 0:
                equal += 1
                d, h = footprint_error(moves, t["moves"])
                dist.append(d)
                head.append(h)
            # Each foot's final footprint against the captured one.
            last_p = dict(t["first"])
            for f, p in moves:
                last_p[f] = p
            last_c = dict(t["first"])
            for f, p in t["moves"]:
                last_c[f] = p
            fin_d.append(statistics.mean(math.hypot(last_p[f][0] - last_c[f][0],
                                                    last_p[f][1] - last_c[f][1])
                                         for f in ("left", "right")))
            fin_h.append(statistics.mean(abs(math.degrees(wrap(last_p[f][2] - last_c[f][2])))
                                         for f in ("left", "right")))
        n = len(usable)
        return {"variant": name, "trials": n, "errors": errors, "foot": foot / n,
                "count": count / n, "within1": within / n, "equal": equal,
                "median_dist_m": statistics.median(dist) if dist else float("nan"),
                "mean_dist_m": statistics.mean(dist) if dist else float("nan"),
                "median_head_deg": statistics.median(head) if head else float("nan"),
                "final_dist_m": statistics.mean(fin_d), "final_head_deg": statistics.mean(fin_h),
                "exemplar_share": used_exemplar / n, "aggregate_share": used_aggregate / n,
                "duration_s": statistics.median(duration) if duration else float("nan")}

    def from_plan(v):
        def get(t):
            p = results[v].get(t["name"])
            if p is None or p.get("schema") != "holostep.plan/1":
                return None
            times = [(fp["lift_s"], fp["land_s"]) for fp in p["footprints"]]
            return p["starting_foot"], p["step_count"], plan_moves(p), p["placement"], times
        return get

    rows = [summary(v, from_plan(v)) for v in results]
    rows.append(summary("issue rule baseline (captured foot, count)",
                        lambda t: (t["foot"], t["count"], baseline(t), "rule", None)))

    # Exemplars against rules on the same trials: those where both forced plans kept the count.
    paired = []
    for t in usable:
        a, b = results["forced-planner"].get(t["name"]), results["forced-rule"].get(t["name"])
        if a and b and a["step_count"] == t["count"] == b["step_count"] and t["count"] > 0:
            paired.append((footprint_error(plan_moves(a), t["moves"])[0],
                           footprint_error(plan_moves(b), t["moves"])[0],
                           footprint_error(baseline(t), t["moves"])[0]))
    # The planner against the baseline on the trials where the planner's count is the
    # person's (the target compares these).
    equal_pairs = []
    for t in usable:
        p = results["planner"].get(t["name"])
        if p and p.get("schema") == "holostep.plan/1" and p["step_count"] == t["count"] > 0:
            equal_pairs.append((footprint_error(plan_moves(p), t["moves"])[0],
                                footprint_error(baseline(t), t["moves"])[0]))
    placed = "aggregate placement" if args.aggregate_only else "exemplars"
    paired_text = ""
    if equal_pairs:
        cols = list(zip(*equal_pairs))
        paired_text += (
            f"\nPlanner (auto) on its {len(equal_pairs)} equal-count trials: "
            f"{100 * statistics.median(cols[0]):.1f} cm median ({100 * statistics.mean(cols[0]):.1f} cm "
            f"mean); the issue's rule baseline on the same trials "
            f"{100 * statistics.median(cols[1]):.1f} cm ({100 * statistics.mean(cols[1]):.1f} cm).\n")
    if paired:
        cols = list(zip(*paired))
        paired_text += (
            f"Same {len(paired)} trials (captured foot and count forced, kept by both placements): "
            f"{placed} {100 * statistics.median(cols[0]):.1f} cm median "
            f"({100 * statistics.mean(cols[0]):.1f} cm mean), rules "
            f"{100 * statistics.median(cols[1]):.1f} cm ({100 * statistics.mean(cols[1]):.1f} cm), "
            f"issue rule baseline {100 * statistics.median(cols[2]):.1f} cm "
            f"({100 * statistics.mean(cols[2]):.1f} cm); {placed} closer in "
            f"{sum(a < b for a, b, _ in paired)} of {len(paired)}.\n")

    header = ("| variant | trials | starting foot | count exact | count within 1 | equal counts | "
              "footprint distance, median (mean) | heading error, median | final footprints "
              "(mean distance, heading) | stepping duration error, median | plans from "
              "exemplars / aggregate |")
    lines = [header, "|" + "---|" * 11]
    for r in rows:
        dur = "–" if math.isnan(r["duration_s"]) else f"{r['duration_s']:.2f} s"
        lines.append(
            f"| {r['variant']} | {r['trials']} | {100 * r['foot']:.1f} % | {100 * r['count']:.1f} % | "
            f"{100 * r['within1']:.1f} % | {r['equal']} | {100 * r['median_dist_m']:.1f} cm "
            f"({100 * r['mean_dist_m']:.1f} cm) | {r['median_head_deg']:.1f} deg | "
            f"{100 * r['final_dist_m']:.1f} cm, {r['final_head_deg']:.1f} deg | {dur} | "
            f"{100 * r['exemplar_share']:.0f} % / {100 * r['aggregate_share']:.0f} % |")

    # Which captured trials break the limits of the model that planned them, and the prior ones.
    broken, any_broken = {}, 0
    prior_broken, any_prior = {}, 0
    for t in usable:
        b = limits_people_break(t, t["bh"], limits_of[t["name"]])
        any_broken += bool(b)
        for x in b:
            broken[x] = broken.get(x, 0) + 1
        b = limits_people_break(t, t["bh"])
        any_prior += bool(b)
        for x in b:
            prior_broken[x] = prior_broken.get(x, 0) + 1
    people_text = (f"\nCaptured trials that break a limit of the model that planned them: "
                   f"{any_broken} of {len(usable)}"
                   + (" (" + ", ".join(f"{k} {v}" for k, v in sorted(broken.items())) + ")"
                      if broken else "") +
                   f"; the priors (no model): {any_prior} (" +
                   ", ".join(f"{k} {v}" for k, v in sorted(prior_broken.items())) + ").\n")
    # Every count a limit raised, and whether the person's own footprints break a limit.
    raises = []
    for v in ("planner", "planner-rule"):
        for t in usable:
            p = results[v].get(t["name"])
            if not p or p.get("schema") != "holostep.plan/1":
                continue
            for o in p.get("overrides", []):
                if o["what"] == "step_count_raised":
                    raises.append((v, t, o, limits_people_break(t, t["bh"], limits_of[t["name"]])))
    raise_text = ""
    unexplained = []
    for v in ("planner", "planner-rule"):
        mine = [r for r in raises if r[0] == v]
        by_limit = {}
        for _, _, o, _ in mine:
            by_limit[o["limit"]] = by_limit.get(o["limit"], 0) + 1
        beyond = [r for r in mine if r[2]["used"] > r[1]["count"]]
        # The person's footprints are a plan only for the person's starting foot.
        other_foot = [r for r in beyond if results[v][r[1]["name"]]["starting_foot"] != r[1]["foot"]]
        same_foot = [r for r in beyond if r not in other_foot]
        kept = [r for r in same_foot if not r[3]]
        # Of those, the ones where the person's way into the plan's own end stance breaks a
        # limit: the end stance (the start relation carried), not a limit, costs the move.
        by_end = [r for r in kept
                  if limits_people_break(into_planned_end(r[1], results[v][r[1]["name"]]),
                                         r[1]["bh"], limits_of[r[1]["name"]])]
        kept = [r for r in kept if r not in by_end]
        if v == "planner":
            unexplained = kept
        raise_text += (f"Step count raised by a limit ({v}): {len(mine)} of {len(usable)} plans"
                       + (" (" + ", ".join(f"{k} {n}" for k, n in sorted(by_limit.items())) + ")"
                          if by_limit else "") +
                       f"; beyond the person's count with the person's starting foot in "
                       f"{len(same_foot)}, of which the person's own footprints break a limit in "
                       f"{len(same_foot) - len(kept) - len(by_end)}, their way into the plan's "
                       f"end stance (the start relation) in {len(by_end)}"
                       + (" (" + ", ".join(f"{r[1]['name']}: {r[2]['limit']}" for r in by_end) +
                          ")" if by_end else "") +
                       f", neither in {len(kept)}"
                       + (" (kept every limit: " + ", ".join(
                           f"{r[1]['name']}: {r[2]['limit']} raised {r[2]['requested']} -> "
                           f"{r[2]['used']}, person {r[1]['count']}" for r in kept) + ")"
                          if kept else "") +
                       f"; with the other starting foot in {len(other_foot)}"
                       + (" (" + ", ".join(f"{r[1]['name']}: {r[2]['limit']} raised "
                                           f"{r[2]['requested']} -> {r[2]['used']}, person "
                                           f"{r[1]['count']}" for r in other_foot) + ")"
                          if other_foot else "") + ".\n")
    fl, sw, ds, st = timing_medians(paths)
    timing_text = (f"Timing medians of these takes: first lift {fl:.2f} s, swing {sw:.2f} s, "
                   f"double support {ds:.2f} s, settle {st:.2f} s.\n")
    text = "\n".join(lines) + "\n" + paired_text + people_text + raise_text + timing_text
    print(text)
    if args.markdown:
        with open(args.markdown, "w") as f:
            f.write(text)
    ok = True
    if args.check:
        planner = rows[0]
        base = rows[-1]
        closer = bool(equal_pairs) and (statistics.median(c[0] for c in equal_pairs) <
                                        statistics.median(c[1] for c in equal_pairs))
        ok = (planner["within1"] >= 0.95 and closer and
              planner["final_dist_m"] <= base["final_dist_m"] + 1e-6 and not unexplained)
        print("targets " + ("met" if ok else "NOT met"))
    if args.check_aims:
        planner = rows[0]
        aims = (planner["median_dist_m"] <= 0.045 and planner["duration_s"] <= 0.15 and
                planner["within1"] >= 0.97)
        print("aims " + ("met" if aims else "NOT met") +
              f" (footprints {100 * planner['median_dist_m']:.1f} cm <= 4.5, duration "
              f"{planner['duration_s']:.2f} s <= 0.15, within one {100 * planner['within1']:.1f} % "
              ">= 97)")
        ok = ok and aims
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
