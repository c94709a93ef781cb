#!/usr/bin/env python3
"""Measures HoloStep's animated glTF files from the files themselves (glb_numpy.py, no HoloStep
code) against what issue 13 demands, and the naive baseline's foot slide beside them.

  check_motion.py DIR [--json OUT.json] [--require-character NAME]...
  check_motion.py --demo DEMO_DIR --holostep BIN   (the body figures of a `holostep demo` folder)
  check_motion.py --animation GLB PLAN [--animation ...] --holostep BIN [--character F]
                  [--metres-per-unit U]             (the same for `holostep step` outputs)

DIR holds holostep_motion_fixtures output (index.json, NAME.json, NAME.glb, NAME.baseline.glb).
For every case, with the plan's stance windows (a footprint's land_s to that foot's next lift_s;
the start stance from 0 to the first lift):
  * at every key time of the file, the stance foot's ankle and toe joints stay within 0.1 mm and
    0.01 degrees of where they landed, and the landing is at the planned reference point and
    heading (midpoint of ankle and toe on the ground, yaw of ankle -> toe) within the same bounds;
  * sampled at 240 Hz between keys (LINEAR, as a player interpolates), within 1 mm;
  * no joint of a foot (ankle and below) more than 1 mm below the ground, ever;
  * at the end the pelvis is over the plan's goal (1 mm) and faces its heading (0.05 degrees);
  * knee flexion within [KNEE_MIN_DEG, KNEE_MAX_DEG] and bent toward the foot's front (no
    hyper-extension, no flip); hip -> ankle never beyond 99.5 % of the leg's rest length;
  * no joint moves faster than MAX_JOINT_SPEED_MPS or turns faster than MAX_JOINT_TURN_DEGPS
    between consecutive 240 Hz samples (no jump);
  * the animation is LINEAR, keyed on the 1/fps grid and at every lift_s and land_s, from 0 to
    the plan's duration;
  * the body of issue 17 (body_figures.py, hand_thigh.py): the pelvis joint's peak acceleration
    (240 Hz, 6 Hz zero-phase low-pass, second differences at 60 Hz) at most PELVIS_PEAK_MPS2;
    each upper arm within ARM_FROM_HANGING_DEG of hanging straight down at every sample; no hand
    more than HAND_IN_THIGH_M into the thigh (the skinned mesh, 30 Hz); in a turn of 60 degrees or
    more the head's yaw running at least HEAD_LEAD_MIN_S ahead of the pelvis's.
The baseline's slide per stance (the largest horizontal distance of the stance ankle from where
the stance began) is reported, as is HoloStep's on the same measure. Exit 1 on any violation.
"""
import argparse
import json
import math
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import body_figures  # noqa: E402
import hand_thigh  # noqa: E402
from glb_numpy import Glb  # noqa: E402

PIN_KEY_M = 1e-4
PIN_KEY_DEG = 0.01
PIN_BETWEEN_M = 1e-3
BELOW_GROUND_M = 1e-3
GOAL_M = 1e-3
GOAL_DEG = 0.05
KNEE_MIN_DEG = 5.0
KNEE_MAX_DEG = 110.0
MAX_REACH = 0.995
MAX_JOINT_SPEED_MPS = 4.0
MAX_JOINT_TURN_DEGPS = 720.0
SAMPLE_HZ = 240.0
PELVIS_PEAK_MPS2 = 4.5
ARM_FROM_HANGING_DEG = 25.0
# A hand resting against a thigh presses into the hull of the thigh's vertices by up to about a
# finger's thickness (the hull also bridges the thigh's concave inner side); deeper is through.
HAND_IN_THIGH_M = 0.03
HAND_THIGH_HZ = 30.0
HEAD_LEAD_MIN_S = 0.2
HEAD_LEAD_MIN_TURN_DEG = 60.0


def ground(p):
    return np.array([-p[0], p[1]])  # plan (x, y) -> glTF (-x, ., y) on the ground


