#!/usr/bin/python3
"""Take results of the Python peer (docs/pipeline.md section 10; analysis/stance/analyze_take.cpp,
take_frame.h and strategy.h read where the text leaves room, readings S1-S6 in stance_peer.py's
docstring): initial and final pelvis pose in the take frame, target displacement in the initial
body frame (metres and body heights), re-orientation gamma and the stepping strategy.
"""

import math

import numpy as np

MIN_TRANSLATION_BH = 0.1  # below this the take is a turn in place ("other")
ALIGN_TOLERANCE_DEG = 25.0  # a heading "faces" a direction within this


def wrap_rad_pi(r):
    """To (-pi, pi], as take_frame.cpp (fmod, then one correction)."""
    r = math.fmod(r, 2.0 * math.pi)
    if r <= -math.pi:
        r += 2.0 * math.pi
    if r > math.pi:
        r -= 2.0 * math.pi
    return r


def wrap_deg_open_180(d):
    d = math.fmod(d, 360.0)
    if d <= -180.0:
        d += 360.0
    if d > 180.0:
        d -= 360.0
    return d


class TakeFrame:
    """S1: origin = the unfiltered pelvis centre's mean over the calibration window, +y = heading 0
    (the feet's front at calibration), +x its right."""

    def __init__(self, front_yaw, origin_a, origin_b):
        self.front, self.oa, self.ob = front_yaw, origin_a, origin_b
        self.c, self.s = math.cos(front_yaw), math.sin(front_yaw)

    def xy(self, a, b):
        da, db = a - self.oa, b - self.ob
        return -(-self.s * da + self.c * db), self.c * da + self.s * db

    def pose(self, a, b, yaw):
        x, y = self.xy(a, b)
        return {"x_m": float(x), "y_m": float(y), "heading_rad": wrap_rad_pi(yaw - self.front)}


def _frame_at_progress(x, y, first, last, ux, uy, distance, fraction):
    s = (x[first:last + 1] - x[first]) * ux + (y[first:last + 1] - y[first]) * uy
    hit = np.flatnonzero(s >= fraction * distance)
    return first + int(hit[0]) if hit.size else last


def _distance_to_arc(h, g):
    lo, hi = min(0.0, g), max(0.0, g)
    if lo <= h <= hi:
        return 0.0
    return min(abs(h - lo), abs(h - hi))


def classify_strategy(x, y, heading, first, last, body_height_m):
    """S5 (strategy.cpp's rule): x, y take-frame pelvis path, heading unwrapped relative to
    heading 0. -> (strategy, reason)."""
    dx, dy = x[last] - x[first], y[last] - y[first]
    distance = math.hypot(dx, dy)
    if distance < MIN_TRANSLATION_BH * body_height_m:
        return "other", (f"translation {distance:.3f} m is below {MIN_TRANSLATION_BH:.2f} body "
                         "heights: a turn in place")
    bearing = math.atan2(-dx, dy)
    gamma = heading[last] - heading[first]
    ux, uy = dx / distance, dy / distance
    tol = math.radians(ALIGN_TOLERANCE_DEG)
    f_half = _frame_at_progress(x, y, first, last, ux, uy, distance, 0.5)
    h_half = heading[f_half] - heading[first]
    e_los = abs(wrap_rad_pi(h_half - bearing))
    e_sp = _distance_to_arc(h_half, gamma)
    s = "other"
    if e_los < tol and e_sp >= tol:
        s = "line_of_sight"
    elif e_sp < tol and e_los >= tol:
        s = "shortest_path"
    elif e_sp < tol and e_los < tol:
        f_fifth = _frame_at_progress(x, y, first, last, ux, uy, distance, 0.2)
        h_fifth = heading[f_fifth] - heading[first]
        early = abs(wrap_rad_pi(h_fifth - bearing)) < tol and abs(bearing) > tol
        s = "line_of_sight" if early else "shortest_path"
    reason = (f"bearing {math.degrees(bearing):.1f} deg, gamma {math.degrees(gamma):.1f} deg, "
              f"heading at half translation {math.degrees(h_half):.1f} deg "
              f"({math.degrees(e_los):.1f} deg from bearing, {math.degrees(e_sp):.1f} deg from the "
              "0..gamma arc)")
    return s, reason


def take_results(frame, pelvis_f, pelvis_heading_f, cal, kept, n, body_height_m):
    """frame: TakeFrame; pelvis_f: low-passed lab ground centre (F x 2), pelvis_heading_f: low-passed
    unwrapped lab yaw (F,); cal: (c0, c1); kept: {foot: [(start, end, ...)]} merged stances, frames
    of the analysed range; n: frames of the range.
    S2: the final pose is the mean over the final common stance of both feet (from the later of
    their last stances' starts to the last frame) when the take ends at rest (both feet's last
    stance reaching the last frame), else the last frame alone. S3: dx, dy = final - initial in the
    take frame, rotated by minus the initial pelvis heading (wrapped); gamma = the difference of the
    unwrapped mean yaws, wrapped to (-180, 180]. S4: the strategy's movement runs from the end of
    the calibration window (the start, when the take does not start at rest) to the final pose's
    first frame."""
    c0, c1 = cal
    last = n - 1
    left, right = kept["left"], kept["right"]
    starts_at_rest = bool(left and right and left[0][0] == 0 and right[0][0] == 0)
    ends_at_rest = bool(left and right and left[-1][1] == last and right[-1][1] == last)
    final_first = max(left[-1][0], right[-1][0]) if ends_at_rest else last
    a0, b0 = pelvis_f[c0:c1 + 1].mean(axis=0)
    yaw0 = float(pelvis_heading_f[c0:c1 + 1].mean())
    a1, b1 = pelvis_f[final_first:].mean(axis=0)
    yaw1 = float(pelvis_heading_f[final_first:].mean())
    initial = frame.pose(a0, b0, yaw0)
    final = frame.pose(a1, b1, yaw1)
    dx, dy = final["x_m"] - initial["x_m"], final["y_m"] - initial["y_m"]
    h0 = initial["heading_rad"]
    dx_m = math.cos(h0) * dx + math.sin(h0) * dy
    dy_m = -math.sin(h0) * dx + math.cos(h0) * dy
    gamma = wrap_deg_open_180(math.degrees(yaw1 - yaw0))
    px, py = frame.xy(pelvis_f[:, 0], pelvis_f[:, 1])
    ph = pelvis_heading_f - frame.front
    move_first = c1 if starts_at_rest else 0
    strategy, reason = classify_strategy(px, py, ph, min(move_first, final_first), final_first,
                                         body_height_m)
    for p in (initial, final):
        p["heading_deg"] = math.degrees(p["heading_rad"])
    return {"starts_at_rest": starts_at_rest, "ends_at_rest": ends_at_rest,
            "initial_pelvis": initial, "final_pelvis": final,
            "target": {"dx_m": dx_m, "dy_m": dy_m, "dx_bh": dx_m / body_height_m,
                       "dy_bh": dy_m / body_height_m},
            "dx_m": dx_m, "dy_m": dy_m, "dx_bh": dx_m / body_height_m,
            "dy_bh": dy_m / body_height_m, "gamma_deg": gamma,
            "strategy": strategy, "strategy_reason": reason}
