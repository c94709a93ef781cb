"""The interactive preview in a real browser, one chromium session (drive_interactive.mjs):

  the folder   `holostep preview` over a fixture plan, the stepping figure made for it and a take
               made by HoloStep (synth, analyze --motion), served by `holostep preview --serve`;
  plans        window.holostep.plan() in the page against `holostep plan --request` for the same
               requests (plan_compare.py: same choices and feet, 0.1 mm, 0.01 degree, 0.1 ms),
               and the time per call measured in the page;
  showPlan     a native plan shown and played by the module: its markers, and the feet equal to an
               independent numpy sampling of `holostep animate`'s GLB of that plan on that figure
               (at key times) and to the module's own ankle positions; in the top view every
               footprint shows its colour at the end, over the character standing on it;
  a goal       picked with the mouse (press, drag for the heading, release) with the panel's
               foot, strategy and step count: the plan starts where the shown one ends, ends at
               the picked pose, honours the choices (or says which it overrode), and plays;
  the person   back on the file's plan: the drawn captured feet are on the take's stances during
               them, the pelvis and head are drawn, and the toggle hides them;
  no console error, page exception or failed request throughout.

usage: preview_interactive_test.py --holostep BIN --viewer DIR --module DIR --out DIR
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np

import viewer_harness as vh
from glb_tools import joint_world_positions

sys.path.insert(0, os.path.join(os.path.dirname(vh.HERE), "wasm"))
from plan_compare import compare_lines  # noqa: E402
from request_grid import grid_requests  # noqa: E402

FIXTURES = os.path.join(vh.HERE, "fixtures")
FEET_TOLERANCE_M = 1e-4        # float32 in three.js and the module against float64 numpy
MODULE_VS_THREE_M = 1e-5       # the same joints, two float32 forward kinematics
GOAL_PICK_M = 0.02             # where the mouse pressed vs where it was aimed (pixel rounding)
GOAL_HEADING_DEG = 3.0         # the drag's direction vs the aimed heading
PLAN_END_AT_GOAL_M = 1e-3
STANCE_TOLERANCE_M = 0.01      # a captured foot during its stance vs the stance's mean pose
SHOW_REQUEST = {"to": [0.35, 0.25, 120], "foot": "left"}
CLICK = {"offset_m": [0.25, 0.3], "turn_deg": 60, "foot": "right", "strategy": "line_of_sight",
         "steps": 4}


def serve(holostep, folder):
    """`holostep preview --serve --port 0`: the product's own server; returns (process, url)."""
    proc = subprocess.Popen([holostep, "preview", "--serve", "--port", "0", "--out", folder],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    line = proc.stdout.readline()
    if "http://127.0.0.1:" not in line:
        proc.kill()
        raise vh.Failure(f"holostep preview --serve printed {line!r}: {proc.stderr.read()}")
    return proc, line.split(" at ")[1].split()[0]


def native_plans(holostep, requests, work):
    files = []
    for i, r in enumerate(requests):
        path = os.path.join(work, f"request{i:03d}.json")
        json.dump(r, open(path, "w"))
        files.append(path)
    out = os.path.join(work, "native.jsonl")
    vh.run([holostep, "plan", "--request", *files, "--out", out], expect=None)
    return open(out).read().splitlines()


def check_plans(result, native, requests):
    identical = 0
    for request, a, b in zip(requests, native, result["plans"]):
        diffs, same, _ = compare_lines(a, b)
        assert not diffs, f"request {json.dumps(request)}: the page's plan differs: {diffs[:3]}"
        identical += same
    timing = result["ms_per_plan"]
    print(f"{len(requests)} plans computed in the page equal holostep plan's ({identical} "
          f"byte-identical); per plan call, measured in the page over {len(timing['rounds'])} "
          f"rounds of {len(requests)}: {timing['min']:.3f} ms in the fastest round, "
          f"{timing['median']:.3f} ms median (this machine's load included)")
    assert timing["median"] < 50, f"{timing['median']} ms per plan: something is badly wrong"


def check_framing(framing, what):
    """Every footprint, the start and the goal, and the character where it starts and ends, lie in
    the part of the canvas the panel and the timeline leave free (2 px of slack)."""
    free = framing["free"]
    for x, y in framing["points"]:
        assert free["left"] - 2 <= x <= free["right"] + 2 and free["top"] - 2 <= y <= free["bottom"] + 2, \
            f"{what}: a footprint, the start or the goal at ({x:.0f}, {y:.0f}) px is outside {free}"
    for r in framing["rects"]:
        assert r["left"] >= free["left"] - 2 and r["right"] <= free["right"] + 2 and \
            r["top"] >= free["top"] - 2 and r["bottom"] <= free["bottom"] + 2, f"{what}: the character {r} is outside {free}"


def check_show(result, plan, anim, work):
    show = result["show"]
    assert show["driver"] == "module" and show["footprints"] == plan["step_count"] == show["step_count"], show
    assert abs(show["duration_s"] - plan["duration_s"]) < 1e-6, show
    times = [f["t"] for f in show["feet"]]
    reference = joint_world_positions(anim, ("foot_l", "foot_r"), times)
    worst = worst_module = 0.0
    for f, (left, right) in zip(show["feet"], reference):
        worst = max(worst, np.abs(np.array(f["left"]) - left).max(), np.abs(np.array(f["right"]) - right).max())
        worst_module = max(worst_module, np.abs(np.array(f["left"]) - f["module"]["left"]).max(),
                           np.abs(np.array(f["right"]) - f["module"]["right"]).max())
    assert worst < FEET_TOLERANCE_M, f"the module's motion differs from holostep animate's by {worst:.2e} m"
    assert worst_module < MODULE_VS_THREE_M, f"three.js and the module disagree by {worst_module:.2e} m"
    print(f"showPlan: {plan['step_count']} footprints, all in view with the start, the goal and the "
          f"character; the feet at {len(times)} times equal "
          f"holostep animate's within {worst:.1e} m (three.js vs the module: {worst_module:.1e} m)")
    check_framing(show["framing"], "showPlan")
    top = show["top_view"]
    assert top["on"], top
    seen = [u for u in top["under_footprints"] if u["matching_pixels"] >= 13]
    assert len(seen) == len(top["under_footprints"]), \
        f"top view: only {len(seen)} of {len(top['under_footprints'])} footprints show their colour: {top}"
    print(f"top view at the end: every one of {len(seen)} footprints shows its colour")


def check_click(result, shown_plan, goal, heading_deg):
    click = result["click"]
    last = click["last_goal"]
    assert last and "plan" in last, f"no plan for the picked goal: {click}"
    picked = last["goal"]
    miss = math.hypot(picked["x_m"] - goal[0], picked["y_m"] - goal[1])
    turn = (picked["heading_deg"] - heading_deg + 180) % 360 - 180
    assert miss < GOAL_PICK_M, f"the press landed {miss:.3f} m from the aimed goal"
    assert abs(turn) < GOAL_HEADING_DEG, f"the drag gave heading {picked['heading_deg']:.1f}, not {heading_deg}"
    request = json.loads(last["request"])
    assert request["from"]["pelvis"] == [round(v, 5) if i < 2 else round(v, 3) for i, v in enumerate(
        [shown_plan["final"]["pelvis"][k] for k in ("x_m", "y_m", "heading_deg")])], request
    assert request["foot"] == CLICK["foot"] and request["strategy"] == CLICK["strategy"] and \
        request["steps"] == CLICK["steps"], request
    plan = json.loads(last["plan"])
    overridden = {o["what"] for o in plan["overrides"]}
    assert plan["starting_foot"] == CLICK["foot"] or "starting_foot_changed" in overridden, plan
    assert plan["strategy"] == CLICK["strategy"] or "strategy_changed" in overridden, plan
    assert plan["step_count"] == CLICK["steps"] or "step_count_raised" in overridden, plan
    end = plan["final"]["pelvis"]
    assert math.hypot(end["x_m"] - picked["x_m"], end["y_m"] - picked["y_m"]) < PLAN_END_AT_GOAL_M, end
    assert abs((end["heading_deg"] - picked["heading_deg"] + 180) % 360 - 180) < 0.1, end
    assert click["driver"] == "module" and click["footprints"] == plan["step_count"], click
    assert click["time_later"] > click["time_0"] + 0.2, f"the plan does not play: {click}"
    check_framing(click["framing"], "the picked goal's plan")
    for foot in ("left", "right"):
        want = np.array([-plan["final"][foot]["x_m"], plan["final"][foot]["y_m"]])
        got = np.array(click["end"][foot])[[0, 2]]
        assert np.linalg.norm(got - want) < 0.15, f"the {foot} ankle ends at {got}, its pose is {want}"
    print(f"picked goal ({picked['x_m']:.3f}, {picked['y_m']:.3f}) m, {picked['heading_deg']:.1f} deg: "
          f"{plan['step_count']} steps, {plan['starting_foot']} first, {plan['strategy']}"
          f"{' (overrides: ' + ', '.join(sorted(overridden)) + ')' if overridden else ''}, "
          f"planned in {last['plan_ms']:.2f} ms; it plays, framed with its footprints, start and goal")


def check_person(result, take, take_times, stances, glb):
    back = result["back"]
    assert back["driver"] == "clip", back
    # Back on the file's clip after the module moved the joints: the clip's pose again.
    times = [p["t"] for p in back["person"]]
    reference = joint_world_positions(glb, ("foot_l", "foot_r"), times)
    worst_clip = max(max(np.abs(np.array(p["feet"]["left"]) - l).max(), np.abs(np.array(p["feet"]["right"]) - r).max())
                     for p, (l, r) in zip(back["person"], reference))
    assert worst_clip < FEET_TOLERANCE_M, f"back on the file's plan, the feet are {worst_clip:.2e} m off its clip"
    print(f"back on the file's plan: its clip again (feet within {worst_clip:.1e} m of the numpy sampling)")
    worst = 0.0
    for (stance, t_take), p in zip(zip(stances, take_times), back["person"][1:]):
        key = f"{stance['foot']}_foot"
        assert p[key] is not None and p["pelvis"] is not None and p["head"] is not None, p
        got = np.array([-p[key][0], p[key][2]])
        worst = max(worst, float(np.linalg.norm(got - [stance["x_m"], stance["y_m"]])))
        assert 0.4 < p["head"][1] - p["pelvis"][1] < 1.0, f"head {p['head']} over pelvis {p['pelvis']}"
        assert min(p["head_pixel"]) >= 225, f"the head marker is not seen at t={p['t']}: {p['head_pixel']}"
    assert worst < STANCE_TOLERANCE_M, f"a captured foot is {worst:.3f} m from its stance during it"
    assert all(v is None for v in back["hidden"].values()), back["hidden"]
    print(f"the person: {len(stances)} stances, each drawn foot on its stance within {worst * 1000:.1f} mm "
          f"mid-stance; pelvis and head drawn and seen over the character; hidden by the toggle")


def body(args, work):
    plan_path = os.path.join(FIXTURES, "turn135_left_5_steps.plan.json")
    glb = vh.figure_for(plan_path, work)
    c3d = os.path.join(work, "turn135-left50.c3d")
    vh.run([args.holostep, "synth", "--scenario", "turn135-left50", "--out", c3d])
    vh.run([args.holostep, "analyze", c3d, "--out", work, "--quiet", "--motion"])
    take_path = os.path.join(work, "turn135-left50.take.json")
    take = json.load(open(take_path))
    folder = os.path.join(work, "preview")
    vh.run([args.holostep, "preview", "--plan", plan_path, "--glb", glb, "--take", take_path, "--out", folder])
    manifest = json.load(open(os.path.join(folder, "preview.json")))
    assert manifest["module"] and manifest["items"][0]["skeleton"] and manifest["items"][0]["take_motion"], manifest

    requests = grid_requests()[::7]
    native = native_plans(args.holostep, requests, work)
    show_path = os.path.join(work, "show.plan.json")
    json.dump(SHOW_REQUEST, open(os.path.join(work, "show.json"), "w"))
    vh.run([args.holostep, "plan", "--request", os.path.join(work, "show.json"), "--out", show_path])
    show_plan = json.load(open(show_path))
    anim = os.path.join(work, "show.glb")
    vh.run([args.holostep, "animate", "--plan", show_path, "--character", glb, "--fps", "60", "--out", anim])
    # Key times exactly, as the exporter writes them (float32 of k / 60), so the numpy sampling
    # reads keys and interpolates nothing.
    show_times = [float(np.float32(k / 60.0)) for k in range(0, int(show_plan["duration_s"] * 60) + 1, 9)]

    end = show_plan["final"]["pelvis"]
    h0 = math.radians(end["heading_deg"])
    dx, dy = CLICK["offset_m"]  # in the end pelvis frame: x right, y forward
    goal = [end["x_m"] + dx * math.cos(h0) - dy * math.sin(h0), end["y_m"] + dx * math.sin(h0) + dy * math.cos(h0)]
    heading = end["heading_deg"] + CLICK["turn_deg"]
    moves = [s for s in take["stances"] if s["start_s"] > min(x["start_s"] for x in take["stances"]) + 1e-6]
    first = min(s["start_s"] for s in take["stances"])
    lift_take = min(s["end_s"] for s in take["stances"] if s["start_s"] <= first + 1e-6)
    offset = lift_take - min(f["lift_s"] for f in json.load(open(plan_path))["footprints"])
    take_times = [(s["start_s"] + s["end_s"]) / 2 for s in moves]
    spec = {"requests": [json.dumps(r) for r in requests], "timing_rounds": 30,
            "show_plan": open(show_path).read(), "show_times": show_times,
            "click": {"goal": goal, "heading_deg": heading, "foot": CLICK["foot"],
                      "strategy": CLICK["strategy"], "steps": CLICK["steps"]},
            # Plan time 0 first: the clip's pose there was shown before the module moved the
            # joints, so it must be written again (three.js skips a value it wrote last).
            "captured_times": [0.0] + [t - offset for t in take_times]}
    spec_path = os.path.join(work, "spec.json")
    json.dump(spec, open(spec_path, "w"))

    server, url = serve(args.holostep, folder)
    try:
        proc = subprocess.run(["node", os.path.join(vh.HERE, "drive_interactive.mjs"), url, spec_path, args.out],
                              capture_output=True, text=True, timeout=240, cwd=vh.HERE)
    finally:
        server.terminate()
        server.wait(timeout=20)
    if proc.returncode != 0 or not proc.stdout.strip():
        raise vh.Failure(f"drive_interactive.mjs exited {proc.returncode}\n{proc.stdout}\n{proc.stderr}")
    result = json.loads(proc.stdout.strip().splitlines()[-1])
    assert result["ready"], f"page not ready: {result.get('title')} {result['errors']}"
    assert result["errors"] == [], f"console errors / exceptions: {result['errors']}"
    assert result["failed_requests"] == [], f"failed requests: {result['failed_requests']} {result.get('debug')}"
    assert result["interactive"] == {"available": True, "reason": None}, result["interactive"]
    assert abs(result["captured"]["offset_s"] - offset) < 1e-9, (result["captured"], offset)
    check_plans(result, native, requests)
    check_show(result, show_plan, anim, work)
    check_click(result, show_plan, goal, heading)
    check_person(result, take, take_times, moves, glb)
    print(f"screenshots: {args.out}/interactive_*.png")


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--holostep", required=True)
    p.add_argument("--viewer", required=True)
    p.add_argument("--module", required=True)
    p.add_argument("--out", required=True)
    args = p.parse_args()
    vh.need_browser(args.viewer)
    if not os.path.isfile(os.path.join(args.module, "holostep_wasm.wasm")):
        vh.missing(f"the WebAssembly module in {args.module}",
                   "install emscripten (bash scripts/install-deps.sh) and build the holostep target")
    os.makedirs(args.out, exist_ok=True)
    with tempfile.TemporaryDirectory(prefix="holostep-interactive-") as work:
        vh.main(lambda: body(args, work))


if __name__ == "__main__":
    sys.exit(main())