def rotation_deg(a, b):
    """Angle between two rotation matrices (scale removed)."""
    ra = a[:3, :3] / np.linalg.norm(a[:3, :3], axis=0)
    rb = b[:3, :3] / np.linalg.norm(b[:3, :3], axis=0)
    r = ra.T @ rb
    # atan2 of the axis part and the trace part: accurate for small angles (acos is not).
    s = 0.5 * math.sqrt((r[2, 1] - r[1, 2]) ** 2 + (r[0, 2] - r[2, 0]) ** 2 + (r[1, 0] - r[0, 1]) ** 2)
    c = 0.5 * (np.trace(r) - 1.0)
    return math.degrees(math.atan2(s, c))


def descendants(glb, node):
    out = [node]
    for c in glb.nodes[node].get("children", []):
        out += descendants(glb, c)
    return out


def stance_windows(plan, foot):
    """[(begin, end, footprint pose or None for the start)] of one foot."""
    prints = sorted([f for f in plan["footprints"] if f["foot"] == foot], key=lambda f: f["lift_s"])
    windows = []
    begin, pose = 0.0, plan["start"][foot]
    for f in prints:
        windows.append((begin, f["lift_s"], pose))
        begin, pose = f["land_s"], f["pose"]
    windows.append((begin, plan["duration_s"], pose))
    return windows


class BodyChecks:
    """The figures of issue 17, for anything with `glb`, `rig` (check_motion's rig layout),
    `plan` (start / final pelvis [x, y, heading rad]), `side["body_height_m"]` and `fail()`."""

    def check_upper_body(self, samples, times):
        """The figures of issue 17 from the dense samples: pelvis, arms, hands, head."""
        out = {}
        pelvis = np.array([w[self.rig["pelvis"]][:3, 3] for w in samples])
        out["pelvis_peak_mps2"], out["pelvis_peak_s"] = body_figures.pelvis_peak_acceleration(pelvis)
        if out["pelvis_peak_mps2"] > PELVIS_PEAK_MPS2:
            self.fail(f"pelvis accelerates at {out['pelvis_peak_mps2']:.2f} m/s2 at "
                      f"{out['pelvis_peak_s']:.2f} s (bound {PELVIS_PEAK_MPS2})")
        body = self.rig.get("body", {})
        arms = body.get("arms", {})
        out["arm_from_hanging_deg"] = {}
        out["hand_in_thigh_m"] = {}
        mesh = None
        for foot in ("left", "right"):
            arm = arms.get(foot, {})
            if arm.get("upper") is None or arm.get("lower") is None:
                continue
            worst = max(body_figures.arm_angle_from_hanging_deg(w[arm["upper"]][:3, 3],
                                                                w[arm["lower"]][:3, 3])
                        for w in samples)
            out["arm_from_hanging_deg"][foot] = worst
            if worst > ARM_FROM_HANGING_DEG:
                self.fail(f"{foot} upper arm {worst:.1f} deg from hanging (bound "
                          f"{ARM_FROM_HANGING_DEG})")
            if mesh is None:
                mesh = hand_thigh.SkinnedMesh(self.glb)
            check = hand_thigh.HandThigh(self.glb, arm, self.rig[foot]["hip"],
                                         self.rig[foot]["knee"], self.side["body_height_m"], mesh)
            step = max(1, int(round(SAMPLE_HZ / HAND_THIGH_HZ)))
            depth, when = max((check.measure(samples[i]), times[i])
                              for i in range(0, len(samples), step))
            out["hand_in_thigh_m"][foot] = {"depth_m": depth, "at_s": float(when),
                                            "measured_on": check.mode}
            if depth > HAND_IN_THIGH_M:
                self.fail(f"{foot} hand {depth * 1e3:.0f} mm into the thigh ({check.mode}) at "
                          f"{when:.2f} s")
        turn = math.degrees(abs(self.plan["final"]["pelvis"][2] - self.plan["start"]["pelvis"][2]))
        head = body.get("head")
        if head is not None and turn >= HEAD_LEAD_MIN_TURN_DEG:
            tau, rms, angle = self.head_lead(samples, times, head)
            out["head_lead_s"], out["head_lead_max_deg"] = tau, angle
            if tau < HEAD_LEAD_MIN_S:
                self.fail(f"the head's yaw leads the pelvis's by {tau:.2f} s in a {turn:.0f} deg "
                          f"turn (at least {HEAD_LEAD_MIN_S} s)")
        return out

    def head_lead(self, samples, times, head):
        """The head's yaw lead over the pelvis's (body_figures.yaw_lead): the pelvis's yaw from
        the hips (as check_goal), the head's from its world rotation against its start."""
        def facing_yaw(w):
            right = w[self.rig["right"]["hip"]][:3, 3] - w[self.rig["left"]["hip"]][:3, 3]
            f = np.cross([0.0, 1.0, 0.0], right)
            return math.atan2(f[0], f[2])
        r0 = samples[0][head][:3, :3] / np.linalg.norm(samples[0][head][:3, :3], axis=0)
        f0 = r0.T @ np.array([0.0, 0.0, 1.0])  # the +Z facing in the head's start frame

        def head_yaw(w):
            r = w[head][:3, :3] / np.linalg.norm(w[head][:3, :3], axis=0)
            f = r @ f0
            return math.atan2(f[0], f[2])
        pelvis = np.unwrap([facing_yaw(w) for w in samples])
        head_y = np.unwrap([head_yaw(w) for w in samples])
        return body_figures.yaw_lead(times, pelvis - pelvis[0], head_y - head_y[0])

    def check_turn_rate(self, samples, times):
        """Largest angular speed of any joint between consecutive samples (deg/s)."""
        fastest = 0.0
        for i in range(1, len(samples)):
            dt = times[i] - times[i - 1]
            for n in self.rig["joint_nodes"]:
                fastest = max(fastest, body_figures.rotation_angle_deg(samples[i][n],
                                                                       samples[i - 1][n]) / dt)
        if fastest > MAX_JOINT_TURN_DEGPS:
            self.fail(f"a joint turns at {fastest:.0f} deg/s (bound {MAX_JOINT_TURN_DEGPS})")
        return fastest


