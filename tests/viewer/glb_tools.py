"""glTF binary (.glb) reading and writing for the viewer tests, independent of three.js.

read_glb / write_glb: the container (glTF 2.0 section 4.4). accessor(): float/int accessors as
numpy arrays. joint_world_positions(): a node's world position at time t of an animation, by
sampling the channels (LINEAR or STEP; rotations by slerp, as glTF 2.0 section 3.11 says) and
composing TRS or matrix transforms from the scene roots: the reference the page's
footPositions() is compared with.
"""
import json
import struct

import numpy as np

GLB_MAGIC = 0x46546C67
CHUNK_JSON = 0x4E4F534A
CHUNK_BIN = 0x004E4942
COMPONENT = {5120: np.int8, 5121: np.uint8, 5122: np.int16, 5123: np.uint16, 5125: np.uint32,
             5126: np.float32}
WIDTH = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}


def read_glb(path):
    data = open(path, "rb").read()
    magic, version, length = struct.unpack_from("<III", data, 0)
    if magic != GLB_MAGIC or version != 2 or length != len(data):
        raise ValueError(f"{path}: not a glTF 2 binary")
    offset, doc, binary = 12, None, b""
    while offset < len(data):
        size, kind = struct.unpack_from("<II", data, offset)
        chunk = data[offset + 8:offset + 8 + size]
        if kind == CHUNK_JSON:
            doc = json.loads(chunk)
        elif kind == CHUNK_BIN:
            binary = chunk
        offset += 8 + size
    return doc, binary


def write_glb(path, doc, binary):
    text = json.dumps(doc, separators=(",", ":")).encode()
    text += b" " * (-len(text) % 4)
    binary = bytes(binary) + b"\0" * (-len(binary) % 4)
    if doc.get("buffers"):
        doc["buffers"][0]["byteLength"] = len(binary)
        text = json.dumps(doc, separators=(",", ":")).encode()
        text += b" " * (-len(text) % 4)
    chunks = struct.pack("<II", len(text), CHUNK_JSON) + text
    if binary:
        chunks += struct.pack("<II", len(binary), CHUNK_BIN) + binary
    with open(path, "wb") as f:
        f.write(struct.pack("<III", GLB_MAGIC, 2, 12 + len(chunks)) + chunks)


def accessor(doc, binary, index):
    a = doc["accessors"][index]
    view = doc["bufferViews"][a["bufferView"]]
    dtype = np.dtype(COMPONENT[a["componentType"]]).newbyteorder("<")
    width = WIDTH[a["type"]]
    stride = view.get("byteStride", dtype.itemsize * width)
    start = view.get("byteOffset", 0) + a.get("byteOffset", 0)
    rows = [np.frombuffer(binary, dtype, width, start + i * stride) for i in range(a["count"])]
    out = np.array(rows, dtype=np.float64)
    if a.get("normalized"):
        out /= np.iinfo(dtype).max
    return out


def quat_matrix(q):
    x, y, z, w = q / np.linalg.norm(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def slerp(a, b, s):
    a = a / np.linalg.norm(a)
    b = b / np.linalg.norm(b)
    d = float(np.dot(a, b))
    if d < 0:
        b, d = -b, -d
    if d > 0.9995:
        q = a + s * (b - a)
        return q / np.linalg.norm(q)
    theta = np.arccos(d)
    return (np.sin((1 - s) * theta) * a + np.sin(s * theta) * b) / np.sin(theta)


def sample(times, values, interpolation, t, path):
    t = min(max(t, times[0]), times[-1])
    k = int(np.searchsorted(times, t, side="right")) - 1
    k = min(max(k, 0), len(times) - 1)
    if k == len(times) - 1 or interpolation == "STEP":
        return values[k]
    if interpolation != "LINEAR":
        raise ValueError(f"interpolation {interpolation} is not sampled here")
    s = (t - times[k]) / (times[k + 1] - times[k])
    if path == "rotation":
        return slerp(values[k], values[k + 1], s)
    return values[k] + s * (values[k + 1] - values[k])


def node_local(node, overrides):
    if "matrix" in node:
        return np.array(node["matrix"], dtype=np.float64).reshape(4, 4).T  # column-major
    t = overrides.get("translation", np.array(node.get("translation", [0, 0, 0]), float))
    r = overrides.get("rotation", np.array(node.get("rotation", [0, 0, 0, 1]), float))
    s = overrides.get("scale", np.array(node.get("scale", [1, 1, 1]), float))
    m = np.eye(4)
    m[:3, :3] = quat_matrix(r) * s
    m[:3, 3] = t
    return m


def world_matrices(doc, binary, animation, t):
    """World matrix of every node at time t of animation index `animation` (None: rest pose)."""
    overrides = {}
    if animation is not None:
        anim = doc["animations"][animation]
        for ch in anim["channels"]:
            sampler = anim["samplers"][ch["sampler"]]
            times = accessor(doc, binary, sampler["input"]).ravel()
            values = accessor(doc, binary, sampler["output"])
            path = ch["target"]["path"]
            if path == "weights":
                continue
            overrides.setdefault(ch["target"]["node"], {})[path] = sample(
                times, values, sampler.get("interpolation", "LINEAR"), t, path)
    nodes = doc["nodes"]
    world = {}

    def visit(i, parent):
        world[i] = parent @ node_local(nodes[i], overrides.get(i, {}))
        for c in nodes[i].get("children", []):
            visit(c, world[i])

    scene = doc["scenes"][doc.get("scene", 0)]
    for r in scene["nodes"]:
        visit(r, np.eye(4))
    return world


def node_index(doc, name, joints_only=True):
    """Index of the (skin joint, when joints_only) node named `name`."""
    joints = {j for s in doc.get("skins", []) for j in s["joints"]}
    for i, n in enumerate(doc["nodes"]):
        if n.get("name") == name and (not joints_only or i in joints):
            return i
    raise KeyError(name)


def animation_index(doc, preferred="holostep"):
    names = [a.get("name") for a in doc.get("animations", [])]
    return names.index(preferred) if preferred in names else 0


def joint_world_positions(path, names, times):
    doc, binary = read_glb(path)
    anim = animation_index(doc)
    idx = [node_index(doc, n) for n in names]
    out = []
    for t in times:
        w = world_matrices(doc, binary, anim, t)
        out.append([w[i][:3, 3].tolist() for i in idx])
    return out
