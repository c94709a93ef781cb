"""Writes a small animated, skinned glTF figure that steps through a holostep.plan/1 (test data).

The viewer tests need a character whose feet go where a plan says; HoloStep's own animated
mannequin comes from runtime/gltf (another part). This figure is independent of it: a box-limbed
skeleton with Unreal-style joint names (pelvis, thigh_l, calf_l, foot_l, ball_l, spine, head,
...), an animation named "holostep" sampled at 30 Hz over the plan's duration, in which each foot
lies at its footprint during stance (the ankle-ball midpoint on the footprint point, the foot
along its heading; docs/formats.md), swings between footprints on a low arc, the pelvis stays
over the feet, and a two-bone IK bends the knees. Frames (DESIGN.md): ground (x, y) is glTF
(-x, 0, y); heading h is a rotation about +Y by h.

usage: make_stepping_figure.py PLAN.json OUT.glb
"""
import json
import math
import sys

import numpy as np
from scipy.spatial.transform import Rotation

from glb_tools import write_glb

FPS = 30.0
THIGH_M, CALF_M = 0.43, 0.42
ANKLE_HEIGHT_M = 0.08
BALL_FORWARD_M = 0.13          # ankle -> ball along the foot
HIP_HALF_WIDTH_M = 0.09
PELVIS_HEIGHT_M = 0.84
SWING_HEIGHT_M = 0.07
SPINE_M, NECK_M = 0.45, 0.12


def ground_to_world(x, y, height=0.0):
    return np.array([-x, height, y])


def yaw(heading_deg):
    return Rotation.from_euler("y", heading_deg, degrees=True)


def smoothstep(s):
    s = min(max(s, 0.0), 1.0)
    return s * s * (3 - 2 * s)


def lerp_angle(a, b, s):
    d = (b - a + 180.0) % 360.0 - 180.0
    return a + s * d


def foot_track(plan, foot):
    """Ankle (world) and heading of `foot` as functions of time."""
    poses = [(0.0, plan["start"][foot])]
    for fp in plan["footprints"]:
        if fp["foot"] == foot:
            poses.append((fp, fp))

    def at(t):
        prev = plan["start"][foot]
        for fp, pose in poses[1:]:
            if t < fp["lift_s"]:
                break
            if t < fp["land_s"]:
                s = smoothstep((t - fp["lift_s"]) / (fp["land_s"] - fp["lift_s"]))
                x = prev["x_m"] + s * (pose["x_m"] - prev["x_m"])
                y = prev["y_m"] + s * (pose["y_m"] - prev["y_m"])
                h = lerp_angle(prev["heading_deg"], pose["heading_deg"], s)
                lift = SWING_HEIGHT_M * math.sin(math.pi * s)
                return ankle_of(x, y, h, lift), h
            prev = pose
        return ankle_of(prev["x_m"], prev["y_m"], prev["heading_deg"], 0.0), prev["heading_deg"]
    return at


def ankle_of(x, y, heading_deg, lift):
    # The footprint point is the ground projection of the ankle-ball midpoint.
    forward = yaw(heading_deg).apply([0, 0, 1])
    return ground_to_world(x, y, ANKLE_HEIGHT_M + lift) - forward * BALL_FORWARD_M / 2


def basis_rotation(down, forward):
    """Rotation taking bone axes (bone runs along -Y, +Z forward) to `down` / `forward`."""
    y = -down / np.linalg.norm(down)
    z = forward - np.dot(forward, y) * y
    z /= np.linalg.norm(z)
    x = np.cross(y, z)
    return Rotation.from_matrix(np.column_stack([x, y, z]))


def two_bone(hip, ankle, pole):
    d_vec = ankle - hip
    d = min(np.linalg.norm(d_vec), THIGH_M + CALF_M - 1e-4)
    u = d_vec / np.linalg.norm(d_vec)
    a = (THIGH_M ** 2 - CALF_M ** 2 + d ** 2) / (2 * d)
    h = math.sqrt(max(THIGH_M ** 2 - a ** 2, 0.0))
    p = pole - np.dot(pole, u) * u
    p /= np.linalg.norm(p)
    knee = hip + a * u + h * p
    return knee, hip + u * d


def pose_at(plan, tracks, t):
    """World rotations / positions of the joints at time t."""
    ankles = {f: tracks[f](t) for f in ("left", "right")}
    mid = (ankles["left"][0] + ankles["right"][0]) / 2
    heading = lerp_angle(ankles["left"][1], ankles["right"][1], 0.5)
    pelvis_rot = yaw(heading)
    pelvis = np.array([mid[0], PELVIS_HEIGHT_M, mid[2]])
    world = {"pelvis": (pelvis_rot, pelvis)}
    for f, side in (("left", 1.0), ("right", -1.0)):
        hip = pelvis + pelvis_rot.apply([side * HIP_HALF_WIDTH_M, 0, 0])
        ankle, foot_heading = ankles[f]
        forward = yaw(foot_heading).apply([0, 0, 1])
        knee, reached = two_bone(hip, ankle, forward)
        sfx = "_l" if f == "left" else "_r"
        world["thigh" + sfx] = (basis_rotation(knee - hip, forward), hip)
        world["calf" + sfx] = (basis_rotation(reached - knee, forward), knee)
        world["foot" + sfx] = (yaw(foot_heading), reached)
    world["spine"] = (pelvis_rot, pelvis)
    world["head"] = (pelvis_rot, pelvis + np.array([0, SPINE_M, 0]))
    return world


