#!/usr/bin/python3
"""`holostep demo` (docs/demo.md): the folder of README command 1, checked from the files.

  check_demo.py --case C --holostep BIN --work DIR [--data SHARED] [--source ROOT]

  default     runs `holostep demo --out DIR/default` and checks the folder against what it
              printed and against independent readings of every file (below).
  browser     opens DIR/default/preview (written by `default`) in Debian's chromium through the
              tests/viewer harness: a replanned synthetic take and a planned goal, each with no
              console error or failed request, its footprint and stance markers, its panel values
              and the feet where a numpy sampling of the glTF puts them.
  bad-input   a capture that cannot be analysed, a character that cannot be driven, an --out that
              is not an earlier demo: exit status and message naming the file, and nothing
              written (no folder, no hidden partial sibling); a rerun replaces an earlier demo.
  user-take   `holostep demo --take <a holostep synth capture> --character RiggedFigure.glb`
              (../shared/data; skip 77, or fail when HOLOSTEP_REQUIRE_SHARED_DATA=1), with the
              same checks plus the Khronos validator on its animations.

Checks of a demo folder:
  * every path it printed exists, and every file of the folder (outside preview/) was printed
    or is a figure demo.json lists, whose count it printed; the "wrote" line's counts are the
    folder's;
  * the goals cover several distances, |gamma| up to 180, both starting feet and both strategies
    among the plans, and every forced foot / strategy is honoured or its override reported;
  * every plan is holostep.plan/1 (step_count = footprints; `holostep plan --check-plan` reads
    them all) and is, byte for byte, what `holostep plan --request` (goals) or `holostep plan
    --like` (takes) prints for the item's request; every animation is, byte for byte, what
    `holostep animate` writes for its plan on the same character;
  * every animation measured with an independent GLB reader (tests/gltf/glb_numpy.py) against its
    plan: keys at every lift and land time and spanning the plan; each foot's ankle (and toe)
    still within 0.1 mm through each of its stance windows, and moved (> 1 mm or > 0.5 deg)
    across each of its planned swings, so the file's foot moves are exactly the plan's
    footprints; with a toe joint, each landing on its footprint's reference point and heading;
  * each analysed synthetic take finds its capture's true starting foot, step count and stance
    count (the generator's truth file);
  * every figure parses as SVG (xml.etree) and rasterises (rsvg-convert); a take's figure draws
    one footprint per stance; the QDA figure has its eight panels;
  * the preview folder lists every repositioning, takes first, and its assets are the folder's
    files byte for byte.
"""
import argparse
import json
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
SOURCE = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(SOURCE, "tests", "gltf"))
sys.path.insert(0, os.path.join(SOURCE, "tests", "viewer"))
from glb_numpy import Glb  # noqa: E402

SKIP = 77
PIN_M = 1e-4
PIN_DEG = 0.01
MOVED_M = 1e-3
MOVED_DEG = 0.5
KEY_S = 1e-4
NS = "{http://www.w3.org/2000/svg}"
PATH_RE = re.compile(r"(?<![\w/.])((?:plans|animations|takes|figures)/[\w.\-/]+"
                     r"\.(?:json|glb|csv|c3d|svg))")

failures = []


def check(ok, message):
    if not ok:
        failures.append(message)
    return ok


def required():
    return os.environ.get("HOLOSTEP_REQUIRE_SHARED_DATA") == "1"


def run(cmd, expect=0, **kw):
    proc = subprocess.run(cmd, capture_output=True, **kw)
    if expect is not None and proc.returncode != expect:
        sys.stdout.write(proc.stdout.decode(errors="replace"))
        sys.stdout.write(proc.stderr.decode(errors="replace"))
        raise SystemExit(f"FAIL: {' '.join(cmd)} exited {proc.returncode}, expected {expect}")
    return proc


def folder_files(folder):
    out = set()
    for root, _, files in os.walk(folder):
        for f in files:
            out.add(os.path.relpath(os.path.join(root, f), folder))
    return out


