"""The preview in a real browser: `holostep preview` writes a folder, http.server serves it on
127.0.0.1, Debian's chromium (headless, SwiftShader WebGL) opens it through playwright-core, and
the numbers the page reports are compared with independent references:

  planned   a hand-written plan, the stepping figure made for it (make_stepping_figure.py) and a
            take made by HoloStep (synth + analyze): no console error and no failed request, one
            marker per footprint and per stance, the panel values, the feet equal to a glTF
            sampling in numpy (glb_tools.py) at every scrubbed time, each foot on its footprint
            after it lands, every overlay colour on screen (two obstacles beside the plan
            among them), the character lit, a screenshot.
  epfl      the same page over a real capture (EPFL subject 12, take 101, analysed at run time,
            never stored) and a third-party rig (RiggedFigure, joints leg_joint_*_3, Z-up root).
  bad-page  a written folder whose files are then swapped for wrong ones: the page names the
            file and the reason in a visible message and in document.title.

usage: preview_browser_test.py --case C --holostep BIN --viewer DIR --data SHARED --out DIR
"""
import argparse
import json
import math
import os
import shutil
import sys
import tempfile

import numpy as np

import viewer_harness as vh
from glb_tools import joint_world_positions, read_glb, write_glb

FIXTURES = os.path.join(vh.HERE, "fixtures")
# The page draws in float32 (three.js matrices): agreement with the float64 reference is
# expected to ~1e-6 m; 1e-4 m leaves room for the 30 Hz keys' interpolation order.
FEET_TOLERANCE_M = 1e-4
ANKLE_BEHIND_POINT_M = 0.065   # make_stepping_figure.py: BALL_FORWARD_M / 2


def check_clean(result):
    assert result["ready"], f"page not ready: title {result['title']!r}, box {result.get('error_box')!r}"
    assert not result["title"].startswith("error"), result["title"]
    assert result["errors"] == [], f"console errors / exceptions: {result['errors']}"
    assert result["failed_requests"] == [], f"failed requests: {result['failed_requests']}"


def check_feet(result, glb, names):
    h = result["holostep"]
    assert h["foot_joints"] == {"left": names[0], "right": names[1]}, h["foot_joints"]
    times = [f["t"] for f in result["feet"]]
    reference = joint_world_positions(glb, names, times)
    worst = 0.0
    for f, (left, right) in zip(result["feet"], reference):
        worst = max(worst, np.abs(np.array(f["left"]) - left).max(),
                    np.abs(np.array(f["right"]) - right).max())
    assert worst < FEET_TOLERANCE_M, f"feet differ from the glTF reference by {worst:.2e} m"
    print(f"feet at {len(times)} times match the numpy glTF sampling within {worst:.1e} m")
    return worst


def check_pixels(result, expect_take, expect_obstacles=False):
    px = result["pixels"]
    counts = px["counts"]
    print(f"pixels at t={px['time_s']:.2f} s: {counts}, character {px['character_pixels']} px, "
          f"mean luma {px['character_mean_luma']:.0f}")
    wanted = {"planned_left": 100, "planned_right": 100, "target": 30, "start": 30}
    if expect_take:
        wanted.update(captured_left=30, captured_right=30)
    if expect_obstacles:
        wanted.update(obstacle=100)
    for k, least in wanted.items():
        assert counts[k] >= least, f"{k}: {counts[k]} pixels of its colour, expected >= {least}"
    assert px["character_pixels"] >= 1500, f"character covers {px['character_pixels']} px"
    # Lit, not black (a metallic default material renders near 0).
    assert px["character_mean_luma"] >= 60, f"character mean luma {px['character_mean_luma']:.0f}"