class Case(BodyChecks):
    def __init__(self, folder, side):
        self.side = side
        self.name = side["name"]
        unit = side.get("metres_per_world_unit", 1.0)  # a file in the character's own units
        self.glb = Glb(os.path.join(folder, side["file"]), unit)
        self.anim = self.glb.animation(side["animation"])
        self.base = Glb(os.path.join(folder, side["baseline"]), unit)
        self.base_anim = self.base.animation("baseline")
        self.plan = side["plan"]
        self.rig = side["rig"]
        self.failures = []
        rest = self.glb.world(self.glb.rest_locals())
        self.leg_length = {}
        self.forward_in_ankle = {}
        hips = rest[self.rig["right"]["hip"]][:3, 3] - rest[self.rig["left"]["hip"]][:3, 3]
        facing = np.cross([0.0, 1.0, 0.0], hips)
        facing /= np.linalg.norm(facing)
        for foot in ("left", "right"):
            r = self.rig[foot]
            h, k, a = (rest[r[x]][:3, 3] for x in ("hip", "knee", "ankle"))
            self.leg_length[foot] = np.linalg.norm(k - h) + np.linalg.norm(a - k)
            # A foot's forward direction as its ankle frame carries it (rigs without a toe).
            ra = rest[r["ankle"]][:3, :3] / np.linalg.norm(rest[r["ankle"]][:3, :3], axis=0)
            self.forward_in_ankle[foot] = ra.T @ facing

    def fail(self, what):
        if len(self.failures) < 12:
            self.failures.append(what)

    def foot_nodes(self, foot):
        r = self.rig[foot]
        return [r["ankle"]] + ([r["toe"]] if r["toe"] is not None else [])

    def check_keys(self):
        times = self.anim.key_times
        fps = self.side["fps"]
        duration = self.plan["duration_s"]
        for _, _, interp, _, _ in self.anim.channels:
            if interp != "LINEAR":
                self.fail(f"a channel is {interp}, not LINEAR")
        if abs(times[0]) > 1e-6 or abs(times[-1] - duration) > 1e-4:
            self.fail(f"keys span {times[0]}..{times[-1]} s, plan 0..{duration} s")
        events = [t for f in self.plan["footprints"] for t in (f["lift_s"], f["land_s"])]
        grid = [k / fps for k in range(int(math.floor(duration * fps + 1e-4)) + 1)]
        for t in events + grid:
            if np.min(np.abs(times - t)) > 1e-4 + 1e-6 * t:
                self.fail(f"no key at {t:.6f} s")
                break

    def measure(self, anim, times):
        """Per time: world matrices of the joints the checks read."""
        return [anim.world_at(float(t)) for t in times]

    def check_pinning(self, samples, times, tolerance_m, tolerance_deg, tag, plan_check):
        worst = 0.0
        for foot in ("left", "right"):
            nodes = self.foot_nodes(foot)
            for begin, end, pose in stance_windows(self.plan, foot):
                inside = [i for i, t in enumerate(times) if begin - 1e-6 <= t <= end + 1e-6]
                if not inside:
                    continue
                w0 = self.anim.world_at(begin)
                if plan_check and self.rig[foot]["toe"] is not None:
                    a = w0[nodes[0]][:3, 3]
                    b = w0[nodes[1]][:3, 3]
                    mid = 0.5 * (a + b)
                    err = np.linalg.norm(np.array([mid[0], mid[2]]) - ground(pose))
                    yaw = math.atan2(b[0] - a[0], b[2] - a[2])
                    dyaw = math.degrees(abs(math.remainder(yaw - pose[2], 2 * math.pi)))
                    if err > PIN_KEY_M or dyaw > PIN_KEY_DEG:
                        self.fail(f"{foot} stance at {begin:.3f} s lands {err * 1e3:.3f} mm / "
                                  f"{dyaw:.4f} deg off its planned pose")
                for i in inside:
                    w = samples[i]
                    for n in nodes:
                        d = np.linalg.norm(w[n][:3, 3] - w0[n][:3, 3])
                        worst = max(worst, d)
                        if d > tolerance_m:
                            self.fail(f"{tag}: {foot} node {n} {d * 1e3:.3f} mm from its landing "
                                      f"at {times[i]:.4f} s (stance {begin:.3f}..{end:.3f})")
                        if tolerance_deg is not None:
                            ang = rotation_deg(w[n], w0[n])
                            if ang > tolerance_deg:
                                self.fail(f"{tag}: {foot} node {n} turned {ang:.4f} deg in stance "
                                          f"at {times[i]:.4f} s")
        return worst

    def check_body(self, samples, times):
        foot_nodes = set()
        for foot in ("left", "right"):
            foot_nodes.update(descendants(self.glb, self.rig[foot]["ankle"]))
        lowest = 1e9
        knee = [1e9, -1e9]
        reach = 0.0
        speed = 0.0
        turn = 0.0
        for i, w in enumerate(samples):
            for n in foot_nodes:
                y = w[n][1, 3]
                lowest = min(lowest, y)
                if y < -BELOW_GROUND_M:
                    self.fail(f"node {n} {-y * 1e3:.2f} mm below the ground at {times[i]:.4f} s")
            for foot in ("left", "right"):
                r = self.rig[foot]
                h, k, a = (w[r[x]][:3, 3] for x in ("hip", "knee", "ankle"))
                thigh, shin = k - h, a - k
                flex = math.degrees(math.acos(np.clip(np.dot(thigh, shin) /
                                                      (np.linalg.norm(thigh) * np.linalg.norm(shin)), -1, 1)))
                knee = [min(knee[0], flex), max(knee[1], flex)]
                # Which side of hip -> ankle the knee is on, against the foot's forward direction.
                line = (a - h) / np.linalg.norm(a - h)
                off = thigh - np.dot(thigh, line) * line
                if r["toe"] is not None:
                    fwd = w[r["toe"]][:3, 3] - a
                else:
                    ra = w[r["ankle"]][:3, :3] / np.linalg.norm(w[r["ankle"]][:3, :3], axis=0)
                    fwd = ra @ self.forward_in_ankle[foot]
                fwd = np.array(fwd, float)
                fwd[1] = 0.0
                front = np.dot(off, fwd / np.linalg.norm(fwd))
                if not (KNEE_MIN_DEG <= flex <= KNEE_MAX_DEG) or front <= 0.0:
                    self.fail(f"{foot} knee {flex:.2f} deg, {'front' if front > 0 else 'BEHIND'} "
                              f"at {times[i]:.4f} s")
                frac = np.linalg.norm(a - h) / self.leg_length[foot]
                reach = max(reach, frac)
                if frac > MAX_REACH:
                    self.fail(f"{foot} leg reaches {frac * 100:.3f} % at {times[i]:.4f} s")
            if i > 0:
                dt = times[i] - times[i - 1]
                prev = samples[i - 1]
                for n in range(len(w)):
                    v = np.linalg.norm(w[n][:3, 3] - prev[n][:3, 3]) / dt
                    speed = max(speed, v)
                    if v > MAX_JOINT_SPEED_MPS:
                        self.fail(f"node {n} jumps at {v:.2f} m/s at {times[i]:.4f} s")
                for n in self.rig["joint_nodes"]:
                    om = rotation_deg(w[n], prev[n]) / dt
                    turn = max(turn, om)
                    if om > MAX_JOINT_TURN_DEGPS:
                        self.fail(f"node {n} turns at {om:.1f} deg/s at {times[i]:.4f} s")
        return {"lowest_foot_m": lowest, "knee_deg": knee, "max_reach": reach,
                "max_joint_speed_mps": speed, "max_joint_turn_degps": turn}

    def check_goal(self):
        w = self.anim.world_at(self.plan["duration_s"])
        p = w[self.rig["pelvis"]][:3, 3]
        goal = self.plan["final"]["pelvis"]
        err = np.linalg.norm(np.array([p[0], p[2]]) - ground(goal))
        hl = w[self.rig["left"]["hip"]][:3, 3]
        hr = w[self.rig["right"]["hip"]][:3, 3]
        right = hr - hl
        facing = np.cross([0.0, 1.0, 0.0], right)
        yaw = math.atan2(facing[0], facing[2])
        # The rest facing is the heading the plan's start has (0): compare turns.
        w0 = self.anim.world_at(0.0)
        r0 = w0[self.rig["right"]["hip"]][:3, 3] - w0[self.rig["left"]["hip"]][:3, 3]
        f0 = np.cross([0.0, 1.0, 0.0], r0)
        turned = math.remainder(yaw - math.atan2(f0[0], f0[2]), 2 * math.pi)
        want = math.remainder(goal[2] - self.plan["start"]["pelvis"][2], 2 * math.pi)
        dyaw = math.degrees(abs(math.remainder(turned - want, 2 * math.pi)))
        if err > GOAL_M or dyaw > GOAL_DEG:
            self.fail(f"end pelvis {err * 1e3:.3f} mm / {dyaw:.3f} deg from the goal")
        return err, dyaw

    def slide(self, anim, times, samples):
        """Per stance window: largest horizontal distance of the ankle from its start."""
        out = []
        for foot in ("left", "right"):
            n = self.rig[foot]["ankle"]
            for begin, end, _ in stance_windows(self.plan, foot):
                idx = [i for i, t in enumerate(times) if begin <= t <= end]
                if len(idx) < 2:
                    continue
                p0 = samples[idx[0]][n][:3, 3]
                d = max(math.hypot(samples[i][n][0, 3] - p0[0], samples[i][n][2, 3] - p0[2])
                        for i in idx)
                out.append(d * 1e3)
        return out

    def run(self):
        self.check_keys()
        keys = self.anim.key_times
        key_samples = self.measure(self.anim, keys)
        pin_key = self.check_pinning(key_samples, keys, PIN_KEY_M, PIN_KEY_DEG, "key", True)
        dense = np.arange(0.0, self.plan["duration_s"], 1.0 / SAMPLE_HZ)
        dense_samples = self.measure(self.anim, dense)
        pin_between = self.check_pinning(dense_samples, dense, PIN_BETWEEN_M, None, "240 Hz", False)
        body = self.check_body(dense_samples, dense)
        upper = self.check_upper_body(dense_samples, dense)
        goal_m, goal_deg = self.check_goal()
        base_samples = self.measure(self.base_anim, dense)
        base_slide = self.slide(self.base_anim, dense, base_samples)
        own_slide = self.slide(self.anim, dense, dense_samples)
        return {"name": self.name, "character": self.side["character"],
                "goal": self.side["goal"]["name"], "steps": len(self.plan["footprints"]),
                "keys": int(len(keys)), "pin_key_max_mm": pin_key * 1e3,
                "pin_240hz_max_mm": pin_between * 1e3, "goal_error_mm": goal_m * 1e3,
                "goal_error_deg": goal_deg, **body, **upper,
                "holostep_slide_mm": own_slide, "baseline_slide_mm": base_slide,
                "baseline_clip": self.side["baseline_clip"], "failures": self.failures}