def read_bytes(path):
    with open(path, "rb") as f:
        return f.read()


def run_demo(holostep, out, extra=()):
    proc = run([holostep, "demo", "--out", out, *extra])
    stdout = proc.stdout.decode()
    with open(out + ".stdout.txt", "w") as f:
        f.write(stdout)
    return stdout


# ---- the folder against what it printed -------------------------------------------------------

def check_listing(folder, stdout, manifest):
    printed = set(PATH_RE.findall(stdout))
    files = {f for f in folder_files(folder) if not f.startswith("preview" + os.sep)}
    for p in sorted(printed):
        check(p in files, f"printed {p} is not in the folder")
    figures = set(manifest["figures"])
    unlisted = files - printed - figures - {"demo.json"}
    check(not unlisted, f"files neither printed nor listed: {sorted(unlisted)}")
    m = re.search(r"^figures: (\d+) SVG files", stdout, re.M)
    on_disk = {f for f in files if f.startswith("figures" + os.sep)}
    check(m and int(m.group(1)) == len(on_disk) == len(figures),
          f"figures printed {m and m.group(1)}, on disk {len(on_disk)}, listed {len(figures)}")
    w = re.search(r"^wrote .*: demo\.json, (\d+) plans \(plans/\), (\d+) animations \(animations/\), "
                  r"(\d+) analysed takes \(takes/\), (\d+) figures", stdout, re.M)
    if check(w is not None, "no 'wrote' summary line"):
        n_plans, n_glb, n_takes, n_fig = map(int, w.groups())
        count = lambda d, ext: len([f for f in files if f.startswith(d + os.sep) and f.endswith(ext)])
        check(n_plans == count("plans", ".plan.json") == len(manifest["items"]), "plan count")
        check(n_glb == count("animations", ".glb") == len(manifest["items"]), "animation count")
        check(n_takes == count("takes", ".take.json"), "take count")
        check(n_fig == len(figures), "figure count")
    lines = re.findall(r"^\[\s*(\d+)/(\d+)\] (\S+): ", stdout, re.M)
    check([int(a) for a, _, _ in lines] == list(range(1, len(manifest["items"]) + 1)) and
          all(int(b) == len(manifest["items"]) for _, b, _ in lines),
          f"progress lines {lines[:3]}... do not count 1..{len(manifest['items'])}")
    check([n for _, _, n in lines] == [i["name"] for i in manifest["items"]],
          "progress lines name the items in demo.json's order")
    check("http.server" in stdout and "--directory" in stdout and "http://127.0.0.1:" in stdout,
          "no instructions to open the preview")
    print(f"listing: {len(printed)} paths printed, {len(files)} files, {len(figures)} figures")


def check_coverage(items):
    goals = [i for i in items if i["source"] == "goal"]
    dist = {round(math.hypot(*i["goal_bh"][:2]), 3) for i in goals}
    check(len(dist) >= 3, f"goal distances {sorted(dist)}")
    check(max(abs(i["goal_bh"][2]) for i in goals) == 180.0, "no goal turns 180 degrees")
    feet = {i["summary"]["starting_foot"] for i in items}
    strategies = {i["summary"]["strategy"] for i in items}
    check(feet == {"left", "right"}, f"starting feet {feet}")
    check({"line_of_sight", "shortest_path"} <= strategies, f"strategies {strategies}")
    for i in goals:
        r, s = i["request"], i["summary"]
        notes = {o["what"] for o in s["overrides"]}
        if r["foot"] != "auto":
            check(s["starting_foot"] == r["foot"] or "starting_foot_changed" in notes,
                  f"{i['name']}: foot {r['foot']} asked, {s['starting_foot']} planned, no override")
        if r["strategy"] != "auto":
            check(s["strategy"] == r["strategy"] or "strategy_changed" in notes,
                  f"{i['name']}: strategy {r['strategy']} asked, {s['strategy']} planned")
    print(f"coverage: distances {sorted(dist)} bh, feet {sorted(feet)}, strategies "
          f"{sorted(strategies)}")


