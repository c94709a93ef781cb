#!/usr/bin/python3
"""Skeleton captures (BVH) in the Python peer: joint set, body height from the leg bones, and the
registration of feet and pelvis from joint vectors (docs/pipeline.md section 4 "Skeletons (BVH)"
and "Body height"; analysis/io/marker_presets.cpp, marker_set.cpp, analysis/stance/
skeleton_registration.cpp and skeleton_body_height.cpp read where the text leaves room, readings
J1-J8 in stance_peer.py's docstring). Vectorised over frames.

The stages that do not differ for skeletons (gap fill, tracked range, treadmill, still window,
low-pass, criterion, automaton, micro-step filter, contacts, take results) stay in stance_peer.py;
there the pinned part of a skeleton stance is measured on the raw (unfiltered) joint pose.
"""

import math

import numpy as np

LEG_PER_BODY_HEIGHT = 0.491  # thigh 0.245 + shank 0.246 (Winter's segment fractions)
MIN_BODY_HEIGHT_M, MAX_BODY_HEIGHT_M = 0.5, 2.5
FLAT_FOOT_HEADING_M = 1e-6  # a foot pointing straight down has no ground heading below this

# J1: one slot per joint, each listing the rig variants in order (CMU cgspeed / Mixamo, CMU bvh11
# and 100STYLE, Bandai Namco, Blender); the first of a foot's slots is its back (ankle) joint.
SKELETON = {
    "left": [["LeftFoot", "LeftAnkle", "Foot_L", "foot.L"],
             ["LeftToeBase", "LeftToe", "Toes_L", "Toe_L", "toe.L"]],
    "right": [["RightFoot", "RightAnkle", "Foot_R", "foot.R"],
              ["RightToeBase", "RightToe", "Toes_R", "Toe_R", "toe.R"]],
    "pelvis": [["Hips", "pelvis"], ["LeftUpLeg", "LeftHip", "UpperLeg_L", "thigh.L"],
               ["RightUpLeg", "RightHip", "UpperLeg_R", "thigh.R"]],
    "head": [["Head"]],
}


class JointSet:
    """stance_peer.MarkerSet's fields for a skeleton (feet idx/back, pelvis, head, warnings)."""

    def __init__(self):
        self.preset = "bvh-skeleton"
        self.feet = {}
        self.pelvis, self.pelvis_left, self.pelvis_right, self.head = [], [], [], []
        self.warnings = []
        self.matched = 0


def _split(label):
    """'mixamorig:LeftFoot' -> ('mixamorig:', 'leftfoot')."""
    cut = label.rfind(":")
    return label[:cut + 1], label[cut + 1:].lower()


def _resolve(labels, valid_counts, skeleton, prefix):
    """J1, J2 for one prefix -> (JointSet, failure text or '')."""
    names = [_split(lab) for lab in labels]
    by_key = {}
    for i, (p, k) in enumerate(names):
        if p == prefix:
            by_key.setdefault(k, []).append(i)
    js, used, dropped = JointSet(), set(), []

    def find(label):
        hits = by_key.get(label.lower(), [])
        live = [i for i in hits if valid_counts[i] > 0]
        return live[0] if live else (hits[0] if hits else None)

    def segment(slots):
        out = []
        for slot in slots:
            for label in slot:
                i = find(label)
                if i is None or i in used:
                    continue
                if valid_counts[i] == 0:
                    dropped.append(labels[i])
                    continue
                out.append(i)
                used.add(i)
                break
        return out

    def add_end_sites(idx):
        # J2: the end site right below a foot or head joint (toe tip, head top) joins the segment.
        for i in list(idx):
            if labels[i] not in skeleton.names:
                continue
            parent = skeleton.names.index(labels[i])
            for k, par in enumerate(skeleton.parents):
                child = skeleton.names[k]
                if par != parent or child not in skeleton.end_sites:
                    continue
                for m, lab in enumerate(labels):
                    if lab == child and valid_counts[m] > 0 and m not in used:
                        idx.append(m)
                        used.add(m)
                        break
        return idx

    feet = {f: segment(SKELETON[f]) for f in ("left", "right")}
    js.pelvis = segment(SKELETON["pelvis"])
    js.head = segment(SKELETON["head"])
    for f in ("left", "right"):
        feet[f] = add_end_sites(feet[f])
    js.head = add_end_sites(js.head)
    for f in ("left", "right"):
        back = None
        for label in SKELETON[f][0]:
            hit = [pos for pos, i in enumerate(feet[f]) if names[i] == (prefix, label.lower())]
            if hit:
                back = hit[0]
                break
        js.feet[f] = {"idx": feet[f], "back": back}
    js.matched = len(feet["left"]) + len(feet["right"]) + len(js.pelvis) + len(js.head)
    if dropped:
        js.warnings.append("markers valid in no frame, dropped: " + ", ".join(sorted(set(dropped))))
    problems = [f"{f} foot has {len(feet[f])} usable joint(s), needs 2" for f in ("left", "right")
                if len(feet[f]) < 2]
    if not js.pelvis:
        problems.append("pelvis has no usable joint, needs 1")
    return js, "; ".join(problems)


