#!/usr/bin/env python3
"""Mutation fuzzing of the capture readers through the CLI (run it on a sanitizer build).

Writes mutated copies of real captures (truncations, byte flips, odd numbers, lost and doubled
lines, huge counts) and runs `holostep inspect` and `holostep analyze` on them in batches. A run
fails when a process dies on a signal, exits with a status other than 0/1, or prints a sanitizer
report; bad input must end as a named error (exit status 1), never as a crash.

  scripts/fuzz_readers.py --bin BUILD/bin/holostep [--seeds FILE...] [--data DIR] [--synthetic]
                          [--plans] [--cases 2000] [--seed 1] [--keep DIR]

--synthetic makes its own seeds (a `holostep synth` C3D, its TRC from `holostep convert`, a small BVH
written here, and a Plug-in Gait walk turned into other writers' forms: a C3D with labels that say
nothing, records past its declared parameter blocks and no Y_SCREEN, a TRC with BTS labels, and one
in OpenSim's layouts), so it needs no data; --data adds real takes from ../shared/data (absent: exit 77,
or 1 when HOLOSTEP_REQUIRE_SHARED_DATA=1). CTest runs both (Robustness.MutatedCapturesNeverCrash).
--plans adds the planner's readers: plan files (holostep.plan/1 JSON lines, read back by
`holostep plan --check-plan`; one of them a chained plan with "segments"), plan requests (JSON, `holostep plan --request`, some with
obstacles), obstacle files (holostep.obstacles/1, `holostep plan --obstacles`: exit status 2 for a
bad file, 1 for a goal no plan reaches clear) and request CSVs (`holostep plan --requests`), seeded
with plans and requests made here.

--preview adds the web preview's readers: the take's motion (holostep.take-motion/1, from
`holostep analyze --motion`) through `holostep preview --take-motion`, seeded with a synthetic
take's; the --out given is under a file, so a good case ends as "cannot write" (status 1) and a
bad one as a named input error (2) after every check ran, without writing a folder each time.

--model-cases N (default 300) also mutates stepping models (holostep.model/1: the built-in default
model and one fitted here on the synthetic scenarios, with exemplars) as text and as JSON (values
replaced by odd ones, fields dropped, arrays emptied or grown) and runs `holostep predict --model`
on each: a bad model must end as a named error (exit status 2, "field ..." or "not valid JSON"),
never as a crash.

glTF characters (.glb / .gltf / .vrm seeds: the built-in mannequin from `holostep character --out`,
its .gltf form with the buffer as a data URI, its variants that reach the loader's VRM maps (1.0 and
0.x), shape finding (no names) and bind-pose rest (nodes moved), and from --data RiggedFigure,
Example_vrm1.vrm, CesiumMan.gltf and RobotExpressive.glb) go through the glTF loader with
`holostep character`, whose bad-input status is 2: there 0 and 2 are the accepted statuses.
A GLB is mutated either as bytes or through its JSON chunk (re-packed with valid chunk lengths,
so the mutation reaches the loader rather than the container check).
"""
import argparse
import base64
import json
import os
import random
import re
import shutil
import struct
import subprocess
import sys
import tempfile

ODD_NUMBERS = [b"nan", b"NaN", b"inf", b"-inf", b"1e309", b"-1e309", b"1e-400", b"1e", b"-",
               b".", b"+", b"1.2.3", b"--1", b"0x10", b"+5", b"99999999999999999999999999",
               b"0.00000000000000000000000000001", b"1" * 400, b"-0", b"1e+", b"e5", b""]
ODD_COUNTS = [b"0", b"-1", b"99999999", b"4294967297", b"18446744073709551617", b"1e3", b"2.5"]
NUMBER = re.compile(rb"[-+]?\d+(\.\d*)?([eE][-+]?\d+)?")


def mutate_text(data, rng):
    kind = rng.randrange(8)
    if kind == 0 or len(data) < 16:  # truncate
        return data[:rng.randrange(len(data) + 1)], "truncate"
    if kind == 1:  # flip bytes
        b = bytearray(data)
        for _ in range(rng.randint(1, 8)):
            b[rng.randrange(len(b))] = rng.choice(b"0123456789-+.eE \t\r\nnaXZ{}:\x00\xff")
        return bytes(b), "flip"
    numbers = [m.span() for m in NUMBER.finditer(data, 0, min(len(data), 1 << 20))]
    if kind in (2, 3) and numbers:  # odd number / odd count in place of a number
        s, e = rng.choice(numbers[:400] if kind == 3 else numbers)
        repl = rng.choice(ODD_COUNTS if kind == 3 else ODD_NUMBERS)
        return data[:s] + repl + data[e:], "number"
    lines = data.split(b"\n")
    if kind == 4 and len(lines) > 2:  # lose a line
        i = rng.randrange(len(lines))
        return b"\n".join(lines[:i] + lines[i + 1:]), "drop-line"
    if kind == 5 and len(lines) > 2:  # double a line, or split one
        i = rng.randrange(len(lines))
        if rng.random() < 0.5:
            return b"\n".join(lines[:i + 1] + lines[i:]), "dup-line"
        cut = rng.randrange(len(lines[i]) + 1)
        return b"\n".join(lines[:i] + [lines[i][:cut], lines[i][cut:]] + lines[i + 1:]), "split"
    if kind == 6:  # line endings
        return data.replace(b"\n", rng.choice([b"\r\n", b"\r", b"\n\n"])), "eol"
    # a token deleted from a header line
    i = rng.randrange(min(len(lines), 200))
    words = lines[i].split()
    if words:
        del words[rng.randrange(len(words))]
    lines[i] = b" ".join(words)
    return b"\n".join(lines), "drop-token"


