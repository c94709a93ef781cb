"""An independent GLB reader in numpy (no HoloStep code): the JSON and BIN chunks, accessors,
node hierarchy, animation sampling as a glTF player does it (LINEAR lerp / slerp, STEP,
CUBICSPLINE) and world matrices of every node at any time. The file-based checks measure
HoloStep's output through this, never through the writer's in-memory data."""
import json
import struct

import numpy as np

COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
DTYPES = {5120: "<i1", 5121: "<u1", 5122: "<i2", 5123: "<u2", 5125: "<u4", 5126: "<f4"}


class Glb:
    def __init__(self, path, scale=1.0):
        """scale: metres per world unit, applied above the scene (a file HoloStep wrote in the
        character's own units; 1 for files in metres)."""
        self.scale = np.diag([scale, scale, scale, 1.0])
        data = open(path, "rb").read()
        magic, version, length = struct.unpack_from("<4sII", data, 0)
        if magic != b"glTF" or version != 2 or length != len(data):
            raise ValueError(f"{path}: not a GLB 2.0 file (or truncated)")
        offset = 12
        self.json = None
        self.bin = b""
        while offset < length:
            chunk_length, chunk_type = struct.unpack_from("<II", data, offset)
            body = data[offset + 8:offset + 8 + chunk_length]
            if chunk_type == 0x4E4F534A:
                self.json = json.loads(body)
            elif chunk_type == 0x004E4942:
                self.bin = body
            offset += 8 + chunk_length
        j = self.json
        self.nodes = j.get("nodes", [])
        self.parent = [-1] * len(self.nodes)
        for i, n in enumerate(self.nodes):
            for c in n.get("children", []):
                self.parent[c] = i
        self.order = []  # parents first
        seen = set()

        def visit(i):
            if i in seen:
                return
            if self.parent[i] >= 0:
                visit(self.parent[i])
            seen.add(i)
            self.order.append(i)
        for i in range(len(self.nodes)):
            visit(i)

    def accessor(self, index):
        a = self.json["accessors"][index]
        n = COMPONENTS[a["type"]]
        dtype = np.dtype(DTYPES[a["componentType"]])
        count = a["count"]
        out = np.zeros((count, n), dtype=np.float64)
        if "bufferView" in a:
            v = self.json["bufferViews"][a["bufferView"]]
            if v.get("buffer", 0) != 0:
                raise ValueError("only the GLB's own buffer is read")
            base = v.get("byteOffset", 0) + a.get("byteOffset", 0)
            stride = v.get("byteStride", 0) or dtype.itemsize * n
            for k in range(count):
                out[k] = np.frombuffer(self.bin, dtype=dtype, count=n, offset=base + k * stride)
            if a.get("normalized"):
                out /= float(np.iinfo(dtype).max)
        return out

    def animation(self, name):
        for a in self.json.get("animations", []):
            if a.get("name") == name:
                return Animation(self, a)
        raise KeyError(f"no animation named {name!r}")

    def rest_locals(self):
        return [local_matrix(n) for n in self.nodes]

    def world(self, locals_):
        w = [None] * len(self.nodes)
        for i in self.order:
            p = self.parent[i]
            w[i] = self.scale @ locals_[i] if p < 0 else w[p] @ locals_[i]
        return w


def quat_matrix(q):
    x, y, z, w = q / np.linalg.norm(q)
    return np.array([[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
                     [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
                     [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def trs_matrix(t, r, s):
    m = np.eye(4)
    m[:3, :3] = quat_matrix(np.asarray(r, float)) @ np.diag(s)
    m[:3, 3] = t
    return m


def local_matrix(node, t=None, r=None, s=None):
    if "matrix" in node and t is None and r is None and s is None:
        return np.array(node["matrix"], float).reshape(4, 4).T
    return trs_matrix(node.get("translation", [0, 0, 0]) if t is None else t,
                      node.get("rotation", [0, 0, 0, 1]) if r is None else r,
                      node.get("scale", [1, 1, 1]) if s is None else s)


def slerp(a, b, u):
    a = a / np.linalg.norm(a)
    b = b / np.linalg.norm(b)
    d = float(np.dot(a, b))
    if d < 0.0:  # the short way, as players do
        b, d = -b, -d
    if d > 0.9995:
        q = a + u * (b - a)
        return q / np.linalg.norm(q)
    th = np.arccos(min(d, 1.0))
    return (np.sin((1 - u) * th) * a + np.sin(u * th) * b) / np.sin(th)


class Animation:
    def __init__(self, glb, a):
        self.glb = glb
        self.name = a.get("name")
        self.channels = []
        self.duration = 0.0
        for ch in a["channels"]:
            s = a["samplers"][ch["sampler"]]
            times = glb.accessor(s["input"])[:, 0]
            values = glb.accessor(s["output"])
            self.channels.append((ch["target"]["node"], ch["target"]["path"],
                                  s.get("interpolation", "LINEAR"), times, values))
            self.duration = max(self.duration, float(times[-1]))
        self.key_times = np.unique(np.concatenate([c[3] for c in self.channels]))

    def sample(self, t):
        """Node -> {path: value} at time t."""
        out = {}
        for node, path, interp, times, values in self.channels:
            cubic = interp == "CUBICSPLINE"
            vals = values.reshape(len(times), 3, -1)[:, 1] if cubic else values
            if t <= times[0]:
                v = vals[0]
            elif t >= times[-1]:
                v = vals[-1]
            else:
                k = int(np.searchsorted(times, t, side="right")) - 1
                u = (t - times[k]) / (times[k + 1] - times[k])
                if interp == "STEP":
                    v = vals[k]
                elif cubic:
                    c3 = values.reshape(len(times), 3, -1)
                    dt = times[k + 1] - times[k]
                    u2, u3 = u * u, u * u * u
                    v = ((2 * u3 - 3 * u2 + 1) * c3[k, 1] + (u3 - 2 * u2 + u) * dt * c3[k, 2] +
                         (-2 * u3 + 3 * u2) * c3[k + 1, 1] + (u3 - u2) * dt * c3[k + 1, 0])
                elif path == "rotation":
                    v = slerp(vals[k], vals[k + 1], u)
                else:
                    v = vals[k] + u * (vals[k + 1] - vals[k])
            out.setdefault(node, {})[path] = np.asarray(v, float)
        return out

    def world_at(self, t):
        g = self.glb
        pose = self.sample(t)
        locals_ = []
        for i, n in enumerate(g.nodes):
            p = pose.get(i)
            if p is None:
                locals_.append(local_matrix(n))
            else:
                locals_.append(local_matrix(n, p.get("translation"), p.get("rotation"),
                                            p.get("scale")))
        return g.world(locals_)