def check_plans(folder, items, holostep, character):
    paths = [os.path.join(folder, i["plan"]) for i in items]
    out = run([holostep, "plan", "--check-plan", *paths]).stdout.decode()
    check(f"{len(paths)} plans read, 0 refused" in out, f"--check-plan: {out.strip()}")
    with tempfile.TemporaryDirectory() as tmp:
        for i, path in zip(items, paths):
            text = read_bytes(path)
            plan = json.loads(text)
            check(plan["schema"] == "holostep.plan/1", f"{path}: schema {plan.get('schema')}")
            check(plan["step_count"] == len(plan["footprints"]) == i["summary"]["step_count"],
                  f"{path}: step_count {plan['step_count']}, {len(plan['footprints'])} footprints")
            if i["source"] == "goal":
                req = os.path.join(tmp, "request.json")
                with open(req, "w") as f:
                    json.dump(i["request"], f)
                again = run([holostep, "plan", "--request", req]).stdout
            else:
                again = run([holostep, "plan", "--like", os.path.join(folder, i["take"])]).stdout
            check(again == text, f"{i['name']}: the plan differs from holostep plan's")
            glb = os.path.join(tmp, "again.glb")
            run([holostep, "animate", "--plan", path, "--out", glb, "--fps", "60"] +
                (["--character", character] if character else []))
            check(read_bytes(glb) == read_bytes(os.path.join(folder, i["glb"])),
                  f"{i['name']}: the animation differs from holostep animate's")
    print(f"plans: {len(paths)} read back; each the bytes of holostep plan and holostep animate")


def node_index(glb, name):
    for k, n in enumerate(glb.nodes):
        if n.get("name") == name:
            return k
    raise AssertionError(f"no node named {name!r}")


def angle_deg(a, b):
    ra = a[:3, :3] / np.linalg.norm(a[:3, :3], axis=0)
    rb = b[:3, :3] / np.linalg.norm(b[:3, :3], axis=0)
    c = (np.trace(ra.T @ rb) - 1.0) / 2.0
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


def check_animation(folder, item, rig):
    plan = json.load(open(os.path.join(folder, item["plan"])))
    glb = Glb(os.path.join(folder, item["glb"]))
    anim = glb.animation("holostep")
    keys = anim.key_times
    name = item["name"]
    check(abs(keys[0]) < 1e-6 and abs(keys[-1] - plan["duration_s"]) < KEY_S,
          f"{name}: keys span {keys[0]}..{keys[-1]}, plan 0..{plan['duration_s']}")
    for fp in plan["footprints"]:
        for t in (fp["lift_s"], fp["land_s"]):
            check(np.min(np.abs(keys - t)) <= KEY_S, f"{name}: no key at {t}")
    worst = 0.0
    for foot in ("left", "right"):
        nodes = [node_index(glb, rig[foot]["ankle"])]
        if rig[foot]["toe"]:
            nodes.append(node_index(glb, rig[foot]["toe"]))
        prints = sorted([f for f in plan["footprints"] if f["foot"] == foot],
                        key=lambda f: f["lift_s"])
        begin = 0.0
        windows = []
        for f in prints:
            windows.append((begin, f["lift_s"]))
            begin = f["land_s"]
        windows.append((begin, plan["duration_s"]))
        for a, b in windows:
            w0 = anim.world_at(a)
            for t in [k for k in keys if a - 1e-6 <= k <= b + 1e-6]:
                w = anim.world_at(float(t))
                for n in nodes:
                    d = np.linalg.norm(w[n][:3, 3] - w0[n][:3, 3])
                    worst = max(worst, d)
                    check(d <= PIN_M and angle_deg(w[n], w0[n]) <= PIN_DEG,
                          f"{name}: {foot} node {n} moves {d * 1e3:.3f} mm in stance {a:.3f}..{b:.3f}")
        for f in prints:
            lift, land = anim.world_at(f["lift_s"]), anim.world_at(f["land_s"])
            n = nodes[0]
            moved = np.linalg.norm(land[n][:3, 3] - lift[n][:3, 3])
            check(moved > MOVED_M or angle_deg(land[n], lift[n]) > MOVED_DEG,
                  f"{name}: the {foot} foot does not move over its planned step at {f['lift_s']}")
            if len(nodes) == 2:
                mid = 0.5 * (land[nodes[0]][:3, 3] + land[nodes[1]][:3, 3])
                want = np.array([-f["x_m"], f["y_m"]])  # plan (x, y) -> glTF (-X, Z)
                err = np.linalg.norm(np.array([mid[0], mid[2]]) - want)
                d = land[nodes[1]][:3, 3] - land[nodes[0]][:3, 3]
                yaw = math.atan2(d[0], d[2])  # plan heading h points along glTF (sin h, cos h)
                dyaw = math.degrees(abs(math.remainder(yaw - math.radians(f["heading_deg"]),
                                                       2 * math.pi)))
                check(err <= PIN_M and dyaw <= 0.01,
                      f"{name}: {foot} lands {err * 1e3:.3f} mm / {dyaw:.3f} deg off its footprint")
    return worst


