#!/usr/bin/python3
"""CTest entry: the SciPy peer and `holostep analyze` must find the same stances on real takes.

Runs compare_with_holostep.py (tolerance 2 frames for stance, contact, pinned and event bounds;
same stance count, starting foot, step count, event counts and strategy; target within 1e-3 body
heights and gamma within 0.1 deg) on the dev gait files, a spread of the seed's stepping trials and
the nine dev BVH skeleton takes. Exit 77 (skip) when
../shared/data is absent, unless HOLOSTEP_REQUIRE_SHARED_DATA=1, then exit 1.
"""
import argparse
import os
import subprocess
import sys

FILES = ["btkdata-c3d/FunctionalWalk.c3d", "btkdata-c3d/PiG_Motion-FlatFoot-Full.c3d",
         "btkdata-c3d/sub_labels.c3d", "opensim-core-gait/walking2.c3d"] + [
    "epfl-stepping-subject12/%s.c3d" % n
    for n in (101, 104, 110, 117, 171, 188, 203, 232, 277, 313, 328, 386)] + [
    "opensim-core-gait/subject01_walk1.trc"] + [  # the treadmill trial: belt compensation
    "cmu-stepping/131_02.bvh", "cmu-stepping/131_03.bvh",  # skeletons (BVH): every dev take
    "100style-transitions/Neutral_TR1.bvh"] + [
    "bandai-namco-motion-nc/dataset-%s_normal_001.bvh" % n
    for n in ("1_walk", "1_walk-back", "1_walk-left", "1_walk-right", "2_walk-turn-left",
              "2_walk-turn-right")]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--holostep", required=True)
    ap.add_argument("--data", required=True)
    args = ap.parse_args()
    paths = [os.path.join(args.data, f) for f in FILES]
    missing = [p for p in paths if not os.path.exists(p)]
    if missing:
        required = os.environ.get("HOLOSTEP_REQUIRE_SHARED_DATA") == "1"
        print("%s shared data: %s" % ("missing" if required else "skipped, no", ", ".join(missing)))
        return 1 if required else 77
    here = os.path.dirname(os.path.abspath(__file__))
    cmd = [sys.executable, os.path.join(here, "compare_with_holostep.py"), "--holostep",
           args.holostep, "--repeat", "1"] + paths
    return subprocess.call(cmd)


if __name__ == "__main__":
    sys.exit(main())
