#!/usr/bin/python3
"""A numpy reader for BVH skeleton captures, written for the Python peer: HIERARCHY (joints,
offsets, channels), MOTION block, forward kinematics to world joint positions, unit guess.
Independent of analysis/io/bvh_*.cpp (those were read for the readings B1-B7 below, listed in
stance_peer.py's docstring with the skeleton readings).

  B1  Hierarchy: whitespace tokens, keywords case-insensitive (ROOT, JOINT, End Site, OFFSET,
      CHANNELS, MOTION); a joint's name is the rest of its line as written (a trailing '{'
      dropped); OFFSET takes 3 numbers on its line, CHANNELS a count 0..6 and that many names on
      its line. An End Site is a joint named "<parent>_End" (then _End2, _End3... if taken).
  B2  Motion: the first non-blank line after MOTION is "Frames: N" (the text before ':' with
      whitespace collapsed must be "Frames"), the next "Frame Time: T", T > 0; then exactly N
      non-blank rows of exactly channel-count finite numbers. rate = 1 / T (120.00048 Hz for
      CMU's .0083333).
  B3  Forward kinematics: local rotation = product of the rotation channels in CHANNELS order
      (R = R_c1 R_c2 R_c3, degrees, right-handed, about the parent-frame axes as composed);
      local translation = OFFSET with every position channel replacing its component (Bandai's
      six-channel joints); world position = parent position + parent rotation x translation,
      world rotation = parent rotation x local. Vectorised over frames: one 3 x 3 matrix stack per
      joint, joints in file order.
  B4  Units: the first joint (file order, not an end site) whose lower-cased name has "ankle" or
      "foot" and neither "toe" nor "end", with a parent: leg = |its OFFSET| + |the parent's
      OFFSET| in file units; the first of m, cm, mm, CMU (x (1/0.45) x 2.54 / 100) giving
      0.5 <= leg x factor <= 1.2 m is the unit, else metres with a warning.
  B5  Positions are rounded to float32 after scaling (the C++ Capture stores float), offsets too
      (for the body height), then used as float64.
  B6  Y up (BVH convention); frames are numbered from 0.
  B7  Every joint, end sites included, becomes one trajectory labelled by its name.
"""

import math
import re

import numpy as np

CMU_METRES_PER_UNIT = (1.0 / 0.45) * 2.54 / 100.0
UNITS = (("m", 1.0), ("cm", 0.01), ("mm", 0.001), ("cmu", CMU_METRES_PER_UNIT))
SHORTEST_LEG_M, LONGEST_LEG_M = 0.5, 1.2
_AXIS = {"x": 0, "y": 1, "z": 2}
_CHANNELS = {f"{a}{kind}": (kind, _AXIS[a]) for a in "xyz" for kind in ("position", "rotation")}


class BvhError(ValueError):
    """The file is not a BVH this reader understands (the message names file, line, reason)."""


class Joint:
    def __init__(self, name, parent, end_site, line):
        self.name, self.parent, self.end_site, self.line = name, parent, end_site, line
        self.offset = np.zeros(3)
        self.channels = []  # [(kind, axis)] in file order
        self.first_channel = 0


class Skeleton:
    """What the analysis needs of a rig: joint names, parents, scaled offsets, end sites."""

    def __init__(self, names, parents, offsets_m, end_sites):
        self.names, self.parents = names, parents
        self.offsets_m, self.end_sites = offsets_m, end_sites


def _number(text, path, line, what):
    try:
        v = float(text)
    except ValueError:
        raise BvhError(f"{path}: line {line}: {what}: {text!r} is not a number")
    if not math.isfinite(v):
        raise BvhError(f"{path}: line {line}: {what}: {text!r} is not finite")
    return v


