#!/usr/bin/python3
"""Contact layer of the Python peer: foot strike .. foot off around each merged stance
(docs/pipeline.md section 9; analysis/stance/contacts.h and take_settings.h read where the text
leaves room, readings K1-K7 in stance_peer.py's docstring).

Per foot, every point (each marker low-passed at 12 Hz, and a virtual heel for a foot without a
heel marker) gives per-frame strike and off flags from its height above its own lowest height and
its velocity; the contact grows backwards from the stance start while a strike flag holds and
forwards from its end while an off flag holds, never into another stance of the same foot and at
most 0.4 s either side. Vectorised over frames and points.
"""

import math

import numpy as np
from scipy.signal import butter, filtfilt

# take_settings.h ContactSettings, names with units.
LOW_HEIGHT_M = 0.03
STRIKE_VERTICAL_MPS = 0.10
STRIKE_SPEED_MPS = 0.25
STRIKE_SKIM_SPEED_MPS = 1.5
OFF_HEIGHT_M = 0.02
OFF_SPEED_MPS = 1.2
VIRTUAL_HEEL_BEHIND_M = 0.05
SEARCH_WINDOW_S = 0.4
SMOOTHING_HZ = 12.0
SMOOTHING_ORDER = 3
LOWEST_QUANTILE = 0.02
_BUTTER = {}


def is_heel_marker(label):
    """Labels ending in HEE, HEEL or CAL after any 'Subject:' prefix, case-insensitive."""
    name = label.rsplit(":", 1)[-1].upper()
    return name.endswith(("HEE", "HEEL", "CAL"))


def smooth_points(points, rate_hz):
    """K1: each marker usable in every frame of the range (x, y and z) is low-passed (order 3,
    12 Hz, filtfilt); the others stay raw, as does every marker when 12 Hz is not below Nyquist
    or the range is too short for filtfilt's 12-sample padding."""
    out = points.copy()
    n = points.shape[0]
    if not (SMOOTHING_HZ < 0.5 * rate_hz) or n <= 12:
        return out
    full = ~np.isnan(points).any(axis=(0, 2))
    if not full.any():
        return out
    if rate_hz not in _BUTTER:
        _BUTTER[rate_hz] = butter(SMOOTHING_ORDER, SMOOTHING_HZ / (0.5 * rate_hz))
    b, a = _BUTTER[rate_hz]
    out[:, full] = filtfilt(b, a, points[:, full], axis=0)
    return out


def lowest_heights(z):
    """K2: per point (column of z, F x P), the k-th smallest known height, k = int(0.02 (n - 1))."""
    low = np.full(z.shape[1], np.nan)
    for j in range(z.shape[1]):
        known = z[~np.isnan(z[:, j]), j]
        if known.size:
            k = int(LOWEST_QUANTILE * (known.size - 1))
            low[j] = np.partition(known, k)[k]
    return low


def point_flags(pts, rate_hz, iu):
    """pts: F x P x 3 smoothed points -> (strike, off) per frame, OR over the points. Velocity:
    central differences, one-sided at the ends (numpy.gradient); speeds compared squared."""
    n = pts.shape[0]
    if n < 2 or pts.shape[1] == 0:
        return np.zeros(n, dtype=bool), np.zeros(n, dtype=bool)
    vel = np.gradient(pts, axis=0) * rate_hz  # F x P x 3
    speed2 = (vel * vel).sum(axis=2)
    h = pts[:, :, iu] - lowest_heights(pts[:, :, iu])[None, :]
    vz = np.abs(vel[:, :, iu])
    with np.errstate(invalid="ignore"):
        strike = (h < LOW_HEIGHT_M) & (((vz < STRIKE_VERTICAL_MPS)
                                        & (speed2 < STRIKE_SKIM_SPEED_MPS ** 2))
                                       | (speed2 < STRIKE_SPEED_MPS ** 2))
        off = (h < OFF_HEIGHT_M) & (speed2 < OFF_SPEED_MPS ** 2)
    return strike.any(axis=1), off.any(axis=1)


def _heel_axes(back, front, iu):
    """u along back -> front, w perpendicular to u in the vertical plane, pointing up (rows, N x 3);
    ok False where the markers coincide, u is vertical or a marker is NaN."""
    u = front - back
    n2 = (u * u).sum(axis=1)
    with np.errstate(invalid="ignore", divide="ignore"):
        u = u / np.sqrt(n2)[:, None]
        w = -u[:, iu][:, None] * u
        w[:, iu] += 1.0
        w2 = (w * w).sum(axis=1)
        w = w / np.sqrt(w2)[:, None]
        ok = (n2 > 0.0) & (w2 > 1e-12)
    return u, w, ok