def check_takes(folder, items):
    for i in [i for i in items if i["source"] == "take"]:
        take = json.load(open(os.path.join(folder, i["take"])))
        check(take["schema"] == "holostep.take/1", f"{i['take']}: schema")
        if i.get("truth"):
            truth = json.load(open(os.path.join(folder, i["truth"])))
            got = (take["starting_foot"], take["step_count"], len(take["stances"]))
            want = (truth["starting_foot"], truth["step_count"], truth["stance_count"])
            check(got == want, f"{i['take']}: analysed {got}, truth {want}")
        csv = open(os.path.join(folder, i["criteria"])).read().splitlines()
        check(csv[0].startswith("frame,time_s,v_left"), f"{i['criteria']}: header {csv[0]}")


def check_figures(folder, manifest):
    rsvg = shutil.which("rsvg-convert")
    check(rsvg is not None or os.environ.get("HOLOSTEP_REQUIRE_SHARED_DATA") != "1",
          "rsvg-convert (librsvg2-bin, scripts/install-deps.sh) is missing")
    stances = {}
    for i in manifest["items"]:
        if i["source"] == "take":
            stem = os.path.basename(i["take"])[: -len(".take.json")]
            stances[stem] = len(json.load(open(os.path.join(folder, i["take"])))["stances"])
    for rel in manifest["figures"]:
        path = os.path.join(folder, rel)
        root = ET.parse(path).getroot()
        check(root.tag == NS + "svg", f"{rel}: root {root.tag}")
        if rsvg:
            # rsvg-convert writes only regular files (not /dev/null): a PNG in a temp folder.
            with tempfile.TemporaryDirectory() as tmp:
                png = os.path.join(tmp, "figure.png")
                r = subprocess.run([rsvg, path, "-o", png], capture_output=True)
                check(r.returncode == 0, f"{rel}: rsvg-convert: {r.stderr.decode()[:200]}")
                if r.returncode == 0:
                    with open(png, "rb") as f:
                        check(f.read(8) == b"\x89PNG\r\n\x1a\n", f"{rel}: rsvg-convert wrote no PNG")
        if rel.startswith("figures/takes/"):
            stem = os.path.basename(rel)[:-4]
            drawn = len([e for e in root.iter() if "data-x-m" in e.attrib])
            check(drawn == stances.get(stem), f"{rel}: {drawn} footprints, take has {stances.get(stem)}")
        if rel.endswith("starting_foot_qda.svg"):
            panels = len([e for e in root.iter() if "data-qda" in e.attrib])
            check(panels == 8, f"{rel}: {panels} QDA panels")
    check(len([f for f in manifest["figures"] if f.startswith("figures/takes/")]) == len(stances),
          "one take figure per analysed take")
    print(f"figures: {len(manifest['figures'])} SVG parse" + (" and rasterise" if rsvg else ""))