def parse_hierarchy(lines, path):
    """B1. lines: the file's lines. -> (joints, channel count, index of the line after MOTION)."""
    joints, open_, awaiting, count = [], [], False, 0
    seen_first = False
    for ln, line in enumerate(lines):
        tokens = [(m.group(), m.start(), m.end()) for m in re.finditer(r"\S+", line)]
        k = 0
        while k < len(tokens):
            t, _, _ = tokens[k]
            tl = t.lower()
            k += 1
            where = f"{path}: line {ln + 1}"
            if not seen_first:
                if tl != "hierarchy":
                    raise BvhError(f"{where}: expected 'HIERARCHY' as the first word of the file")
                seen_first = True
                continue
            if tl == "motion":
                if open_:
                    raise BvhError(f"{where}: unbalanced braces: MOTION reached with "
                                   f"{len(open_)} block(s) still open")
                if not joints:
                    raise BvhError(f"{where}: HIERARCHY has no ROOT joint")
                return joints, count, ln + 1
            if tl in ("root", "joint", "end"):
                root = tl == "root"
                if root and open_:
                    raise BvhError(f"{where}: ROOT inside another joint")
                if not root and not open_:
                    raise BvhError(f"{where}: {t!r} outside any ROOT block")
                if open_ and joints[open_[-1]].end_site:
                    raise BvhError(f"{where}: End Site blocks cannot contain joints")
                rest = tokens[k:]
                k = len(tokens)
                brace = bool(rest) and rest[-1][0] == "{"
                if brace:
                    rest = rest[:-1]
                parent = open_[-1] if open_ else -1
                if tl == "end":
                    if len(rest) != 1 or rest[0][0].lower() != "site":
                        raise BvhError(f"{where}: expected 'End Site'")
                    base = joints[parent].name + "_End"
                    name, n = base, 2
                    taken = {j.name for j in joints}
                    while name in taken:
                        name, n = f"{base}{n}", n + 1
                else:
                    if not rest:
                        raise BvhError(f"{where}: {t} without a name")
                    name = line[rest[0][1]:rest[-1][2]]
                joints.append(Joint(name, parent, tl == "end", ln + 1))
                awaiting = not brace
                if brace:
                    open_.append(len(joints) - 1)
                continue
            if t == "{":
                if not awaiting:
                    raise BvhError(f"{where}: unexpected '{{' (not after ROOT, JOINT or End Site)")
                awaiting = False
                open_.append(len(joints) - 1)
                continue
            if awaiting:
                raise BvhError(f"{where}: expected '{{' after '{joints[-1].name}', found {t!r}")
            if t == "}":
                if not open_:
                    raise BvhError(f"{where}: unbalanced braces: '}}' without a matching '{{'")
                open_.pop()
                continue
            if not open_:
                raise BvhError(f"{where}: expected ROOT, found {t!r} outside any joint")
            j = joints[open_[-1]]
            rest = [x[0] for x in tokens[k:]]
            k = len(tokens)
            if tl == "offset":
                if len(rest) != 3:
                    raise BvhError(f"{where}: OFFSET of '{j.name}' needs 3 numbers on its line, "
                                   f"found {len(rest)}")
                j.offset = np.array([_number(v, path, ln + 1, f"OFFSET of '{j.name}'")
                                     for v in rest])
            elif tl == "channels":
                if j.end_site:
                    raise BvhError(f"{where}: End Site '{j.name}' cannot have CHANNELS")
                if j.channels:
                    raise BvhError(f"{where}: second CHANNELS line for '{j.name}'")
                try:
                    n = int(rest[0]) if rest else -1
                except ValueError:
                    n = -1
                if not 0 <= n <= 6:
                    raise BvhError(f"{where}: CHANNELS of '{j.name}' must start with a count "
                                   "from 0 to 6")
                if len(rest) - 1 != n:
                    raise BvhError(f"{where}: CHANNELS of '{j.name}' says {n} but lists "
                                   f"{len(rest) - 1} channel names")
                for name in rest[1:]:
                    c = _CHANNELS.get(name.lower())
                    if c is None:
                        raise BvhError(f"{where}: unknown channel name {name!r} in joint "
                                       f"'{j.name}'")
                    if c in j.channels:
                        raise BvhError(f"{where}: channel {name!r} listed twice in joint "
                                       f"'{j.name}'")
                    j.channels.append(c)
                j.first_channel = count
                count += n
            else:
                raise BvhError(f"{where}: unexpected {t!r} in joint '{j.name}' (expected "
                               "OFFSET, CHANNELS, JOINT, End Site or '}')")
    if not seen_first:
        raise BvhError(f"{path}: line {len(lines)}: expected 'HIERARCHY' as the first word")
    raise BvhError(f"{path}: line {len(lines)}: truncated: file ends inside the HIERARCHY "
                   "(no MOTION section)")


