#!/usr/bin/python3
"""Side by side: the Python stance peer and `holostep analyze` on the same files.

Usage: /usr/bin/python3 bench/python/compare_with_holostep.py FILE... [--out DIR]
           [--holostep build/bin/holostep] [--holostep-arg ARG]... [--repeat N]
           [--tolerance-frames 2] [--body-height M] [--json REPORT.json]

For each file: the peer writes DIR/peer/<take>.peer.json (in-process, read -> stances, best of N
runs); `holostep analyze FILE --out DIR/holostep` (one process per file and run, best of N) writes
DIR/holostep/<take>.take.json (schema holostep.take/1). The stances of each foot are paired in time
order and compared in frames (C++ seconds x rate_hz, rounded). Reported per file: stance counts,
max |delta start| and |delta end| in frames (and the mean signed end delta, which shows an end
convention offset), starting foot, step count, both timings and the speed ratio peer / HoloStep
(wall time; the JSON report also has both CPU times, steadier on a busy machine).

Exit status: 0 when every file agrees (same stance count per foot, same starting foot and step
count, every paired |delta| <= tolerance frames; or both sides refuse the take), 1 when any file
disagrees, 3 when holostep cannot be run at all.
"""

import argparse
import json
import os
import resource
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import run_peer  # noqa: E402

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))


def run_holostep(exe, path, out_dir, extra, repeat):
    """Returns (take dict or None, best process wall time s, best process CPU time s, error)."""
    take = run_peer.take_name(path)
    dest = os.path.join(out_dir, take + ".take.json")
    best = None
    best_cpu = None
    err = None
    for _ in range(max(1, repeat)):
        if os.path.exists(dest):
            os.remove(dest)
        cmd = [exe, "analyze", path, "--out", out_dir] + list(extra)
        r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
        dt = time.perf_counter() - t0
        r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
        best = dt if best is None else min(best, dt)
        best_cpu = cpu if best_cpu is None else min(best_cpu, cpu)
        if proc.returncode != 0 or not os.path.exists(dest):
            err = (f"exit {proc.returncode}: " + (proc.stderr.strip() or proc.stdout.strip())[-400:])
            break
    data = None
    if os.path.exists(dest):
        with open(dest) as fh:
            data = json.load(fh)
        if data.get("error"):
            err = err or str(data["error"])
    return data, best, best_cpu, err


def internal_time_s(take):
    """A timing the C++ side may record in its take.json (seconds), if any."""
    for key in ("wall_time_s", "analysis_s", "elapsed_s"):
        if isinstance(take.get(key), (int, float)):
            return float(take[key])
    for key in ("timing", "timings"):
        t = take.get(key)
        if isinstance(t, dict):
            for k in ("total_s", "wall_time_s", "analyze_s"):
                if isinstance(t.get(k), (int, float)):
                    return float(t[k])
            for k in ("total_ms", "wall_time_ms", "analyze_ms"):
                if isinstance(t.get(k), (int, float)):
                    return float(t[k]) / 1000.0
    return None


def by_foot(stances, rate, from_seconds):
    out = {"left": [], "right": []}
    for st in stances:
        foot = str(st.get("foot", "")).lower()
        if foot not in out:
            continue
        if from_seconds:
            s, e = round(st["start_s"] * rate), round(st["end_s"] * rate)
        else:
            s, e = st["start_frame"], st["end_frame"]
        out[foot].append((int(s), int(e)))
    for f in out:
        out[f].sort()
    return out


def to_frame(t, rate):
    return None if t is None else int(round(t * rate))


def paired_stances(stances, rate):
    """{foot: [stance dict]} in time order."""
    out = {"left": [], "right": []}
    for st in stances:
        foot = str(st.get("foot", "")).lower()
        if foot in out:
            out[foot].append(st)
    for f in out:
        out[f].sort(key=lambda st: st["start_s"])
    return out


