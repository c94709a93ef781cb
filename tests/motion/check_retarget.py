#!/usr/bin/env python3
"""Re-targeted and chained animations of `holostep step --then`, measured from the written files
(the GLB with the independent numpy reader glb_numpy.py, the plan JSON with json), against what
issue 20 demands (docs/planner.md, "Re-targeting and chaining"):

  * at every key the stance feet stay within 0.1 mm / 0.01 deg of their landing, and land at the
    planned footprint (check_motion.Case.check_pinning over the executed plan's stances);
  * no joint turns faster than 1000 deg/s nor moves faster than 4 m/s between 240 Hz samples;
  * the pelvis's peak acceleration (240 Hz, 2nd-order 6 Hz zero-phase low-pass, second
    differences at 60 Hz: body_figures.py, issue 17's measure) at most 4.5 m/s^2;
  * at the end the pelvis is over the last goal (1 mm, 0.05 deg: the goal composed from the
    --then value in the start pelvis frame, not the plan's own word for it);
  * the moves the character had begun at the switch are the ones of the plan it followed (the
    swing in the air lands where it was going), and a queued goal's first lift follows the
    previous part's last touch-down without a rest;
  * bad --then values and a bad "segments" field of a plan are refused, naming the field.

  check_retarget.py --holostep BIN --work DIR [--character F.glb]
Exit 1 on any violation, 77 when --character is given but absent (unless
HOLOSTEP_REQUIRE_SHARED_DATA=1).
"""
import argparse
import json
import math
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "gltf"))
import check_motion as cm  # noqa: E402
from glb_numpy import Glb  # noqa: E402

MAX_TURN_DEGPS = 1000.0
cm.MAX_JOINT_TURN_DEGPS = MAX_TURN_DEGPS  # check_body reads it: the bound of issue 20
MAX_GAP_S = 0.5  # a queued part's first lift after the previous part's last land, at most

# (name, --to, [--then ...]): mid-swing, in the lead-in, while settling / standing, and a queue.
SCENARIOS = [
    ("retarget_mid_swing", "0.3,0.6,90", ["1.3:-0.4,0.5,-45"]),
    ("retarget_before_first_lift", "0.4,0.0,0", ["0.15:0.0,0.4,-90"]),
    ("retarget_twice", "0.0,0.5,0", ["0.9:0.3,0.3,60", "2.0:-0.2,0.4,-30"]),
    ("goal_while_standing", "0.3,0.3,0", ["5.0:0.0,0.6,45"]),
    ("queue_of_three", "0.0,0.4,45", ["-0.3,0.5,120", "0.2,0.3,0"]),
]

BAD_THEN = [
    ("x:0,0.4,0", "--then[0]"),
    ("1.0:0,0.4", "--then[0]"),
    ("-1:0,0.4,0", "--then[0]"),
]


def pose(p):
    return [p["x_m"], p["y_m"], math.radians(p["heading_deg"])]


def compose(frame, local):
    c, s = math.cos(frame[2]), math.sin(frame[2])
    # Heading counter-clockwise from +y: local x (right) maps to (c, s), local y to (-s, c).
    return [frame[0] + c * local[0] - s * local[1], frame[1] + s * local[0] + c * local[1],
            frame[2] + local[2]]