def _value_after(line, label):
    head, colon, tail = line.partition(":")
    if not colon or " ".join(head.split()) != label:
        return None
    return tail.strip()


def parse_motion(lines, start, channels, path):
    """B2. -> (values frames x channels float64, frame time s)."""
    rows = [(i, ln) for i, ln in enumerate(lines[start:], start) if ln.strip()]
    if not rows:
        raise BvhError(f"{path}: line {len(lines)}: truncated: file ends after MOTION")
    (i_frames, l_frames), rest = rows[0], rows[1:]
    v = _value_after(l_frames, "Frames")
    if v is None:
        raise BvhError(f"{path}: line {i_frames + 1}: expected 'Frames: <count>' after MOTION")
    try:
        frames = int(v.lstrip("+"))
    except ValueError:
        frames = -1
    if frames < 0:
        raise BvhError(f"{path}: line {i_frames + 1}: Frames must be a non-negative integer")
    if not rest:
        raise BvhError(f"{path}: line {len(lines)}: truncated: no 'Frame Time:' line")
    (i_time, l_time), data = rest[0], rest[1:]
    v = _value_after(l_time, "Frame Time")
    if v is None:
        raise BvhError(f"{path}: line {i_time + 1}: expected 'Frame Time: <seconds>' after Frames")
    frame_time = _number(v, path, i_time + 1, "Frame Time")
    if not frame_time > 0.0:
        raise BvhError(f"{path}: line {i_time + 1}: Frame Time must be positive")
    if len(data) != frames:
        i = data[frames][0] if len(data) > frames else (data[-1][0] if data else i_time)
        raise BvhError(f"{path}: line {i + 1}: Frames count mismatch: 'Frames: {frames}' but the "
                       f"file has {len(data)} motion rows")
    fields = [ln.split() for _, ln in data]
    for (i, _), f in zip(data, fields):
        if len(f) != channels:
            raise BvhError(f"{path}: line {i + 1}: motion row has {len(f)} values, expected "
                           f"{channels} (the CHANNELS of the HIERARCHY)")
    try:
        values = np.array(fields, dtype=np.float64).reshape(frames, channels)
    except ValueError as e:
        raise BvhError(f"{path}: MOTION: a channel value is not a number ({e})")
    if not np.isfinite(values).all():
        r = int(np.flatnonzero(~np.isfinite(values).all(axis=1))[0])
        raise BvhError(f"{path}: line {data[r][0] + 1}: a channel value of frame {r} is not finite")
    return values, frame_time


def guess_units(joints):
    """B4 -> (metres per unit, unit name, warning)."""
    for j in joints:
        n = j.name.lower()
        if j.end_site or j.parent < 0 or "toe" in n or "end" in n:
            continue
        if "ankle" not in n and "foot" not in n:
            continue
        leg = float(np.linalg.norm(j.offset) + np.linalg.norm(joints[j.parent].offset))
        for name, scale in UNITS:
            if SHORTEST_LEG_M <= leg * scale <= LONGEST_LEG_M:
                return scale, name, (f"BVH units guessed as {name}: hip-to-ankle leg is "
                                     f"{leg:.4g} units = {leg * scale:.4g} m")
        return 1.0, "unknown", f"BVH units: leg {leg:.4g} units fits no known unit; metres"
    return 1.0, "unknown", "BVH units: no ankle/foot joint to measure the leg; metres"