def mutate_binary(data, rng):
    kind = rng.randrange(5)
    b = bytearray(data)
    if kind == 0:
        return bytes(b[:rng.randrange(len(b) + 1)]), "truncate"
    if kind == 1:  # header and parameter section (first blocks) are the fragile part
        for _ in range(rng.randint(1, 6)):
            b[rng.randrange(min(len(b), 512 * rng.choice([1, 4, 16])))] = rng.randrange(256)
        return bytes(b), "flip-head"
    if kind == 2:
        for _ in range(rng.randint(1, 16)):
            b[rng.randrange(len(b))] = rng.randrange(256)
        return bytes(b), "flip"
    if kind == 3:  # extreme 16-bit words
        for _ in range(rng.randint(1, 4)):
            at = rng.randrange(len(b) - 1) & ~1
            b[at:at + 2] = rng.choice([b"\xff\x7f", b"\x00\x80", b"\x00\x00", b"\xff\xff"])
        return bytes(b), "word"
    for _ in range(rng.randint(1, 8)):  # NaN / inf / huge floats
        at = rng.randrange(len(b) - 3) & ~3
        b[at:at + 4] = rng.choice([b"\x00\x00\xc0\x7f", b"\x00\x00\x80\x7f", b"\xff\xff\x7f\x7f",
                                   b"\x00\x00\x80\xff"])
    return bytes(b), "float"


# Small real-format takes of each reader: the C3D writers' integer and float storage, plates and
# analog channels, TRC, a CMU-style and a Bandai-style BVH, a GRF table.
DATA_SEEDS = ["c3d-org-samples/Sample02_dec_real.c3d", "c3d-org-samples/Sample02_pc_int.c3d",
              "btkdata-c3d/sub_labels.c3d", "opensim-core-gait/subject01_walk1.trc",
              "opensim-core-gait/subject01_walk1_grf.mot",
              "bandai-namco-motion-nc/dataset-1_walk-back_normal_001.bvh",
              "100style-transitions/Neutral_TR1.bvh",
              # Other writers (issue 10): a parameter section ending in the point data and labels
              # that say nothing (position rule); records past the declared blocks, 'mete' units
              # and a type-3 plate; POINT:FRAMES past the data; BTS labels without Y_SCREEN
              # (label presets, up axis from the data); Codamotion labels; OpenSim's shifted name
              # row, NaN in every case, and an old Storage header.
              "c3d-vendor-corpus/sample18_bad_parameter_section.c3d",
              "c3d-vendor-corpus/sample15_FP1.C3D", "c3d-vendor-corpus/sample13_Dance.c3d",
              "c3d-vendor-corpus/sample28_dynamic.C3D",
              "c3d-vendor-corpus/others_ADemo1_rewrite_c3d_pc_integer.c3d",
              "opensim-trc-corpus/subject01_synthetic_marker_data.trc",
              "opensim-trc-corpus/dataWithNaNsOfDifferentCases.trc",
              "opensim-trc-corpus/runningModel_GRF_data.mot",
              "gltf-rigged-figure/RiggedFigure.glb",
              # The rig corpus (issue 17): a VRM 1.0 humanoid map, unnamed joints found by shape
              # in a Z-up .gltf with a data-URI image, a node pose unlike the bind pose.
              "gltf-rig-corpus/Example_vrm1.vrm", "gltf-rig-corpus/CesiumMan.gltf",
              "gltf-rig-corpus/RobotExpressive.glb"]


def glb_chunks(data):
    """(json bytes, bin bytes) of a GLB, or None."""
    if len(data) < 20 or data[:4] != b"glTF":
        return None
    jl = struct.unpack_from("<I", data, 12)[0]
    body = data[20:20 + jl]
    rest = data[20 + jl:]
    binary = rest[8:] if len(rest) >= 8 else b""
    return body, binary