def compare_contacts(peer, take, rate, tol):
    """Per paired stance: contact and pinned bounds in frames; the events of each foot and kind in
    time order. -> dict (max deltas, mismatch notes)."""
    p = paired_stances(peer["stances"], rate)
    c = paired_stances(take.get("stances", []), rate)
    dc, dp, notes = [], [], []
    for f in ("left", "right"):
        for i, (ps, cs) in enumerate(zip(p[f], c[f])):
            for key in ("contact_start_s", "contact_end_s"):
                d = abs(to_frame(ps[key], rate) - to_frame(cs[key], rate))
                dc.append(d)
                if d > tol:
                    notes.append(f"{f} stance {i} ({cs['start_frame']}-{cs['end_frame']}): {key} "
                                 f"peer {to_frame(ps[key], rate)} C++ {to_frame(cs[key], rate)}")
            for key in ("pinned_start_s", "pinned_end_s"):
                a, b = to_frame(ps.get(key), rate), to_frame(cs.get(key), rate)
                if (a is None) != (b is None):
                    dp.append(10 ** 9)
                    notes.append(f"{f} stance {i} ({cs['start_frame']}-{cs['end_frame']}): {key} "
                                 f"peer {a} C++ {b}")
                elif a is not None:
                    dp.append(abs(a - b))
                    if abs(a - b) > tol:
                        notes.append(f"{f} stance {i} ({cs['start_frame']}-{cs['end_frame']}): "
                                     f"{key} peer {a} C++ {b}")
    de = []
    for f in ("left", "right"):
        for kind in ("foot_strike", "foot_off"):
            pe = sorted(to_frame(e["time_s"], rate) for e in peer.get("events", [])
                        if e["foot"] == f and e["kind"] == kind)
            ce = sorted(to_frame(e["time_s"], rate) for e in take.get("events", [])
                        if e["foot"] == f and e["kind"] == kind)
            if len(pe) != len(ce):
                de.append(10 ** 9)
                notes.append(f"{f} {kind}: {len(pe)} events peer, {len(ce)} C++ (peer {pe}, "
                             f"C++ {ce})")
            de += [abs(a - b) for a, b in zip(pe, ce)]
    return {"max_dcontact_frames": max(dc) if dc else None,
            "max_dpinned_frames": max(dp) if dp else None,
            "max_devent_frames": max(de) if de else None, "contact_notes": notes,
            "contacts_agree": all(d <= tol for d in dc + dp + de)}


def compare_results(peer, take, tol_bh, tol_deg):
    """Strategy, target (body heights), gamma (deg), and the treadmill warnings."""
    tgt = take.get("target", {})
    res = {"strategy": [peer.get("strategy"), take.get("strategy")],
           "d_dx_bh": abs(peer["dx_bh"] - tgt.get("dx_bh", float("nan"))),
           "d_dy_bh": abs(peer["dy_bh"] - tgt.get("dy_bh", float("nan"))),
           "d_gamma_deg": abs(peer["gamma_deg"] - take.get("gamma_deg", float("nan")))}
    res["d_gamma_deg"] = min(res["d_gamma_deg"], 360.0 - res["d_gamma_deg"])  # across +-180
    belt = [any(w.startswith(word) for w in side.get("warnings", []))
            for side in (peer, take) for word in ("treadmill trial", "treadmill suspected")]
    res["treadmill_warnings"] = {"peer": belt[:2], "holostep": belt[2:]}
    res["results_agree"] = bool(res["strategy"][0] == res["strategy"][1]
                                and res["d_dx_bh"] <= tol_bh and res["d_dy_bh"] <= tol_bh
                                and res["d_gamma_deg"] <= tol_deg and belt[:2] == belt[2:])
    return res


def compare(peer, take, tol, tol_bh=1e-3, tol_deg=0.1):
    """-> dict with the per-file comparison; 'agree' bool."""
    rate = float(take.get("rate_hz") or peer["rate_hz"])
    p = by_foot(peer["stances"], rate, False)
    c = by_foot(take.get("stances", []), rate, True)
    res = {"rate_hz": rate, "frames_peer": peer["frames"], "frames_holostep": take.get("frames"),
           "count_peer": {f: len(p[f]) for f in p}, "count_holostep": {f: len(c[f]) for f in c}}
    ds, de, signed_end = [], [], []
    for f in ("left", "right"):
        for (ps, pe), (cs, ce) in zip(p[f], c[f]):
            ds.append(abs(ps - cs))
            de.append(abs(pe - ce))
            signed_end.append(ce - pe)
    res["max_dstart_frames"] = max(ds) if ds else None
    res["max_dend_frames"] = max(de) if de else None
    res["mean_signed_dend_frames"] = (sum(signed_end) / len(signed_end)) if signed_end else None
    res["same_count"] = all(len(p[f]) == len(c[f]) for f in p)
    res["starting_foot"] = [peer.get("starting_foot"), take.get("starting_foot")]
    res["step_count"] = [peer.get("step_count"), take.get("step_count")]
    res["body_height_m"] = [peer.get("body_height_m"), take.get("body_height_m")]
    same_start = (str(peer.get("starting_foot")).lower() == str(take.get("starting_foot")).lower())
    res["stances_agree"] = bool(res["same_count"] and same_start
                                and peer.get("step_count") == take.get("step_count")
                                and all(d <= tol for d in ds + de))
    res.update(compare_contacts(peer, take, rate, tol))
    res.update(compare_results(peer, take, tol_bh, tol_deg))
    res["agree"] = bool(res["stances_agree"] and res["contacts_agree"] and res["results_agree"])
    return res