def _axis_rotations(axis, degrees):
    """Rotation matrices (F x 3 x 3) about axis 0/1/2 by `degrees` (F,)."""
    r = np.radians(degrees)
    c, s = np.cos(r), np.sin(r)
    m = np.zeros((degrees.shape[0], 3, 3))
    i, j = [(1, 2), (2, 0), (0, 1)][axis]
    m[:, axis, axis] = 1.0
    m[:, i, i] = c
    m[:, j, j] = c
    m[:, i, j] = -s
    m[:, j, i] = s
    return m


def forward_kinematics(joints, values, scale):
    """B3. -> world positions frames x joints x 3 (metres, float64)."""
    n = values.shape[0]
    pos = np.empty((n, len(joints), 3))
    rot = [None] * len(joints)
    for i, j in enumerate(joints):
        trans = np.broadcast_to(j.offset, (n, 3)).copy()
        local = None
        for c, (kind, axis) in enumerate(j.channels):
            col = values[:, j.first_channel + c]
            if kind == "position":
                trans[:, axis] = col
            else:
                r = _axis_rotations(axis, col)
                local = r if local is None else local @ r
        trans *= scale
        if j.parent < 0:
            pos[:, i] = trans
            rot[i] = local if local is not None else np.broadcast_to(np.eye(3), (n, 3, 3))
        else:
            pr = rot[j.parent]
            pos[:, i] = pos[:, j.parent] + np.einsum("fij,fj->fi", pr, trans)
            rot[i] = pr if local is None else pr @ local
    return pos


def read(path):
    """-> (labels, xyz_m frames x joints x 3, rate_hz, up, Skeleton, warnings)."""
    with open(path, "r", encoding="latin-1") as fh:
        return read_text(fh.read(), path)


def read_text(text, path="<string>"):
    """read() of a BVH held in a string."""
    lines = text.splitlines()
    joints, channels, start = parse_hierarchy(lines, path)
    values, frame_time = parse_motion(lines, start, channels, path)
    scale, _, warning = guess_units(joints)
    xyz = forward_kinematics(joints, values, scale).astype(np.float32).astype(np.float64)  # B5
    offsets = np.array([j.offset * scale for j in joints]).astype(np.float32).astype(np.float64)
    skel = Skeleton([j.name for j in joints], [j.parent for j in joints], offsets,
                    [j.name for j in joints if j.end_site])
    return skel.names, xyz, 1.0 / frame_time, "y", skel, [warning]