def case_planned(args, work):
    plan_path = os.path.join(FIXTURES, "turn135_left_5_steps.plan.json")
    plan = json.load(open(plan_path))
    glb = vh.figure_for(plan_path, work)
    take_path = vh.synthetic_take(args.holostep, "turn135-left50", work)
    take = json.load(open(take_path))
    folder = os.path.join(work, "preview")
    # Two obstacles beside the plan's footprints (the page draws them, holostep.obstacles/1).
    obstacles_path = os.path.join(work, "beside.obstacles.json")
    json.dump({"schema": "holostep.obstacles/1", "obstacles": [
        {"shape": "circle", "centre_m": [0.45, 0.35], "radius_m": 0.12},
        {"shape": "polygon", "vertices_m": [[-1.1, 0.3], [-0.8, 0.3], [-0.8, 0.6], [-1.1, 0.6]]}]},
        open(obstacles_path, "w"))
    vh.run([args.holostep, "preview", "--plan", plan_path, "--glb", glb, "--take", take_path,
            "--obstacles", obstacles_path, "--out", folder])

    # Scrub: the start, each landing plus a little (stance), past the end (held).
    times = [0.0] + [fp["land_s"] + 0.04 for fp in plan["footprints"]] + [1.1, plan["duration_s"] + 1]
    shot = os.path.join(args.out, "preview_planned.png")
    result = vh.drive(folder, shot, times)
    check_clean(result)
    h = result["holostep"]
    assert h["footprints"] == len(plan["footprints"]), f"{h['footprints']} footprint markers"
    assert h["stances"] == len(take["stances"]), f"{h['stances']} stance markers"
    assert h["obstacles"] == 2, f"{h['obstacles']} obstacles drawn"
    assert h["step_count"] == plan["step_count"] and h["starting_foot"] == plan["starting_foot"]
    assert abs(h["duration_s"] - plan["duration_s"]) < 1e-9
    assert h["clip"]["name"] == "holostep", h["clip"]
    assert result["feet"][-1]["t"] == plan["duration_s"], "setTime past the end is not clamped"
    check_feet(result, glb, ("foot_l", "foot_r"))

    # Scrubbing moves the feet, and each lands on its footprint (ankle behind the point along
    # the heading, docs/formats.md), which ties the page's world to the plan's ground frame.
    start = result["feet"][0]
    for foot in ("left", "right"):
        moved = max(np.linalg.norm(np.array(f[foot]) - start[foot]) for f in result["feet"])
        assert moved > 0.2, f"the {foot} foot moves only {moved:.3f} m over the scrub"
    for fp, f in zip(plan["footprints"], result["feet"][1:]):
        h_rad = math.radians(fp["heading_deg"])
        want = np.array([-fp["x_m"], fp["y_m"]]) - ANKLE_BEHIND_POINT_M * np.array(
            [math.sin(h_rad), math.cos(h_rad)])
        got = np.array(f[fp["foot"]])[[0, 2]]
        assert np.linalg.norm(got - want) < 0.003, f"footprint {fp}: the ankle is at {got}, not {want}"
    print(f"both feet move; each of {len(plan['footprints'])} landings is on its footprint")
    check_pixels(result, expect_take=True, expect_obstacles=True)
    print(f"renderer: {h['renderer']}\nscreenshot: {shot}")

    # A folder of two items (as a demo writes): ?item=1 shows the second, mid-step.
    other_plan = os.path.join(FIXTURES, "turn_right_3_steps.plan.json")
    other_glb = vh.figure_for(other_plan, work)
    shutil.copy(other_plan, os.path.join(folder, "assets", "second.plan.json"))
    shutil.copy(other_glb, os.path.join(folder, "assets", "second.glb"))
    manifest_path = os.path.join(folder, "preview.json")
    manifest = json.load(open(manifest_path))
    manifest["items"].append({"name": "second", "glb": "assets/second.glb",
                              "plan": "assets/second.plan.json", "take": None})
    json.dump(manifest, open(manifest_path, "w"))
    second = vh.drive(folder, os.path.join(args.out, "preview_second_item.png"), [1.0],
                      query="?item=1&autoplay=0", shot_time=1.0)
    check_clean(second)
    assert second["holostep"]["item"] == "second" and second["holostep"]["footprints"] == 3, second["holostep"]
    assert second["holostep"]["stances"] == 0
    check_feet(second, other_glb, ("foot_l", "foot_r"))


