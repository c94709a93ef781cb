#!/usr/bin/python3
"""Pelvis registration of the Python peer for the take results (docs/pipeline.md sections 4 and 10;
analysis/stance/registration.cpp read where the text leaves room, reading R7b in stance_peer.py's
docstring).

The pelvis's calibration cloud (each marker's mean over the calibration window) is fitted rigidly
onto the pelvis markers usable in each frame, as a foot's is: >= 3 markers a Kabsch fit, 2 a
yaw-only fit of their ground projections, 1 (a one-marker pelvis only) its position. The pelvis
heading is the fitted yaw of a reference direction equal to the body's front at calibration
(heading 0), so the initial pelvis heading is ~0 and the target displacement is expressed in the
frame the feet face. A frame the fit cannot do takes the feet's midpoint and circular-mean heading.
"""

import numpy as np


def reference(points, usable, c0, c1):
    """Per-marker mean over frames [c0, c1] where usable (NaN when never usable there)."""
    u = usable[c0:c1 + 1]
    cnt = u.sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        ref = np.where(u[:, :, None], points[c0:c1 + 1], 0.0).sum(axis=0) / cnt[:, None]
    ref[cnt == 0] = np.nan
    return ref


def register_pelvis(points, usable, c0, c1, front_yaw, axes, feet_centre, feet_heading, kabsch_batch):
    """kabsch_batch: the feet's batched fit (stance_peer.kabsch_batch). points F x K x 3 (gap
    filled), usable F x K; feet_centre: (left, right) lab ground centres
    (F x 2), feet_heading: their lab headings (F,), all unfiltered. -> (centre F x 2 lab ground,
    heading F lab yaw unwrapped, number of frames the feet stood in for)."""
    ia, ib, iu = axes
    n, k = usable.shape
    centre = np.full((n, 2), np.nan)
    heading = np.full(n, np.nan)
    if k:
        ref = reference(points, usable, c0, c1)
        seen = ~np.isnan(ref[:, 0])
        centroid = ref[seen].mean(axis=0) if seen.any() else np.zeros(3)
        direction = np.zeros(3)
        direction[ia], direction[ib] = np.cos(front_yaw), np.sin(front_yaw)
        use = usable & seen[None, :]
        patterns, inverse = np.unique(use, axis=0, return_inverse=True)
        inverse = inverse.reshape(-1)
        for p_i, pattern in enumerate(patterns):
            rows = np.flatnonzero(inverse == p_i)
            sel = np.flatnonzero(pattern)
            pts = points[np.ix_(rows, sel)]
            if sel.size >= 3:
                rot, pm, qm = kabsch_batch(ref[sel], pts)
                c = np.einsum("fij,j->fi", rot, centroid - pm) + qm
                d = np.einsum("fij,j->fi", rot, direction)
                centre[rows] = c[:, [ia, ib]]
                heading[rows] = np.arctan2(d[:, ib], d[:, ia])
            elif sel.size == 2:
                p = ref[sel[1]] - ref[sel[0]]
                q = pts[:, 1] - pts[:, 0]
                dot = p[ia] * q[:, ia] + p[ib] * q[:, ib]
                cross = p[ia] * q[:, ib] - p[ib] * q[:, ia]
                norm = np.sqrt(dot * dot + cross * cross)
                good = norm > 0.0
                cd, sd = dot[good] / norm[good], cross[good] / norm[good]
                r = centroid - ref[sel].mean(axis=0)
                qm = pts[good].mean(axis=1)
                rg = rows[good]
                centre[rg, 0] = cd * r[ia] - sd * r[ib] + qm[:, ia]
                centre[rg, 1] = sd * r[ia] + cd * r[ib] + qm[:, ib]
                heading[rg] = np.arctan2(sd * direction[ia] + cd * direction[ib],
                                         cd * direction[ia] - sd * direction[ib])
            elif sel.size == 1 and k == 1:
                centre[rows] = pts[:, 0][:, [ia, ib]]  # position only; heading from the feet
    unseen = np.isnan(centre[:, 0])
    centre[unseen] = 0.5 * (feet_centre[0][unseen] + feet_centre[1][unseen])
    hl, hr = feet_heading
    no_heading = np.isnan(heading)
    heading[no_heading] = np.arctan2(np.sin(hl[no_heading]) + np.sin(hr[no_heading]),
                                     np.cos(hl[no_heading]) + np.cos(hr[no_heading]))
    return centre, np.unwrap(heading), int(unseen.sum())