# ----------------------------------------------------------------------------------------------
# Self-test (run by stance_peer.py --selftest): a hand-written rig whose positions were worked out
# by hand, in centimetres (leg 45 + 40 = 85 units -> 0.85 m, so the unit guess is cm).
TEST_BVH = """HIERARCHY
ROOT Hips
{
  OFFSET 5 5 5
  CHANNELS 6 Xposition Yposition Zposition Zrotation Yrotation Xrotation
  JOINT LeftHip
  {
    OFFSET 10 0 0
    CHANNELS 3 Zrotation Yrotation Xrotation
    JOINT LeftKnee
    {
      OFFSET 0 -45 0
      CHANNELS 3 Zrotation Yrotation Xrotation
      JOINT LeftAnkle
      {
        OFFSET 0 -40 0
        CHANNELS 3 Zrotation Yrotation Xrotation
        JOINT LeftToe
        {
          OFFSET 0 -5 15
          CHANNELS 3 Zrotation Yrotation Xrotation
          End Site
          {
            OFFSET 0 0 5
          }
        }
      }
    }
  }
  JOINT RightHip {
    OFFSET -10 0 0
    CHANNELS 3 Zrotation Yrotation Xrotation
    JOINT RightKnee
    {
      OFFSET 0 -45 0
      CHANNELS 3 Zrotation Yrotation Xrotation
      JOINT RightAnkle
      {
        OFFSET 0 -40 0
        CHANNELS 3 Zrotation Yrotation Xrotation
        JOINT RightToe
        {
          OFFSET 0 -5 15
          CHANNELS 0
          End Site
          {
            OFFSET 0 0 5
          }
        }
      }
    }
  }
}
MOTION
Frames:  2
Frame   Time: 0.01

0 90 0 0 0 0  0 0 0  0 0 0  0 0 0  0 0 0  0 0 0  0 0 0  0 0 0
1 90 2 0 90 0  0 0 0  0 0 90  0 0 0  0 0 0  90 90 0  0 0 0  0 0 0
"""
# Frame 1: root at (1, 90, 2) turned 90 deg about +y ((x, y, z) -> (z, y, -x)); the left knee
# turned 90 deg about x ((x, y, z) -> (x, -z, y)); the right hip Zrotation 90 then Yrotation 90,
# R = Rz Ry (Ry first on a vector, so (0, -45, 0) -> (45, 0, 0); the other order gives (0, 0, -45)).
TEST_POSITIONS_CM = {
    0: {"Hips": (0, 90, 0), "LeftHip": (10, 90, 0), "LeftKnee": (10, 45, 0),
        "LeftAnkle": (10, 5, 0), "LeftToe": (10, 0, 15), "LeftToe_End": (10, 0, 20), "RightToe_End": (-10, 0, 20)},
    1: {"Hips": (1, 90, 2), "LeftHip": (1, 90, -8), "LeftKnee": (1, 45, -8),
        "LeftAnkle": (-39, 45, -8), "LeftToe": (-44, 30, -8), "LeftToe_End": (-44, 25, -8),
        "RightHip": (1, 90, 12), "RightKnee": (1, 90, -33), "RightAnkle": (1, 90, -73)},
}


def selftest(check):
    labels, xyz, rate, up, skel, warnings = read_text(TEST_BVH)
    check(labels[:6] == ["Hips", "LeftHip", "LeftKnee", "LeftAnkle", "LeftToe", "LeftToe_End"]
          and skel.end_sites == ["LeftToe_End", "RightToe_End"] and skel.parents[5] == 4,
          f"BVH hierarchy: {len(labels)} joints, end sites {skel.end_sites}")
    check(abs(rate - 100.0) < 1e-9 and up == "y" and xyz.shape == (2, 11, 3)
          and warnings[0].startswith("BVH units guessed as cm"), f"BVH motion: {warnings[0]}")
    worst = max(float(np.abs(xyz[f, labels.index(j)] - np.array(p) * 0.01).max())
                for f, joints in TEST_POSITIONS_CM.items() for j, p in joints.items())
    check(worst < 1e-6, f"BVH forward kinematics against hand-worked positions: max |d| "
                        f"{worst:.1e} m")
    check(np.allclose(skel.offsets_m[3], [0.0, -0.40, 0.0]), "BVH offsets scaled to metres")
    for bad, why in ((TEST_BVH.replace("Frames:  2", "Frames: 3"), "Frames count mismatch"),
                     (TEST_BVH.replace("0 0 0  0 0 0\n1 90", "0 0 0\n1 90"), "motion row has"),
                     (TEST_BVH.replace("CHANNELS 0", "CHANNELS 1"), "says 1 but lists 0"),
                     (TEST_BVH.replace("Xrotation\n  JOINT LeftHip", "Wrotation\n  JOINT LeftHip"),
                      "unknown channel")):
        try:
            read_text(bad)
            got = "no error"
        except BvhError as e:
            got = str(e)
        check(why in got and "line " in got, f"BVH error names line and reason: {got}")