# name, parent, rest offset from the parent in the parent's frame, box (half sizes, centre)
SKELETON = [
    ("root", None, None),
    ("pelvis", "root", None),
    ("spine", "pelvis", [0, 0, 0]),
    ("head", "spine", [0, SPINE_M, 0]),
    ("thigh_l", "pelvis", [HIP_HALF_WIDTH_M, 0, 0]),
    ("calf_l", "thigh_l", [0, -THIGH_M, 0]),
    ("foot_l", "calf_l", [0, -CALF_M, 0]),
    ("ball_l", "foot_l", [0, -ANKLE_HEIGHT_M + 0.02, BALL_FORWARD_M]),
    ("thigh_r", "pelvis", [-HIP_HALF_WIDTH_M, 0, 0]),
    ("calf_r", "thigh_r", [0, -THIGH_M, 0]),
    ("foot_r", "calf_r", [0, -CALF_M, 0]),
    ("ball_r", "foot_r", [0, -ANKLE_HEIGHT_M + 0.02, BALL_FORWARD_M]),
]
BOXES = {  # joint: (half extents, centre in the joint's frame)
    "pelvis": ([0.14, 0.07, 0.09], [0, 0.02, 0]),
    "spine": ([0.15, SPINE_M / 2 - 0.04, 0.1], [0, SPINE_M / 2 + 0.02, 0]),
    "head": ([0.09, 0.11, 0.1], [0, NECK_M + 0.11, 0]),
    "thigh_l": ([0.06, THIGH_M / 2, 0.06], [0, -THIGH_M / 2, 0]),
    "calf_l": ([0.05, CALF_M / 2, 0.05], [0, -CALF_M / 2, 0]),
    "foot_l": ([0.045, 0.03, 0.11], [0, -ANKLE_HEIGHT_M + 0.03, 0.05]),
    "thigh_r": ([0.06, THIGH_M / 2, 0.06], [0, -THIGH_M / 2, 0]),
    "calf_r": ([0.05, CALF_M / 2, 0.05], [0, -CALF_M / 2, 0]),
    "foot_r": ([0.045, 0.03, 0.11], [0, -ANKLE_HEIGHT_M + 0.03, 0.05]),
}