def rig_from_character_json(cj):
    """check_motion's rig layout (node indices) from `holostep character --json`."""
    node = lambda x: x["node"] if isinstance(x, dict) else None  # noqa: E731
    rig = {"pelvis": node(cj["pelvis"]), "joint_nodes": cj["joint_nodes"]}
    for foot in ("left", "right"):
        leg = cj["legs"][foot]
        rig[foot] = {k: node(leg.get(k)) for k in ("hip", "knee", "ankle", "toe")}
    b = cj.get("body", {})
    rig["body"] = {"arms": {f: {k: node(b.get("arms", {}).get(f, {}).get(k))
                                for k in ("clavicle", "upper", "lower", "hand")}
                            for f in ("left", "right")},
                   "spine": [node(x) for x in b.get("spine", [])],
                   "neck": node(b.get("neck")), "head": node(b.get("head"))}
    return rig


class DemoItem(BodyChecks):
    """One animation of a `holostep demo` folder: the body figures only (check_demo.py checks
    the feet)."""

    def __init__(self, name, glb_path, plan_path, rig, body_height_m, metres_per_world_unit=1.0):
        self.name = name
        self.glb = Glb(glb_path, metres_per_world_unit)
        self.anim = self.glb.animation("holostep")
        plan = json.load(open(plan_path))
        pose = lambda p: [p["x_m"], p["y_m"], math.radians(p["heading_deg"])]  # noqa: E731
        self.plan = {"start": {"pelvis": pose(plan["start"]["pelvis"])},
                     "final": {"pelvis": pose(plan["final"]["pelvis"])},
                     "duration_s": plan["duration_s"]}
        self.rig = rig
        self.side = {"body_height_m": body_height_m}
        self.failures = []

    def fail(self, what):
        if len(self.failures) < 12:
            self.failures.append(what)

    def run(self):
        times = np.arange(0.0, self.plan["duration_s"], 1.0 / SAMPLE_HZ)
        samples = [self.anim.world_at(float(t)) for t in times]
        out = self.check_upper_body(samples, times)
        out["max_joint_turn_degps"] = self.check_turn_rate(samples, times)
        return {"name": self.name, **out, "failures": self.failures}