def match_skeleton(labels, valid_counts, skeleton):
    """J1: the bvh-skeleton joint set, tried with every distinct label prefix; the successful one
    matching the most joints wins (the first on a tie). Raises ValueError naming the failure."""
    prefixes = []
    for lab in labels:
        p = _split(lab)[0]
        if p not in prefixes:
            prefixes.append(p)
    best, failures = None, []
    for prefix in prefixes or [""]:
        js, why = _resolve(labels, valid_counts, skeleton, prefix)
        if why:
            failures.append(why)
        elif best is None or js.matched > best.matched:
            best = js
    if best is None:
        raise ValueError("bvh-skeleton: " + " | ".join(failures))
    return best


def body_height(js, labels, skeleton, body_height_m=None):
    """J3: the user's value; else the mean over the legs of |ankle OFFSET| + |knee OFFSET| (metres,
    the float32 offsets of the reader) / 0.491, the ankle being each foot's back joint, the knee
    its parent. -> (metres, source). Raises ValueError when no leg or an implausible height."""
    if body_height_m is not None:
        return float(body_height_m), "--body-height"
    legs = []
    for f in ("left", "right"):
        back = js.feet[f]["back"]
        if back is None:
            continue
        name = labels[js.feet[f]["idx"][back]]
        if name not in skeleton.names:
            continue
        j = skeleton.names.index(name)
        knee = skeleton.parents[j]
        if knee < 0:
            continue
        legs.append(float(np.linalg.norm(skeleton.offsets_m[j]) +
                          np.linalg.norm(skeleton.offsets_m[knee])))
    if not legs:
        raise ValueError("no ankle joint with a knee above it gives a leg length; pass "
                         "--body-height")
    leg = sum(legs) / len(legs)
    h = leg / LEG_PER_BODY_HEIGHT
    src = f"skeleton leg length (thigh + shank {leg:.3f} m / {LEG_PER_BODY_HEIGHT})"
    if not MIN_BODY_HEIGHT_M < h < MAX_BODY_HEIGHT_M:
        raise ValueError(src + f" gives an implausible height {h:.3f} m; pass --body-height")
    return h, src


def foot_pose(points, usable, back, is_end):
    """J4, J5. One foot: points F x K x 3 (gap filled), usable F x K, back: index of the ankle in K,
    is_end: K booleans. -> (centre F x 3, lab yaw F unwrapped) with the ground yaw taken by the
    caller; here the 3D mean and the ankle -> front vector. Raises ValueError when a joint is
    unusable or the foot has no joint in front of the ankle."""
    others = [k for k in range(points.shape[1]) if k != back]
    front = [k for k in others if not is_end[k]] or [k for k in others if is_end[k]]
    if back is None or not front:
        raise ValueError("foot needs an ankle (back) joint and a joint in front of it")
    sel = [back] + front
    bad = ~usable[:, sel].all(axis=1)
    if bad.any():
        raise ValueError(f"foot joint unusable in frame {int(np.flatnonzero(bad)[0])}")
    centre = points[:, sel].mean(axis=1)
    vec = points[:, front].mean(axis=1) - points[:, back]
    return centre, vec


def ground_yaw_held(va, vb):
    """J5: yaw of a ground vector; where it is shorter than 1e-6 m the last yaw is held (0 before
    the first)."""
    yaw = np.arctan2(vb, va)
    flat = np.hypot(va, vb) <= FLAT_FOOT_HEADING_M
    if flat.any():
        idx = np.where(~flat, np.arange(yaw.size), -1)
        idx = np.maximum.accumulate(idx)
        yaw = np.where(idx >= 0, yaw[np.maximum(idx, 0)], 0.0)
    return yaw