class Animation(cm.Case):
    """check_motion's per-case checks on a `holostep step` output and its plan."""

    def __init__(self, name, glb_path, plan_json, rig, body_height_m, fps, metres_per_world_unit):
        self.name = name
        self.glb = Glb(glb_path, metres_per_world_unit)
        self.anim = self.glb.animation("holostep")
        fp = [{"foot": f["foot"], "pose": pose(f), "lift_s": f["lift_s"], "land_s": f["land_s"]}
              for f in plan_json["footprints"]]
        self.plan = {"footprints": fp, "duration_s": plan_json["duration_s"],
                     "start": {k: pose(plan_json["start"][k]) for k in ("pelvis", "left", "right")},
                     "final": {"pelvis": pose(plan_json["final"]["pelvis"])}}
        self.side = {"fps": fps, "body_height_m": body_height_m}
        self.rig = rig
        self.failures = []
        rest = self.glb.world(self.glb.rest_locals())
        self.leg_length, self.forward_in_ankle = {}, {}
        hips = rest[rig["right"]["hip"]][:3, 3] - rest[rig["left"]["hip"]][:3, 3]
        facing = np.cross([0.0, 1.0, 0.0], hips)
        facing /= np.linalg.norm(facing)
        for foot in ("left", "right"):
            r = rig[foot]
            h, k, a = (rest[r[x]][:3, 3] for x in ("hip", "knee", "ankle"))
            self.leg_length[foot] = np.linalg.norm(k - h) + np.linalg.norm(a - k)
            ra = rest[r["ankle"]][:3, :3] / np.linalg.norm(rest[r["ankle"]][:3, :3], axis=0)
            self.forward_in_ankle[foot] = ra.T @ facing

    def run(self):
        self.check_keys()
        keys = self.anim.key_times
        key_samples = self.measure(self.anim, keys)
        pin = self.check_pinning(key_samples, keys, cm.PIN_KEY_M, cm.PIN_KEY_DEG, "key", True)
        dense = np.arange(0.0, self.plan["duration_s"], 1.0 / cm.SAMPLE_HZ)
        samples = self.measure(self.anim, dense)
        body = self.check_body(samples, dense)
        pelvis = np.array([w[self.rig["pelvis"]][:3, 3] for w in samples])
        peak, when = cm.body_figures.pelvis_peak_acceleration(pelvis)
        if peak > cm.PELVIS_PEAK_MPS2:
            self.fail(f"pelvis accelerates at {peak:.2f} m/s2 at {when:.2f} s "
                      f"(bound {cm.PELVIS_PEAK_MPS2})")
        goal_m, goal_deg = self.check_goal()
        return {"pin_key_max_mm": pin * 1e3, "max_joint_turn_degps": body["max_joint_turn_degps"],
                "max_joint_speed_mps": body["max_joint_speed_mps"], "pelvis_peak_mps2": peak,
                "goal_error_mm": goal_m * 1e3, "goal_error_deg": goal_deg}


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True)


def check_scenario(holostep, work, character, rig, height, unit, name, to, thens, failures):
    out = os.path.join(work, name + ".glb")
    plan_path = os.path.join(work, name + ".json")
    cmd = [holostep, "step", "--to", to, "--out", out, "--plan-out", plan_path]
    for t in thens:
        cmd += ["--then", t]
    if character:
        cmd += ["--character", character]
    r = run(cmd)
    if r.returncode != 0:
        failures.append(f"{name}: holostep step failed: {r.stderr.strip()}")
        return None
    plan = json.load(open(plan_path))
    base_path = os.path.join(work, name + ".first.json")
    r0 = run([holostep, "step", "--to", to, "--out", os.path.join(work, name + ".first.glb"),
              "--plan-out", base_path] + (["--character", character] if character else []))
    if r0.returncode != 0:
        failures.append(f"{name}: the first goal alone fails: {r0.stderr.strip()}")
        return None
    first = json.load(open(base_path))
    bad = []
    # The last goal, from the command line, in the start pelvis frame.
    last = [float(x) for x in thens[-1].split(":")[-1].split(",")]
    want = compose(pose(plan["start"]["pelvis"]), [last[0], last[1], math.radians(last[2])])
    got = pose(plan["final"]["pelvis"])
    if math.hypot(got[0] - want[0], got[1] - want[1]) > 1e-4 or \
            abs(math.remainder(got[2] - want[2], 2 * math.pi)) > math.radians(0.01):
        bad.append(f"plan final pelvis {got} is not the last goal {want}")
    segs = plan.get("segments", [])
    if len(segs) != 1 + len(thens):
        bad.append(f"{len(segs)} segments for {1 + len(thens)} goals")
    # What was committed at the first switch is what the first plan had.
    if len(segs) > 1:
        k = segs[1]["first_footprint"]
        for a, b in zip(first["footprints"][:k], plan["footprints"][:k]):
            if any(abs(a[x] - b[x]) > 1e-6 for x in ("x_m", "y_m", "lift_s", "land_s")):
                bad.append(f"committed move {a} changed to {b}")
        t = thens[0]
        if ":" in t:
            at = float(t.split(":")[0])
            swinging = [f for f in first["footprints"] if f["lift_s"] < at < f["land_s"]]
            # The swing in the air lands; a stance the planner cannot start from (a turn's
            # close or crossing feet) commits the first plan's next moves too.
            lands = [f["land_s"] for f in first["footprints"]
                     if swinging and f["land_s"] >= swinging[0]["land_s"]]
            if swinging and not any(abs(segs[1]["start_s"] - t) < 1e-6 for t in lands):
                bad.append(f"the switch at {segs[1]['start_s']} s is not the land of the swing "
                           f"in the air ({swinging[0]['land_s']} s) or a later one of the plan")
    for i, s in enumerate(segs[1:], 1):
        k = s["first_footprint"]
        if ":" not in thens[i - 1] and 0 < k < len(plan["footprints"]):
            gap = plan["footprints"][k]["lift_s"] - plan["footprints"][k - 1]["land_s"]
            if gap > MAX_GAP_S:
                bad.append(f"queued goal {i} lifts {gap:.2f} s after the previous touch-down")
    a = Animation(name, out, plan, rig, height, 60.0, unit)
    m = a.run()
    if m["max_joint_turn_degps"] > MAX_TURN_DEGPS:
        bad.append(f"a joint turns at {m['max_joint_turn_degps']:.0f} deg/s")
    bad += a.failures
    failures += [f"{name}: {b}" for b in bad]
    print(f"{name:28} {len(plan['footprints']):3d} steps {plan['duration_s']:5.2f} s  pin "
          f"{m['pin_key_max_mm']:.5f} mm  turn {m['max_joint_turn_degps']:5.0f} deg/s  speed "
          f"{m['max_joint_speed_mps']:.2f} m/s  pelvis {m['pelvis_peak_mps2']:.2f} m/s2  goal "
          f"{m['goal_error_mm']:.3f} mm / {m['goal_error_deg']:.3f} deg  "
          f"{'FAIL' if bad else 'ok'}")
    return plan_path


