#!/usr/bin/python3
"""Writes tests/fixtures/c3d_reference.json: values read by the independent numpy C3D reader
(c3d_numpy.py) from every C3D file under the shared data folder, for the C++ cross-check test
(tests/io/c3d_crosscheck_test.cpp).

The samples are picked by rule (evenly spread markers and frames, plus one missing sample when a
file has gaps, plus each force plate's vertical channel around its peak), not by hand, so the
fixture can be regenerated after new data arrives:

    /usr/bin/python3 tests/tools/make_c3d_reference.py [--data /work/shared/data] [--out FILE]
"""

import argparse
import json
import math
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import c3d_numpy  # noqa: E402

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_DATA = os.path.normpath(os.path.join(HERE, "..", "..", "..", "shared", "data"))
DEFAULT_OUT = os.path.normpath(os.path.join(HERE, "..", "fixtures", "c3d_reference.json"))
# epfl-stepping-subject12 holds ~200 near-identical trials: the calibration take plus three trials
# (first, middle and last by sequence number) exercise the same code paths as all of them.
EPFL = "epfl-stepping-subject12"
EPFL_KEEP = ("Body.c3d", "101.c3d", "203.c3d", "386.c3d")
MARKERS_PER_FILE = 5
FRAMES_PER_MARKER = 4


def list_files(data_dir):
    out = []
    for root, _, files in os.walk(data_dir):
        for name in files:
            if not name.lower().endswith(".c3d"):
                continue
            rel = os.path.relpath(os.path.join(root, name), data_dir)
            if rel.startswith(EPFL + os.sep) and name not in EPFL_KEEP:
                continue
            out.append(rel)
    return sorted(out)


def spread(n, k):
    """k indices spread evenly over range(n), first and last included."""
    if n <= k:
        return list(range(n))
    if k == 1:
        return [n // 2]
    return sorted({round(i * (n - 1) / (k - 1)) for i in range(k)})


def xyz_or_none(v):
    return None if any(math.isnan(x) for x in v) else [float(x) for x in v]


def point_samples(c, kind_filter, count):
    """Samples of `count` points of the given kind; one sample is a missing one if any exists."""
    idx = [i for i, k in enumerate(c.point_kinds) if kind_filter(k)]
    if not idx:
        return []
    chosen = [idx[j] for j in spread(len(idx), count)]
    missing = np.isnan(c.points_m[:, :, 0])
    gap_pt = next((i for i in chosen if missing[:, i].any() and not missing[:, i].all()), None)
    if gap_pt is None:  # prefer a partly missing point, so both states are checked in one track
        partly = [i for i in idx if missing[:, i].any() and not missing[:, i].all()]
        if partly:
            gap_pt = partly[len(partly) // 2]
            chosen[len(chosen) // 2] = gap_pt
    out = []
    for p in sorted(set(chosen)):
        frames = spread(c.frames, FRAMES_PER_MARKER)
        if p == gap_pt:
            gaps = np.flatnonzero(missing[:, p])
            frames = sorted(set(frames[:-1]) | {int(gaps[len(gaps) // 2])})
        entry = {
            "index": idx.index(p),  # position within Capture::markers / Capture::computed
            "label": c.point_labels[p],
            "frames": frames,
            "xyz": [xyz_or_none(c.points_m[f, p]) for f in frames],
            # residual in the file's length unit (low byte of the 4th word x |POINT:SCALE|)
            "residual": [None if math.isnan(c.points_m[f, p, 0]) else float(c.point_residual[f, p])
                         for f in frames],
        }
        if c.point_kinds[p] != "marker":
            entry["kind"] = c.point_kinds[p]
        out.append(entry)
    return out


def analog_samples(c):
    out = []
    if not len(c.analog_labels):
        return out
    n = c.analogs.shape[1]
    for ch in range(min(2, len(c.analog_labels))):
        for s in spread(n, 3):
            out.append({"channel": ch, "sample": s, "value": float(c.analogs[ch, s])})
    # Plate vertical forces around the loaded peak: the values contact detection depends on, and
    # the ones a wrong OFFSET sign (ANALOG:FORMAT UNSIGNED) would move by thousands of newtons.
    for plate in c.plates:
        ch = plate["vertical_channel"]
        if ch < 0:
            continue
        fz = c.analogs[ch]
        peak = int(np.argmax(np.abs(fz - np.median(fz))))
        for s in sorted({0, peak, n - 1}):
            out.append({"channel": ch, "sample": s, "value": float(fz[s])})
    return out


def describe(data_dir, rel):
    try:
        c = c3d_numpy.read(os.path.join(data_dir, rel))
    except c3d_numpy.C3dError as e:
        # A file this reader refuses (others_Empty.c3d: 0 bytes): the C++ reader must refuse it too.
        return {"path": rel.replace(os.sep, "/"), "refused": str(e)}
    markers = [lab for lab, k in zip(c.point_labels, c.point_kinds) if k == "marker"]
    computed = [{"label": lab, "kind": k} for lab, k in zip(c.point_labels, c.point_kinds)
                if k != "marker"]
    return {
        "path": rel.replace(os.sep, "/"),
        "processor": c.processor,
        "point_storage": c.point_storage,
        "units": c.units,
        "metres_per_unit": c.metres_per_unit,
        "point_scale": c.point_scale,
        "rate_hz": c.rate_hz,
        "frames": c.frames,
        "first_frame": c.first_frame,
        "marker_labels": markers,
        "computed": computed,
        "marker_samples": point_samples(c, lambda k: k == "marker", MARKERS_PER_FILE),
        "computed_samples": point_samples(c, lambda k: k != "marker", 1),
        "analog_rate_hz": c.analog_rate_hz,
        "analog_labels": list(c.analog_labels),
        "analog_samples": analog_samples(c),
        "plates": [{k: p[k] for k in ("type", "channels", "vertical_channel",
                                      "vertical_sum_channels")} for p in c.plates],
        "events": c.events,
        "header_events": c.header_events,
        # Where the file disagreed with itself and what was read instead (the C++ reader must say
        # so in a warning): a parameter section that ended early, a frame count that did not fit.
        "notes": {"parameter_section": c.parameter_notes,
                  "frames": getattr(c, "frames_note", "")},
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--data", default=DEFAULT_DATA)
    ap.add_argument("--out", default=DEFAULT_OUT)
    args = ap.parse_args()
    files = [describe(args.data, rel) for rel in list_files(args.data)]
    doc = {
        "schema": "holostep.c3d_reference/1",
        "about": "Values decoded by tests/tools/c3d_numpy.py (independent numpy C3D reader) for "
                 "the C++ cross-check. Marker xyz in metres (null = missing sample); computed "
                 "points as stored; residual in the file's length unit; analog values scaled "
                 "(raw - OFFSET) * SCALE * GEN_SCALE; event times in seconds from the file's "
                 "first frame. Regenerate with /usr/bin/python3 tests/tools/make_c3d_reference.py",
        "files": files,
    }
    with open(args.out, "w") as f:
        json.dump(doc, f, indent=1)
        f.write("\n")
    print(f"wrote {args.out}: {len(files)} files")


if __name__ == "__main__":
    main()