def case_epfl(args, work):
    c3d = vh.need_shared(os.path.join(args.data, "epfl-stepping-subject12", "101.c3d"))
    rig = vh.need_shared(os.path.join(args.data, "gltf-rigged-figure", "RiggedFigure.glb"))
    vh.run([args.holostep, "analyze", c3d, "--out", work, "--quiet"])
    take_path = os.path.join(work, "101.take.json")
    take = json.load(open(take_path))
    plan_path = os.path.join(FIXTURES, "turn_right_3_steps.plan.json")
    folder = os.path.join(work, "preview")
    vh.run([args.holostep, "preview", "--plan", plan_path, "--glb", rig, "--take", take_path,
            "--out", folder])
    shot = os.path.join(args.out, "preview_epfl.png")
    result = vh.drive(folder, shot, [0.0, 0.6, 1.25])
    check_clean(result)
    h = result["holostep"]
    assert h["footprints"] == 3 and h["stances"] == len(take["stances"]), h
    check_feet(result, rig, ("leg_joint_L_3", "leg_joint_R_3"))
    px = result["pixels"]["counts"]
    print(f"pixels at the end: {px}, character {result['pixels']['character_pixels']} px")
    assert px["captured_left"] >= 30 and px["captured_right"] >= 30, px
    assert result["pixels"]["character_pixels"] >= 500, result["pixels"]
    print(f"EPFL 101: {len(take['stances'])} stances drawn, {take['step_count']} steps, "
          f"{take['starting_foot']} first; screenshot: {shot}")


def expect_page_error(folder, shot, *needles):
    result = vh.drive(folder, shot, [0.0])
    assert not result["ready"], "the page became ready on a bad input"
    title = result["title"] or ""
    assert title.startswith("error: "), f"title {title!r}"
    box = result.get("error_box") or ""
    for needle in needles:
        assert needle in title and needle in box, f"{needle!r} not in title {title!r} / box {box!r}"
    print(f"page error shown: {title}")
    return result


def case_bad_page(args, work):
    plan_path = os.path.join(FIXTURES, "turn_right_3_steps.plan.json")
    glb = vh.figure_for(plan_path, work)
    good = os.path.join(work, "good")
    vh.run([args.holostep, "preview", "--plan", plan_path, "--glb", glb, "--out", good])
    manifest = json.load(open(os.path.join(good, "preview.json")))["items"][0]

    def copy(tag):
        folder = os.path.join(work, tag)
        shutil.copytree(good, folder)
        return folder

    # A GLB whose skin was removed: nothing to animate.
    folder = copy("no_skin")
    doc, binary = read_glb(glb)
    del doc["skins"]
    for node in doc["nodes"]:
        node.pop("skin", None)
    write_glb(os.path.join(folder, manifest["glb"]), doc, binary)
    expect_page_error(folder, os.path.join(work, "no_skin.png"), manifest["glb"], "no skinned mesh")

    # A plan file given where the take goes (holostep.plan/1 is not holostep.take/1).
    folder = copy("plan_as_take")
    shutil.copy(plan_path, os.path.join(folder, "assets", "wrong.take.json"))
    m = json.load(open(os.path.join(folder, "preview.json")))
    m["items"][0]["take"] = "assets/wrong.take.json"
    json.dump(m, open(os.path.join(folder, "preview.json"), "w"))
    expect_page_error(folder, os.path.join(work, "plan_as_take.png"), "assets/wrong.take.json",
                      "holostep.plan/1", "not an analysed take")

    # A plan whose footprints disagree with its step count.
    folder = copy("bad_count")
    plan = json.load(open(plan_path))
    plan["step_count"] = 4
    json.dump(plan, open(os.path.join(folder, manifest["plan"]), "w"))
    expect_page_error(folder, os.path.join(work, "bad_count.png"), manifest["plan"],
                      "step_count is 4 but there are 3 footprints")

    # The plan is gone: a 404 the page names (the failed request itself is expected here).
    folder = copy("no_plan")
    os.remove(os.path.join(folder, manifest["plan"]))
    result = expect_page_error(folder, os.path.join(args.out, "preview_bad_input.png"),
                               manifest["plan"], "is missing (HTTP 404)")
    assert any("404" in r for r in result["failed_requests"]), result["failed_requests"]


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--case", required=True, choices=["planned", "epfl", "bad-page"])
    p.add_argument("--holostep", required=True)
    p.add_argument("--viewer", required=True)
    p.add_argument("--data", required=True)
    p.add_argument("--out", required=True)
    args = p.parse_args()
    vh.need_browser(args.viewer)
    os.makedirs(args.out, exist_ok=True)
    case = {"planned": case_planned, "epfl": case_epfl, "bad-page": case_bad_page}[args.case]
    with tempfile.TemporaryDirectory(prefix="holostep-viewer-") as work:
        vh.main(lambda: case(args, work))


if __name__ == "__main__":
    sys.exit(main())
