"""Does a hand go through a thigh? Measured on the file's own skinned mesh (numpy, SciPy; no
HoloStep code), posed as a player poses it: linear blend skinning of the vertices at each sampled
time. The thigh is its vertices weighted at least THIGH_WEIGHT to the thigh joint (the hip's
blend region left out: it belongs to the pelvis as much as to the thigh), taken as their convex
hull in the thigh joint's frame at that time; the hand is its vertices weighted at least
HAND_WEIGHT to the hand and its fingers (the forearm when the rig has no hand joint). The figure
is how deep the deepest hand vertex is inside the hull (metres; 0 when none is).

A file whose thigh or hand has no skinned vertices (a skin no mesh uses) is measured on its
skeleton instead: the hand's segment (wrist to its farthest descendant, or a tenth of the body
height on along the forearm) against the thigh's axis, the thigh CAPSULE_THIGH_BH and the hand
CAPSULE_HAND_BH thick (the girths the motion itself assumes, docs/motion.md); the figure is then
how far the two surfaces overlap (metres; 0 when they do not).
"""
import numpy as np
from scipy.spatial import ConvexHull, Delaunay

THIGH_WEIGHT = 0.6
HAND_WEIGHT = 0.5
CAPSULE_THIGH_BH = 0.07
CAPSULE_HAND_BH = 0.015


def descendants(glb, node):
    out = [node]
    for c in glb.nodes[node].get("children", []):
        out += descendants(glb, c)
    return out


class SkinnedMesh:
    """Every skinned primitive of the file: rest positions, joint nodes, weights, IBMs."""

    def __init__(self, glb):
        j = glb.json
        self.parts = []  # (positions (v, 4), joint nodes (v, k), weights (v, k), ibm by node)
        for node in glb.nodes:
            if "mesh" not in node or "skin" not in node:
                continue
            skin = j["skins"][node["skin"]]
            joints = np.array(skin["joints"])
            if "inverseBindMatrices" in skin:
                ibm = glb.accessor(skin["inverseBindMatrices"]).reshape(-1, 4, 4).transpose(0, 2, 1)
            else:
                ibm = np.tile(np.eye(4), (len(joints), 1, 1))
            for prim in j["meshes"][node["mesh"]]["primitives"]:
                a = prim.get("attributes", {})
                if "POSITION" not in a or "JOINTS_0" not in a or "WEIGHTS_0" not in a:
                    continue
                pos = glb.accessor(a["POSITION"])
                jn = glb.accessor(a["JOINTS_0"]).astype(int)
                wt = glb.accessor(a["WEIGHTS_0"])
                if "JOINTS_1" in a and "WEIGHTS_1" in a:
                    jn = np.hstack([jn, glb.accessor(a["JOINTS_1"]).astype(int)])
                    wt = np.hstack([wt, glb.accessor(a["WEIGHTS_1"])])
                total = wt.sum(axis=1, keepdims=True)
                wt = wt / np.where(total > 0, total, 1.0)
                jn = np.clip(jn, 0, len(joints) - 1)
                self.parts.append((np.hstack([pos, np.ones((len(pos), 1))]), jn, wt, joints, ibm))

    def select(self, nodes, least_weight):
        """The vertices weighted at least `least_weight` to the node set, ready to pose."""
        out = []
        for pos, jn, wt, joints, ibm in self.parts:
            on = np.isin(joints[jn], list(nodes))
            keep = (wt * on).sum(axis=1) >= least_weight
            if keep.any():
                out.append((pos[keep], jn[keep], wt[keep], joints, ibm))
        return out

    @staticmethod
    def pose(selection, world):
        """World positions (n, 3) of selected vertices with node world matrices `world`."""
        pts = []
        for pos, jn, wt, joints, ibm in selection:
            skin = np.array([world[n] @ ibm[k] for k, n in enumerate(joints)])
            x = np.zeros((len(pos), 4))
            for c in range(jn.shape[1]):
                x += wt[:, c:c + 1] * np.einsum("vij,vj->vi", skin[jn[:, c]], pos)
            pts.append(x[:, :3])
        return np.concatenate(pts) if pts else np.zeros((0, 3))


def count(selection):
    return sum(len(s[0]) for s in selection)


class HandThigh:
    """One side: `arm` = {"upper", "lower", "hand"} node indices (hand may be None), the thigh's
    `hip` and `knee` nodes, the body height, and the file's SkinnedMesh."""

    def __init__(self, glb, arm, hip, knee, body_height_m, mesh):
        self.hip = hip
        self.knee = knee
        self.bh = body_height_m
        self.upper, self.lower, self.hand = arm["upper"], arm["lower"], arm.get("hand")
        hand_root = self.hand if self.hand is not None else self.lower
        self.thigh_vertices = mesh.select({hip}, THIGH_WEIGHT)
        self.hand_vertices = mesh.select(set(descendants(glb, hand_root)), HAND_WEIGHT)
        self.mode = ("mesh" if count(self.thigh_vertices) >= 8 and count(self.hand_vertices) >= 4
                     else "capsule")
        rest = glb.world(glb.rest_locals())
        self.tip_node = None
        if self.hand is not None:
            far = 0.0
            for n in descendants(glb, self.hand)[1:]:
                d = np.linalg.norm(rest[n][:3, 3] - rest[self.hand][:3, 3])
                if d > far:
                    far, self.tip_node = d, n

    def measure(self, world):
        """How far the hand is into the thigh at one time (metres, 0 = not at all)."""
        if self.mode == "mesh":
            to_thigh = np.linalg.inv(world[self.hip])
            scale = float(np.linalg.norm(world[self.hip][:3, 0]))
            thigh = SkinnedMesh.pose(self.thigh_vertices, world)
            hand = SkinnedMesh.pose(self.hand_vertices, world)
            t = (to_thigh[:3, :3] @ thigh.T).T + to_thigh[:3, 3]
            h = (to_thigh[:3, :3] @ hand.T).T + to_thigh[:3, 3]
            inside = Delaunay(t).find_simplex(h) >= 0
            if not inside.any():
                return 0.0
            facets = ConvexHull(t).equations  # n . x + d <= 0 inside
            depth = (-(h[inside] @ facets[:, :3].T + facets[:, 3])).min(axis=1)
            return float(depth.max()) * scale
        hip = world[self.hip][:3, 3]
        knee = world[self.knee][:3, 3]
        shoulder = world[self.upper][:3, 3]
        elbow = world[self.lower][:3, 3]
        # Without a hand joint the wrist is 0.9 of the upper arm past the elbow, as the motion
        # assumes; without a finger, the hand ends a tenth of the body height on.
        wrist = world[self.hand][:3, 3] if self.hand is not None else elbow + 0.9 * (elbow - shoulder)
        if self.tip_node is not None:
            tip = world[self.tip_node][:3, 3]
        else:
            d = wrist - elbow
            tip = wrist + 0.1 * self.bh * d / max(np.linalg.norm(d), 1e-9)
        gap = segment_distance(wrist, tip, hip, knee) - (CAPSULE_THIGH_BH + CAPSULE_HAND_BH) * self.bh
        return max(0.0, -gap)


def segment_distance(a0, a1, b0, b1, n=33):
    u = np.linspace(0.0, 1.0, n)[:, None]
    p = a0[None] + u * (a1 - a0)[None]
    q = b0[None] + u * (b1 - b0)[None]
    return float(np.min(np.linalg.norm(p[:, None, :] - q[None, :, :], axis=2)))