def character_rig(holostep, character=None, metres_per_unit=None):
    """The rig (node indices), rest height and metres per world unit of the written file, as
    `holostep character --json` reads a character file (the built-in mannequin without one). The
    unit is read as the fixture grid's is (write_motion_fixtures.cpp `metres_per_world_unit`):
    a file left in the character's own units (no `holostep_metres` scale node) is measured in
    metres by its `metres_per_unit`; one with the scale node is in metres already."""
    cmd = [holostep, "character", "--json"]
    if character:
        cmd.insert(2, character)
    if metres_per_unit:
        cmd += ["--metres-per-unit", str(metres_per_unit)]
    cj = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
    unit = cj.get("metres_per_unit", 1.0) if cj.get("scale_node") is None else 1.0
    return rig_from_character_json(cj), cj["rest_height_m"], unit


def check_demo(folder, holostep, json_out):
    demo = json.load(open(os.path.join(folder, "demo.json")))
    character = demo.get("character", "")
    rig, _, unit = character_rig(holostep, character if os.path.isfile(str(character)) else None)
    results = [DemoItem(item["name"], os.path.join(folder, item["glb"]),
                        os.path.join(folder, item["plan"]), rig, demo["character_height_m"],
                        unit).run()
               for item in demo["items"]]
    return report_items(results, json_out, "demo animations")


