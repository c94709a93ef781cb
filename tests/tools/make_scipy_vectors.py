#!/usr/bin/python3
"""Writes tests/fixtures/scipy_vectors.json: reference outputs of scipy/numpy for the numeric
stages of the stance analysis (analysis/stance), read by the C++ parity tests in tests/stance/.

Only /usr/bin/python3 sees Debian's python3-scipy (1.10.1) and numpy (1.24.2). Inputs are stored
next to the outputs (JSON numbers round-trip doubles exactly), so the C++ side never has to
re-create random noise or trigonometric test signals bit for bit. Missing samples are null.

    /usr/bin/python3 tests/tools/make_scipy_vectors.py [--out FILE]
"""

import argparse
import json
import os

import numpy as np
import scipy
from scipy import signal
from scipy.interpolate import CubicSpline

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_OUT = os.path.normpath(os.path.join(HERE, "..", "fixtures", "scipy_vectors.json"))
SEED = 20240613


def floats(a):
    """List of Python floats (NaN -> None) so json writes exact shortest-repr numbers."""
    return [None if np.isnan(v) else float(v) for v in np.asarray(a, dtype=float).ravel()]


def butter_cases():
    cases = []
    designs = [(3, 5.0, fs) for fs in (480.0, 60.0, 100.0, 120.0, 200.0, 250.0)]
    designs += [(n, 5.0, 480.0) for n in (1, 2, 4, 5, 6)]
    designs += [(n, 12.0, 100.0) for n in (2, 4)]
    for order, fc, fs in designs:
        wn = fc / (fs / 2)
        b, a = signal.butter(order, wn)
        # butter's pre-warped cut-off (internal fs = 2), as numpy's tan computes it here: numpy may
        # use a vectorised tan that differs from the C library's in the last bit.
        warped = 2 * 2.0 * np.tan(np.pi * np.asarray(wn) / 2.0)
        cases.append({"order": order, "cutoff_hz": fc, "rate_hz": fs, "wn": wn,
                      "warped": float(warped), "b": floats(b), "a": floats(a),
                      "zi": floats(signal.lfilter_zi(b, a))})
    return cases


def filtfilt_case(name, order, fc, fs, x):
    b, a = signal.butter(order, fc / (fs / 2))
    return {"name": name, "order": order, "cutoff_hz": fc, "rate_hz": fs, "b": floats(b),
            "a": floats(a), "x": floats(x), "y": floats(signal.filtfilt(b, a, x))}


def filtfilt_cases(rng):
    cases = []
    # analysis.md section 2: 10 s at 480 Hz, millimetres.
    t = np.arange(4800) / 480.0
    x = (1000 * np.sin(2 * np.pi * 0.8 * t) + 300 * np.cos(2 * np.pi * 1.7 * t) + 50 * t
         + rng.normal(0.0, 1.0, t.size))
    cases.append(filtfilt_case("analysis_md_4800", 3, 5.0, 480.0, x))
    # The shortest signal filtfilt accepts for order 3 (padlen 12).
    cases.append(filtfilt_case("short_13", 3, 5.0, 480.0, rng.normal(0.0, 1.0, 13)))
    t60 = np.arange(600) / 60.0
    x60 = 0.4 * np.sin(2 * np.pi * 0.5 * t60) + 0.05 * np.sin(2 * np.pi * 9.0 * t60) + 1.2
    cases.append(filtfilt_case("rate_60", 3, 5.0, 60.0, x60))
    cases.append(filtfilt_case("noise_1000", 3, 5.0, 480.0, rng.normal(0.0, 1.0, 1000)))
    cases.append(filtfilt_case("order4_100hz", 4, 12.0, 100.0, rng.normal(5.0, 2.0, 300)))
    return cases


def smooth_signal(rng, n, rate):
    t = np.arange(n) / rate
    return (0.12 * np.sin(2 * np.pi * 0.7 * t) + 0.03 * np.cos(2 * np.pi * 2.3 * t + 0.4)
            + 0.01 * t + rng.normal(0.0, 2e-4, n))


def spline_cases(rng):
    """Direct CubicSpline(t_valid, y_valid)(t_query) cases, including scipy's degenerate n=2, 3."""
    cases = []
    for n in (2, 3, 4, 5, 9):
        tv = np.sort(rng.uniform(0.0, 3.0, n))
        yv = rng.normal(0.0, 1.0, n)
        tq = np.linspace(tv[0] - 0.2, tv[-1] + 0.2, 25)  # includes extrapolation both sides
        cases.append({"name": "random_%d" % n, "t": floats(tv), "y": floats(yv),
                      "tq": floats(tq), "expected": floats(CubicSpline(tv, yv)(tq))})
    # A denser irregular case, queried at and between knots.
    tv = np.cumsum(rng.uniform(0.5, 1.5, 200))
    yv = np.sin(tv / 7.0) + rng.normal(0.0, 0.01, tv.size)
    tq = np.concatenate([tv[::17], (tv[:-1:13] + tv[1::13]) / 2])
    cases.append({"name": "irregular_200", "t": floats(tv), "y": floats(yv), "tq": floats(tq),
                  "expected": floats(CubicSpline(tv, yv)(tq))})
    return cases


