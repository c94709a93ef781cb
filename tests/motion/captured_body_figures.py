#!/usr/bin/python3
"""The body figures of issue 17 for people: the seed trials' markers (../shared/data/
epfl-stepping-subject12, 480 Hz C3D, read by the independent tests/tools/c3d_numpy.py), measured
with the same functions as HoloStep's written files (tests/gltf/body_figures.py).

  captured_body_figures.py --c3d DIR [--json OUT] [--check] [--motion-settings H]

  * Pelvis: the midpoint of M012 / M013 (pelvis left / right), every second frame (240 Hz), the
    2nd-order zero-phase 6 Hz low-pass, second differences at 60 Hz: peak acceleration per trial.
  * Yaw leads, in trials whose pelvis turns 60 degrees or more: the pelvis's yaw from
    M012 -> M013, the trunk's from M014 -> M015 (upper trunk), the head's from a rigid fit of
    M016-M018 (Kabsch, against the trial's first frame); each relative to its start. The lead of
    each over the pelvis: the time advance tau that best fits segment(t) = pelvis(t + tau), and
    the largest angle it leads by (markers low-passed at 6 Hz first).
Frames where a marker reads exactly (0, 0, 0) are dropouts the files do not flag (4 trials open
with them); each trial is trimmed to the frames where all markers used are present.

--check: fails (exit 1) unless the 4.5 m/s2 the animations must keep is a human bound (at or
above the people's 95th percentile of the per-trial peak), the people's median agrees with the
issue's own computation (2.3 m/s2, within 0.15), and the motion's default lead times
(runtime/motion/motion_settings.h, given with --motion-settings) lie within the people's
inter-quartile range. Exit 77 when the data is absent
(unless HOLOSTEP_REQUIRE_SHARED_DATA=1).
"""
import argparse
import glob
import json
import math
import os
import re
import sys

import numpy as np
from scipy.signal import butter, filtfilt

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "tools"))
sys.path.insert(0, os.path.join(HERE, "..", "gltf"))
import body_figures  # noqa: E402
import c3d_numpy  # noqa: E402

PELVIS_L, PELVIS_R, TRUNK_A, TRUNK_B = 12, 13, 14, 15
HEAD = (16, 17, 18)
MIN_TURN_DEG = 60.0
PELVIS_BOUND_MPS2 = 4.5
ISSUE_PEOPLE_MEDIAN_MPS2 = 2.3  # issue 17's figure for the seed trials (same filter)


def present(points, markers):
    """Frames [first, last] where every marker is read (not the dropout value 0, 0, 0)."""
    ok = ~np.all(points[:, markers] == 0.0, axis=2).any(axis=1)
    idx = np.nonzero(ok)[0]
    return (int(idx[0]), int(idx[-1])) if len(idx) else None


def unwrapped_yaw(v):
    return np.unwrap(np.arctan2(v[:, 1], v[:, 0]))


def rigid_yaw(markers):
    """Yaw (about +Z) of the rotation carrying the first frame's marker triangle to each frame."""
    c0 = markers[0] - markers[0].mean(axis=0)
    c = markers - markers.mean(axis=1, keepdims=True)
    h = np.einsum("mi,fmj->fij", c0, c)
    u, _, vt = np.linalg.svd(h)
    d = np.sign(np.linalg.det(np.einsum("fij,fjk->fik", np.transpose(vt, (0, 2, 1)),
                                        np.transpose(u, (0, 2, 1)))))
    fix = np.ones((len(d), 3))
    fix[:, 2] = d
    r = np.einsum("fji,fj,fkj->fik", vt, fix, u)  # V diag(1, 1, d) U^T
    return np.unwrap(np.arctan2(r[:, 1, 0], r[:, 0, 0]))


def trial_figures(path):
    c = c3d_numpy.read(path)
    p = c.points_m
    rate = c.rate_hz
    out = {"file": os.path.basename(path)}
    span = present(p, [PELVIS_L, PELVIS_R])
    mid = 0.5 * (p[span[0]:span[1] + 1, PELVIS_L] + p[span[0]:span[1] + 1, PELVIS_R])
    step = int(round(rate / body_figures.SAMPLE_HZ))
    out["pelvis_peak_mps2"], out["pelvis_peak_s"] = body_figures.pelvis_peak_acceleration(
        mid[::step])
    span = present(p, [PELVIS_L, PELVIS_R, TRUNK_A, TRUNK_B, *HEAD])
    q = p[span[0]:span[1] + 1]
    b, a = butter(2, body_figures.CUTOFF_HZ / (0.5 * rate))
    q = filtfilt(b, a, q, axis=0)
    t = np.arange(len(q)) / rate
    pelvis = unwrapped_yaw(q[:, PELVIS_R] - q[:, PELVIS_L])
    pelvis -= pelvis[0]
    out["turn_deg"] = math.degrees(pelvis[-1])
    if abs(out["turn_deg"]) >= MIN_TURN_DEG:
        trunk = unwrapped_yaw(q[:, TRUNK_B] - q[:, TRUNK_A])
        trunk -= trunk[0]
        head = rigid_yaw(q[:, list(HEAD)])
        head -= head[0]
        for name, seg in (("head", head), ("trunk", trunk)):
            tau, rms, angle = body_figures.yaw_lead(t, pelvis, seg)
            out[f"{name}_lead_s"] = tau
            out[f"{name}_fit_rms_deg"] = rms
            out[f"{name}_lead_max_deg"] = angle
        out["head_rate_max_degps"] = math.degrees(float(np.max(np.abs(np.gradient(head, t)))))
    return out