def check_animations(pairs, holostep, character, metres_per_unit, json_out):
    """`holostep animate` / `step` outputs: GLB and its plan, on one character."""
    rig, height, unit = character_rig(holostep, character, metres_per_unit)
    results = [DemoItem(os.path.basename(g), g, p, rig, height, unit).run() for g, p in pairs]
    return report_items(results, json_out, "animations")


def report_items(results, json_out, what):
    bad = 0
    for r in results:
        arms = r["arm_from_hanging_deg"]
        hands = r["hand_in_thigh_m"]
        lead = f"{r['head_lead_s']:.2f} s" if "head_lead_s" in r else "-"
        print(f"{r['name']:40} pelvis {r['pelvis_peak_mps2']:5.2f} m/s2 at {r['pelvis_peak_s']:4.2f} s"
              f"  arms {max(arms.values()):5.1f} deg  hands {max(h['depth_m'] for h in hands.values()) * 1e3:4.1f} mm"
              f"  turn {r['max_joint_turn_degps']:4.0f} deg/s  head lead {lead}")
        for f in r["failures"]:
            print(f"    FAIL {f}")
        bad += bool(r["failures"])
    if json_out:
        with open(json_out, "w") as f:
            json.dump(results, f, indent=1)
    print(f"{len(results)} {what}, {bad} failing")
    return 1 if bad else 0