def check_preview(folder, manifest):
    pv = json.load(open(os.path.join(folder, "preview", "preview.json")))
    names = [p["name"] for p in pv["items"]]
    check(names == [i["name"] for i in manifest["items"]], f"preview items {names}")
    sources = [i["source"] for i in manifest["items"]]
    check(sources == sorted(sources, key=lambda s: s != "take"), "takes first in the preview")
    for p, i in zip(pv["items"], manifest["items"]):
        for key in ("plan", "glb", "take"):
            if i[key] is None:
                check(p[key] is None, f"preview {p['name']}: {key} {p[key]}, expected none")
                continue
            check(read_bytes(os.path.join(folder, "preview", p[key])) ==
                  read_bytes(os.path.join(folder, i[key])), f"preview {p['name']}: {key} differs")
    listed = open(os.path.join(folder, "preview", "files.txt")).read().split() \
        if os.path.exists(os.path.join(folder, "preview", "files.txt")) else []
    check(os.path.isfile(os.path.join(folder, "preview", "index.html")), "no preview/index.html")
    for f in listed:
        check(os.path.isfile(os.path.join(folder, "preview", f)), f"preview lacks {f}")
    print(f"preview: {len(names)} items, assets identical to the folder's files")


def check_folder(folder, stdout, holostep, character=None):
    manifest = json.load(open(os.path.join(folder, "demo.json")))
    check(manifest["schema"] == "holostep.demo/1", f"schema {manifest.get('schema')}")
    items = manifest["items"]
    check_listing(folder, stdout, manifest)
    check_coverage(items)
    check_plans(folder, items, holostep, character)
    worst = max(check_animation(folder, i, manifest["rig"]) for i in items)
    print(f"animations: {len(items)} measured against their plans; stance feet within "
          f"{worst * 1e3:.4f} mm")
    check_takes(folder, items)
    check_figures(folder, manifest)
    check_preview(folder, manifest)
    return manifest


def validate_glbs(folder):
    """The Khronos validator (tests/gltf/node); 77 when it is not installed."""
    r = subprocess.run(["node", os.path.join(SOURCE, "tests", "gltf", "node", "validate.js"),
                        os.path.join(folder, "animations")], capture_output=True, text=True)
    if r.returncode == SKIP:
        print(f"validator: {r.stderr.strip()}")
        return
    last = r.stdout.strip().splitlines()[-1] if r.stdout.strip() else r.stderr
    check(r.returncode == 0, f"validator: {last}\n{r.stdout[-2000:]}")
    print(f"validator: {last}")


# ---- cases ------------------------------------------------------------------------------------

def case_default(args):
    out = os.path.join(args.work, "default")
    shutil.rmtree(out, ignore_errors=True)
    stdout = run_demo(args.holostep, out)
    manifest = check_folder(out, stdout, args.holostep)
    takes = [i for i in manifest["items"] if i["source"] == "take"]
    check(len(takes) >= 1 and all(i.get("truth") for i in takes),
          "the default demo analyses HoloStep's synthetic captures")
    check(manifest["character"] == "the built-in mannequin", manifest["character"])


