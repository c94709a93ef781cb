#!/usr/bin/python3
"""Independent reference values for the C++ text readers (BVH forward kinematics, TRC, MOT).

Written separately from the C++ code: its own whitespace-token BVH parser, forward kinematics with
4x4 homogeneous matrices (the C++ side uses quaternions), and plain split() for TRC/MOT. Unit
factors come from each folder's SOURCE.md, not from any guess.

Run:   /usr/bin/python3 tests/tools/text_reference.py ../shared/data > tests/fixtures/text_reference.json
Needs: numpy (only /usr/bin/python3 has it on the dev machine).
"""
import json
import math
import os
import sys

import numpy as np

CMU = (1.0 / 0.45) * 2.54 / 100.0

BVH_CASES = [
    # file, metres per unit (SOURCE.md), [(joint, [frames])]
    ("cmu-stepping/131_02.bvh", CMU,
     [("LeftToe", [0, 100, 500, 1246]), ("RightAnkle", [0, 640]), ("Head", [300]),
      ("LeftToe_End", [500])]),
    ("cmu-stepping/131_03.bvh", CMU, [("RightToe", [0, 550, 1101]), ("LeftWrist", [700])]),
    ("100style-transitions/Neutral_TR1.bvh", 0.01,
     [("LeftAnkle", [0, 250, 693, 1199]), ("RightToe", [874]), ("Head_End", [100])]),
    ("bandai-namco-motion-nc/dataset-1_walk_normal_001.bvh", 0.01,
     [("Toes_L", [0, 100, 194]), ("Head", [50]), ("Hand_R", [120])]),
    ("bandai-namco-motion-nc/dataset-2_walk-turn-left_normal_001.bvh", 0.01,
     [("Foot_R", [0, 60, 101])]),
]

TRC_CASES = [
    ("opensim-core-gait/subject01_walk1.trc",
     [("L.Heel", [0, 75, 150]), ("R.Toe.Tip", [30, 120]), ("Top.Head", [10])]),
]
# Every TRC of the OpenSim layout corpus, with markers and frames picked by rule (trc_picks).
TRC_CORPUS = "opensim-trc-corpus"

MOT_CASES = [
    ("opensim-core-gait/subject01_walk1_grf.mot",
     [("ground_force_vy", [0, 700, 1500]), ("1_ground_force_pz", [300]), ("time", [1, 1500])]),
    # Old Storage header, right-aligned labels, 18 trailing tabs per header line (SOURCE.md).
    ("opensim-trc-corpus/runningModel_GRF_data.mot",
     [("R_ground_force_vy", [0, 8, 245, 690]), ("L_ground_force_vy", [353, 594]),
      ("L_ground_torque_z", [100]), ("time", [1, 690])]),
    # 28-character right-aligned fields with 20 decimals; the dev GRF cropped to 0.5-1.5 s.
    ("opensim-trc-corpus/leg69_stance_grf.mot",
     [("ground_force_vy", [0, 300, 600]), ("1_ground_force_vy", [450]), ("time", [1, 600])]),
]


def parse_bvh(path):
    with open(path) as f:
        text = f.read()
    head, motion = text.split("MOTION", 1)
    tokens = head.split()
    assert tokens[0] == "HIERARCHY"
    joints = []  # dicts: name, parent, offset, channels
    stack = []
    i = 1
    while i < len(tokens):
        t = tokens[i]
        if t in ("ROOT", "JOINT"):
            joints.append({"name": tokens[i + 1], "parent": stack[-1] if stack else -1,
                           "offset": None, "channels": []})
            i += 2
        elif t == "End":
            parent = stack[-1]
            joints.append({"name": joints[parent]["name"] + "_End", "parent": parent,
                           "offset": None, "channels": []})
            i += 2
        elif t == "{":
            stack.append(len(joints) - 1)
            i += 1
        elif t == "}":
            stack.pop()
            i += 1
        elif t == "OFFSET":
            joints[stack[-1]]["offset"] = np.array([float(v) for v in tokens[i + 1:i + 4]])
            i += 4
        elif t == "CHANNELS":
            n = int(tokens[i + 1])
            joints[stack[-1]]["channels"] = tokens[i + 2:i + 2 + n]
            i += 2 + n
        else:
            raise ValueError("unexpected token " + t)
    lines = motion.strip().splitlines()
    frames = int(lines[0].split(":")[1])
    frame_time = float(lines[1].split(":")[1])
    data = np.array([[float(v) for v in l.split()] for l in lines[2:] if l.strip()])
    assert data.shape[0] == frames, (path, data.shape, frames)
    return joints, frame_time, data


def axis_matrices(axis, degrees):
    """(frames, 4, 4) rotations about one axis."""
    a = np.radians(degrees)
    c, s = np.cos(a), np.sin(a)
    m = np.zeros((len(a), 4, 4))
    m[:, 3, 3] = 1.0
    i, j = {"X": (1, 2), "Y": (2, 0), "Z": (0, 1)}[axis]
    k = 3 - i - j
    m[:, k, k] = 1.0
    m[:, i, i] = c
    m[:, j, j] = c
    m[:, i, j] = -s
    m[:, j, i] = s
    return m


def forward_kinematics(joints, data, scale):
    """World positions (frames, joints, 3) in metres."""
    frames = data.shape[0]
    world = []
    column = 0
    for j in joints:
        local = np.tile(np.eye(4), (frames, 1, 1))
        translation = np.tile(j["offset"], (frames, 1))
        rotation = np.tile(np.eye(4), (frames, 1, 1))
        for name in j["channels"]:
            values = data[:, column]
            column += 1
            if name.endswith("position"):
                translation[:, "XYZ".index(name[0])] = values
            else:
                rotation = rotation @ axis_matrices(name[0], values)
        local[:, :3, 3] = translation * scale
        local = local @ rotation
        world.append(local if j["parent"] < 0 else world[j["parent"]] @ local)
    return np.stack([w[:, :3, 3] for w in world], axis=1)


