"""Obstacles in the interactive preview, one chromium session (drive_obstacles.mjs):

  the folder   `holostep preview` over a fixture plan, the stepping figure made for it and a file
               of one obstacle beside the way (holostep.obstacles/1), served by `holostep preview
               --serve`;
  placing      with the panel's "place obstacles" on and a radius typed in, a click on the ground
               places a circle of that radius there (on a footprint of the plan `holostep plan`
               makes to the goal without obstacles: on its way), shift-click removes it, a click
               places it again;
  planning     a goal straight ahead picked in the page (pickGoal): the request carries the
               file's and the placed obstacles, its plan keeps every footprint ≥ 0.075 bh from
               each (computed here; the obstacle-free plan comes nearer, so it was in the way) and
               equals `holostep plan --request` of the same request (plan_compare.py: same
               choices, positions within 0.1 mm);
  refusing     back on the file's plan, an obstacle on the goal (setObstacles): no_clear_plan in last_goal and as the
               panel's message, the shown plan kept; a bad list refused naming its field;
  no console error, page exception or failed request throughout.

usage: preview_obstacles_test.py --holostep BIN --viewer DIR --module DIR --out DIR
"""
import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import viewer_harness as vh
from preview_interactive_test import serve

sys.path.insert(0, os.path.join(os.path.dirname(vh.HERE), "wasm"))
from plan_compare import compare_lines  # noqa: E402

FIXTURE = os.path.join(vh.HERE, "fixtures", "turn135_left_5_steps.plan.json")
FOOTPRINT_CLEARANCE_BH = 0.075  # docs/planner.md, "Obstacles"
GOAL_AHEAD_M = 0.8              # the goal: straight ahead of where the file's plan ends
PLACED_RADIUS_M = 0.05
PLACE_MISS_M = 0.005            # where the click placed it vs where it was aimed (float32 picking)
FILE_OBSTACLES = [{"shape": "circle", "centre_m": [0.45, 0.35], "radius_m": 0.12}]


def plan_natively(holostep, request, work, name):
    """`holostep plan --request`: the plan's text, or the refusal's message."""
    path = os.path.join(work, f"{name}.json")
    json.dump(request, open(path, "w"))
    out = os.path.join(work, f"{name}.plan.json")
    proc = vh.run([holostep, "plan", "--request", path, "--out", out], expect=None)
    return open(out).read() if proc.returncode == 0 else proc.stderr


def clearance(plan, obstacle):
    """The least distance (m) from a footprint of `plan` to a circle."""
    (cx, cy), r = obstacle["centre_m"], obstacle["radius_m"]
    return min(math.hypot(f["x_m"] - cx, f["y_m"] - cy) - r for f in plan["footprints"])