def check_bad_input(holostep, work, plan_path, failures):
    out = os.path.join(work, "bad.glb")
    for value, field in BAD_THEN:
        r = run([holostep, "step", "--to", "0.3,0.3,0", "--then", value, "--out", out])
        if r.returncode != 2 or field not in r.stderr:
            failures.append(f"--then {value}: exit {r.returncode}, {r.stderr.strip()!r} does not "
                            f"name {field}")
    r = run([holostep, "step", "--to", "0.3,0.3,0", "--then", "2:0,0.4,0", "--then", "1:0,0.4,0",
             "--out", out])
    if r.returncode != 2 or "--then[1]" not in r.stderr or "earlier" not in r.stderr:
        failures.append(f"a --then earlier than the previous: {r.stderr.strip()!r}")
    if plan_path is None:
        return
    plan = json.load(open(plan_path))
    for field, value, named in [("start_state", "flying", "segments[1].start_state"),
                                ("first_footprint", 99, "segments[1].first_footprint"),
                                ("start_s", -1.0, "segments[1].start_s")]:
        broken = json.loads(json.dumps(plan))
        broken["segments"][1][field] = value
        path = os.path.join(work, "broken.json")
        with open(path, "w") as f:
            json.dump(broken, f)
        r = run([holostep, "animate", "--plan", path, "--out", out])
        if r.returncode != 2 or named not in r.stderr:
            failures.append(f"segments {field}={value}: exit {r.returncode}, "
                            f"{r.stderr.strip()!r} does not name {named}")
    if os.path.exists(out):
        failures.append("a refused input wrote its output")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--holostep", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--character")
    args = ap.parse_args(argv)
    if args.character and not os.path.isfile(args.character):
        required = os.environ.get("HOLOSTEP_REQUIRE_SHARED_DATA") == "1"
        print(f"missing character {args.character}"
              + (" (HOLOSTEP_REQUIRE_SHARED_DATA=1: failing)" if required else " (skipped)"))
        return 1 if required else 77
    os.makedirs(args.work, exist_ok=True)
    rig, height, unit = cm.character_rig(args.holostep, args.character)
    failures = []
    plan_path = None
    for name, to, thens in SCENARIOS:
        p = check_scenario(args.holostep, args.work, args.character, rig, height, unit, name, to,
                           thens, failures)
        plan_path = plan_path or p
    if not args.character:
        check_bad_input(args.holostep, args.work, plan_path, failures)
    for f in failures:
        print("FAIL", f)
    print(f"{len(SCENARIOS)} scenarios, {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