def fmt_ms(s):
    return "-" if s is None else f"{1000 * s:.2f}"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("files", nargs="+", metavar="FILE")
    ap.add_argument("--out", default="/tmp/holostep-compare", metavar="DIR")
    ap.add_argument("--holostep", default=os.path.join(ROOT, "build", "bin", "holostep"))
    ap.add_argument("--holostep-arg", action="append", default=[], metavar="ARG",
                    help="extra argument for `holostep analyze` (repeatable)")
    ap.add_argument("--repeat", type=int, default=3, metavar="N")
    ap.add_argument("--tolerance-frames", type=int, default=2,
                    help="stance, contact, pinned and event bounds (frames)")
    ap.add_argument("--tolerance-bh", type=float, default=1e-3,
                    help="target dx_bh, dy_bh (body heights)")
    ap.add_argument("--tolerance-deg", type=float, default=0.1, help="gamma_deg (degrees)")
    ap.add_argument("--body-height", type=float, default=None,
                    help="given to both sides (the C++ side as --body-height)")
    ap.add_argument("--json", default=None, metavar="REPORT.json")
    ap.add_argument("--peer-still-range", type=float, default=run_peer.stance_peer.STILL_RANGE_M,
                    metavar="M", help="peer only: run_peer.py --still-range M")
    ap.add_argument("--peer-zero-kept", action="store_true",
                    help="peer only: run_peer.py --zero-kept (not the spec)")
    ap.add_argument("--peer-two-marker", choices=("fit", "mean"), default="fit",
                    help="peer only: run_peer.py --two-marker (fit = pipeline.md section 4, the default; mean = two markers' mean and direction)")
    ap.add_argument("--peer-pelvis-heading", choices=("fit", "left-right"), default="fit",
                    help="peer only: run_peer.py --pelvis-heading (fit = the C++'s pelvis fit, "
                         "the default; left-right = pipeline.md section 4's wording)")
    args = ap.parse_args(argv)

    if not (os.path.isfile(args.holostep) and os.access(args.holostep, os.X_OK)):
        print(f"holostep not found or not executable: {args.holostep}", file=sys.stderr)
        return 3
    peer_dir = os.path.join(args.out, "peer")
    cpp_dir = os.path.join(args.out, "holostep")
    os.makedirs(peer_dir, exist_ok=True)
    os.makedirs(cpp_dir, exist_ok=True)
    extra = list(args.holostep_arg)
    if args.body_height is not None:
        extra += ["--body-height", str(args.body_height)]

    report = []
    disagree = 0
    head = (f"{'take':<28} {'n peer L/R':>10} {'n C++ L/R':>10} {'max|ds|':>7} {'max|de|':>7} "
            f"{'de mean':>7} {'start':>11} {'steps':>6} {'peer ms':>8} {'C++ ms':>8} {'ratio':>7}  verdict")
    print(head)
    for path in args.files:
        name = run_peer.take_name(path)
        peer = run_peer.run_one(path, args.body_height, None, args.repeat,
                                not args.peer_zero_kept, "ground", args.peer_still_range,
                                False, args.peer_two_marker, args.peer_pelvis_heading)
        with open(os.path.join(peer_dir, name + ".peer.json"), "w") as fh:
            json.dump(peer, fh, indent=1)
        take, cpp_s, cpp_cpu, cpp_err = run_holostep(args.holostep, path, cpp_dir, extra,
                                                     args.repeat)
        row = {"file": path, "take": name, "peer_s": peer.get("wall_time_s"),
               "peer_cpu_s": peer.get("cpu_time_s"), "holostep_process_s": cpp_s,
               "holostep_process_cpu_s": cpp_cpu,
               "holostep_internal_s": internal_time_s(take) if take else None}
        if "error" in peer or cpp_err:
            row["peer_error"] = peer.get("error")
            row["holostep_error"] = cpp_err
            row["agree"] = bool(peer.get("error") and cpp_err)  # both refuse the take
            verdict = "both refuse" if row["agree"] else "DISAGREE (one side failed)"
            print(f"{name:<28} peer: {peer.get('error') or 'ok'} | holostep: {cpp_err or 'ok'}  {verdict}")
        else:
            row.update(compare(peer, take, args.tolerance_frames, args.tolerance_bh,
                               args.tolerance_deg))
            ref_s = row["holostep_internal_s"] or cpp_s
            row["speed_ratio"] = (peer["wall_time_s"] / cpp_s) if cpp_s else None
            row["speed_ratio_cpu"] = (peer["cpu_time_s"] / cpp_cpu) if cpp_cpu else None
            row["speed_ratio_internal"] = (peer["wall_time_s"] / row["holostep_internal_s"]
                                           if row["holostep_internal_s"] else None)
            cp, cc = row["count_peer"], row["count_holostep"]
            ratio = row["speed_ratio"]
            print(f"{name:<28} {cp['left']:>4}/{cp['right']:<5} {cc['left']:>4}/{cc['right']:<5} "
                  f"{str(row['max_dstart_frames']):>7} {str(row['max_dend_frames']):>7} "
                  f"{(row['mean_signed_dend_frames'] or 0):>7.2f} "
                  f"{str(row['starting_foot'][0])[:5]:>5}/{str(row['starting_foot'][1])[:5]:<5} "
                  f"{row['step_count'][0]!s:>2}/{row['step_count'][1]!s:<3} "
                  f"{fmt_ms(peer['wall_time_s']):>8} {fmt_ms(ref_s):>8} "
                  f"{(ratio or 0):>6.1f}x  {'ok' if row['agree'] else 'DISAGREE'}")
            st = row["strategy"]
            print(f"{'':<28} contact/pinned/event max|d| {row['max_dcontact_frames']}/"
                  f"{row['max_dpinned_frames'] if (row['max_dpinned_frames'] or 0) < 10 ** 9 else 'null'}/"
                  f"{row['max_devent_frames'] if (row['max_devent_frames'] or 0) < 10 ** 9 else 'count'}"
                  f" fr, strategy {st[0]}/{st[1]}, |d dx_bh| {row['d_dx_bh']:.1e} |d dy_bh| "
                  f"{row['d_dy_bh']:.1e} |d gamma| {row['d_gamma_deg']:.1e} deg"
                  + ("" if row["results_agree"] else f", treadmill warnings {row['treadmill_warnings']}"))
            for note in row["contact_notes"][:6]:
                print(f"{'':<28}   {note}")
            bh = row["body_height_m"]
            if isinstance(bh[1], (int, float)) and abs(bh[0] - bh[1]) > 1e-3:
                print(f"{'':<28} body height differs: peer {bh[0]:.3f} m, HoloStep {bh[1]:.3f} m "
                      f"(try --body-height)")
        if not row["agree"]:
            disagree += 1
        report.append(row)
    for key, what in (("speed_ratio", "process wall time"), ("speed_ratio_cpu", "CPU time"),
                      ("speed_ratio_internal", "HoloStep's own timing")):
        ratios = sorted(r[key] for r in report if r.get(key))
        if ratios:
            print(f"speed ratio peer/HoloStep ({what}): min {ratios[0]:.1f}x, "
                  f"median {ratios[len(ratios) // 2]:.1f}x, max {ratios[-1]:.1f}x")
    cpu0 = [r for r in report if r.get("holostep_process_cpu_s") == 0.0]
    if cpu0:
        print(f"({len(cpu0)} HoloStep runs used less CPU than the kernel's accounting resolution)")
    for key, what in (("stances_agree", "stances"), ("contacts_agree", "contacts, pins, events"),
                      ("results_agree", "strategy, target, gamma, treadmill")):
        bad = [r["take"] for r in report if key in r and not r[key]]
        print(f"{what}: {len(bad)} files disagree" + (f" ({', '.join(bad[:12])})" if bad else ""))
    print(f"{len(report) - disagree} of {len(report)} files agree within "
          f"{args.tolerance_frames} frames, {args.tolerance_bh:g} bh, {args.tolerance_deg:g} deg")
    if args.json:
        with open(args.json, "w") as fh:
            json.dump({"tolerance_frames": args.tolerance_frames, "tolerance_bh": args.tolerance_bh,
                       "tolerance_deg": args.tolerance_deg, "files": report}, fh, indent=1)
    return 1 if disagree else 0


if __name__ == "__main__":
    sys.exit(main())