def case_browser(args):
    import viewer_harness as vh
    from glb_tools import joint_world_positions
    folder = os.path.join(args.work, "default")
    if not os.path.isfile(os.path.join(folder, "demo.json")):
        raise SystemExit(f"FAIL: {folder} is missing (Demo.WriteDefaultFolder makes it)")
    vh.need_browser(os.path.join(folder, "preview"))
    manifest = json.load(open(os.path.join(folder, "demo.json")))
    items = manifest["items"]
    take_k = next(k for k, i in enumerate(items) if i["source"] == "take")
    goal_k = next(k for k, i in enumerate(items) if i["source"] == "goal" and
                  abs(i["goal_bh"][2]) == 180.0)
    rig = manifest["rig"]
    names = (rig["left"]["ankle"], rig["right"]["ankle"])
    for k in (take_k, goal_k):
        item = items[k]
        plan = json.load(open(os.path.join(folder, item["plan"])))
        times = [0.0] + [fp["land_s"] + 0.04 for fp in plan["footprints"]]
        shot = os.path.join(args.work, f"demo_preview_item{k}.png")
        result = vh.drive(os.path.join(folder, "preview"), shot, times,
                          query=f"?item={k}&autoplay=0")
        check(result["ready"], f"item {k}: not ready: {result['title']!r} {result.get('error_box')!r}")
        if not result["ready"]:
            continue
        check(result["errors"] == [], f"item {k}: console errors {result['errors']}")
        check(result["failed_requests"] == [], f"item {k}: failed requests {result['failed_requests']}")
        h = result["holostep"]
        check(h["item"] == item["name"], f"item {k}: shows {h['item']}, expected {item['name']}")
        check(h["footprints"] == len(plan["footprints"]), f"item {k}: {h['footprints']} markers")
        check(h["step_count"] == plan["step_count"] and h["starting_foot"] == plan["starting_foot"],
              f"item {k}: panel {h['step_count']} {h['starting_foot']}")
        if item["take"]:
            take = json.load(open(os.path.join(folder, item["take"])))
            check(h["stances"] == len(take["stances"]), f"item {k}: {h['stances']} stance markers")
        else:
            check(h["stances"] == 0, f"item {k}: {h['stances']} stance markers without a take")
        ref = joint_world_positions(os.path.join(folder, item["glb"]), names,
                                    [f["t"] for f in result["feet"]])
        worst = max(max(np.abs(np.array(f["left"]) - l).max(), np.abs(np.array(f["right"]) - r).max())
                    for f, (l, r) in zip(result["feet"], ref))
        check(worst < 1e-4, f"item {k}: feet {worst:.2e} m from the numpy glTF sampling")
        print(f"browser: item {k} {item['name']}: {h['footprints']} footprints, {h['stances']} "
              f"stances, feet within {worst:.1e} m; screenshot {shot}")


def expect_nothing_written(out, proc, code, needle):
    err = proc.stderr.decode()
    check(proc.returncode == code, f"exit {proc.returncode}, expected {code}: {err.strip()}")
    check(needle in err, f"the error does not name {needle!r}: {err.strip()}")
    check(not os.path.exists(out), f"{out} was written")
    parent = os.path.dirname(out)
    hidden = [f for f in os.listdir(parent) if f.startswith("." + os.path.basename(out) + ".")]
    check(not hidden, f"left behind: {hidden}")
    print(f"refused ({proc.returncode}): {err.strip().splitlines()[-1]}")