def runs_of_nan(y):
    runs, i = [], 0
    while i < len(y):
        if np.isnan(y[i]):
            j = i
            while j < len(y) and np.isnan(y[j]):
                j += 1
            runs.append((i, j - i))
            i = j
        else:
            i += 1
    return runs


def reference_gap_fill(t, y, max_gap):
    """The HoloStep policy written independently with scipy: interior gaps <= max_gap from the
    not-a-knot spline through every valid sample, edge gaps <= max_gap hold the nearest valid
    value, longer gaps stay NaN."""
    valid = ~np.isnan(y)
    out = y.copy()
    first, last = np.flatnonzero(valid)[[0, -1]]
    spline = CubicSpline(t[valid], y[valid]) if valid.sum() >= 2 else None
    for start, length in runs_of_nan(y):
        if length > max_gap:
            continue
        idx = np.arange(start, start + length)
        if start == 0:
            out[idx] = y[first]
        elif start + length == len(y):
            out[idx] = y[last]
        else:
            out[idx] = spline(t[idx])
    return out


def gap_fill_cases(rng):
    cases = []

    def add(name, y, max_gap, times=None):
        t = np.arange(len(y), dtype=float) if times is None else times
        missing = np.flatnonzero(np.isnan(y))
        filled = reference_gap_fill(t, y, max_gap)
        # Only the missing frames: every other frame must come back unchanged.
        cases.append({"name": name, "t": None if times is None else floats(times),
                      "max_gap": max_gap, "y": floats(y), "missing": [int(i) for i in missing],
                      "expected_missing": floats(filled[missing])})

    n = 1200
    y = smooth_signal(rng, n, 480.0)
    for start, length in ((0, 15), (300, 1), (500, 61), (800, 120), (1000, 7), (1185, 15)):
        y[start:start + length] = np.nan
    add("index_times_1200", y, 120)
    add("index_times_1200_short_max", y.copy(), 60)
    add("seconds_times_1200", y.copy(), 120, np.arange(n) / 480.0)
    # Irregular time stamps (dropped frames) with gaps.
    times = np.cumsum(rng.uniform(0.9, 1.1, 500)) / 120.0
    y2 = smooth_signal(rng, 500, 120.0)
    y2[[3, 4, 5, 200, 201, 350]] = np.nan
    add("irregular_times_500", y2, 10, times)
    # Few valid samples: scipy's line (2 points) and parabola (3 points).
    y3 = np.full(12, np.nan)
    y3[[2, 7]] = [1.5, -0.25]
    add("two_valid", y3, 10)
    y4 = np.full(12, np.nan)
    y4[[1, 5, 9]] = [0.5, 2.0, -1.0]
    add("three_valid", y4, 10)
    y5 = np.full(12, np.nan)
    y5[[0, 3, 6, 11]] = [0.5, 2.0, -1.0, 0.25]
    add("four_valid", y5, 10)
    return cases


def unwrap_cases(rng):
    steps = rng.normal(0.0, 0.9, 400)
    steps[50] = np.pi  # exactly at the discontinuity threshold
    steps[51] = -np.pi
    p = np.cumsum(steps)
    wrapped = np.angle(np.exp(1j * p))
    return [{"name": "wrapped_walk", "p": floats(wrapped), "expected": floats(np.unwrap(wrapped))},
            {"name": "raw_walk", "p": floats(p), "expected": floats(np.unwrap(p))}]


def gradient_cases(rng):
    out = []
    for n in (2, 3, 50):
        f = rng.normal(0.0, 1.0, n)
        out.append({"f": floats(f), "expected": floats(np.gradient(f))})
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default=DEFAULT_OUT)
    args = parser.parse_args()
    rng = np.random.default_rng(SEED)
    doc = {
        "generator": "tests/tools/make_scipy_vectors.py",
        "scipy": scipy.__version__,
        "numpy": np.__version__,
        "seed": SEED,
        "butter": butter_cases(),
        "filtfilt": filtfilt_cases(rng),
        "spline": spline_cases(rng),
        "gap_fill": gap_fill_cases(rng),
        "unwrap": unwrap_cases(rng),
        "gradient": gradient_cases(rng),
    }
    with open(args.out, "w", encoding="utf-8") as f:
        json.dump(doc, f, separators=(",", ":"))
        f.write("\n")


if __name__ == "__main__":
    main()