def pack_glb(json_bytes, binary):
    json_bytes += b" " * (-len(json_bytes) % 4)
    binary += b"\0" * (-len(binary) % 4)
    out = struct.pack("<II", len(json_bytes), 0x4E4F534A) + json_bytes
    if binary:
        out += struct.pack("<II", len(binary), 0x004E4942) + binary
    return struct.pack("<4sII", b"glTF", 2, 12 + len(out)) + out


def mutate_glb(data, rng):
    chunks = glb_chunks(data)
    if chunks is None or rng.random() < 0.5:
        return mutate_binary(data, rng)
    body, binary = chunks
    mutated, kind = mutate_text(body, rng)
    return pack_glb(mutated, binary), "glb-json-" + kind


def gltf_from_glb(glb):
    """The same document as .gltf text with its buffer as a base64 data URI."""
    body, binary = glb_chunks(glb)
    doc = json.loads(body)
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + \
        base64.b64encode(binary).decode()
    return json.dumps(doc, indent=1).encode()


GLTF_EXTENSIONS = (".glb", ".gltf", ".vrm")


def character_variants(glb_path, work):
    """The mannequin GLB rewritten to reach the loader's other paths (issue 17): a VRM 1.0 and a
    VRM 0.x humanoid map over joint names that say nothing, no names at all (the shape finder),
    and a node pose unlike the bind pose (the rest from the inverse bind matrices)."""
    body, binary = glb_chunks(open(glb_path, "rb").read())
    base = json.loads(body)
    joints = base["skins"][0]["joints"]
    node_of = {base["nodes"][n]["name"]: n for n in joints}
    bones = {"hips": "pelvis", "spine": "spine_01", "chest": "spine_03", "neck": "neck_01",
             "head": "head"}
    for side, s in (("left", "l"), ("right", "r")):
        for bone, joint in (("UpperLeg", "thigh"), ("LowerLeg", "calf"), ("Foot", "foot"),
                            ("Toes", "ball"), ("Shoulder", "clavicle"), ("UpperArm", "upperarm"),
                            ("LowerArm", "lowerarm"), ("Hand", "hand")):
            bones[side + bone] = f"{joint}_{s}"

    def renamed(doc, blank=False):
        for n in joints:
            doc["nodes"][n]["name"] = "" if blank else f"bone_{n}"
        return doc
    out = []
    vrm1 = renamed(json.loads(body))
    vrm1["extensionsUsed"] = ["VRMC_vrm"]
    vrm1.setdefault("extensions", {})["VRMC_vrm"] = {
        "specVersion": "1.0", "humanoid": {"humanBones": {
            b: {"node": node_of[j]} for b, j in bones.items()}}}
    vrm0 = renamed(json.loads(body))
    vrm0["extensionsUsed"] = ["VRM"]
    vrm0.setdefault("extensions", {})["VRM"] = {"humanoid": {"humanBones": [
        {"bone": b, "node": node_of[j]} for b, j in bones.items()]}}
    unnamed = renamed(json.loads(body), blank=True)
    posed = json.loads(body)
    for name, q in (("upperarm_l", [0.0, 0.0, 0.5, 0.8660254]), ("calf_r", [0.2588, 0.0, 0.0, 0.9659])):
        posed["nodes"][node_of[name]]["rotation"] = q
    for tag, doc in (("vrm1", vrm1), ("vrm0", vrm0), ("unnamed", unnamed), ("posed", posed)):
        path = os.path.join(work, f"seed-mannequin-{tag}.glb")
        with open(path, "wb") as f:
            f.write(pack_glb(json.dumps(doc).encode(), binary))
        out.append(path)
    return out


def small_bvh(frames=90, rate=60.0):
    """A two-leg skeleton walking in place: every BVH construct the analysis reads."""
    def joint(name, offset, depth, children):
        pad = "  " * depth
        text = (f"{pad}JOINT {name}\n{pad}{{\n{pad}  OFFSET {offset}\n"
                f"{pad}  CHANNELS 3 Zrotation Xrotation Yrotation\n")
        return text + children + f"{pad}}}\n"

    def leg(side, x):
        end = "      " + "  " * 3 + "End Site\n" + "  " * 5 + "{\n" + "  " * 6 + \
            "OFFSET 0 0 5\n" + "  " * 5 + "}\n"
        toe = joint(f"{side}ToeBase", "0 -4 12", 4, end)
        foot = joint(f"{side}Foot", "0 -42 0", 3, toe)
        knee = joint(f"{side}Leg", "0 -40 0", 2, foot)
        return joint(f"{side}UpLeg", f"{x} -5 0", 1, knee)

    head = ("HIERARCHY\nROOT Hips\n{\n  OFFSET 0 90 0\n"
            "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n")
    text = head + leg("Left", 9) + leg("Right", -9) + "}\n"
    text += f"MOTION\nFrames: {frames}\nFrame Time: {1.0 / rate:.7f}\n"
    rng = random.Random(3)
    for f in range(frames):
        row = [0.0, 90.0, 0.2 * f] + [0.0] * 3
        for _ in range(8):
            row += [round(rng.uniform(-20, 20), 4) for _ in range(3)]
        text += " ".join(f"{v:.4f}" for v in row) + "\n"
    return text.encode()