def print_body_markdown(results):
    """Per character: the body figures of issue 17."""
    print("\n| character | cases | pelvis peak acceleration, median / max | upper arm from hanging, "
          "max | hand into thigh, max (measured on) | head lead over the pelvis, median (turns "
          "≥ 60°) | turn rate, max |")
    print("|---|---|---|---|---|---|---|")
    chars = sorted({r["character"] for r in results}, key=lambda c: [r["character"] for r in results].index(c))
    for c in chars:
        rs = [r for r in results if r["character"] == c]
        peaks = [r["pelvis_peak_mps2"] for r in rs]
        arms = [a for r in rs for a in r["arm_from_hanging_deg"].values()]
        hands = [h for r in rs for h in r["hand_in_thigh_m"].values()]
        leads = [r["head_lead_s"] for r in rs if "head_lead_s" in r]
        modes = "/".join(sorted({h["measured_on"] for h in hands})) if hands else "-"
        print(f"| {c} | {len(rs)} | {np.median(peaks):.2f} / {max(peaks):.2f} m/s² "
              f"| {max(arms):.1f}° | " + (f"{max(h['depth_m'] for h in hands) * 1e3:.0f} mm ({modes})" if hands else "-") +
              f" | " + (f"{np.median(leads):.2f} s ({len(leads)})" if leads else "-") +
              f" | {max(r['max_joint_turn_degps'] for r in rs):.0f} °/s |")


