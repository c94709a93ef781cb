#!/usr/bin/python3
"""Run the Python stance peer on C3D, TRC and BVH files: one DIR/<take>.peer.json per file.

Usage: /usr/bin/python3 bench/python/run_peer.py FILE.c3d|FILE.trc|FILE.bvh... --out DIR
           [--body-height M] [--calibration A:B] [--repeat N] [--zero-kept]
           [--heading-vector ground|mapped-3d] [--still-range M] [--rest-needs-still]
           [--two-marker fit|mean] [--pelvis-heading fit|left-right] [--quiet]

<take> is the file name without its extension. wall_time_s is the whole read -> stances,
contacts, pinned parts, events, treadmill and take results (target, gamma, strategy) of one
run (the best of --repeat runs when N > 1; every run is kept in wall_times_s; cpu_time_s is the
best CPU time of the process over the runs). A take that cannot
be analysed gets a .peer.json with "error" and the exit code is 2 (after all files are done).
"""

import argparse
import json
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import stance_peer  # noqa: E402

SCHEMA = "holostep.peer/1"


def take_name(path):
    return os.path.splitext(os.path.basename(path))[0]


def parse_calibration(text):
    if text is None:
        return None
    a, _, b = text.partition(":")
    try:
        return int(a), int(b)
    except ValueError:
        raise SystemExit(f"--calibration: expected A:B (frames), got {text!r}")


def run_one(path, body_height_m=None, calibration=None, repeat=1, zero_as_missing=True,
            heading_vector="ground", still_range_m=stance_peer.STILL_RANGE_M,
            rest_needs_still=False, two_marker="fit", pelvis_heading="fit"):
    out = {"schema": SCHEMA, "source_path": os.path.abspath(path), "take": take_name(path)}
    times = []
    cpu = []
    best = None
    for _ in range(max(1, repeat)):
        t0 = time.perf_counter()
        c0 = time.process_time()
        try:
            res = stance_peer.analyze_file(path, body_height_m, calibration, zero_as_missing,
                                           heading_vector, still_range_m, rest_needs_still,
                                           two_marker, pelvis_heading)
        except (stance_peer.PeerError, OSError, ValueError) as e:
            res = {"error": str(e)}
        cpu.append(time.process_time() - c0)
        times.append(time.perf_counter() - t0)
        if best is None or times[-1] < best[0]:
            best = (times[-1], res)
    res = best[1]
    res.pop("_signals", None)
    out.update(res)
    out["wall_time_s"] = best[0]  # best run; for a refused take, the time to the refusal
    out["wall_times_s"] = times
    out["cpu_time_s"] = min(cpu)  # best process CPU time (less sensitive to a busy machine)
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("files", nargs="+", metavar="FILE")
    ap.add_argument("--out", required=True, metavar="DIR")
    ap.add_argument("--body-height", type=float, default=None, metavar="M",
                    help="body height in metres (default: 1.86 for the Phasespace layout, else the "
                         "highest head marker at calibration, else pelvis height / 0.53)")
    ap.add_argument("--calibration", default=None, metavar="A:B",
                    help="calibration frames A..B inclusive instead of the first still window")
    ap.add_argument("--repeat", type=int, default=1, metavar="N",
                    help="analyse each file N times and report the best wall time")
    ap.add_argument("--zero-kept", action="store_true",
                    help="not the spec: keep marker samples at exactly (0, 0, 0) as valid (the "
                         "spec takes them as missing: Phasespace's lost-marker value)")
    ap.add_argument("--heading-vector", choices=("ground", "mapped-3d"), default="ground",
                    help="foot heading from the reference back->front vector projected on the "
                         "ground before the fit maps it (default) or mapped in 3D")
    ap.add_argument("--still-range", type=float, default=stance_peer.STILL_RANGE_M, metavar="M",
                    help="range a foot marker coordinate may span in a still window (spec: 0.01)")
    ap.add_argument("--rest-needs-still", action="store_true",
                    help="a take starts at rest only with a still calibration window (pipeline.md "
                         "section 10's wording; the C++ does not require it)")
    ap.add_argument("--two-marker", choices=("fit", "mean"), default="fit",
                    help="registration with 2 usable markers: yaw-only fit of the reference cloud "
                         "(fit, pipeline.md section 4, default) or their mean and direction (mean)")
    ap.add_argument("--pelvis-heading", choices=("fit", "left-right"), default="fit",
                    help="pelvis pose for the take results: rigid fit of the calibration cloud "
                         "with heading 0 as its direction (fit, the C++'s, default) or the mean "
                         "of the markers and the left->right marker vector's normal (left-right, "
                         "pipeline.md section 4's wording)")
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args(argv)
    os.makedirs(args.out, exist_ok=True)
    calibration = parse_calibration(args.calibration)
    failed = 0
    for path in args.files:
        out = run_one(path, args.body_height, calibration, args.repeat, not args.zero_kept,
                      args.heading_vector, args.still_range, args.rest_needs_still,
                      args.two_marker, args.pelvis_heading)
        dest = os.path.join(args.out, out["take"] + ".peer.json")
        tmp = dest + ".tmp"
        with open(tmp, "w") as fh:
            json.dump(out, fh, indent=1)
            fh.write("\n")
        os.replace(tmp, dest)
        if "error" in out:
            failed += 1
            print(f"{path}: ERROR {out['error']}", file=sys.stderr)
        elif not args.quiet:
            print(f"{path}: {len(out['stances'])} stances, starting foot {out['starting_foot']}, "
                  f"{out['step_count']} steps, body height {out['body_height_m']:.3f} m, "
                  f"{1000 * out['wall_time_s']:.1f} ms")
    return 2 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