def register_skeleton(feet, pelvis, c0, c1, axes):
    """J4-J8. feet: {foot: (points F x K x 3, usable F x K, back, is_end)}; pelvis: (points, usable)
    of the pelvis joints; c0, c1: calibration frames. -> (foot centres {foot: F x 2 lab ground},
    foot headings {foot: unwrapped lab yaw}, heading 0, pelvis centre F x 2, pelvis unwrapped lab
    yaw F, warning or None)."""
    ia, ib, _ = axes
    centre, lab_yaw = {}, {}
    for f, (pts, us, back, is_end) in feet.items():
        try:
            c, v = foot_pose(pts, us, back, is_end)
        except ValueError as e:
            raise ValueError(f"{f} {e}")
        centre[f] = c[:, [ia, ib]]
        lab_yaw[f] = np.unwrap(ground_yaw_held(v[:, ia], v[:, ib]))
    # J6: heading 0 = circular mean of both feet's (unwrapped) yaws over the calibration frames.
    win = np.r_[lab_yaw["left"][c0:c1 + 1], lab_yaw["right"][c0:c1 + 1]]
    heading0 = math.atan2(float(np.sin(win).sum()), float(np.cos(win).sum()))
    pts, us = pelvis
    warning = None
    n = centre["left"].shape[0]
    p_centre = np.full((n, 2), np.nan)
    p_raw = np.full(n, np.nan)
    seen = us.all(axis=1) if pts.shape[1] else np.zeros(n, dtype=bool)
    g = pts[:, :, [ia, ib]] if pts.shape[1] else None
    ref = g[c0:c1 + 1].mean(axis=0) if g is not None else None
    if g is not None and np.isfinite(ref).all():
        # J7: pelvis = mean of its joints; yaw = heading 0 + 2D Procrustes yaw of the centred
        # ground layout onto the calibration one (each joint's mean over the window).
        ref = ref - ref.mean(axis=0)
        gc = g.mean(axis=1)
        cur = g - gc[:, None, :]
        if g.shape[1] > 1:
            cross = (ref[None, :, 0] * cur[:, :, 1] - ref[None, :, 1] * cur[:, :, 0]).sum(axis=1)
            dot = (ref[None, :, 0] * cur[:, :, 0] + ref[None, :, 1] * cur[:, :, 1]).sum(axis=1)
            fit = np.arctan2(cross, dot)
        else:
            fit = np.zeros(n)
        p_centre[seen] = gc[seen]
        p_raw[seen] = heading0 + fit[seen]
    else:
        seen = np.zeros(n, dtype=bool)
    # J8: frames without usable pelvis joints take the feet's midpoint and the circular mean of
    # their lab yaws; then the whole pelvis yaw is unwrapped.
    miss = ~seen
    if miss.any():
        p_centre[miss] = 0.5 * (centre["left"][miss] + centre["right"][miss])
        p_raw[miss] = np.arctan2(np.sin(lab_yaw["left"][miss]) + np.sin(lab_yaw["right"][miss]),
                                 np.cos(lab_yaw["left"][miss]) + np.cos(lab_yaw["right"][miss]))
        warning = (f"pelvis joints unusable in {int(miss.sum())} frames: the feet's midpoint "
                   "stands in for the pelvis there")
    p_yaw = np.unwrap(p_raw)
    return centre, lab_yaw, heading0, p_centre, p_yaw, warning