def print_markdown(results):
    """Per character: the bounds the files keep, and the baseline's slide per stance."""
    print("\n| character | cases | stances | pin at keys, max | pin at 240 Hz, max | lowest foot joint "
          "| knee flexion | reach, max | joint speed, max | turn rate, max | end pelvis error, max |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    chars = sorted({r["character"] for r in results}, key=lambda c: [r["character"] for r in results].index(c))
    for c in chars:
        rs = [r for r in results if r["character"] == c]
        stances = sum(len(r["holostep_slide_mm"]) for r in rs)
        print(f"| {c} | {len(rs)} | {stances} | {max(r['pin_key_max_mm'] for r in rs) * 1000:.2f} µm "
              f"| {max(r['pin_240hz_max_mm'] for r in rs):.3f} mm "
              f"| {min(r['lowest_foot_m'] for r in rs) * 1000:.1f} mm "
              f"| {min(r['knee_deg'][0] for r in rs):.1f}°..{max(r['knee_deg'][1] for r in rs):.1f}° "
              f"| {max(r['max_reach'] for r in rs) * 100:.2f} % "
              f"| {max(r['max_joint_speed_mps'] for r in rs):.2f} m/s "
              f"| {max(r['max_joint_turn_degps'] for r in rs):.0f} °/s "
              f"| {max(r['goal_error_mm'] for r in rs):.4f} mm / {max(r['goal_error_deg'] for r in rs):.4f}° |")
    print("\nFoot slide per planned stance (largest horizontal distance of the stance ankle from "
          "where the stance began), mm: HoloStep | naive baseline (clip)")
    print("\n| case | stances | HoloStep max | baseline mean | baseline median | baseline max |")
    print("|---|---|---|---|---|---|")
    for r in results:
        b = r["baseline_slide_mm"]
        if not b:
            continue
        print(f"| {r['name']} ({r['baseline_clip']}) | {len(b)} | {max(r['holostep_slide_mm']):.3f} "
              f"| {np.mean(b):.1f} | {np.median(b):.1f} | {np.max(b):.1f} |")
    for c in chars:
        b = [x for r in results if r["character"] == c for x in r["baseline_slide_mm"]]
        h = [x for r in results if r["character"] == c for x in r["holostep_slide_mm"]]
        print(f"| **all {c}** | {len(b)} | {max(h):.3f} | {np.mean(b):.1f} | {np.median(b):.1f} "
              f"| {np.max(b):.1f} |")


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("folder", nargs="?")
    ap.add_argument("--demo", help="a `holostep demo` folder: measure its animations' body figures")
    ap.add_argument("--holostep", help="the holostep binary (--demo, --animation: reads the rig)")
    ap.add_argument("--animation", nargs=2, action="append", metavar=("GLB", "PLAN"),
                    help="a `holostep step` / `animate` output and its plan: its body figures")
    ap.add_argument("--character", help="with --animation: the character file (default mannequin)")
    ap.add_argument("--metres-per-unit", type=float, help="with --animation, as holostep takes it")
    ap.add_argument("--json", default=None)
    ap.add_argument("--require-character", action="append", default=[])
    ap.add_argument("--markdown", action="store_true", help="also print the docs/validation.md tables")
    args = ap.parse_args(argv)
    if args.demo:
        return check_demo(args.demo, args.holostep or "holostep", args.json)
    if args.animation:
        return check_animations(args.animation, args.holostep or "holostep", args.character,
                                args.metres_per_unit, args.json)
    if not args.folder:
        ap.error("give the fixture folder or --demo")
    index = json.load(open(os.path.join(args.folder, "index.json")))
    results = []
    for side_file in index:
        side = json.load(open(os.path.join(args.folder, side_file)))
        results.append(Case(args.folder, side).run())
    bad = 0
    print(f"{'case':36} {'steps':>5} {'pin key mm':>10} {'pin 240 mm':>10} {'knee deg':>13} "
          f"{'reach':>6} {'v m/s':>6} {'base slide mm (mean/max)':>25} {'pelvis':>6} {'arms':>5} "
          f"{'hand mm':>7}")
    for r in results:
        bs = r["baseline_slide_mm"]
        arms = max(r["arm_from_hanging_deg"].values(), default=0.0)
        hand = max((h["depth_m"] for h in r["hand_in_thigh_m"].values()), default=0.0)
        print(f"{r['name']:36} {r['steps']:5d} {r['pin_key_max_mm']:10.5f} "
              f"{r['pin_240hz_max_mm']:10.4f} {r['knee_deg'][0]:6.1f}-{r['knee_deg'][1]:<6.1f} "
              f"{r['max_reach']:6.4f} {r['max_joint_speed_mps']:6.2f} "
              f"{(np.mean(bs) if bs else 0):12.1f} / {(np.max(bs) if bs else 0):8.1f} "
              f"{r['pelvis_peak_mps2']:6.2f} {arms:5.1f} {hand * 1e3:7.1f}")
        for f in r["failures"]:
            print(f"    FAIL {f}")
        bad += bool(r["failures"])
    for name in args.require_character:
        if not any(r["character"] == name for r in results):
            print(f"FAIL no case for character {name}")
            bad += 1
    if args.json:
        with open(args.json, "w") as f:
            json.dump(results, f, indent=1)
    if args.markdown:
        print_markdown(results)
        print_body_markdown(results)
    print(f"{len(results)} cases, {bad} failing")
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