def case_bad_input(args):
    work = os.path.join(args.work, "bad")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    out = os.path.join(work, "demo")
    # A capture that cannot be analysed: a C3D cut to its header.
    good = os.path.join(work, "good.c3d")
    run([args.holostep, "synth", "--out", good])
    broken = os.path.join(work, "broken.c3d")
    with open(broken, "wb") as f:
        f.write(read_bytes(good)[:700])
    proc = run([args.holostep, "demo", "--take", broken, "--out", out], expect=None)
    expect_nothing_written(out, proc, 2, broken)
    # A capture that reads but holds nothing to analyse: every marker is a still point.
    still = os.path.join(work, "still.trc")
    rows = ["PathFileType\t4\t(X/Y/Z)\tstill.trc",
            "DataRate\tCameraRate\tNumFrames\tNumMarkers\tUnits\tOrigDataRate\tOrigDataStartFrame"
            "\tOrigNumFrames", "100\t100\t50\t2\tmm\t100\t1\t50",
            "Frame#\tTime\tA\t\t\tB", "\t\tX1\tY1\tZ1\tX2\tY2\tZ2", ""]
    rows += [f"{k + 1}\t{k / 100:.2f}\t0\t0\t0\t100\t0\t0" for k in range(50)]
    with open(still, "w") as f:
        f.write("\n".join(rows) + "\n")
    proc = run([args.holostep, "demo", "--take", good, "--take", still, "--out", out], expect=None)
    expect_nothing_written(out, proc, 2, still)
    # A character that cannot be driven: a glTF with a mesh node and no skin.
    rig = os.path.join(work, "no_skin.gltf")
    with open(rig, "w") as f:
        json.dump({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
                   "nodes": [{"name": "box"}]}, f)
    proc = run([args.holostep, "demo", "--character", rig, "--out", out], expect=None)
    expect_nothing_written(out, proc, 2, rig)
    # An --out that holds someone's files: refused, untouched.
    mine = os.path.join(work, "mine")
    os.makedirs(mine)
    with open(os.path.join(mine, "notes.txt"), "w") as f:
        f.write("keep me\n")
    proc = run([args.holostep, "demo", "--out", mine], expect=None)
    check(proc.returncode == 1 and "refusing to replace" in proc.stderr.decode(),
          f"--out over a foreign folder: {proc.returncode} {proc.stderr.decode().strip()}")
    check(os.listdir(mine) == ["notes.txt"], f"{mine} changed: {os.listdir(mine)}")
    # An earlier demo is replaced whole.
    run([args.holostep, "demo", "--out", out])
    stale = os.path.join(out, "plans", "stale.plan.json")
    with open(stale, "w") as f:
        f.write("{}\n")
    run([args.holostep, "demo", "--out", out])
    check(not os.path.exists(stale) and os.path.isfile(os.path.join(out, "demo.json")),
          "a rerun did not replace the earlier demo")
    print("an earlier demo folder is replaced whole")


def case_user_take(args):
    rig = os.path.join(args.data, "gltf-rigged-figure", "RiggedFigure.glb")
    if not os.path.isfile(rig):
        if required():
            raise SystemExit(f"FAIL: {rig} is missing (HOLOSTEP_REQUIRE_SHARED_DATA=1)")
        print(f"SKIP: {rig} is missing; place ../shared/data beside the project")
        sys.exit(SKIP)
    work = os.path.join(args.work, "user")
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    capture = os.path.join(work, "quarter-turn.c3d")
    truth_path = os.path.join(work, "quarter-turn.truth.json")
    run([args.holostep, "synth", "--target", "0.3,0.4,-90", "--first-foot", "right", "--moves",
         "3", "--noise-mm", "0.5", "--out", capture, "--truth", truth_path])
    out = os.path.join(work, "demo")
    stdout = run_demo(args.holostep, out, ["--take", capture, "--character", rig])
    manifest = check_folder(out, stdout, args.holostep, character=rig)
    takes = [i for i in manifest["items"] if i["source"] == "take"]
    check(len(takes) == 1 and takes[0]["capture"] == capture, f"take items {takes}")
    take = json.load(open(os.path.join(out, takes[0]["take"])))
    truth = json.load(open(truth_path))
    check((take["starting_foot"], take["step_count"]) == (truth["starting_foot"], truth["step_count"]),
          f"analysed {take['starting_foot']} {take['step_count']}, truth "
          f"{truth['starting_foot']} {truth['step_count']}")
    check(manifest["character"] == rig, manifest["character"])
    validate_glbs(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--case", required=True, choices=["default", "browser", "bad-input", "user-take"])
    ap.add_argument("--holostep", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--data", default=os.path.join(SOURCE, "..", "shared", "data"))
    args = ap.parse_args()
    os.makedirs(args.work, exist_ok=True)
    {"default": case_default, "browser": case_browser, "bad-input": case_bad_input,
     "user-take": case_user_take}[args.case](args)
    for f in failures:
        print(f"FAIL: {f}")
    if failures:
        sys.exit(1)
    print("PASS")


if __name__ == "__main__":
    main()