# ----------------------------------------------------------------------------------------------
# Self-test (run by stance_peer.py --selftest).
def selftest(check):
    import bvh_numpy

    labels, xyz, _, _, skel, _ = bvh_numpy.read_text(bvh_numpy.TEST_BVH)
    valid = np.full(len(labels), xyz.shape[0])
    js = match_skeleton(labels, valid, skel)
    names = {f: [labels[i] for i in js.feet[f]["idx"]] for f in ("left", "right")}
    check(names["left"] == ["LeftAnkle", "LeftToe", "LeftToe_End"] and js.feet["left"]["back"] == 0
          and [labels[i] for i in js.pelvis] == ["Hips", "LeftHip", "RightHip"],
          f"skeleton joint set: left {names['left']}, pelvis {[labels[i] for i in js.pelvis]}")
    pref = ["rig:" + lab for lab in labels]  # a Mixamo-style rig prefix on every joint
    skel2 = bvh_numpy.Skeleton(pref, skel.parents, skel.offsets_m,
                               ["rig:" + e for e in skel.end_sites])
    js2 = match_skeleton(pref, valid, skel2)
    check([pref[i] for i in js2.feet["right"]["idx"]] == ["rig:RightAnkle", "rig:RightToe",
                                                           "rig:RightToe_End"],
          "a 'rig:' prefix is stripped before matching")
    h, _ = body_height(js, labels, skel)
    check(abs(h - 0.85 / 0.491) < 1e-6, f"body height from leg bones {h:.4f} m (0.85 m / 0.491)")

    # Registration, Y up (a = z, b = x): feet turning through +-pi, a pelvis turning by phi.
    axes = (2, 0, 1)
    n = 60
    theta = np.linspace(0.0, 3.0 * np.pi, n)  # foot yaw, crosses pi and 2 pi
    phi = np.linspace(0.0, 1.0, n)  # pelvis yaw change
    feet = {}
    for f, side in (("left", 0.1), ("right", -0.1)):
        pts = np.zeros((n, 3, 3))
        pts[:, 0, 0] = side  # ankle: x = b
        pts[:, 0, 2] = 0.02 * np.arange(n)  # z = a, walking forward
        pts[:, 0, 1] = 0.08
        for k, r in ((1, 0.15), (2, 0.20)):  # toe, toe end site
            pts[:, k, 2] = pts[:, 0, 2] + r * np.cos(theta)
            pts[:, k, 0] = pts[:, 0, 0] + r * np.sin(theta)
            pts[:, k, 1] = 0.02
        feet[f] = (pts, np.ones((n, 3), dtype=bool), 0, [False, False, True])
    feet["right"][0][10:13, 1, 2] = feet["right"][0][10:13, 0, 2]  # toe straight below: held yaw
    feet["right"][0][10:13, 1, 0] = feet["right"][0][10:13, 0, 0]
    pel = np.zeros((n, 3, 3))
    for k, (da, db) in enumerate(((0.0, 0.0), (0.05, 0.12), (0.05, -0.12))):
        pel[:, k, 2] = 1.0 + da * np.cos(phi) - db * np.sin(phi)
        pel[:, k, 0] = 0.3 + da * np.sin(phi) + db * np.cos(phi)
        pel[:, k, 1] = 0.95
    cen, yaw, h0, pc, py, warn = register_skeleton(feet, (pel, np.ones((n, 3), dtype=bool)), 0, 0,
                                                   axes)
    want_c = 0.5 * (feet["left"][0][:, 0] + feet["left"][0][:, 1])[:, [2, 0]]
    check(np.allclose(cen["left"], want_c) and np.allclose(yaw["left"], theta),
          "skeleton foot: centre = mean of ankle and toe (end site left out), yaw unwrapped")
    check(np.allclose(yaw["right"][10:13], yaw["right"][9]),
          "a foot pointing straight down keeps its last heading")
    check(abs(h0) < 1e-12 and np.allclose(py, phi) and warn is None
          and np.allclose(pc, pel[:, :, [2, 0]].mean(axis=1)),
          "skeleton pelvis: mean of the joints, heading 0 + the 2D fit's yaw")
    us = np.ones((n, 3), dtype=bool)
    us[5, 1] = False
    _, _, _, pc2, py2, warn2 = register_skeleton(feet, (pel, us), 0, 0, axes)
    mean5 = math.atan2(math.sin(yaw["left"][5]) + math.sin(yaw["right"][5]),
                       math.cos(yaw["left"][5]) + math.cos(yaw["right"][5]))
    check(warn2 is not None and "1 frames" in warn2 and np.allclose(py2[[4, 6]], phi[[4, 6]])
          and abs(math.remainder(py2[5] - mean5, 2 * math.pi)) < 1e-9,
          "pelvis joint unusable in one frame: the feet stand in there (circular mean), the fit "
          "elsewhere")
    bad = dict(feet)
    u2 = np.ones((n, 3), dtype=bool)
    u2[7, 1] = False
    bad["left"] = (feet["left"][0], u2, 0, [False, False, True])
    try:
        register_skeleton(bad, (pel, np.ones((n, 3), dtype=bool)), 0, 0, axes)
        got = "no error"
    except ValueError as e:
        got = str(e)
    check(got == "left foot joint unusable in frame 7", f"unusable foot joint: {got}")
