#!/usr/bin/python3
"""Reference values for the stepping model's fit (tests/model/sklearn_reference_test.cpp).

Run once with Debian 12's python3-sklearn (scikit-learn 1.2.1, numpy 1.24.2) under
/usr/bin/python3:

    /usr/bin/python3 tests/tools/make_sklearn_model_reference.py > tests/fixtures/sklearn_model_reference.json

Synthetic data only (seeded numpy): the seed study's trials may not be committed.
- QuadraticDiscriminantAnalysis(reg_param) on 2-D two-class sets shaped like one re-orientation
  bin of the seed (dx, dy in body heights, classes "left" / "right"): priors_, means_,
  scalings_, the covariance rotations_ @ diag(scalings_) @ rotations_.T, and decision_function
  and predict_proba on a grid.
- LogisticRegression (newton-cg, tol 1e-8: the tightest it converges at on these sets) on standardised columns: binary with C = 2 / lam and
  multinomial with C = 1 / lam, the penalties of analysis/model/softmax_regression.h.
"""
import json
import sys

import numpy as np
import sklearn
from sklearn.discriminant_analysis import QuadraticDiscriminantAnalysis
from sklearn.linear_model import LogisticRegression


def qda_case(name, x, labels, reg_params):
    grid = np.array([[gx, gy] for gx in np.linspace(-0.5, 0.5, 11) for gy in np.linspace(-0.5, 0.5, 11)])
    fits = []
    for reg in reg_params:
        q = QuadraticDiscriminantAnalysis(reg_param=reg)
        q.fit(x, labels)
        cov = [(r * s) @ r.T for r, s in zip(q.rotations_, q.scalings_)]
        fits.append({
            "reg_param": reg,
            "classes": [str(c) for c in q.classes_],
            "priors": q.priors_.tolist(),
            "means": q.means_.tolist(),
            "scalings": [s.tolist() for s in q.scalings_],
            "covariance": [c.tolist() for c in cov],
            # Two classes: decision_function = d_1 - d_0 = log P(right) / P(left).
            "decision": q.decision_function(grid).tolist(),
            "p_left": q.predict_proba(grid)[:, 0].tolist(),
        })
    return {"name": name, "x": x.tolist(), "labels": list(labels), "grid": grid.tolist(), "fits": fits}


def logistic_case(name, x, y, lams):
    # Column 0 is the intercept; the others standardised with ddof 0, as the C++ does.
    z = (x[:, 1:] - x[:, 1:].mean(axis=0)) / x[:, 1:].std(axis=0)
    classes = int(y.max()) + 1
    fits = []
    for lam in lams:
        c = (2.0 / lam) if classes == 2 else (1.0 / lam)
        m = LogisticRegression(C=c, solver="newton-cg", tol=1e-8, max_iter=10000,
                               multi_class="multinomial" if classes > 2 else "auto")
        m.fit(z, y)
        fits.append({"penalty": lam, "probabilities": m.predict_proba(z).tolist()})
    return {"name": name, "x": x.tolist(), "y": y.tolist(), "classes": classes, "fits": fits}


def main():
    rng = np.random.default_rng(2016)
    qda = []
    # The reference note's case: 40 + 25 samples, anisotropic.
    a = rng.multivariate_normal([-0.08, 0.10], [[0.012, 0.004], [0.004, 0.006]], 40)
    b = rng.multivariate_normal([0.10, 0.05], [[0.008, -0.003], [-0.003, 0.015]], 25)
    qda.append(qda_case("anisotropic 40+25", np.vstack([a, b]), ["left"] * 40 + ["right"] * 25,
                        [0.0, 0.001, 0.01, 0.1, 0.5]))
    # One seed bin: 12 + 9 targets on rings up to 0.45 bh.
    ang = rng.uniform(0, 2 * np.pi, 21)
    rad = rng.choice([0.07, 0.17, 0.27, 0.39], 21)
    x = np.stack([rad * np.cos(ang), rad * np.sin(ang)], axis=1)
    labels = ["left" if (xi[0] < 0) != (i % 7 == 0) else "right" for i, xi in enumerate(x)]
    qda.append(qda_case("seed-like bin", x, labels, [0.0, 0.0003, 0.003, 0.03]))
    # Small classes: 3 + 2 (a 2-sample class only with reg_param > 0, as the fitter requires).
    x = np.array([[-0.2, 0.1], [-0.1, 0.25], [-0.15, -0.05], [0.2, 0.1], [0.1, 0.3]])
    qda.append(qda_case("3+2", x, ["left", "left", "left", "right", "right"], [0.01, 0.2]))
    # A collinear class (all on a line) with regularisation.
    x = np.array([[-0.3, -0.3], [-0.1, -0.1], [0.0, 0.0], [0.2, 0.2], [0.1, -0.2], [0.3, 0.0],
                  [0.2, -0.1], [0.25, 0.15]])
    qda.append(qda_case("collinear left", x, ["left"] * 4 + ["right"] * 4, [0.05]))

    logistic = []
    n = 80
    x = rng.normal(size=(n, 4)) * [0.2, 0.3, 1.0, 0.5] + [0.0, 0.1, 0.0, 2.0]
    score = 3.0 * x[:, 0] - 2.0 * x[:, 2] + 0.5
    y = (rng.uniform(size=n) < 1 / (1 + np.exp(-score))).astype(int)
    logistic.append(logistic_case("binary", np.hstack([np.ones((n, 1)), x]), y, [0.1, 1.0, 10.0]))
    s = np.stack([np.zeros(n), 2 * x[:, 0] + x[:, 1], -x[:, 2] + 0.5 * x[:, 3]], axis=1)
    p = np.exp(s) / np.exp(s).sum(axis=1, keepdims=True)
    y = np.array([rng.choice(3, p=pi) for pi in p])
    logistic.append(logistic_case("three classes", np.hstack([np.ones((n, 1)), x]), y, [0.3, 3.0]))

    json.dump({"generator": "tests/tools/make_sklearn_model_reference.py",
               "sklearn": sklearn.__version__, "numpy": np.__version__,
               "qda": qda, "logistic": logistic}, sys.stdout, indent=None)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