def bvh_reference(root, rel, scale, picks):
    joints, frame_time, data = parse_bvh(os.path.join(root, rel))
    positions = forward_kinematics(joints, data, scale)
    names = [j["name"] for j in joints]
    points = []
    for joint, frames in picks:
        for f in frames:
            points.append({"joint": joint, "frame": f,
                           "position_m": [round(float(v), 9) for v in positions[f, names.index(joint)]]})
    return {"file": rel, "metres_per_unit": scale, "frames": int(data.shape[0]),
            "channels": int(data.shape[1]), "rate_hz": 1.0 / frame_time, "points": points}


def read_trc(path):
    """A TRC table the way OpenSim's TRCFileAdapter reads one, written apart from HoloStep: the
    header keys and values, the marker names and the X/Y/Z labels are the non-empty tab-separated
    tokens of their lines (whatever the runs of tabs between them); data rows are tab-separated,
    the first two fields Frame# and Time; an empty field or a NaN (any letter case) makes the
    marker's sample missing; every row up to the end of the file counts, whatever NumFrames says.
    Returns (names, rate_hz, xyz in metres as a frames x markers x 3 array with NaN)."""
    with open(path) as f:
        lines = f.read().splitlines()
    assert lines[0].split()[0] == "PathFileType", path
    tokens = lambda line: [t.strip() for t in line.split("\t") if t.strip()]
    header = dict(zip(tokens(lines[1]), tokens(lines[2])))
    scale = {"mm": 0.001, "cm": 0.01, "m": 1.0}[header["Units"]]
    names = tokens(lines[3])
    assert names[0] == "Frame#", path
    names = names[2:]
    axes = tokens(lines[4])
    assert axes[:3] == ["X1", "Y1", "Z1"] and len(axes) == 3 * len(names), (path, axes[:6])
    width = 3 * len(names)
    rows = []
    for line in lines[5:]:
        if not line.strip():
            continue
        fields = line.split("\t")
        while len(fields) > 2 + width and not fields[-1].strip():
            fields.pop()
        assert len(fields) == 2 + width, (path, line[:40], len(fields))
        rows.append([float(v) if v.strip() else math.nan for v in fields[2:]])
    xyz = np.array(rows, dtype=float).reshape(len(rows), len(names), 3) * scale
    xyz[np.isnan(xyz).any(axis=2)] = np.nan
    return names, float(header["DataRate"]), xyz


def spread(n, k):
    """k indices spread evenly over range(n), first and last included."""
    if n <= k:
        return list(range(n))
    return sorted({round(i * (n - 1) / (k - 1)) for i in range(k)})


def trc_picks(names, xyz):
    """Five markers spread over the file, four frames each; a marker with missing samples brings
    one of them, so both states are checked."""
    picks = [(names[m], spread(xyz.shape[0], 4)) for m in spread(len(names), 5)]
    missing = np.isnan(xyz[:, :, 0])
    for m in range(len(names)):
        if missing[:, m].any():
            gaps = np.flatnonzero(missing[:, m])
            picks.append((names[m], [int(gaps[len(gaps) // 2])] + spread(xyz.shape[0], 2)))
            break
    return picks


def trc_reference(root, rel, picks=None):
    names, rate, xyz = read_trc(os.path.join(root, rel))
    points = []
    for marker, frames in (picks or trc_picks(names, xyz)):
        col = names.index(marker)
        for f in frames:
            p = xyz[f, col]
            points.append({"marker": marker, "frame": f,
                           "position_m": None if np.isnan(p).any()
                           else [round(float(v), 9) for v in p]})
    return {"file": rel, "frames": int(xyz.shape[0]), "rate_hz": rate, "markers": names,
            "missing_samples": int(np.isnan(xyz[:, :, 0]).sum()), "points": points}


def mot_reference(root, rel, picks):
    with open(os.path.join(root, rel)) as f:
        lines = f.read().splitlines()
    end = [i for i, l in enumerate(lines) if l.strip() == "endheader"][0]
    labels = lines[end + 1].split()
    rows = [[float(v) for v in l.split()] for l in lines[end + 2:] if l.strip()]
    values = []
    for column, indices in picks:
        for r in indices:
            values.append({"column": column, "row": r, "value": rows[r][labels.index(column)]})
    t = [r[0] for r in rows]
    return {"file": rel, "rows": len(rows), "rate_hz": (len(rows) - 1) / (t[-1] - t[0]),
            "values": values}


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__),
                                                                "../../../shared/data")
    out = {
        "generator": "tests/tools/text_reference.py (numpy " + np.__version__ + ")",
        "bvh": [bvh_reference(root, rel, scale, picks) for rel, scale, picks in BVH_CASES],
        "trc": [trc_reference(root, rel, picks) for rel, picks in TRC_CASES] +
               [trc_reference(root, TRC_CORPUS + "/" + name)
                for name in sorted(os.listdir(os.path.join(root, TRC_CORPUS)))
                if name.endswith(".trc")],
        "mot": [mot_reference(root, rel, picks) for rel, picks in MOT_CASES],
    }
    json.dump(out, sys.stdout, indent=1)
    sys.stdout.write("\n")


if __name__ == "__main__":
    main()
