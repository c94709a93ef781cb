#!/usr/bin/python3
"""Treadmill stages of the Python peer (docs/pipeline.md section 10, "Treadmill compensation";
analysis/stance/belt_compensation.h and treadmill.h read where the text leaves room, readings T1-T4
in stance_peer.py's docstring).

A foot at its lowest should be still; if the low feet instead move at a steady velocity in one
direction, a belt carries them. estimate_belt / compensate_belt run on the gap-filled markers right
after the tracked range is cut; check_treadmill runs the same rule on the registered, low-passed
foot centres at the end and only warns.
"""

import numpy as np

LOW_BAND_M = 0.015  # "at its lowest": within 1.5 cm of the foot's 2nd-percentile height
BELT_SPEED_MPS = 0.4  # slower than this, a low foot is just a foot at rest
STEADINESS = 0.7  # |mean velocity| / mean speed above this: one belt direction


def foot_height(points, iu):
    """points: F x K x 3 (NaN = unusable) -> lowest usable marker height per frame (NaN if none)."""
    z = points[:, :, iu]
    low = np.where(np.isnan(z), np.inf, z).min(axis=1)
    low[np.isinf(low)] = np.nan
    return low


def low_foot_limit(h):
    """T1: the (n // 50)-th smallest known height (n known heights, >= 3) + 1.5 cm, else NaN."""
    known = h[~np.isnan(h)]
    if known.size < 3:
        return np.nan
    k = known.size // 50
    return float(np.partition(known, k)[k]) + LOW_BAND_M


def _upper_median(x):
    """T2: the (n // 2)-th smallest (the upper median for even n, as std::nth_element at n / 2)."""
    k = x.size // 2
    return float(np.partition(x, k)[k])


def looks_like_belt(va, vb):
    """-> (rule holds, median speed, steadiness)."""
    if va.size == 0:
        return False, 0.0, 0.0
    speed = np.sqrt(va * va + vb * vb)
    median = _upper_median(speed)
    steadiness = float(np.hypot(va.sum(), vb.sum()) / speed.sum())
    return bool(median > BELT_SPEED_MPS and steadiness > STEADINESS), median, steadiness


def _low_frames(points, iu):
    """Frames 1..n-2 where the foot is low (its lowest marker under the limit)."""
    h = foot_height(points, iu)
    limit = low_foot_limit(h)
    if np.isnan(limit):
        return np.zeros(0, dtype=np.int64)
    with np.errstate(invalid="ignore"):
        low = h < limit
    f = np.flatnonzero(low[1:-1]) + 1
    return f


def estimate_belt(feet, rate_hz, axes):
    """feet: [points F x K x 3] (left, right), gap filled, NaN = unusable. T3: per low frame, the foot
    centre velocity = mean over the markers usable at f - 1 and f + 1 of their central differences;
    the samples of both feet (left first) enter the rule; belt = component-wise upper median.
    Returns dict(detected, a_mps, b_mps, median_speed_mps, steadiness, samples)."""
    ia, ib, iu = axes
    va, vb = [], []
    for pts in feet:
        f = _low_frames(pts, iu)
        if not f.size:
            continue
        d = pts[f + 1][:, :, [ia, ib]] - pts[f - 1][:, :, [ia, ib]]  # L x K x 2
        ok = ~np.isnan(d[:, :, 0])
        n = ok.sum(axis=1)
        s = np.where(ok[:, :, None], d, 0.0).sum(axis=1)
        keep = n > 0
        v = s[keep] * (0.5 * rate_hz) / n[keep, None]
        va.append(v[:, 0])
        vb.append(v[:, 1])
    va = np.concatenate(va) if va else np.zeros(0)
    vb = np.concatenate(vb) if vb else np.zeros(0)
    detected, median, steadiness = looks_like_belt(va, vb)
    out = {"detected": detected, "a_mps": 0.0, "b_mps": 0.0, "median_speed_mps": median,
           "steadiness": steadiness, "samples": int(va.size)}
    if detected:
        out["a_mps"], out["b_mps"] = _upper_median(va), _upper_median(vb)
    return out


def compensate_belt(belt, points, rate_hz, t0_s, axes):
    """In place: every marker's ground coordinates minus v_belt * t, t = t0_s + f / rate (T4: t from
    the file's first frame; NaN stays NaN; heights untouched)."""
    ia, ib, _ = axes
    t = t0_s + np.arange(points.shape[0]) / rate_hz
    points[:, :, ia] -= belt["a_mps"] * t[:, None]
    points[:, :, ib] -= belt["b_mps"] * t[:, None]


def belt_warning(belt):
    return (f"treadmill trial: while at their lowest the feet move with a belt at "
            f"{np.hypot(belt['a_mps'], belt['b_mps']):.3f} m/s (lab ground velocity "
            f"{belt['a_mps']:.3f}, {belt['b_mps']:.3f} m/s; median of {belt['samples']} low-foot "
            "frames); the markers were compensated into the belt's frame before the analysis")


def check_treadmill(feet, centres, rate_hz, axes):
    """After registration: feet as in estimate_belt (compensated), centres: per foot the low-passed
    lab ground centre (F x 2). Same rule, velocities = central differences of the centre; returns
    None or the warning text."""
    iu = axes[2]
    va, vb = [], []
    for pts, c in zip(feet, centres):
        f = _low_frames(pts, iu)
        if not f.size:
            continue
        v = (c[f + 1] - c[f - 1]) * (0.5 * rate_hz)
        va.append(v[:, 0])
        vb.append(v[:, 1])
    va = np.concatenate(va) if va else np.zeros(0)
    vb = np.concatenate(vb) if vb else np.zeros(0)
    detected, _, _ = looks_like_belt(va, vb)
    if not detected:
        return None
    a, b = float(va.mean()), float(vb.mean())
    return (f"treadmill suspected: while at their lowest the feet move at {np.hypot(a, b):.2f} m/s "
            f"in one direction (lab ground velocity {a:.2f}, {b:.2f} m/s); the stances of this take "
            "are not trustworthy")