def main(plan_path, out_path):
    plan = json.load(open(plan_path))
    tracks = {f: foot_track(plan, f) for f in ("left", "right")}
    names = [j[0] for j in SKELETON]
    parent = {j[0]: j[1] for j in SKELETON}
    frames = int(math.ceil(plan["duration_s"] * FPS)) + 1
    times = np.minimum(np.arange(frames) / FPS, plan["duration_s"])

    # Local TRS of each animated joint per frame, from the world pose.
    local_t = {n: [] for n in names}
    local_r = {n: [] for n in names}
    for t in times:
        world = pose_at(plan, tracks, t)
        world["root"] = (Rotation.identity(), np.zeros(3))
        for n in names[1:]:
            if n.startswith("ball"):
                continue
            pr, pp = world[parent[n]]
            r, p = world[n]
            local_r[n].append((pr.inv() * r).as_quat())
            local_t[n].append(pr.inv().apply(p - pp))
    bind = pose_at(plan, tracks, 0.0)
    bind["root"] = (Rotation.identity(), np.zeros(3))

    buf = bytearray()
    views, accessors = [], []

    def add(array, kind, component=5126, target=None, minmax=False):
        array = np.ascontiguousarray(array, dtype={5126: "<f4", 5121: "u1", 5123: "<u2"}[component])
        while len(buf) % 4:
            buf.append(0)
        view = {"buffer": 0, "byteOffset": len(buf), "byteLength": array.nbytes}
        if target:
            view["target"] = target
        buf.extend(array.tobytes())
        views.append(view)
        acc = {"bufferView": len(views) - 1, "componentType": component,
               "count": int(array.shape[0]), "type": kind}
        if minmax:
            flat = array.reshape(array.shape[0], -1)
            acc["min"] = flat.min(axis=0).astype(float).tolist()
            acc["max"] = flat.max(axis=0).astype(float).tolist()
        accessors.append(acc)
        return len(accessors) - 1

    nodes = []
    for n in names:
        node = {"name": n}
        if n == "root":
            pass
        elif n.startswith("ball"):
            node["translation"] = [float(v) for v in next(j[2] for j in SKELETON if j[0] == n)]
        else:
            node["translation"] = [float(v) for v in local_t[n][0]]
            node["rotation"] = [float(v) for v in local_r[n][0]]
        nodes.append(node)
    for i, n in enumerate(names):
        kids = [names.index(c) for c, p, _ in SKELETON if p == n]
        if kids:
            nodes[i]["children"] = kids

    # Bind pose world matrices (ball joints: foot frame offset) and the mesh, skinned rigidly.
    bind_world = {}
    for n in names:
        if n == "root":
            bind_world[n] = np.eye(4)
            continue
        if n.startswith("ball"):
            m = np.eye(4)
            m[:3, 3] = next(j[2] for j in SKELETON if j[0] == n)
            bind_world[n] = bind_world[parent[n]] @ m
            continue
        r, p = bind[n]
        m = np.eye(4)
        m[:3, :3] = r.as_matrix()
        m[:3, 3] = p
        bind_world[n] = m
    positions, normals, joints, weights, indices = [], [], [], [], []
    corners = np.array([[x, y, z] for x in (-1, 1) for y in (-1, 1) for z in (-1, 1)], float)
    faces = [(0, 1, 3, 2, [-1, 0, 0]), (4, 6, 7, 5, [1, 0, 0]), (0, 4, 5, 1, [0, -1, 0]),
             (2, 3, 7, 6, [0, 1, 0]), (0, 2, 6, 4, [0, 0, -1]), (1, 5, 7, 3, [0, 0, 1])]
    for n, (half, centre) in BOXES.items():
        j = names.index(n)
        m = bind_world[n]
        for a, b, c, d, normal in faces:
            base = len(positions)
            for k in (a, b, c, d):
                local = np.array(centre) + corners[k] * np.array(half)
                positions.append((m @ np.append(local, 1.0))[:3])
                normals.append(m[:3, :3] @ np.array(normal, float))
                joints.append([j, 0, 0, 0])
                weights.append([1.0, 0, 0, 0])
            indices += [base, base + 1, base + 2, base, base + 2, base + 3]
    pos_acc = add(np.array(positions), "VEC3", target=34962, minmax=True)
    nrm_acc = add(np.array(normals), "VEC3", target=34962)
    jnt_acc = add(np.array(joints), "VEC4", component=5121, target=34962)
    wgt_acc = add(np.array(weights), "VEC4", target=34962)
    idx_acc = add(np.array(indices), "SCALAR", component=5123, target=34963)
    joint_nodes = [i for i, n in enumerate(names) if n != "root"]
    # JOINTS_0 index into the skin's joint list, which is names[1:].
    joints_np = np.array(joints)
    joints_np[:, 0] -= 1
    views[accessors[jnt_acc]["bufferView"]]  # layout unchanged; rewrite the bytes below
    start = views[accessors[jnt_acc]["bufferView"]]["byteOffset"]
    buf[start:start + joints_np.size] = joints_np.astype("u1").tobytes()
    ibm = np.array([np.linalg.inv(bind_world[names[i]]).T.ravel() for i in joint_nodes])
    ibm_acc = add(ibm, "MAT4")

    time_acc = add(times.reshape(-1, 1), "SCALAR", minmax=True)
    channels, samplers = [], []
    for n in names[1:]:
        if n.startswith("ball"):
            continue
        for path, values, kind in (("translation", local_t[n], "VEC3"),
                                   ("rotation", local_r[n], "VEC4")):
            values = np.array(values)
            if path == "rotation":  # keep consecutive keys in one hemisphere
                for k in range(1, len(values)):
                    if np.dot(values[k], values[k - 1]) < 0:
                        values[k] = -values[k]
            samplers.append({"input": time_acc, "output": add(values, kind), "interpolation": "LINEAR"})
            channels.append({"sampler": len(samplers) - 1,
                             "target": {"node": names.index(n), "path": path}})

    nodes.append({"name": "figure", "mesh": 0, "skin": 0})
    doc = {
        "asset": {"version": "2.0", "generator": "HoloStep tests/viewer/make_stepping_figure.py"},
        "scene": 0,
        "scenes": [{"nodes": [0, len(nodes) - 1]}],
        "nodes": nodes,
        "meshes": [{"name": "figure", "primitives": [{
            "attributes": {"POSITION": pos_acc, "NORMAL": nrm_acc, "JOINTS_0": jnt_acc,
                           "WEIGHTS_0": wgt_acc},
            "indices": idx_acc, "material": 0}]}],
        # metallicFactor 0: the glTF default (metal) renders black without an environment map.
        "materials": [{"name": "figure", "pbrMetallicRoughness": {
            "baseColorFactor": [0.82, 0.8, 0.76, 1.0], "metallicFactor": 0.0, "roughnessFactor": 0.7}}],
        "skins": [{"name": "figure", "joints": joint_nodes, "skeleton": 0,
                   "inverseBindMatrices": ibm_acc}],
        "animations": [{"name": "holostep", "channels": channels, "samplers": samplers}],
        "buffers": [{"byteLength": 0}],
        "bufferViews": views,
        "accessors": accessors,
    }
    write_glb(out_path, doc, buf)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
