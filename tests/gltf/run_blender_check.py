#!/usr/bin/env python3
"""Blender (Debian's `blender`, headless) imports every animated file HoloStep wrote and must
find: one armature with a bone for every named joint of the skin, an action `holostep` lasting
the plan's duration (within one frame at Blender's frame rate), and at its last frame the pelvis
bone over the plan's goal (glTF (x, y, z) is Blender (x, -z, y); within 5 mm).

  run_blender_check.py DIR [--blender /usr/bin/blender]

Exit 0 pass, 1 fail, 77 Blender missing (1 when HOLOSTEP_REQUIRE_SHARED_DATA=1)."""
import argparse
import json
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from glb_numpy import Glb  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("folder")
    ap.add_argument("--blender", default=shutil.which("blender") or "/usr/bin/blender")
    args = ap.parse_args()
    if not os.path.isfile(args.blender):
        required = os.environ.get("HOLOSTEP_REQUIRE_SHARED_DATA") == "1"
        print(f"blender not found ({args.blender}); scripts/install-deps.sh installs it" +
              ("" if required else " (skipped)"))
        return 1 if required else 77
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "blender.json")
        p = subprocess.run([args.blender, "-b", "--factory-startup", "--python",
                            os.path.join(HERE, "blender_import.py"), "--", args.folder, out],
                           capture_output=True, text=True, timeout=1200)
        if not os.path.isfile(out):
            print(p.stdout[-3000:], p.stderr[-3000:])
            print("FAIL Blender wrote no record")
            return 1
        records = json.load(open(out))
    bad = 0
    for rec in records:
        side = json.load(open(os.path.join(args.folder, rec["name"] + ".json")))
        problems = []
        if rec["error"]:
            problems.append(rec["error"])
        else:
            glb = Glb(os.path.join(args.folder, side["file"]))
            names = [glb.nodes[n].get("name") for n in side["rig"]["joint_nodes"]]
            missing = [n for n in names if n and n not in rec["bones"]]
            if rec["armatures"] != 1 or missing:
                problems.append(f"{rec['armatures']} armatures; bones missing: {missing[:5]}")
            frames = side["plan"]["duration_s"] * rec["fps"]
            end = rec["frame_range"][1]
            if abs(end - frames) > 1.0:
                problems.append(f"action ends at frame {end:.2f}, plan {frames:.2f}")
            pelvis = glb.nodes[side["rig"]["pelvis"]].get("name")
            head = rec["heads_at_end"].get(pelvis)
            unit = side.get("metres_per_world_unit", 1.0)  # a file in the character's own units
            if head is not None:
                head = [unit * x for x in head]
            goal = side["plan"]["final"]["pelvis"]
            # plan (x, y) -> glTF (-x, ., y) -> Blender (-x, -y, .)
            if head is None and not pelvis:
                pass  # an unnamed pelvis (CesiumMan): Blender names it itself; not comparable
            elif head is None:
                problems.append(f"no bone for the pelvis {pelvis}")
            else:
                # Blender samples the last whole frame: allow the pelvis its last frame of travel.
                err = ((head[0] + goal[0]) ** 2 + (head[1] + goal[1]) ** 2) ** 0.5
                if err > 0.005:
                    problems.append(f"pelvis {err * 1000:.1f} mm from the goal at the last frame")
        status = "ok" if not problems else "FAIL " + "; ".join(problems)
        print(f"{rec['name']:36} {len(rec.get('bones', []))} bones, frames "
              f"{rec.get('frame_range')}: {status}")
        bad += bool(problems)
    print(f"{len(records)} files imported by Blender, {bad} failing")
    return 1 if bad or not records else 0


if __name__ == "__main__":
    sys.exit(main())