def fit_virtual_heel(points, labels, back, first, last, axes):
    """K3: (back, front, along_m, up_m) or None. Fitted on the raw (gap-filled) markers' mean over
    frames [first, last] (each marker from the frames it is usable in): 5 cm behind the back marker
    on the ground, away from the front marker (the one farthest from it on the ground, the first of
    equals), at the height of the lowest marker mean (back included)."""
    ia, ib, iu = axes
    if back is None or points.shape[1] < 2 or any(is_heel_marker(lab) for lab in labels):
        return None
    win = points[first:last + 1]
    ok = ~np.isnan(win[:, :, 0])
    cnt = ok.sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = np.where(ok[:, :, None], win, 0.0).sum(axis=0) / cnt[:, None]
    mean[cnt == 0] = np.nan
    b = mean[back]
    if np.isnan(b[0]):
        return None
    others = [i for i in range(mean.shape[0]) if i != back and not np.isnan(mean[i, 0])]
    if not others:
        return None
    dist = np.hypot(mean[others, ia] - b[ia], mean[others, ib] - b[ib])
    front = others[int(np.argmax(dist))]
    reach = float(dist.max())
    if not reach > 0.0:
        return None
    lowest = min(float(b[iu]), float(mean[others, iu].min()))
    t = mean[front]
    h = b.copy()
    for k in (ia, ib):
        h[k] -= VIRTUAL_HEEL_BEHIND_M * (t[k] - b[k]) / reach
    h[iu] = lowest
    u, w, good = _heel_axes(b[None], t[None], iu)
    if not good[0]:
        return None
    return back, front, float((h - b) @ u[0]), float((h - b) @ w[0])


def virtual_heel_track(smoothed, heel, iu):
    back, front, along, up = heel
    bp, fp = smoothed[:, back], smoothed[:, front]
    u, w, ok = _heel_axes(bp, fp, iu)
    track = bp + along * u + up * w
    track[~ok] = np.nan
    return track


def foot_flags(points, labels, back, longest, rate_hz, axes):
    """One foot: points F x K x 3 (gap filled, NaN = unusable), longest: its longest stance
    (first, last) or None -> (strike, off) per frame."""
    smoothed = smooth_points(points, rate_hz)
    heel = None if longest is None else fit_virtual_heel(points, labels, back, longest[0],
                                                         longest[1], axes)
    if heel is not None:
        smoothed = np.concatenate([smoothed, virtual_heel_track(smoothed, heel, axes[2])[:, None]],
                                  axis=1)
    return point_flags(smoothed, rate_hz, axes[2])


def detect_contacts(feet, rate_hz, axes, stances):
    """feet: {foot: (points, labels, back)}; stances: {foot: [(start, end)]} merged stances in time
    order, frames of the analysed range. -> ({foot: [(contact_start, contact_end)]} in frames,
    events [(kind, foot, frame)]). K4: the longest stance is the first of equal lengths. K5: search
    window = round(0.4 s x rate) frames; neighbours of the same foot bound it. K6: no event where the
    contact reaches the range's edge."""
    n = next(iter(feet.values()))[0].shape[0]
    window = int(math.floor(SEARCH_WINDOW_S * rate_hz + 0.5))
    contacts, events = {}, []
    for foot, (points, labels, back) in feet.items():
        st = stances.get(foot, [])
        longest = None
        for s, e in st:
            if longest is None or e - s > longest[1] - longest[0]:
                longest = (s, e)
        strike, off = foot_flags(points, labels, back, longest, rate_hz, axes)
        out = []
        for i, (s, e) in enumerate(st):
            lo = max(s - window, 0)
            hi = min(n - 1, e + window)
            if i > 0:
                lo = max(lo, st[i - 1][1] + 1)
            if i + 1 < len(st):
                hi = min(hi, st[i + 1][0] - 1)
            stop = np.flatnonzero(~strike[lo:s]) if s > lo else np.zeros(0, dtype=np.int64)
            start = lo + int(stop[-1]) + 1 if stop.size else lo
            start = min(start, s)
            stop = np.flatnonzero(~off[e + 1:hi + 1]) if hi > e else np.zeros(0, dtype=np.int64)
            end = e + int(stop[0]) if stop.size else max(hi, e)
            out.append((start, end))
            if start > 0:
                events.append(("foot_strike", foot, start))
            if end + 1 < n:
                events.append(("foot_off", foot, end))
        contacts[foot] = out
    events.sort(key=lambda ev: ev[2])
    return contacts, events