def body(args, work):
    file_plan = json.load(open(FIXTURE))
    glb = vh.figure_for(FIXTURE, work)
    obstacles_path = os.path.join(work, "beside.obstacles.json")
    json.dump({"schema": "holostep.obstacles/1", "obstacles": FILE_OBSTACLES}, open(obstacles_path, "w"))
    folder = os.path.join(work, "preview")
    vh.run([args.holostep, "preview", "--plan", FIXTURE, "--glb", glb, "--obstacles", obstacles_path,
            "--out", folder])

    # The goal straight ahead of the file's end pose; the obstacle-free plan there (as the page
    # would request it) and the footprint of it nearest the middle of the way.
    end = file_plan["final"]
    h = math.radians(end["pelvis"]["heading_deg"])
    goal = {"x_m": end["pelvis"]["x_m"] - GOAL_AHEAD_M * math.sin(h),
            "y_m": end["pelvis"]["y_m"] + GOAL_AHEAD_M * math.cos(h), "heading_deg": end["pelvis"]["heading_deg"]}
    pose = lambda p: [round(p["x_m"], 5), round(p["y_m"], 5), round(p["heading_deg"], 3)]  # noqa: E731
    free_request = {"from": {k: pose(end[k]) for k in ("pelvis", "left", "right")}, "to_world": pose(goal),
                    "body_height_m": file_plan["body_height_m"], "obstacles": FILE_OBSTACLES}
    free_plan = json.loads(plan_natively(args.holostep, free_request, work, "free"))
    middle = [(end["pelvis"]["x_m"] + goal["x_m"]) / 2, (end["pelvis"]["y_m"] + goal["y_m"]) / 2]
    on_way = min(free_plan["footprints"], key=lambda f: math.hypot(f["x_m"] - middle[0], f["y_m"] - middle[1]))
    blocking = [{"shape": "circle", "centre_m": [goal["x_m"], goal["y_m"]], "radius_m": 0.1}]
    spec = {"place": [on_way["x_m"], on_way["y_m"]], "radius_m": PLACED_RADIUS_M, "goal": goal,
            "blocking": blocking,
            "bad_list": [{"shape": "circle", "centre_m": [0, 0], "radius_m": 0.1}, {"shape": "cone"}]}
    spec_path = os.path.join(work, "spec.json")
    json.dump(spec, open(spec_path, "w"))

    server, url = serve(args.holostep, folder)
    try:
        proc = subprocess.run(["node", os.path.join(vh.HERE, "drive_obstacles.mjs"), url, spec_path, args.out],
                              capture_output=True, text=True, timeout=180, cwd=vh.HERE)
    finally:
        server.terminate()
        server.wait(timeout=20)
    if proc.returncode != 0 or not proc.stdout.strip():
        raise vh.Failure(f"drive_obstacles.mjs exited {proc.returncode}\n{proc.stdout}\n{proc.stderr}")
    result = json.loads(proc.stdout.strip().splitlines()[-1])
    assert result["ready"], f"page not ready: {result.get('title')} {result['errors']}"
    assert result["errors"] == [], f"console errors / exceptions: {result['errors']}"
    assert result["failed_requests"] == [], f"failed requests: {result['failed_requests']}"
    assert result["interactive"] == {"available": True, "reason": None}, result["interactive"]
    assert result["loaded"]["shown"] == FILE_OBSTACLES and result["loaded"]["drawn"] == 1, result["loaded"]

    # Placing: where the click was aimed, of the panel's radius; removed; placed again.
    placed = result["placed"]["placed"]
    assert len(placed) == 1 and placed[0]["shape"] == "circle" and placed[0]["radius_m"] == PLACED_RADIUS_M, \
        f"a click did not place one circle of {PLACED_RADIUS_M} m: {result['placed']}"
    miss = math.hypot(placed[0]["centre_m"][0] - spec["place"][0], placed[0]["centre_m"][1] - spec["place"][1])
    assert miss < PLACE_MISS_M, \
        f"the obstacle landed {miss:.3f} m from where the click aimed ({result['placed']['at_px']} px vs {result['placed']['aimed_px']})"
    assert result["placed"]["drawn"] == 2 and not result["placed"]["status_is_error"], result["placed"]
    assert result["placed"]["page_scroll"] == [0, 0], f"the page scrolled: {result['placed']['page_scroll']}"
    assert result["removed"]["placed"] == [] and result["removed"]["drawn"] == 1, result["removed"]
    assert len(result["placed_again"]["placed"]) == 1, result["placed_again"]
    obstacle = result["placed_again"]["placed"][0]
    print(f"placed with the mouse: a circle of {PLACED_RADIUS_M} m within {miss * 1000:.2f} mm of the aimed "
          f"footprint of the obstacle-free plan (at {result['placed']['at_px']} px, aimed "
          f"{result['placed']['aimed_px']}); shift-click removed it; placed again")

    # The plan among them: requested with both, clear of both, and the native plan of that request.
    last = result["goal"]["last_goal"]
    assert last and "plan" in last, f"the goal was not planned: {last} {result['goal']['panel']}"
    request = json.loads(last["request"])
    assert request["obstacles"] == FILE_OBSTACLES + [obstacle], f"the request's obstacles: {request.get('obstacles')}"
    plan = json.loads(last["plan"])
    limit = FOOTPRINT_CLEARANCE_BH * plan["body_height_m"]
    near = clearance(plan, obstacle)
    near_file = clearance(plan, FILE_OBSTACLES[0])
    assert near >= limit and near_file >= limit, \
        f"a footprint is {near:.4f} m from the placed obstacle ({near_file:.4f} m from the file's); at least {limit:.4f}"
    free_near = clearance(free_plan, obstacle)
    assert free_near < limit, f"the obstacle-free plan keeps {free_near:.4f} m from it: it was not in the way"
    native = plan_natively(args.holostep, request, work, "among")
    diffs, identical, worst = compare_lines(native, last["plan"])
    assert not diffs, f"the page's plan differs from holostep plan --request's: {diffs[:3]}"
    assert result["goal"]["driver"] == "module" and result["goal"]["footprints"] == plan["step_count"], result["goal"]
    assert "clear of 2 obstacles" in result["goal"]["panel"]["status"], result["goal"]["panel"]
    print(f"goal {GOAL_AHEAD_M} m ahead: {plan['step_count']} steps, {plan['starting_foot']} first, "
          f"{plan['strategy']} (overrides: {', '.join(o['what'] for o in plan['overrides']) or 'none'}); "
          f"footprints {near:.3f} m from the placed obstacle (obstacle-free plan: {free_near:.3f} m; "
          f"limit {limit:.4f} m); equals holostep plan --request "
          f"({'byte-identical' if identical else f'largest differences {worst}'})")

    # Refused: no_clear_plan named in the panel, the shown plan kept; a bad list named.
    blocked = result["blocked"]
    assert blocked["drawn"] == 2 and blocked["panel"]["placed"] == blocking, blocked
    assert blocked["last_goal"].get("error", "").startswith("no_clear_plan"), blocked["last_goal"]
    assert "plan" not in blocked["last_goal"] and blocked["driver"] == "clip", blocked
    native_refusal = plan_natively(args.holostep, json.loads(blocked["last_goal"]["request"]), work, "blocked")
    assert blocked["last_goal"]["error"] in native_refusal, (blocked["last_goal"]["error"], native_refusal)
    status = blocked["panel"]
    assert status["status_is_error"] and "No way clear of the obstacles" in status["status"] and \
        "no_clear_plan" in status["status"], status
    bad = result["bad_list"]
    assert bad["thrown"] and "obstacles[1].shape" in bad["thrown"] and bad["placed"] == blocking, bad
    print(f"an obstacle on the goal: the panel says {status['status'][:60]!r}..., as holostep plan "
          f"refuses it; setObstacles of a bad list: {bad['thrown']!r}; no console error")
    print(f"screenshot: {args.out}/obstacles_placed.png")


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
    with tempfile.TemporaryDirectory(prefix="holostep-obstacles-") as work:
        vh.main(lambda: body(args, work))


if __name__ == "__main__":
    sys.exit(main())
