#!/usr/bin/python3
"""Pinned part of each merged stance, for the Python peer (docs/pipeline.md section 8b;
analysis/stance/pinned_interval.h read where the text leaves room, readings P1-P3 in
stance_peer.py's docstring).

The pinned part is the longest run of a stance's frames where the foot's own V (no other-foot term,
no moving average) is below the stance threshold, if it lasts at least the swing confirmation
(25/480 s); marker takes measure V on the registered pose low-passed at 12 Hz (order 3).
"""

import numpy as np
from scipy.signal import butter, filtfilt

PIN_SMOOTHING_HZ = 12.0  # the contact layer's smoothing (take_settings.h smoothing_hz)
PIN_ORDER = 3
_BUTTER = {}


def smooth_pose(centre, heading, rate_hz):
    """P1: zero-phase Butterworth (order 3, 12 Hz) of the unfiltered foot centre (F x 2) and
    unwrapped heading (F,); unchanged when 12 Hz is not below Nyquist."""
    if not PIN_SMOOTHING_HZ < 0.5 * rate_hz:
        return centre, heading
    if rate_hz not in _BUTTER:
        _BUTTER[rate_hz] = butter(PIN_ORDER, PIN_SMOOTHING_HZ / (0.5 * rate_hz))
    b, a = _BUTTER[rate_hz]
    both = filtfilt(b, a, np.column_stack([centre, heading]), axis=0)
    return both[:, :2], both[:, 2]


def longest_run(mask):
    """P2: first longest run of True -> (first, last) inclusive, or None."""
    d = np.diff(np.r_[0, mask.astype(np.int8), 0])
    starts = np.flatnonzero(d == 1)
    if not starts.size:
        return None
    ends = np.flatnonzero(d == -1)
    i = int(np.argmax(ends - starts))
    return int(starts[i]), int(ends[i]) - 1


def pinned_intervals(v, stances, min_frames, threshold):
    """v: the foot's own V per frame (unsmoothed, per 480 Hz frame); stances: [(start, end)]
    inclusive. P3: runs are cut at the stance bounds; a run shorter than min_frames is no pin.
    -> [(start, end) or None] per stance."""
    still = v < threshold
    out = []
    for s, e in stances:
        run = longest_run(still[s:e + 1])
        if run is None or run[1] - run[0] + 1 < min_frames:
            out.append(None)
        else:
            out.append((s + run[0], s + run[1]))
    return out