def setting(text, name):
    m = re.search(rf"float {name} = ([0-9.]+)f;", text)
    return float(m.group(1)) if m else None


def summary(values):
    v = np.asarray(values, float)
    return {"n": int(len(v)), "median": float(np.median(v)), "q1": float(np.percentile(v, 25)),
            "q3": float(np.percentile(v, 75)), "p95": float(np.percentile(v, 95)),
            "max": float(np.max(v)), "min": float(np.min(v))}


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--c3d", required=True)
    ap.add_argument("--json")
    ap.add_argument("--check", action="store_true")
    ap.add_argument("--motion-settings", help="runtime/motion/motion_settings.h, for --check")
    args = ap.parse_args(argv)
    files = sorted(glob.glob(os.path.join(args.c3d, "[0-9]*.c3d")),
                   key=lambda f: int(os.path.basename(f).split(".")[0]))
    if not files:
        required = os.environ.get("HOLOSTEP_REQUIRE_SHARED_DATA") == "1"
        print(f"captured_body_figures: no trials in {args.c3d}"
              + (" (HOLOSTEP_REQUIRE_SHARED_DATA=1: failing)" if required else " (skipped)"))
        return 1 if required else 77
    trials = [trial_figures(f) for f in files]
    turns = [r for r in trials if "head_lead_s" in r]
    figures = {
        "trials": len(trials),
        "pelvis_peak_mps2": summary([r["pelvis_peak_mps2"] for r in trials]),
        "turning_trials": len(turns),
        "head_lead_s": summary([r["head_lead_s"] for r in turns]),
        "trunk_lead_s": summary([r["trunk_lead_s"] for r in turns]),
        "head_lead_max_deg": summary([r["head_lead_max_deg"] for r in turns]),
        "trunk_lead_max_deg": summary([r["trunk_lead_max_deg"] for r in turns]),
        "head_fit_rms_deg": summary([r["head_fit_rms_deg"] for r in turns]),
        "head_rate_max_degps": summary([r["head_rate_max_degps"] for r in turns]),
    }
    worst = max(trials, key=lambda r: r["pelvis_peak_mps2"])
    pp = figures["pelvis_peak_mps2"]
    print(f"{len(trials)} trials: pelvis peak acceleration median {pp['median']:.2f} m/s2 "
          f"(IQR {pp['q1']:.2f}..{pp['q3']:.2f}, 95th percentile {pp['p95']:.2f}), max "
          f"{pp['max']:.2f} m/s2 ({worst['file']} at "
          f"{worst['pelvis_peak_s']:.2f} s)")
    for key, unit in (("head_lead_s", "s"), ("trunk_lead_s", "s"), ("head_lead_max_deg", "deg"),
                      ("trunk_lead_max_deg", "deg"), ("head_fit_rms_deg", "deg"),
                      ("head_rate_max_degps", "deg/s")):
        f = figures[key]
        print(f"{len(turns)} trials turning >= {MIN_TURN_DEG:.0f} deg: {key} median "
              f"{f['median']:.3f} {unit} (IQR {f['q1']:.3f}..{f['q3']:.3f}, range "
              f"{f['min']:.3f}..{f['max']:.3f})")
    if args.json:
        with open(args.json, "w") as out:
            json.dump({"figures": figures, "trials": trials}, out, indent=1)
    bad = []
    if args.check:
        if pp["p95"] > PELVIS_BOUND_MPS2:
            bad.append(f"people's pelvis peak: 95th percentile {pp['p95']:.2f} m/s2, above the "
                       f"animations' bound {PELVIS_BOUND_MPS2}: the bound is not a human one")
        if abs(pp["median"] - ISSUE_PEOPLE_MEDIAN_MPS2) > 0.15:
            bad.append(f"people's median pelvis peak {pp['median']:.2f} m/s2 disagrees with the "
                       f"issue's {ISSUE_PEOPLE_MEDIAN_MPS2} m/s2 (same filter)")
        if args.motion_settings:
            text = open(args.motion_settings).read()
            for key, name in (("head_lead_s", "head_yaw_lead_s"),
                              ("trunk_lead_s", "trunk_yaw_lead_s")):
                value = setting(text, name)
                f = figures[key]
                if value is None or not (f["q1"] <= value <= f["q3"]):
                    bad.append(f"{name} = {value} s lies outside the people's IQR "
                               f"{f['q1']:.3f}..{f['q3']:.3f} s")
                else:
                    print(f"{name} = {value} s: within the people's IQR")
    for b in bad:
        print(f"FAIL {b}")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
