#!/usr/bin/python3
"""A holostep.model/1 file whose per-bin starting-foot QDA is scikit-learn's own.

Reads *.take.json files (folders or files), keeps the episodes `holostep figures` draws (start and
end at rest, a starting foot, in range, target within --max-reach body heights), fits
sklearn.discriminant_analysis.QuadraticDiscriminantAnalysis(reg_param) per re-orientation bin on
(dx_bh, dy_bh) -> starting foot, and writes them into a copy of the base model (the built-in
default, runtime/model/default_model.json) together with the observed strategy counts. It is the
independent reference of the figures test (the contours `holostep figures` traces must be where
scikit-learn's predict_proba is 0.2 ... 0.8) and the model of the figures in docs/figures.md
until `holostep fit` writes one.

  sklearn_qda_model.py --base runtime/model/default_model.json --out M.json TAKE_OR_DIR...
"""
import argparse
import glob
import json
import math
import os
import sys

import numpy as np
import sklearn
from sklearn.discriminant_analysis import QuadraticDiscriminantAnalysis

CENTRES = [0, 45, 90, 135, 180, -135, -90, -45]
STRATEGIES = ["line_of_sight", "shortest_path", "other"]
MIN_PER_CLASS = 3  # a 2-D class covariance needs 3 points to have full rank (reg_param 0)


def gamma_bin(g):
    return int(math.floor((g + 22.5) / 45.0)) % 8


def take_files(inputs):
    files = []
    for p in inputs:
        files += sorted(glob.glob(os.path.join(p, "*.take.json"))) if os.path.isdir(p) else [p]
    return sorted(set(files))


def usable(d, max_reach):
    t = d.get("target", {})
    if not all(isinstance(v, (int, float)) for v in (t.get("dx_bh"), t.get("dy_bh"), d.get("gamma_deg"))):
        return False  # holostep refuses such a file (it reports the field); so does the reference
    ep = d.get("episode")
    if ep is not None and not ep.get("in_range", True):
        return False
    return (d["starts_at_rest"] and d["ends_at_rest"] and d["starting_foot"] is not None
            and math.hypot(t["dx_bh"], t["dy_bh"]) <= max_reach)


def episodes(inputs, max_reach):
    out = []
    for f in take_files(inputs):
        try:
            d = json.load(open(f))
        except (OSError, ValueError):
            continue  # holostep figures reports these; the reference just skips them
        if d.get("schema") == "holostep.take/1" and usable(d, max_reach):
            out.append(d)
    return out


def fit_bin(samples, reg_param):
    X = np.array([[d["target"]["dx_bh"], d["target"]["dy_bh"]] for d in samples])
    y = np.array([d["starting_foot"] for d in samples])
    counts = {c: int(np.sum(y == c)) for c in ("left", "right")}
    if min(counts.values()) < MIN_PER_CLASS:
        return None, {"count": len(samples), "fitted": False,
                      "reason": "fewer than %d episodes of a foot (left %d, right %d)"
                      % (MIN_PER_CLASS, counts["left"], counts["right"])}
    qda = QuadraticDiscriminantAnalysis(reg_param=reg_param, store_covariance=False).fit(X, y)
    assert list(qda.classes_) == ["left", "right"]
    classes = []
    for k, label in enumerate(qda.classes_):
        classes.append({"label": label, "count": counts[label], "prior": float(qda.priors_[k]),
                        "mean": [float(v) for v in qda.means_[k]],
                        "rotation": [[float(v) for v in row] for row in qda.rotations_[k]],
                        "scalings": [float(v) for v in qda.scalings_[k]]})
    return qda, {"count": len(samples), "fitted": True, "classes": classes}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("inputs", nargs="+")
    ap.add_argument("--base", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--reg-param", type=float, default=0.0)
    ap.add_argument("--max-reach", type=float, default=1.0)
    args = ap.parse_args()
    eps = episodes(args.inputs, args.max_reach)
    model = json.load(open(args.base))
    pop = model["population"]
    bins = []
    counts = [[0, 0, 0] for _ in range(8)]
    for b in range(8):
        samples = [d for d in eps if gamma_bin(d["gamma_deg"]) == b]
        bins.append(fit_bin(samples, args.reg_param)[1] if samples else
                    {"count": 0, "fitted": False, "reason": "no data"})
        for d in samples:
            counts[b][STRATEGIES.index(d["strategy"])] += 1
    pop["starting_foot"]["qda"] = {"reg_param": args.reg_param, "bins": bins}
    pop["strategy"]["counts"] = counts
    model["provenance"]["created_by"] = ("tests/tools/sklearn_qda_model.py (scikit-learn %s, "
                                         "reg_param %g)" % (sklearn.__version__, args.reg_param))
    model["provenance"]["episodes"] = len(eps)
    model["provenance"]["note"] = ("Reference model for the figures: the priors of the base "
                                   "model plus scikit-learn's per-bin QDA of %d episodes."
                                   % len(eps))
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        json.dump(model, f, indent=1)
    os.replace(tmp, args.out)
    fitted = sum(b["fitted"] for b in bins)
    print("sklearn_qda_model: %d episodes, %d of 8 bins fitted -> %s" % (len(eps), fitted, args.out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