PIG = [b"LHEE", b"LTOE", b"LANK", b"RHEE", b"RTOE", b"RANK", b"LASI", b"RASI", b"LPSI", b"RPSI"]
BTS = [b"l heel", b"l met", b"l mall", b"r heel", b"r met", b"r mall", b"l asis", b"r asis",
       b"l psis", b"r psis"]


def opensim_layout(trc):
    """A TRC in OpenSim's forms (opensim-trc-corpus): header rows padded with tab runs, the name
    row shifted (an empty third column, a name every second column), NaN in several cases and
    empty fields for missing samples."""
    lines = trc.split(b"\n")
    lines[1] += b"\t\t\t"
    lines[2] += b"\t\t\t"
    names = [f for f in lines[3].split(b"\t") if f.strip()]
    lines[3] = b"\t".join(names[:2] + [b""] + [x for n in names[2:] for x in (n, b"")])
    lines[4] = b"\t" + lines[4]
    rng = random.Random(5)
    for i in range(6, len(lines)):
        fields = lines[i].split(b"\t")
        if len(fields) > 5 and rng.random() < 0.1:
            k = 2 + 3 * rng.randrange((len(fields) - 2) // 3)
            fields[k:k + 3] = rng.choice([[b"NaN", b"nan", b"NAN"], [b"", b"", b""],
                                          [b" Nan ", b"0", b"0"]])
            lines[i] = b"\t".join(fields)
    return b"\n".join(lines)


def relabel(data, old, new, width=None):
    """Marker labels replaced in a TRC name row, or (width: C3D POINT:LABELS' fixed width) in
    place in a C3D parameter section."""
    for o, n in zip(old, new):
        if width is None:
            data = data.replace(b"\t" + o + b"\t", b"\t" + n + b"\t", 1)
        else:
            data = data.replace(o, n.ljust(width)[:width], 1)
    return data


def synthetic_seeds(holostep, work):
    c3d = os.path.join(work, "seed-synth.c3d")
    trc = os.path.join(work, "seed-synth.trc")
    bvh = os.path.join(work, "seed-synth.bvh")
    pig = os.path.join(work, "seed-pig.c3d")
    pig_trc = os.path.join(work, "seed-pig.trc")
    for cmd in ([holostep, "synth", "--out", c3d, "--rate", "120", "--noise-mm", "0.5"],
                [holostep, "convert", c3d, trc],
                [holostep, "synth", "--out", pig, "--rate", "120", "--noise-mm", "0.5",
                 "--scenario", "forward-3-steps", "--layout", "plug-in-gait"],
                [holostep, "convert", pig, pig_trc]):
        subprocess.run(cmd, check=True, capture_output=True)
    with open(bvh, "wb") as f:
        f.write(small_bvh())
    glb = os.path.join(work, "seed-mannequin.glb")
    gltf = os.path.join(work, "seed-mannequin.gltf")
    subprocess.run([holostep, "character", "--out", glb], check=True, capture_output=True)
    with open(gltf, "wb") as f:
        f.write(gltf_from_glb(open(glb, "rb").read()))
    seeds = [c3d, trc, bvh, glb, gltf] + character_variants(glb, work)
    # The paths of other writers, without their files: parameter records past the declared
    # blocks and no POINT:Y_SCREEN (C3D), labels that say nothing (position rule) and of another
    # protocol (label presets), OpenSim's TRC layouts.
    with open(pig, "rb") as f:
        pig_bytes = bytearray(f.read())
    pig_bytes[(pig_bytes[0] - 1) * 512 + 2] = 0
    pig_bytes = bytes(pig_bytes).replace(b"Y_SCREEN", b"W_SCREEN", 1)
    anonymous = relabel(pig_bytes, PIG, [b"P%02d" % i for i in range(1, 11)], width=4)
    with open(pig_trc, "rb") as f:
        pig_text = f.read()
    variants = {"seed-anonymous.c3d": anonymous,
                "seed-bts.trc": relabel(pig_text, PIG, BTS),
                "seed-opensim.trc": opensim_layout(relabel(pig_text, PIG,
                                                           [b"P%d" % i for i in range(1, 11)]))}
    for name, data in variants.items():
        path = os.path.join(work, name)
        with open(path, "wb") as f:
            f.write(data)
        seeds.append(path)
    return seeds


ODD_JSON = [None, -1, 0, 1e308, -1e308, 1e-320, 2**63, -(2**63), 17, 3.5, "x", "", [], {}, [[]],
            True, "left", [0] * 40, {"kind": "knn"}]


def json_paths(doc, prefix=()):
    """Every (path, value) of a JSON document."""
    yield prefix, doc
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from json_paths(v, prefix + (k,))
    elif isinstance(doc, list):
        for i, v in enumerate(doc[:50]):
            yield from json_paths(v, prefix + (i,))


def mutate_model(text, rng):
    """A holostep.model/1 text mutated as text or as JSON."""
    import json
    if rng.random() < 0.3:
        return mutate_text(text, rng)
    doc = json.loads(text)
    paths = [p for p, _ in json_paths(doc) if p]
    for _ in range(rng.randint(1, 3)):
        path = rng.choice(paths)
        parent = doc
        try:
            for key in path[:-1]:
                parent = parent[key]
            kind = rng.randrange(4)
            if kind == 0:
                parent[path[-1]] = rng.choice(ODD_JSON)
            elif kind == 1 and isinstance(parent, dict):
                del parent[path[-1]]
            elif kind == 2 and isinstance(parent[path[-1]], list):
                parent[path[-1]] = parent[path[-1]] * rng.choice([0, 2, 50])
            elif isinstance(parent[path[-1]], (int, float)) and not isinstance(parent[path[-1]], bool):
                parent[path[-1]] = parent[path[-1]] * rng.choice([-1, 0, 1e6, -1e-6]) + rng.choice([0, 1])
        except (KeyError, IndexError, TypeError):
            continue
    return json.dumps(doc).encode(), "json"


def model_seeds(holostep, work):
    """The built-in default model and one fitted on the synthetic scenarios (with exemplars)."""
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    seeds = [os.path.join(root, "runtime", "model", "default_model.json")]
    takes = os.path.join(work, "model-takes")
    caps = []
    for name in ["turn135-left50", "side-step-right", "back-step", "pivot-turn-180",
                 "forward-3-steps", "micro-adjust-end"]:
        c = os.path.join(work, f"model-{name}.c3d")
        if subprocess.run([holostep, "synth", "--scenario", name, "--out", c, "--rate", "120"],
                          capture_output=True).returncode == 0:
            caps.append(c)
    subprocess.run([holostep, "analyze", "--quiet", "--episodes", "--out", takes] + caps,
                   capture_output=True)
    fitted = os.path.join(work, "model-fitted.json")
    if subprocess.run([holostep, "fit", takes, "--out", fitted, "--cv-repeats", "1", "--quiet"],
                      capture_output=True).returncode == 0:
        seeds.append(fitted)
    return seeds, takes


def fuzz_models(args, rng, work):
    seeds, takes = model_seeds(args.bin, work)
    texts = [(p, open(p, "rb").read()) for p in seeds]
    for p, _ in texts:  # every seed model itself must load
        rc = subprocess.run([args.bin, "predict", "--model", p, takes], capture_output=True).returncode
        if rc != 0:
            print(f"seed model {p} does not load (rc {rc})")
            return 1, {}
    failures = 0
    kinds = {}
    for i in range(args.model_cases):
        path, text = rng.choice(texts)
        mutated, kind = mutate_model(text, rng)
        kinds["model-" + kind] = kinds.get("model-" + kind, 0) + 1
        case = os.path.join(work, f"model{i:05d}.json")
        with open(case, "wb") as f:
            f.write(mutated)
        bad, rc, err = run([args.bin, "predict", "--model", case, takes, "--json"], ok=(0, 2))
        named = rc == 0 or "field " in err or "not valid JSON" in err or "cannot" in err
        if not bad and rc == 0:
            # A model that loads is planned with (its limits, placement and timing in use): a
            # plan or a named refusal, never a crash.
            bad, rc, err = run([args.bin, "plan", "--model", case, "--to", "0.25,0.2,150",
                                "--variability", "1", "--seed", str(i)], ok=(0, 2))
        if bad or not named:
            failures += 1
            print(f"FAIL rc={rc} predict --model {case} (from {os.path.basename(path)})\n"
                  f"{err[-2000:]}", flush=True)
            if args.keep:
                os.makedirs(args.keep, exist_ok=True)
                shutil.copy(case, args.keep)
        os.remove(case)
    print(f"{args.model_cases} model cases: {failures} failures", file=sys.stderr, flush=True)
    return failures, kinds


PLAN_REQUESTS = [
    '{"to": [0.2, 0.3, 45]}',
    '{"to": [-0.1, 0.05, 180], "foot": "right", "steps": 4, "strategy": "shortest_path"}',
    '{"to_world": [1.2, 2.1, -30], "body_height_m": 1.62, "variability": 0.8, "seed": 12, '
    '"from": {"pelvis": [1.0, 2.0, 10], "left": [0.9, 2.1, 12], "right": [1.15, 2.05, 8]}}',
    '{"to": [0, 0.8, 0], "obstacles": [{"shape": "circle", "centre_m": [0, 0.4], '
    '"radius_m": 0.02}, {"shape": "polygon", "vertices_m": [[0.35, 0.3], [0.55, 0.3], '
    '[0.55, 0.5], [0.35, 0.5]]}]}',
]
# holostep.obstacles/1 files (`holostep plan --obstacles`): a post on the way and a box beside it,
# and a concave outline with a circle of radius 0.
PLAN_OBSTACLES = [
    '{"schema": "holostep.obstacles/1", "obstacles": [{"shape": "circle", "centre_m": [0, 0.4], '
    '"radius_m": 0.02}, {"shape": "polygon", "vertices_m": [[0.35, 0.3], [0.55, 0.3], '
    '[0.55, 0.5], [0.35, 0.5]]}]}',
    '{"schema": "holostep.obstacles/1", "obstacles": [{"shape": "polygon", "vertices_m": '
    '[[-0.9, 0.2], [-0.5, 0.2], [-0.5, 0.6], [-0.7, 0.4], [-0.9, 0.6]]}, {"shape": "circle", '
    '"centre_m": [0.6, 0.9], "radius_m": 0}]}',
]
PLAN_CSV = ("id,dx_m,dy_m,gamma_deg,body_height_m,foot,steps,strategy,seed,variability\n"
            "a,0.2,0.3,45,1.75,auto,auto,auto,0,0\n"
            "b,-0.3,0.1,-120,1.8,left,4,line_of_sight,5,1\n"
            "c,0.0,-0.2,90,,right,,,,0.5\n")


def plan_seeds(holostep, work):
    """A plan request JSON per line of PLAN_REQUESTS, a request CSV and the plans of both."""
    seeds = []
    for i, text in enumerate(PLAN_REQUESTS):
        path = os.path.join(work, f"seed-request{i}.request.json")
        with open(path, "w") as f:
            f.write(text)
        seeds.append(path)
    for i, text in enumerate(PLAN_OBSTACLES):
        path = os.path.join(work, f"seed-obstacles{i}.obstacles.json")
        with open(path, "w") as f:
            f.write(text)
        seeds.append(path)
    csv = os.path.join(work, "seed-requests.csv")
    with open(csv, "w") as f:
        f.write(PLAN_CSV)
    plans = os.path.join(work, "seed-plans.plan.jsonl")
    subprocess.run([holostep, "plan", "--requests", csv, "--out", plans], check=True,
                   capture_output=True)
    # A re-targeted and chained plan: its optional "segments" (docs/formats.md) are read too.
    chained = os.path.join(work, "seed-chained.plan.jsonl")
    subprocess.run([holostep, "step", "--to", "0.3,0.6,90", "--then", "1.3:-0.4,0.5,-45",
                    "--then", "0.2,0.3,0", "--out", os.path.join(work, "seed-chained.glb"),
                    "--plan-out", chained], check=True, capture_output=True)
    return seeds + [csv, plans, chained]


def preview_seeds(holostep, work):
    """A synthetic take analysed with --motion, and the plan and animated GLB the preview shows
    beside it (the built-in mannequin)."""
    c3d = os.path.join(work, "side-step-right.c3d")
    subprocess.run([holostep, "synth", "--scenario", "side-step-right", "--out", c3d], check=True,
                   capture_output=True)
    subprocess.run([holostep, "analyze", c3d, "--out", work, "--quiet", "--motion"], check=True,
                   capture_output=True)
    plan = os.path.join(work, "preview-seed.plan.json")
    subprocess.run([holostep, "plan", "--to", "0.3,0.1,30", "--out", plan], check=True,
                   capture_output=True)
    subprocess.run([holostep, "animate", "--plan", plan, "--out", os.path.join(work, "preview-seed.glb")],
                   check=True, capture_output=True)
    with open(os.path.join(work, "not-a-folder"), "w") as f:
        f.write("the preview's --out goes under this file: nothing is written\n")
    return [os.path.join(work, "side-step-right.motion.json")]


# The status a clean seed gives with its first reader (0 unless said here).
CLEAN_STATUS = {".motion.json": 1}


# What reads each kind of seed, and whether one process can take a batch of files.
def commands_for(path, work):
    if path.endswith(".motion.json"):
        return [([None, "preview", "--plan", os.path.join(work, "preview-seed.plan.json"),
                  "--glb", os.path.join(work, "preview-seed.glb"),
                  "--take", os.path.join(work, "side-step-right.take.json"),
                  "--out", os.path.join(work, "not-a-folder", "preview"), "--take-motion"],
                 False, (1, 2))]
    if path.endswith(".request.json"):
        return [([None, "plan", "--request"], True, (0, 1))]
    if path.endswith(".obstacles.json"):  # a bad file is 2, a goal no plan reaches clear 1
        return [([None, "plan", "--to", "0,0.8,0", "--obstacles"], False, (0, 1, 2))]
    if path.endswith(".plan.jsonl"):
        return [([None, "plan", "--check-plan"], True, (0, 1))]
    if path.endswith(".csv"):
        return [([None, "plan", "--out", os.path.join(work, "plans.jsonl"), "--requests"], False,
                 (0, 1))]
    if os.path.splitext(path)[1].lower() in GLTF_EXTENSIONS:  # the glTF loader's bad input is 2
        return [([None, "character"], True, (0, 2))]
    return [([None, "inspect"], True, (0, 1)),
            ([None, "analyze", "--quiet", "--out", os.path.join(work, "out")], True, (0, 1))]


def seed_extension(path):
    for ext in (".request.json", ".obstacles.json", ".plan.jsonl", ".motion.json"):
        if path.endswith(ext):
            return ext
    return os.path.splitext(path)[1].lower()


# Plan requests every option of holostep_plan_json appears in (docs/c-api.md).
PLAN_REQUEST_SEEDS = [
    b'{"to": [0.3, 0.2, 90]}',
    b'{"to": [-0.25, 0.1, -135], "foot": "right", "strategy": "line_of_sight", '
    b'"body_height_m": 1.62}',
    b'{"to": [0, 0.4, 180], "steps": 5, "seed": 42, "variability": 0.8, "placement": "rule"}',
    b'{"to_world": [1.2, 3.1, 30], "from": {"pelvis": [1, 3, 0], "left": [0.88, 3, 0], '
    b'"right": [1.12, 3, 0]}, "subject": "population", "foot": "auto", "steps": "auto"}',
    b'{"to": [0.1, -0.3, 45], "strategy": "shortest_path", "seed": 18446744073709551615}',
    b'{"to": [0, 0.8, 0], "obstacles": [{"shape": "circle", "centre_m": [0, 0.4], '
    b'"radius_m": 0.02}, {"shape": "polygon", "vertices_m": [[0.35, 0.3], [0.55, 0.3], '
    b'[0.55, 0.5], [0.35, 0.5]]}]}',
]


def fuzz_plan_requests(driver, cases, rng, batch_size, keep):
    """Mutated requests through holostep_plan_json: a status or a plan, never a crash."""
    work = tempfile.mkdtemp(prefix="holostep-fuzz-plan-")
    failures, done = 0, 0
    outcomes = {}
    while done < cases:
        batch = []
        for i in range(min(batch_size, cases - done)):
            data = rng.choice(PLAN_REQUEST_SEEDS)
            for _ in range(rng.randint(1, 3)):
                data, _kind = mutate_text(data, rng)
            path = os.path.join(work, f"request{done + i:06d}.json")
            with open(path, "wb") as f:
                f.write(data)
            batch.append(path)
        done += len(batch)
        bad, rc, err, out = run([driver] + batch, with_stdout=True)
        for line in out.splitlines():  # "FILE: ok, N bytes" or "FILE: <status name>"
            status = line.rsplit(": ", 1)[-1].split(",")[0]
            outcomes[status] = outcomes.get(status, 0) + 1
        if bad:
            found = 0
            for f in batch:
                b1, rc1, err1 = run([driver, f])[:3]
                if b1:
                    found += 1
                    print(f"FAIL rc={rc1} {f}\n{err1[-2000:]}", flush=True)
                    if keep:
                        os.makedirs(keep, exist_ok=True)
                        shutil.copy(f, keep)
            failures += max(found, 1)
        for f in batch:
            os.remove(f)
    shutil.rmtree(work, ignore_errors=True)
    print(f"{done} mutated plan requests "
          f"({', '.join(f'{k} {v}' for k, v in sorted(outcomes.items()))}): {failures} failures")
    return 1 if failures else 0


def run(cmd, ok=(0, 1), with_stdout=False):
    p = subprocess.run(cmd, capture_output=True, timeout=600)
    err = p.stderr.decode(errors="replace")
    bad = p.returncode not in ok or "Sanitizer" in err or "runtime error" in err
    if with_stdout:
        return bad, p.returncode, err, p.stdout.decode(errors="replace")
    return bad, p.returncode, err


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin", help="the holostep CLI (capture readers)")
    ap.add_argument("--plan-json", help="plan request mode: the holostep_plan_json driver")
    ap.add_argument("--seeds", nargs="+", default=[])
    ap.add_argument("--data", default=None, help="shared data directory: adds its small takes")
    ap.add_argument("--synthetic", action="store_true", help="add seeds made here")
    ap.add_argument("--cases", type=int, default=2000)
    ap.add_argument("--batch", type=int, default=100)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--keep", default=None, help="directory for the files that failed")
    ap.add_argument("--plans", action="store_true",
                    help="add plan, plan request and request CSV seeds made here")
    ap.add_argument("--preview", action="store_true",
                    help="add the web preview's take-motion seed made here")
    ap.add_argument("--model-cases", type=int, default=300,
                    help="mutated holostep.model/1 files run through `holostep predict`")
    args = ap.parse_args(argv)
    rng = random.Random(args.seed)
    if args.plan_json:
        return fuzz_plan_requests(args.plan_json, args.cases, rng, args.batch, args.keep)
    if not args.bin:
        ap.error("--bin is required (or --plan-json)")
    work = tempfile.mkdtemp(prefix="holostep-fuzz-")
    paths = list(args.seeds)
    if args.data is not None:
        wanted = [os.path.join(args.data, rel) for rel in DATA_SEEDS]
        missing = [p for p in wanted if not os.path.isfile(p)]
        if missing:
            required = os.environ.get("HOLOSTEP_REQUIRE_SHARED_DATA") == "1"
            print(f"shared data missing: {', '.join(missing)}" +
                  ("" if required else " (skipped; HOLOSTEP_REQUIRE_SHARED_DATA=1 makes it fail)"),
                  file=sys.stderr)
            if required or not args.synthetic:
                shutil.rmtree(work, ignore_errors=True)
                return 1 if required else 77
        else:
            paths += wanted
    if args.synthetic:
        paths += synthetic_seeds(args.bin, work)
    if args.plans:
        paths += plan_seeds(args.bin, work)
    if args.preview:
        paths += preview_seeds(args.bin, work)
    if not paths:
        ap.error("no seeds: give --seeds, --data, --synthetic, --plans or --preview")
    seeds = [(p, open(p, "rb").read()) for p in paths]
    for p, data in seeds:  # every seed itself must read cleanly (by its first reader)
        for template, _, accepted in commands_for(p, work)[:1]:
            bad, rc, err = run([args.bin] + template[1:] + [p], accepted)
            if bad or rc != CLEAN_STATUS.get(seed_extension(p), 0):
                print(f"seed {p} does not read (rc {rc}):\n{err[-2000:]}")
                shutil.rmtree(work, ignore_errors=True)
                return 1
    failures = 0
    kinds = {}
    done = 0
    while done < args.cases:
        batch = {}  # seed kind -> mutated files
        for i in range(min(args.batch, args.cases - done)):
            path, data = rng.choice(seeds)
            ext = seed_extension(path)
            mutate = (mutate_binary if ext == ".c3d" else
                      mutate_glb if ext in (".glb", ".vrm") else mutate_text)
            mutated, kind = mutate(data, rng)
            kinds[kind] = kinds.get(kind, 0) + 1
            out = os.path.join(work, f"case{done + i:06d}{ext}")
            with open(out, "wb") as f:
                f.write(mutated)
            batch.setdefault(ext, []).append(out)
        done += sum(len(b) for b in batch.values())
        for ext, files in batch.items():
            for template, batched, accepted in commands_for(files[0], work):
                groups = [files] if batched else [[f] for f in files]
                for group in groups:
                    cmd = [args.bin] + template[1:] + group
                    bad, rc, err = run(cmd, accepted)
                    if not bad:
                        continue
                    # Find the culprit one file at a time. A batch that fails while no file
                    # alone does still counts: the failure is real even if it needs the batch.
                    found = 0
                    for f in group:
                        one = [args.bin] + template[1:] + [f]
                        b1, rc1, err1 = run(one, accepted)
                        if b1:
                            found += 1
                            print(f"FAIL rc={rc1} {' '.join(one[1:3])} {f}\n{err1[-2000:]}",
                                  flush=True)
                            if args.keep:
                                os.makedirs(args.keep, exist_ok=True)
                                shutil.copy(f, args.keep)
                    failures += max(found, 1)
                    if found == 0:
                        print(f"FAIL rc={rc} {' '.join(cmd[1:3])} on a batch of {len(group)}, "
                              f"no file alone:\n{err[-2000:]}", flush=True)
            for f in files:
                os.remove(f)
        print(f"{done}/{args.cases} cases, {failures} failures", file=sys.stderr, flush=True)
    if args.model_cases > 0:
        model_failures, model_kinds = fuzz_models(args, rng, work)
        failures += model_failures
        kinds.update(model_kinds)
        done += args.model_cases
    shutil.rmtree(work, ignore_errors=True)
    print(f"{done} cases ({', '.join(f'{k} {v}' for k, v in sorted(kinds.items()))}): "
          f"{failures} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
